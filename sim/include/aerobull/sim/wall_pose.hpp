// The pose of the work surface: one type and one set of defaults for the plant, the scenario
// files and the reference generator.
#pragma once

namespace aerobull::sim {

/// Pose of the work surface (models/scenes/pushing.xml, frame S): the surface passes through
/// (distance_m, 0, pivot_height_m) in W with inward normal x_S = Ry(inclination) e1. The
/// defaults are the scene file's.
struct WallPose {
  double distance_m = 1.5;       ///< x_W of the surface at the pivot [m]
  double inclination_rad = 0.0;  ///< about y_W; 0 vertical, > 0 the surface faces upward [rad]
  double pivot_height_m = 1.0;   ///< z_W of the pivot line [m]
};

}  // namespace aerobull::sim
