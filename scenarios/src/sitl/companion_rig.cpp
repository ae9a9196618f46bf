#include "aerobull/scenarios/sitl/companion_rig.hpp"

#include <atomic>
#include <cstdio>
#include <stdexcept>

#include "aerobull/hw/ax12a_driver.hpp"
#include "aerobull/hw/dds/dds_participant.hpp"
#include "aerobull/hw/serial_transport.hpp"
#include "aerobull/hw/servo_channels.hpp"
#include "aerobull/hw/xl430_driver.hpp"
#include "aerobull/scenarios/scenario_plant.hpp"
#include "aerobull/scenarios/sitl/wall_contact_detector.hpp"
#include "dds_thread_priority.hpp"

namespace aerobull::scenarios::sitl {

namespace {

/// The EE reach the push setpoints use, from the scenario's model at rest (as the runner and
/// SitlRig take it from their plant): the companion flies no plant, it only reads the model.
double eeReachOf(const Scenario& scenario) {
  return makePlant(scenario, scenario.seed).eeReach_m();
}

hw::SerialParams portAt(const hw::SerialParams& vehicle_port, const std::string& path) {
  if (path.empty()) throw std::invalid_argument("companion: a servo port path is empty");
  hw::SerialParams params = vehicle_port;
  params.device_path = path;
  return params;
}

}  // namespace

struct CompanionRig::Impl {
  /// Re-arms a guard that disarmed before the handshake asked PX4 for anything (the vehicle is
  /// on the ground, its motors off: the latch guards against restarting motors in the air);
  /// ends the run once PX4 confirmed a disarm the handshake asked for. Latches the first EE
  /// touch the odometry shows (the push setpoints hang on it, as the runner's on the plant's).
  class Observer final : public hw::CycleObserver {
   public:
    explicit Observer(Impl& impl) : impl_(impl) {}
    void onCycle(const hw::CycleRecord& record,
                 const controller::Diagnostics& /*diagnostics*/) override {
      // a stop asked for before run() began (ControlLoop::run clears its own flag at its start)
      if (impl_.stop_requested.load()) impl_.loop->requestStop();
      if (!impl_.options.reference.hover && !impl_.contact_at_s && record.state_fresh &&
          record.mode == hw::GuardMode::kActive && impl_.contact.touches(record.state)) {
        impl_.reference->onContact(record.state.p_WB_W);
        impl_.contact_at_s = record.time_s;
        impl_.contact_p_WB_W = record.state.p_WB_W;
      }
      if (record.mode == hw::GuardMode::kDisarmed &&
          impl_.actuators->phase() == hw::dds::OffboardPhase::kStreaming) {
        impl_.rearm();
        ++impl_.rearms_before_offboard;
        return;
      }
      if (impl_.options.stop_when_disarmed &&
          impl_.actuators->phase() == hw::dds::OffboardPhase::kDisarmed) {
        impl_.loop->requestStop();
      }
    }

   private:
    Impl& impl_;
  };

  Impl(const Scenario& scenario, const CompanionOptions& options_in)
      : options(options_in),
        hardware(hw::hardwareParamsFor(scenario.controller.vehicle)),
        controller(scenario.controller),
        ee_reach_m(eeReachOf(scenario)),
        contact(scenario.wall, ee_reach_m) {
    if (!(options.rate_Hz > 0.0)) throw std::invalid_argument("companion: rate must be > 0 Hz");
    hardware.loop.rate_Hz = options.rate_Hz;
    if (!options.realtime) {
      hardware.loop.realtime.fifo = false;
      hardware.loop.realtime.lock_memory = false;
    }
    tilt_port =
        std::make_unique<hw::SerialTransport>(portAt(hardware.servo_port, options.tilt_port));
    plate_port =
        std::make_unique<hw::SerialTransport>(portAt(hardware.servo_port, options.plate_port));
    tilt_driver = std::make_unique<hw::Ax12aDriver>(*tilt_port, hardware.tilt_servo);
    plate_driver = std::make_unique<hw::Xl430Driver>(*plate_port, hardware.plate_servo);
    tilt_driver->configure();
    plate_driver->configure();
    tilt_channel = std::make_unique<hw::TiltServoChannel>(*tilt_driver, hardware.tilt_map);
    plate_channel = std::make_unique<hw::PlateServoChannel>(*plate_driver, hardware.plate_map);

    reference = std::make_unique<ScenarioReference>(scenario, ee_reach_m, options.reference);
    participant = std::make_unique<hw::dds::DdsParticipant>(
        options.domain_id, "aerobull companion",
        options.realtime ? hardware.loop.realtime.fifo_priority - kDdsBelowLoopPriority : 0);
    hw::dds::DdsActuatorSinkParams sink_params;
    sink_params.motor_map = hardware.motors;
    actuators = std::make_unique<hw::dds::DdsActuatorSink>(*participant, sink_params);
    odometry = std::make_unique<hw::dds::DdsStateSource>(*participant);

    loop = std::make_unique<hw::ControlLoop>(controller, *odometry, *reference, hardware.loop);
    loop->addFeedback(*tilt_channel);
    loop->addFeedback(*plate_channel);
    loop->addSink(*actuators);
    loop->addSink(*tilt_channel);
    loop->addSink(*plate_channel);
    observer = std::make_unique<Observer>(*this);
    loop->setObserver(observer.get());
    loop->setLog([this](const std::string& line) {
      const hw::CycleRecord& cycle = loop->lastCycle();
      std::fprintf(stderr, "aerobull companion: [cycle %llu, t = %.3f s] %s\n",
                   static_cast<unsigned long long>(cycle.cycle), cycle.time_s, line.c_str());
    });
  }

  /// Both latches together: the loop's guard and the handshake's disarm.
  void rearm() {
    loop->rearm();
    actuators->rearm();
  }

  CompanionOptions options;
  /// requestStop() was called (from a signal handler, any thread): it holds for the next run()
  /// as well, where the loop's own flag would have been cleared.
  std::atomic<bool> stop_requested{false};
  std::uint64_t rearms_before_offboard = 0;
  hw::HardwareParams hardware;
  controller::Controller controller;
  double ee_reach_m;
  WallContactDetector contact;
  std::optional<double> contact_at_s;  // loop time of the first touch [s]
  Eigen::Vector3d contact_p_WB_W = Eigen::Vector3d::Zero();
  std::unique_ptr<hw::SerialTransport> tilt_port;
  std::unique_ptr<hw::SerialTransport> plate_port;
  std::unique_ptr<hw::Ax12aDriver> tilt_driver;
  std::unique_ptr<hw::Xl430Driver> plate_driver;
  std::unique_ptr<hw::TiltServoChannel> tilt_channel;
  std::unique_ptr<hw::PlateServoChannel> plate_channel;
  std::unique_ptr<ScenarioReference> reference;
  std::unique_ptr<hw::dds::DdsParticipant> participant;
  std::unique_ptr<hw::dds::DdsActuatorSink> actuators;
  std::unique_ptr<hw::dds::DdsStateSource> odometry;
  std::unique_ptr<hw::ControlLoop> loop;
  std::unique_ptr<Observer> observer;
};

CompanionRig::CompanionRig(const Scenario& scenario, const CompanionOptions& options)
    : impl_(std::make_unique<Impl>(scenario, options)) {}

CompanionRig::~CompanionRig() {
  // DDS readers deliver from their own threads: gone before what they write into
  impl_->odometry.reset();
  impl_->actuators.reset();
}

CompanionResult CompanionRig::run(double duration_s) {
  if (!(duration_s > 0.0)) throw std::invalid_argument("companion: the duration must be > 0 s");
  CompanionResult result;
  result.loop = impl_->loop->run(duration_s);
  result.phase = impl_->actuators->phase();
  result.odometry_received = impl_->odometry->receivedSamples();
  result.odometry_late = impl_->odometry->droppedLate();
  result.odometry_out_of_order = impl_->odometry->droppedOutOfOrder();
  result.motors_sent = impl_->actuators->sentMotors();
  result.heartbeats_sent = impl_->actuators->sentHeartbeats();
  result.commands_sent = impl_->actuators->sentCommands();
  result.odometry_latency = impl_->odometry->receiveLatency();
  result.rearms_before_offboard = impl_->rearms_before_offboard;
  result.contact_at_s = impl_->contact_at_s;
  result.contact_p_WB_W = impl_->contact_p_WB_W;
  return result;
}

void CompanionRig::requestStop() {
  impl_->stop_requested.store(true);
  impl_->loop->requestStop();
}

void CompanionRig::rearm() { impl_->rearm(); }

hw::ControlLoop& CompanionRig::loop() { return *impl_->loop; }
hw::dds::DdsActuatorSink& CompanionRig::actuatorSink() { return *impl_->actuators; }

std::string CompanionResult::summary() const {
  char line[512];
  std::snprintf(line, sizeof(line),
                "companion: vehicle_odometry latency (stand-in -> companion, %zu samples): median "
                "%.0f us, p99 %.0f us, max %.0f us\n",
                odometry_latency.count, odometry_latency.median_s * 1e6,
                odometry_latency.p99_s * 1e6, odometry_latency.max_s * 1e6);
  std::string text = loop.summary() + line;
  if (contact_at_s) {
    std::snprintf(line, sizeof(line),
                  "companion: contact latched at t = %.3f s, O_B = (%.4f, %.4f, %.4f) m\n",
                  *contact_at_s, contact_p_WB_W.x(), contact_p_WB_W.y(), contact_p_WB_W.z());
    text += line;
  }
  std::snprintf(
      line, sizeof(line),
      "companion: final_mode=%s phase=%s held_cycles=%llu disarmed_cycles=%llu "
      "missing_states=%llu odometry_received=%llu odometry_late=%llu odometry_out_of_order=%llu "
      "motors_sent=%llu heartbeats_sent=%llu commands_sent=%llu sink_errors=%llu "
      "rearms_before_offboard=%llu\n",
      hw::toString(loop.final_mode), hw::dds::toString(phase),
      static_cast<unsigned long long>(loop.counters.held_cycles),
      static_cast<unsigned long long>(loop.counters.disarmed_cycles),
      static_cast<unsigned long long>(loop.counters.missing_states),
      static_cast<unsigned long long>(odometry_received),
      static_cast<unsigned long long>(odometry_late),
      static_cast<unsigned long long>(odometry_out_of_order),
      static_cast<unsigned long long>(motors_sent),
      static_cast<unsigned long long>(heartbeats_sent),
      static_cast<unsigned long long>(commands_sent),
      static_cast<unsigned long long>(loop.counters.sink_errors),
      static_cast<unsigned long long>(rearms_before_offboard));
  return text + line;
}

}  // namespace aerobull::scenarios::sitl
