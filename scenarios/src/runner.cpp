#include "aerobull/scenarios/runner.hpp"
#include "aerobull/controller/angles.hpp"

#include <chrono>
#include <cmath>
#include <vector>

#include "aerobull/controller/controller.hpp"
#include "aerobull/controller/frames.hpp"
#include "aerobull/scenarios/outputs.hpp"
#include "aerobull/scenarios/progress.hpp"
#include "aerobull/scenarios/reference_generator.hpp"
#include "aerobull/sim/mujoco_error.hpp"

namespace aerobull::scenarios {
namespace {

using controller::kRadToDeg;

std::array<double, 3> degrees(const Eigen::Vector3d& v_rad) {
  return {v_rad.x() * kRadToDeg, v_rad.y() * kRadToDeg, v_rad.z() * kRadToDeg};
}

std::string modelHash(const mjModel* m) {
  const int size = mj_sizeModel(m);
  std::vector<unsigned char> buffer(static_cast<std::size_t>(size));
  mj_saveModel(m, nullptr, buffer.data(), size);
  return bytesHash(buffer.data(), buffer.size());
}

bool finite(const controller::State& s) {
  return s.p_WB_W.allFinite() && s.v_WB_W.allFinite() && s.R_WB.allFinite() && s.w_B.allFinite();
}

}  // namespace

sim::PlantConfig plantConfigFor(const Scenario& scenario, std::uint64_t seed) {
  sim::PlantConfig config;
  config.vehicle = scenario.controller.vehicle;  // plant and controller share one vehicle
  config.estimator.seed = seed;
  const PlantOverrides& o = scenario.plant;
  if (o.motor_lag) config.motor.lag_enabled = *o.motor_lag;
  if (o.servo_rate_limits) {
    config.tilt_servo.rate_limit_enabled = *o.servo_rate_limits;
    config.plate_servo.rate_limit_enabled = *o.servo_rate_limits;
  }
  if (o.estimator_noise) config.estimator.noise_enabled = *o.estimator_noise;
  if (o.estimator_latency_s) {
    config.estimator.latency_enabled = *o.estimator_latency_s > 0.0;
    config.estimator.pose_latency_s = *o.estimator_latency_s;
  }
  return config;
}

sim::Plant makePlant(const Scenario& scenario, std::uint64_t seed) {
  return makePlant(scenario, plantConfigFor(scenario, seed));
}

sim::Plant makePlant(const Scenario& scenario, const sim::PlantConfig& config) {
  sim::Plant plant(scenario.scene_path, config);
  plant.setWallPose(
      {scenario.wall.distance_m, scenario.wall.inclination_rad, scenario.wall.pivot_height_m});
  // EE overrides act on the compiled model: the tip's sliding friction, the spring's stiffness
  mjModel* m = plant.mutableModel();
  if (scenario.plant.ee_friction) {
    const int tip = mj_name2id(m, mjOBJ_GEOM, "ee_tip");
    m->geom_friction[3 * tip] = *scenario.plant.ee_friction;
    for (int p = 0; p < m->npair; ++p) {
      if (m->pair_geom1[p] == tip || m->pair_geom2[p] == tip) {
        m->pair_friction[5 * p] = m->pair_friction[5 * p + 1] = *scenario.plant.ee_friction;
      }
    }
  }
  if (scenario.plant.ee_stiffness_N_m) {
    m->jnt_stiffness[mj_name2id(m, mjOBJ_JOINT, "ee_compliance")] =
        *scenario.plant.ee_stiffness_N_m;
  }
  return plant;
}

double eeReach_m(const sim::Plant& plant) {
  const mjModel* m = plant.model();
  const mjData* d = plant.data();
  const int tip = mj_name2id(m, mjOBJ_GEOM, "ee_tip");
  const int base = mj_name2id(m, mjOBJ_BODY, "base");
  const Eigen::Map<const Eigen::Vector3d> tip_W(d->geom_xpos + 3 * tip);
  const Eigen::Map<const Eigen::Vector3d> base_W(d->xpos + 3 * base);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WB(d->xmat + 9 * base);
  // the tip is a sphere: its foremost point is one radius ahead of its centre
  return (R_WB.transpose() * (tip_W - base_W)).x() + m->geom_size[3 * tip];
}

RunResult runScenario(const Scenario& scenario, const RunOptions& options) {
  const std::uint64_t seed = options.seed.value_or(scenario.seed);
  sim::Plant plant = makePlant(scenario, seed);

  sim::InitialState initial;
  initial.p_WB_W = scenario.initial.position_W_m;
  initial.R_WB = controller::rotationFromRollPitchYaw(0.0, 0.0, scenario.initial.yaw_rad);
  initial.plate_position_m = scenario.initial.plate_m;
  plant.reset(initial, seed);

  RunResult result;
  result.model_hash = modelHash(plant.model());
  RunRecord& record = result.record;
  record.samples.reserve(static_cast<std::size_t>(scenario.duration_s() / plant.controlPeriod_s()) +
                         8);

  controller::Controller ctrl(scenario.controller);
  ReferenceGenerator references(scenario, eeReach_m(plant));
  const double dt = plant.controlPeriod_s();
  const double omega_max = plant.maxRotorSpeed_rad_s();
  ProgressLine progress(options.progress, scenario.name, scenario.duration_s());
  const auto wall_start = std::chrono::steady_clock::now();

  double phase_start_s = 0.0;
  for (int k = 0; k < static_cast<int>(scenario.phases.size()); ++k) {
    const Phase& phase = scenario.phases[static_cast<std::size_t>(k)];
    const int steps = static_cast<int>(std::lround(phase.duration_s / dt));
    double off_wall_s = 0.0;
    Failure failure = Failure::kNone;
    for (int n = 0; n < steps && failure == Failure::kNone; ++n) {
      // the vehicle's view: estimated state, the contact it feels
      const controller::State& estimate = plant.state();
      if (plant.eeContact().normal_force_N > options.failure.contact_latch_N) {
        references.onContact(estimate.p_WB_W);
      }
      const controller::Reference ref = references.reference(k);
      const controller::ActuatorCommand cmd = ctrl.update(estimate, ref, dt);
      try {
        plant.step(cmd);
      } catch (const sim::SimulationError& e) {
        failure = Failure::kSimulatorWarning;
        record.failure_detail = e.what();
        break;
      }

      // what happened, from the true state
      const controller::State truth = plant.trueState();
      const sim::EeContact& contact = plant.eeContact();
      const controller::Diagnostics& diag = ctrl.diagnostics();
      Sample s;
      s.time_s = plant.time_s();
      s.phase = k;
      s.position_m = {truth.p_WB_W.x(), truth.p_WB_W.y(), truth.p_WB_W.z()};
      const Eigen::Vector3d rpy = controller::rollPitchYawFromRotation(truth.R_WB);
      s.attitude_deg = degrees(rpy);
      s.attitude_ref_deg = degrees(controller::rollPitchYawFromRotation(diag.R_WB_desired));
      s.attitude_error_deg =
          Eigen::AngleAxisd(diag.R_WB_desired.transpose() * truth.R_WB).angle() * kRadToDeg;
      s.plate_m = truth.plate_position_m;
      s.plate_ref_m = ref.plate_position_m;
      s.tilt_deg = truth.tilt_rad * kRadToDeg;
      s.tilt_ref_deg = cmd.tilt_rad * kRadToDeg;
      s.delta_p_m = phase.delta_p_m.value_or(std::nan(""));
      s.force_N = contact.normal_force_N;
      s.friction_N = contact.friction_force_N;
      s.contact = contact.in_contact;
      for (int i = 0; i < controller::kNumRotors; ++i) {
        s.rotor_ratio[static_cast<std::size_t>(i)] =
            plant.rotorSpeeds_rad_s()[static_cast<std::size_t>(i)] / omega_max;
      }
      s.saturated = diag.allocation.saturated_count;
      record.samples.push_back(s);
      if (options.observer) options.observer(plant, s, phase.name);

      // failures end the run; the outputs are still written
      off_wall_s = contact.in_contact ? 0.0 : off_wall_s + dt;
      if (!finite(truth)) {
        failure = Failure::kNanState;
      } else if (std::abs(rpy.x()) * kRadToDeg > options.failure.flip_deg ||
                 std::abs(rpy.y()) * kRadToDeg > options.failure.flip_deg) {
        failure = Failure::kFlip;
        record.failure_detail = "roll " + std::to_string(s.attitude_deg[0]) + " deg, pitch " +
                                std::to_string(s.attitude_deg[1]) +
                                " deg at t = " + std::to_string(s.time_s) + " s";
      } else if (plant.crashed()) {
        failure = Failure::kCrash;
        record.failure_detail =
            "a vehicle part other than the EE touched the wall at t = " + std::to_string(s.time_s) +
            " s";
      } else if (phase.isPush() && references.contactPoint() &&
                 off_wall_s > options.failure.contact_lost_after_s) {
        failure = Failure::kContactLost;
        record.failure_detail = "EE off the wall for " +
                                std::to_string(options.failure.contact_lost_after_s) +
                                " s at t = " + std::to_string(s.time_s) + " s";
      }
      progress.update(s.time_s, k, phase.name);
      if (options.stop_after_s && s.time_s >= *options.stop_after_s) break;
    }
    record.phases.push_back(computePhaseMetrics(scenario, k, record.samples, phase_start_s, failure,
                                                failure == Failure::kNone, options.stability));
    phase_start_s += steps * dt;
    if (options.stop_after_s && plant.time_s() >= *options.stop_after_s) break;
    if (failure != Failure::kNone) {
      record.failure = failure;
      for (int rest = k + 1; rest < static_cast<int>(scenario.phases.size()); ++rest) {
        record.phases.push_back(computePhaseMetrics(scenario, rest, {}, phase_start_s,
                                                    Failure::kNone, false, options.stability));
      }
      break;
    }
  }
  progress.finish();
  result.sim_time_s = plant.time_s();
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace aerobull::scenarios
