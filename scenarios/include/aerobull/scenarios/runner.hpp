// Runs a scenario: the MuJoCo plant (sim/) flown by the flight controller (controller/) at
// 250 Hz, references from the phases (reference_generator.hpp), one Sample per control step
// (sample_recorder.hpp), failures (failure_monitor.hpp), metrics per phase (metrics.hpp).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "aerobull/scenarios/failure_monitor.hpp"
#include "aerobull/scenarios/metrics.hpp"
#include "aerobull/scenarios/run_record.hpp"
#include "aerobull/scenarios/scenario.hpp"
#include "aerobull/scenarios/scenario_plant.hpp"
#include "aerobull/scenarios/verdict_noise.hpp"
#include "aerobull/sim/plant.hpp"

namespace aerobull::scenarios {

/// Called after every control step with the plant and the step's sample (a video recorder,
/// a live plot).
using StepObserver =
    std::function<void(const sim::Plant&, const Sample&, const std::string& phase_name)>;

struct RunOptions {
  std::optional<std::uint64_t> seed;  ///< overrides the scenario's seed
  StepObserver observer;
  /// Progress line on stderr every ~0.25 s of wall time (sim time, phase, real-time factor).
  bool progress = false;
  FailureRule failure;
  /// Unset: the scenario's own, its sensor noise from its estimator (verdict_noise.hpp).
  std::optional<StabilityRule> stability;
  /// Ends the run once the sim time reaches this [s] (a still at --at T needs no more).
  std::optional<double> stop_after_s;
  /// Polled after every control step (a signal handler sets it): once true the run ends there
  /// with RunResult::interrupted, and its record is incomplete (callers write nothing of it).
  const std::atomic<bool>* stop = nullptr;
  /// Keep every sample in RunRecord::samples (232 bytes per control step: 210 MB per simulated
  /// hour). Off, the record holds the phase metrics only and the run's memory stays bounded
  /// (sample_spool.hpp); a caller that writes the time series gets each sample from `observer`.
  bool keep_samples = false;
};

struct RunResult {
  RunRecord record;
  std::string model_hash;    ///< FNV-1a of the compiled model (MJB bytes)
  double wall_time_s = 0.0;  ///< not written to any output file: runs stay byte-identical
  double sim_time_s = 0.0;
  /// RunOptions::stop ended the run in the phase `interrupted_phase`, at sim_time_s.
  bool interrupted = false;
  std::string interrupted_phase;
};

/// Runs to the end or to the first failure. Throws sim::ModelLoadError / SimulationError
/// subclasses only for problems before the first step (model, configuration); a failure
/// during the run is recorded in the result instead. Also throws std::runtime_error when a
/// phase longer than SampleSpool::kSamplesInMemory steps cannot spool its samples (TMPDIR
/// not writable, disk full), and whatever the observer throws.
RunResult runScenario(const Scenario& scenario, const RunOptions& options = {});

}  // namespace aerobull::scenarios
