#include "aerobull/sim/battery_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "aerobull/sim/plant_option_bounds.hpp"

namespace aerobull::sim {
void BatteryModel::configure(const BatteryParams& params, double kt_N_s2, double kb_over_kt_m,
                             double hover_speed_rad_s) {
  namespace b = bounds;
  b::requireWithin(params.internal_resistance_Ohm, 0.0, b::kMaxBatteryResistance_Ohm,
                   "BatteryModel: internal_resistance_Ohm");
  b::requireWithin(params.open_circuit_voltage_V, b::kMinBatteryVoltage_V, b::kMaxBatteryVoltage_V,
                   "BatteryModel: open_circuit_voltage_V");
  b::requireWithin(params.propulsion_efficiency, b::kMinPropulsionEfficiency,
                   b::kMaxPropulsionEfficiency, "BatteryModel: propulsion_efficiency");
  params_ = params;
  drag_power_coefficient_ = kb_over_kt_m * kt_N_s2;
  controller::RotorArray hover;
  hover.fill(hover_speed_rad_s);
  hover_current_A_ = current_A(hover);
  if (!std::isfinite(hover_current_A_)) {
    // the operating point needs V_oc^2 >= 4 R P: name both keys and the power they allow
    const double V = params.open_circuit_voltage_V, R = params.internal_resistance_Ohm;
    throw std::invalid_argument(
        "battery_resistance_Ohm " + std::to_string(R) + " with battery_voltage_V " +
        std::to_string(V) + ": the pack's maximum power V^2 / (4 R) = " +
        std::to_string(V * V / (4.0 * R)) + " W is below the hover's " +
        std::to_string(8.0 * drag_power_coefficient_ * std::pow(hover_speed_rad_s, 3) /
                       params.propulsion_efficiency) +
        " W electric; lower the resistance or raise the voltage");
  }
  hover_voltage_V_ = terminalVoltage_V(hover_current_A_);
}

double BatteryModel::current_A(const controller::RotorArray& speeds_rad_s) const {
  double shaft_power_W = 0.0;
  for (const double w : speeds_rad_s)
    shaft_power_W += drag_power_coefficient_ * std::abs(w * w * w);
  const double electric_power_W = shaft_power_W / params_.propulsion_efficiency;
  const double V = params_.open_circuit_voltage_V, R = params_.internal_resistance_Ohm;
  if (R == 0.0) return electric_power_W / V;
  const double discriminant = V * V - 4.0 * R * electric_power_W;
  if (discriminant < 0.0) return std::numeric_limits<double>::infinity();
  return (V - std::sqrt(discriminant)) / (2.0 * R);
}

double BatteryModel::terminalVoltage_V(double current_A) const {
  return params_.open_circuit_voltage_V - params_.internal_resistance_Ohm * current_A;
}

double BatteryModel::speedLimitScale(const controller::RotorArray& speeds_rad_s) const {
  if (!params_.enabled()) return 1.0;
  const double current = current_A(speeds_rad_s);
  // beyond the pack's maximum power the voltage collapses to half the open-circuit one
  const double voltage =
      std::isfinite(current) ? terminalVoltage_V(current) : 0.5 * params_.open_circuit_voltage_V;
  return std::min(1.0, voltage / hover_voltage_V_);
}

}  // namespace aerobull::sim
