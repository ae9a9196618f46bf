// The optimizer wrapper against problems whose optimum is known: a shifted quadratic, an
// optimum on a bound, Rosenbrock, and a region where the cost is NaN.
#include "aerobull/scenarios/calibration/optimizer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "../../common/tolerances.hpp"

namespace aerobull::scenarios::calibration {
namespace {

using test::calibration::kOptimizerRelTol;
using test::calibration::kQuadraticOptimumTol;
using test::calibration::kRosenbrockOptimumTol;

OptimizerOptions options(Algorithm a, int max_evals = 2000) {
  OptimizerOptions o;
  o.algorithm = a;
  o.max_evals = max_evals;
  o.rel_tol = kOptimizerRelTol;
  return o;
}

// curvatures 1 and 4: well conditioned
double shiftedQuadratic(const std::vector<double>& x, double c0, double c1) {
  return (x[0] - c0) * (x[0] - c0) + 4.0 * (x[1] - c1) * (x[1] - c1);
}

class BothAlgorithms : public ::testing::TestWithParam<Algorithm> {};

TEST_P(BothAlgorithms, FindsAShiftedQuadraticsOptimumInside) {
  const auto r =
      minimizeNormalized([](const std::vector<double>& x) { return shiftedQuadratic(x, 0.3, 0.7); },
                         {0.9, 0.1}, options(GetParam()));
  EXPECT_NEAR(r.x_best[0], 0.3, kQuadraticOptimumTol) << r.stop_reason;
  EXPECT_NEAR(r.x_best[1], 0.7, kQuadraticOptimumTol) << r.stop_reason;
  EXPECT_LT(r.history.size(), 2000u) << "stopped by rel_tol, not by max_evals";
}

TEST_P(BothAlgorithms, StopsOnABoundWhenTheOptimumIsOutside) {
  // unconstrained optimum at (1.5, 0.4): the box optimum is (1, 0.4)
  const auto r =
      minimizeNormalized([](const std::vector<double>& x) { return shiftedQuadratic(x, 1.5, 0.4); },
                         {0.2, 0.2}, options(GetParam()));
  EXPECT_NEAR(r.x_best[0], 1.0, kQuadraticOptimumTol);
  EXPECT_LE(r.x_best[0], 1.0) << "never outside the box";
  EXPECT_NEAR(r.x_best[1], 0.4, kQuadraticOptimumTol);
}

TEST_P(BothAlgorithms, FindsRosenbrocksMinimum) {
  // x = -2 + 4u in [-2, 2]^2, minimum at x = (1, 1), i.e. u = (0.75, 0.75)
  auto rosenbrock = [](const std::vector<double>& u) {
    const double x = -2.0 + 4.0 * u[0], y = -2.0 + 4.0 * u[1];
    return (1.0 - x) * (1.0 - x) + 100.0 * (y - x * x) * (y - x * x);
  };
  const auto r = minimizeNormalized(rosenbrock, {0.3, 0.6}, options(GetParam(), 5000));
  EXPECT_NEAR(r.x_best[0], 0.75, kRosenbrockOptimumTol) << r.stop_reason;
  EXPECT_NEAR(r.x_best[1], 0.75, kRosenbrockOptimumTol) << r.stop_reason;
}

TEST_P(BothAlgorithms, OneParameter) {
  const auto r =
      minimizeNormalized([](const std::vector<double>& x) { return (x[0] - 0.42) * (x[0] - 0.42); },
                         {1.0}, options(GetParam()));
  EXPECT_NEAR(r.x_best[0], 0.42, kQuadraticOptimumTol) << r.stop_reason;
}

TEST_P(BothAlgorithms, BacksAwayFromWhereTheCostIsNaN) {
  // a "failed run" region above x0 = 0.8: NaN there, the optimum at its edge's other side
  auto cost = [](const std::vector<double>& x) {
    return x[0] > 0.8 ? std::nan("") : shiftedQuadratic(x, 0.6, 0.5);
  };
  const auto r = minimizeNormalized(cost, {0.5, 0.5}, options(GetParam()));
  EXPECT_NEAR(r.x_best[0], 0.6, kQuadraticOptimumTol);
  for (const Evaluation& e : r.history) {
    EXPECT_TRUE(std::isfinite(e.cost));
    if (e.x[0] > 0.8) {
      EXPECT_EQ(e.cost, kNonFiniteCost);
    }
  }
}

TEST_P(BothAlgorithms, IsDeterministicAndKeepsMaxEvals) {
  auto cost = [](const std::vector<double>& x) { return shiftedQuadratic(x, 0.3, 0.7); };
  const auto a = minimizeNormalized(cost, {0.9, 0.1}, options(GetParam(), 7));
  const auto b = minimizeNormalized(cost, {0.9, 0.1}, options(GetParam(), 7));
  ASSERT_EQ(a.history.size(), 7u);
  ASSERT_EQ(b.history.size(), a.history.size());
  for (std::size_t i = 0; i < a.history.size(); ++i) {
    EXPECT_EQ(a.history[i].x, b.history[i].x) << "evaluation " << i;  // bit for bit
  }
  EXPECT_EQ(a.history.front().x, (std::vector<double>{0.9, 0.1})) << "x0 is evaluated first";
  EXPECT_EQ(a.stop_reason, "max_evals reached");
  for (std::size_t i = 1; i < a.history.size(); ++i) {
    EXPECT_LE(a.history[i].best_cost, a.history[i - 1].best_cost);
  }
}

INSTANTIATE_TEST_SUITE_P(Nlopt, BothAlgorithms,
                         ::testing::Values(Algorithm::kBobyqa, Algorithm::kSbplx),
                         [](const auto& p) { return std::string(algorithmName(p.param)); });

TEST(Optimizer, PassesTheObjectivesExceptionOn) {
  EXPECT_THROW(minimizeNormalized(
                   [](const std::vector<double>&) -> double { throw std::logic_error("boom"); },
                   {0.5}, options(Algorithm::kBobyqa)),
               std::logic_error);
}

TEST(Optimizer, RefusesAnEmptyProblem) {
  EXPECT_THROW(minimizeNormalized([](const std::vector<double>&) { return 0.0; }, {},
                                  options(Algorithm::kBobyqa)),
               std::invalid_argument);
}

}  // namespace
}  // namespace aerobull::scenarios::calibration
