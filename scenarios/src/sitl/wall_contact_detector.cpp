#include "aerobull/scenarios/sitl/wall_contact_detector.hpp"

#include <cmath>
#include <stdexcept>

#include "aerobull/scenarios/reference_generator.hpp"

namespace aerobull::scenarios::sitl {

WallContactDetector::WallContactDetector(const sim::WallPose& wall, double ee_reach_m)
    : push_dir_W_(pushDirection_W(wall)),
      // the wall plane passes through the pivot line (as ReferenceGenerator takes it)
      on_wall_W_(wall.distance_m, 0.0, wall.pivot_height_m),
      ee_reach_m_(ee_reach_m) {
  if (!(std::isfinite(ee_reach_m) && ee_reach_m > 0.0)) {
    throw std::invalid_argument("wall contact detector: the EE reach must be > 0 m");
  }
}

double WallContactDetector::tipGap_m(const controller::State& state) const {
  const Eigen::Vector3d tip_W = state.p_WB_W + state.R_WB * Eigen::Vector3d(ee_reach_m_, 0, 0);
  return (on_wall_W_ - tip_W).dot(push_dir_W_);
}

}  // namespace aerobull::scenarios::sitl
