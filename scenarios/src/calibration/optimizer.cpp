#include "aerobull/scenarios/calibration/optimizer.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>

namespace aerobull::scenarios::calibration {
namespace {

// NLopt seeds its own generator from the clock unless told; the local methods used here draw
// nothing, but a fixed seed keeps that true if an algorithm that does is added
constexpr unsigned long kNloptSeed = 1;

std::string reasonOf(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "converged";
    case nlopt::STOPVAL_REACHED:
      return "stopval reached";
    case nlopt::FTOL_REACHED:
      return "rel_tol reached (cost change)";
    case nlopt::XTOL_REACHED:
      return "rel_tol reached (step size)";
    case nlopt::MAXEVAL_REACHED:
      return "max_evals reached";
    case nlopt::MAXTIME_REACHED:
      return "max time reached";
    default:
      return "stopped (NLopt code " + std::to_string(static_cast<int>(r)) + ")";
  }
}

}  // namespace

const char* algorithmName(Algorithm a) { return a == Algorithm::kBobyqa ? "bobyqa" : "sbplx"; }

OptimizerResult minimizeNormalized(const Objective& objective, const std::vector<double>& x0,
                                   const OptimizerOptions& options) {
  if (x0.empty()) throw std::invalid_argument("calibration: no parameters to optimize");
  if (options.max_evals < 1) throw std::invalid_argument("calibration: max_evals must be >= 1");
  const unsigned n = static_cast<unsigned>(x0.size());
  nlopt::srand(kNloptSeed);
  nlopt::opt opt(options.algorithm == Algorithm::kBobyqa ? nlopt::LN_BOBYQA : nlopt::LN_SBPLX, n);
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  // the budget is counted here (evaluations of new points); NLopt's count also holds its look
  // at the start, which is not run again
  opt.set_maxeval(options.max_evals + 1);
  opt.set_xtol_abs(options.rel_tol);
  opt.set_ftol_rel(options.rel_tol);

  // a fixed first step (no scaling from x0), so the sequence of points depends on nothing else
  opt.set_initial_step(std::vector<double>(n, options.initial_step));

  std::vector<double> start(x0);
  for (double& v : start) v = std::clamp(std::isfinite(v) ? v : 0.5, 0.0, 1.0);

  OptimizerResult result;
  std::exception_ptr failure;
  bool budget_spent = false;
  auto record = [&](const std::vector<double>& at) {
    double cost = objective(at);
    if (!std::isfinite(cost)) cost = kNonFiniteCost;
    const double best =
        result.history.empty() ? cost : std::min(cost, result.history.back().best_cost);
    if (result.history.empty() || cost < result.cost_best) {
      result.x_best = at;
      result.cost_best = cost;
    }
    result.history.push_back({at, cost, best});
    return cost;
  };
  // the initial point is evaluated first, as given: BOBYQA moves a start that lies closer to
  // a bound than its first step, and the caller wants the cost of its own start
  record(start);
  const double x0_cost = result.history.front().cost;

  auto call = [&](const std::vector<double>& at) -> double {
    if (at == start) return x0_cost;  // NLopt's own look at the start: no second run
    if (static_cast<int>(result.history.size()) >= options.max_evals) {
      budget_spent = true;
      throw nlopt::forced_stop();
    }
    try {
      return record(at);
    } catch (...) {
      failure = std::current_exception();
      throw nlopt::forced_stop();
    }
  };
  using Call = decltype(call);
  opt.set_min_objective(
      [](unsigned dim, const double* at, double* /*grad: derivative-free methods pass none*/,
         void* data) { return (*static_cast<Call*>(data))(std::vector<double>(at, at + dim)); },
      &call);

  // NLopt works in x (it may use it as scratch), the start stays as it was
  std::vector<double> x(start);
  double f = 0.0;
  if (options.max_evals <= 1) {
    result.stop_reason = "max_evals reached";
    return result;
  }
  try {
    result.stop_reason = reasonOf(opt.optimize(x, f));
  } catch (const nlopt::forced_stop&) {
    if (failure) std::rethrow_exception(failure);
    result.stop_reason = budget_spent ? "max_evals reached" : "forced stop";
  } catch (const nlopt::roundoff_limited&) {
    result.stop_reason = "roundoff limited";
  } catch (const std::exception& e) {
    if (failure) std::rethrow_exception(failure);
    result.stop_reason = std::string("stopped: ") + e.what();
  }
  if (failure) std::rethrow_exception(failure);
  return result;
}

}  // namespace aerobull::scenarios::calibration
