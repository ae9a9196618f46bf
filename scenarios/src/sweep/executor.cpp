#include "aerobull/scenarios/sweep/executor.hpp"

#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <thread>

#include "aerobull/scenarios/outputs.hpp"
#include "aerobull/scenarios/runner.hpp"
#include "aerobull/scenarios/sweep/point_stability.hpp"
#include "aerobull/sim/model_loader.hpp"

namespace aerobull::scenarios::sweep {
namespace {

namespace fs = std::filesystem;

PointResult resultOf(const SweepPoint& point, const RunResult& run) {
  PointResult r;
  r.index = point.index;
  r.seed = point.seed;
  r.values = point.values;
  r.delta_p_m = point.delta_p_m;
  r.l_m = point.l_m;
  r.phases = run.record.phases;
  r.failure = run.record.failure;
  r.failure_detail = run.record.failure_detail;
  r.stable = !run.record.anyUnstable();
  return r;
}

}  // namespace

CompiledScene::CompiledScene(const std::string& scene_path) {
  const sim::ModelPtr model = sim::loadModel(scene_path);
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/aerobull-sweep-XXXXXX";
  if (!mkdtemp(pattern.data())) {
    throw std::runtime_error(pattern + ": cannot create a temporary folder for the scene");
  }
  dir_ = pattern;
  mjb_path_ = (fs::path(dir_) / (fs::path(scene_path).stem().string() + ".mjb")).string();
  // MuJoCo writes the file itself: mj_sizeModel over-estimates the size, and mj_loadModel
  // refuses a buffer with trailing bytes
  mj_saveModel(model.get(), mjb_path_.c_str(), nullptr, 0);
  std::ifstream in(mjb_path_, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.empty()) throw std::runtime_error(mjb_path_ + ": cannot write the compiled scene");
  hash_ = bytesHash(bytes.data(), bytes.size());
}

CompiledScene::~CompiledScene() {
  std::error_code ignore;
  if (!dir_.empty()) fs::remove_all(dir_, ignore);
}

std::string describePoint(const SweepPoint& point) {
  std::string s = "point " + std::to_string(point.index);
  std::string values;
  for (const ParameterValue& v : point.values) {
    values += (values.empty() ? "" : ", ") + v.name + "=" + v.text;
  }
  return values.empty() ? s : s + " (" + values + ")";
}

std::vector<PointResult> runPoints(const Grid& grid, const CompiledScene& scene,
                                   const std::vector<int>& indices, int jobs,
                                   SweepProgress& progress, const PoolHooks& hooks) {
  std::vector<PointResult> results(indices.size());
  std::vector<char> finished(indices.size(), 0);  // char, not bool: one slot per worker write
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex lock;  // guards the counters, the first error and the progress line
  int done = 0, unstable = 0;
  std::string first_error;
  const auto stopRequested = [&] { return hooks.stop && hooks.stop->load(); };
  RunOptions options;
  options.stop = hooks.stop;

  auto worker = [&] {
    for (std::size_t k = next++; k < indices.size() && !stop && !stopRequested(); k = next++) {
      const SweepPoint& point = grid.points.at(static_cast<std::size_t>(indices[k]));
      Scenario scenario = point.scenario;  // the worker's own copy, pointed at the MJB
      scenario.scene_path = scene.mjbPath();
      try {
        // each slot is written by exactly one worker: no lock needed for results[k]
        const RunResult run = runScenario(scenario, options);
        if (run.interrupted) return;
        results[k] = resultOf(point, run);
        if (grid.stability) {
          results[k].modes =
              leastDampedModes(scenario, *grid.stability, results[k].stability_detail);
        }
        if (hooks.finished) hooks.finished(results[k]);
        finished[k] = 1;
      } catch (const std::exception& e) {
        const std::lock_guard<std::mutex> guard(lock);
        if (first_error.empty()) first_error = describePoint(point) + ": " + e.what();
        stop = true;
        return;
      }
      const std::lock_guard<std::mutex> guard(lock);
      ++done;
      if (!results[k].stable) ++unstable;
      progress.update(done, unstable);
    }
  };
  const int threads = std::max(1, std::min<int>(jobs, static_cast<int>(indices.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();  // the calling thread is worker 0
  for (std::thread& t : pool) t.join();
  progress.finish(done, unstable);
  if (!first_error.empty()) throw PointError(first_error);
  if (stopRequested()) {
    std::vector<PointResult> kept;
    for (std::size_t k = 0; k < results.size(); ++k) {
      if (finished[k]) kept.push_back(std::move(results[k]));
    }
    return kept;
  }
  return results;
}

}  // namespace aerobull::scenarios::sweep
