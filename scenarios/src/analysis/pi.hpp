// pi for the analysis files (the analysis library sees Eigen and the standard library only, so
// not controller/angles.hpp; C++17 has no std::numbers).
#pragma once

namespace aerobull::scenarios::analysis {

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace aerobull::scenarios::analysis
