// How the companion computer learns that the EE touched the wall, the way the vehicle would:
// from the pose estimate (PX4's odometry, fed by the motion-capture system) and the wall's pose
// (known to the lab: the scenario's `wall`, on the vehicle a motion-capture-tracked surface),
// not from the simulator. The EE tip is ee_reach ahead of O_B along x_B (the spring at rest);
// it touches once it reaches the wall plane. The in-process runs latch on the plant's contact
// force instead (FailureMonitor::touches); both then hang the push setpoints on the estimated
// O_B (ReferenceGenerator::onContact), so they differ only by when the touch is seen: the
// force rule takes the estimate at the true touch, which lags it by the estimate's latency
// times the approach speed (~1 cm in Case 1); this rule takes it once the estimate itself shows
// the touch, within a cycle of the true O_B (README "DDS link").
#pragma once

#include <Eigen/Core>

#include "aerobull/controller/types.hpp"
#include "aerobull/sim/wall_pose.hpp"

namespace aerobull::scenarios::sitl {

class WallContactDetector {
 public:
  /// ee_reach_m: distance from O_B to the EE tip along x_B with the spring at rest [m] (> 0).
  /// Throws std::invalid_argument for a reach that is not positive and finite.
  WallContactDetector(const sim::WallPose& wall, double ee_reach_m);

  /// Distance of the EE tip from the wall plane along the push direction [m]: > 0 short of the
  /// wall, <= 0 at or behind it.
  double tipGap_m(const controller::State& state) const;
  /// The tip has reached the wall plane.
  bool touches(const controller::State& state) const { return tipGap_m(state) <= 0.0; }

 private:
  Eigen::Vector3d push_dir_W_;
  Eigen::Vector3d on_wall_W_;
  double ee_reach_m_;
};

}  // namespace aerobull::scenarios::sitl
