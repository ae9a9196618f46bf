// The vehicle side of a SITL cycle: after the loop wrote its sinks, the plant advances to the
// cycle's wall-clock time with the rotor speeds PX4 would apply and the servo shafts' positions
// as joint targets; then failures are checked and the flight is measured.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "aerobull/hw/control_loop.hpp"
#include "aerobull/scenarios/failure_monitor.hpp"
#include "aerobull/scenarios/scenario.hpp"
#include "aerobull/scenarios/sitl/emulated_servo_shafts.hpp"
#include "aerobull/scenarios/sitl/plant_motor_publisher.hpp"
#include "aerobull/scenarios/sitl/scenario_reference.hpp"
#include "aerobull/scenarios/sitl/sitl_result.hpp"
#include "aerobull/sim/plant.hpp"

namespace aerobull::scenarios::sitl {

struct StepperParams {
  FailureRule failure;
  /// Plate within this of its target counts as arrived [m]: 0.1 mm, as the sim's plate test
  /// (the screw drive tracks its goal to micrometres; the MJCF PD adds a lag far below this).
  double plate_arrival_tolerance_m = 1e-4;
  /// Most plant steps one cycle may take to catch up with wall-clock time after skipped
  /// deadlines [-]: 25 = 0.1 s at 250 Hz; a longer stall is not replayed in one burst.
  int max_catch_up_steps = 25;
};

class PlantStepper final : public hw::CycleObserver {
 public:
  /// Everything must outlive the stepper. stop is called once on a flight failure.
  PlantStepper(sim::Plant& plant, const PlantMotorPublisher& motors, EmulatedServoShafts& shafts,
               ScenarioReference& reference, const Scenario& scenario, const StepperParams& params,
               std::function<void()> stop);

  /// Steps the plant so its time reaches the cycle's loop time (at least one step), then
  /// checks and measures. Never throws: a simulator error is a flight failure.
  void onCycle(const hw::CycleRecord& record, const controller::Diagnostics& diagnostics) override;

  /// Room for the contact force of this many cycles, so the loop's cycles do not allocate.
  void reserveForceSamples(std::size_t cycles) { contact_force_.reserve(cycles); }
  /// Fills the flight fields of result.
  void report(SitlResult& result) const;

 private:
  void stepOnce();
  void fail(Failure failure, const std::string& detail);
  void measure(const hw::CycleRecord& record, const controller::Diagnostics& diagnostics,
               long steps);

  sim::Plant& plant_;
  const PlantMotorPublisher& motors_;
  EmulatedServoShafts& shafts_;
  ScenarioReference& reference_;
  const Scenario& scenario_;
  StepperParams params_;
  std::function<void()> stop_;
  controller::ActuatorCommand applied_;

  FailureMonitor monitor_;
  double max_position_error_m_ = 0.0;
  double max_attitude_error_rad_ = 0.0;
  double plate_target_m_ = 0.0;
  std::optional<double> plate_arrival_s_;
  std::optional<double> first_contact_s_;
  std::vector<ContactForceSample> contact_force_;
  std::uint64_t steps_ = 0;
  std::uint64_t catch_up_steps_ = 0;
};

}  // namespace aerobull::scenarios::sitl
