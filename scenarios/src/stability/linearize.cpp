#include "aerobull/scenarios/stability/linearize.hpp"

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "aerobull/scenarios/analysis/jacobian.hpp"
#include "aerobull/sim/model_names.hpp"

namespace aerobull::scenarios::stability {
namespace {

// finite-difference steps (linearize.hpp) and typical magnitudes, per kind of state
constexpr double kPositionStep = 1e-6;  // m or rad
constexpr double kVelocityStep = 1e-5;  // m/s or rad/s
constexpr double kRotorStep_rad_s = 1e-3;
constexpr double kGoalStep = 1e-6;
constexpr double kIntegralStep_rad = 1e-6;
constexpr double kTypicalPosition_m = 0.01;
constexpr double kTypicalAngle_rad = 0.01;
constexpr double kTypicalSlide_m = 0.001;
constexpr double kTypicalVelocity_m_s = 0.05;
constexpr double kTypicalRate_rad_s = 0.1;
constexpr double kTypicalSlideRate_m_s = 0.01;
constexpr double kTypicalRotor_rad_s = 100.0;
constexpr double kTypicalIntegral_rad = 0.01;
// a delayed sample weighs this much less than the current state it copies: in a mode slower
// than the delay the copies move with the state, and the mode should be named by the state
constexpr double kDelayedTypicalFactor = 10.0;

const char* const kAxes[3] = {"roll", "pitch", "yaw"};
const char* const kXyz[3] = {"x", "y", "z"};

Eigen::Vector3d rotationLog(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

Eigen::Matrix3d rotationExp(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, v / angle).toRotationMatrix();
}

std::string jointLabel(const mjModel* m, int joint) {
  const char* name = mj_id2name(m, mjOBJ_JOINT, joint);
  const std::string n = name ? name : ("joint " + std::to_string(joint));
  if (n == sim::names::kShiftJoint) return "plate";
  if (n == sim::names::kEeJoint) return "EE compression";
  return n;
}

/// Where each part of x lives, and its names, steps and typical magnitudes.
class StateLayout {
 public:
  StateLayout(const mjModel* m, const sim::EstimatorModel& estimator, int substeps,
              const controller::ControlGains& gains, double physics_step_s)
      : m_(m) {
    // MuJoCo positions (tangent) and velocities, joint by joint
    std::vector<std::string> pos_names, vel_names;
    std::vector<double> pos_typ, vel_typ;
    for (int j = 0; j < m->njnt; ++j) {
      const std::string label = jointLabel(m, j);
      switch (m->jnt_type[j]) {
        case mjJNT_FREE:
          for (int k = 0; k < 3; ++k) {
            pos_names.push_back(kXyz[k]);
            pos_typ.push_back(kTypicalPosition_m);
            vel_names.push_back(std::string("v") + kXyz[k]);
            vel_typ.push_back(kTypicalVelocity_m_s);
          }
          for (int k = 0; k < 3; ++k) {
            pos_names.push_back(kAxes[k]);
            pos_typ.push_back(kTypicalAngle_rad);
            vel_names.push_back(std::string(kAxes[k]) + " rate");
            vel_typ.push_back(kTypicalRate_rad_s);
          }
          break;
        case mjJNT_BALL:
          for (int k = 0; k < 3; ++k) {
            pos_names.push_back(label + " " + kXyz[k]);
            pos_typ.push_back(kTypicalAngle_rad);
            vel_names.push_back(label + " " + kXyz[k] + " rate");
            vel_typ.push_back(kTypicalRate_rad_s);
          }
          break;
        case mjJNT_SLIDE:
          pos_names.push_back(label);
          pos_typ.push_back(kTypicalSlide_m);
          vel_names.push_back(label + " rate");
          vel_typ.push_back(kTypicalSlideRate_m_s);
          break;
        default:  // hinge
          pos_names.push_back(label);
          pos_typ.push_back(kTypicalAngle_rad);
          vel_names.push_back(label + " rate");
          vel_typ.push_back(kTypicalRate_rad_s);
          break;
      }
    }
    for (std::size_t i = 0; i < pos_names.size(); ++i) add(pos_names[i], kPositionStep, pos_typ[i]);
    for (std::size_t i = 0; i < vel_names.size(); ++i) add(vel_names[i], kVelocityStep, vel_typ[i]);
    for (int a = 0; a < m->na; ++a) add("activation " + std::to_string(a), kPositionStep, 1.0);
    for (int i = 0; i < controller::kNumRotors; ++i) {
      add("rotor " + std::to_string(i + 1), kRotorStep_rad_s, kTypicalRotor_rad_s);
    }
    add("tilt goal", kGoalStep, kTypicalAngle_rad);
    add("plate goal", kGoalStep, kTypicalSlide_m);
    for (int k = 0; k < 3; ++k) {
      if (gains.KI_Nm_per_rad[k] != 0.0) {
        integral_axes_.push_back(k);
        add(std::string(kAxes[k]) + " integral", kIntegralStep_rad, kTypicalIntegral_rad);
      }
    }
    // the delayed samples a future estimate reads (linearize.hpp)
    for (int j = estimator.poseDelaySteps(); j > 0; j -= substeps) pose_offsets_.push_back(j);
    for (int j = estimator.angularVelocityDelaySteps(); j > 0; j -= substeps) {
      rate_offsets_.push_back(j);
    }
    const double f = kDelayedTypicalFactor;
    for (int j : pose_offsets_) {
      const std::string ago = " (" + ms(j * physics_step_s) + " ago)";
      for (int k = 0; k < 3; ++k) add(kXyz[k] + ago, kPositionStep, f * kTypicalPosition_m);
      for (int k = 0; k < 3; ++k) add(kAxes[k] + ago, kPositionStep, f * kTypicalAngle_rad);
      for (int k = 0; k < 3; ++k) {
        add(std::string("v") + kXyz[k] + ago, kVelocityStep, f * kTypicalVelocity_m_s);
      }
    }
    for (int j : rate_offsets_) {
      const std::string ago = " (" + ms(j * physics_step_s) + " ago)";
      for (int k = 0; k < 3; ++k) {
        add(std::string(kAxes[k]) + " rate" + ago, kVelocityStep, f * kTypicalRate_rad_s);
      }
    }
  }

  int size() const { return static_cast<int>(names_.size()); }
  const std::vector<std::string>& names() const { return names_; }
  Eigen::VectorXd steps() const { return Eigen::Map<const Eigen::VectorXd>(steps_.data(), size()); }
  Eigen::VectorXd typical() const {
    return Eigen::Map<const Eigen::VectorXd>(typical_.data(), size());
  }

  /// x of `s` in the chart of `chart`.
  Eigen::VectorXd read(const ClosedLoopSnapshot& s, const ClosedLoopSnapshot& chart) const {
    Eigen::VectorXd x(size());
    int i = 0;
    const int nv = m_->nv;
    mj_differentiatePos(m_, x.data(), 1.0, chart.plant.data->qpos, s.plant.data->qpos);
    i += nv;
    for (int k = 0; k < nv; ++k) x[i++] = s.plant.data->qvel[k];
    for (int k = 0; k < m_->na; ++k) x[i++] = s.plant.data->act[k];
    for (double w : s.plant.motors.speeds_rad_s()) x[i++] = w;
    x[i++] = s.plant.tilt_servo.goal();
    x[i++] = s.plant.plate_servo.goal();
    for (int k : integral_axes_) x[i++] = s.controller.attitudeIntegral()[k];
    for (int j : pose_offsets_) {
      const controller::State& e = s.plant.estimator.history(j);
      const controller::State& c = chart.plant.estimator.history(j);
      x.segment<3>(i) = e.p_WB_W - c.p_WB_W;
      x.segment<3>(i + 3) = rotationLog(c.R_WB.transpose() * e.R_WB);
      x.segment<3>(i + 6) = e.v_WB_W;
      i += 9;
    }
    for (int j : rate_offsets_) {
      x.segment<3>(i) = s.plant.estimator.history(j).w_B;
      i += 3;
    }
    return x;
  }

  /// Writes x (in the chart of `chart`) into `s`, a copy of `chart`.
  void write(const Eigen::VectorXd& x, ClosedLoopSnapshot& s,
             const ClosedLoopSnapshot& chart) const {
    int i = 0;
    const int nv = m_->nv;
    mjData* d = s.plant.data.get();
    mju_copy(d->qpos, chart.plant.data->qpos, m_->nq);
    mj_integratePos(m_, d->qpos, x.data(), 1.0);
    i += nv;
    for (int k = 0; k < nv; ++k) d->qvel[k] = x[i++];
    for (int k = 0; k < m_->na; ++k) d->act[k] = x[i++];
    controller::RotorArray omega{};
    for (double& w : omega) w = x[i++];
    s.plant.motors.reset(omega);
    s.plant.tilt_servo.reset(x[i++]);
    s.plant.plate_servo.reset(x[i++]);
    Eigen::Vector3d e_I = chart.controller.attitudeIntegral();
    for (int k : integral_axes_) e_I[k] = x[i++];
    s.controller.setAttitudeIntegral(e_I);
    for (int j : pose_offsets_) {
      controller::State& e = s.plant.estimator.history(j);
      const controller::State& c = chart.plant.estimator.history(j);
      e.p_WB_W = c.p_WB_W + x.segment<3>(i);
      e.R_WB = c.R_WB * rotationExp(x.segment<3>(i + 3));
      e.v_WB_W = x.segment<3>(i + 6);
      i += 9;
    }
    for (int j : rate_offsets_) {
      s.plant.estimator.history(j).w_B = x.segment<3>(i);
      i += 3;
    }
  }

 private:
  static std::string ms(double t_s) {
    const long v = std::lround(t_s * 1000.0);
    return std::to_string(v) + " ms";
  }
  void add(const std::string& name, double step, double typical) {
    names_.push_back(name);
    steps_.push_back(step);
    typical_.push_back(typical);
  }

  const mjModel* m_;
  std::vector<std::string> names_;
  std::vector<double> steps_, typical_;
  std::vector<int> integral_axes_;
  std::vector<int> pose_offsets_, rate_offsets_;
};

}  // namespace

int phaseIndex(const Scenario& scenario, const std::string& name) {
  std::string names;
  for (std::size_t k = 0; k < scenario.phases.size(); ++k) {
    if (scenario.phases[k].name == name) return static_cast<int>(k);
    names += (k ? ", " : "") + scenario.phases[k].name;
  }
  throw std::invalid_argument("scenario '" + scenario.name + "' has no phase '" + name +
                              "' (phases: " + names + ")");
}

double settledPoint_s(const ClosedLoop& loop, int index) {
  const Phase& phase = loop.scenario().phases.at(static_cast<std::size_t>(index));
  const double dt = loop.controlPeriod_s();
  const int steps = loop.phaseSteps(index);
  const int settle = static_cast<int>(std::lround(phase.settle_s / dt));
  return loop.phaseStart_s(index) + std::min(settle, steps - 1) * dt;
}

LinearizableScenario linearizable(Scenario scenario) {
  LinearizableScenario out;
  PlantOverrides& plant = scenario.plant;
  if (plant.tilt_drive.value_or(false)) {
    plant.tilt_compliance_margin_deg = 0.0;
    plant.tilt_backlash_deg = 0.0;
    plant.tilt_resolution_deg = 0.0;
    out.replaced.push_back(
        "tilt drive: dead zone (compliance margin, backlash) and goal resolution set to 0");
  }
  if (plant.mocap_velocity.value_or(false)) {
    plant.mocap_velocity = false;
    out.replaced.push_back("mocap velocity: replaced by the delayed true velocity");
  }
  out.scenario = std::move(scenario);
  return out;
}

Linearization linearize(ClosedLoop& loop, const LinearizationOptions& options) {
  if (!(options.step_scale > 0.0) || !std::isfinite(options.step_scale)) {
    throw std::invalid_argument("linearize: step_scale must be finite and > 0");
  }
  if (loop.ended()) throw std::invalid_argument("linearize: the run has ended");
  if (loop.plant().config().estimator.mocap_velocity) {
    throw std::invalid_argument(
        "linearize: the mocap velocity path (sample-and-hold, filter) is not part of the "
        "linearized state; linearize linearizable(scenario) instead");
  }
  const auto wall_start = std::chrono::steady_clock::now();
  const ClosedLoopSnapshot original = loop.snapshot();
  ClosedLoopSnapshot base = original;
  base.plant.estimator.setNoiseEnabled(false);  // noise off, delays kept

  const sim::Plant& plant = loop.plant();
  const StateLayout layout(plant.model(), base.plant.estimator, plant.substepsPerControlPeriod(),
                           loop.scenario().controller.gains, plant.physicsStep_s());

  ClosedLoopSnapshot work = base;
  const analysis::VectorMap f = [&](const Eigen::VectorXd& x) {
    layout.write(x, work, base);
    loop.restoreEdited(work);
    if (!loop.step() || loop.monitor().failure() != Failure::kNone) {
      throw std::runtime_error("linearize: a perturbed step ended the run (" +
                               loop.monitor().detail() + ")");
    }
    return layout.read(loop.snapshot(), base);
  };
  const Eigen::VectorXd x0 = layout.read(base, base);

  Linearization lin;
  lin.time_s = loop.time_s();
  // the phase of the next step (it may open the next phase)
  lin.phase = loop.phase();
  for (int done = loop.stepInPhase(); done >= loop.phaseSteps(lin.phase); done = 0) ++lin.phase;
  lin.phase_name = loop.scenario().phases.at(static_cast<std::size_t>(lin.phase)).name;
  lin.period_s = loop.controlPeriod_s();
  lin.state_names = layout.names();
  lin.steps = options.step_scale * layout.steps();
  lin.typical = layout.typical();
  try {
    lin.A = analysis::centralDifferenceJacobian(f, x0, lin.steps);
  } catch (...) {
    loop.restore(original);
    throw;
  }
  loop.restore(original);
  lin.modes =
      analysis::modalAnalysis(lin.A, lin.period_s, lin.state_names, lin.typical, options.modal);
  lin.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return lin;
}

}  // namespace aerobull::scenarios::stability
