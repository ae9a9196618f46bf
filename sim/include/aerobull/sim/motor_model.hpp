// Rotor speed dynamics: first-order lag from the commanded to the actual speed, with separate
// spin-up and spin-down time constants, and the speed range of the ESC/motor/prop.
#pragma once

#include "aerobull/controller/types.hpp"

namespace aerobull::sim {

/// Motor/ESC/propeller parameters (MODEL_CARD.md, "actuator models").
struct MotorModelParams {
  /// First-order lag on Omega on/off. Off: Omega follows the command within one physics step.
  bool lag_enabled = true;
  /// Spin-up time constant [s]. Assumed 30 ms: typical of a ~2826-size outrunner (Turnigy D2826)
  /// with a 9x5 in propeller on a 4S pack (published step tests of 9-10 in props: 25-50 ms); no
  /// measurement of the paper's propulsion system is published.
  double tau_up_s = 0.030;
  /// Spin-down time constant [s]. Assumed 45 ms, 1.5x tau_up: spin-down is braked by the
  /// propeller's drag torque only unless the ESC brakes actively, so it is slower.
  double tau_down_s = 0.045;
  /// Omega clamped to [Omega_min, Omega_max] on/off (the limits come from the rotor parameters).
  bool clamp_enabled = true;
};

/// Eight rotors' speeds Omega_i [rad/s]. Exact discretisation of the first-order lag, so the
/// response does not depend on the physics step. No heap allocation.
class MotorModel {
 public:
  /// Precomputes the per-step lag factors. dt_s > 0 is the physics step [s];
  /// 0 <= omega_min <= omega_max [rad/s]. Throws std::invalid_argument otherwise.
  void configure(const MotorModelParams& params, double omega_min_rad_s, double omega_max_rad_s,
                 double dt_s);

  /// Sets every rotor's speed (clamped when clamping is on).
  void reset(const controller::RotorArray& omega_rad_s);

  /// Advances one physics step toward the commanded speeds (must be finite; the plant maps NaN
  /// before calling). Commands outside [Omega_min, Omega_max] are clamped when clamping is on.
  void step(const controller::RotorArray& command_rad_s);

  /// Scales the top speed from the next step on (battery sag: battery_model.hpp); 1 after
  /// configure(). Must be in (0, 1].
  void setSpeedLimitScale(double scale);

  const controller::RotorArray& speeds_rad_s() const { return omega_rad_s_; }
  double omegaMin_rad_s() const { return omega_min_rad_s_; }
  /// The nominal top speed (configure()); speedLimit_rad_s() is the one in force.
  double omegaMax_rad_s() const { return omega_max_rad_s_; }
  double speedLimit_rad_s() const { return speed_limit_rad_s_; }
  const MotorModelParams& params() const { return params_; }

 private:
  double clamp(double omega_rad_s) const;

  MotorModelParams params_;
  double omega_min_rad_s_ = 0.0;
  double omega_max_rad_s_ = 0.0;
  double speed_limit_rad_s_ = 0.0;  ///< omega_max times the limit scale
  double up_factor_ = 1.0;          ///< 1 - exp(-dt / tau_up)
  double down_factor_ = 1.0;        ///< 1 - exp(-dt / tau_down)
  controller::RotorArray omega_rad_s_{};
};

}  // namespace aerobull::sim
