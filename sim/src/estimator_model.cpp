#include "aerobull/sim/estimator_model.hpp"
#include "aerobull/controller/angles.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aerobull::sim {
namespace {

using controller::kPi;
// 53 random mantissa bits -> uniform in (0, 1]: never 0, so log() in Box-Muller stays finite.
constexpr double kTwoPow53 = 9007199254740992.0;

int delaySteps(double latency_s, double dt_s, bool enabled) {
  return enabled ? static_cast<int>(std::lround(latency_s / dt_s)) : 0;
}

}  // namespace

void EstimatorModel::configure(const EstimatorParams& params, double dt_s) {
  const bool ok = dt_s > 0.0 && params.pose_latency_s >= 0.0 &&
                  params.angular_velocity_latency_s >= 0.0 && params.position_noise_m >= 0.0 &&
                  params.attitude_noise_rad >= 0.0 && params.velocity_noise_m_s >= 0.0 &&
                  params.angular_velocity_noise_rad_s >= 0.0;
  if (!ok) {
    throw std::invalid_argument("EstimatorModel: need dt > 0 and latencies, noise levels >= 0");
  }
  if (params.mocap_velocity &&
      !(params.mocap_rate_Hz >= bounds::kMinMocapRate_Hz &&
        params.mocap_rate_Hz <= bounds::kMaxMocapRate_Hz &&
        params.velocity_filter_cutoff_Hz >= bounds::kMinVelocityCutoff_Hz &&
        params.velocity_filter_cutoff_Hz <= bounds::kMaxVelocityCutoff_Hz)) {
    throw std::invalid_argument(
        "EstimatorModel: mocap rate must be in [100, 240] Hz and the velocity cut-off in [5, 60] "
        "Hz");
  }
  params_ = params;
  dt_s_ = dt_s;
  pose_delay_steps_ = delaySteps(params.pose_latency_s, dt_s, params.latency_enabled);
  rate_delay_steps_ = delaySteps(params.angular_velocity_latency_s, dt_s, params.latency_enabled);
  history_.assign(static_cast<std::size_t>(std::max(pose_delay_steps_, rate_delay_steps_) + 1),
                  controller::State{});
  head_ = 0;
}

void EstimatorModel::reset(const controller::State& state, std::uint64_t seed) {
  std::fill(history_.begin(), history_.end(), state);
  head_ = 0;
  rng_.seed(seed);
  has_spare_normal_ = false;
  step_ = 0;
  last_sample_step_ = 0;
  samples_taken_ = 1;
  sample_ = state;
  v_filtered_W_ = state.v_WB_W;
}

double velocityNoiseStd_m_s(const EstimatorParams& params) {
  if (!params.mocap_velocity) return params.velocity_noise_m_s;
  const double f_Hz = params.mocap_rate_Hz;
  const double a = std::exp(-2.0 * kPi * params.velocity_filter_cutoff_Hz / f_Hz);
  return params.position_noise_m * f_Hz * (1.0 - a) * std::sqrt(2.0 / (1.0 + a));
}

void EstimatorModel::push(const controller::State& state) {
  head_ = (head_ + 1) % static_cast<int>(history_.size());
  history_[static_cast<std::size_t>(head_)] =
      params_.mocap_velocity ? mocapMeasurement(state) : state;
}

controller::State EstimatorModel::mocapMeasurement(const controller::State& truth) {
  // a sample is due when the mocap clock (samples at n / rate since reset) passes a physics step;
  // the difference uses the true spacing of the physics steps it fell on
  ++step_;
  const double t_s = static_cast<double>(step_) * dt_s_;
  if (t_s * params_.mocap_rate_Hz >= static_cast<double>(samples_taken_)) {
    ++samples_taken_;
    Eigen::Vector3d n_p;
    for (int i = 0; i < 3; ++i) n_p[i] = gaussian();
    const Eigen::Vector3d p_sample =
        truth.p_WB_W + (params_.noise_enabled ? params_.position_noise_m : 0.0) * n_p;
    const double spacing_s = static_cast<double>(step_ - last_sample_step_) * dt_s_;
    const Eigen::Vector3d v_difference = (p_sample - sample_.p_WB_W) / spacing_s;
    // first-order low-pass, exact for a step held over the sample spacing
    const double blend = 1.0 - std::exp(-2.0 * kPi * params_.velocity_filter_cutoff_Hz * spacing_s);
    v_filtered_W_ += blend * (v_difference - v_filtered_W_);
    sample_.p_WB_W = p_sample;
    sample_.R_WB = truth.R_WB;
    last_sample_step_ = step_;
  }
  controller::State out = sample_;
  out.v_WB_W = v_filtered_W_;
  out.w_B = truth.w_B;
  out.plate_position_m = truth.plate_position_m;
  out.tilt_rad = truth.tilt_rad;
  return out;
}

const controller::State& EstimatorModel::delayed(int steps) const {
  const int size = static_cast<int>(history_.size());
  return history_[static_cast<std::size_t>((head_ - steps + size) % size)];
}

double EstimatorModel::gaussian() {
  if (has_spare_normal_) {
    has_spare_normal_ = false;
    return spare_normal_;
  }
  const double u1 = (static_cast<double>(rng_() >> 11) + 1.0) / kTwoPow53;
  const double u2 = static_cast<double>(rng_() >> 11) / kTwoPow53;
  const double radius = std::sqrt(-2.0 * std::log(u1));
  spare_normal_ = radius * std::sin(2.0 * kPi * u2);
  has_spare_normal_ = true;
  return radius * std::cos(2.0 * kPi * u2);
}

controller::State EstimatorModel::estimate(double plate_position_m, double tilt_rad) {
  const controller::State& pose = delayed(pose_delay_steps_);
  const controller::State& rate = delayed(rate_delay_steps_);
  controller::State out;
  out.p_WB_W = pose.p_WB_W;
  out.v_WB_W = pose.v_WB_W;
  out.R_WB = pose.R_WB;
  out.w_B = rate.w_B;
  out.plate_position_m = plate_position_m;
  out.tilt_rad = tilt_rad;
  if (!params_.noise_enabled) return out;

  // draw in a fixed order so the sequence depends on the seed only
  Eigen::Vector3d n_p, n_R, n_v, n_w;
  for (int i = 0; i < 3; ++i) n_p[i] = gaussian();
  for (int i = 0; i < 3; ++i) n_R[i] = gaussian();
  for (int i = 0; i < 3; ++i) n_v[i] = gaussian();
  for (int i = 0; i < 3; ++i) n_w[i] = gaussian();
  // the mocap path's position noise is in its samples, its velocity noise comes from them
  if (!params_.mocap_velocity) {
    out.p_WB_W += params_.position_noise_m * n_p;
    out.v_WB_W += params_.velocity_noise_m_s * n_v;
  }
  out.w_B += params_.angular_velocity_noise_rad_s * n_w;
  // attitude noise as a small body-frame rotation
  const Eigen::Vector3d rotation_vector = params_.attitude_noise_rad * n_R;
  const double angle = rotation_vector.norm();
  if (angle > 0.0) {
    out.R_WB = pose.R_WB * Eigen::AngleAxisd(angle, rotation_vector / angle).toRotationMatrix();
  }
  return out;
}

}  // namespace aerobull::sim
