#include "apply_model_options.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>
#include <string>

#include "aerobull/controller/frames.hpp"
#include "aerobull/sim/model_names.hpp"
#include "aerobull/sim/mujoco_error.hpp"

namespace aerobull::sim {
namespace {

int requireId(const mjModel* m, mjtObj type, const char* name) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) throw SimulationError(std::string("model has no '") + name + "' for a plant option");
  return id;
}

double requireFinite(double value, const char* what) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(std::string("plant option ") + what + " must be finite");
  }
  return value;
}

}  // namespace

void applyWallPose(mjModel* m, int wall_body, const WallPose& pose) {
  if (wall_body < 0) throw SimulationError("the scene has no geom 'wall'");
  if (!std::isfinite(pose.distance_m) || !std::isfinite(pose.inclination_rad) ||
      !std::isfinite(pose.pivot_height_m)) {
    throw std::invalid_argument("Plant::setWallPose: pose must be finite");
  }
  m->body_pos[3 * wall_body] = pose.distance_m;
  m->body_pos[3 * wall_body + 1] = 0.0;
  m->body_pos[3 * wall_body + 2] = pose.pivot_height_m;
  const Eigen::Matrix3d R_WS =
      Eigen::AngleAxisd(pose.inclination_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  controller::rotationToWxyz(R_WS, m->body_quat + 4 * wall_body);
}

void applyModelOptions(mjModel* m, int wall_body, const ModelOptions& options) {
  if (options.wall) applyWallPose(m, wall_body, *options.wall);
  // the tip's sliding friction, in the geom and in every explicit pair that contains it (a pair
  // overrides the geoms' mixing, so both must change)
  if (options.ee_friction) {
    const double mu = requireFinite(*options.ee_friction, "ee_friction");
    const int tip = requireId(m, mjOBJ_GEOM, names::kEeTipGeom);
    m->geom_friction[3 * tip] = mu;
    for (int p = 0; p < m->npair; ++p) {
      if (m->pair_geom1[p] == tip || m->pair_geom2[p] == tip) {
        m->pair_friction[5 * p] = m->pair_friction[5 * p + 1] = mu;
      }
    }
  }
  // the EE spring-damper: a slide joint with one dof
  if (options.ee_stiffness_N_m || options.ee_damping_N_s_m) {
    const int ee = requireId(m, mjOBJ_JOINT, names::kEeJoint);
    if (options.ee_stiffness_N_m) {
      m->jnt_stiffness[ee] = requireFinite(*options.ee_stiffness_N_m, "ee_stiffness_N_m");
    }
    if (options.ee_damping_N_s_m) {
      m->dof_damping[m->jnt_dofadr[ee]] =
          requireFinite(*options.ee_damping_N_s_m, "ee_damping_N_s_m");
    }
  }
}

}  // namespace aerobull::sim
