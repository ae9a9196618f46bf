#include "aerobull/scenarios/sitl/servo_emulators.hpp"

#include "aerobull/hw/plate_servo_map.hpp"
#include "aerobull/hw/tilt_servo_map.hpp"

namespace aerobull::scenarios::sitl {

ServoEmulators makeServoEmulators(const sim::InitialState& initial,
                                  const hw::HardwareParams& hardware, bool realtime) {
  hw::Ax12aEmulatorParams tilt;
  tilt.id = hardware.tilt_servo.id;
  tilt.initial_position_ticks = hw::tiltToAx12aGoal_ticks(initial.tilt_rad, hardware.tilt_map);
  hw::Xl430EmulatorParams plate;
  plate.id = hardware.plate_servo.id;
  plate.initial_position_ticks =
      hw::plateToXl430Goal_ticks(initial.plate_position_m, hardware.plate_map);
  ServoEmulators servos{std::make_unique<hw::Ax12aEmulator>(tilt),
                        std::make_unique<hw::Xl430Emulator>(plate)};
  if (realtime) {
    servos.tilt->setRealtimePriority(hardware.loop.realtime.fifo_priority);
    servos.plate->setRealtimePriority(hardware.loop.realtime.fifo_priority);
  }
  return servos;
}

}  // namespace aerobull::scenarios::sitl
