#include "aerobull/render/overlays.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace aerobull::render {

namespace {

// Arrows shorter than this are not drawn [m]: a zero-length connector has no direction.
constexpr double kMinArrowLength_m = 1e-4;

// appends "text\n" (or just text for the first line) at offset `used`, truncating safely
void appendLine(char* buffer, std::size_t size, std::size_t& used, const char* text) {
  if (size == 0 || used + 1 >= size) {
    return;
  }
  const int written = std::snprintf(buffer + used, size - used, used == 0 ? "%s" : "\n%s", text);
  if (written > 0) {
    used = std::min(size - 1, used + static_cast<std::size_t>(written));
  }
}

// whether geom `g` belongs to a body tree whose root moves freely (a free joint)
bool isOnFreeBody(const mjModel* m, int g) {
  const int root = m->body_rootid[m->geom_bodyid[g]];
  const int joint = m->body_jntadr[root];
  return joint >= 0 && m->jnt_type[joint] == mjJNT_FREE;
}

}  // namespace

Overlay& Overlay::add(const char* label, double value, const char* unit, int decimals) {
  if (count >= kMaxValues) {
    throw std::length_error("overlay: more than " + std::to_string(kMaxValues) + " values");
  }
  values[count++] = OverlayValue{label, value, unit, decimals};
  return *this;
}

Overlay makeScenarioOverlay(std::string_view phase, double delta_p_m, double plate_position_m,
                            double pushing_force_N) {
  Overlay overlay;
  overlay.phase = phase;
  overlay.add("delta_p", delta_p_m, "m", 3)
      .add("plate l", plate_position_m, "m", 3)
      .add("force", pushing_force_N, "N", 1);
  return overlay;
}

void formatOverlay(const Overlay& overlay, double sim_time_s, char* labels, std::size_t labels_size,
                   char* values, std::size_t values_size) {
  std::size_t labels_used = 0;
  std::size_t values_used = 0;
  if (labels_size > 0) {
    labels[0] = '\0';
  }
  if (values_size > 0) {
    values[0] = '\0';
  }
  // one line holds a formatted value: sign, digits, decimals, unit
  constexpr std::size_t kLineSize = 96;
  char line[kLineSize];

  // time first: every frame says where it is in the run
  appendLine(labels, labels_size, labels_used, "time");
  std::snprintf(line, kLineSize, "%.3f s", sim_time_s);
  appendLine(values, values_size, values_used, line);

  if (!overlay.phase.empty()) {
    appendLine(labels, labels_size, labels_used, "phase");
    std::snprintf(line, kLineSize, "%.*s", static_cast<int>(overlay.phase.size()),
                  overlay.phase.data());
    appendLine(values, values_size, values_used, line);
  }

  for (std::size_t i = 0; i < overlay.count && i < Overlay::kMaxValues; ++i) {
    const OverlayValue& v = overlay.values[i];
    appendLine(labels, labels_size, labels_used, v.label != nullptr ? v.label : "");
    const char* unit = v.unit != nullptr ? v.unit : "";
    if (std::isfinite(v.value)) {
      // a value that rounds to zero shows as 0.000, never -0.000 (a plate at rest)
      const double shown =
          std::fabs(v.value) < 0.5 * std::pow(10.0, -std::max(0, v.decimals)) ? 0.0 : v.value;
      std::snprintf(line, kLineSize, "%.*f %s", std::max(0, v.decimals), shown, unit);
    } else {
      std::snprintf(line, kLineSize, "-- %s", unit);
    }
    appendLine(values, values_size, values_used, line);
  }
}

void drawOverlay(const Overlay& overlay, double sim_time_s, const mjrRect& viewport,
                 const mjrContext& con) {
  char labels[mjMAXOVERLAY];
  char values[mjMAXOVERLAY];
  formatOverlay(overlay, sim_time_s, labels, sizeof(labels), values, sizeof(values));
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, labels, values, &con);
}

void setContactForceArrowScale(mjModel* m, double arrow_m_per_N, double arrow_width_m) {
  m->vis.map.force = static_cast<float>(arrow_m_per_N * m->stat.meanmass);
  if (m->stat.meansize > 0) {
    m->vis.scale.forcewidth = static_cast<float>(arrow_width_m / m->stat.meansize);
  }
}

int addContactForceArrows(const mjModel* m, const mjData* d, const ContactArrowSettings& settings,
                          mjvScene* scn) {
  int added = 0;
  for (int i = 0; i < d->ncon && scn->ngeom < scn->maxgeom; ++i) {
    const mjContact& con = d->contact[i];
    if (con.exclude != 0 || con.efc_address < 0) {
      continue;  // not a constraint this step: no force
    }
    mjtNum force[6];
    mj_contactForce(m, d, i, force);  // contact frame: force[0] is the normal force
    const double normal_N = force[0];
    if (normal_N < settings.min_force_N) {
      continue;
    }
    // frame row 0 is the normal from geom1 to geom2: geom1 pushes geom2 along it. Draw the
    // push of the free-flying body (the vehicle) on the other geom, shaft on the vehicle's
    // side, so the arrow is never inside the wall or the floor
    const mjtNum* normal = con.frame;
    const double sign = isOnFreeBody(m, con.geom2) && !isOnFreeBody(m, con.geom1) ? -1.0 : 1.0;
    const mjtNum n[3] = {sign * normal[0], sign * normal[1], sign * normal[2]};
    const double length_m = normal_N * settings.arrow_m_per_N;
    const mjtNum* to = con.pos;
    mjvGeom* geom = scn->geoms + scn->ngeom;
    mjv_initGeom(geom, mjGEOM_ARROW, nullptr, nullptr, nullptr, settings.rgba.data());
    mjv_makeConnector(geom, mjGEOM_ARROW, settings.arrow_width_m, to[0] - n[0] * length_m,
                      to[1] - n[1] * length_m, to[2] - n[2] * length_m, to[0], to[1], to[2]);
    if (settings.label) {
      std::snprintf(geom->label, sizeof(geom->label), "%.1f N", normal_N);
    }
    geom->category = mjCAT_DECOR;
    geom->objtype = mjOBJ_UNKNOWN;
    geom->objid = -1;
    geom->segid = scn->ngeom;
    geom->transparent = 0;
    geom->camdist = 0;
    ++scn->ngeom;
    ++added;
  }
  return added;
}

int addThrustArrows(const mjModel* m, const mjData* d, const ThrustArrowSettings& settings,
                    mjvScene* scn) {
  int added = 0;
  const std::size_t prefix_size = settings.actuator_prefix.size();
  for (int i = 0; i < m->nu; ++i) {
    // rotors are site actuators named rotor1..rotor8 (DESIGN.md)
    if (m->actuator_trntype[i] != mjTRN_SITE) {
      continue;
    }
    const char* name = mj_id2name(m, mjOBJ_ACTUATOR, i);
    if (name == nullptr || std::strncmp(name, settings.actuator_prefix.c_str(), prefix_size) != 0) {
      continue;
    }
    if (scn->ngeom >= scn->maxgeom) {
      break;
    }

    // force direction: the gear's linear part in the site frame, rotated to world
    const auto actuator = static_cast<std::ptrdiff_t>(i);
    const auto site = static_cast<std::ptrdiff_t>(m->actuator_trnid[2 * actuator]);
    const mjtNum* gear = m->actuator_gear + 6 * actuator;
    mjtNum dir_W[3];
    mju_rotVecMat(dir_W, gear, d->site_xmat + 9 * site);
    const mjtNum gear_norm = mju_normalize3(dir_W);
    const double length_m = d->actuator_force[i] * gear_norm * settings.arrow_m_per_N;
    if (std::fabs(length_m) < kMinArrowLength_m) {
      continue;
    }

    // arrow from the rotor along its thrust (against it for a negative force)
    const mjtNum* from = d->site_xpos + 3 * site;
    mjvGeom* geom = scn->geoms + scn->ngeom;
    mjv_initGeom(geom, mjGEOM_ARROW, nullptr, nullptr, nullptr, settings.rgba.data());
    mjv_makeConnector(geom, mjGEOM_ARROW, settings.arrow_width_m, from[0], from[1], from[2],
                      from[0] + dir_W[0] * length_m, from[1] + dir_W[1] * length_m,
                      from[2] + dir_W[2] * length_m);
    geom->category = mjCAT_DECOR;
    geom->objtype = mjOBJ_ACTUATOR;
    geom->objid = i;
    geom->segid = scn->ngeom;
    geom->transparent = 0;
    geom->camdist = 0;
    ++scn->ngeom;
    ++added;
  }
  return added;
}

}  // namespace aerobull::render
