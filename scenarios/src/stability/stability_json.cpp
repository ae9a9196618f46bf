#include "aerobull/scenarios/stability/stability_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace aerobull::scenarios::stability {
namespace {

nlohmann::ordered_json number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

nlohmann::ordered_json linearizationJson(const std::string& scenario, const Linearization& lin) {
  nlohmann::ordered_json j;
  j["scenario"] = scenario;
  j["phase"] = lin.phase_name;
  j["time_s"] = number(lin.time_s);
  j["period_s"] = number(lin.period_s);
  nlohmann::ordered_json states = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < lin.state_names.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    states.push_back(
        {{"name", lin.state_names[i]}, {"step", lin.steps[k]}, {"typical", lin.typical[k]}});
  }
  j["states"] = states;
  nlohmann::ordered_json modes = nlohmann::ordered_json::array();
  for (const analysis::Mode& m : lin.modes) {
    nlohmann::ordered_json dominant = nlohmann::ordered_json::array();
    for (const analysis::ModeComponent& c : m.dominant) {
      dominant.push_back({{"name", c.name}, {"share", number(c.share)}});
    }
    modes.push_back({{"frequency_Hz", number(m.frequency_Hz)},
                     {"damping_ratio", number(m.damping_ratio)},
                     {"time_constant_s", number(m.time_constant_s)},
                     {"growth_rate_per_s", number(m.growth_rate_per_s)},
                     {"s_re_per_s", number(m.s_re_per_s)},
                     {"s_im_per_s", number(m.s_im_per_s)},
                     {"z_re", number(m.z_re)},
                     {"z_im", number(m.z_im)},
                     {"pair", m.pair},
                     {"nyquist", m.nyquist},
                     {"deadbeat", m.deadbeat},
                     {"dominant", dominant}});
  }
  j["modes"] = modes;
  j["linearization_wall_time_s"] = number(lin.wall_time_s);
  return j;
}

}  // namespace aerobull::scenarios::stability
