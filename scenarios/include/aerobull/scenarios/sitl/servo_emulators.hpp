// The AX-12A and XL430 emulators a SITL plant talks to, made once for the in-process rig
// (sitl_rig.cpp) and the PX4 stand-in (px4_standin.cpp).
#pragma once

#include <memory>

#include "aerobull/hw/ax12a_emulator.hpp"
#include "aerobull/hw/hardware_params.hpp"
#include "aerobull/hw/xl430_emulator.hpp"
#include "aerobull/sim/plant.hpp"

namespace aerobull::scenarios::sitl {

struct ServoEmulators {
  std::unique_ptr<hw::Ax12aEmulator> tilt;
  std::unique_ptr<hw::Xl430Emulator> plate;
};

/// Both emulators with the hardware's servo IDs, their shafts where the plant's joints start
/// (`initial`'s tilt and plate). With `realtime` they answer at the loop's SCHED_FIFO priority,
/// as servos of their own would: whether they got it shows in the loop's reply misses, not as
/// an error.
ServoEmulators makeServoEmulators(const sim::InitialState& initial,
                                  const hw::HardwareParams& hardware, bool realtime);

}  // namespace aerobull::scenarios::sitl
