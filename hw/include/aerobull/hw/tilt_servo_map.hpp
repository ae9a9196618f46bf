// Back-rotor tilt angle alpha <-> AX-12A position, through the gear pair between the servo and
// the carbon tube carrying rotors 3, 4, 5, 8 (paper, "Propulsion System").
#pragma once

#include "aerobull/controller/angles.hpp"

namespace aerobull::hw {

struct TiltServoMapParams {
  /// Servo shaft angle per tube (tilt) angle [-]. Assumed 1.0: the paper names "a pair of
  /// gears" without a ratio; 1:1 maps the +-90 deg tilt range onto +-90 deg of the AX-12A's
  /// 300 deg travel with margin (ticks 205..819). Any ratio up to 300/180 = 1.67 fits.
  double gear_ratio = 1.0;
  /// AX-12A position with the back rotors vertical, alpha = 0 [ticks]. 512: the middle of the
  /// 0..1023 travel (150 deg), assumed to be where the tube is mounted.
  int zero_tilt_ticks = 512;
  /// +1 when increasing ticks tilt alpha positive (about +y_B), -1 when the gears reverse it.
  int direction = 1;
  /// Allowed tilt range [rad]: the paper's alpha in [-90, 90] deg.
  double tilt_min_rad = -0.5 * controller::kPi;
  double tilt_max_rad = 0.5 * controller::kPi;
};

/// Throws std::invalid_argument (naming the field and the allowed range) when the parameters
/// are inconsistent: gear_ratio <= 0, direction not +-1, or the tilt range not inside the
/// AX-12A's 0..1023.
void validate(const TiltServoMapParams& params);

/// Goal position for a tilt angle, rounded to the nearest tick. Throws std::out_of_range with
/// the value and the allowed range in degrees when tilt_rad is outside [tilt_min, tilt_max],
/// std::invalid_argument when it is not finite.
int tiltToAx12aGoal_ticks(double tilt_rad, const TiltServoMapParams& params);

/// Tilt angle of a present position [rad]. Throws std::out_of_range for a position outside
/// 0..1023 (not an AX-12A reading). Not limited to [tilt_min, tilt_max]: a measurement is
/// reported as it is.
double ax12aPositionToTilt_rad(int position_ticks, const TiltServoMapParams& params);

/// One tick of the servo expressed as tilt [rad]: the resolution of the map.
double tiltPerTick_rad(const TiltServoMapParams& params);

}  // namespace aerobull::hw
