// The closed-form system the modal and Jacobian tests check against: m s^2 + D s + K with the
// paper's impedance gains, discretized exactly (zero-order hold of the autonomous system,
// A_d = exp(A_c T)) over the 250 Hz control period.
#pragma once

#include <unsupported/Eigen/MatrixFunctions>

#include <Eigen/Dense>
#include <complex>

namespace aerobull::scenarios::analysis::testing {

inline constexpr double kMass_kg = 3.12;                  ///< the vehicle's mass
inline constexpr double kPeriod_s = 0.004;                ///< control period
inline constexpr double kKx_N_m = 22.0, kDx_Ns_m = 10.0;  ///< x axis gains
inline constexpr double kKz_N_m = 80.0, kDz_Ns_m = 45.0;  ///< z axis gains

/// State [position, velocity]: x' = v, v' = -(K x + D v) / m.
inline Eigen::Matrix2d continuousMap(double K, double D, double m = kMass_kg) {
  Eigen::Matrix2d A;
  A << 0.0, 1.0, -K / m, -D / m;
  return A;
}

inline Eigen::MatrixXd discreteMap(double K, double D, double T = kPeriod_s) {
  const Eigen::MatrixXd AT = continuousMap(K, D) * T;
  return AT.exp();
}

/// Roots of m s^2 + D s + K: (-D +- sqrt(D^2 - 4 m K)) / (2 m); `upper` takes +.
inline std::complex<double> pole(double K, double D, bool upper, double m = kMass_kg) {
  const std::complex<double> root = std::sqrt(std::complex<double>(D * D - 4.0 * m * K, 0.0));
  return (-D + (upper ? root : -root)) / (2.0 * m);
}

}  // namespace aerobull::scenarios::analysis::testing
