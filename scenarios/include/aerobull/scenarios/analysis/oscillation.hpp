// Oscillation figures of a uniformly sampled signal: dominant frequency, amplitude, RMS and the
// growth rate of its envelope. Pure Eigen; the per-phase metrics apply it to the contact force,
// pitch and yaw over the whole phase and over the settled window.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace aerobull::scenarios::analysis {

/// How analyzeOscillation() looks for an oscillation. Defaults suit 250 Hz phase windows of a
/// few seconds.
struct OscillationOptions {
  /// A frequency counts only when the window holds at least this many of its periods: below
  /// 2 / T_window the Hann window's main lobe (+-2 bins of 1 / T_window) overlaps what the
  /// linear detrend left at DC, so the peak there is drift, not an oscillation.
  double min_periods = 2.0;
  /// Upper end of the frequency search [Hz]; the Nyquist frequency 1 / (2 dt) when larger.
  double max_frequency_Hz = std::numeric_limits<double>::infinity();
  /// The windowed signal is zero-padded to the next power of two >= this x the sample count,
  /// so the spectrum is evaluated every 1 / (factor x T_window) Hz or finer.
  int zero_pad_factor = 8;
  /// ... but to no more samples than this, unless the signal itself is longer (then to the next
  /// power of two >= its count). The transform's buffers take ~40 bytes per padded sample: a
  /// one-hour phase at 250 Hz padded 8x took 0.4 GB (scripts/bench soak). The cap binds only
  /// beyond 131,072 samples (524 s at 250 Hz), whose bins are 1 / T_window < 2 mHz apart
  /// before any padding, far finer than the Hz-scale oscillations the verdict looks for.
  std::size_t max_padded_samples = std::size_t{1} << 20;
  /// Peaks of one sign closer than this many dominant periods to a larger one are ignored
  /// (noise ripples near a crest or a zero crossing).
  double peak_separation_periods = 0.5;
  /// Each peak's amplitude is the vertex of a least-squares parabola over +- this many dominant
  /// periods around the peak sample: it averages the noise instead of picking its maximum
  /// (which biases small peaks up and so the growth rate toward zero). The crest of a cosine
  /// over +-1/8 period departs from a parabola by the same relative amount at every peak, which
  /// cancels in the log fit.
  double peak_fit_periods = 0.125;
  /// Peaks whose fitted amplitude is below this [signal unit] are left out of the envelope
  /// fit, e.g. 3 x the sensor noise std: the envelope of noise is not a decay.
  double peak_floor = 0.0;
  /// Fewer usable peaks than this give no growth rate (NaN).
  int min_peaks = 3;
  /// The signal is flat when its detrended half peak-to-peak is <= flat_rel x max |x|.
  double flat_rel = 1e-9;
};

/// What analyzeOscillation() measured. Amplitudes are in the signal's unit.
struct Oscillation {
  bool found = false;  ///< a dominant frequency was found (frequency_Hz is finite)
  std::string reason;  ///< why not when !found ("flat", "window shorter than ...", ...)
  double frequency_Hz = std::numeric_limits<double>::quiet_NaN();  ///< dominant, NaN if !found
  double amplitude = 0.0;    ///< half peak-to-peak of the detrended signal
  double rms = 0.0;          ///< RMS of the detrended signal
  double trend_per_s = 0.0;  ///< slope of the removed linear fit [signal unit / s]
  /// Least-squares slope of ln(peak amplitude) vs time [1/s]; negative = decaying, for
  /// A e^(sigma t) cos(w t) it is sigma. NaN when !found or fewer than min_peaks peaks.
  double envelope_growth_per_s = std::numeric_limits<double>::quiet_NaN();
  int peaks = 0;  ///< peaks (maxima and minima) used in the envelope fit
};

/// Removes the least-squares line a + b t (t = k dt) from `x`; returns the residual, sets
/// `slope_per_s` to b when given. One sample gives the residual 0.
/// Throws std::invalid_argument when `x` is empty.
std::vector<double> detrend(const std::vector<double>& x, double dt_s,
                            double* slope_per_s = nullptr);

/// Oscillation figures of x[k] sampled every dt_s seconds.
///
/// Method. (1) Detrend: remove the least-squares line. (2) Amplitude = (max - min) / 2 and RMS
/// of the residual y. (3) Dominant frequency: y times a Hann window, zero-padded (see
/// OscillationOptions::zero_pad_factor), FFT; the largest magnitude among the bins from
/// min_periods / T_window (T_window = N dt) to min(max_frequency_Hz, Nyquist), refined by a
/// parabola through the peak bin and its two neighbours. No frequency is reported when the
/// signal is flat, the band is empty (window too short), or the spectrum's largest non-DC
/// bin lies below the band (the content is slower than the window resolves). (4) Envelope:
/// maxima of y (and separately minima) where its first difference changes sign, each kept
/// only if it is the largest within peak_separation_periods of the dominant period; their
/// amplitudes refined by a local parabola (peak_fit_periods); peaks whose fit window leaves
/// the signal, or below peak_floor, dropped; then ln |amplitude| fitted against time by least
/// squares with one common slope and separate intercepts for maxima and minima, so that an
/// offset the detrend left raises the maxima and lowers the minima and cancels to first order.
///
/// Throws std::invalid_argument when `x` is empty or holds a non-finite value, dt_s is not
/// finite and positive, or an option is out of range (min_periods <= 0, zero_pad_factor < 1,
/// peak_separation_periods or peak_fit_periods <= 0, min_peaks < 2, max_frequency_Hz NaN,
/// max_padded_samples 0).
Oscillation analyzeOscillation(const std::vector<double>& x, double dt_s,
                               const OscillationOptions& options = {});

}  // namespace aerobull::scenarios::analysis
