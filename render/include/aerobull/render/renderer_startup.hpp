// Building a renderer is the one long call of a video run that nothing can interrupt: MuJoCo's
// GL context and llvmpipe's shaders take 1-2.5 s on this machine (more on a loaded one), its
// first frame another 0.4-0.6 s of shader compilation. So it runs on a worker thread, with one
// warm-up frame, while the caller waits and watches its stop flag: a SIGINT during the start-up
// ends the run within 20 ms instead of after it.
#pragma once

#include <mujoco/mujoco.h>

#include <atomic>
#include <memory>

#include "aerobull/render/error.hpp"
#include "aerobull/render/offscreen_renderer.hpp"

namespace aerobull::render {

/// The stop flag was raised while a renderer was being built (startRenderer).
class RenderStartupInterrupted : public RenderError {
 public:
  RenderStartupInterrupted();
};

/// An OffscreenRenderer for `m` built on a worker thread from a copy of `m` (so the caller may
/// free its model at once), with one frame of the model's reference pose rendered and dropped,
/// then handed to the caller with its GL context released (render() makes it current on the
/// calling thread). Frames it renders afterwards are the ones it would have rendered without
/// the warm-up.
/// Once `*stop` is true (checked every 20 ms) it throws RenderStartupInterrupted and abandons
/// the worker, which frees what it built when its current GL call returns; until then
/// renderStartupsAbandoned() counts it.
/// @throws RenderError and std::exception as OffscreenRenderer's constructor.
std::unique_ptr<OffscreenRenderer> startRenderer(const mjModel* m, const RenderSettings& settings,
                                                 const std::atomic<bool>* stop);

/// Abandoned start-ups still running inside Mesa. A process that ends while one is must end
/// with std::_Exit: the exit handlers (Mesa's, the C++ statics) would race that thread.
int renderStartupsAbandoned();

}  // namespace aerobull::render
