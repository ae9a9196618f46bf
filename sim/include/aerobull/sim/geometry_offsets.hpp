// Offsets of the vehicle's force application points from where the paper's model (and the
// controller) puts them.
//
// The shipped MJCF puts every point the paper's model uses at z_B = 0: the EE tip, the hinge of
// the back rotors (and so their thrust points), the CoMs. The real vehicle cannot have that: the
// guiding frame and its EE sit on the airframe, the hinge tube sits where the back arms are.
// With the EE tip at height h_tip and the back thrust points at h_hinge, the push P makes a
// pitch moment P (h_tip - h_hinge) about the CoM that the controller does not model (the
// paper's H(alpha) has every rotor in the plane of the CoM): the back rotors must rise and the
// front ones fall with P, and at l = 0 nothing but the attitude loop's integral term balances it.
// A back thrust point off the hinge axis (the motors mounted ahead of or behind the tube) makes
// the thrust load the hinge, T e, which the tilt servo must hold (tilt_drive_model.hpp).
#pragma once

#include <mujoco/mujoco.h>

#include "aerobull/sim/plant_option_bounds.hpp"

namespace aerobull::sim {

/// Heights [m] along z_B of points the controller assumes at z_B = 0. Defaults: the shipped
/// model (every offset zero).
struct GeometryOffsets {
  /// EE contact point (the `ee` body, which carries the tip) above the CoM plane [m].
  double ee_tip_height_m = 0.0;
  /// The tilt hinge axis, and with it the back rotors' thrust points, above the CoM plane [m].
  double hinge_height_m = 0.0;
  /// The back rotors' thrust points along x of the tilt frame, off the hinge axis [m]
  /// (+ toward the wall at zero tilt): the hinge then carries T e.
  double back_thrust_offset_m = 0.0;

  bool isZero() const {
    return ee_tip_height_m == 0.0 && hinge_height_m == 0.0 && back_thrust_offset_m == 0.0;
  }
};

/// Moves the `ee` and `tilt_frame` bodies of `m` to the given heights and the back rotor sites
/// by the thrust offset, and shifts the base's CoM down by the moved masses' first moment, so
/// that the system CoM stays at O_B (the frame the controller and the MODEL_CARD's mass layout
/// rely on). Then recomputes the model's constants (mj_setConst). Throws std::invalid_argument
/// for an offset outside its bound (plant_option_bounds.hpp) or not finite, SimulationError for a
/// model without the bodies or sites.
void applyGeometryOffsets(mjModel* m, mjData* d, const GeometryOffsets& offsets);

}  // namespace aerobull::sim
