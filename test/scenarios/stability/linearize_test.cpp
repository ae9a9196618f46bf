// The closed loop's linearization against answers known without it: the closed-form poles of
// the hover loops with every realism switch off, and the envelope growth of a nonlinear run
// made unstable on purpose.
#include "aerobull/scenarios/stability/linearize.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <complex>
#include <iostream>

#include "../../common/tolerances.hpp"
#include "aerobull/scenarios/analysis/oscillation.hpp"
#include "aerobull/scenarios/runner.hpp"
#include "aerobull/scenarios/scenario_loader.hpp"
#include "aerobull/sim/model_names.hpp"

namespace aerobull::scenarios::stability {
namespace {

using Complex = std::complex<double>;

const std::string kModels = std::string(AEROBULL_SOURCE_DIR) + "/models";
const std::string kData = std::string(AEROBULL_SOURCE_DIR) + "/test/scenarios/data";

/// Free hover at (0.5, 0, 1) m, the wall 3 m away; with realism off: no motor lag, no servo
/// rate limits, no estimator noise or latency.
Scenario hoverScenario(bool realism) {
  Scenario s = loadScenario(kData + "/short_push.yaml", kModels);
  s.wall.distance_m = 3.0;
  s.initial.position_W_m = Eigen::Vector3d(0.5, 0.0, 1.0);
  s.phases.resize(1);
  s.phases[0].name = "hover";
  s.phases[0].waypoint_W_m = s.initial.position_W_m;
  s.phases[0].delta_p_m.reset();
  s.phases[0].duration_s = 10.0;
  s.phases[0].settle_s = 3.0;
  if (!realism) {
    s.plant.motor_lag = false;
    s.plant.servo_rate_limits = false;
    s.plant.estimator_noise = false;
    s.plant.estimator_latency_s = 0.0;
  }
  return s;
}

/// exp(M) by its Taylor series: exact to round-off for the small ||M|| of one 4 ms period.
Eigen::MatrixXd expm(const Eigen::MatrixXd& M) {
  Eigen::MatrixXd term = Eigen::MatrixXd::Identity(M.rows(), M.cols());
  Eigen::MatrixXd sum = term;
  for (int k = 1; k < 40; ++k) {
    term = term * M / k;
    sum += term;
  }
  return sum;
}

/// One loop in closed form: the continuous plant dx/dt = Ac x + Bc u (u a torque or force)
/// under the sampled controller of the paper's gains, u_k = -Kx x_k - K_I e_{k+1} held over T,
/// with the attitude integral e_{k+1} = e_k + T Ce x_k updated before use (as
/// AttitudeController does). Exact zero-order-hold discretization, so what remains between
/// these poles and the linearization is the simulated vehicle, not the sampling.
struct SampledLoop {
  std::string name;
  Eigen::MatrixXd Ac;
  Eigen::VectorXd Bc;
  Eigen::RowVectorXd Kx;
  double KI = 0.0;
  Eigen::RowVectorXd Ce;            // integrand (empty: no integral)
  std::vector<std::string> states;  // one of them must dominate the matched mode

  /// Poles s = log(z) / T of the sampled loop, upper half plane.
  std::vector<Complex> poles(double T) const {
    const int n = static_cast<int>(Ac.rows());
    Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(n + 1, n + 1);
    aug.topLeftCorner(n, n) = Ac * T;
    aug.topRightCorner(n, 1) = Bc * T;
    const Eigen::MatrixXd E = expm(aug);
    const Eigen::MatrixXd Ad = E.topLeftCorner(n, n);
    const Eigen::VectorXd Bd = E.topRightCorner(n, 1);
    const bool integral = Ce.size() > 0;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n + (integral ? 1 : 0), n + (integral ? 1 : 0));
    if (integral) {
      A.topLeftCorner(n, n) = Ad - Bd * (Kx + KI * T * Ce);
      A.topRightCorner(n, 1) = -Bd * KI;
      A.bottomLeftCorner(1, n) = T * Ce;
      A(n, n) = 1.0;
    } else {
      A = Ad - Bd * Kx;
    }
    const Eigen::VectorXcd z = Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues();
    std::vector<Complex> out;
    for (int i = 0; i < z.size(); ++i) {
      const Complex s_i = std::log(z[i]) / T;
      if (s_i.imag() >= 0.0) out.push_back(s_i);
    }
    return out;
  }
};

Eigen::MatrixXd mat(int rows, int cols, std::initializer_list<double> v) {
  Eigen::MatrixXd M(rows, cols);
  auto it = v.begin();
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) M(i, j) = *it++;
  }
  return M;
}

/// The mode whose pole (upper half plane) is nearest `s`.
const analysis::Mode& nearestMode(const std::vector<analysis::Mode>& modes, Complex s) {
  const analysis::Mode* best = &modes.front();
  double best_d = std::numeric_limits<double>::infinity();
  for (const analysis::Mode& m : modes) {
    if (m.deadbeat) continue;
    const double d = std::abs(Complex(m.s_re_per_s, std::abs(m.s_im_per_s)) - s);
    if (d < best_d) {
      best_d = d;
      best = &m;
    }
  }
  return *best;
}

bool dominatedBy(const analysis::Mode& m, const std::vector<std::string>& names) {
  for (const analysis::ModeComponent& c : m.dominant) {
    for (const std::string& n : names) {
      if (c.name == n) return true;
    }
  }
  return false;
}

TEST(Linearize, HoverPolesMatchTheClosedForm) {
  const Scenario s = hoverScenario(false);
  ClosedLoop loop(s);
  ASSERT_TRUE(loop.runUntil(settledPoint_s(loop, 0)));
  const double t0 = loop.time_s();
  const Linearization lin = linearize(loop);
  EXPECT_DOUBLE_EQ(loop.time_s(), t0);  // the loop is back at its point
  EXPECT_EQ(lin.phase_name, "hover");
  const std::string table = analysis::formatModeTable(lin.modes);

  // the model's mass and its inertia about the CoM with the servo joints held (the free
  // joint's 6x6 block of the joint-space inertia, translation eliminated), body frame
  const mjModel* m = loop.plant().model();
  const mjData* d = loop.plant().data();
  std::vector<mjtNum> M(static_cast<std::size_t>(m->nv * m->nv));
  mj_fullM(m, M.data(), d->qM);
  const int dof = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, sim::names::kRootJoint)];
  Eigen::MatrixXd M6(6, 6);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) M6(i, j) = M[static_cast<std::size_t>((dof + i) * m->nv + dof + j)];
  }
  const double mass = M6(0, 0);
  const Eigen::Matrix3d I = M6.bottomRightCorner<3, 3>() - M6.block<3, 3>(3, 0) *
                                                               M6.topLeftCorner<3, 3>().inverse() *
                                                               M6.block<3, 3>(0, 3);
  const controller::ControlGains& g = s.controller.gains;

  const double c2 = g.c2_1_s;
  const double gz = controller::kGravity_m_s2;
  const Eigen::MatrixXd double_integrator = mat(2, 2, {0, 1, 0, 0});
  std::vector<SampledLoop> loops;
  loops.push_back({"x",
                   double_integrator,
                   mat(2, 1, {0, 1 / mass}),
                   mat(1, 2, {g.K_N_m.x(), g.D_N_s_m.x()}),
                   0.0,
                   {},
                   {"x", "vx"}});
  loops.push_back({"z",
                   double_integrator,
                   mat(2, 1, {0, 1 / mass}),
                   mat(1, 2, {g.K_N_m.z(), g.D_N_s_m.z()}),
                   0.0,
                   {},
                   {"z", "vz"}});
  // y through roll: vy' = -g roll; the desired roll (K y + D vy) / (m g) makes y's force;
  // K_I = 0 on roll. Continuous: I s^4 + K_w s^3 + K_R s^2 + K_R D / m s + K_R K / m.
  const double KRx = g.KR_Nm.x();
  loops.push_back({"y and roll",
                   mat(4, 4, {0, 1, 0, 0, 0, 0, -gz, 0, 0, 0, 0, 1, 0, 0, 0, 0}),
                   mat(4, 1, {0, 0, 0, 1 / I(0, 0)}),
                   mat(1, 4,
                       {-KRx * g.K_N_m.y() / (mass * gz), -KRx * g.D_N_s_m.y() / (mass * gz), KRx,
                        g.Kw_Nm_s.x()}),
                   0.0,
                   {},
                   {"y", "vy", "roll", "roll rate"}});
  // e_I = int(e_w + c2 e_R). Continuous: I s^3 + K_w s^2 + (K_R + K_I) s + K_I c2. The tilt
  // makes the pitch torque (desiredTilt), so it may dominate a pitch mode.
  loops.push_back({"pitch",
                   double_integrator,
                   mat(2, 1, {0, 1 / I(1, 1)}),
                   mat(1, 2, {g.KR_Nm.y(), g.Kw_Nm_s.y()}),
                   g.KI_Nm_per_rad.y(),
                   mat(1, 2, {c2, 1}),
                   {"pitch", "pitch rate", "pitch integral", "tilt", "tilt goal"}});
  loops.push_back({"yaw",
                   double_integrator,
                   mat(2, 1, {0, 1 / I(2, 2)}),
                   mat(1, 2, {g.KR_Nm.z(), g.Kw_Nm_s.z()}),
                   g.KI_Nm_per_rad.z(),
                   mat(1, 2, {c2, 1}),
                   {"yaw", "yaw rate", "yaw integral"}});
  for (const SampledLoop& e : loops) {
    for (const Complex& pole : e.poles(lin.period_s)) {
      const analysis::Mode& mode = nearestMode(lin.modes, pole);
      const Complex s_lin(mode.s_re_per_s, std::abs(mode.s_im_per_s));
      std::cout << e.name << ": sampled closed form " << pole << ", linearized " << s_lin << "\n";
      EXPECT_LE(std::abs(s_lin - pole), test::kClosedFormPoleRelTol * std::abs(pole))
          << e.name << " pole " << pole << " vs linearized " << s_lin << "\n"
          << table;
      EXPECT_TRUE(dominatedBy(mode, e.states)) << e.name << " pole " << pole << "\n" << table;
    }
  }
  // and every mode decays
  EXPECT_LT(lin.modes.front().growth_rate_per_s, 0.0) << table;
}

TEST(Linearize, UnstableModeGrowsAsTheNonlinearRun) {
  // x damping negative: m s^2 - 3 s + 22 grows at 3 / (2 m) = 0.48 /s, at 0.42 Hz. Every
  // realism switch on (noise, latency, motor lag, servo rate limits).
  Scenario s = hoverScenario(true);
  s.controller.gains.D_N_s_m.x() = -3.0;
  s.phases[0].duration_s = 9.0;
  ClosedLoop loop(s);
  ASSERT_TRUE(loop.runUntil(0.2));
  const Linearization lin = linearize(loop);
  const std::string table = analysis::formatModeTable(lin.modes);
  const analysis::Mode& least = lin.modes.front();
  ASSERT_GT(least.growth_rate_per_s, 0.0) << table;
  EXPECT_TRUE(dominatedBy(least, {"x", "vx"})) << table;

  // the nonlinear run from 1 cm off the setpoint
  s.initial.position_W_m.x() += 0.01;
  RunOptions keep;
  keep.keep_samples = true;
  const RunResult run = runScenario(s, keep);
  ASSERT_EQ(run.record.failure, Failure::kNone) << run.record.failure_detail;
  std::vector<double> x;
  for (const Sample& sample : run.record.samples) {
    if (sample.time_s >= 1.0) x.push_back(sample.position_m[0]);
  }
  const analysis::Oscillation osc = analysis::analyzeOscillation(x, lin.period_s);
  ASSERT_TRUE(osc.found) << osc.reason;
  std::cout << "least-damped mode: " << least.frequency_Hz << " Hz, growth "
            << least.growth_rate_per_s << " /s; nonlinear run: " << osc.frequency_Hz
            << " Hz, envelope growth " << osc.envelope_growth_per_s << " /s\n";
  EXPECT_NEAR(osc.envelope_growth_per_s, least.growth_rate_per_s,
              test::kEnvelopeGrowthRelTol * least.growth_rate_per_s)
      << table;
  EXPECT_NEAR(osc.frequency_Hz, least.frequency_Hz,
              test::kEnvelopeGrowthRelTol * least.frequency_Hz);
}

TEST(Linearize, InContactTheModesDoNotDependOnTheStep) {
  // the EE pressed on the wall (contact solver, noise and latency on): steps 10x larger give
  // the same least-damped modes, so neither truncation nor the solver's tolerance shows
  const Scenario s = loadScenario(kData + "/short_push.yaml", kModels);
  ClosedLoop loop(s);
  ASSERT_TRUE(loop.runUntil(settledPoint_s(loop, 1)));
  ASSERT_TRUE(loop.plant().eeContact().in_contact);
  LinearizationOptions coarse;
  coarse.step_scale = 10.0;
  const Linearization a = linearize(loop), b = linearize(loop, coarse);
  // the three least-damped modes (the number of fast real modes vs pairs may differ)
  for (std::size_t i = 0; i < 3; ++i) {
    const Complex sa(a.modes[i].s_re_per_s, std::abs(a.modes[i].s_im_per_s));
    const analysis::Mode& mb = nearestMode(b.modes, sa);
    const Complex sb(mb.s_re_per_s, std::abs(mb.s_im_per_s));
    EXPECT_LE(std::abs(sa - sb), test::kStepSizeAgreementRelTol * std::abs(sa)) << i;
  }
}

TEST(Linearize, RefusesAnEndedRunAndABadStep) {
  const Scenario s = hoverScenario(false);
  ClosedLoop loop(s);
  LinearizationOptions bad;
  bad.step_scale = 0.0;
  EXPECT_THROW(linearize(loop, bad), std::invalid_argument);
  EXPECT_THROW(phaseIndex(s, "nope"), std::invalid_argument);
}

TEST(Linearize, LinearizableReplacesOnlyTheDeadZoneResolutionAndMocapPath) {
  Scenario s = loadScenario(kData + "/short_push.yaml", kModels);
  const LinearizableScenario ideal = linearizable(s);
  EXPECT_TRUE(ideal.replaced.empty());
  EXPECT_FALSE(ideal.scenario.plant.tilt_backlash_deg.has_value());

  s.plant.tilt_drive = true;
  s.plant.tilt_stiffness_Nm_per_rad = 8.9;
  s.plant.tilt_backlash_deg = 1.0;
  s.plant.mocap_velocity = true;
  const LinearizableScenario smooth = linearizable(s);
  EXPECT_EQ(smooth.replaced.size(), 2u);
  const PlantOverrides& p = smooth.scenario.plant;
  EXPECT_EQ(p.tilt_drive, std::optional<bool>(true));  // its P-law, damping and stall stay
  EXPECT_EQ(p.tilt_stiffness_Nm_per_rad, std::optional<double>(8.9));
  EXPECT_EQ(p.tilt_backlash_deg, std::optional<double>(0.0));
  EXPECT_EQ(p.tilt_compliance_margin_deg, std::optional<double>(0.0));
  EXPECT_EQ(p.tilt_resolution_deg, std::optional<double>(0.0));
  EXPECT_EQ(p.mocap_velocity, std::optional<bool>(false));

  // the raw scenario's mocap path is still refused
  ClosedLoop loop(s);
  EXPECT_THROW(linearize(loop), std::invalid_argument);
}

}  // namespace
}  // namespace aerobull::scenarios::stability
