// Battery sag: the pack's terminal voltage falls with the current the rotors draw, and a
// speed-governed ESC can spin its motor at most in proportion to that voltage (the motor's
// K_v law). So the rotors' top speed falls as the push loads them (models/MODEL_CARD.md,
// "Fidelity options"). The plant's nominal Omega_max (from the hover speed ratio) is the top
// speed at the hover current; this model scales it by V(I) / V(I_hover).
#pragma once

#include "aerobull/controller/types.hpp"

namespace aerobull::sim {

struct BatteryParams {
  /// Pack plus harness resistance [Ohm]; 0 is off (a stiff supply).
  double internal_resistance_Ohm = 0.0;
  /// Open-circuit voltage [V]: 4S LiPo at mid-charge, 3.8 V per cell (paper: Tattu 4S1P).
  double open_circuit_voltage_V = 15.2;
  /// Shaft power over electrical power, motor and ESC together. Assumed 0.7: outrunners of this
  /// size reach 0.75-0.85 at their best point, the ESC about 0.95.
  double propulsion_efficiency = 0.7;

  bool enabled() const { return internal_resistance_Ohm > 0.0; }
};

/// Pack current and the speed-limit scale from the rotors' speeds. Stateless beyond its
/// configuration (no charge depletion over a run of minutes: 6.75 Ah at about 50 A).
class BatteryModel {
 public:
  /// kt_N_s2 and kb_over_kt_m give the shaft power k_b/k_t k_t Omega^3 of each rotor;
  /// hover_speed_rad_s the speed at which the nominal top speed holds. Throws
  /// std::invalid_argument for parameters outside their bounds (plant_option_bounds.hpp) or a
  /// hover current the pack cannot deliver.
  void configure(const BatteryParams& params, double kt_N_s2, double kb_over_kt_m,
                 double hover_speed_rad_s);
  /// Current [A] drawn at these speeds (the root of R I^2 - V_oc I + P / eta = 0 that is the
  /// pack's operating point); +inf beyond the pack's maximum power V_oc^2 / (4 R).
  double current_A(const controller::RotorArray& speeds_rad_s) const;
  /// Terminal voltage at that current [V].
  double terminalVoltage_V(double current_A) const;
  /// Top speed over its nominal value at these speeds: V(I) / V(I_hover), at most 1 (a lighter
  /// load than hover does not raise the ESC's ceiling, and the MJCF's thrust range ends at the
  /// nominal top speed); 1 when off.
  double speedLimitScale(const controller::RotorArray& speeds_rad_s) const;
  double hoverCurrent_A() const { return hover_current_A_; }
  const BatteryParams& params() const { return params_; }

 private:
  BatteryParams params_;
  double drag_power_coefficient_ = 0.0;  ///< k_b [N m s^2]: shaft power = k_b Omega^3 [W]
  double hover_current_A_ = 0.0;
  double hover_voltage_V_ = 0.0;
};

}  // namespace aerobull::sim
