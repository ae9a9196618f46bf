// The sensor noise the oscillation verdict judges a run's signals against (metrics.hpp,
// StabilityRule), derived from the scenario's estimator and impedance gains rather than fixed:
// the mocap velocity path has about five times the velocity noise of the delayed true velocity,
// and a fixed threshold measured on the latter calls every push of either case "oscillating".
#pragma once

#include "aerobull/scenarios/metrics.hpp"
#include "aerobull/scenarios/scenario.hpp"

namespace aerobull::scenarios {

/// The force noise the impedance controller commands from its own estimate alone, per world x
/// (the wall's normal): F = K_x e + D_x de/dt with the estimate's position noise sigma_p and
/// velocity noise sigma_v (sim::velocityNoiseStd_m_s) gives sqrt((K_x sigma_p)^2 +
/// (D_x sigma_v)^2) [N]: 0.10 N for the delayed true velocity, 0.47 N for the shipped mocap path
/// (0.5 mm at 120 Hz through 20 Hz). The contact's own dynamics only low-pass it, so a force
/// oscillation above the verdict's 6 x this is more than the estimator's noise can command. The
/// attitude noise is the estimator's (0.1 deg). Both are the sensors' noise whether or not the
/// scenario switches it on (`estimator_noise`), so a noise-free run is judged by the same rule.
StabilityRule stabilityRuleFor(const Scenario& scenario, StabilityRule base = {});

}  // namespace aerobull::scenarios
