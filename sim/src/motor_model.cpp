#include "aerobull/sim/motor_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aerobull::sim {

void MotorModel::configure(const MotorModelParams& params, double omega_min_rad_s,
                           double omega_max_rad_s, double dt_s) {
  if (!(dt_s > 0.0) || !(omega_min_rad_s >= 0.0) || !(omega_max_rad_s >= omega_min_rad_s)) {
    throw std::invalid_argument("MotorModel: need dt > 0 and 0 <= Omega_min <= Omega_max");
  }
  if (params.lag_enabled && (!(params.tau_up_s > 0.0) || !(params.tau_down_s > 0.0))) {
    throw std::invalid_argument("MotorModel: motor time constants must be > 0 s");
  }
  params_ = params;
  omega_min_rad_s_ = omega_min_rad_s;
  omega_max_rad_s_ = omega_max_rad_s;
  speed_limit_rad_s_ = omega_max_rad_s;
  // exact zero-order-hold discretisation of dOmega/dt = (Omega* - Omega) / tau
  up_factor_ = params.lag_enabled ? -std::expm1(-dt_s / params.tau_up_s) : 1.0;
  down_factor_ = params.lag_enabled ? -std::expm1(-dt_s / params.tau_down_s) : 1.0;
}

void MotorModel::setSpeedLimitScale(double scale) {
  if (!(scale > 0.0 && scale <= 1.0)) {
    throw std::invalid_argument("MotorModel: speed limit scale must be in (0, 1]");
  }
  speed_limit_rad_s_ = omega_max_rad_s_ * scale;
}

double MotorModel::clamp(double omega_rad_s) const {
  if (!params_.clamp_enabled) return std::max(omega_rad_s, 0.0);
  return std::clamp(omega_rad_s, std::min(omega_min_rad_s_, speed_limit_rad_s_),
                    speed_limit_rad_s_);
}

void MotorModel::reset(const controller::RotorArray& omega_rad_s) {
  for (int i = 0; i < controller::kNumRotors; ++i) omega_rad_s_[i] = clamp(omega_rad_s[i]);
}

void MotorModel::step(const controller::RotorArray& command_rad_s) {
  for (int i = 0; i < controller::kNumRotors; ++i) {
    const double target = clamp(command_rad_s[i]);
    const double error = target - omega_rad_s_[i];
    omega_rad_s_[i] += (error >= 0.0 ? up_factor_ : down_factor_) * error;
  }
}

}  // namespace aerobull::sim
