// Thrust the real rotors lose against the paper's isolated-rotor law T = k_t Omega^2, which the
// controller's allocation assumes (models/MODEL_CARD.md, "Fidelity options"):
//  - coaxial interference: the lower rotor of each coaxial pair works in the upper one's wake
//    and gives less thrust at the same speed;
//  - the shifting-mass plate in the back rotors' inflow: the part of a tilted back disc that the
//    plate's footprint shadows, seen along the rotor axis from upstream, gives less thrust.
//    Where the plate sits (l) and how far the rotors tilt (alpha) set the shadow, so this is the
//    one thrust effect that depends on the CoM displacement.
// The drag torque follows the thrust (the MJCF gear couples them: k_b / k_t per newton).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <limits>

#include "aerobull/controller/types.hpp"

namespace aerobull::sim {

struct RotorThrustLossParams {
  /// Thrust of each lower rotor over that of an isolated rotor at the same speed; 1 is off.
  /// Bounds and source: plant_option_bounds.hpp, MODEL_CARD.md.
  double coaxial_lower_thrust_ratio = 1.0;
  /// Fraction of the shadowed disc area's thrust the plate takes away: the back rotor's thrust
  /// is k_t Omega^2 (1 - plate_inflow_loss * shadowed fraction of its disc); 0 is off.
  double plate_inflow_loss = 0.0;
  /// The plate's width along y_B [m]; NaN takes the model's (geom `crash_plate`, 0.12 m).
  double plate_width_m = std::numeric_limits<double>::quiet_NaN();

  bool enabled() const { return coaxial_lower_thrust_ratio != 1.0 || plate_inflow_loss != 0.0; }
};

/// An axis-aligned rectangle [u0, u1] x [v0, v1] in a rotor disc's plane [m].
struct DiscPlaneRect {
  double u0 = 0.0, u1 = 0.0, v0 = 0.0, v1 = 0.0;
};

/// Area of the disc of radius `radius_m` centred at the origin inside `rect`, over the disc's
/// area (0..1). Exact: the chord length integrated in closed form.
double discFractionInside(double radius_m, const DiscPlaneRect& rect);

/// The plate's top face as it shadows a back disc: projected along the rotor axis `axis_B`
/// (unit, base frame, pointing upstream: the thrust direction) onto the disc plane through
/// `centre_B`, only its part upstream of that plane; u along v_hat x axis, v along y_B.
/// `plate_centre_B` is the top face's centre, `half_length_m` / `half_width_m` its half sizes
/// along x_B / y_B. The axis must lie in the x-z plane of the base (the hinge is about y_B).
DiscPlaneRect plateShadowOnDisc(const Eigen::Vector3d& centre_B, const Eigen::Vector3d& axis_B,
                                const Eigen::Vector3d& plate_centre_B, double half_length_m,
                                double half_width_m);

/// Per-rotor thrust factors of the current configuration of `d` (site frames, plate position).
class RotorThrustLosses {
 public:
  /// Looks up the rotor sites, the plate body and its crash box; throws SimulationError if the
  /// model lacks them, std::invalid_argument for parameters outside their bounds.
  void configure(const mjModel* m, const RotorThrustLossParams& params);
  /// Recomputes the factors from `d` (after mj_forward or mj_step: site frames current).
  void update(const mjModel* m, const mjData* d);
  /// T_i / (k_t Omega_i^2) for rotor index i-1 (1 everywhere when off).
  const controller::RotorArray& factors() const { return factors_; }
  /// Shadowed fraction of each back disc (index i-1; 0 for the front rotors).
  const controller::RotorArray& shadowFractions() const { return shadow_; }

 private:
  RotorThrustLossParams params_;
  int site_[controller::kNumRotors] = {};
  int base_body_ = -1;
  int plate_geom_ = -1;
  double half_length_m_ = 0.0, half_width_m_ = 0.0, half_height_m_ = 0.0;
  controller::RotorArray factors_ = {1, 1, 1, 1, 1, 1, 1, 1};
  controller::RotorArray shadow_ = {};
};

/// Radius of the propeller discs [m]: 9 in propellers (paper's parts table: Aeronaut CAM 9x5).
inline constexpr double kPropRadius_m = 0.1143;

/// Rotors 5-8 are the lower ones of the coaxial pairs (1, 6), (2, 7), (3, 8), (4, 5): assumed
/// (the paper numbers the upper ring first); each lower pair member has the opposite drag sign of
/// the other lower rotor on its side, so the choice changes no net torque.
inline constexpr bool isLowerRotor(int rotor_1based) { return rotor_1based >= 5; }
/// The tiltable back rotors 3, 4, 5, 8 (paper).
inline constexpr bool isBackRotor(int rotor_1based) {
  return rotor_1based == 3 || rotor_1based == 4 || rotor_1based == 5 || rotor_1based == 8;
}

}  // namespace aerobull::sim
