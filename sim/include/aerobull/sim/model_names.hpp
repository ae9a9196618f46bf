// Names of the model's public interface (models/MODEL_CARD.md describes the model they name).
// Scripts, plots, the renderer and the tests look these up; they are defined once, here.
#pragma once

#include <array>

#include "aerobull/controller/types.hpp"

namespace aerobull::sim::names {

inline constexpr const char* kBaseBody = "base";          ///< root body, frame at O_B
inline constexpr const char* kRootJoint = "root";         ///< the free joint of `base`
inline constexpr const char* kTiltJoint = "tilt";         ///< hinge about y_B, back rotors
inline constexpr const char* kShiftJoint = "shift";       ///< slide along x_B, the plate
inline constexpr const char* kEeJoint = "ee_compliance";  ///< EE spring-damper slide along x_B
inline constexpr const char* kTiltServo = "tilt_servo";
inline constexpr const char* kShiftServo = "shift_servo";
inline constexpr const char* kTiltBody = "tilt_frame";
inline constexpr const char* kPlateBody = "plate";
/// The plate's crash box: its sizes are the plate's (the inflow shadow uses them).
inline constexpr const char* kPlateCrashGeom = "crash_plate";
inline constexpr const char* kEeBody = "ee";
inline constexpr const char* kEeTipGeom = "ee_tip";
inline constexpr const char* kEeContactSite = "ee_contact";  ///< foremost point of the EE tip
inline constexpr const char* kWallGeom = "wall";
inline constexpr const char* kWallBody = "wall_body";  ///< static body; frame S on the surface
inline constexpr const char* kSideCamera = "side";
inline constexpr const char* kTrackingCamera = "tracking";

/// Rotor sites and actuators, index i-1 for the paper's rotor i.
inline constexpr std::array<const char*, controller::kNumRotors> kRotors = {
    "rotor1", "rotor2", "rotor3", "rotor4", "rotor5", "rotor6", "rotor7", "rotor8"};

}  // namespace aerobull::sim::names
