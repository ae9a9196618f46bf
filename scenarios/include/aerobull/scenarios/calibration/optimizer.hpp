// The calibration's optimizer: NLopt's derivative-free local methods (BOBYQA, Sbplx) on the
// unit box. Callers map their parameters to [0, 1] over their bounds; the optimizer never sees
// physical units. Deterministic: fixed initial step, no random restarts, NLopt's seed fixed.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace aerobull::scenarios::calibration {

enum class Algorithm {
  kBobyqa,  ///< NLopt LN_BOBYQA: quadratic trust-region model, fewest evaluations when smooth
  kSbplx    ///< NLopt LN_SBPLX: Nelder-Mead on subspaces, more robust to noise and kinks
};

/// "bobyqa" | "sbplx".
const char* algorithmName(Algorithm a);

/// A stand-in for a cost that could not be computed (NaN or inf from the objective): large and
/// finite, so the optimizer backs away from the point instead of stopping on it.
inline constexpr double kNonFiniteCost = 1e12;

struct OptimizerOptions {
  Algorithm algorithm = Algorithm::kBobyqa;
  int max_evals = 60;  ///< objective evaluations, the initial point included (>= 1)
  /// Stops when a step moves every normalized coordinate by less than rel_tol (a fraction of
  /// each parameter's bounds range), or changes the cost by less than rel_tol x |cost|.
  double rel_tol = 1e-3;
  /// First step in normalized coordinates (a fifth of every range): large enough to see the
  /// cost change through the ~0.05 N force noise, small enough to stay local.
  double initial_step = 0.2;
};

/// One call of the objective, in call order.
struct Evaluation {
  std::vector<double> x;   ///< normalized point, in [0, 1]^n
  double cost = 0.0;       ///< as returned (non-finite ones replaced by kNonFiniteCost)
  double best_cost = 0.0;  ///< lowest cost up to and including this call
};

struct OptimizerResult {
  std::vector<double> x_best;  ///< normalized
  double cost_best = 0.0;
  std::vector<Evaluation> history;
  std::string stop_reason;  ///< "rel_tol reached", "max_evals reached", ...
};

/// The cost of a normalized point. May throw: the exception ends the optimization and is
/// passed on to the caller of minimizeNormalized.
using Objective = std::function<double(const std::vector<double>& x)>;

/// Minimizes `objective` over [0, 1]^n from x0 (clamped into the box). The first evaluation is
/// x0 itself. Throws std::invalid_argument for an empty x0 or max_evals < 1, and
/// std::runtime_error when NLopt refuses the problem.
OptimizerResult minimizeNormalized(const Objective& objective, const std::vector<double>& x0,
                                   const OptimizerOptions& options);

}  // namespace aerobull::scenarios::calibration
