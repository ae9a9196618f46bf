// The sweep end to end in-process on a 5-point grid: results independent of the job count,
// shards merged byte-identical to a one-go run, a point equal to its scenario run alone, merge
// refusing incomplete or mixed shards, the map aggregates, and the sbatch script.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "../../common/tolerances.hpp"
#include "aerobull/scenarios/closed_loop.hpp"
#include "aerobull/scenarios/outputs.hpp"
#include "aerobull/scenarios/runner.hpp"
#include "aerobull/scenarios/stability/linearize.hpp"
#include "aerobull/scenarios/sweep/executor.hpp"
#include "aerobull/scenarios/sweep/grid.hpp"
#include "aerobull/scenarios/sweep/point_stability.hpp"
#include "aerobull/scenarios/sweep/slurm.hpp"
#include "aerobull/scenarios/sweep/sweep_outputs.hpp"
#include "aerobull/scenarios/sweep/sweep_result.hpp"

namespace aerobull::scenarios::sweep {
namespace {

namespace fs = std::filesystem;
const std::string kModels = std::string(AEROBULL_SOURCE_DIR) + "/models";
const std::string kScenarios = std::string(AEROBULL_SOURCE_DIR) + "/scenarios";
const std::string kData = std::string(AEROBULL_SOURCE_DIR) + "/test/scenarios/sweep/data";

class Sweep : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    grid_ = new Grid(loadGrid(kData + "/tiny_grid.yaml", kScenarios, kModels));
    scene_ = new CompiledScene(grid_->points.front().scenario.scene_path);
    local_ = new SweepResults(run(1));
  }
  static void TearDownTestSuite() {
    delete local_;
    delete scene_;
    delete grid_;
  }

  static std::vector<int> all() {
    return shardIndices(static_cast<int>(grid_->points.size()), 0, 1);
  }

  /// The whole grid in one go on `jobs` threads, merged as the command does.
  static SweepResults run(int jobs) {
    SweepProgress quiet(false, "test", 0);
    Shard s{headerOf(*grid_, scene_->hash()), 0, 1, runPoints(*grid_, *scene_, all(), jobs, quiet)};
    return mergeShards({s}, {"(local)"});
  }

  static Grid* grid_;
  static CompiledScene* scene_;
  static SweepResults* local_;
};
Grid* Sweep::grid_ = nullptr;
CompiledScene* Sweep::scene_ = nullptr;
SweepResults* Sweep::local_ = nullptr;

TEST_F(Sweep, OnePointPerRowWithItsParametersAndPhases) {
  const std::string csv = sweepCsv(*local_);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 5);
  EXPECT_EQ(csv.rfind("point,seed,delta_p_m,l_m,ee_friction,stable,failure,hover.l_m,", 0), 0u);
  EXPECT_NE(csv.find(",measure.force_mean_N,"), std::string::npos);
  EXPECT_NE(csv.find("\n4,7,0.600000,0.000000,0.5,"), std::string::npos) << csv;
}

TEST_F(Sweep, ResultsDoNotDependOnTheJobCount) {
  const SweepResults two = run(2);
  EXPECT_EQ(sweepCsv(*local_), sweepCsv(two));
  EXPECT_EQ(sweepJson(*local_), sweepJson(two));
}

TEST_F(Sweep, ThreeShardsMergedAreByteIdenticalToOneRun) {
  const fs::path dir = fs::temp_directory_path() / ("sweep_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const int n = static_cast<int>(grid_->points.size());
  for (int k = 0; k < 3; ++k) {
    SweepProgress quiet(false, "test", 0);
    Shard s{headerOf(*grid_, scene_->hash()), k, 3,
            runPoints(*grid_, *scene_, shardIndices(n, k, 3), 1, quiet)};
    writeFileAtomically((dir / shardFileName(k, 3)).string(), shardJson(s));
  }
  const SweepResults merged = mergeShards(std::vector<std::string>{dir.string()});
  EXPECT_EQ(sweepCsv(merged), sweepCsv(*local_));
  EXPECT_EQ(sweepJson(merged), sweepJson(*local_));

  // a missing shard is named
  fs::remove(dir / shardFileName(1, 3));
  try {
    mergeShards(std::vector<std::string>{dir.string()});
    ADD_FAILURE() << "merged without shard 1";
  } catch (const MergeError& e) {
    ASSERT_EQ(e.messages().size(), 1u);
    EXPECT_EQ(e.messages()[0], "merge: shard 1 of 3 is missing (shard-1-of-3.json)");
  }
  fs::remove_all(dir);
}

TEST_F(Sweep, ShardsOfAnotherGridAreRefused) {
  SweepProgress quiet(false, "test", 0);
  Shard a{headerOf(*grid_, scene_->hash()), 0, 2, {}};
  Shard b = a;
  b.shard = 1;
  b.header.plan_hash = "0000000000000000";
  try {
    mergeShards({a, b}, {"a.json", "b.json"});
    ADD_FAILURE() << "merged shards of different grids";
  } catch (const MergeError& e) {
    ASSERT_FALSE(e.messages().empty());
    EXPECT_EQ(e.messages()[0].rfind("b.json: shard of a different sweep", 0), 0u)
        << e.messages()[0];
  }
}

TEST_F(Sweep, APointIsItsScenarioRunAlone) {
  // from the MJCF (not the sweep's compiled MJB) and outside the pool: the same numbers
  const SweepPoint& p = grid_->points[2];
  const RunResult alone = runScenario(p.scenario);
  const PhaseMetrics& m = local_->points[2].phases[2];
  EXPECT_EQ(m.force_mean_N, alone.record.phases[2].force_mean_N);
  EXPECT_EQ(m.omega_ratio_max_back, alone.record.phases[2].omega_ratio_max_back);
  // and the parameter acted: the impedance law's K_x delta_p = 22 x 0.8 N, within 3 %
  // (series EE spring and contact-point motion, as in runner_test)
  EXPECT_NEAR(m.force_mean_N, 22.0 * 0.8, test::kImpedanceForceRelTol * 22.0 * 0.8);
}

TEST_F(Sweep, EachPointCarriesItsOscillationFigures) {
  // the per-phase oscillation figures reach the CSV; the shard round trip (above) keeps them
  const std::string csv = sweepCsv(*local_);
  for (const char* column :
       {",measure.force_p99_N,", ",measure.force_oscillation_amplitude_N,",
        ",measure.pitch_oscillation_amplitude_deg,", ",measure.oscillation_verdict"}) {
    EXPECT_NE(csv.find(column), std::string::npos) << column;
  }
  EXPECT_EQ(csv.find(",mode1."), std::string::npos) << "no modes unless the grid asks";
  const PhaseMetrics& m = local_->points[2].phases[2];
  EXPECT_GT(m.settled.force_p99_N, m.force_mean_N);
  EXPECT_EQ(m.oscillation_verdict, "stable") << m.oscillation_verdict_reason;
  EXPECT_NE(sweepJson(*local_).find("\"whole_phase\""), std::string::npos);
}

TEST(SweepStability, ModesPerPointThroughShardsAndAsTheStabilityCommandFindsThem) {
  // linearizations are the slow part (under ASan most of all): three in all, two on 2 jobs
  const Grid grid = loadGrid(kData + "/stability_grid.yaml", kScenarios, kModels);
  const CompiledScene scene(grid.points.front().scenario.scene_path);
  SweepProgress quiet(false, "test", 0);
  const Shard whole{headerOf(grid, scene.hash()), 0, 1, runPoints(grid, scene, {0, 1}, 2, quiet)};
  const SweepResults one = mergeShards({whole}, {"(local)"});
  // the same points as 2 shard files (shard k holds point k) merge to the same bytes
  const fs::path dir = fs::temp_directory_path() / ("sweep_stab_" + std::to_string(getpid()));
  fs::create_directories(dir);
  for (int k = 0; k < 2; ++k) {
    const Shard s{whole.header, k, 2, {whole.points[static_cast<std::size_t>(k)]}};
    writeFileAtomically((dir / shardFileName(k, 2)).string(), shardJson(s));
  }
  const SweepResults merged = mergeShards(std::vector<std::string>{dir.string()});
  fs::remove_all(dir);
  EXPECT_EQ(sweepCsv(merged), sweepCsv(one));
  EXPECT_EQ(sweepJson(merged), sweepJson(one));
  EXPECT_EQ(stabilityMapCsv(merged), stabilityMapCsv(one));
  const std::string csv = sweepCsv(one);
  EXPECT_NE(csv.find(",mode1.frequency_Hz,mode1.damping_ratio,mode1.growth_rate_per_s,"
                     "mode1.dominant,mode2.frequency_Hz,"),
            std::string::npos);

  // the modes (computed in the 2-job pool) are the ones `aerobull stability` finds at the
  // measure phase's settled point, computed here alone
  const PointResult& p = one.points[1];
  ASSERT_EQ(p.modes.size(), 2u) << p.stability_detail;
  ClosedLoop loop(grid.points[1].scenario);
  ASSERT_TRUE(loop.runUntil(stability::settledPoint_s(loop, 2)));
  const std::vector<analysis::Mode> modes = stability::linearize(loop).modes;
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(p.modes[k].damping_ratio, modes[k].damping_ratio);
    EXPECT_EQ(p.modes[k].frequency_Hz, modes[k].frequency_Hz);
    EXPECT_EQ(p.modes[k].dominant.rfind(modes[k].dominant.front().name + " ", 0), 0u);
  }
  EXPECT_LE(p.modes[0].damping_ratio, p.modes[1].damping_ratio);  // least damped first
  // the map's data: one row per (delta_p, l) cell
  const std::string map = stabilityMapCsv(one);
  EXPECT_EQ(std::count(map.begin(), map.end(), '\n'), 1 + 2);

  // a point that cannot be linearized is a result with its reason, not an error of the sweep:
  // with the wall 0.2 m from O_B the front rotors' hulls (0.25 m ahead) start inside it
  Scenario crashing = grid.points[0].scenario;
  crashing.wall.distance_m = crashing.initial.position_W_m.x() + 0.2;
  std::string detail;
  EXPECT_TRUE(leastDampedModes(crashing, *grid.stability, detail).empty());
  EXPECT_EQ(detail.rfind("the run ended at t = ", 0), 0u) << detail;
  EXPECT_NE(detail.find("touched the wall"), std::string::npos) << detail;

  // the mocap velocity path is linearized through its smooth counterpart
  Scenario mocap = grid.points[0].scenario;
  mocap.plant.mocap_velocity = true;
  EXPECT_EQ(leastDampedModes(mocap, *grid.stability, detail).size(), 2u) << detail;
}

TEST(SweepMaps, CellsAggregateAndFmaxCountsStablePointsOnly) {
  SweepResults r;
  r.header.measure_phase = "m";
  r.header.phases = {"m"};
  r.header.mass_kg = 2.0;
  auto point = [](double dp, double l, double force, bool stable, double ratio) {
    PointResult p;
    p.delta_p_m = dp;
    p.l_m = l;
    p.stable = stable;
    PhaseMetrics m;
    m.samples = 10;
    m.force_mean_N = force;
    m.omega_ratio_max_back = ratio;
    p.phases = {m};
    return p;
  };
  r.points = {point(0.5, 0.0, 10.0, true, 0.5), point(0.5, 0.0, 12.0, false, 0.7),
              point(1.0, 0.0, 30.0, false, 0.9), point(1.0, 0.1, 20.0, true, 0.6)};
  const std::vector<MapCell> cells = mapCells(r);
  ASSERT_EQ(cells.size(), 3u);
  EXPECT_DOUBLE_EQ(cells[0].force_mean_N, 11.0);
  EXPECT_DOUBLE_EQ(cells[0].stable_fraction, 0.5);
  EXPECT_DOUBLE_EQ(cells[0].omega_ratio_max_back, 0.7);
  const std::vector<ForceFactor> f = forceFactors(r);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_DOUBLE_EQ(f[0].force_max_stable_N, 10.0);  // the 30 N point is unstable
  EXPECT_DOUBLE_EQ(f[0].factor, 10.0 / (2.0 * controller::kGravity_m_s2));
  EXPECT_DOUBLE_EQ(f[1].force_max_stable_N, 20.0);
  // the least-damped mode of a cell is its points' lowest damping ratio; none linearized: NaN
  r.points[0].modes = {{0.8, 0.09, -0.45, "yaw 0.90"}};
  r.points[1].modes = {{0.7, 0.05, -0.22, "yaw 0.80"}};
  const std::vector<MapCell> damped = mapCells(r);
  EXPECT_DOUBLE_EQ(damped[0].damping_ratio, 0.05);
  EXPECT_DOUBLE_EQ(damped[0].frequency_Hz, 0.7);
  EXPECT_EQ(damped[0].dominant, "yaw 0.80");
  EXPECT_TRUE(std::isnan(damped[1].damping_ratio));
}

TEST(SlurmScript, OneArrayTaskPerShardMappedToShardFlag) {
  SlurmJob job;
  job.executable = "/opt/aero bull/aerobull";
  job.models_dir = "/m";
  job.scenarios_dir = "/s";
  job.grid_path = "/g/it's.yaml";
  job.out_dir = "/o";
  job.job_name = "push map";
  job.shards = 8;
  job.cpus_per_task = 2;
  job.partition = "short";
  job.time = "00:10:00";
  const std::string s = sbatchScript(job);
  for (const char* line :
       {"#SBATCH --array=0-7\n", "#SBATCH --cpus-per-task=2\n", "#SBATCH --partition=short\n",
        "#SBATCH --time=00:10:00\n", "#SBATCH --job-name=aerobull-sweep-push_map\n",
        "#SBATCH --output=/o/slurm/task-%a.log\n",
        "--shard \"${SLURM_ARRAY_TASK_ID}/8\" --out '/o/shards'\n",
        "exec '/opt/aero bull/aerobull' --models '/m' --scenarios '/s' sweep '/g/it'\\''s.yaml'"}) {
    EXPECT_NE(s.find(line), std::string::npos) << "missing: " << line << "\nin:\n" << s;
  }
  // resubmitting the tasks whose shards are missing: still shards of 8, each resuming from the
  // records of the points its first attempt finished
  job.tasks = {1, 6};
  job.resume = true;
  EXPECT_NE(sbatchScript(job).find("#SBATCH --array=1,6\n"), std::string::npos);
  EXPECT_NE(sbatchScript(job).find("--shard \"${SLURM_ARRAY_TASK_ID}/8\" --resume '/o/shards'\n"),
            std::string::npos)
      << sbatchScript(job);
  job.partition.clear();
  job.time.clear();
  EXPECT_EQ(sbatchScript(job).find("--partition"), std::string::npos);
  EXPECT_EQ(sbatchScript(job).find("--time"), std::string::npos);
}

TEST(SlurmSubmit, MissingSbatchIsOneClearLine) {
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  setenv("PATH", "/nonexistent", 1);
  try {
    submitJob("/dev/null", fs::temp_directory_path() / "sweep_test_sbatch.log");
    ADD_FAILURE() << "submitted without sbatch";
  } catch (const SlurmError& e) {
    ASSERT_EQ(e.messages().size(), 1u);
    EXPECT_NE(e.messages()[0].find("sbatch not found on PATH"), std::string::npos);
  }
  setenv("PATH", saved.c_str(), 1);
}

}  // namespace
}  // namespace aerobull::scenarios::sweep
