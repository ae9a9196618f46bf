#include "aerobull/scenarios/closed_loop.hpp"

#include <cmath>

#include "aerobull/scenarios/sample_recorder.hpp"
#include "aerobull/scenarios/scenario_plant.hpp"
#include "aerobull/sim/mujoco_error.hpp"

namespace aerobull::scenarios {
namespace {

std::uint64_t seedOf(const Scenario& scenario, const RunOptions& options) {
  return options.seed.value_or(scenario.seed);
}

}  // namespace

ClosedLoop::ClosedLoop(Scenario scenario, const RunOptions& options)
    : scenario_(std::move(scenario)),
      plant_(makePlant(scenario_, seedOf(scenario_, options))),
      controller_(scenario_.controller),
      monitor_(options.failure) {
  plant_.reset(initialStateOf(scenario_), seedOf(scenario_, options));
  ee_reach_m_ = plant_.eeReach_m();
  references_.emplace(scenario_, ee_reach_m_);
}

int ClosedLoop::phaseSteps(int index) const {
  return static_cast<int>(std::lround(
      scenario_.phases.at(static_cast<std::size_t>(index)).duration_s / plant_.controlPeriod_s()));
}

double ClosedLoop::phaseStart_s(int index) const {
  int steps = 0;
  for (int k = 0; k < index; ++k) steps += phaseSteps(k);
  return steps * plant_.controlPeriod_s();
}

bool ClosedLoop::ended() const {
  if (simulator_failed_ || monitor_.failure() != Failure::kNone) return true;
  // a phase with no steps left is passed over by step(); only the last one ends the run
  for (int k = phase_; k < static_cast<int>(scenario_.phases.size()); ++k) {
    if ((k == phase_ ? step_in_phase_ : 0) < phaseSteps(k)) return false;
  }
  return true;
}

std::optional<Sample> ClosedLoop::step() {
  if (ended()) return std::nullopt;
  const int phases = static_cast<int>(scenario_.phases.size());
  while (step_in_phase_ >= phaseSteps(phase_)) {
    // runScenario() calls beginPhase() for a phase without steps too; it only clears a timer
    ++phase_;
    step_in_phase_ = 0;
    if (phase_ >= phases) return std::nullopt;
  }
  const int k = phase_;
  const Phase& phase = scenario_.phases[static_cast<std::size_t>(k)];
  if (step_in_phase_ == 0) monitor_.beginPhase();
  const double dt = plant_.controlPeriod_s();

  // the body of runScenario()'s loop, in its order
  const controller::State& estimate = plant_.state();
  if (monitor_.touches(plant_.eeContact())) references_->onContact(estimate.p_WB_W);
  const controller::Reference ref = references_->reference(k);
  const controller::ActuatorCommand cmd = controller_.update(estimate, ref, dt);
  try {
    plant_.step(cmd);
  } catch (const sim::SimulationError& e) {
    monitor_.fail(Failure::kSimulatorWarning, e.what());
    simulator_failed_ = true;
    return std::nullopt;
  }
  const controller::State truth = plant_.trueState();
  Sample s = recordSample(plant_, truth, {ref, cmd, controller_.diagnostics()}, k, phase.delta_p_m);
  monitor_.check(plant_, truth, s.time_s, dt,
                 phase.isPush() && references_->contactPoint().has_value());
  ++step_in_phase_;
  return s;
}

bool ClosedLoop::runUntil(double t_s, std::vector<Sample>* out) {
  const double half = 0.5 * plant_.controlPeriod_s();
  while (time_s() < t_s - half) {
    std::optional<Sample> s = step();
    if (!s) return false;
    if (out) out->push_back(*s);
  }
  return true;
}

ClosedLoopSnapshot ClosedLoop::snapshot() const {
  ClosedLoopSnapshot s;
  s.plant = plant_.snapshot();
  s.controller = controller_;
  s.contact_point_W = references_->contactPoint();
  s.monitor = monitor_;
  s.phase = phase_;
  s.step_in_phase = step_in_phase_;
  s.simulator_failed = simulator_failed_;
  return s;
}

void ClosedLoop::restoreLoopParts(const ClosedLoopSnapshot& s) {
  controller_ = s.controller;
  references_.emplace(scenario_, ee_reach_m_);
  if (s.contact_point_W) references_->onContact(*s.contact_point_W);
  monitor_ = s.monitor;
  phase_ = s.phase;
  step_in_phase_ = s.step_in_phase;
  simulator_failed_ = s.simulator_failed;
}

void ClosedLoop::restore(const ClosedLoopSnapshot& s) {
  plant_.restore(s.plant);
  restoreLoopParts(s);
}

void ClosedLoop::restoreEdited(const ClosedLoopSnapshot& s) {
  plant_.restoreEdited(s.plant);
  restoreLoopParts(s);
}

}  // namespace aerobull::scenarios
