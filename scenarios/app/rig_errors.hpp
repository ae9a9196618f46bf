// The one mapping from a SITL rig's set-up or run failure to its one-line message and exit code,
// shared by `aerobull sitl` and `aerobull companion`.
#pragma once

#include <exception>
#include <iostream>

#include "aerobull/hw/dynamixel_error.hpp"
#include "aerobull/hw/transport.hpp"
#include "aerobull/sim/mujoco_error.hpp"
#include "commands.hpp"

namespace aerobull::app {

/// Call inside a catch block: prints "<command>: <what went wrong>" for the exception being
/// handled and returns kExitCouldNotRun.
inline int reportRigFailure(const char* command) {
  try {
    throw;
  } catch (const hw::DynamixelError& e) {
    std::cerr << command << ": servo set-up failed: " << e.what() << "\n";
  } catch (const hw::TransportError& e) {
    std::cerr << command << ": serial port: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << command << ": " << sim::oneLine(e.what()) << "\n";
  }
  return kExitCouldNotRun;
}

}  // namespace aerobull::app
