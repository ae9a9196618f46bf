// The test-only seam into a Plant: write access to its mjData, for tests that must put the
// simulation into a state no command can reach (a NaN velocity) and for the raw mj_step
// benchmark. Production code changes the model only through PlantConfig.
#pragma once

#include <mujoco/mujoco.h>

#include "aerobull/sim/plant.hpp"

namespace aerobull::sim {

struct PlantTestAccess {
  static mjData* data(Plant& plant) { return plant.data_.get(); }
};

}  // namespace aerobull::sim
