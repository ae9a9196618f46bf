#include "aerobull/scenarios/analysis/jacobian.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "../../common/tolerances.hpp"
#include "aerobull/scenarios/analysis/modal.hpp"
#include "mass_spring.hpp"

namespace aerobull::scenarios::analysis {
namespace {

using namespace testing;
using test::kEps;

TEST(AnalysisJacobian, LinearMapIsRecoveredToRoundOff) {
  // f(x) = A_d x is affine, so the central difference has no truncation error; what is left is
  // round-off: f(x0 +- h e_i) each carry ~ 2 eps |A|_inf |x|_inf, their difference over 2 h
  const Eigen::MatrixXd A = discreteMap(kKx_N_m, kDx_Ns_m);
  const Eigen::Vector2d x0(0.3, -0.2);
  const Eigen::Vector2d step(1e-6, 1e-6);
  const Eigen::MatrixXd J = centralDifferenceJacobian(
      [&A](const Eigen::VectorXd& x) { return Eigen::VectorXd(A * x); }, x0, step);
  const double x_inf = x0.cwiseAbs().maxCoeff() + step.maxCoeff();
  const double tol = 4 * kEps * A.cwiseAbs().rowwise().sum().maxCoeff() * x_inf / step.minCoeff();
  EXPECT_LT((J - A).cwiseAbs().maxCoeff(), tol);
  EXPECT_LT(tol, test::kSharpAffineJacobianTol);

  // and through the modal analysis the finite-difference map gives the closed-form pole
  const auto modes = modalAnalysis(J, kPeriod_s, {"x", "vx"}, Eigen::Vector2d(1, 1));
  const std::complex<double> s = pole(kKx_N_m, kDx_Ns_m, true);
  // |dz| <= |J - A| moves s by |dz| / (|z| T), |z| ~ 1
  EXPECT_LT(std::abs(modes[0].s_per_s() - s), 2 * tol / kPeriod_s);
}

TEST(AnalysisJacobian, NonlinearMapWithinTruncationBound) {
  // f = [sin(a) b, a^2 + e^b]: J = [[cos(a) b, sin(a)], [2 a, e^b]]; the central difference errs
  // by h^2 / 6 |f'''| with |f'''| <= max(|b|, e^b) along the axes, plus round-off eps |f| / h
  const auto f = [](const Eigen::VectorXd& x) {
    return Eigen::VectorXd(Eigen::Vector2d(std::sin(x[0]) * x[1], x[0] * x[0] + std::exp(x[1])));
  };
  const Eigen::Vector2d x0(0.7, 0.4);
  const double h = 1e-4;
  const Eigen::MatrixXd J = centralDifferenceJacobian(f, x0, Eigen::Vector2d(h, h));
  Eigen::Matrix2d exact;
  exact << std::cos(x0[0]) * x0[1], std::sin(x0[0]), 2 * x0[0], std::exp(x0[1]);
  const double tol = h * h / 6 * std::exp(x0[1]) + 4 * kEps * f(x0).cwiseAbs().maxCoeff() / h;
  EXPECT_LT((J - exact).cwiseAbs().maxCoeff(), tol);
  // a forward difference would err by h / 2 |f''| ~ 3e-5: the bound tells them apart
  EXPECT_LT(tol, test::kCentralDifferenceBoundMax);
}

TEST(AnalysisJacobian, StepIsTheLargerOfAbsoluteAndRelative) {
  // a spy records where f is evaluated: h_i = max(abs_i, rel |x0_i|)
  std::vector<Eigen::VectorXd> calls;
  const auto spy = [&calls](const Eigen::VectorXd& x) {
    calls.push_back(x);
    return x;
  };
  const Eigen::Vector2d x0(1e6, 0.0);
  const double rel_step = 1e-6;
  const Eigen::MatrixXd J =
      centralDifferenceJacobian(spy, x0, Eigen::Vector2d(1e-3, 1e-3), rel_step);
  ASSERT_EQ(calls.size(), 4u);
  EXPECT_NEAR(calls[0][0] - x0[0], 1.0, kEps * x0[0]);  // rel 1e-6 x 1e6 = 1 > 1e-3
  EXPECT_NEAR(x0[0] - calls[1][0], 1.0, kEps * x0[0]);  // one rounding of x0 +- h
  EXPECT_NEAR(calls[2][1] - x0[1], 1e-3, kEps);         // x0 = 0: the absolute step holds
  EXPECT_NEAR(x0[1] - calls[3][1], 1e-3, kEps);
  EXPECT_NEAR(calls[0][1], x0[1], test::kExactTol);  // one component at a time
  EXPECT_LT((J - Eigen::Matrix2d::Identity()).cwiseAbs().maxCoeff(), test::kIdentityJacobianTol);
}

TEST(AnalysisJacobian, RejectsBadInput) {
  const auto id = [](const Eigen::VectorXd& x) { return x; };
  EXPECT_THROW(centralDifferenceJacobian(id, Eigen::VectorXd(), Eigen::VectorXd()),
               std::invalid_argument);
  EXPECT_THROW(centralDifferenceJacobian(id, Eigen::Vector2d(0, 0), Eigen::Vector2d(1e-6, 0)),
               std::invalid_argument);
  EXPECT_THROW(centralDifferenceJacobian(id, Eigen::Vector2d(0, 0), Eigen::VectorXd::Ones(3)),
               std::invalid_argument);
  const auto nan = [](const Eigen::VectorXd& x) {
    return Eigen::VectorXd(x * std::numeric_limits<double>::quiet_NaN());
  };
  EXPECT_THROW(centralDifferenceJacobian(nan, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)),
               std::invalid_argument);
}

}  // namespace
}  // namespace aerobull::scenarios::analysis
