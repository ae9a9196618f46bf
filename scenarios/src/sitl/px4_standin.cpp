#include "aerobull/scenarios/sitl/px4_standin.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "aerobull/controller/angles.hpp"
#include "aerobull/controller/frames.hpp"
#include "aerobull/hw/command_guard.hpp"
#include "aerobull/hw/dds/dds_participant.hpp"
#include "aerobull/hw/dds/px4_dds_convert.hpp"
#include "aerobull/hw/monotonic_clock.hpp"
#include "aerobull/hw/periodic_timer.hpp"
#include "aerobull/scenarios/failure_monitor.hpp"
#include "aerobull/scenarios/scenario_plant.hpp"
#include "aerobull/scenarios/sitl/emulated_servo_shafts.hpp"
#include "aerobull/scenarios/sitl/plant_motor_publisher.hpp"
#include "aerobull/scenarios/sitl/servo_emulators.hpp"
#include "aerobull/sim/mujoco_error.hpp"
#include "dds_thread_priority.hpp"
#include "px4_msgs/msg/ActuatorMotorsPubSubTypes.h"
#include "px4_msgs/msg/OffboardControlModePubSubTypes.h"
#include "px4_msgs/msg/VehicleCommandPubSubTypes.h"
#include "px4_msgs/msg/VehicleOdometryPubSubTypes.h"
#include "px4_msgs/msg/VehicleStatusPubSubTypes.h"

namespace aerobull::scenarios::sitl {

namespace msg = px4_msgs::msg::dds_;
namespace dds = hw::dds;

/// NAVIGATION_STATE_MANUAL (VehicleStatus.msg v1.15): where the failsafe leaves the nav state.
constexpr std::uint8_t kNavigationStateManual = 0;

hw::Px4VehicleOdometry px4OdometryFromState(const controller::State& state, std::uint64_t now_us) {
  hw::Px4VehicleOdometry m;
  m.timestamp = now_us;
  m.timestamp_sample = now_us;
  m.pose_frame = hw::Px4VehicleOdometry::kPoseFrameNed;
  m.velocity_frame = hw::Px4VehicleOdometry::kVelocityFrameNed;
  // column i of R_NF is FRD axis i in NED: FRD -> FLU -> world -> NED (frames.hpp)
  Eigen::Matrix3d R_NF;
  for (int i = 0; i < 3; ++i) {
    R_NF.col(i) =
        controller::worldToNed(state.R_WB * controller::frdToFlu(Eigen::Vector3d::Unit(i)));
  }
  double q[4];
  controller::rotationToWxyz(R_NF, q);
  const Eigen::Vector3d p = controller::worldToNed(state.p_WB_W);
  const Eigen::Vector3d v = controller::worldToNed(state.v_WB_W);
  const Eigen::Vector3d w = controller::fluToFrd(state.w_B);
  for (int i = 0; i < 3; ++i) {
    m.position[static_cast<std::size_t>(i)] = static_cast<float>(p[i]);
    m.velocity[static_cast<std::size_t>(i)] = static_cast<float>(v[i]);
    m.angular_velocity[static_cast<std::size_t>(i)] = static_cast<float>(w[i]);
  }
  for (int i = 0; i < 4; ++i) m.q[static_cast<std::size_t>(i)] = static_cast<float>(q[i]);
  return m;
}

namespace {

sim::PlantConfig standInPlantConfig(const Scenario& scenario, const StandInParams& params) {
  if (!(params.rate_Hz > 0.0) || !(params.offboard_loss_timeout_s > 0.0) ||
      !(params.status_period_s > 0.0) || params.max_catch_up_steps < 1) {
    throw std::invalid_argument(
        "sitl --dds: rate, offboard loss timeout and status period must be > 0, catch-up >= 1");
  }
  dds::validateDomainId(params.domain_id);
  sim::PlantConfig config = plantConfigFor(scenario, scenario.seed);
  config.control_rate_Hz = params.rate_Hz;
  config.tilt_servo.rate_limit_enabled = false;  // the emulators are the servos (sitl_rig.hpp)
  config.plate_servo.rate_limit_enabled = false;
  return config;
}

}  // namespace

struct Px4StandIn::Impl {
  /// What the DDS listener threads hand to the plant thread.
  struct Inbox {
    std::mutex mutex;
    std::optional<hw::Px4ActuatorMotors> motors;
    std::uint64_t motors_received = 0;
    std::uint64_t heartbeats_received = 0;
    double last_motor_s = -1.0;      // monotonic [s]; < 0: never
    double last_heartbeat_s = -1.0;  // of a heartbeat with direct_actuator set
    std::vector<msg::VehicleCommand_> commands;
  };

  Impl(const Scenario& scenario_in, const StandInParams& params_in)
      : scenario(scenario_in),
        params(params_in),
        hardware(hw::hardwareParamsFor(scenario_in.controller.vehicle)),
        plant(std::make_unique<sim::Plant>(
            makePlant(scenario_in, standInPlantConfig(scenario_in, params_in)))),
        motor_publisher(hardware.motors),
        participant(
            params_in.domain_id, "aerobull px4 stand-in",
            params_in.realtime ? hardware.loop.realtime.fifo_priority - kDdsBelowLoopPriority : 0),
        odometry_writer(participant, dds::kVehicleOdometry, dds::kPx4WriterQos),
        status_writer(participant, dds::kVehicleStatus, dds::kPx4WriterQos) {
    initial = initialStateOf(scenario);
    plant->reset(initial, scenario.seed);

    ServoEmulators servos = makeServoEmulators(initial, hardware, params.realtime);
    tilt_emulator = std::move(servos.tilt);
    plate_emulator = std::move(servos.plate);
    shafts = std::make_unique<EmulatedServoShafts>(*tilt_emulator, hardware.tilt_map,
                                                   *plate_emulator, hardware.plate_map);
    applied.tilt_rad = shafts->tilt_rad();
    applied.plate_position_m = shafts->plate_m();

    // readers last: they deliver as soon as they exist
    motor_reader = std::make_unique<dds::DdsReader<msg::ActuatorMotors_PubSubType>>(
        participant, dds::kActuatorMotors, dds::kPx4ReaderQos,
        [this](const msg::ActuatorMotors_& m) {
          const std::uint64_t now_us = dds::linkTime_us();
          motor_latency.add(m.timestamp(), now_us);
          const std::lock_guard<std::mutex> lock(inbox.mutex);
          inbox.motors = dds::fromDds(m);
          inbox.last_motor_s = 1e-6 * static_cast<double>(now_us);
          ++inbox.motors_received;
        });
    heartbeat_reader = std::make_unique<dds::DdsReader<msg::OffboardControlMode_PubSubType>>(
        participant, dds::kOffboardControlMode, dds::kPx4ReaderQos,
        [this](const msg::OffboardControlMode_& m) {
          if (!m.direct_actuator()) return;
          const std::lock_guard<std::mutex> lock(inbox.mutex);
          inbox.last_heartbeat_s = hw::monotonicNow_s();
          ++inbox.heartbeats_received;
        });
    command_reader = std::make_unique<dds::DdsReader<msg::VehicleCommand_PubSubType>>(
        participant, dds::kVehicleCommand, dds::kVehicleCommand.px4_qos,
        [this](const msg::VehicleCommand_& m) {
          const std::lock_guard<std::mutex> lock(inbox.mutex);
          if (inbox.commands.size() < kMaxQueuedCommands) inbox.commands.push_back(m);
        });
  }

  /// The offboard signal (heartbeat and setpoints) is present at now_s.
  bool offboardSignal(double now_s, double last_heartbeat_s, double last_motor_s) const {
    return last_heartbeat_s >= 0.0 && last_motor_s >= 0.0 &&
           now_s - last_heartbeat_s <= params.offboard_loss_timeout_s &&
           now_s - last_motor_s <= params.offboard_loss_timeout_s;
  }

  void handle(const msg::VehicleCommand_& command, bool signal, double now_s,
              StandInResult& result) {
    ++result.commands_received;
    if (command.command() == dds::kVehicleCmdDoSetMode) {
      const bool to_offboard =
          command.param1() == dds::kSetModeCustom && command.param2() == dds::kPx4MainModeOffboard;
      // PX4 refuses OFFBOARD without a prior stream
      if (to_offboard && signal) {
        status.offboard = true;
      } else {
        ++result.commands_rejected;
      }
    } else if (command.command() == dds::kVehicleCmdComponentArmDisarm) {
      if (command.param1() == dds::kArm) {
        if (status.offboard && signal) {
          status.armed = true;
          if (!result.armed_at_s) result.armed_at_s = now_s;
        } else {
          ++result.commands_rejected;
        }
      } else if (status.armed) {
        status.armed = false;
        if (!result.disarmed_by_command_at_s) result.disarmed_by_command_at_s = now_s;
      }
    } else {
      ++result.commands_rejected;
    }
  }

  void publishStatus(std::uint64_t now_us) {
    msg::VehicleStatus_ m;
    m.timestamp(now_us);
    m.arming_state(status.armed ? dds::kArmingStateArmed : dds::kArmingStateDisarmed);
    m.nav_state(status.offboard ? dds::kNavigationStateOffboard : kNavigationStateManual);
    status_writer.write(m);
  }

  /// Steps the plant to the wall-clock time since the first arming.
  void stepPlant(double run_s, StandInResult& result) {
    const double period_s = plant->controlPeriod_s();
    const long behind = std::lround((run_s - plant->time_s()) / period_s);
    const long steps = std::clamp(behind, 1L, static_cast<long>(params.max_catch_up_steps));
    applied.rotor_speed_rad_s = status.armed && motors_applied
                                    ? motor_publisher.rotorSpeeds_rad_s()
                                    : hw::CommandGuard::disarmed().rotor_speed_rad_s;
    try {
      for (long n = 0; n < steps; ++n) {
        applied.tilt_rad = shafts->tilt_rad();
        applied.plate_position_m = shafts->plate_m();
        plant->step(applied);
      }
    } catch (const std::exception& error) {
      result.simulation_error = sim::oneLine(error.what());
    }
  }

  void measure(double now_s, StandInResult& result) const {
    const controller::State truth = plant->trueState();
    const double force_N = plant->eeContact().normal_force_N;
    result.contact_force.push_back(ContactForceSample{now_s, force_N});
    if (!result.first_contact_at_s && force_N > FailureRule{}.contact_latch_N) {
      result.first_contact_at_s = now_s;
      result.first_contact_p_WB_W = truth.p_WB_W;
    }
    result.max_position_error_m =
        std::max(result.max_position_error_m, (truth.p_WB_W - initial.p_WB_W).norm());
    const double angle_rad = Eigen::AngleAxisd(initial.R_WB.transpose() * truth.R_WB).angle();
    result.max_attitude_error_deg =
        std::max(result.max_attitude_error_deg, angle_rad * controller::kRadToDeg);
  }

  static constexpr std::size_t kMaxQueuedCommands = 64;
  /// Flight the force samples are reserved for [s]: 10 min, 2.4 MB at 250 Hz.
  static constexpr double kMaxReservedForce_s = 600.0;

  const Scenario& scenario;
  StandInParams params;
  hw::HardwareParams hardware;
  std::unique_ptr<sim::Plant> plant;
  sim::InitialState initial;
  std::unique_ptr<hw::Ax12aEmulator> tilt_emulator;
  std::unique_ptr<hw::Xl430Emulator> plate_emulator;
  std::unique_ptr<EmulatedServoShafts> shafts;
  PlantMotorPublisher motor_publisher;
  bool motors_applied = false;
  controller::ActuatorCommand applied;
  StandInStatus status;
  Inbox inbox;
  dds::LatencyRecorder motor_latency;
  dds::DdsParticipant participant;
  dds::DdsWriter<msg::VehicleOdometry_PubSubType> odometry_writer;
  dds::DdsWriter<msg::VehicleStatus_PubSubType> status_writer;
  std::unique_ptr<dds::DdsReader<msg::ActuatorMotors_PubSubType>> motor_reader;
  std::unique_ptr<dds::DdsReader<msg::OffboardControlMode_PubSubType>> heartbeat_reader;
  std::unique_ptr<dds::DdsReader<msg::VehicleCommand_PubSubType>> command_reader;
};

Px4StandIn::Px4StandIn(const Scenario& scenario, const StandInParams& params)
    : impl_(std::make_unique<Impl>(scenario, params)) {}

Px4StandIn::~Px4StandIn() {
  // the readers' threads first: they write into the inbox
  impl_->command_reader.reset();
  impl_->heartbeat_reader.reset();
  impl_->motor_reader.reset();
}

const std::string& Px4StandIn::tiltPort() const { return impl_->tilt_emulator->devicePath(); }
const std::string& Px4StandIn::platePort() const { return impl_->plate_emulator->devicePath(); }
const sim::Plant& Px4StandIn::plant() const { return *impl_->plant; }
const hw::HardwareParams& Px4StandIn::hardware() const { return impl_->hardware; }
hw::Ax12aEmulator& Px4StandIn::tiltEmulator() { return *impl_->tilt_emulator; }
hw::Xl430Emulator& Px4StandIn::plateEmulator() { return *impl_->plate_emulator; }

StandInResult Px4StandIn::run(double duration_s) {
  if (!(duration_s > 0.0)) throw std::invalid_argument("sitl --dds: the duration must be > 0 s");
  Impl& s = *impl_;
  StandInResult result;
  const double period_s = 1.0 / s.params.rate_Hz;
  result.timing = hw::PeriodStatistics(period_s, s.hardware.loop.jitter_bin_width_s);
  hw::RealtimeParams realtime = s.hardware.loop.realtime;
  if (!s.params.realtime) {
    realtime.fifo = false;
    realtime.lock_memory = false;
  }
  const hw::RealtimeScope scope(realtime);
  result.realtime = scope.status();

  // one force sample per cycle, allocated before the loop runs (up to kMaxReservedForce_s of
  // flight; a longer run grows the vector in the loop)
  result.contact_force.reserve(static_cast<std::size_t>(
      std::ceil(std::min(duration_s, Impl::kMaxReservedForce_s) * s.params.rate_Hz)));

  hw::PeriodicTimer timer(period_s);
  const double start_s = hw::monotonicNow_s();
  timer.start();
  double previous_wake_s = start_s;
  std::optional<double> plant_start_s;  // monotonic time of the first arming
  double last_status_s = -1.0;
  StandInStatus published{};
  std::vector<msg::VehicleCommand_> commands;
  commands.reserve(Impl::kMaxQueuedCommands);
  double armed_since_s = 0.0;

  while (!stop_.load()) {
    const hw::WakeUp wake = timer.wait();
    if (wake.missed_deadlines > 0) result.timing.addOverrun(wake.missed_deadlines);
    if (result.cycles > 0) {
      result.timing.addPeriod(wake.wake_s - previous_wake_s, wake.wake_s - wake.deadline_s);
    }
    previous_wake_s = wake.wake_s;
    const double now_s = hw::monotonicNow_s();
    if (now_s - start_s >= duration_s) break;
    ++result.cycles;

    // what arrived since the last cycle
    double last_heartbeat_s = 0.0;
    double last_motor_s = 0.0;
    {
      const std::lock_guard<std::mutex> lock(s.inbox.mutex);
      if (s.inbox.motors) {
        s.motor_publisher.publish(*s.inbox.motors);  // PX4's normalisation -> rotor speeds
        s.motors_applied = true;
        s.inbox.motors.reset();
      }
      last_heartbeat_s = s.inbox.last_heartbeat_s;
      last_motor_s = s.inbox.last_motor_s;
      if (last_motor_s >= 0.0) result.last_motors_at_s = last_motor_s;
      result.motors_received = s.inbox.motors_received;
      result.heartbeats_received = s.inbox.heartbeats_received;
      commands.swap(s.inbox.commands);
    }
    const bool signal = s.offboardSignal(now_s, last_heartbeat_s, last_motor_s);
    const bool was_armed = s.status.armed;
    for (const auto& command : commands) s.handle(command, signal, now_s, result);
    commands.clear();

    // offboard loss: heartbeat or setpoints silent for longer than COM_OF_LOSS_T
    if (s.status.offboard && !signal) {
      s.status.offboard = false;
      if (s.status.armed) {
        s.status.armed = false;
        result.failsafe_at_s = now_s;
        result.failsafe_silence_s = now_s - std::min(last_heartbeat_s, last_motor_s);
        std::fprintf(stderr,
                     "aerobull sitl --dds: offboard lost (no heartbeat or setpoint for %.3f s > "
                     "%.1f s): disarmed, rotors stopped\n",
                     result.failsafe_silence_s, s.params.offboard_loss_timeout_s);
      }
    }
    if (s.status.armed && !was_armed) armed_since_s = now_s;
    if (!s.status.armed && was_armed) result.armed_s += now_s - armed_since_s;
    armed_.store(s.status.armed);

    // the plant: on the ground until the first arming, then in wall-clock time
    if (s.status.armed && !plant_start_s) plant_start_s = now_s;
    if (plant_start_s && result.simulation_error.empty()) {
      s.stepPlant(now_s - *plant_start_s, result);
      if (s.status.armed) s.measure(now_s, result);
    }

    const std::uint64_t now_us = static_cast<std::uint64_t>(now_s * 1e6);
    if (!withheld_.load()) {
      msg::VehicleOdometry_ odometry = dds::toDds(px4OdometryFromState(s.plant->state(), now_us));
      if (s.odometry_writer.write(odometry)) ++result.odometry_sent;
    }
    const bool changed =
        published.armed != s.status.armed || published.offboard != s.status.offboard;
    if (changed || last_status_s < 0.0 || now_s - last_status_s >= s.params.status_period_s) {
      s.publishStatus(now_us);
      published = s.status;
      last_status_s = now_s;
    }
  }
  if (s.status.armed) result.armed_s += hw::monotonicNow_s() - armed_since_s;
  result.final_status = s.status;
  result.sim_time_s = s.plant->time_s();
  result.motor_latency = s.motor_latency.summary();
  return result;
}

std::string StandInResult::summary() const {
  std::string text;
  char line[320];
  std::snprintf(line, sizeof(line),
                "sitl --dds: %llu cycles, odometry sent %llu, actuator_motors received %llu, "
                "heartbeats %llu, commands %llu (%llu rejected)\n",
                static_cast<unsigned long long>(cycles),
                static_cast<unsigned long long>(odometry_sent),
                static_cast<unsigned long long>(motors_received),
                static_cast<unsigned long long>(heartbeats_received),
                static_cast<unsigned long long>(commands_received),
                static_cast<unsigned long long>(commands_rejected));
  text += line;
  std::snprintf(line, sizeof(line),
                "sitl --dds: armed for %.2f s; while armed max position error %.2f mm from the "
                "initial position, max attitude deviation %.3f deg\n",
                armed_s, max_position_error_m * 1e3, max_attitude_error_deg);
  text += line;
  if (first_contact_at_s && armed_at_s) {
    double max_N = 0.0;
    for (const ContactForceSample& sample : contact_force)
      max_N = std::max(max_N, sample.normal_force_N);
    std::snprintf(line, sizeof(line),
                  "sitl --dds: EE first touched the wall %.3f s after arming, true O_B = (%.4f, "
                  "%.4f, %.4f) m; contact force max %.2f N\n",
                  *first_contact_at_s - *armed_at_s, first_contact_p_WB_W.x(),
                  first_contact_p_WB_W.y(), first_contact_p_WB_W.z(), max_N);
    text += line;
  }
  if (failsafe_at_s) {
    std::snprintf(line, sizeof(line),
                  "sitl --dds: offboard-loss failsafe fired after %.3f s of silence: disarmed\n",
                  failsafe_silence_s);
    text += line;
  }
  if (disarmed_by_command_at_s) text += "sitl --dds: disarmed by VehicleCommand\n";
  if (!simulation_error.empty())
    text += "sitl --dds: simulation failed: " + simulation_error + "\n";
  std::snprintf(line, sizeof(line), "sitl --dds: final state %s, %s; plant %.3f s simulated\n",
                final_status.armed ? "armed" : "disarmed",
                final_status.offboard ? "offboard" : "not offboard", sim_time_s);
  text += line;
  std::snprintf(line, sizeof(line),
                "sitl --dds: actuator_motors latency (companion -> stand-in, %zu samples): "
                "median %.0f us, p99 %.0f us, max %.0f us\n",
                motor_latency.count, motor_latency.median_s * 1e6, motor_latency.p99_s * 1e6,
                motor_latency.max_s * 1e6);
  text += line;
  std::snprintf(line, sizeof(line),
                "sitl --dds: plant thread period mean %.3f ms, min %.3f, max %.3f, std %.3f ms, "
                "%llu deadlines missed\n",
                timing.meanPeriod_s() * 1e3, timing.minPeriod_s() * 1e3, timing.maxPeriod_s() * 1e3,
                timing.stddevPeriod_s() * 1e3,
                static_cast<unsigned long long>(timing.missedDeadlines()));
  return text + line;
}

}  // namespace aerobull::scenarios::sitl
