#include "aerobull/scenarios/analysis/oscillation.hpp"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <stdexcept>

#include "pi.hpp"

namespace aerobull::scenarios::analysis {
namespace {

struct Peak {
  double t_s;
  double amplitude;
};

// maxima of v (first difference + then <= 0), each the largest within `sep` samples
std::vector<std::size_t> separatedMaxima(const std::vector<double>& v, std::size_t sep) {
  std::vector<std::size_t> candidates;
  for (std::size_t k = 1; k + 1 < v.size(); ++k)
    if (v[k] - v[k - 1] > 0.0 && v[k + 1] - v[k] <= 0.0) candidates.push_back(k);
  std::sort(candidates.begin(), candidates.end(),
            [&v](std::size_t a, std::size_t b) { return v[a] > v[b]; });
  std::vector<std::size_t> kept;
  for (std::size_t k : candidates) {
    const bool near_larger = std::any_of(
        kept.begin(), kept.end(), [&](std::size_t a) { return (a > k ? a - k : k - a) < sep; });
    if (!near_larger) kept.push_back(k);
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

// vertex of the least-squares parabola through v[k-h .. k+h]; the sample itself when the
// parabola does not open downward or its vertex lies outside the fit window
Peak refinePeak(const std::vector<double>& v, std::size_t k, std::size_t h, double dt_s) {
  // u = j - k is symmetric, so sum u = sum u^3 = 0 and the normal equations split
  double s0 = 0, s2 = 0, s4 = 0, sv = 0, suv = 0, su2v = 0;
  for (std::size_t j = k - h; j <= k + h; ++j) {
    const double u = static_cast<double>(j) - static_cast<double>(k);
    s0 += 1;
    s2 += u * u;
    s4 += u * u * u * u;
    sv += v[j];
    suv += u * v[j];
    su2v += u * u * v[j];
  }
  const double c1 = suv / s2;
  const double det = s0 * s4 - s2 * s2;
  const double c0 = (s4 * sv - s2 * su2v) / det;
  const double c2 = (s0 * su2v - s2 * sv) / det;
  if (c2 < 0.0) {
    const double u_vertex = -c1 / (2.0 * c2);
    if (std::abs(u_vertex) <= static_cast<double>(h))
      return {(static_cast<double>(k) + u_vertex) * dt_s, c0 - c1 * c1 / (4.0 * c2)};
  }
  return {static_cast<double>(k) * dt_s, v[k]};
}

void validate(const std::vector<double>& x, double dt_s, const OscillationOptions& o) {
  if (x.empty()) throw std::invalid_argument("analyzeOscillation: no samples");
  for (double v : x)
    if (!std::isfinite(v)) throw std::invalid_argument("analyzeOscillation: non-finite sample");
  if (!(std::isfinite(dt_s) && dt_s > 0.0))
    throw std::invalid_argument("analyzeOscillation: dt_s must be finite and positive");
  if (!(o.min_periods > 0.0) || o.zero_pad_factor < 1 || !(o.peak_separation_periods > 0.0) ||
      !(o.peak_fit_periods > 0.0) || o.min_peaks < 2 || std::isnan(o.max_frequency_Hz) ||
      o.max_padded_samples < 1)
    throw std::invalid_argument("analyzeOscillation: option out of range");
}

}  // namespace

std::vector<double> detrend(const std::vector<double>& x, double dt_s, double* slope_per_s) {
  if (x.empty()) throw std::invalid_argument("detrend: no samples");
  // line in the centred index c = k - (n - 1) / 2: intercept = mean, slope = sum c x / sum c^2
  const std::size_t n = x.size();
  const double centre = 0.5 * static_cast<double>(n - 1);
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(n);
  double scx = 0.0, scc = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double c = static_cast<double>(k) - centre;
    scx += c * (x[k] - mean);
    scc += c * c;
  }
  const double slope_per_sample = scc > 0.0 ? scx / scc : 0.0;
  if (slope_per_s) *slope_per_s = slope_per_sample / dt_s;
  std::vector<double> y(n);
  for (std::size_t k = 0; k < n; ++k)
    y[k] = x[k] - mean - slope_per_sample * (static_cast<double>(k) - centre);
  return y;
}

Oscillation analyzeOscillation(const std::vector<double>& x, double dt_s,
                               const OscillationOptions& options) {
  validate(x, dt_s, options);
  Oscillation out;
  const std::size_t n = x.size();
  const std::vector<double> y = detrend(x, dt_s, &out.trend_per_s);

  // amplitude and rms of the residual
  const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
  out.amplitude = 0.5 * (*hi - *lo);
  double sq = 0.0, x_abs_max = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    sq += y[k] * y[k];
    x_abs_max = std::max(x_abs_max, std::abs(x[k]));
  }
  out.rms = std::sqrt(sq / static_cast<double>(n));
  if (out.amplitude <= options.flat_rel * x_abs_max || out.amplitude == 0.0) {
    out.reason = "flat";
    return out;
  }

  // search band in bins of the padded spectrum: bin j is j / (m dt) Hz
  const std::size_t padded_target = std::max(
      n,
      std::min(static_cast<std::size_t>(options.zero_pad_factor) * n, options.max_padded_samples));
  std::size_t m = 1;
  while (m < padded_target) m *= 2;
  const double md = static_cast<double>(m);
  const double window_s = static_cast<double>(n) * dt_s;
  const double f_lo_Hz = options.min_periods / window_s;
  const double f_hi_Hz = std::min(options.max_frequency_Hz, 0.5 / dt_s);
  const auto j_lo = static_cast<std::size_t>(std::ceil(f_lo_Hz * md * dt_s));
  const auto j_hi = static_cast<std::size_t>(std::floor(std::max(0.0, f_hi_Hz) * md * dt_s));
  if (j_lo > j_hi || j_lo > m / 2) {
    out.reason = "window shorter than " + std::to_string(options.min_periods) +
                 " periods of any frequency in the band";
    return out;
  }

  // hann-windowed, zero-padded spectrum magnitude up to nyquist
  std::vector<double> padded(m, 0.0);
  const double denom = n > 1 ? static_cast<double>(n - 1) : 1.0;
  for (std::size_t k = 0; k < n; ++k)
    padded[k] = y[k] * (0.5 - 0.5 * std::cos(2.0 * kPi * static_cast<double>(k) / denom));
  std::vector<double> mag(m / 2 + 1);
  {
    // the bins up to Nyquist only: the same values as the full transform's (Eigen mirrors them
    // into the upper half otherwise), in half its memory
    Eigen::FFT<double> fft;
    fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
    std::vector<std::complex<double>> spectrum;
    fft.fwd(spectrum, padded);
    for (std::size_t j = 0; j <= m / 2; ++j) mag[j] = std::abs(spectrum[j]);
  }
  std::vector<double>().swap(padded);

  // the band's peak, unless the largest non-dc content lies below the band
  const auto argmax = [&mag](std::size_t a, std::size_t b) {
    return static_cast<std::size_t>(std::max_element(mag.begin() + static_cast<long>(a),
                                                     mag.begin() + static_cast<long>(b) + 1) -
                                    mag.begin());
  };
  const std::size_t j_global = argmax(1, m / 2);
  const std::size_t j_peak = argmax(j_lo, std::min(j_hi, m / 2));
  if (j_global < j_lo) {
    out.reason =
        "content slower than " + std::to_string(options.min_periods) + " periods in the window";
    return out;
  }
  double delta = 0.0;
  if (j_peak >= 1 && j_peak + 1 <= m / 2) {
    const double a = mag[j_peak - 1], b = mag[j_peak], c = mag[j_peak + 1];
    const double curvature = a - 2.0 * b + c;
    if (curvature < 0.0) delta = std::clamp(0.5 * (a - c) / curvature, -0.5, 0.5);
  }
  out.found = true;
  out.frequency_Hz = (static_cast<double>(j_peak) + delta) / (md * dt_s);

  // envelope: separated, parabola-refined maxima and minima
  const double period_s = 1.0 / out.frequency_Hz;
  const auto samples_of = [dt_s](double s) {
    return std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(s / dt_s)));
  };
  const std::size_t sep = samples_of(options.peak_separation_periods * period_s);
  const std::size_t half_fit = samples_of(options.peak_fit_periods * period_s);
  double sxy = 0.0, sxx = 0.0;
  int used = 0;
  for (double sign : {1.0, -1.0}) {
    std::vector<double> v(n);
    for (std::size_t k = 0; k < n; ++k) v[k] = sign * y[k];
    std::vector<Peak> peaks;
    for (std::size_t k : separatedMaxima(v, sep)) {
      if (k < half_fit || k + half_fit >= n) continue;  // fit window leaves the signal
      const Peak p = refinePeak(v, k, half_fit, dt_s);
      if (p.amplitude > std::max(0.0, options.peak_floor)) peaks.push_back(p);
    }
    if (peaks.size() < 2) continue;  // one peak holds no slope
    double t_mean = 0.0, l_mean = 0.0;
    for (const Peak& p : peaks) {
      t_mean += p.t_s;
      l_mean += std::log(p.amplitude);
    }
    t_mean /= static_cast<double>(peaks.size());
    l_mean /= static_cast<double>(peaks.size());
    for (const Peak& p : peaks) {
      sxy += (p.t_s - t_mean) * (std::log(p.amplitude) - l_mean);
      sxx += (p.t_s - t_mean) * (p.t_s - t_mean);
    }
    used += static_cast<int>(peaks.size());
  }
  out.peaks = used;
  if (used >= options.min_peaks && sxx > 0.0) out.envelope_growth_per_s = sxy / sxx;
  return out;
}

}  // namespace aerobull::scenarios::analysis
