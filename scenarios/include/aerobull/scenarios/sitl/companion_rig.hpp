// The companion computer's side of a two-process SITL over the DDS link (`aerobull companion
// SCENARIO --dds`): the vehicle's hw::ControlLoop with DdsStateSource (odometry from PX4) as its
// primary source, DdsActuatorSink (ActuatorMotors, heartbeat, offboard handshake) and the two
// servos over their serial lines, the controller library in between. Nothing of the plant: in
// simulation the servo ports are the pseudo-terminals of the emulators the PX4 stand-in owns
// (px4_standin.hpp), on the vehicle the U2D2's /dev/ttyUSB*.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "aerobull/controller/controller.hpp"
#include "aerobull/hw/control_loop.hpp"
#include "aerobull/hw/dds/dds_actuator_sink.hpp"
#include "aerobull/hw/dds/dds_state_source.hpp"
#include "aerobull/hw/dds/latency_recorder.hpp"
#include "aerobull/hw/hardware_params.hpp"
#include "aerobull/scenarios/scenario.hpp"
#include "aerobull/scenarios/sitl/scenario_reference.hpp"

namespace aerobull::scenarios::sitl {

struct CompanionOptions {
  int domain_id = 0;
  double rate_Hz = 250.0;
  ReferenceOptions reference;
  bool realtime = true;
  /// Serial devices of the tilt (AX-12A) and plate (XL430) servos.
  std::string tilt_port;
  std::string plate_port;
  /// End the run once the handshake has confirmed a disarm (nothing is left to fly).
  bool stop_when_disarmed = true;
};

struct CompanionResult {
  hw::LoopReport loop;
  hw::dds::OffboardPhase phase = hw::dds::OffboardPhase::kStreaming;
  std::uint64_t odometry_received = 0;
  std::uint64_t odometry_late = 0;
  std::uint64_t odometry_out_of_order = 0;
  std::uint64_t motors_sent = 0;
  std::uint64_t heartbeats_sent = 0;
  std::uint64_t commands_sent = 0;
  /// Guard disarms (lost odometry) while the handshake was still streaming, re-armed at once:
  /// PX4 had not been asked for offboard or arming, the motors were off.
  std::uint64_t rearms_before_offboard = 0;
  /// vehicle_odometry publish-to-receive latency (stand-in -> companion).
  hw::dds::LatencySummary odometry_latency;
  /// The first EE touch as the companion saw it (WallContactDetector on the odometry): loop
  /// time [s] and the estimated O_B the push setpoints hang on [m]; unset in hover or before.
  std::optional<double> contact_at_s;
  Eigen::Vector3d contact_p_WB_W = Eigen::Vector3d::Zero();

  /// The loop report, the contact line `companion: contact latched at t = T s, O_B = (x, y, z)
  /// m` when there was one, then one line `companion: final_mode=... phase=... ...` (key=value,
  /// for scripts and the two-process tests).
  std::string summary() const;
};

class CompanionRig {
 public:
  /// scenario must outlive the rig. Opens and configures both servos, joins the DDS domain.
  /// Throws hw::DynamixelError / TransportError for the servos, std::runtime_error from DDS,
  /// std::invalid_argument for bad options.
  CompanionRig(const Scenario& scenario, const CompanionOptions& options);
  ~CompanionRig();
  CompanionRig(const CompanionRig&) = delete;
  CompanionRig& operator=(const CompanionRig&) = delete;

  /// Runs the loop for duration_s [s] of wall-clock time, until requestStop(), or (with
  /// stop_when_disarmed) until PX4 confirmed the disarm.
  CompanionResult run(double duration_s);
  /// Ends run() after its current cycle; asked before run() began, run() ends after its first
  /// cycle (a SIGTERM between the handler's installation and run() is not lost).
  /// Async-signal-safe.
  void requestStop();
  /// Leaves a latched disarm on both ends at once: the loop's guard (ControlLoop::rearm) and
  /// the handshake (DdsActuatorSink::rearm), which then streams, switches and arms again. Not
  /// while run() is in progress (the loop thread does it itself for a disarm before the
  /// handshake began, see CompanionResult::rearms_before_offboard).
  void rearm();

  hw::ControlLoop& loop();
  hw::dds::DdsActuatorSink& actuatorSink();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aerobull::scenarios::sitl
