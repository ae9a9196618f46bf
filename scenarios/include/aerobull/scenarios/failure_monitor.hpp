// The failures that end a flight (README, "Stability verdict"): NaN state, flip, a crash hull on
// the wall, the EE off the wall too long in a push, a simulator error. One monitor for the
// runner (scenarios/src/runner.cpp) and the SITL bridge (scenarios/src/sitl/plant_stepper.cpp),
// so both detect the same events with the same messages.
#pragma once

#include <string>

#include "aerobull/controller/types.hpp"
#include "aerobull/scenarios/run_record.hpp"
#include "aerobull/sim/plant.hpp"

namespace aerobull::scenarios {

/// Failure thresholds (README, "stability verdict").
struct FailureRule {
  double flip_deg = 60.0;             ///< |roll| or |pitch| beyond this is a flip
  double contact_latch_N = 0.5;       ///< EE normal force that counts as the first touch
  double contact_lost_after_s = 1.0;  ///< a push phase off the wall this long ends the run
};

/// Keeps the first failure of a flight and its message.
class FailureMonitor {
 public:
  explicit FailureMonitor(const FailureRule& rule = {}) : rule_(rule) {}

  /// The EE presses hard enough to count as touching the wall (the push setpoints latch on the
  /// first such contact).
  bool touches(const sim::EeContact& contact) const {
    return contact.normal_force_N > rule_.contact_latch_N;
  }

  /// A new phase: the time off the wall counts from zero again.
  void beginPhase() { off_wall_s_ = 0.0; }

  /// After a plant step of dt_s ending at time_s: checks, in this order, a non-finite true
  /// state, a flip, a crash hull on the wall, and, when `contact_loss_applies` (a push phase
  /// after the first touch), the EE off the wall longer than the rule allows. Returns the
  /// failure found now (kNone if none); the first one of the flight is kept.
  Failure check(const sim::Plant& plant, const controller::State& truth, double time_s, double dt_s,
                bool contact_loss_applies);

  /// Records a failure found elsewhere (a simulator error, a refused command). Returns false
  /// when a failure was recorded before (that one is kept).
  bool fail(Failure failure, const std::string& detail);

  Failure failure() const { return failure_; }
  const std::string& detail() const { return detail_; }
  const FailureRule& rule() const { return rule_; }

 private:
  FailureRule rule_;
  double off_wall_s_ = 0.0;
  Failure failure_ = Failure::kNone;
  std::string detail_;
};

}  // namespace aerobull::scenarios
