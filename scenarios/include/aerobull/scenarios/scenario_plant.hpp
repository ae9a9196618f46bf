// The plant a scenario asks for: the one place a scenario's plant options become a
// sim::PlantConfig (sim/ applies them to the model, sim/model_options.hpp).
#pragma once

#include <cstdint>

#include "aerobull/scenarios/scenario.hpp"
#include "aerobull/sim/plant.hpp"

namespace aerobull::scenarios {

/// The plant configuration a scenario asks for: the paper vehicle the controller also uses, the
/// noise seed, the scenario's overrides, its wall pose.
sim::PlantConfig plantConfigFor(const Scenario& scenario, std::uint64_t seed);
/// The vehicle at rest at the scenario's initial pose (yaw only) with its plate where the
/// scenario starts it: what every run, linearization and SITL rig resets the plant to.
sim::InitialState initialStateOf(const Scenario& scenario);
/// A plant loaded from the scenario's scene with plantConfigFor().
sim::Plant makePlant(const Scenario& scenario, std::uint64_t seed);
/// The same with a configuration of the caller's (e.g. plantConfigFor() with the servo models
/// off, for SITL, where emulated servos provide the dynamics).
sim::Plant makePlant(const Scenario& scenario, const sim::PlantConfig& config);

}  // namespace aerobull::scenarios
