#include "aerobull/render/renderer_startup.hpp"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>

#include "aerobull/render/image.hpp"
#include "aerobull/render/overlays.hpp"

namespace aerobull::render {
namespace {

// how often the waiting caller looks at the stop flag (the same as a drawing gnuplot's caller)
constexpr std::chrono::milliseconds kStopPollInterval{20};

std::atomic<int> abandoned_running{0};

// What the worker and the caller share; the last of the two to let go frees it.
struct Startup {
  ~Startup() {
    if (model != nullptr) mj_deleteModel(model);
  }
  mjModel* model = nullptr;  // the worker's own copy
  RenderSettings settings;
  std::mutex mutex;
  std::condition_variable finished_cv;
  bool finished = false;
  bool abandoned = false;
  std::unique_ptr<OffscreenRenderer> renderer;
  std::exception_ptr error;
};

void build(Startup& s) {
  try {
    auto renderer = std::make_unique<OffscreenRenderer>(s.model, s.settings);
    // the first draw compiles llvmpipe's shaders: done here, not in the run's first frame
    mjData* data = mj_makeData(s.model);
    if (data == nullptr) throw RenderError("renderer: cannot allocate the warm-up frame's data");
    mj_forward(s.model, data);
    Image warm_up;
    const Overlay panel = makeScenarioOverlay("warm-up", 0.0, 0.0, 0.0);
    try {
      renderer->render(s.model, data, &panel, warm_up);
    } catch (...) {
      mj_deleteData(data);
      throw;
    }
    mj_deleteData(data);
    renderer->releaseContext();
    s.renderer = std::move(renderer);
  } catch (...) {
    s.error = std::current_exception();
  }
}

}  // namespace

RenderStartupInterrupted::RenderStartupInterrupted()
    : RenderError("renderer: start-up interrupted") {}

int renderStartupsAbandoned() { return abandoned_running.load(); }

std::unique_ptr<OffscreenRenderer> startRenderer(const mjModel* m, const RenderSettings& settings,
                                                 const std::atomic<bool>* stop) {
  auto startup = std::make_shared<Startup>();
  startup->model = mj_copyModel(nullptr, m);
  if (startup->model == nullptr) throw RenderError("renderer: cannot copy the model");
  startup->settings = settings;
  std::thread worker([startup] {
    build(*startup);
    std::unique_lock<std::mutex> lock(startup->mutex);
    startup->finished = true;
    if (startup->abandoned) {
      // nobody takes it: free the GL objects on this thread, where the context was last current
      lock.unlock();
      startup->renderer.reset();
      --abandoned_running;
      return;
    }
    startup->finished_cv.notify_one();
  });
  std::unique_lock<std::mutex> lock(startup->mutex);
  while (!startup->finished) {
    startup->finished_cv.wait_for(lock, kStopPollInterval);
    if (!startup->finished && stop != nullptr && stop->load()) {
      startup->abandoned = true;
      ++abandoned_running;
      lock.unlock();
      worker.detach();
      throw RenderStartupInterrupted();
    }
  }
  lock.unlock();
  worker.join();
  if (startup->error) std::rethrow_exception(startup->error);
  return std::move(startup->renderer);
}

}  // namespace aerobull::render
