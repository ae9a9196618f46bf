#include "aerobull/scenarios/metrics.hpp"

#include "aerobull/scenarios/analysis/oscillation.hpp"
#include "aerobull/scenarios/analysis/statistics.hpp"
#include "aerobull/scenarios/analysis/verdict.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace aerobull::scenarios {

const char* failureName(Failure f) {
  switch (f) {
    case Failure::kNone:
      return "none";
    case Failure::kNanState:
      return "nan_state";
    case Failure::kFlip:
      return "flip";
    case Failure::kCrash:
      return "crash_into_wall";
    case Failure::kContactLost:
      return "contact_lost";
    case Failure::kSimulatorWarning:
      return "simulator_warning";
  }
  return "unknown";
}

namespace {

bool isBackRotor(int i) { return i == 2 || i == 3 || i == 4 || i == 7; }  // rotors 3, 4, 5, 8

OscillationFigures oscillationOf(const std::vector<double>& x, double dt_s, double peak_floor) {
  OscillationFigures f;
  if (x.size() < 2 || !(dt_s > 0.0)) return f;
  analysis::OscillationOptions options;
  options.peak_floor = peak_floor;
  const analysis::Oscillation o = analysis::analyzeOscillation(x, dt_s, options);
  f.amplitude = o.amplitude;
  f.freq_Hz = o.frequency_Hz;  // NaN when !found
  f.envelope_growth_per_s = o.envelope_growth_per_s;
  return f;
}

/// Figures of the samples of phase `index` with time >= start_s (all of them for -inf).
WindowFigures windowFigures(const SampleSource& samples, int index, double start_s,
                            const StabilityRule& rule) {
  WindowFigures w;
  std::vector<double> force, back, front, pitch, yaw;
  std::array<double, 3> err_max{0.0, 0.0, 0.0};
  double t_first = 0.0, t_last = 0.0;
  samples([&](const Sample& s) {
    if (s.phase != index || s.time_s < start_s) return;
    if (force.empty()) t_first = s.time_s;
    t_last = s.time_s;
    force.push_back(s.force_N);
    double b = 0.0, f = 0.0;
    for (int i = 0; i < 8; ++i) {
      double& slot = isBackRotor(i) ? b : f;
      slot = std::max(slot, s.rotor_ratio[static_cast<std::size_t>(i)]);
    }
    back.push_back(b);
    front.push_back(f);
    pitch.push_back(s.attitude_deg[1]);
    // unwrapped: a yaw held near +-180 deg must not read as a 360 deg oscillation
    yaw.push_back(yaw.empty() ? s.attitude_deg[2]
                              : yaw.back() + std::remainder(s.attitude_deg[2] - yaw.back(), 360.0));
    for (std::size_t a = 0; a < 3; ++a) {
      const double e = std::abs(std::remainder(s.attitude_deg[a] - s.attitude_ref_deg[a], 360.0));
      err_max[a] = std::max(err_max[a], e);
    }
  });
  w.samples = static_cast<int>(force.size());
  if (force.empty()) return w;
  // a NaN sample is a failure the runner flags; summarize() would throw on it
  for (const std::vector<double>* v : {&force, &back, &front, &pitch, &yaw})
    for (double x : *v)
      if (!std::isfinite(x)) return w;
  const analysis::SignalSummary fs = analysis::summarize(force);
  w.force_mean_N = fs.mean;
  w.force_std_N = fs.std;
  w.force_min_N = fs.min;
  w.force_max_N = fs.max;
  w.force_p99_N = fs.p99;
  const analysis::SignalSummary bs = analysis::summarize(back);
  const analysis::SignalSummary ns = analysis::summarize(front);
  w.omega_ratio_max_back = bs.max;
  w.omega_ratio_p99_back = bs.p99;
  w.omega_ratio_max_front = ns.max;
  w.omega_ratio_p99_front = ns.p99;
  w.attitude_error_max_axis_deg = err_max;
  const double dt_s = force.size() > 1 ? (t_last - t_first) / (force.size() - 1.0) : 0.0;
  // peaks under 3 x the noise std are noise, not an envelope (analysis::OscillationOptions)
  w.force = oscillationOf(force, dt_s, 3.0 * rule.force_noise_std_N);
  w.pitch = oscillationOf(pitch, dt_s, 3.0 * rule.attitude_noise_std_deg);
  w.yaw = oscillationOf(yaw, dt_s, 3.0 * rule.attitude_noise_std_deg);
  return w;
}

}  // namespace

PhaseMetrics computePhaseMetrics(const Scenario& scenario, int index,
                                 const std::vector<Sample>& samples, double phase_start_s,
                                 Failure failure, bool completed, const StabilityRule& rule) {
  const SampleSource source = [&samples](const std::function<void(const Sample&)>& visit) {
    for (const Sample& s : samples) visit(s);
  };
  return computePhaseMetrics(scenario, index, source, phase_start_s, failure, completed, rule);
}

PhaseMetrics computePhaseMetrics(const Scenario& scenario, int index, const SampleSource& samples,
                                 double phase_start_s, Failure failure, bool completed,
                                 const StabilityRule& rule) {
  const Phase& phase = scenario.phases.at(static_cast<std::size_t>(index));
  PhaseMetrics m;
  m.name = phase.name;
  m.push = phase.isPush();
  m.delta_p_m = phase.delta_p_m.value_or(std::numeric_limits<double>::quiet_NaN());
  m.failure = failure;
  m.completed = completed;

  // window: this phase's samples after its settle time
  const double window_start = phase_start_s + phase.settle_s;
  double force_sum = 0.0, force_sq = 0.0, plate_sum = 0.0;
  int in_contact = 0;
  samples([&](const Sample& s) {
    if (s.phase != index || s.time_s < window_start) return;
    ++m.samples;
    force_sum += s.force_N;
    force_sq += s.force_N * s.force_N;
    plate_sum += s.plate_m;
    m.force_max_N = std::max(m.force_max_N, s.force_N);
    if (s.contact) ++in_contact;
    m.attitude_error_max_deg = std::max(m.attitude_error_max_deg, s.attitude_error_deg);
    for (int i = 0; i < 8; ++i) {
      const bool back = i == 2 || i == 3 || i == 4 || i == 7;  // rotors 3, 4, 5, 8
      double& slot = back ? m.omega_ratio_max_back : m.omega_ratio_max_front;
      slot = std::max(slot, s.rotor_ratio[static_cast<std::size_t>(i)]);
    }
  });
  if (m.samples > 0) {
    const double n = m.samples;
    m.force_mean_N = force_sum / n;
    m.force_std_N = std::sqrt(std::max(0.0, force_sq / n - m.force_mean_N * m.force_mean_N));
    m.l_m = plate_sum / n;
    m.contact_fraction = in_contact / n;
  }

  // verdict: the first rule broken, in order of severity
  std::ostringstream why;
  if (failure != Failure::kNone) {
    why << failureName(failure);
  } else if (!completed) {
    why << "not reached";
  } else if (m.samples == 0) {
    why << "no samples after settle";
  } else if (m.attitude_error_max_deg > rule.attitude_error_max_deg) {
    why << "attitude error " << m.attitude_error_max_deg << " deg > "
        << rule.attitude_error_max_deg;
  } else if (m.push && m.contact_fraction < rule.contact_fraction_min) {
    why << "contact fraction " << m.contact_fraction << " < " << rule.contact_fraction_min;
  } else if (m.push && m.force_std_N > std::max(rule.force_std_max_abs_N,
                                                rule.force_std_max_rel * m.force_mean_N)) {
    why << "force oscillation std " << m.force_std_N << " N";
  }
  m.verdict = why.str();
  m.stable = m.verdict.empty();
  if (m.stable) m.verdict = "stable";

  m.settled = windowFigures(samples, index, window_start, rule);
  m.whole_phase = windowFigures(samples, index, -std::numeric_limits<double>::infinity(), rule);

  // the four-valued verdict (analysis/verdict.hpp) on the settled window's force, pitch, yaw
  if (failure != Failure::kNone || !completed || m.samples == 0 ||
      !std::isfinite(m.settled.force.amplitude) || !std::isfinite(m.settled.pitch.amplitude) ||
      !std::isfinite(m.settled.yaw.amplitude) || !std::isfinite(m.attitude_error_max_deg)) {
    m.oscillation_verdict = analysis::verdictName(analysis::Verdict::kFailed);
    m.oscillation_verdict_reason = failure != Failure::kNone ? failureName(failure)
                                   : !completed              ? "not reached"
                                   : m.samples == 0          ? "no samples after settle"
                                                             : "non-finite signal";
  } else {
    analysis::VerdictRule verdict_rule;
    verdict_rule.attitude_error_max_deg = rule.attitude_error_max_deg;
    const auto signal = [](const char* name, double noise_std, const OscillationFigures& o) {
      return analysis::SignalFigures{name, noise_std, o.amplitude, o.envelope_growth_per_s};
    };
    const analysis::VerdictResult v =
        analysis::classifyPhase(false, m.attitude_error_max_deg,
                                {signal("force", rule.force_noise_std_N, m.settled.force),
                                 signal("pitch", rule.attitude_noise_std_deg, m.settled.pitch),
                                 signal("yaw", rule.attitude_noise_std_deg, m.settled.yaw)},
                                verdict_rule);
    m.oscillation_verdict = analysis::verdictName(v.verdict);
    m.oscillation_verdict_reason = v.reason;
  }
  return m;
}

}  // namespace aerobull::scenarios
