#include "aerobull/scenarios/calibration/evaluator.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "aerobull/scenarios/scenario_loader.hpp"
#include "aerobull/scenarios/sweep/sweep_progress.hpp"

namespace aerobull::scenarios::calibration {
namespace {

namespace fs = std::filesystem;

std::string problemOf(const sweep::PointResult& r) {
  if (r.failure != Failure::kNone) {
    return std::string(failureName(r.failure)) +
           (r.failure_detail.empty() ? "" : ": " + r.failure_detail);
  }
  for (const PhaseMetrics& p : r.phases) {
    if (!p.stable) return "unstable: " + p.name + ": " + p.verdict;
  }
  return "";
}

}  // namespace

sweep::Grid pointGrid(const std::string& base_path, std::uint64_t seed,
                      const std::vector<Assignment>& values, const std::string& scenarios_dir,
                      const std::string& models_dir) {
  // a grid of one explicit point; `seed` as a point value makes it the run's seed as is
  // (a grid seed would be mixed with the point index)
  YAML::Node point(YAML::NodeType::Map);
  point["seed"] = seed;
  for (const Assignment& a : values) point[a.first] = YAML::Load(a.second);
  YAML::Node root;
  root["name"] = "calibration";
  root["base"] = base_path;
  root["points"].push_back(point);
  YAML::Emitter out;
  out << root;
  return sweep::parseGrid(std::string(out.c_str()) + "\n", "(calibration)",
                          fs::path(base_path).parent_path().string(), scenarios_dir, models_dir);
}

Evaluator::Evaluator(const Calibration& calibration, std::string scenarios_dir,
                     std::string models_dir, int jobs)
    : calibration_(calibration),
      scenarios_dir_(std::move(scenarios_dir)),
      models_dir_(std::move(models_dir)),
      jobs_(std::max(1, jobs)) {
  for (const CalibrationScenario& s : calibration_.scenarios) {
    const std::string& scene = s.base.scene_path;
    if (scenes_.count(scene)) continue;
    scenes_[scene] = std::make_unique<sweep::CompiledScene>(scene);
    hashes_[scene] = scenes_[scene]->hash();
  }
}

EvaluationOutcome Evaluator::evaluate(const std::vector<double>& values) const {
  EvaluationOutcome out;
  out.values = values;
  std::vector<Assignment> assignments;
  for (std::size_t i = 0; i < calibration_.parameters.size(); ++i) {
    assignments.emplace_back(calibration_.parameters[i].name, valueText(values.at(i)));
  }

  // one grid per scene holding a point per scenario: the pool runs all of them at once
  std::map<std::string, sweep::Grid> grids;
  std::map<std::string, std::vector<std::size_t>> scenario_of;  // grid point -> scenario
  for (std::size_t k = 0; k < calibration_.scenarios.size(); ++k) {
    const CalibrationScenario& s = calibration_.scenarios[k];
    sweep::Grid g = pointGrid(s.path, calibration_.seed, assignments, scenarios_dir_, models_dir_);
    sweep::Grid& into = grids[s.base.scene_path];
    if (into.points.empty()) {
      into = g;
      into.points.clear();
    }
    g.points.front().index = static_cast<int>(into.points.size());
    into.points.push_back(std::move(g.points.front()));
    scenario_of[s.base.scene_path].push_back(k);
  }
  out.runs.resize(calibration_.scenarios.size());
  for (auto& [scene, grid] : grids) {
    std::vector<int> indices;
    for (const sweep::SweepPoint& p : grid.points) indices.push_back(p.index);
    sweep::SweepProgress quiet(false, "", static_cast<int>(indices.size()));
    const std::vector<sweep::PointResult> results =
        sweep::runPoints(grid, *scenes_.at(scene), indices, jobs_, quiet);
    for (std::size_t i = 0; i < results.size(); ++i) {
      const std::size_t k = scenario_of[scene][i];
      ScenarioOutcome& o = out.runs[k];
      o.scenario = calibration_.scenarios[k].name;
      o.phases = results[i].phases;
      o.problem = problemOf(results[i]);
      o.measured = results[i].stable && o.problem.empty();
    }
  }

  for (const Target& t : calibration_.targets) {
    const ScenarioOutcome* run = nullptr;
    for (const ScenarioOutcome& o : out.runs) {
      if (o.scenario == t.scenario) run = &o;
    }
    out.targets.push_back(run ? evaluateTarget(t, run->phases, run->measured)
                              : TargetOutcome{std::nan(""), kFailedResidual});
  }
  out.cost = totalCost(calibration_.targets, out.targets);
  return out;
}

}  // namespace aerobull::scenarios::calibration
