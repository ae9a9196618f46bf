// One control step of a run as a Sample: the true state and the references in the units of
// timeseries.csv (degrees, metres, Omega / Omega_max).
#pragma once

#include <optional>

#include "aerobull/controller/controller.hpp"
#include "aerobull/scenarios/run_record.hpp"
#include "aerobull/sim/plant.hpp"

namespace aerobull::scenarios {

/// What the controller did in the step a sample records.
struct ControlStep {
  const controller::Reference& reference;
  const controller::ActuatorCommand& command;
  const controller::Diagnostics& diagnostics;
};

/// The sample of the plant's state after a step of phase `phase` (delta_p: the phase's, unset
/// for a waypoint phase); `truth` is plant.trueState().
Sample recordSample(const sim::Plant& plant, const controller::State& truth,
                    const ControlStep& step, int phase, std::optional<double> delta_p_m);

}  // namespace aerobull::scenarios
