#include "aerobull/scenarios/runner.hpp"

#include <chrono>
#include <cmath>
#include <vector>

#include "aerobull/controller/controller.hpp"
#include "aerobull/scenarios/outputs.hpp"
#include "aerobull/scenarios/progress.hpp"
#include "aerobull/scenarios/reference_generator.hpp"
#include "aerobull/scenarios/sample_recorder.hpp"
#include "aerobull/scenarios/sample_spool.hpp"
#include "aerobull/sim/mujoco_error.hpp"

namespace aerobull::scenarios {
namespace {

std::string modelHash(const sim::Plant& plant) {
  const std::vector<unsigned char> bytes = plant.modelBytes();
  return bytesHash(bytes.data(), bytes.size());
}

}  // namespace

RunResult runScenario(const Scenario& scenario, const RunOptions& options) {
  const std::uint64_t seed = options.seed.value_or(scenario.seed);
  sim::Plant plant = makePlant(scenario, seed);
  plant.reset(initialStateOf(scenario), seed);

  RunResult result;
  result.model_hash = modelHash(plant);
  RunRecord& record = result.record;
  if (options.keep_samples) {
    record.samples.reserve(
        static_cast<std::size_t>(scenario.duration_s() / plant.controlPeriod_s()) + 8);
  }
  // the current phase's samples, for its metrics: memory stays bounded however long the phase
  SampleSpool phase_samples;
  const SampleSource spooled = [&phase_samples](const std::function<void(const Sample&)>& visit) {
    phase_samples.forEach(visit);
  };

  controller::Controller ctrl(scenario.controller);
  ReferenceGenerator references(scenario, plant.eeReach_m());
  FailureMonitor monitor(options.failure);
  const StabilityRule stability =
      options.stability ? *options.stability : stabilityRuleFor(scenario);
  const double dt = plant.controlPeriod_s();
  ProgressLine progress(options.progress, scenario.name, scenario.duration_s());
  const auto wall_start = std::chrono::steady_clock::now();

  double phase_start_s = 0.0;
  for (int k = 0; k < static_cast<int>(scenario.phases.size()); ++k) {
    const Phase& phase = scenario.phases[static_cast<std::size_t>(k)];
    const int steps = static_cast<int>(std::lround(phase.duration_s / dt));
    monitor.beginPhase();
    for (int n = 0; n < steps && monitor.failure() == Failure::kNone; ++n) {
      // the vehicle's view: estimated state, the contact it feels
      const controller::State& estimate = plant.state();
      if (monitor.touches(plant.eeContact())) references.onContact(estimate.p_WB_W);
      const controller::Reference ref = references.reference(k);
      const controller::ActuatorCommand cmd = ctrl.update(estimate, ref, dt);
      try {
        plant.step(cmd);
      } catch (const sim::SimulationError& e) {
        monitor.fail(Failure::kSimulatorWarning, e.what());
        break;
      }

      // what happened, from the true state
      const controller::State truth = plant.trueState();
      const Sample s =
          recordSample(plant, truth, {ref, cmd, ctrl.diagnostics()}, k, phase.delta_p_m);
      phase_samples.append(s);
      if (options.keep_samples) record.samples.push_back(s);
      if (options.observer) options.observer(plant, s, phase.name);

      // failures end the run; the outputs are still written
      monitor.check(plant, truth, s.time_s, dt,
                    phase.isPush() && references.contactPoint().has_value());
      progress.update(s.time_s, k, phase.name);
      if (options.stop_after_s && s.time_s >= *options.stop_after_s) break;
      if (options.stop && options.stop->load(std::memory_order_relaxed)) {
        result.interrupted = true;
        result.interrupted_phase = phase.name;
        break;
      }
    }
    if (result.interrupted) break;
    const Failure failure = monitor.failure();
    record.failure_detail = monitor.detail();
    record.phases.push_back(computePhaseMetrics(scenario, k, spooled, phase_start_s, failure,
                                                failure == Failure::kNone, stability));
    phase_samples.clear();
    phase_start_s += steps * dt;
    if (options.stop_after_s && plant.time_s() >= *options.stop_after_s) break;
    if (failure != Failure::kNone) {
      record.failure = failure;
      for (int rest = k + 1; rest < static_cast<int>(scenario.phases.size()); ++rest) {
        record.phases.push_back(computePhaseMetrics(scenario, rest, std::vector<Sample>{},
                                                    phase_start_s, Failure::kNone, false,
                                                    stability));
      }
      break;
    }
  }
  progress.finish();
  result.sim_time_s = plant.time_s();
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace aerobull::scenarios
