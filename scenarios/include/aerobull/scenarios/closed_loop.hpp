// The closed loop of a scenario as an object: plant, controller, reference generator and
// failure monitor, stepped one control period at a time, with a snapshot of everything that
// determines the future of the run. Restoring a snapshot continues the run byte-identically,
// which lets a caller branch a run ("what if delta_p were 1.0 from here": restore, edit
// scenario().phases, step on) and lets `aerobull stability` linearize the loop around a point
// (stability/linearize.hpp).
//
// Each step does exactly what runScenario() (runner.hpp) does in its loop, in the same order;
// test/scenarios/stability/closed_loop_test.cpp checks that the two give the same samples byte
// for byte. runScenario() stays the one that writes records and phase metrics.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "aerobull/controller/controller.hpp"
#include "aerobull/scenarios/failure_monitor.hpp"
#include "aerobull/scenarios/reference_generator.hpp"
#include "aerobull/scenarios/run_record.hpp"
#include "aerobull/scenarios/runner.hpp"
#include "aerobull/scenarios/scenario.hpp"
#include "aerobull/sim/plant.hpp"

namespace aerobull::scenarios {

/// Everything of a ClosedLoop that determines its future. Copyable (deep copy of the mjData).
struct ClosedLoopSnapshot {
  sim::PlantSnapshot plant;
  controller::Controller controller;               ///< attitude integral, diagnostics
  std::optional<Eigen::Vector3d> contact_point_W;  ///< the reference generator's latch
  FailureMonitor monitor;
  int phase = 0;          ///< phase of the next step
  int step_in_phase = 0;  ///< control steps of that phase already done
  bool simulator_failed = false;
};

class ClosedLoop {
 public:
  /// Builds the plant for `scenario` (seed: options.seed or the scenario's) and resets it to the
  /// scenario's initial state, as runScenario() does. options.failure is used; observer,
  /// progress and stop_after_s are not (the caller steps).
  explicit ClosedLoop(Scenario scenario, const RunOptions& options = {});
  ClosedLoop(const ClosedLoop&) = delete;
  ClosedLoop& operator=(const ClosedLoop&) = delete;

  /// One control period; the sample of its end, or nothing once the last phase is done or a
  /// failure ended the run (the step that failed still returns its sample, as the runner
  /// records it).
  std::optional<Sample> step();
  /// Steps while time_s() < t_s - dt / 2 and the run goes on; appends the samples to `out`
  /// when given. Returns false when the run ended before t_s.
  bool runUntil(double t_s, std::vector<Sample>* out = nullptr);

  bool ended() const;
  double time_s() const { return plant_.time_s(); }
  double controlPeriod_s() const { return plant_.controlPeriod_s(); }
  /// Phase of the next step, and the control steps of it already done.
  int phase() const { return phase_; }
  int stepInPhase() const { return step_in_phase_; }
  /// Sim time at which phase `index` starts [s] (sum of the whole steps of the earlier ones).
  double phaseStart_s(int index) const;
  int phaseSteps(int index) const;

  ClosedLoopSnapshot snapshot() const;
  /// Back to `s` (taken from this loop). The scenario is not part of a snapshot: edits to
  /// scenario() made after it stay (that is how a run branches).
  void restore(const ClosedLoopSnapshot& s);
  /// restore() for a snapshot whose plant state was edited (sim::Plant::restoreEdited).
  void restoreEdited(const ClosedLoopSnapshot& s);

  sim::Plant& plant() { return plant_; }
  const sim::Plant& plant() const { return plant_; }
  const controller::Controller& controller() const { return controller_; }
  Scenario& scenario() { return scenario_; }
  const Scenario& scenario() const { return scenario_; }
  const FailureMonitor& monitor() const { return monitor_; }

 private:
  void restoreLoopParts(const ClosedLoopSnapshot& s);

  Scenario scenario_;
  sim::Plant plant_;
  controller::Controller controller_;
  std::optional<ReferenceGenerator> references_;  // refers to scenario_; re-made on restore
  double ee_reach_m_ = 0.0;
  FailureMonitor monitor_;
  int phase_ = 0;
  int step_in_phase_ = 0;
  bool simulator_failed_ = false;
};

}  // namespace aerobull::scenarios
