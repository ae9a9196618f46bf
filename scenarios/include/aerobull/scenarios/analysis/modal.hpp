// Modes of a discrete-time linear map x_{k+1} = A x_k over a period T: eigenvalues mapped to
// continuous-time poles, frequency, damping, time constant, growth rate, and the states that
// dominate each mode. Pure Eigen; `aerobull stability` applies it to the closed loop's
// finite-difference linearization (jacobian.hpp).
#pragma once

#include <Eigen/Core>

#include <complex>
#include <string>
#include <vector>

namespace aerobull::scenarios::analysis {

/// One state's part in a mode.
struct ModeComponent {
  std::string name;    ///< the caller's name of the state ("x", "pitch", "rotor 3", ...)
  double share = 0.0;  ///< |w_i|^2 / sum_j |w_j|^2 of the scaled eigenvector w, in [0, 1]
};

/// One mode; a complex-conjugate pair is one Mode (the member with Im z > 0). Plain double and
/// string fields with units in their names, so a JSON writer maps them one to one (non-finite
/// values, e.g. the time constant of a neutral mode, are written as null).
struct Mode {
  double z_re = 0.0, z_im = 0.0;  ///< discrete eigenvalue z of A
  /// continuous pole s = log(z) / T [1/s]; s_re_per_s is -inf when deadbeat
  double s_re_per_s = 0.0, s_im_per_s = 0.0;
  bool pair = false;                    ///< stands for z and conj(z)
  bool nyquist = false;                 ///< z real negative: s = (ln|z| + i pi) / T, f = 1 / (2 T)
  bool deadbeat = false;                ///< |z| <= ModalOptions::deadbeat_abs: gone in one period
  double frequency_Hz = 0.0;            ///< |Im s| / (2 pi)
  double damping_ratio = 0.0;           ///< -Re s / |s|; 0 for s = 0, 1 when deadbeat
  double time_constant_s = 0.0;         ///< -1 / Re s; +inf for Re s = 0, negative when growing
  double growth_rate_per_s = 0.0;       ///< Re s; -inf when deadbeat
  std::vector<ModeComponent> dominant;  ///< largest shares first

  std::complex<double> z() const { return {z_re, z_im}; }
  std::complex<double> s_per_s() const { return {s_re_per_s, s_im_per_s}; }
};

struct ModalOptions {
  int top_components = 3;       ///< how many states each mode names
  double deadbeat_abs = 1e-12;  ///< |z| at or below this is a deadbeat mode (log would be -inf)
};

/// Modes of x_{k+1} = A x_k with period period_s, sorted by damping ratio (least damped first;
/// ties: larger growth rate first, then lower frequency).
///
/// Poles: s = log(z) / T on the principal branch, Im s in (-pi/T, pi/T]: frequencies above
/// the Nyquist frequency 1 / (2 T) alias below it, as they do in the sampled loop. A real
/// negative z (the state flips sign every period) gives s = (ln|z| + i pi) / T, reported once
/// with nyquist = true and f = 1 / (2 T). |z| <= deadbeat_abs gives a deadbeat mode: growth
/// rate -inf, time constant 0, damping ratio 1, frequency 0 (1 / (2 T) if z < 0).
///
/// Dominant states: the eigenvector v scaled per state, w_i = v_i / typical_magnitude[i] (so a
/// 1 mrad pitch and a 1 m position weigh by what is typical for each), shares |w_i|^2 /
/// |w|^2, the top_components largest named by state_names.
///
/// Throws std::invalid_argument when A is not square or empty, A holds a non-finite value,
/// period_s is not finite and positive, state_names or typical_magnitude do not have A's size,
/// a typical magnitude is not finite and positive, or top_components < 0.
std::vector<Mode> modalAnalysis(const Eigen::MatrixXd& A, double period_s,
                                const std::vector<std::string>& state_names,
                                const Eigen::VectorXd& typical_magnitude,
                                const ModalOptions& options = {});

/// A Markdown table of the modes, one row each: frequency [Hz], damping ratio, time constant
/// [s], growth rate [1/s], |z|, and the dominant states as "pitch 0.62, x 0.21, ...".
/// Non-finite numbers print as "inf", "-inf". Throws nothing beyond std::bad_alloc.
std::string formatModeTable(const std::vector<Mode>& modes);

}  // namespace aerobull::scenarios::analysis
