#include "aerobull/sim/stick_slip_friction.hpp"

#include <cmath>
#include <stdexcept>

#include "aerobull/sim/mujoco_error.hpp"

namespace aerobull::sim {

void StickSlipFriction::configure(const mjModel* m, int tip_geom, int wall_geom,
                                  const StickSlipParams& params) {
  const bool finite = std::isfinite(params.static_coefficient) &&
                      std::isfinite(params.kinetic_coefficient) &&
                      std::isfinite(params.slip_speed_m_s) && std::isfinite(params.stick_speed_m_s);
  if (!finite || params.kinetic_coefficient < 0.0 ||
      params.kinetic_coefficient > params.static_coefficient || params.stick_speed_m_s < 0.0 ||
      params.stick_speed_m_s > params.slip_speed_m_s) {
    throw std::invalid_argument(
        "StickSlipFriction: need 0 <= kinetic <= static coefficient and 0 <= stick speed <= slip "
        "speed");
  }
  params_ = params;
  tip_geom_ = tip_geom;
  wall_geom_ = wall_geom;
  pairs_.clear();
  for (int p = 0; p < m->npair; ++p) {
    const bool tip = m->pair_geom1[p] == tip_geom || m->pair_geom2[p] == tip_geom;
    const bool wall = m->pair_geom1[p] == wall_geom || m->pair_geom2[p] == wall_geom;
    if (tip && wall) pairs_.push_back(p);
  }
  if (pairs_.empty()) throw SimulationError("stick-slip: no contact pair between tip and wall");
  reset();
}

void StickSlipFriction::update(mjModel* m, const mjData* d) {
  // the tip's linear velocity in W, less its component along the contact normal
  bool touching = false;
  mjtNum normal[3] = {0.0, 0.0, 0.0}, contact_point[3] = {0.0, 0.0, 0.0};
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    const bool pair = (con.geom1 == tip_geom_ && con.geom2 == wall_geom_) ||
                      (con.geom1 == wall_geom_ && con.geom2 == tip_geom_);
    if (pair && con.dist <= 0.0) {
      touching = true;
      mju_copy3(normal, con.frame);  // first row of the contact frame: the normal
      mju_copy3(contact_point, con.pos);
      break;
    }
  }
  if (!touching) {
    sliding_ = false;
    slip_speed_m_s_ = 0.0;
  } else {
    mjtNum velocity[6];  // [angular; linear], world frame, at the geom's centre
    mj_objectVelocity(m, d, mjOBJ_GEOM, tip_geom_, velocity, 0);
    // at the contact point, which the vehicle's rotation moves too: v + w x (p_c - p_geom)
    const mjtNum* w = velocity;
    mjtNum r[3], w_x_r[3], v[3];
    mju_sub3(r, contact_point, d->geom_xpos + 3 * tip_geom_);
    mju_cross(w_x_r, w, r);
    mju_add3(v, velocity + 3, w_x_r);
    const mjtNum v_n = mju_dot3(v, normal);
    mjtNum v_t[3] = {v[0] - v_n * normal[0], v[1] - v_n * normal[1], v[2] - v_n * normal[2]};
    slip_speed_m_s_ = mju_norm3(v_t);
    if (!sliding_ && slip_speed_m_s_ > params_.slip_speed_m_s) sliding_ = true;
    if (sliding_ && slip_speed_m_s_ < params_.stick_speed_m_s) sliding_ = false;
  }
  const double mu = coefficient();
  for (int p : pairs_) {
    m->pair_friction[5 * p] = mu;
    m->pair_friction[5 * p + 1] = mu;
  }
}

}  // namespace aerobull::sim
