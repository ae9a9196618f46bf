// Where sim::ModelOptions reach the compiled model; private to sim/ (Plant's constructor and
// Plant::setWallPose are the callers).
#pragma once

#include <mujoco/mujoco.h>

#include "aerobull/sim/model_options.hpp"

namespace aerobull::sim {

/// Writes every option set in `options` into `m`; `wall_body` is the body of the work surface
/// (ContactSensor::wallBody(), -1 for a scene without one). Throws SimulationError when the
/// model lacks the element an option needs (names from sim/model_names.hpp), and
/// std::invalid_argument on a non-finite value. Called once, before the first mj_forward.
void applyModelOptions(mjModel* m, int wall_body, const ModelOptions& options);

/// The wall part of applyModelOptions(), also Plant::setWallPose()'s: body_pos and body_quat of
/// `wall_body`. Throws as applyModelOptions().
void applyWallPose(mjModel* m, int wall_body, const WallPose& pose);

}  // namespace aerobull::sim
