#include "aerobull/scenarios/scenario_loader.hpp"
#include "aerobull/controller/angles.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <set>
#include <sstream>

#include "aerobull/sim/plant_option_bounds.hpp"
#include "yaml_diagnostics.hpp"

namespace aerobull::scenarios {
namespace {

namespace fs = std::filesystem;
using controller::kDegToRad;

// physical ranges of the fields; the reasons are in the README's scenario reference
constexpr double kMaxDuration_s = 3600.0;
constexpr double kDeltaPMin_m = -1.0, kDeltaPMax_m = 3.0;
constexpr double kPitchMax_deg = 80.0;  // Euler pitch must stay clear of the +-90 singularity
constexpr double kInclinationMax_deg = 45.0;
constexpr double kWallDistanceMin_m = 0.5, kWallDistanceMax_m = 20.0;
constexpr double kHorizontalMax_m = 20.0, kHeightMin_m = 0.2, kHeightMax_m = 10.0;
constexpr double kGainMax = 1000.0;
constexpr double kLatencyMax_s = 0.1;
constexpr double kFrictionMax = 3.0;
// the integral gain's key before it carried its unit (N m/rad); a file using it gets an error
// naming the new key, not a silent default
constexpr const char* kRenamedKI = "KI_Nm_s";
constexpr double kEeStiffnessMin_N_m = 100.0, kEeStiffnessMax_N_m = 1e6;
// 0 is an undamped plunger; 1e4 N s/m is ~50 x critical for the 30 g plunger on 3000 N/m
constexpr double kEeDampingMax_N_s_m = 1e4;
// the shipped plant options, in the models folder beside the MJCF (models/MODEL_CARD.md)
constexpr const char* kShippedPlantFile = "plant.yaml";
// sizes of the lists (README, "Input limits"; the file's size and nesting are
// yaml_diagnostics.hpp's): the shipped cases have at most 7 phases and 5 paper points
constexpr std::size_t kMaxPhases = 1000;
constexpr std::size_t kMaxPaperPoints = 1000;

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Reads typed fields out of the YAML tree and collects one message per problem.
class Reader : public YamlDiagnostics {
 public:
  using YamlDiagnostics::YamlDiagnostics;

  bool isMap(const YAML::Node& n, const std::string& field) {
    if (n.IsMap()) return true;
    error(n, field, "expected a mapping of keys", "");
    return false;
  }

  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  std::optional<double> number(const YAML::Node& map, const std::string& path,
                               const std::string& key, double lo, double hi, bool required,
                               bool open_lo = false) {
    const YAML::Node n = map[key];
    if (!n.IsDefined()) {
      if (required) error(map, join(path, key), "missing", "a number in " + range(lo, hi, open_lo));
      return std::nullopt;
    }
    return numberAt(n, join(path, key), lo, hi, open_lo);
  }

  /// The number a scalar node holds, checked to be finite and within [lo, hi].
  std::optional<double> numberAt(const YAML::Node& n, const std::string& field, double lo,
                                 double hi, bool open_lo = false) {
    const std::string allowed = range(lo, hi, open_lo);
    double v = 0.0;
    if (!decodeNumber(n, v)) {
      error(n, field, "not a number", "a number in " + allowed);
      return std::nullopt;
    }
    if (!std::isfinite(v)) {
      error(n, field, "must be finite, got " + n.Scalar(), allowed);
      return std::nullopt;
    }
    if (v < lo || v > hi || (open_lo && v == lo)) {
      error(n, field, fmt(v) + " is out of range", allowed);
      return std::nullopt;
    }
    return v;
  }

  static std::string range(double lo, double hi, bool open_lo) {
    return (open_lo ? "(" : "[") + fmt(lo) + ", " + fmt(hi) + "]";
  }

  std::optional<bool> boolean(const YAML::Node& map, const std::string& path,
                              const std::string& key) {
    const YAML::Node n = map[key];
    if (!n.IsDefined()) return std::nullopt;
    bool v = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
      error(n, join(path, key), "not a boolean", "true or false");
      return std::nullopt;
    }
    return v;
  }

  std::optional<std::string> text(const YAML::Node& map, const std::string& path,
                                  const std::string& key, bool required) {
    const YAML::Node n = map[key];
    if (!n.IsDefined()) {
      if (required) error(map, join(path, key), "missing", "a string");
      return std::nullopt;
    }
    if (!n.IsScalar() || n.Scalar().empty()) {
      error(n, join(path, key), "must be a non-empty string", "");
      return std::nullopt;
    }
    return n.Scalar();
  }

  /// A list of three numbers, component i within [lo[i], hi[i]].
  std::optional<Eigen::Vector3d> vector3(const YAML::Node& map, const std::string& path,
                                         const std::string& key, const Eigen::Vector3d& lo,
                                         const Eigen::Vector3d& hi, bool required) {
    const YAML::Node n = map[key];
    const std::string field = join(path, key);
    if (!n.IsDefined()) {
      if (required) error(map, field, "missing", "a list of 3 numbers");
      return std::nullopt;
    }
    if (!isVector3(n, field)) return std::nullopt;
    Eigen::Vector3d v;
    bool ok = true;
    for (std::size_t i = 0; i < 3; ++i) {
      const auto c = numberAt(n[i], field + "[" + std::to_string(i) + "]", lo[static_cast<int>(i)],
                              hi[static_cast<int>(i)]);
      ok = ok && c.has_value();
      if (c) v[static_cast<int>(i)] = *c;
    }
    return ok ? std::optional<Eigen::Vector3d>(v) : std::nullopt;
  }
};

void readGains(Reader& r, const YAML::Node& n, controller::ControllerParams& params) {
  if (!r.isMap(n, "controller")) return;
  r.checkKeys(n, "controller",
              {"K_N_m", "D_N_s_m", "KR_Nm", "Kw_Nm_s", "KI_Nm_per_rad", kRenamedKI, "c2_1_s",
               "integral_torque_limit_Nm", "plate_limit_m"});
  controller::ControlGains& g = params.gains;
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero(), top = Eigen::Vector3d::Constant(kGainMax);
  const Eigen::Vector3d tiny = Eigen::Vector3d::Constant(1e-6);
  if (auto v = r.vector3(n, "controller", "K_N_m", tiny, top, false)) g.K_N_m = *v;
  if (auto v = r.vector3(n, "controller", "D_N_s_m", tiny, top, false)) g.D_N_s_m = *v;
  if (auto v = r.vector3(n, "controller", "KR_Nm", tiny, top, false)) g.KR_Nm = *v;
  if (auto v = r.vector3(n, "controller", "Kw_Nm_s", tiny, top, false)) g.Kw_Nm_s = *v;
  if (auto v = r.vector3(n, "controller", "KI_Nm_per_rad", zero, top, false)) g.KI_Nm_per_rad = *v;
  if (n[kRenamedKI].IsDefined()) {
    r.error(n[kRenamedKI], std::string("controller.") + kRenamedKI,
            "renamed to KI_Nm_per_rad (the integral gain is N m per rad of e_I)", "");
  }
  if (auto v = r.number(n, "controller", "c2_1_s", 0.0, kGainMax, false)) g.c2_1_s = *v;
  if (auto v = r.number(n, "controller", "integral_torque_limit_Nm", 0.0, 10.0, false)) {
    g.integral_torque_limit_Nm = *v;
  }
  const double travel = params.vehicle.geometry.plateTravelMax_m();
  if (auto v = r.number(n, "controller", "plate_limit_m", 0.0, travel, false, true)) {
    params.vehicle.plate_limit_m = *v;
  }
}

// Where a scenario's plant options start from: the shipped file or the ideal plant.
enum class PlantBase { kShipped, kIdeal };

// Reads a `plant:` map into p; returns the base it asks for (`base: shipped | ideal`, only in a
// scenario: the shipped file itself has no base).
PlantBase readPlant(Reader& r, const YAML::Node& n, PlantOverrides& p, bool base_allowed) {
  if (!r.isMap(n, "plant")) return PlantBase::kShipped;
  PlantBase base = PlantBase::kShipped;
  if (base_allowed && n["base"].IsDefined()) {
    const std::string value = r.text(n, "plant", "base", false).value_or("shipped");
    if (value == "ideal") {
      base = PlantBase::kIdeal;
    } else if (value != "shipped") {
      r.error(n["base"], "plant.base", "unknown base '" + value + "'",
              "shipped (models/plant.yaml) or ideal (every option off)");
    }
  }
  std::vector<std::string> keys = {"motor_lag",
                                   "servo_rate_limits",
                                   "estimator_noise",
                                   "estimator_latency_s",
                                   "ee_friction",
                                   "ee_stiffness_N_m",
                                   "ee_damping_N_s_m",
                                   "ee_tip_height_m",
                                   "hinge_height_m",
                                   "back_thrust_offset_m",
                                   "tilt_drive",
                                   "tilt_backlash_deg",
                                   "tilt_compliance_margin_deg",
                                   "tilt_stiffness_Nm_per_rad",
                                   "tilt_resolution_deg",
                                   "mocap_velocity",
                                   "mocap_rate_Hz",
                                   "velocity_cutoff_Hz",
                                   "rotor_hover_speed_ratio",
                                   "stick_slip",
                                   "ee_static_friction",
                                   "ee_kinetic_friction",
                                   "coaxial_lower_thrust_ratio",
                                   "plate_inflow_loss",
                                   "plate_width_m",
                                   "battery_resistance_Ohm",
                                   "battery_voltage_V",
                                   "base"};
  if (!base_allowed) keys.pop_back();  // "base", the last key
  r.checkKeys(n, "plant", keys);
  p.motor_lag = r.boolean(n, "plant", "motor_lag");
  p.servo_rate_limits = r.boolean(n, "plant", "servo_rate_limits");
  p.estimator_noise = r.boolean(n, "plant", "estimator_noise");
  p.estimator_latency_s = r.number(n, "plant", "estimator_latency_s", 0.0, kLatencyMax_s, false);
  // the model options: applied to the MJCF by sim::applyModelOptions (sim/model_options.hpp)
  p.model.ee_friction = r.number(n, "plant", "ee_friction", 0.0, kFrictionMax, false);
  p.model.ee_stiffness_N_m =
      r.number(n, "plant", "ee_stiffness_N_m", kEeStiffnessMin_N_m, kEeStiffnessMax_N_m, false);
  p.model.ee_damping_N_s_m =
      r.number(n, "plant", "ee_damping_N_s_m", 0.0, kEeDampingMax_N_s_m, false);
  namespace bounds = sim::bounds;
  const double height = bounds::kVerticalOffset_m, offset = bounds::kThrustOffset_m;
  p.ee_tip_height_m = r.number(n, "plant", "ee_tip_height_m", -height, height, false);
  p.hinge_height_m = r.number(n, "plant", "hinge_height_m", -height, height, false);
  p.back_thrust_offset_m = r.number(n, "plant", "back_thrust_offset_m", -offset, offset, false);
  p.tilt_drive = r.boolean(n, "plant", "tilt_drive");
  using controller::kRadToDeg;
  p.tilt_backlash_deg =
      r.number(n, "plant", "tilt_backlash_deg", 0.0, bounds::kMaxBacklash_rad * kRadToDeg, false);
  p.tilt_compliance_margin_deg = r.number(n, "plant", "tilt_compliance_margin_deg", 0.0,
                                          bounds::kMaxComplianceMargin_rad * kRadToDeg, false);
  p.tilt_stiffness_Nm_per_rad =
      r.number(n, "plant", "tilt_stiffness_Nm_per_rad", bounds::kMinTiltStiffness_Nm_per_rad,
               bounds::kMaxTiltStiffness_Nm_per_rad, false);
  p.tilt_resolution_deg = r.number(n, "plant", "tilt_resolution_deg", 0.0,
                                   bounds::kMaxTiltResolution_rad * kRadToDeg, false);
  p.mocap_velocity = r.boolean(n, "plant", "mocap_velocity");
  p.mocap_rate_Hz = r.number(n, "plant", "mocap_rate_Hz", bounds::kMinMocapRate_Hz,
                             bounds::kMaxMocapRate_Hz, false);
  p.velocity_cutoff_Hz = r.number(n, "plant", "velocity_cutoff_Hz", bounds::kMinVelocityCutoff_Hz,
                                  bounds::kMaxVelocityCutoff_Hz, false);
  p.stick_slip = r.boolean(n, "plant", "stick_slip");
  p.ee_static_friction = r.number(n, "plant", "ee_static_friction", bounds::kMinStaticFriction,
                                  bounds::kMaxStaticFriction, false);
  p.ee_kinetic_friction = r.number(n, "plant", "ee_kinetic_friction", bounds::kMinKineticFriction,
                                   bounds::kMaxStaticFriction, false);
  if (p.ee_static_friction && p.ee_kinetic_friction &&
      *p.ee_kinetic_friction > *p.ee_static_friction) {
    r.error(n["ee_kinetic_friction"], "plant.ee_kinetic_friction",
            fmt(*p.ee_kinetic_friction) + " is above ee_static_friction",
            "at most ee_static_friction = " + fmt(*p.ee_static_friction));
  }
  p.rotor_hover_speed_ratio =
      r.number(n, "plant", "rotor_hover_speed_ratio", bounds::kMinHoverSpeedRatio,
               bounds::kMaxHoverSpeedRatio, false);
  p.coaxial_lower_thrust_ratio = r.number(n, "plant", "coaxial_lower_thrust_ratio",
                                          bounds::kMinCoaxialLowerThrustRatio, 1.0, false);
  p.plate_inflow_loss = r.number(n, "plant", "plate_inflow_loss", 0.0, 1.0, false);
  p.plate_width_m = r.number(n, "plant", "plate_width_m", bounds::kMinPlateWidth_m,
                             bounds::kMaxPlateWidth_m, false);
  p.battery_resistance_Ohm =
      r.number(n, "plant", "battery_resistance_Ohm", 0.0, bounds::kMaxBatteryResistance_Ohm, false);
  p.battery_voltage_V = r.number(n, "plant", "battery_voltage_V", bounds::kMinBatteryVoltage_V,
                                 bounds::kMaxBatteryVoltage_V, false);
  return base;
}

template <typename T>
void overrideWith(std::optional<T>& base, const std::optional<T>& own) {
  if (own) base = own;
}

// The scenario's own plant keys over the shipped ones, key by key.
PlantOverrides merged(PlantOverrides base, const PlantOverrides& own) {
  overrideWith(base.motor_lag, own.motor_lag);
  overrideWith(base.servo_rate_limits, own.servo_rate_limits);
  overrideWith(base.estimator_noise, own.estimator_noise);
  overrideWith(base.estimator_latency_s, own.estimator_latency_s);
  overrideWith(base.model.ee_friction, own.model.ee_friction);
  overrideWith(base.model.ee_stiffness_N_m, own.model.ee_stiffness_N_m);
  overrideWith(base.model.ee_damping_N_s_m, own.model.ee_damping_N_s_m);
  overrideWith(base.ee_tip_height_m, own.ee_tip_height_m);
  overrideWith(base.hinge_height_m, own.hinge_height_m);
  overrideWith(base.back_thrust_offset_m, own.back_thrust_offset_m);
  overrideWith(base.tilt_drive, own.tilt_drive);
  overrideWith(base.tilt_backlash_deg, own.tilt_backlash_deg);
  overrideWith(base.tilt_compliance_margin_deg, own.tilt_compliance_margin_deg);
  overrideWith(base.tilt_stiffness_Nm_per_rad, own.tilt_stiffness_Nm_per_rad);
  overrideWith(base.tilt_resolution_deg, own.tilt_resolution_deg);
  overrideWith(base.mocap_velocity, own.mocap_velocity);
  overrideWith(base.mocap_rate_Hz, own.mocap_rate_Hz);
  overrideWith(base.velocity_cutoff_Hz, own.velocity_cutoff_Hz);
  overrideWith(base.rotor_hover_speed_ratio, own.rotor_hover_speed_ratio);
  overrideWith(base.stick_slip, own.stick_slip);
  overrideWith(base.ee_static_friction, own.ee_static_friction);
  overrideWith(base.ee_kinetic_friction, own.ee_kinetic_friction);
  overrideWith(base.coaxial_lower_thrust_ratio, own.coaxial_lower_thrust_ratio);
  overrideWith(base.plate_inflow_loss, own.plate_inflow_loss);
  overrideWith(base.plate_width_m, own.plate_width_m);
  overrideWith(base.battery_resistance_Ohm, own.battery_resistance_Ohm);
  overrideWith(base.battery_voltage_V, own.battery_voltage_V);
  return base;
}

// models_dir/plant.yaml, the shipped (calibrated) plant options; a models folder without one
// gives the ideal plant. Its problems are reported under its own path.
PlantOverrides readShippedPlant(const std::string& models_dir, std::string& path_out,
                                std::vector<std::string>& errors) {
  PlantOverrides p;
  path_out.clear();
  if (models_dir.empty()) return p;
  const fs::path path = fs::path(models_dir) / kShippedPlantFile;
  if (!fs::exists(path)) return p;
  Reader r(path.string(), errors);
  YAML::Node root = parseYamlDocument(readYamlFile(path.string(), "plant"), path.string());
  if (!root.IsMap()) {
    errors.push_back(path.string() + ":1: (file): expected a mapping with the key plant");
    return p;
  }
  r.checkKeys(root, "", {"plant"});
  if (root["plant"].IsDefined()) readPlant(r, root["plant"], p, false);
  path_out = path.string();
  return p;
}

Eigen::Vector3d positionLow() { return {-kHorizontalMax_m, -kHorizontalMax_m, kHeightMin_m}; }
Eigen::Vector3d positionHigh() { return {kHorizontalMax_m, kHorizontalMax_m, kHeightMax_m}; }

void readPhases(Reader& r, const YAML::Node& n, Scenario& s) {
  if (!n.IsDefined()) {
    r.error(n, "phases", "missing", "a list of at least one phase");
    return;
  }
  if (!n.IsSequence() || n.size() == 0) {
    r.error(n, "phases", "must be a non-empty list", "a list of at least one phase");
    return;
  }
  if (n.size() > kMaxPhases) {
    r.error(n, "phases", std::to_string(n.size()) + " phases",
            "1 .. " + std::to_string(kMaxPhases) + " phases");
    return;
  }
  const double plate_limit = s.controller.vehicle.plate_limit_m;
  double plate = s.initial.plate_m, pitch = 0.0, yaw = s.initial.yaw_rad;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node p = n[i];
    const std::string path = "phases[" + std::to_string(i) + "]";
    if (!r.isMap(p, path)) continue;
    r.checkKeys(p, path,
                {"name", "duration_s", "settle_s", "waypoint_m", "delta_p_m", "plate_m",
                 "pitch_deg", "yaw_deg"});
    Phase phase;
    phase.line = p.Mark().line + 1;
    phase.name = r.text(p, path, "name", true).value_or("phase" + std::to_string(i));
    const auto duration = r.number(p, path, "duration_s", 0.0, kMaxDuration_s, true, true);
    phase.duration_s = duration.value_or(1.0);
    if (auto settle = r.number(p, path, "settle_s", 0.0, kMaxDuration_s, false)) {
      if (duration && *settle >= *duration) {
        r.error(p["settle_s"], path + ".settle_s",
                fmt(*settle) + " is not shorter than duration_s " + fmt(*duration),
                "[0, duration_s)");
      }
      phase.settle_s = *settle;
    }
    const bool has_wp = p["waypoint_m"].IsDefined(), has_dp = p["delta_p_m"].IsDefined();
    if (has_wp == has_dp) {
      r.error(p, path, has_wp ? "has both waypoint_m and delta_p_m" : "has no setpoint",
              "exactly one of waypoint_m [x, y, z] or delta_p_m");
    }
    phase.waypoint_W_m = r.vector3(p, path, "waypoint_m", positionLow(), positionHigh(), false);
    phase.delta_p_m = r.number(p, path, "delta_p_m", kDeltaPMin_m, kDeltaPMax_m, false);
    if (auto v = r.number(p, path, "plate_m", 0.0, plate_limit, false)) plate = *v;
    if (auto v = r.number(p, path, "pitch_deg", -kPitchMax_deg, kPitchMax_deg, false)) {
      pitch = *v * kDegToRad;
    }
    if (auto v = r.number(p, path, "yaw_deg", -180.0, 180.0, false)) yaw = *v * kDegToRad;
    phase.plate_m = plate;
    phase.pitch_rad = pitch;
    phase.yaw_rad = yaw;
    s.phases.push_back(phase);
  }
}

std::string resolveScene(const std::string& scene, const std::string& base_dir,
                         const std::string& models_dir) {
  // error-code forms: a name the system refuses (too long, a loop of links) is "no such file",
  // not a filesystem_error out of the loader
  const fs::path p(scene);
  std::error_code ec;
  if (p.is_absolute()) return fs::exists(p, ec) ? p.string() : "";
  for (const fs::path& dir : {fs::path(base_dir), fs::path(models_dir)}) {
    if (dir.empty() || !fs::exists(dir / p, ec)) continue;
    const fs::path canonical = fs::weakly_canonical(dir / p, ec);
    if (!ec) return canonical.string();
  }
  return "";
}

}  // namespace

Scenario parseScenario(const std::string& yaml_text, const std::string& name,
                       const std::string& base_dir, const std::string& models_dir) {
  std::vector<std::string> errors;
  Reader r(name, errors);
  // not const: yaml-cpp's const operator[] gives invalid nodes for missing keys, whose Mark()
  // throws instead of naming the line
  YAML::Node root = parseYamlDocument(yaml_text, name);
  Scenario s;
  s.source_path = name;
  if (!root.IsMap()) throw ScenarioError({name + ":1: (file): expected a mapping of keys"});
  r.checkKeys(root, "",
              {"name", "description", "scene", "seed", "wall", "initial", "controller", "plant",
               "phases", "paper_points"});
  s.name = r.text(root, "", "name", true).value_or("");
  s.description = r.text(root, "", "description", false).value_or("");
  if (auto scene = r.text(root, "", "scene", true)) {
    s.scene_path = resolveScene(*scene, base_dir, models_dir);
    if (s.scene_path.empty()) {
      r.error(root["scene"], "scene", "no such file: " + *scene,
              "a path relative to the scenario's folder or to " + models_dir);
    }
  }
  if (root["seed"].IsDefined()) {
    if (auto seed = r.seed(root["seed"], "seed")) s.seed = *seed;
  }
  if (root["wall"].IsDefined() && r.isMap(root["wall"], "wall")) {
    const YAML::Node w = root["wall"];
    r.checkKeys(w, "wall", {"distance_m", "inclination_deg", "pivot_height_m"});
    if (auto v = r.number(w, "wall", "pivot_height_m", kHeightMin_m, kHeightMax_m, false)) {
      s.wall.pivot_height_m = *v;
    }
    if (auto v = r.number(w, "wall", "distance_m", kWallDistanceMin_m, kWallDistanceMax_m, false)) {
      s.wall.distance_m = *v;
    }
    if (auto v = r.number(w, "wall", "inclination_deg", -kInclinationMax_deg, kInclinationMax_deg,
                          false)) {
      s.wall.inclination_rad = *v * kDegToRad;
    }
  }
  // controller first: plate_limit_m bounds the plate fields below
  if (root["controller"].IsDefined()) readGains(r, root["controller"], s.controller);
  PlantOverrides own_plant;
  PlantBase plant_base = PlantBase::kShipped;
  if (root["plant"].IsDefined()) plant_base = readPlant(r, root["plant"], own_plant, true);
  const PlantOverrides shipped_plant = plant_base == PlantBase::kShipped
                                           ? readShippedPlant(models_dir, s.plant_base_path, errors)
                                           : PlantOverrides{};
  s.plant = merged(shipped_plant, own_plant);
  if (root["initial"].IsDefined() && r.isMap(root["initial"], "initial")) {
    const YAML::Node n = root["initial"];
    r.checkKeys(n, "initial", {"position_m", "yaw_deg", "plate_m"});
    if (auto v = r.vector3(n, "initial", "position_m", positionLow(), positionHigh(), false)) {
      s.initial.position_W_m = *v;
    }
    if (auto v = r.number(n, "initial", "yaw_deg", -180.0, 180.0, false)) {
      s.initial.yaw_rad = *v * kDegToRad;
    }
    if (auto v =
            r.number(n, "initial", "plate_m", 0.0, s.controller.vehicle.plate_limit_m, false)) {
      s.initial.plate_m = *v;
    }
  }
  readPhases(r, root["phases"], s);
  const YAML::Node pts = root["paper_points"];
  if (pts.IsDefined()) {
    if (!pts.IsSequence()) r.error(pts, "paper_points", "must be a list", "[{delta_p_m, force_N}]");
    const bool too_many = pts.IsSequence() && pts.size() > kMaxPaperPoints;
    if (too_many) {
      r.error(pts, "paper_points", std::to_string(pts.size()) + " points",
              "at most " + std::to_string(kMaxPaperPoints) + " points");
    }
    for (std::size_t i = 0; !too_many && pts.IsSequence() && i < pts.size(); ++i) {
      const std::string path = "paper_points[" + std::to_string(i) + "]";
      if (!r.isMap(pts[i], path)) continue;
      r.checkKeys(pts[i], path, {"phase", "delta_p_m", "force_N", "max_speed_ratio", "behaviour"});
      PaperPoint pt;
      pt.phase = r.text(pts[i], path, "phase", true).value_or("");
      const auto dp = r.number(pts[i], path, "delta_p_m", kDeltaPMin_m, kDeltaPMax_m, true);
      const auto f = r.number(pts[i], path, "force_N", 0.0, 200.0, false);
      pt.max_speed_ratio = r.number(pts[i], path, "max_speed_ratio", 0.0, 1.0, false)
                               .value_or(std::numeric_limits<double>::quiet_NaN());
      pt.behaviour = r.text(pts[i], path, "behaviour", false).value_or("");
      bool known = false;
      for (const Phase& ph : s.phases) known = known || ph.name == pt.phase;
      if (!pt.phase.empty() && !known) {
        r.error(pts[i]["phase"], path + ".phase", "no phase named " + pt.phase, "a phase's name");
      }
      if (dp) {
        pt.delta_p_m = *dp;
        pt.force_N = f.value_or(std::numeric_limits<double>::quiet_NaN());
        s.paper_points.push_back(pt);
      }
    }
  }
  if (!errors.empty()) throw ScenarioError(errors);
  return s;
}

Scenario loadScenario(const std::string& path, const std::string& models_dir) {
  return parseScenario(readYamlFile(path, "scenario"), path, fs::path(path).parent_path().string(),
                       models_dir);
}

}  // namespace aerobull::scenarios
