// A real calibration on short_push: the contact force follows F = K_x delta_p, the target is
// the force of a run at the paper's K_x = 22 N/m, and the calibration, started at 30 N/m,
// must recover 22 N/m; two runs give byte-identical fitted.yaml, which is a loadable grid.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "../../common/tolerances.hpp"
#include "aerobull/scenarios/calibration/calibrate.hpp"
#include "aerobull/scenarios/runner.hpp"
#include "aerobull/scenarios/scenario_loader.hpp"
#include "aerobull/scenarios/sweep/grid.hpp"

namespace aerobull::scenarios::calibration {
namespace {

namespace fs = std::filesystem;
using test::calibration::kEndToEndRelTol;
using test::calibration::kForceNoise_N;
using test::calibration::kImpedanceLawTol_N;
using test::calibration::kKxRecoveryTol_N_m;

const std::string kSource = AEROBULL_SOURCE_DIR;
const std::string kScenarios = kSource + "/scenarios", kModels = kSource + "/models";
const std::string kShortPush = kSource + "/test/scenarios/data/short_push.yaml";
constexpr double kPaperKx_N_m = 22.0;  // the paper's K (controller default)
constexpr double kDeltaP_m = 0.6;      // short_push's push phase

double forceAtPaperGain() {
  const Scenario s = loadScenario(kShortPush, kModels);
  EXPECT_DOUBLE_EQ(s.controller.gains.K_N_m.x(), kPaperKx_N_m);
  const RunResult r = runScenario(s);
  EXPECT_FALSE(r.record.anyUnstable());
  for (const PhaseMetrics& p : r.record.phases) {
    if (p.name == "push") return p.force_mean_N;
  }
  ADD_FAILURE() << "no push phase";
  return 0.0;
}

std::string calibrationText(double target_force_N) {
  return "name: kx_fit\nseed: 3\n"
         "optimizer: {algorithm: bobyqa, max_evals: 30, rel_tol: " +
         valueText(kEndToEndRelTol) +
         "}\n"
         "parameters:\n  - {name: K_x_N_m, initial: 30, min: 10, max: 40, source: test}\n"
         "scenarios: [" +
         kShortPush +
         "]\n"
         "targets:\n  - {phase: push, metric: force_mean_N, value: " +
         valueText(target_force_N) + ", scale: " + valueText(kForceNoise_N) + "}\n";
}

TEST(CalibrateEndToEnd, RecoversKxFromItsOwnForce) {
  const double force = forceAtPaperGain();
  // the impedance law, up to the noise-free steady-state error of the loop
  EXPECT_NEAR(force, kPaperKx_N_m * kDeltaP_m, kImpedanceLawTol_N);

  const Calibration c =
      parseCalibration(calibrationText(force), "kx_fit.yaml", ".", kScenarios, kModels);
  const Evaluator evaluator(c, kScenarios, kModels, 2);
  const CalibrationRun run = runCalibration(c, evaluator, c.optimizer);
  const double kx = run.fitted().values.at(0);
  EXPECT_NEAR(kx, kPaperKx_N_m, kKxRecoveryTol_N_m)
      << run.evaluations.size() << " evaluations, " << run.stop_reason;
  EXPECT_LT(run.fitted().cost, run.initial().cost);
  EXPECT_TRUE(run.fitted().runs.at(0).measured) << run.fitted().runs.at(0).problem;
  EXPECT_DOUBLE_EQ(run.initial().values.at(0), 30.0);

  // the same calibration again: the same bytes (deterministic seed, optimizer, formatting)
  const CalibrationRun again = runCalibration(c, evaluator, c.optimizer);
  EXPECT_EQ(fittedYaml(c, run), fittedYaml(c, again));
  EXPECT_EQ(convergenceCsv(c, run), convergenceCsv(c, again));

  // fitted.yaml is a grid whose one point is the fitted model
  const fs::path dir = fs::temp_directory_path() / "aerobull_calibrate_e2e";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto written = writeCalibrationOutputs(dir.string(), c, run, evaluator.sceneHashes(),
                                               "aerobull calibrate kx_fit.yaml", false);
  EXPECT_EQ(written.size(), 4u);
  const sweep::Grid g = sweep::loadGrid((dir / "fitted.yaml").string(), kScenarios, kModels);
  ASSERT_EQ(g.points.size(), 1u);
  EXPECT_EQ(g.points[0].seed, 3u);
  EXPECT_DOUBLE_EQ(g.points[0].scenario.controller.gains.K_N_m.x(), kx) << "bit for bit";
  for (const char* hidden : {".fitted.yaml.tmp", ".convergence.png.tmp.png"}) {
    EXPECT_FALSE(fs::exists(dir / hidden)) << hidden;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace aerobull::scenarios::calibration
