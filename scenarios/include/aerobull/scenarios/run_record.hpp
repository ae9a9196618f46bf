// What one run records: its phase metrics and the events that end a run early (and, when asked,
// a sample per control step).
#pragma once

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace aerobull::scenarios {

/// One control step [SI units, angles in degrees as in the CSV].
struct Sample {
  double time_s = 0.0;
  int phase = 0;
  std::array<double, 3> position_m{};        ///< O_B in world (true state)
  std::array<double, 3> attitude_deg{};      ///< roll, pitch, yaw
  std::array<double, 3> attitude_ref_deg{};  ///< phi*, theta*, psi*
  double attitude_error_deg = 0.0;           ///< angle of R*^T R
  double plate_m = 0.0, plate_ref_m = 0.0;
  double tilt_deg = 0.0, tilt_ref_deg = 0.0;
  double delta_p_m = 0.0;   ///< commanded delta_p; NaN in waypoint phases
  double force_N = 0.0;     ///< EE normal force on the wall
  double friction_N = 0.0;  ///< EE friction force magnitude, in the wall plane
  bool contact = false;
  std::array<double, 8> rotor_ratio{};  ///< Omega_i / Omega_max (actual, after motor lag)
  int saturated = 0;                    ///< rotors at an allocation bound
};

/// Why a run stopped before its last phase ended.
enum class Failure { kNone, kNanState, kFlip, kCrash, kContactLost, kSimulatorWarning };
const char* failureName(Failure f);

/// Oscillation figures of one signal over one window (analysis::analyzeOscillation). NaN when
/// not measured: frequency and growth when no dominant frequency (or too few peaks) was found,
/// all three when the window has fewer than 2 samples.
struct OscillationFigures {
  double freq_Hz = std::numeric_limits<double>::quiet_NaN();                ///< dominant frequency
  double amplitude = std::numeric_limits<double>::quiet_NaN();              ///< half p-p, detrended
  double envelope_growth_per_s = std::numeric_limits<double>::quiet_NaN();  ///< [1/s]
};

/// The figures of one window of a phase (the settled window or the whole phase); NaN when the
/// window is empty. The rotor percentiles are of the group's largest ratio at each sample.
struct WindowFigures {
  int samples = 0;
  double force_mean_N = std::numeric_limits<double>::quiet_NaN();
  double force_std_N = std::numeric_limits<double>::quiet_NaN();  ///< population std
  double force_min_N = std::numeric_limits<double>::quiet_NaN();
  double force_max_N = std::numeric_limits<double>::quiet_NaN();
  double force_p99_N = std::numeric_limits<double>::quiet_NaN();
  double omega_ratio_max_back = std::numeric_limits<double>::quiet_NaN();
  double omega_ratio_max_front = std::numeric_limits<double>::quiet_NaN();
  double omega_ratio_p99_back = std::numeric_limits<double>::quiet_NaN();
  double omega_ratio_p99_front = std::numeric_limits<double>::quiet_NaN();
  /// max |measured - reference| per axis (roll, pitch, yaw), wrapped to [-180, 180] [deg]
  std::array<double, 3> attitude_error_max_axis_deg{std::numeric_limits<double>::quiet_NaN(),
                                                    std::numeric_limits<double>::quiet_NaN(),
                                                    std::numeric_limits<double>::quiet_NaN()};
  OscillationFigures force;  ///< [N]
  OscillationFigures pitch;  ///< measured pitch [deg]
  OscillationFigures yaw;    ///< measured yaw [deg]
};

struct PhaseMetrics {
  std::string name;
  bool push = false;
  double delta_p_m = 0.0;  ///< NaN for waypoint phases
  double l_m = 0.0;        ///< mean plate position over the window
  double force_mean_N = 0.0, force_std_N = 0.0, force_max_N = 0.0;
  double omega_ratio_max_back = 0.0, omega_ratio_max_front = 0.0;
  double attitude_error_max_deg = 0.0;
  double contact_fraction = 0.0;
  int samples = 0;  ///< samples in the window (after settle_s)
  Failure failure = Failure::kNone;
  bool completed = true;  ///< the phase ran to its end
  bool stable = true;
  std::string verdict;        ///< why not stable, or "stable"
  WindowFigures settled;      ///< after settle_s (the window of the fields above)
  WindowFigures whole_phase;  ///< every sample of the phase
  /// analysis::classify() on the settled window's force and attitude error: "stable",
  /// "oscillating", "unstable" or "failed" (rule in analysis/verdict.hpp and the README)
  std::string oscillation_verdict;
  std::string oscillation_verdict_reason;  ///< the rule that decided, with the numbers
};

struct RunRecord {
  std::vector<Sample> samples;  ///< empty unless RunOptions::keep_samples
  std::vector<PhaseMetrics> phases;
  Failure failure = Failure::kNone;
  std::string failure_detail;
  bool anyUnstable() const {
    for (const PhaseMetrics& p : phases)
      if (!p.stable) return true;
    return failure != Failure::kNone;
  }
};

}  // namespace aerobull::scenarios
