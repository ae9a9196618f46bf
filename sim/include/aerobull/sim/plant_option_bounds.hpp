// Physical bounds of the plant's fidelity options, in one place: the scenario loader checks a
// scenario's values against them (one line naming file, field and range), the sim/ option types
// check them again when they are applied. Plain constants without MuJoCo, so the scenario schema
// can use them without linking the simulator. Sources: models/MODEL_CARD.md, "Fidelity options".
#pragma once

#include <stdexcept>
#include <string>

namespace aerobull::sim::bounds {

/// Throws std::invalid_argument "`what` = value outside [lo, hi]" unless lo <= value <= hi
/// (NaN fails): the sim/ option types' second check of a value.
inline void requireWithin(double value, double lo, double hi, const std::string& what) {
  if (!(value >= lo && value <= hi)) {
    throw std::invalid_argument(what + " = " + std::to_string(value) + " outside [" +
                                std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
}

/// EE tip and hinge heights from the CoM plane [m]: the airframe is about 0.1 m tall between the
/// landing-gear top and the rotor plane (the frame's crash hull spans z_B in [-0.02, 0.08] m).
inline constexpr double kVerticalOffset_m = 0.10;
/// Back thrust points off the hinge axis [m]: motor posts clamped to the 20 mm hinge tube.
inline constexpr double kThrustOffset_m = 0.03;

/// AX-12A tilt drive at the hinge: compliance margin 0-4 units of 0.293 deg [rad], gear
/// backlash 0-2 deg [rad], P-law stiffness 1.5 N m over compliance slopes of 128..8 units.
inline constexpr double kMaxComplianceMargin_rad = 0.0204;
inline constexpr double kMaxBacklash_rad = 0.0349;
inline constexpr double kMinTiltStiffness_Nm_per_rad = 2.29;
/// Goal resolution [rad]: 0 (an ideal encoder) up to the AX-12A's 300 deg / 1024.
inline constexpr double kMaxTiltResolution_rad = 0.005113;
inline constexpr double kMaxTiltStiffness_Nm_per_rad = 36.6;

/// Motion capture [Hz] (OptiTrack systems of the paper's kind) and the velocity low-pass [Hz]:
/// below 5 Hz the velocity lags the 1-2 Hz vehicle modes by > 20 deg, above 60 Hz differenced
/// 0.5 mm noise at 120 Hz exceeds 0.1 m/s.
inline constexpr double kMinMocapRate_Hz = 100.0;
inline constexpr double kMaxMocapRate_Hz = 240.0;
inline constexpr double kMinVelocityCutoff_Hz = 5.0;
inline constexpr double kMaxVelocityCutoff_Hz = 60.0;

/// Rotor hover speed ratio Omega_hover / Omega_max of the plant: the paper's "approx. 0.5" read
/// as a speed ratio; 0.707 is the same words read as a thrust fraction (PX4's normalised
/// command); up to 0.75 for battery sag under the pushing load.
inline constexpr double kMinHoverSpeedRatio = 0.5;
inline constexpr double kMaxHoverSpeedRatio = 0.75;

/// Tip friction coefficients for the stick-slip model: static 0.5-2.0 (rubber on paint
/// 1.0-1.5), kinetic from 0.3 up to the static one (below 0.5 the 30 g plunger chatters).
inline constexpr double kMinStaticFriction = 0.5;
inline constexpr double kMaxStaticFriction = 2.0;
inline constexpr double kMinKineticFriction = 0.3;

/// Lower rotor of a coaxial pair at the same speed, over an isolated rotor's thrust: 0.5-1.0
/// (measurements of coaxial propellers at 0.1-0.5 diameters spacing give 0.6-0.8; 1 is off).
inline constexpr double kMinCoaxialLowerThrustRatio = 0.5;
/// The plate's width along y_B [m]: from the battery's 5 cm up to the 0.45 m between the
/// rotor pairs' centres (the model's plate is 0.12 m wide).
inline constexpr double kMinPlateWidth_m = 0.05;
inline constexpr double kMaxPlateWidth_m = 0.45;

/// Battery sag: pack plus harness resistance up to 80 mOhm (a new 4S 6.75 Ah 25C pack is
/// 12-20 mOhm, an aged one four times that), open-circuit voltage of a 4S LiPo between
/// 3.5 and 4.2 V per cell, motor-and-ESC efficiency 0.5-0.9.
inline constexpr double kMaxBatteryResistance_Ohm = 0.08;
inline constexpr double kMinBatteryVoltage_V = 14.0;
inline constexpr double kMaxBatteryVoltage_V = 16.8;
inline constexpr double kMinPropulsionEfficiency = 0.5;
inline constexpr double kMaxPropulsionEfficiency = 0.9;

}  // namespace aerobull::sim::bounds
