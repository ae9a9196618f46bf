// Central-difference Jacobian of a map f: R^n -> R^m, for linearizing the closed loop over one
// control period around a settled point (modal.hpp reads the result).
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <functional>
#include <limits>

namespace aerobull::scenarios::analysis {

using VectorMap = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

/// Default relative step: cbrt(machine epsilon) ~ 6e-6, the step that balances the central
/// difference's truncation error (h^2 / 6 |f'''|) against its round-off (eps |f| / h) for
/// O(1) scales of f and its derivatives.
inline const double kCentralDifferenceRelStep = std::cbrt(std::numeric_limits<double>::epsilon());

/// J(:, i) = (f(x0 + h_i e_i) - f(x0 - h_i e_i)) / (2 h_i) with h_i = max(abs_step[i],
/// rel_step x |x0[i]|): abs_step carries the state's unit and scale (e.g. 1e-6 m, 1e-6 rad)
/// and holds where x0[i] is near zero; rel_step takes over for large components. Error per
/// entry: h_i^2 / 6 |d^3 f / dx_i^3| (zero for an affine f) plus about eps |f| / h_i.
/// Calls f 2 n times, in the order +e_0, -e_0, +e_1, ...
/// Throws std::invalid_argument when x0 is empty or non-finite, abs_step does not have x0's
/// size or holds a value that is not finite and positive, rel_step is negative or not finite,
/// or f returns vectors of different sizes or with non-finite entries.
Eigen::MatrixXd centralDifferenceJacobian(const VectorMap& f, const Eigen::VectorXd& x0,
                                          const Eigen::VectorXd& abs_step,
                                          double rel_step = kCentralDifferenceRelStep);

}  // namespace aerobull::scenarios::analysis
