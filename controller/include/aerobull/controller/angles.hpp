// The angle constants of the whole project: radians inside the code, degrees only at the edges
// (files, plots, flags, messages), converted with these and nowhere else.
#pragma once

namespace aerobull::controller {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kRadToDeg = 180.0 / kPi;  ///< [deg/rad]
inline constexpr double kDegToRad = kPi / 180.0;  ///< [rad/deg]

}  // namespace aerobull::controller
