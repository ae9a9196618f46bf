#include "aerobull/scenarios/sweep/point_stability.hpp"

#include <cstdio>
#include <stdexcept>

#include "aerobull/scenarios/closed_loop.hpp"
#include "aerobull/scenarios/stability/linearize.hpp"

namespace aerobull::scenarios::sweep {

std::vector<ModeFigures> leastDampedModes(const Scenario& scenario, const StabilityRequest& request,
                                          std::string& detail) {
  // the same closed loop as runScenario() with the point's seed: the point's own run, on the
  // plant's smooth counterpart as `aerobull stability` linearizes it (stability::linearizable)
  ClosedLoop loop(stability::linearizable(scenario).scenario);
  const int phase = stability::phaseIndex(loop.scenario(), request.phase);
  const double at_s = stability::settledPoint_s(loop, phase);
  if (!loop.runUntil(at_s)) {
    char t[32];
    std::snprintf(t, sizeof t, "%.3f", loop.time_s());
    detail = "the run ended at t = " + std::string(t) + " s (" + loop.monitor().detail() +
             ") before the settled point of " + request.phase;
    return {};
  }
  stability::Linearization lin;
  try {
    lin = stability::linearize(loop);
  } catch (const std::exception& e) {  // invalid_argument (not linearizable), runtime_error
    detail = std::string("no linearization: ") + e.what();
    return {};
  }
  std::vector<ModeFigures> out;
  for (const analysis::Mode& m : lin.modes) {
    if (static_cast<int>(out.size()) == request.modes) break;
    std::string dominant;
    for (const analysis::ModeComponent& c : m.dominant) {
      char share[16];
      std::snprintf(share, sizeof share, "%.2f", c.share);
      dominant += (dominant.empty() ? "" : ", ") + c.name + " " + share;
    }
    out.push_back({m.frequency_Hz, m.damping_ratio, m.growth_rate_per_s, dominant});
  }
  return out;
}

}  // namespace aerobull::scenarios::sweep
