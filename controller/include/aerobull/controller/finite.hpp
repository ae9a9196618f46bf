// Whether a State or a Reference can be computed with: every field finite. The controller, the
// vehicle's real-time loop and the simulation's failure monitor all ask this one question.
#pragma once

#include <cmath>

#include "aerobull/controller/types.hpp"

namespace aerobull::controller {

/// Pose, twist, plate position and tilt all finite.
inline bool isFinite(const State& s) {
  return s.p_WB_W.allFinite() && s.v_WB_W.allFinite() && s.R_WB.allFinite() && s.w_B.allFinite() &&
         std::isfinite(s.plate_position_m) && std::isfinite(s.tilt_rad);
}

/// Setpoints, feed-forwards, attitude references and the plate target all finite.
inline bool isFinite(const Reference& r) {
  return r.p_W.allFinite() && r.v_W.allFinite() && r.a_W.allFinite() && r.w_B.allFinite() &&
         r.dw_B.allFinite() && std::isfinite(r.pitch_rad) && std::isfinite(r.yaw_rad) &&
         std::isfinite(r.plate_position_m);
}

}  // namespace aerobull::controller
