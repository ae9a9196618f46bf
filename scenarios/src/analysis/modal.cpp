#include "aerobull/scenarios/analysis/modal.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "pi.hpp"

namespace aerobull::scenarios::analysis {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void validate(const Eigen::MatrixXd& A, double period_s, const std::vector<std::string>& names,
              const Eigen::VectorXd& typical, const ModalOptions& options) {
  if (A.rows() == 0 || A.rows() != A.cols())
    throw std::invalid_argument("modalAnalysis: A must be square and non-empty");
  if (!A.allFinite()) throw std::invalid_argument("modalAnalysis: A is not finite");
  if (!(std::isfinite(period_s) && period_s > 0.0))
    throw std::invalid_argument("modalAnalysis: period_s must be finite and positive");
  if (static_cast<Eigen::Index>(names.size()) != A.rows() || typical.size() != A.rows())
    throw std::invalid_argument("modalAnalysis: state_names / typical_magnitude size != A's");
  for (Eigen::Index i = 0; i < typical.size(); ++i)
    if (!(std::isfinite(typical[i]) && typical[i] > 0.0))
      throw std::invalid_argument("modalAnalysis: typical magnitude must be finite and > 0");
  if (options.top_components < 0) throw std::invalid_argument("modalAnalysis: top_components < 0");
}

// continuous-time figures of one eigenvalue
void fillPole(Mode& m, double period_s, double deadbeat_abs) {
  const double r = std::abs(m.z());
  m.nyquist = m.z_im == 0.0 && m.z_re < 0.0;
  if (r <= deadbeat_abs) {
    m.deadbeat = true;
    m.s_re_per_s = -kInf;
    m.s_im_per_s = m.nyquist ? kPi / period_s : 0.0;
    m.frequency_Hz = m.nyquist ? 0.5 / period_s : 0.0;
    m.damping_ratio = 1.0;
    m.time_constant_s = 0.0;
    m.growth_rate_per_s = -kInf;
    return;
  }
  // principal branch; arg of a real negative z is +pi, of a pair's upper member in (0, pi)
  m.s_re_per_s = std::log(r) / period_s;
  m.s_im_per_s = std::arg(m.z()) / period_s;
  const double sigma = m.s_re_per_s;
  const double s_abs = std::abs(m.s_per_s());
  m.frequency_Hz = std::abs(m.s_im_per_s) / (2.0 * kPi);
  m.damping_ratio = s_abs > 0.0 ? -sigma / s_abs : 0.0;
  m.time_constant_s = sigma != 0.0 ? -1.0 / sigma : kInf;
  m.growth_rate_per_s = sigma;
}

std::string number(double v, int precision) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  std::ostringstream o;
  o << std::setprecision(precision) << v;
  return o.str();
}

}  // namespace

std::vector<Mode> modalAnalysis(const Eigen::MatrixXd& A, double period_s,
                                const std::vector<std::string>& state_names,
                                const Eigen::VectorXd& typical_magnitude,
                                const ModalOptions& options) {
  validate(A, period_s, state_names, typical_magnitude, options);
  const Eigen::EigenSolver<Eigen::MatrixXd> solver(A, true);
  if (solver.info() != Eigen::Success)
    throw std::invalid_argument("modalAnalysis: the eigenvalue iteration did not converge");

  std::vector<Mode> modes;
  for (Eigen::Index k = 0; k < A.rows(); ++k) {
    // a real A's pairs come out of the real Schur form exactly conjugate: keep Im z >= 0
    const std::complex<double> z = solver.eigenvalues()[k];
    if (z.imag() < 0.0) continue;
    Mode m;
    m.z_re = z.real();
    m.z_im = z.imag();
    m.pair = z.imag() > 0.0;
    fillPole(m, period_s, options.deadbeat_abs);

    // shares of the scaled eigenvector
    const Eigen::VectorXd w2 =
        (solver.eigenvectors().col(k).cwiseAbs().array() / typical_magnitude.array()).square();
    const double total = w2.sum();
    std::vector<Eigen::Index> order(static_cast<std::size_t>(A.rows()));
    std::iota(order.begin(), order.end(), Eigen::Index{0});
    std::stable_sort(order.begin(), order.end(),
                     [&w2](Eigen::Index a, Eigen::Index b) { return w2[a] > w2[b]; });
    const auto top =
        std::min<std::size_t>(static_cast<std::size_t>(options.top_components), order.size());
    for (std::size_t j = 0; j < top; ++j) {
      const Eigen::Index i = order[j];
      m.dominant.push_back(
          {state_names[static_cast<std::size_t>(i)], total > 0.0 ? w2[i] / total : 0.0});
    }
    modes.push_back(std::move(m));
  }

  std::stable_sort(modes.begin(), modes.end(), [](const Mode& a, const Mode& b) {
    if (a.damping_ratio != b.damping_ratio) return a.damping_ratio < b.damping_ratio;
    if (a.growth_rate_per_s != b.growth_rate_per_s)
      return a.growth_rate_per_s > b.growth_rate_per_s;
    return a.frequency_Hz < b.frequency_Hz;
  });
  return modes;
}

std::string formatModeTable(const std::vector<Mode>& modes) {
  std::ostringstream o;
  o << "| # | frequency [Hz] | damping ratio | time constant [s] | growth rate [1/s] | |z| | "
       "dominant states |\n";
  o << "|---|---|---|---|---|---|---|\n";
  int index = 1;
  for (const Mode& m : modes) {
    std::string states;
    for (const ModeComponent& c : m.dominant) {
      if (!states.empty()) states += ", ";
      states += c.name + " " + number(c.share, 2);
    }
    std::string freq = number(m.frequency_Hz, 4);
    if (m.pair) freq += " (pair)";
    if (m.nyquist) freq += " (nyquist)";
    if (m.deadbeat) freq += " (deadbeat)";
    o << "| " << index++ << " | " << freq << " | " << number(m.damping_ratio, 4) << " | "
      << number(m.time_constant_s, 4) << " | " << number(m.growth_rate_per_s, 4) << " | "
      << number(std::abs(m.z()), 6) << " | " << states << " |\n";
  }
  return o.str();
}

}  // namespace aerobull::scenarios::analysis
