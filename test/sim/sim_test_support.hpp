// Shared by the sim/ tests: small helpers, and the named tolerances (test/common/tolerances.hpp,
// section "sim").
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <string>

#include "../common/tolerances.hpp"
#include "aerobull/sim/model_loader.hpp"

namespace aerobull::sim::test {

// ---- helpers ----------------------------------------------------------------------------
/// Composite inertia [kg m^2] of the subtree of `root_body` about its CoM, world frame, from the
/// compiled body masses, xipos, ximat and body_inertia (call after mj_forward).
Eigen::Matrix3d compositeInertiaAboutCom_W(const mjModel* m, const mjData* d, int root_body);

/// Writes `text` to a fresh file under the test's temporary directory and returns its path.
std::string writeTempFile(const std::string& name, const std::string& text);

}  // namespace aerobull::sim::test
