// What the pose estimate delivers to the controller: the true state of O_B delayed and with
// white Gaussian noise, as a motion-capture + flight-controller estimator would (mocap pose at
// a few ms latency, gyro-based angular velocity with less). Seeded, deterministic, no clocks.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "aerobull/controller/types.hpp"
#include "aerobull/sim/plant_option_bounds.hpp"

namespace aerobull::sim {

/// Estimator model parameters (MODEL_CARD.md, "estimator model"). Noise values are standard
/// deviations of independent white noise per control-period sample and per axis.
struct EstimatorParams {
  bool noise_enabled = true;
  bool latency_enabled = true;
  /// Delay of position, attitude and linear velocity [s]. Assumed 10 ms: mocap exposure and
  /// processing (~3-5 ms), ROS 2 / uXRCE-DDS transport (~2-3 ms) and the EKF's output (~2 ms).
  double pose_latency_s = 0.010;
  /// Delay of the angular velocity [s]. Assumed 4 ms: gyro rates come from the flight
  /// controller's IMU through uXRCE-DDS, without the mocap path.
  double angular_velocity_latency_s = 0.004;
  /// Position noise [m] per axis. Assumed 0.5 mm (typical lab mocap: 0.1-1 mm).
  double position_noise_m = 0.0005;
  /// Attitude noise [rad] per body axis, applied as R_WB Exp([n]x). Assumed 0.0017 rad (0.1 deg).
  double attitude_noise_rad = 0.0017;
  /// Linear-velocity noise [m/s] per world axis. Assumed 0.01 m/s (differentiated mocap / EKF).
  double velocity_noise_m_s = 0.01;
  /// Angular-velocity noise [rad/s] per body axis. Assumed 0.005 rad/s (filtered MEMS gyro).
  double angular_velocity_noise_rad_s = 0.005;
  /// Seed of the noise sequence; the same seed gives the same sequence.
  std::uint64_t seed = 1;

  /// Off (shipped): position and linear velocity are the true ones, delayed, with white noise.
  /// On: as a motion-capture system delivers them. The pose is sampled at mocap_rate_Hz (held in
  /// between, position noise added to each sample), the linear velocity is the difference of
  /// successive samples through a first-order low-pass at velocity_filter_cutoff_Hz (what a
  /// mocap driver or a vision-fed EKF without IMU fusion gives), both then delayed by the pose
  /// latency; velocity_noise_m_s is not added (the noise comes from the differenced samples).
  /// The angular velocity stays the gyro's. Source: assumed, see MODEL_CARD "estimator model".
  bool mocap_velocity = false;
  /// Motion-capture rate [Hz]; bounds [100, 240] (OptiTrack systems of the paper's kind).
  double mocap_rate_Hz = 120.0;
  /// Cut-off of the velocity low-pass [Hz]; bounds [5, 60]: below 5 Hz the velocity lags the
  /// 1-2 Hz vehicle modes by more than 20 deg, above 60 Hz differenced 0.5 mm noise at 120 Hz
  /// exceeds 0.1 m/s.
  double velocity_filter_cutoff_Hz = 20.0;
};

/// Standard deviation [m/s] of the linear-velocity estimate's noise per world axis. The delayed
/// true velocity: velocity_noise_m_s. The mocap path: white position noise sigma_p sampled at
/// f = mocap_rate_Hz, differenced and low-passed with a = exp(-2 pi f_c / f), whose variance sums
/// the squared weights (1 - a)^2 and (1 - a)^4 a^(2 j) (j >= 0) of the noise samples:
/// sigma_p f (1 - a) sqrt(2 / (1 + a)) (0.047 m/s at 0.5 mm, 120 Hz, 20 Hz). The noise the
/// sensors have, whether or not noise_enabled adds it to a run.
double velocityNoiseStd_m_s(const EstimatorParams& params);

/// Keeps the recent true states in a fixed ring buffer at the physics rate and returns the
/// delayed, noisy estimate. Latencies are rounded to whole physics steps. The ring buffer is
/// sized in configure(); push() and estimate() do not allocate.
class EstimatorModel {
 public:
  /// dt_s > 0 [s] is the physics step; latencies must be >= 0, noise values >= 0 (throws
  /// std::invalid_argument otherwise).
  void configure(const EstimatorParams& params, double dt_s);

  /// Fills the history with `state` (the vehicle at rest before t = 0) and restarts the noise
  /// sequence from `seed`.
  void reset(const controller::State& state, std::uint64_t seed);

  /// Records the true state after one physics step (and takes a mocap sample when one is due).
  void push(const controller::State& state);

  /// The estimate now: pose and linear velocity from pose_latency ago, angular velocity from
  /// angular_velocity_latency ago, noise added; plate position and tilt are the servos' own
  /// position feedback (no delay, no noise) passed in [m], [rad].
  controller::State estimate(double plate_position_m, double tilt_rad);

  /// The recorded true state `steps_back` physics steps ago (0: the newest, pushed after the
  /// last physics step), 0 <= steps_back < historySize(). The mutable form is for a
  /// linearization that perturbs a snapshot's delayed samples.
  const controller::State& history(int steps_back) const { return delayed(steps_back); }
  controller::State& history(int steps_back) {
    const int size = static_cast<int>(history_.size());
    return history_[static_cast<std::size_t>((head_ - steps_back + size) % size)];
  }
  int historySize() const { return static_cast<int>(history_.size()); }
  /// Noise on or off from the next estimate() on.
  void setNoiseEnabled(bool enabled) { params_.noise_enabled = enabled; }

  int poseDelaySteps() const { return pose_delay_steps_; }
  int angularVelocityDelaySteps() const { return rate_delay_steps_; }
  const EstimatorParams& params() const { return params_; }

 private:
  const controller::State& delayed(int steps) const;
  double gaussian();
  /// The pose and velocity the mocap path delivers now, with the true angular velocity.
  controller::State mocapMeasurement(const controller::State& truth);

  EstimatorParams params_;
  int pose_delay_steps_ = 0;
  int rate_delay_steps_ = 0;
  std::vector<controller::State> history_;  ///< ring buffer, newest at head_
  int head_ = 0;
  std::mt19937_64 rng_;
  // Box-Muller gives two normals per draw; the second waits here. Written by hand rather than
  // std::normal_distribution so the sequence is the same with every standard library.
  double spare_normal_ = 0.0;
  bool has_spare_normal_ = false;

  // mocap path (mocap_velocity on): physics steps since reset, the last sample and the filter
  double dt_s_ = 0.0;
  long long step_ = 0;
  long long last_sample_step_ = 0;
  long long samples_taken_ = 0;
  controller::State sample_;  ///< last mocap sample (noisy position), held between samples
  Eigen::Vector3d v_filtered_W_ = Eigen::Vector3d::Zero();
};

}  // namespace aerobull::sim
