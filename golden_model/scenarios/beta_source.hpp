// SPDX-License-Identifier: Apache-2.0
#pragma once
// Where the rig controller's eq. 9 polynomial comes from: the beta
// characterization run on the (simulated) rig, as the paper did, cached per
// process so several scenarios in one run share one characterization.
#include <vector>

#include "identification/beta_characterization.hpp"
#include "scenarios/scenario.hpp"

namespace atmd {

// Runs the characterization once per distinct rig/controller configuration.
const BetaCharacterization& rig_beta_characterization(const ScenarioContext& ctx);
std::vector<double> characterized_beta_poly(const ScenarioContext& ctx);
// The engine's, on the exact steady-state loop model over its 47-53 Hz window
// (its lightly damped modes would need minutes of simulation per point).
const BetaCharacterization& engine_beta_characterization(const ScenarioContext& ctx);
std::vector<double> characterized_engine_beta_poly(const ScenarioContext& ctx);

}  // namespace atmd
