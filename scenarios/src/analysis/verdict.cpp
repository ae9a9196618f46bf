#include "aerobull/scenarios/analysis/verdict.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace aerobull::scenarios::analysis {

const char* verdictName(Verdict v) {
  switch (v) {
    case Verdict::kStable:
      return "stable";
    case Verdict::kOscillating:
      return "oscillating";
    case Verdict::kUnstable:
      return "unstable";
    case Verdict::kFailed:
      return "failed";
  }
  return "unknown";
}

VerdictResult classify(const VerdictInputs& in, const VerdictRule& rule) {
  for (double t : {rule.noise_std, rule.noise_factor, rule.decay_per_s, rule.growth_unstable_per_s,
                   rule.attitude_error_max_deg})
    if (!(t >= 0.0)) throw std::invalid_argument("classify: negative or NaN threshold");
  if (std::isnan(in.amplitude) || std::isnan(in.attitude_error_max_deg))
    throw std::invalid_argument("classify: NaN amplitude or attitude error (flag a failure)");

  VerdictResult r;
  std::ostringstream why;
  const double threshold = rule.noise_factor * rule.noise_std;
  const bool above_noise = in.amplitude > threshold;
  const double growth = in.envelope_growth_per_s;  // NaN compares false everywhere below
  if (in.failed) {
    r.verdict = Verdict::kFailed;
    why << "failure";
  } else if (in.attitude_error_max_deg > rule.attitude_error_max_deg) {
    r.verdict = Verdict::kUnstable;
    why << "attitude error " << in.attitude_error_max_deg << " deg > "
        << rule.attitude_error_max_deg;
  } else if (above_noise && growth > rule.growth_unstable_per_s) {
    r.verdict = Verdict::kUnstable;
    why << "envelope growth " << growth << " /s > " << rule.growth_unstable_per_s
        << " at amplitude " << in.amplitude << " > " << threshold;
  } else if (above_noise && growth > -rule.decay_per_s) {
    r.verdict = Verdict::kOscillating;
    why << "amplitude " << in.amplitude << " > " << threshold << ", envelope growth " << growth
        << " /s > " << -rule.decay_per_s;
  } else {
    why << "stable";
  }
  r.reason = why.str();
  return r;
}

VerdictResult classifyPhase(bool failed, double attitude_error_max_deg,
                            const std::vector<SignalFigures>& signals, const VerdictRule& rule) {
  if (signals.empty()) throw std::invalid_argument("classifyPhase: no signal to judge");
  // the failure and the attitude error belong to the phase, not to one signal
  VerdictResult phase = classify({failed, 0.0, 0.0, attitude_error_max_deg}, rule);
  if (phase.verdict != Verdict::kStable) return phase;
  for (const SignalFigures& s : signals) {
    VerdictRule own = rule;
    own.noise_std = s.noise_std;
    const VerdictResult r = classify({false, s.amplitude, s.envelope_growth_per_s, 0.0}, own);
    // Verdict's order is its severity
    if (static_cast<int>(r.verdict) > static_cast<int>(phase.verdict)) {
      phase.verdict = r.verdict;
      phase.reason = s.name + ": " + r.reason;
    }
  }
  return phase;
}

}  // namespace aerobull::scenarios::analysis
