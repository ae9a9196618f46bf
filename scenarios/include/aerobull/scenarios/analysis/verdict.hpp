// The four-valued verdict of a phase (stable, oscillating, unstable, failed) as a pure function
// of the figures measured on it (oscillation.hpp, the attitude error, the failure flag).
//
// Rule, for the README (the lead copies it there):
//
// **Verdict** (per phase and signal, from its measured figures). A phase is *failed* when a
// failure ended it (NaN state, flip, crash, contact lost, simulator warning). Otherwise it is
// *unstable* when the attitude error exceeded 10 deg, or when the oscillation's amplitude
// (half peak-to-peak of the detrended signal) is above the noise threshold and its envelope
// grows faster than 0.1 /s (doubling in under 7 s). Otherwise it is *oscillating* when the
// amplitude is above the noise threshold and the envelope is not decaying (growth rate
// > -0.05 /s, i.e. a time constant longer than 20 s, longer than a phase's settled window).
// Otherwise it is *stable*. The noise threshold is 6 x the signal's sensor noise std (a run's
// come from its estimator: scenarios/verdict_noise.hpp): the half peak-to-peak
// of Gaussian noise is below its largest |sample|, about sqrt(2 ln N) = 4 std over N = 2500
// samples, and beyond 6 std with probability 2e-9 per sample. An amplitude above the threshold
// without a measurable envelope (no dominant frequency, or fewer than 3 peaks) is a transient, not
// an oscillation, and does not by itself change the verdict.
//
// A phase is judged on several signals (the contact force, the measured pitch and yaw), each
// against its own noise threshold: classifyPhase() applies the rule to each and the most severe
// verdict wins (failed > unstable > oscillating > stable; on a tie the first signal named).
#pragma once

#include <string>
#include <vector>

namespace aerobull::scenarios::analysis {

enum class Verdict { kStable, kOscillating, kUnstable, kFailed };

/// "stable", "oscillating", "unstable", "failed".
const char* verdictName(Verdict v);

/// Thresholds of classify(); the defaults are the rule of this header's comment.
struct VerdictRule {
  /// Sensor noise standard deviation in the signal's unit (0.05 N: the contact force std of the
  /// ideal plant's steady phases; a run's comes from its estimator, scenarios/verdict_noise.hpp).
  double noise_std = 0.05;
  /// Amplitudes above noise_factor x noise_std are an oscillation, not noise (see the rule).
  double noise_factor = 6.0;
  /// Not decaying: envelope growth rate > -decay_per_s [1/s].
  double decay_per_s = 0.05;
  /// Unstable: envelope growth rate > growth_unstable_per_s [1/s].
  double growth_unstable_per_s = 0.1;
  /// Unstable: attitude error above this [deg] (the phase metrics' limit).
  double attitude_error_max_deg = 10.0;
};

/// The figures classify() reads. NaN growth means "not measured" (no oscillation found).
struct VerdictInputs {
  bool failed = false;                  ///< a failure flag ended the phase
  double amplitude = 0.0;               ///< half peak-to-peak, detrended [signal unit]
  double envelope_growth_per_s = 0.0;   ///< [1/s], NaN when not measured
  double attitude_error_max_deg = 0.0;  ///< [deg]
};

struct VerdictResult {
  Verdict verdict = Verdict::kStable;
  std::string reason;  ///< the rule that decided, with the numbers ("stable" when none broke)
};

/// One signal's oscillation figures and the sensor noise its amplitude is judged against.
struct SignalFigures {
  std::string name;                    ///< "force", "pitch", ... (prefixes the reason)
  double noise_std = 0.0;              ///< sensor noise std in the signal's unit (> 0)
  double amplitude = 0.0;              ///< half peak-to-peak, detrended [signal unit]
  double envelope_growth_per_s = 0.0;  ///< [1/s], NaN when not measured
};

/// The phase's verdict from several signals: classify() on each (with its noise_std in place of
/// rule.noise_std), the attitude error and the failure judged once; the most severe verdict
/// wins, its reason prefixed with the signal's name ("pitch: amplitude 0.8 > 0.6, ...").
/// Throws as classify() does, and when `signals` is empty.
VerdictResult classifyPhase(bool failed, double attitude_error_max_deg,
                            const std::vector<SignalFigures>& signals,
                            const VerdictRule& rule = {});

/// Applies the rule (failed, then unstable, then oscillating, then stable).
/// Throws std::invalid_argument when a rule threshold is negative or NaN, or amplitude or the
/// attitude error is NaN (a NaN state is a failure and must be flagged as one).
VerdictResult classify(const VerdictInputs& in, const VerdictRule& rule = {});

}  // namespace aerobull::scenarios::analysis
