// Physical options of the plant that change the compiled MJCF: where a scenario's value
// reaches MuJoCo. The path of a parameter is
//   scenario YAML (plant.<key>) -> scenario_loader (bounds) -> ModelOptions field
//   -> applyModelOptions() (sim/src/apply_model_options.cpp) -> mjModel field.
// A new option is a field here (unit, source, bounds), its validation in
// scenarios/src/scenario_loader.cpp and its lines in applyModelOptions(); nothing above sim/
// writes mjModel or mjData. Plain data without MuJoCo, so the scenario schema can hold it.
#pragma once

#include <optional>

#include "aerobull/sim/wall_pose.hpp"

namespace aerobull::sim {

/// Each field unset keeps the scene file's value (models/MODEL_CARD.md has them with sources).
struct ModelOptions {
  /// Work surface pose; unset keeps the scene's. Scenario bounds: distance [0.5, 20] m,
  /// inclination [-45, 45] deg, pivot height [0.2, 10] m.
  std::optional<WallPose> wall;
  /// Sliding friction coefficient of the EE tip (geom `ee_tip` and both tangential
  /// coefficients of every contact pair it belongs to) [-]. MJCF: 1.2 (rubber on paint).
  /// Scenario bounds [0, 3].
  std::optional<double> ee_friction;
  /// Stiffness of the EE spring (joint `ee_compliance`) [N/m]. MJCF: 3000. Scenario bounds
  /// [100, 1e6].
  std::optional<double> ee_stiffness_N_m;
  /// Damping of the EE spring (joint `ee_compliance`) [N s/m]. MJCF: 60. Scenario bounds
  /// [0, 1e4].
  std::optional<double> ee_damping_N_s_m;
};

}  // namespace aerobull::sim
