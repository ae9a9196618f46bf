// Test signals with known oscillation figures for the analysis tests.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace aerobull::scenarios::analysis::testing {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDt_s = 0.004;  ///< the 250 Hz control period the runner records at

/// offset + A e^(growth t) cos(2 pi f t) + N(0, noise_std^2), t = k dt for k < n.
inline std::vector<double> sinusoid(int n, double offset, double amplitude, double frequency_Hz,
                                    double growth_per_s, double noise_std, std::uint32_t seed,
                                    std::vector<double>* noise = nullptr) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, noise_std > 0 ? noise_std : 1.0);
  std::vector<double> x(static_cast<std::size_t>(n));
  if (noise) noise->assign(static_cast<std::size_t>(n), 0.0);
  for (int k = 0; k < n; ++k) {
    const double t = k * kDt_s;
    const double e = noise_std > 0 ? gauss(rng) : 0.0;
    if (noise) (*noise)[static_cast<std::size_t>(k)] = e;
    x[static_cast<std::size_t>(k)] =
        offset + amplitude * std::exp(growth_per_s * t) * std::cos(2 * kPi * frequency_Hz * t) + e;
  }
  return x;
}

}  // namespace aerobull::scenarios::analysis::testing
