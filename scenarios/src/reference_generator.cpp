#include "aerobull/scenarios/reference_generator.hpp"

#include <cmath>

namespace aerobull::scenarios {

Eigen::Vector3d pushDirection_W(const sim::WallPose& wall) {
  return {std::cos(wall.inclination_rad), 0.0, -std::sin(wall.inclination_rad)};
}

ReferenceGenerator::ReferenceGenerator(const Scenario& scenario, double ee_reach_m)
    : scenario_(scenario), ee_reach_m_(ee_reach_m), push_dir_W_(pushDirection_W(scenario.wall)) {}

void ReferenceGenerator::onContact(const Eigen::Vector3d& p_WB_W) {
  if (!contact_point_W_) contact_point_W_ = p_WB_W;
}

Eigen::Vector3d ReferenceGenerator::expectedContactPoint(int index) const {
  // start from the last absolute waypoint before this phase (or the initial position)
  Eigen::Vector3d from = scenario_.initial.position_W_m;
  for (int i = 0; i < index; ++i) {
    const Phase& p = scenario_.phases[static_cast<std::size_t>(i)];
    if (p.waypoint_W_m) from = *p.waypoint_W_m;
  }
  // wall plane through the pivot with normal push_dir; move along push_dir until the EE tip
  // (ee_reach ahead of O_B) lies on it
  const Eigen::Vector3d on_wall(scenario_.wall.distance_m, 0.0, scenario_.wall.pivot_height_m);
  const double gap = (on_wall - from).dot(push_dir_W_) - ee_reach_m_;
  return from + gap * push_dir_W_;
}

controller::Reference ReferenceGenerator::reference(int index) const {
  const Phase& phase = scenario_.phases.at(static_cast<std::size_t>(index));
  controller::Reference ref;
  if (phase.waypoint_W_m) {
    ref.p_W = *phase.waypoint_W_m;
  } else {
    const Eigen::Vector3d base = contact_point_W_ ? *contact_point_W_ : expectedContactPoint(index);
    ref.p_W = base + *phase.delta_p_m * push_dir_W_;
  }
  ref.pitch_rad = phase.pitch_rad;
  ref.yaw_rad = phase.yaw_rad;
  ref.plate_position_m = phase.plate_m;
  return ref;
}

}  // namespace aerobull::scenarios
