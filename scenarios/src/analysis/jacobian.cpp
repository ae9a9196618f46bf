#include "aerobull/scenarios/analysis/jacobian.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aerobull::scenarios::analysis {
namespace {

Eigen::VectorXd evaluate(const VectorMap& f, const Eigen::VectorXd& x, Eigen::Index rows) {
  Eigen::VectorXd y = f(x);
  if (rows >= 0 && y.size() != rows)
    throw std::invalid_argument("centralDifferenceJacobian: f changed its output size");
  if (!y.allFinite()) throw std::invalid_argument("centralDifferenceJacobian: f is not finite");
  return y;
}

}  // namespace

Eigen::MatrixXd centralDifferenceJacobian(const VectorMap& f, const Eigen::VectorXd& x0,
                                          const Eigen::VectorXd& abs_step, double rel_step) {
  if (x0.size() == 0 || !x0.allFinite())
    throw std::invalid_argument("centralDifferenceJacobian: x0 empty or not finite");
  if (abs_step.size() != x0.size())
    throw std::invalid_argument("centralDifferenceJacobian: abs_step size differs from x0");
  for (Eigen::Index i = 0; i < abs_step.size(); ++i)
    if (!(std::isfinite(abs_step[i]) && abs_step[i] > 0.0))
      throw std::invalid_argument("centralDifferenceJacobian: abs_step must be finite, > 0");
  if (!(std::isfinite(rel_step) && rel_step >= 0.0))
    throw std::invalid_argument("centralDifferenceJacobian: rel_step must be finite, >= 0");

  Eigen::MatrixXd J;
  Eigen::VectorXd x = x0;
  for (Eigen::Index i = 0; i < x0.size(); ++i) {
    // the step actually taken is (x0 + h) - x0, exact in floating point, so the quotient
    // divides by the perturbation f saw
    const double h = std::max(abs_step[i], rel_step * std::abs(x0[i]));
    x[i] = x0[i] + h;
    const double h_plus = x[i] - x0[i];
    const Eigen::VectorXd f_plus = evaluate(f, x, J.size() ? J.rows() : -1);
    if (J.size() == 0) J.resize(f_plus.size(), x0.size());
    x[i] = x0[i] - h;
    const double h_minus = x0[i] - x[i];
    const Eigen::VectorXd f_minus = evaluate(f, x, J.rows());
    x[i] = x0[i];
    J.col(i) = (f_plus - f_minus) / (h_plus + h_minus);
  }
  return J;
}

}  // namespace aerobull::scenarios::analysis
