#include "aerobull/sim/geometry_offsets.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "aerobull/sim/model_names.hpp"
#include "aerobull/sim/mujoco_error.hpp"

namespace aerobull::sim {
namespace {

int bodyId(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_BODY, name);
  if (id < 0) throw SimulationError(std::string("model has no body '") + name + "'");
  return id;
}

void checkOffset(double offset_m, double bound_m, const char* field) {
  if (!std::isfinite(offset_m) || std::abs(offset_m) > bound_m) {
    throw std::invalid_argument(std::string("geometry offsets: ") + field + " = " +
                                std::to_string(offset_m) + " m is outside [-" +
                                std::to_string(bound_m) + ", " + std::to_string(bound_m) + "] m");
  }
}

}  // namespace

void applyGeometryOffsets(mjModel* m, mjData* d, const GeometryOffsets& offsets) {
  checkOffset(offsets.ee_tip_height_m, bounds::kVerticalOffset_m, "ee_tip_height_m");
  checkOffset(offsets.hinge_height_m, bounds::kVerticalOffset_m, "hinge_height_m");
  checkOffset(offsets.back_thrust_offset_m, bounds::kThrustOffset_m, "back_thrust_offset_m");
  if (offsets.isZero()) return;
  const int base = bodyId(m, names::kBaseBody);
  const int ee = bodyId(m, names::kEeBody);
  const int tilt = bodyId(m, names::kTiltBody);

  // z of each moved body's CoM in the base frame changes by the height change; both are leaf
  // bodies (the EE plunger, the tilting assembly), so their own masses are what moves
  const double ee_dz = offsets.ee_tip_height_m - m->body_pos[3 * ee + 2];
  const double tilt_dz = offsets.hinge_height_m - m->body_pos[3 * tilt + 2];
  m->body_pos[3 * ee + 2] = offsets.ee_tip_height_m;
  m->body_pos[3 * tilt + 2] = offsets.hinge_height_m;
  const double moment_kg_m = m->body_mass[ee] * ee_dz + m->body_mass[tilt] * tilt_dz;
  m->body_ipos[3 * base + 2] -= moment_kg_m / m->body_mass[base];
  // the back thrust points (sites carry no mass), relative to their place on the hinge axis
  for (int rotor : {3, 4, 5, 8}) {
    const char* name = names::kRotors[static_cast<std::size_t>(rotor - 1)];
    const int site = mj_name2id(m, mjOBJ_SITE, name);
    if (site < 0) throw SimulationError(std::string("model has no site '") + name + "'");
    m->site_pos[3 * site] = offsets.back_thrust_offset_m;
  }
  mj_setConst(m, d);
}

}  // namespace aerobull::sim
