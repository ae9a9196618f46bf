// startRenderer: a renderer built on a worker thread renders on the caller's thread exactly what
// one built there renders, the caller's model may be freed at once, and a raised stop flag ends
// the wait at once, the abandoned worker freeing what it built.
#include "aerobull/render/renderer_startup.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "../common/tolerances.hpp"
#include "aerobull/render/offscreen_renderer.hpp"
#include "aerobull/render/overlays.hpp"
#include "render_test_support.hpp"

namespace aerobull::render {
namespace {

RenderSettings smallSettings() {
  RenderSettings s;
  s.width = 160;
  s.height = 120;
  s.camera = CameraSpec::named("side");
  s.multisamples = 0;
  return s;
}

TEST(RendererStartup, RendersOnTheCallersThreadWhatADirectRendererRenders) {
  auto sim = test::loadSim(test::kSliderSceneXml);
  ASSERT_TRUE(sim);
  test::stepSliderTo(*sim, 0.5);
  const Overlay panel = makeScenarioOverlay("push", 0.6, 0.1, 12.5);
  OffscreenRenderer direct(sim->m, smallSettings());
  const Image expected = direct.render(sim->m, sim->d, &panel);
  std::unique_ptr<OffscreenRenderer> started;
  {
    // built from a model the caller frees before the renderer's first frame
    auto other = test::loadSim(test::kSliderSceneXml);
    ASSERT_TRUE(other);
    started = startRenderer(other->m, smallSettings(), nullptr);
  }
  const Image got = started->render(sim->m, sim->d, &panel);
  EXPECT_EQ(got.rgb, expected.rgb);  // llvmpipe is deterministic: the same bytes
}

TEST(RendererStartup, ARaisedStopEndsTheWaitAndTheWorkerCleansUp) {
  auto sim = test::loadSim(test::kSliderSceneXml);
  ASSERT_TRUE(sim);
  const std::atomic<bool> stop{true};
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THROW(startRenderer(sim->m, smallSettings(), &stop), RenderStartupInterrupted);
  const double waited_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(waited_s, test::kAbandonedStartupWait_s);
  // the call returned while the worker still builds: it did not wait for the start-up
  EXPECT_EQ(renderStartupsAbandoned(), 1);
  // the worker finishes its start-up by itself (its own model copy: `sim` may go first)
  sim.reset();
  const auto give_up =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(test::kAbandonedWorkerEnd_s);
  while (renderStartupsAbandoned() > 0 && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(renderStartupsAbandoned(), 0);
}

}  // namespace
}  // namespace aerobull::render
