// Runs sweep points on a pool of worker threads. Each point is a full runScenario() inside one
// worker: its own plant (mjModel + mjData), controller and estimator, never shared, and its
// seed fixed by the grid (pointSeed), so results do not depend on the job count or the order.
#pragma once

#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "aerobull/scenarios/sweep/grid.hpp"
#include "aerobull/scenarios/sweep/sweep_progress.hpp"
#include "aerobull/scenarios/sweep/sweep_result.hpp"

namespace aerobull::scenarios::sweep {

/// A point that could not run at all (model, simulator setup): names the point.
class PointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The grid's scene compiled once: workers load its binary copy (MJB) instead of each
/// re-parsing the MJCF, which is faster and keeps MuJoCo's XML parser (process-global state)
/// out of the worker threads. Removes its temporary folder when destroyed.
class CompiledScene {
 public:
  /// Throws sim::ModelLoadError (one line naming the file) when the scene does not compile.
  explicit CompiledScene(const std::string& scene_path);
  ~CompiledScene();
  CompiledScene(const CompiledScene&) = delete;
  CompiledScene& operator=(const CompiledScene&) = delete;

  const std::string& mjbPath() const { return mjb_path_; }
  /// FNV-1a of the compiled model (the MJB bytes).
  const std::string& hash() const { return hash_; }

 private:
  std::string dir_, mjb_path_, hash_;
};

/// "point 17 (delta_p_m=0.6, l_m=0.12)": how messages name a point.
std::string describePoint(const SweepPoint& point);

/// What a caller may add to a pool run (an interruptible, resumable sweep).
struct PoolHooks {
  /// Polled by each point's run after every step and by the pool before every point (a signal
  /// handler sets it): once true the pool stops and the points still running are dropped.
  const std::atomic<bool>* stop = nullptr;
  /// Called on the worker's thread as soon as a point has finished (several threads may be in
  /// it at once): writes the point's record. What it throws fails the point.
  std::function<void(const PointResult&)> finished;
};

/// Runs grid.points[i] for each i of `indices` on `jobs` threads (>= 1) and returns their
/// results in the order of `indices`; when hooks.stop ended the pool early, only the points
/// that finished (still in that order). Throws PointError (naming the point) when a point
/// could not run; unstable points are results, not errors.
std::vector<PointResult> runPoints(const Grid& grid, const CompiledScene& scene,
                                   const std::vector<int>& indices, int jobs,
                                   SweepProgress& progress, const PoolHooks& hooks = {});

}  // namespace aerobull::scenarios::sweep
