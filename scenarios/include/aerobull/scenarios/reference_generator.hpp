// Turns the scenario's phases into controller references, latching the contact point.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "aerobull/controller/types.hpp"
#include "aerobull/scenarios/scenario.hpp"

namespace aerobull::scenarios {

/// Unit vector from the vehicle into the wall (the push direction), for a wall inclined by
/// inclination_rad about world y (> 0: the top leans away): [cos, 0, -sin].
Eigen::Vector3d pushDirection_W(const sim::WallPose& wall);

class ReferenceGenerator {
 public:
  /// ee_reach_m: distance from O_B to the EE tip along x_B with the EE spring at rest [m].
  ReferenceGenerator(const Scenario& scenario, double ee_reach_m);

  /// Reference for phase `index`. A push phase's setpoint is delta_p behind the contact point
  /// along the push direction; until the EE has touched, the contact point is where O_B would
  /// be at touch (the wall plane minus the EE reach, at the previous setpoint's height).
  controller::Reference reference(int index) const;

  /// Latches the contact point the first time the EE touches; p_WB_W is the estimated O_B.
  void onContact(const Eigen::Vector3d& p_WB_W);
  const std::optional<Eigen::Vector3d>& contactPoint() const { return contact_point_W_; }

 private:
  Eigen::Vector3d expectedContactPoint(int index) const;

  const Scenario& scenario_;
  double ee_reach_m_;
  Eigen::Vector3d push_dir_W_;
  std::optional<Eigen::Vector3d> contact_point_W_;
};

}  // namespace aerobull::scenarios
