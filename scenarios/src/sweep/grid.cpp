#include "aerobull/scenarios/sweep/grid.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>

#include "../yaml_diagnostics.hpp"
#include "aerobull/scenarios/outputs.hpp"
#include "aerobull/scenarios/scenario_loader.hpp"

namespace aerobull::scenarios::sweep {
namespace {

namespace fs = std::filesystem;

// a range of more values than this is a typo (a step in the wrong unit), not a sweep
constexpr std::size_t kMaxRangeValues = 100000;
// points of one grid (product and list together; README, "Input limits"): each is a run of
// minutes of sim time, and expanding the grid checks each one as a whole scenario up front
constexpr std::size_t kMaxGridPoints = 10000;
// generated range values are rounded to this many decimals, so that 0.1 + 2 x 0.1 reads 0.3
constexpr double kRangeQuantum = 1e-9;

std::string shortest(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string vectorText(const Eigen::Vector3d& v) {
  return "[" + exact(v.x()) + ", " + exact(v.y()) + ", " + exact(v.z()) + "]";
}

enum class Kind { kNumber, kVector3, kSeed };

/// A value as read from the grid, with the line it came from.
struct Value {
  std::string text;
  int line = 0;
};

/// What the parameters act on besides the YAML tree: the base and the phases delta_p sets.
struct Context {
  const Scenario& base;
  std::vector<std::size_t> delta_p_phases;
};

using Apply = std::function<void(YAML::Node& root, const std::string& text, const Context&)>;

struct ParameterSpec {
  const char* name;
  Kind kind;
  Apply apply;
};

void setPath(YAML::Node root, const char* section, const char* key, const std::string& text) {
  root[section][key] = YAML::Load(text);
}

// one gain axis of the impedance: the others keep the base's values
Apply gainAxis(const char* key, Eigen::Vector3d controller::ControlGains::*member) {
  return [key, member](YAML::Node& root, const std::string& text, const Context& c) {
    Eigen::Vector3d v = c.base.controller.gains.*member;
    v.x() = YAML::Load(text).as<double>();
    setPath(root, "controller", key, vectorText(v));
  };
}

Apply section(const char* section_name, const char* key) {
  return [section_name, key](YAML::Node& root, const std::string& text, const Context&) {
    setPath(root, section_name, key, text);
  };
}

const std::vector<ParameterSpec>& specs() {
  static const std::vector<ParameterSpec> table = {
      {"delta_p_m", Kind::kNumber,
       [](YAML::Node& root, const std::string& text, const Context& c) {
         for (std::size_t i : c.delta_p_phases) root["phases"][i]["delta_p_m"] = YAML::Load(text);
       }},
      // the plate sits at l from take-off on: moving it in contact takes minutes of sim time
      // (1 mm/s lead screw) and the map asks about l, not about the motion
      {"l_m", Kind::kNumber,
       [](YAML::Node& root, const std::string& text, const Context&) {
         root["initial"]["plate_m"] = YAML::Load(text);
         for (std::size_t i = 0; i < root["phases"].size(); ++i) {
           root["phases"][i]["plate_m"] = YAML::Load(text);
         }
       }},
      {"ee_friction", Kind::kNumber, section("plant", "ee_friction")},
      {"ee_stiffness_N_m", Kind::kNumber, section("plant", "ee_stiffness_N_m")},
      {"ee_damping_N_s_m", Kind::kNumber, section("plant", "ee_damping_N_s_m")},
      {"ee_tip_height_m", Kind::kNumber, section("plant", "ee_tip_height_m")},
      {"hinge_height_m", Kind::kNumber, section("plant", "hinge_height_m")},
      {"back_thrust_offset_m", Kind::kNumber, section("plant", "back_thrust_offset_m")},
      {"tilt_backlash_deg", Kind::kNumber, section("plant", "tilt_backlash_deg")},
      {"tilt_compliance_margin_deg", Kind::kNumber, section("plant", "tilt_compliance_margin_deg")},
      {"tilt_stiffness_Nm_per_rad", Kind::kNumber, section("plant", "tilt_stiffness_Nm_per_rad")},
      {"tilt_resolution_deg", Kind::kNumber, section("plant", "tilt_resolution_deg")},
      {"mocap_rate_Hz", Kind::kNumber, section("plant", "mocap_rate_Hz")},
      {"velocity_cutoff_Hz", Kind::kNumber, section("plant", "velocity_cutoff_Hz")},
      {"rotor_hover_speed_ratio", Kind::kNumber, section("plant", "rotor_hover_speed_ratio")},
      {"ee_static_friction", Kind::kNumber, section("plant", "ee_static_friction")},
      {"ee_kinetic_friction", Kind::kNumber, section("plant", "ee_kinetic_friction")},
      {"coaxial_lower_thrust_ratio", Kind::kNumber, section("plant", "coaxial_lower_thrust_ratio")},
      {"plate_inflow_loss", Kind::kNumber, section("plant", "plate_inflow_loss")},
      {"plate_width_m", Kind::kNumber, section("plant", "plate_width_m")},
      {"battery_resistance_Ohm", Kind::kNumber, section("plant", "battery_resistance_Ohm")},
      {"battery_voltage_V", Kind::kNumber, section("plant", "battery_voltage_V")},
      {"K_x_N_m", Kind::kNumber, gainAxis("K_N_m", &controller::ControlGains::K_N_m)},
      {"D_x_N_s_m", Kind::kNumber, gainAxis("D_N_s_m", &controller::ControlGains::D_N_s_m)},
      {"K_N_m", Kind::kVector3, section("controller", "K_N_m")},
      {"D_N_s_m", Kind::kVector3, section("controller", "D_N_s_m")},
      {"KR_Nm", Kind::kVector3, section("controller", "KR_Nm")},
      {"Kw_Nm_s", Kind::kVector3, section("controller", "Kw_Nm_s")},
      {"KI_Nm_per_rad", Kind::kVector3, section("controller", "KI_Nm_per_rad")},
      {"wall_inclination_deg", Kind::kNumber, section("wall", "inclination_deg")},
      {"seed", Kind::kSeed, [](YAML::Node&, const std::string&, const Context&) {}},
  };
  return table;
}

const ParameterSpec* findSpec(const std::string& name) {
  for (const ParameterSpec& s : specs()) {
    if (name == s.name) return &s;
  }
  return nullptr;
}

// Collects `file:line: field: what (allowed: ...)` lines, as the scenario loader does.
class GridReader : public YamlDiagnostics {
 public:
  using YamlDiagnostics::YamlDiagnostics;

  /// The values of one parameter: a scalar, a list, or {from, to, step | count}.
  std::vector<Value> values(const YAML::Node& n, const std::string& field, Kind kind) {
    if (kind == Kind::kVector3) return vectorValues(n, field);
    if (n.IsMap()) return range(n, field, kind);
    std::vector<Value> out;
    if (n.IsSequence()) {
      if (n.size() == 0) {
        error(n, field, "empty list", "a number, a list of numbers or {from, to, step | count}");
      }
      for (std::size_t i = 0; i < n.size(); ++i) {
        if (auto v = scalar(n[i], field + "[" + std::to_string(i) + "]", kind)) out.push_back(*v);
      }
      return out;
    }
    if (auto v = scalar(n, field, kind)) out.push_back(*v);
    return out;
  }

  std::optional<Value> scalar(const YAML::Node& n, const std::string& field, Kind kind) {
    if (kind == Kind::kSeed) {
      const auto v = seed(n, field);
      if (!v) return std::nullopt;
      return Value{std::to_string(*v), lineOf(n)};
    }
    if (kind == Kind::kVector3) return vector(n, field);
    if (!finiteNumber(n, field)) return std::nullopt;
    return Value{n.Scalar(), lineOf(n)};
  }

  std::optional<Value> vector(const YAML::Node& n, const std::string& field) {
    if (!isVector3(n, field)) return std::nullopt;
    std::string text = "[";
    for (std::size_t i = 0; i < 3; ++i) {
      if (!finiteNumber(n[i], field + "[" + std::to_string(i) + "]")) return std::nullopt;
      text += (i ? ", " : "") + n[i].Scalar();
    }
    return Value{text + "]", lineOf(n)};
  }

  // [x, y, z] is one value; [[x, y, z], ...] a list of them
  std::vector<Value> vectorValues(const YAML::Node& n, const std::string& field) {
    std::vector<Value> out;
    if (n.IsSequence() && n.size() > 0 && n[0].IsSequence()) {
      for (std::size_t i = 0; i < n.size(); ++i) {
        if (auto v = vector(n[i], field + "[" + std::to_string(i) + "]")) out.push_back(*v);
      }
    } else if (n.IsSequence() && n.size() == 0) {
      error(n, field, "empty list", "[x, y, z] or a list of them");
    } else if (auto v = vector(n, field)) {
      out.push_back(*v);
    }
    return out;
  }

  std::vector<Value> range(const YAML::Node& n, const std::string& field, Kind kind) {
    const std::string allowed = "{from, to, step} or {from, to, count}, from <= to, step > 0";
    std::vector<Value> out;
    if (kind != Kind::kNumber) {
      error(n, field, "a range needs a real-valued parameter", "a list of values");
      return out;
    }
    checkKeys(n, field, {"from", "to", "step", "count"});
    if (!n["from"].IsDefined() || !n["to"].IsDefined() ||
        n["step"].IsDefined() == n["count"].IsDefined()) {
      error(n, field, "incomplete range", allowed);
      return out;
    }
    const auto from = finiteNumber(n["from"], field + ".from");
    const auto to = finiteNumber(n["to"], field + ".to");
    if (!from || !to) return out;
    if (*to < *from) {
      error(n, field, "empty range: to " + shortest(*to) + " is below from " + shortest(*from),
            allowed);
      return out;
    }
    double step = 0.0;
    std::size_t count = 0;
    if (n["step"].IsDefined()) {
      const auto s = finiteNumber(n["step"], field + ".step");
      if (!s) return out;
      if (*s <= 0.0) {
        error(n["step"], field + ".step", shortest(*s) + " is not positive", allowed);
        return out;
      }
      step = *s;
      const double span = (*to - *from) / step;
      if (span >= static_cast<double>(kMaxRangeValues)) {
        error(n, field, "more than " + std::to_string(kMaxRangeValues) + " values", allowed);
        return out;
      }
      // the end point counts when it is a whole number of steps away, up to rounding
      count = static_cast<std::size_t>(std::floor(span + 1e-6)) + 1;
    } else {
      int c = 0;
      if (!n["count"].IsScalar() || !YAML::convert<int>::decode(n["count"], c) || c < 1 ||
          static_cast<std::size_t>(c) > kMaxRangeValues) {
        error(n["count"], field + ".count", "not a whole number in range",
              "1 .. " + std::to_string(kMaxRangeValues));
        return out;
      }
      count = static_cast<std::size_t>(c);
      step = count > 1 ? (*to - *from) / static_cast<double>(count - 1) : 0.0;
    }
    for (std::size_t i = 0; i < count; ++i) {
      const double v = *from + static_cast<double>(i) * step;
      out.push_back({shortest(std::round(v / kRangeQuantum) * kRangeQuantum), lineOf(n)});
    }
    return out;
  }
};

/// A parameter and the values it takes (product) or takes at one point (list).
struct Assignment {
  const ParameterSpec* spec;
  Value value;
};

std::string resolveBase(const std::string& base, const std::string& base_dir,
                        const std::string& scenarios_dir) {
  // error-code forms, as the scenario loader's scene: a name the system refuses is not found
  const fs::path p(base);
  std::error_code ec;
  if (p.is_absolute()) return fs::exists(p, ec) ? p.string() : "";
  if (fs::exists(fs::path(base_dir) / p, ec)) return (fs::path(base_dir) / p).string();
  const fs::path shipped = fs::path(scenarios_dir) / (base + ".yaml");
  return fs::exists(shipped, ec) ? shipped.string() : "";
}

// "NAME:LINE: field: what" -> "what" (the grid names its own file, line and field)
std::string whatOf(const std::string& message, const std::string& name) {
  std::string rest = message.substr(std::min(message.size(), name.size() + 1));
  const auto line_end = rest.find(": ");
  if (line_end != std::string::npos) rest = rest.substr(line_end + 2);
  const auto field_end = rest.find(": ");
  return field_end == std::string::npos ? rest : rest.substr(field_end + 2);
}

/// Builds the scenario text of a set of assignments on the base tree.
std::string derivedText(const YAML::Node& base_root, const std::vector<Assignment>& as,
                        const Context& ctx) {
  YAML::Node root = YAML::Clone(base_root);
  for (const Assignment& a : as) a.spec->apply(root, a.value.text, ctx);
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

}  // namespace

const std::vector<std::string>& sweepParameterNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const ParameterSpec& s : specs()) n.push_back(s.name);
    return n;
  }();
  return names;
}

std::uint64_t pointSeed(std::uint64_t grid_seed, int index) {
  // SplitMix64 (Steele et al. 2014) of the grid seed, then of the index mixed into it
  auto mix = [](std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  };
  return mix(mix(grid_seed) ^ static_cast<std::uint64_t>(index));
}

Grid parseGrid(const std::string& yaml_text, const std::string& name, const std::string& base_dir,
               const std::string& scenarios_dir, const std::string& models_dir) {
  std::vector<std::string> errors;
  GridReader r(name, errors);
  // not const: yaml-cpp's const operator[] gives invalid nodes for missing keys, whose Mark()
  // throws instead of naming the line
  YAML::Node root = parseYamlDocument(yaml_text, name);
  if (!root.IsMap()) throw ScenarioError({name + ":1: (file): expected a mapping of keys"});
  const std::vector<std::string> top = {"name",       "description",   "base",
                                        "seed",       "measure_phase", "delta_p_phases",
                                        "parameters", "points",        "stability"};
  r.checkKeys(root, "", top);
  Grid grid;
  grid.source_path = name;
  auto text = [&](const char* key, bool required) -> std::string {
    const YAML::Node n = root[key];
    if (!n.IsDefined()) {
      if (required) r.error(1, key, "missing", "a string");
      return "";
    }
    if (!n.IsScalar() || n.Scalar().empty()) r.error(n, key, "must be a non-empty string", "");
    return n.IsScalar() ? n.Scalar() : "";
  };
  grid.name = text("name", true);
  grid.description = text("description", false);
  const std::string base = text("base", true);
  if (root["seed"].IsDefined()) {
    if (auto seed = r.seed(root["seed"], "seed")) grid.seed = *seed;
  }
  if (!errors.empty() || base.empty()) throw ScenarioError(errors);

  // the base scenario: its own errors name its own file
  grid.base_path = resolveBase(base, base_dir, scenarios_dir);
  if (grid.base_path.empty()) {
    r.error(root["base"], "base", "no such scenario: " + base,
            "a scenario file relative to the grid's folder, or a shipped scenario name");
    throw ScenarioError(errors);
  }
  const Scenario base_scenario = loadScenario(grid.base_path, models_dir);
  YAML::Node base_root = YAML::LoadFile(grid.base_path);
  const std::string base_folder = fs::path(grid.base_path).parent_path().string();
  grid.mass_kg = base_scenario.controller.vehicle.mass.m_kg;

  // the phases: which one the maps read, which ones delta_p sets
  std::vector<std::string> phase_names;
  for (const Phase& p : base_scenario.phases) phase_names.push_back(p.name);
  auto phaseIndex = [&](const YAML::Node& n,
                        const std::string& field) -> std::optional<std::size_t> {
    const auto it = std::find(phase_names.begin(), phase_names.end(), n.as<std::string>(""));
    if (!n.IsScalar() || it == phase_names.end()) {
      r.error(n, field, "no such phase in " + grid.base_path,
              YamlDiagnostics::joinList(phase_names));
      return std::nullopt;
    }
    return static_cast<std::size_t>(it - phase_names.begin());
  };
  std::size_t measure = base_scenario.phases.size() - 1;
  if (root["measure_phase"].IsDefined()) {
    measure = phaseIndex(root["measure_phase"], "measure_phase").value_or(measure);
  }
  grid.measure_phase = phase_names[measure];
  if (const YAML::Node st = root["stability"]; st.IsDefined()) {
    const std::string allowed_modes = "1 .. " + std::to_string(kMaxStabilityModes);
    StabilityRequest req{grid.measure_phase, 1};
    if (!st.IsMap()) {
      r.error(st, "stability", "expected a mapping", "{phase: NAME, modes: N}");
    } else {
      r.checkKeys(st, "stability", {"phase", "modes"});
      if (st["phase"].IsDefined()) {
        if (const auto k = phaseIndex(st["phase"], "stability.phase")) req.phase = phase_names[*k];
      }
      if (const YAML::Node m = st["modes"]; m.IsDefined()) {
        if (!m.IsScalar() || !YAML::convert<int>::decode(m, req.modes) || req.modes < 1 ||
            req.modes > kMaxStabilityModes) {
          r.error(m, "stability.modes", "not a whole number in range", allowed_modes);
        }
      }
    }
    grid.stability = req;
  }
  Context ctx{base_scenario, {}};
  if (const YAML::Node dp = root["delta_p_phases"]; dp.IsDefined()) {
    if (!dp.IsSequence() || dp.size() == 0) {
      r.error(dp, "delta_p_phases", "must be a non-empty list of phase names",
              YamlDiagnostics::joinList(phase_names));
    }
    for (std::size_t i = 0; dp.IsSequence() && i < dp.size(); ++i) {
      const std::string field = "delta_p_phases[" + std::to_string(i) + "]";
      if (const auto k = phaseIndex(dp[i], field)) {
        if (!base_scenario.phases[*k].isPush()) {
          r.error(dp[i], field, phase_names[*k] + " is a waypoint phase", "push phases");
        }
        ctx.delta_p_phases.push_back(*k);
      }
    }
  } else {
    // default: the pushes after the first contact; the first one keeps its gentle touch
    std::vector<std::size_t> pushes;
    for (std::size_t k = 0; k < base_scenario.phases.size(); ++k) {
      if (base_scenario.phases[k].isPush()) pushes.push_back(k);
    }
    ctx.delta_p_phases.assign(pushes.size() > 1 ? pushes.begin() + 1 : pushes.begin(),
                              pushes.end());
  }

  // every value, on its own, must make a loadable scenario
  auto check = [&](const ParameterSpec& spec, const Value& v, const std::string& field) {
    if (spec.kind == Kind::kSeed) return;
    if (std::string(spec.name) == "delta_p_m" && ctx.delta_p_phases.empty()) {
      r.error(v.line, field, "the base scenario has no push phase to set", "a base with a push");
      return;
    }
    const std::string probe = "(value)";
    try {
      parseScenario(derivedText(base_root, {{&spec, v}}, ctx), probe, base_folder, models_dir);
    } catch (const ScenarioError& e) {
      for (const std::string& m : e.messages()) r.error(v.line, field, whatOf(m, probe), "");
    }
  };
  auto specOf = [&](const YAML::Node& key, const std::string& field) -> const ParameterSpec* {
    const std::string key_text = YamlDiagnostics::keyText(key);
    const ParameterSpec* spec = findSpec(key_text);
    if (!spec && key_text == "KI_Nm_s") {
      r.error(key, field, "renamed to KI_Nm_per_rad (the integral gain is N m per rad of e_I)", "");
    } else if (!spec) {
      r.error(key, field, "unknown parameter", YamlDiagnostics::joinList(sweepParameterNames()));
    }
    return spec;
  };
  auto addColumn = [&](const std::string& col) {
    if (std::find(grid.columns.begin(), grid.columns.end(), col) == grid.columns.end()) {
      grid.columns.push_back(col);
    }
  };

  // the product: the first parameter varies slowest
  std::vector<std::pair<const ParameterSpec*, std::vector<Value>>> axes;
  const YAML::Node params = root["parameters"];
  if (params.IsDefined() && !params.IsMap()) {
    r.error(params, "parameters", "expected a mapping of parameter: values", "");
  }
  std::size_t product_points = 1;  // of the axes so far
  const std::string points_allowed = "at most " + std::to_string(kMaxGridPoints) + " points";
  for (const auto& kv : params.IsMap() ? params : YAML::Node()) {
    const std::string field = "parameters." + YamlDiagnostics::keyText(kv.first);
    const ParameterSpec* spec = specOf(kv.first, field);
    if (!spec) continue;
    std::vector<Value> vs = r.values(kv.second, field, spec->kind);
    if (vs.size() > kMaxGridPoints / product_points) {
      r.error(kv.second, field,
              std::to_string(vs.size()) + " values make the product over " +
                  std::to_string(kMaxGridPoints) + " points",
              points_allowed);
      continue;
    }
    if (!vs.empty()) product_points *= vs.size();
    for (std::size_t i = 0; i < vs.size(); ++i) {
      check(*spec, vs[i], vs.size() > 1 ? field + "[" + std::to_string(i) + "]" : field);
    }
    if (vs.empty()) continue;
    axes.emplace_back(spec, std::move(vs));
    addColumn(spec->name);
  }
  std::vector<std::vector<Assignment>> plans;
  std::vector<int> plan_lines;
  if (!axes.empty()) {
    std::size_t total = 1;
    for (const auto& a : axes) total *= a.second.size();
    for (std::size_t p = 0; p < total; ++p) {
      std::vector<Assignment> as;
      std::size_t rest = p;
      for (std::size_t k = axes.size(); k-- > 0;) {
        const auto& vs = axes[k].second;
        as.insert(as.begin(), Assignment{axes[k].first, vs[rest % vs.size()]});
        rest /= vs.size();
      }
      plans.push_back(std::move(as));
      plan_lines.push_back(GridReader::lineOf(params));
    }
  }

  // the explicit list
  const YAML::Node list = root["points"];
  if (list.IsDefined() && !list.IsSequence()) {
    r.error(list, "points", "must be a list of {parameter: value} mappings", "");
  }
  const bool too_many =
      list.IsSequence() && list.size() > kMaxGridPoints - (axes.empty() ? 0 : product_points);
  if (too_many) {
    r.error(list, "points",
            std::to_string(list.size()) + " points" +
                (axes.empty() ? "" : " and " + std::to_string(product_points) + " of parameters"),
            points_allowed);
  }
  for (std::size_t i = 0; !too_many && list.IsSequence() && i < list.size(); ++i) {
    const std::string path = "points[" + std::to_string(i) + "]";
    if (!list[i].IsMap()) {
      r.error(list[i], path, "expected a mapping of parameter: value", "");
      continue;
    }
    std::vector<Assignment> as;
    for (const auto& kv : list[i]) {
      const std::string field = path + "." + YamlDiagnostics::keyText(kv.first);
      const ParameterSpec* spec = specOf(kv.first, field);
      if (!spec) continue;
      if (auto v = r.scalar(kv.second, field, spec->kind)) {
        check(*spec, *v, field);
        as.push_back({spec, *v});
        addColumn(spec->name);
      }
    }
    plans.push_back(std::move(as));
    plan_lines.push_back(GridReader::lineOf(list[i]));
  }
  if (plans.empty() && errors.empty()) {
    r.error(1, "parameters", "the grid has no points", "parameters: and/or points:");
  }
  if (!errors.empty()) throw ScenarioError(errors);

  // the points: each must load as a whole too (values that only clash together)
  std::string plan_text;
  for (std::size_t p = 0; p < plans.size(); ++p) {
    SweepPoint point;
    point.index = static_cast<int>(p);
    point.seed = pointSeed(grid.seed, point.index);
    for (const std::string& col : grid.columns) {
      for (const Assignment& a : plans[p]) {
        if (col == a.spec->name) point.values.push_back({col, a.value.text});
      }
      if (col == "seed") {
        for (const Assignment& a : plans[p]) {
          if (a.spec->kind == Kind::kSeed) point.seed = std::stoull(a.value.text);
        }
      }
    }
    const std::string derived = derivedText(base_root, plans[p], ctx);
    const std::string probe = "(point)";
    try {
      point.scenario = parseScenario(derived, probe, base_folder, models_dir);
    } catch (const ScenarioError& e) {
      r.error(plan_lines[p], "point " + std::to_string(p), whatOf(e.messages().front(), probe), "");
      continue;
    }
    point.scenario.source_path = grid.base_path;
    point.scenario.seed = point.seed;
    const Phase& m = point.scenario.phases[measure];
    point.delta_p_m = m.delta_p_m.value_or(std::nan(""));
    point.l_m = m.plate_m;
    plan_text += std::to_string(point.seed) + "\n" + derived;
    grid.points.push_back(std::move(point));
  }
  if (!errors.empty()) throw ScenarioError(errors);
  grid.plan_hash = bytesHash(plan_text.data(), plan_text.size());
  return grid;
}

Grid loadGrid(const std::string& path, const std::string& scenarios_dir,
              const std::string& models_dir) {
  return parseGrid(readYamlFile(path, "grid"), path, fs::path(path).parent_path().string(),
                   scenarios_dir, models_dir);
}

}  // namespace aerobull::scenarios::sweep
