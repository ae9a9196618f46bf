#include "aerobull/scenarios/sitl/sitl_rig.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "aerobull/scenarios/scenario_plant.hpp"
#include "aerobull/scenarios/sitl/servo_emulators.hpp"

namespace aerobull::scenarios::sitl {

/// Runs the vehicle side after each loop cycle, then the rig's checks and the caller's hook.
class SitlRig::Observer final : public hw::CycleObserver {
 public:
  explicit Observer(SitlRig& rig) : rig_(rig) {}
  void onCycle(const hw::CycleRecord& record, const controller::Diagnostics& diagnostics) override {
    rig_.stepper_->onCycle(record, diagnostics);
    rig_.watchDevices();
    if (rig_.options_.on_cycle) rig_.options_.on_cycle(record, rig_);
  }

 private:
  SitlRig& rig_;
};

namespace {

sim::PlantConfig sitlPlantConfig(const Scenario& scenario, const SitlOptions& options) {
  if (!(options.rate_Hz > 0.0)) {
    throw std::invalid_argument("sitl: the loop rate must be > 0 Hz");
  }
  sim::PlantConfig config = plantConfigFor(scenario, scenario.seed);
  config.control_rate_Hz = options.rate_Hz;
  // the emulators are the servo dynamics (see sitl_rig.hpp): the plant's goal jumps to the
  // shaft position it is given
  config.tilt_servo.rate_limit_enabled = false;
  config.plate_servo.rate_limit_enabled = false;
  return config;
}

hw::SerialParams portFor(const hw::SerialParams& vehicle_port, const hw::ServoEmulator& emulator) {
  hw::SerialParams params = vehicle_port;
  params.device_path = emulator.devicePath();
  return params;
}

}  // namespace

SitlRig::SitlRig(const Scenario& scenario, const SitlOptions& options)
    : scenario_(scenario),
      options_(options),
      hardware_(hw::hardwareParamsFor(scenario.controller.vehicle)),
      plant_(std::make_unique<sim::Plant>(makePlant(scenario, sitlPlantConfig(scenario, options)))),
      controller_(scenario.controller) {
  hardware_.loop.rate_Hz = options.rate_Hz;
  if (!options.realtime) {
    hardware_.loop.realtime.fifo = false;
    hardware_.loop.realtime.lock_memory = false;
  }

  // the vehicle at its initial pose, servos where the plant's joints start
  const sim::InitialState initial = initialStateOf(scenario);
  plant_->reset(initial, scenario.seed);

  ServoEmulators servos = makeServoEmulators(initial, hardware_, options.realtime);
  tilt_emulator_ = std::move(servos.tilt);
  plate_emulator_ = std::move(servos.plate);

  // the servo path of the vehicle, unchanged: serial port, driver, channel
  tilt_port_ =
      std::make_unique<hw::SerialTransport>(portFor(hardware_.servo_port, *tilt_emulator_));
  plate_port_ =
      std::make_unique<hw::SerialTransport>(portFor(hardware_.servo_port, *plate_emulator_));
  tilt_driver_ = std::make_unique<hw::Ax12aDriver>(*tilt_port_, hardware_.tilt_servo);
  plate_driver_ = std::make_unique<hw::Xl430Driver>(*plate_port_, hardware_.plate_servo);
  tilt_driver_->configure();
  plate_driver_->configure();
  tilt_channel_ = std::make_unique<hw::TiltServoChannel>(*tilt_driver_, hardware_.tilt_map);
  plate_channel_ = std::make_unique<hw::PlateServoChannel>(*plate_driver_, hardware_.plate_map);

  // the motor path: ActuatorMotors to "PX4", which spins the plant's rotors
  motor_publisher_ = std::make_unique<PlantMotorPublisher>(hardware_.motors);
  motor_sink_ = std::make_unique<hw::Px4MotorSink>(*motor_publisher_, hardware_.motors);

  pose_ = std::make_unique<PlantPoseSource>(*plant_);
  reference_ =
      std::make_unique<ScenarioReference>(scenario, plant_->eeReach_m(), options.reference);
  shafts_ = std::make_unique<EmulatedServoShafts>(*tilt_emulator_, hardware_.tilt_map,
                                                  *plate_emulator_, hardware_.plate_map);
  stepper_ =
      std::make_unique<PlantStepper>(*plant_, *motor_publisher_, *shafts_, *reference_, scenario,
                                     options.stepper, [this] { loop_->requestStop(); });

  loop_ = std::make_unique<hw::ControlLoop>(controller_, *pose_, *reference_, hardware_.loop);
  loop_->addFeedback(*tilt_channel_);
  loop_->addFeedback(*plate_channel_);
  loop_->addSink(*motor_sink_);
  loop_->addSink(*tilt_channel_);
  loop_->addSink(*plate_channel_);
  observer_ = std::make_unique<Observer>(*this);
  loop_->setObserver(observer_.get());
  loop_->setLog([this](const std::string& line) { log(line); });
  tilt_health_changes_ = tilt_driver_->health().changes;
  plate_health_changes_ = plate_driver_->health().changes;
}

SitlRig::~SitlRig() = default;

void SitlRig::log(const std::string& text) {
  const hw::CycleRecord& cycle = loop_->lastCycle();
  SitlEvent event{cycle.cycle, cycle.time_s, text};
  if (options_.log) {
    options_.log(event);
  } else {
    std::fprintf(stderr, "aerobull sitl: [cycle %llu, t = %.3f s] %s\n",
                 static_cast<unsigned long long>(event.cycle), event.time_s, text.c_str());
  }
  if (result_.events.size() < hardware_.loop.max_report_events) {
    result_.events.push_back(std::move(event));
  }
}

void SitlRig::watchDevices() {
  const auto check = [this](const hw::DeviceHealth& health, std::uint64_t& seen) {
    if (health.changes == seen) return;
    seen = health.changes;
    if (health.level != hw::HealthLevel::kFault) return;
    const hw::CycleRecord& cycle = loop_->lastCycle();
    if (result_.device_faults.size() < hardware_.loop.max_report_events) {
      result_.device_faults.push_back(SitlEvent{cycle.cycle, cycle.time_s, health.message});
    }
  };
  check(tilt_driver_->health(), tilt_health_changes_);
  check(plate_driver_->health(), plate_health_changes_);
}

SitlResult SitlRig::run(double duration_s) {
  if (!(duration_s > 0.0)) throw std::invalid_argument("sitl: the duration must be > 0 s");
  // one force sample per cycle, allocated before the loop runs (up to kMaxReservedForce_s of
  // flight; a longer run grows the vector in the loop)
  constexpr double kMaxReservedForce_s = 600.0;  // 10 min, 2.4 MB at 250 Hz
  stepper_->reserveForceSamples(static_cast<std::size_t>(
      std::ceil(std::min(duration_s, kMaxReservedForce_s) * hardware_.loop.rate_Hz)));
  result_.loop = loop_->run(duration_s);
  stepper_->report(result_);
  for (const hw::DeviceHealth* health : {&tilt_driver_->health(), &plate_driver_->health()}) {
    if (health->level == hw::HealthLevel::kFault) {
      result_.devices_faulty_at_end.push_back(health->message);
    }
  }
  return result_;
}

}  // namespace aerobull::scenarios::sitl
