// The optional stability output of a sweep point (the grid's `stability`): the closed loop run
// to the settled point of a phase and linearized there (stability/linearize.hpp), its
// least-damped modes kept.
#pragma once

#include <string>
#include <vector>

#include "aerobull/scenarios/scenario.hpp"
#include "aerobull/scenarios/sweep/grid.hpp"
#include "aerobull/scenarios/sweep/sweep_result.hpp"

namespace aerobull::scenarios::sweep {

/// The request.modes least-damped modes of `scenario` at the settled point of request.phase.
/// When the run ends before that point, or a perturbed period ends it, or the loop cannot be
/// linearized (the mocap velocity path), returns no modes and sets `detail` to why: a point's
/// result, not an error of the sweep. Exceptions before the first step (model) propagate.
std::vector<ModeFigures> leastDampedModes(const Scenario& scenario, const StabilityRequest& request,
                                          std::string& detail);

}  // namespace aerobull::scenarios::sweep
