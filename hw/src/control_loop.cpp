#include "aerobull/hw/control_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "aerobull/controller/finite.hpp"
#include "aerobull/hw/monotonic_clock.hpp"
#include "aerobull/hw/periodic_timer.hpp"

namespace aerobull::hw {
namespace {

LoopCounters since(const LoopCounters& now, const LoopCounters& then) {
  LoopCounters d;
  d.cycles = now.cycles - then.cycles;
  d.fresh_states = now.fresh_states - then.fresh_states;
  d.missing_states = now.missing_states - then.missing_states;
  d.invalid_states = now.invalid_states - then.invalid_states;
  d.rejected_commands = now.rejected_commands - then.rejected_commands;
  d.held_cycles = now.held_cycles - then.held_cycles;
  d.disarmed_cycles = now.disarmed_cycles - then.disarmed_cycles;
  d.feedback_misses = now.feedback_misses - then.feedback_misses;
  d.source_errors = now.source_errors - then.source_errors;
  d.sink_errors = now.sink_errors - then.sink_errors;
  return d;
}

void printToStderr(const std::string& line) {
  std::fprintf(stderr, "aerobull hw: %s\n", line.c_str());
}

}  // namespace

std::string LoopReport::summary() const {
  char text[512];
  std::snprintf(text, sizeof(text),
                "loop: %llu of %llu expected cycles in %.3f s; states fresh %llu, missing %llu, "
                "invalid %llu; held %llu, disarmed %llu cycles, final mode %s; feedback misses "
                "%llu; errors: sources %llu, sinks %llu; %s%s\n",
                static_cast<unsigned long long>(counters.cycles),
                static_cast<unsigned long long>(expected_cycles), duration_s,
                static_cast<unsigned long long>(counters.fresh_states),
                static_cast<unsigned long long>(counters.missing_states),
                static_cast<unsigned long long>(counters.invalid_states),
                static_cast<unsigned long long>(counters.held_cycles),
                static_cast<unsigned long long>(counters.disarmed_cycles), toString(final_mode),
                static_cast<unsigned long long>(counters.feedback_misses),
                static_cast<unsigned long long>(counters.source_errors),
                static_cast<unsigned long long>(counters.sink_errors),
                realtime.fifo ? "SCHED_FIFO" : "normal priority",
                realtime.memory_locked ? ", memory locked" : "");
  return std::string(text) + "loop timing: " + timing.summary() + "\nloop jitter (period - " +
         "nominal):\n" + timing.histogramText();
}

ControlLoop::ControlLoop(controller::Controller& controller, StateSource& state_source,
                         ReferenceSource& reference_source, const ControlLoopParams& params)
    : controller_(controller),
      state_source_(state_source),
      reference_source_(reference_source),
      params_(params),
      log_(printToStderr),
      guard_(params.guard) {
  if (!(params.rate_Hz > 0.0) || !(params.max_dt_s > 0.0)) {
    throw std::invalid_argument("control loop: rate_Hz and max_dt_s must be > 0");
  }
  watch(state_source.name(), state_source.health());
}

void ControlLoop::addFeedback(StateSource& source) {
  feedback_.push_back(&source);
  watch(source.name(), source.health());
}

void ControlLoop::addSink(ActuatorSink& sink) {
  sinks_.push_back(&sink);
  watch(sink.name(), sink.health());
}

void ControlLoop::watch(const char* name, const DeviceHealth& health) {
  // a device both source and sink (a servo channel) is watched once
  for (const auto& entry : watched_) {
    if (entry.health == &health) return;
  }
  watched_.push_back(Watched{name, &health, health.changes});
}

void ControlLoop::event(const std::string& line) {
  if (events_.size() < params_.max_report_events) events_.push_back(line);
  if (log_) log_(line);
}

void ControlLoop::checkHealth() {
  for (auto& entry : watched_) {
    if (entry.health->changes == entry.seen_changes) continue;
    entry.seen_changes = entry.health->changes;
    event(entry.health->message);
  }
  if (guard_.mode() != reported_mode_) {
    reported_mode_ = guard_.mode();
    if (reported_mode_ == GuardMode::kHolding) {
      event("no fresh state: holding the last command (for at most " +
            std::to_string(params_.guard.hold_cycles) + " cycles)");
    } else if (reported_mode_ == GuardMode::kDisarmed) {
      event("no fresh state for " + std::to_string(guard_.missedCycles()) +
            " cycles: disarmed (rotors NaN, servos hold) until rearm()");
    } else if (reported_mode_ == GuardMode::kActive) {
      event("state fresh: commands active");
    }
  }
}

const CycleRecord& ControlLoop::step(double time_s) {
  record_.cycle = counters_.cycles++;
  record_.time_s = time_s;
  record_.controller_ran = false;
  record_.controller_dt_s = 0.0;

  // read state: the primary source decides freshness, feedback fills in servo positions
  bool fresh = false;
  try {
    fresh = state_source_.read(state_);
  } catch (const std::exception& error) {
    ++counters_.source_errors;
    if (!source_error_reported_) {
      source_error_reported_ = true;
      event(std::string(state_source_.name()) +
            " threw (counted as missing from now on): " + error.what());
    }
  }
  for (StateSource* source : feedback_) {
    try {
      if (!source->read(state_)) ++counters_.feedback_misses;
    } catch (const std::exception& error) {
      ++counters_.source_errors;
      ++counters_.feedback_misses;
      if (!source_error_reported_) {
        source_error_reported_ = true;
        event(std::string(source->name()) + " threw: " + error.what());
      }
    }
  }
  if (fresh && !controller::isFinite(state_)) {
    fresh = false;
    ++counters_.invalid_states;
  }
  record_.state_fresh = fresh;

  // compute: the same Controller object the simulator runs
  if (fresh && guard_.mode() != GuardMode::kDisarmed) {
    ++counters_.fresh_states;
    reference_source_.read(time_s, record_.reference);
    const double nominal_dt_s = 1.0 / params_.rate_Hz;
    const double dt_s = updated_once_ ? time_s - last_update_s_ : nominal_dt_s;
    record_.controller_dt_s = std::clamp(dt_s, 0.0, params_.max_dt_s);
    const controller::ActuatorCommand command =
        controller_.update(state_, record_.reference, record_.controller_dt_s);
    last_update_s_ = time_s;
    updated_once_ = true;
    record_.controller_ran = true;
    const GuardMode before = guard_.mode();
    guard_.accept(command);
    if (guard_.mode() != GuardMode::kActive && before != GuardMode::kDisarmed) {
      ++counters_.rejected_commands;
    }
  } else {
    if (fresh) {
      ++counters_.fresh_states;
    } else {
      ++counters_.missing_states;
    }
    guard_.miss();
  }
  if (guard_.mode() == GuardMode::kHolding) ++counters_.held_cycles;
  if (guard_.mode() == GuardMode::kDisarmed) ++counters_.disarmed_cycles;
  record_.mode = guard_.mode();
  record_.command = guard_.output();
  record_.state = state_;

  // write actuators
  for (ActuatorSink* sink : sinks_) {
    try {
      sink->write(record_.command);
    } catch (const std::exception& error) {
      ++counters_.sink_errors;
      if (!sink_error_reported_) {
        sink_error_reported_ = true;
        event(std::string(sink->name()) + " threw (further errors counted only): " + error.what());
      }
    }
  }
  checkHealth();
  if (observer_ != nullptr) observer_->onCycle(record_, controller_.diagnostics());
  return record_;
}

LoopReport ControlLoop::run(double duration_s) {
  stop_.store(false);
  const double period_s = 1.0 / params_.rate_Hz;
  LoopReport report;
  report.duration_s = duration_s;
  report.expected_cycles =
      static_cast<std::uint64_t>(std::floor(duration_s * params_.rate_Hz + 1e-9));
  report.timing = PeriodStatistics(period_s, params_.jitter_bin_width_s);
  const LoopCounters before = counters_;
  {
    RealtimeScope realtime(params_.realtime);
    report.realtime = realtime.status();
    PeriodicTimer timer(period_s);
    const double start_s = monotonicNow_s();
    timer.start();
    double previous_wake_s = 0.0;
    bool first = true;
    std::uint64_t last_k = 0;
    while (!stop_.load()) {
      const WakeUp wake = timer.wait();
      // deadline k of the grid start + k T (k = 1, 2, ...); cycles run at k = 1..expected
      const auto k =
          static_cast<std::uint64_t>(std::llround((wake.deadline_s - start_s) / period_s));
      if (k > report.expected_cycles) {
        // an overrun at the very end skipped deadlines inside the run: still count those, so
        // that cycles + missed deadlines = expected cycles holds for every run to its end
        const std::uint64_t first_skipped = k - wake.missed_deadlines;
        if (wake.overrun && first_skipped <= report.expected_cycles) {
          report.timing.addOverrun(report.expected_cycles - first_skipped + 1);
        }
        break;
      }
      if (wake.overrun) report.timing.addOverrun(wake.missed_deadlines);
      if (!first)
        report.timing.addPeriod(wake.wake_s - previous_wake_s, wake.wake_s - wake.deadline_s);
      first = false;
      previous_wake_s = wake.wake_s;
      last_k = k;
      step(wake.wake_s - start_s);
    }
    if (stop_.load()) {
      // ended early by requestStop(): the run was as long as its last cycle
      report.expected_cycles = last_k;
      report.duration_s = static_cast<double>(last_k) * period_s;
    }
  }
  report.counters = since(counters_, before);
  report.final_mode = guard_.mode();
  report.events = events_;
  return report;
}

void ControlLoop::rearm() {
  guard_.rearm();
  controller_.reset();
  updated_once_ = false;
  event("rearmed: waiting for a fresh state");
}

}  // namespace aerobull::hw
