// What a SITL run reports: the loop's timing and counters, what the vehicle did, what went
// wrong and in which cycle.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "aerobull/hw/control_loop.hpp"
#include "aerobull/scenarios/run_record.hpp"

namespace aerobull::scenarios::sitl {

/// The EE's normal force on the wall in one cycle of a SITL flight (the plant's contact
/// sensor: what a force sensor on the wall would read).
struct ContactForceSample {
  double time_s = 0.0;  ///< loop time (SitlResult) or monotonic clock (StandInResult) [s]
  double normal_force_N = 0.0;
};

/// Mean normal force of the samples in [from_s, to_s] [N]; NaN when none lies there.
double meanNormalForce_N(const std::vector<ContactForceSample>& samples, double from_s,
                         double to_s);

/// One line of the run's log, stamped with the loop cycle and loop time it happened in.
struct SitlEvent {
  std::uint64_t cycle = 0;
  double time_s = 0.0;  ///< loop time [s]
  std::string text;
};

struct SitlResult {
  hw::LoopReport loop;
  /// A failure of the flight (NaN state, flip, crash, simulator warning); it ends the run.
  Failure failure = Failure::kNone;
  std::string failure_detail;
  /// Every loop event (device health changes, hold / disarm), in order.
  std::vector<SitlEvent> events;
  /// The servos' transitions into a fault (not answering, error bits), in order. On a shared
  /// host a stall of the whole machine (tens of ms) can make a healthy emulator miss the
  /// driver's reply timeout three times running; such a fault recovers at the next retry and
  /// stays listed here.
  std::vector<SitlEvent> device_faults;
  /// The health messages of the servos still in fault when the run ended.
  std::vector<std::string> devices_faulty_at_end;

  /// Largest distance of O_B (true) from the position setpoint [m]: all along in hover, after
  /// settle_s in waypoint phases (not in push phases, whose setpoint lies behind the wall).
  double max_position_error_m = 0.0;
  /// Largest angle between the true and the desired attitude [deg].
  double max_attitude_error_deg = 0.0;
  /// Plate target at the end [m], true plate position at the end [m], and the loop time [s]
  /// at which the plate first came within the arrival tolerance of its final target.
  double plate_target_m = 0.0;
  double final_plate_m = 0.0;
  std::optional<double> plate_arrival_s;
  /// The first EE touch (normal force above FailureRule::contact_latch_N, where the push
  /// setpoints latch), loop time [s]; and the normal force every cycle the controller ran.
  std::optional<double> first_contact_s;
  std::vector<ContactForceSample> contact_force;
  /// Plant steps taken, and how many of them caught up after skipped loop deadlines.
  std::uint64_t plant_steps = 0;
  std::uint64_t catch_up_steps = 0;
  double sim_time_s = 0.0;

  /// No flight failure, no servo in fault at the end, not disarmed at the end.
  bool ok() const {
    return failure == Failure::kNone && devices_faulty_at_end.empty() &&
           loop.final_mode != hw::GuardMode::kDisarmed;
  }
  /// Several lines: the flight, the faults, then the loop report (timing statistics).
  std::string summary() const;
};

}  // namespace aerobull::scenarios::sitl
