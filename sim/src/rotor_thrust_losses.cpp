#include "aerobull/sim/rotor_thrust_losses.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "aerobull/controller/angles.hpp"
#include "aerobull/sim/model_names.hpp"
#include "aerobull/sim/mujoco_error.hpp"
#include "aerobull/sim/plant_option_bounds.hpp"

namespace aerobull::sim {
namespace {

/// Half the chord of the disc at u: sqrt(R^2 - u^2).
double halfChord(double radius_m, double u) {
  return std::sqrt(std::max(0.0, radius_m * radius_m - u * u));
}

/// Antiderivative of halfChord: (u s + R^2 asin(u / R)) / 2.
double halfChordIntegral(double radius_m, double u) {
  const double x = std::clamp(u / radius_m, -1.0, 1.0);
  return 0.5 * (u * halfChord(radius_m, u) + radius_m * radius_m * std::asin(x));
}

}  // namespace

double discFractionInside(double radius_m, const DiscPlaneRect& rect) {
  const double R = radius_m;
  const double a = std::max(rect.u0, -R), b = std::min(rect.u1, R);
  if (!(a < b) || !(rect.v0 < rect.v1)) return 0.0;
  // Between these breakpoints the clipped chord [max(v0, -s), min(v1, s)] keeps one form, so
  // each piece integrates in closed form.
  // at most the two ends and two crossings per rectangle edge; no heap (Plant::step calls this)
  std::array<double, 6> cuts{a, b};
  std::size_t n = 2;
  for (const double c : {rect.v0, rect.v1}) {
    if (std::abs(c) < R) {
      const double u = halfChord(R, c);
      for (const double uc : {-u, u}) {
        if (uc > a && uc < b) cuts[n++] = uc;
      }
    }
  }
  // insertion sort of at most 6 values (std::sort's threshold path trips GCC 12's
  // -Warray-bounds on so short an array)
  for (std::size_t i = 1; i < n; ++i) {
    for (std::size_t j = i; j > 0 && cuts[j] < cuts[j - 1]; --j) std::swap(cuts[j], cuts[j - 1]);
  }
  double area_m2 = 0.0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double lo = cuts[k], hi = cuts[k + 1];
    if (!(hi > lo)) continue;
    const double s = halfChord(R, 0.5 * (lo + hi));
    if (std::min(rect.v1, s) <= std::max(rect.v0, -s)) continue;
    const double chord_integral = halfChordIntegral(R, hi) - halfChordIntegral(R, lo);
    const double top = rect.v1 < s ? rect.v1 * (hi - lo) : chord_integral;
    const double bottom = rect.v0 > -s ? rect.v0 * (hi - lo) : -chord_integral;
    area_m2 += top - bottom;
  }
  return area_m2 / (controller::kPi * R * R);
}

DiscPlaneRect plateShadowOnDisc(const Eigen::Vector3d& centre_B, const Eigen::Vector3d& axis_B,
                                const Eigen::Vector3d& plate_centre_B, double half_length_m,
                                double half_width_m) {
  const double nx = axis_B.x(), nz = axis_B.z();
  const double dz = plate_centre_B.z() - centre_B.z();
  double x0 = plate_centre_B.x() - half_length_m, x1 = plate_centre_B.x() + half_length_m;
  // keep the part of the face upstream of the disc plane: (x - cx) nx + dz nz > 0
  if (nx > 0.0) {
    x0 = std::max(x0, centre_B.x() - dz * nz / nx);
  } else if (nx < 0.0) {
    x1 = std::min(x1, centre_B.x() - dz * nz / nx);
  } else if (!(dz * nz > 0.0)) {
    return {};
  }
  if (!(x0 < x1)) return {};
  // u = (p - c) . (nz, 0, -nx), v = (p - c) . y_B
  const double ua = (x0 - centre_B.x()) * nz - dz * nx;
  const double ub = (x1 - centre_B.x()) * nz - dz * nx;
  DiscPlaneRect rect;
  rect.u0 = std::min(ua, ub);
  rect.u1 = std::max(ua, ub);
  rect.v0 = plate_centre_B.y() - half_width_m - centre_B.y();
  rect.v1 = plate_centre_B.y() + half_width_m - centre_B.y();
  return rect;
}

void RotorThrustLosses::configure(const mjModel* m, const RotorThrustLossParams& params) {
  namespace b = bounds;
  b::requireWithin(params.coaxial_lower_thrust_ratio, b::kMinCoaxialLowerThrustRatio, 1.0,
                   "RotorThrustLosses: coaxial_lower_thrust_ratio");
  b::requireWithin(params.plate_inflow_loss, 0.0, 1.0, "RotorThrustLosses: plate_inflow_loss");
  if (!std::isnan(params.plate_width_m)) {
    b::requireWithin(params.plate_width_m, b::kMinPlateWidth_m, b::kMaxPlateWidth_m,
                     "RotorThrustLosses: plate_width_m");
  }
  params_ = params;
  factors_.fill(1.0);
  shadow_.fill(0.0);
  for (int i = 0; i < controller::kNumRotors; ++i) {
    const char* name = names::kRotors[static_cast<std::size_t>(i)];
    site_[i] = mj_name2id(m, mjOBJ_SITE, name);
    if (site_[i] < 0) throw SimulationError(std::string("model has no site '") + name + "'");
  }
  base_body_ = mj_name2id(m, mjOBJ_BODY, names::kBaseBody);
  plate_geom_ = mj_name2id(m, mjOBJ_GEOM, names::kPlateCrashGeom);
  if (params.plate_inflow_loss != 0.0 &&
      (plate_geom_ < 0 || m->geom_type[plate_geom_] != mjGEOM_BOX)) {
    throw SimulationError(std::string("plate_inflow_loss needs the plate's box geom '") +
                          names::kPlateCrashGeom + "'");
  }
  if (plate_geom_ >= 0) {
    half_length_m_ = m->geom_size[3 * plate_geom_];
    half_width_m_ = std::isnan(params.plate_width_m) ? m->geom_size[3 * plate_geom_ + 1]
                                                     : 0.5 * params.plate_width_m;
    half_height_m_ = m->geom_size[3 * plate_geom_ + 2];
  }
}

void RotorThrustLosses::update(const mjModel*, const mjData* d) {
  if (!params_.enabled()) return;
  const Eigen::Map<const Eigen::Vector3d> base_W(d->xpos + 3 * base_body_);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WB(d->xmat +
                                                                            9 * base_body_);
  Eigen::Vector3d plate_top_B = Eigen::Vector3d::Zero();
  if (plate_geom_ >= 0) {
    const Eigen::Map<const Eigen::Vector3d> plate_W(d->geom_xpos + 3 * plate_geom_);
    plate_top_B = R_WB.transpose() * (plate_W - base_W) + Eigen::Vector3d(0, 0, half_height_m_);
  }
  for (int i = 0; i < controller::kNumRotors; ++i) {
    const int rotor = i + 1;
    double factor = isLowerRotor(rotor) ? params_.coaxial_lower_thrust_ratio : 1.0;
    double shadow = 0.0;
    if (params_.plate_inflow_loss != 0.0 && isBackRotor(rotor)) {
      const int s = site_[i];
      const Eigen::Map<const Eigen::Vector3d> site_W(d->site_xpos + 3 * s);
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WS(d->site_xmat +
                                                                                9 * s);
      const Eigen::Vector3d centre_B = R_WB.transpose() * (site_W - base_W);
      const Eigen::Vector3d axis_B = R_WB.transpose() * R_WS.col(2);
      shadow = discFractionInside(kPropRadius_m, plateShadowOnDisc(centre_B, axis_B, plate_top_B,
                                                                   half_length_m_, half_width_m_));
      factor *= 1.0 - params_.plate_inflow_loss * shadow;
    }
    factors_[static_cast<std::size_t>(i)] = factor;
    shadow_[static_cast<std::size_t>(i)] = shadow;
  }
}

}  // namespace aerobull::sim
