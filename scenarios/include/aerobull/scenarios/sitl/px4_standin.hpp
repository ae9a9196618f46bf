// The PX4 end of a two-process SITL over the DDS link (`aerobull sitl SCENARIO --dds`): the
// MuJoCo plant in wall-clock time behind the px4_msgs topics PX4's uXRCE-DDS bridge serves, so
// the companion process (`aerobull companion SCENARIO --dds`) runs the vehicle's loop exactly as
// against PX4.
//
//   out  rt/fmu/out/vehicle_odometry   sim::Plant::state() (the estimator model) in NED / FRD
//                                      (controller/frames.hpp), every cycle
//        rt/fmu/out/vehicle_status     arming_state, nav_state: every status_period_s and at once
//                                      on a change
//   in   rt/fmu/in/actuator_motors     through PX4's normalisation (PlantMotorPublisher) to the
//                                      rotors, while armed; disarmed = rotors NaN (stopped)
//        rt/fmu/in/offboard_control_mode  the heartbeat
//        rt/fmu/in/vehicle_command     DO_SET_MODE(custom, OFFBOARD) -> nav_state OFFBOARD, if the
//                                      heartbeat and setpoints are flowing; ARM_DISARM(1) -> armed
//                                      if in OFFBOARD; ARM_DISARM(0) -> disarmed
//   servos  the two emulators (AX-12A tilt, XL430 plate) on pseudo-terminals, owned here: their
//           shaft positions are the plant's joint targets. The companion opens their pty paths
//           (tiltPort(), platePort(); the command prints them) with its own serial drivers.
//
// Offboard-loss failsafe: while in OFFBOARD, when no OffboardControlMode heartbeat or no
// ActuatorMotors arrived for more than offboard_loss_timeout_s (1.0 s, PX4 v1.15's COM_OF_LOSS_T
// default), the vehicle is disarmed: rotors to zero, nav_state leaves OFFBOARD. (PX4's own
// action after the timeout is COM_OBL_RC_ACT, by default a position-hold mode, which a vehicle
// flown by direct actuator setpoints has no controller for in this stand-in: it stops the
// rotors, the conservative end.)
//
// The push: the stand-in owns the plant, so it records the EE's contact force on the wall (what
// a force sensor on the wall would measure; the companion does not see it, it learns of the
// touch from the odometry, wall_contact_detector.hpp) once per cycle while armed.
//
// On the ground until armed: the scenario's vehicle starts in the air, and PX4 would not spin
// the rotors before arming, so the plant is held at its initial state (not stepped) until the
// first arming; odometry of that state is published all along. Afterwards it runs in
// wall-clock time, catching up after skipped deadlines as PlantStepper does.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aerobull/hw/ax12a_emulator.hpp"
#include "aerobull/hw/dds/latency_recorder.hpp"
#include "aerobull/hw/hardware_params.hpp"
#include "aerobull/hw/period_statistics.hpp"
#include "aerobull/hw/px4_messages.hpp"
#include "aerobull/hw/realtime.hpp"
#include "aerobull/hw/xl430_emulator.hpp"
#include "aerobull/scenarios/scenario.hpp"
#include "aerobull/scenarios/sitl/sitl_result.hpp"
#include "aerobull/sim/plant.hpp"

namespace aerobull::scenarios::sitl {

struct StandInParams {
  /// DDS domain id (0..232).
  int domain_id = 0;
  /// Plant and odometry rate [Hz]; 1 / rate a whole number of physics steps (250 as the loop).
  double rate_Hz = 250.0;
  /// PX4 v1.15 COM_OF_LOSS_T default [s].
  double offboard_loss_timeout_s = 1.0;
  /// VehicleStatus period [s] when nothing changes: 0.1 s = 10 Hz, twice the rate the
  /// companion's handshake re-sends at (retry_s 0.2 s).
  double status_period_s = 0.1;
  /// Most plant steps one cycle takes to catch up after skipped deadlines (as StepperParams).
  int max_catch_up_steps = 25;
  /// SCHED_FIFO / mlockall for the plant thread (falls back with a warning).
  bool realtime = true;
};

/// The vehicle as PX4 sees it.
struct StandInStatus {
  bool armed = false;
  bool offboard = false;
};

struct StandInResult {
  std::uint64_t cycles = 0;
  std::uint64_t odometry_sent = 0;
  std::uint64_t motors_received = 0;
  std::uint64_t heartbeats_received = 0;
  std::uint64_t commands_received = 0;
  std::uint64_t commands_rejected = 0;
  hw::PeriodStatistics timing{1.0};
  hw::RealtimeStatus realtime;
  /// Monotonic clock [s] (hw::monotonicNow_s) of the first arming, of a disarm by
  /// VehicleCommand, and of the offboard-loss failsafe.
  std::optional<double> armed_at_s;
  std::optional<double> disarmed_by_command_at_s;
  std::optional<double> failsafe_at_s;
  /// Silence of the heartbeat or setpoint stream when the failsafe fired [s].
  double failsafe_silence_s = 0.0;
  /// Time spent armed [s] (wall clock).
  double armed_s = 0.0;
  /// While armed: largest distance of the true O_B from the initial position (the hover
  /// setpoint) [m] and largest angle of the true attitude from the initial one [deg].
  double max_position_error_m = 0.0;
  double max_attitude_error_deg = 0.0;
  /// Monotonic clock [s] of the last ActuatorMotors received (the companion's last cycle).
  std::optional<double> last_motors_at_s;
  /// The first EE touch (normal force above FailureRule::contact_latch_N, the runner's rule):
  /// monotonic clock [s] and the true O_B then [m].
  std::optional<double> first_contact_at_s;
  Eigen::Vector3d first_contact_p_WB_W = Eigen::Vector3d::Zero();
  /// The EE's normal force on the wall, every cycle while armed (0 off the wall), stamped with
  /// the monotonic clock.
  std::vector<ContactForceSample> contact_force;

  /// A simulator error ends the plant (the DDS side keeps answering).
  std::string simulation_error;
  double sim_time_s = 0.0;
  StandInStatus final_status;
  /// ActuatorMotors publish-to-receive latency (their timestamp against the clock on arrival).
  hw::dds::LatencySummary motor_latency;

  std::string summary() const;
};

class Px4StandIn {
 public:
  /// scenario must outlive the stand-in. Builds the plant (servo models off: the emulators are
  /// the servos, as in SitlRig), starts the emulators at the initial tilt and plate, and joins
  /// the DDS domain. Throws std::invalid_argument for bad params, sim errors for the model,
  /// std::runtime_error from DDS.
  Px4StandIn(const Scenario& scenario, const StandInParams& params);
  ~Px4StandIn();
  Px4StandIn(const Px4StandIn&) = delete;
  Px4StandIn& operator=(const Px4StandIn&) = delete;

  /// The emulators' pty paths: what the companion opens as its servo ports.
  const std::string& tiltPort() const;
  const std::string& platePort() const;

  /// Runs for duration_s [s] of wall-clock time or until requestStop().
  StandInResult run(double duration_s);
  /// Callable from any thread.
  void requestStop() { stop_.store(true); }
  /// Stops publishing odometry (a lost EKF output), for tests; any thread.
  void setOdometryWithheld(bool withheld) { withheld_.store(withheld); }
  /// Any thread.
  bool armed() const { return armed_.load(); }

  const sim::Plant& plant() const;
  const hw::HardwareParams& hardware() const;
  hw::Ax12aEmulator& tiltEmulator();
  hw::Xl430Emulator& plateEmulator();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> withheld_{false};
  std::atomic<bool> armed_{false};
};

/// The plant's state (world z-up / body FLU) as PX4's VehicleOdometry (NED / FRD), through
/// controller/frames.hpp; the inverse of hw::stateFromPx4Odometry. Both timestamps = now_us.
hw::Px4VehicleOdometry px4OdometryFromState(const controller::State& state, std::uint64_t now_us);

}  // namespace aerobull::scenarios::sitl
