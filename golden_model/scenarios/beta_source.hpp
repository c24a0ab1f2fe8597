// SPDX-License-Identifier: Apache-2.0
#pragma once
// Where the rig controller's model comes from, as on the real rig: the
// absorber's k2 and fa from the added-mass identification (eq. 8, on
// synthetic bench sweeps of the configured rig: identification/
// absorber_identification.hpp), then eq. 9's polynomial from the beta
// characterization run on the (simulated) rig with that controller, as the
// paper did. Cached per process so several scenarios in one run share one
// characterization. The configuration's own k2 and fa_hz are replaced (unless
// ctx.configured_absorber): the plant's truth never reaches the controller.
#include <vector>

#include "controller/controller_config.hpp"
#include "identification/beta_characterization.hpp"
#include "scenarios/scenario.hpp"

namespace atmd {

// The configured rig controller with the identified absorber (its beta_poly
// still the identification's -c2(fe), before the characterization).
ControllerConfig rig_identified_controller(const ScenarioContext& ctx);
// Runs the characterization once per distinct rig/controller configuration,
// on rig_identified_controller().
const BetaCharacterization& rig_beta_characterization(const ScenarioContext& ctx);
std::vector<double> characterized_beta_poly(const ScenarioContext& ctx);
// What the rig scenarios run: the identified absorber and the characterized
// eq. 9 polynomial.
ControllerConfig rig_commissioned_controller(const ScenarioContext& ctx);
// The engine's, on the exact steady-state loop model over its 47-53 Hz window
// (its lightly damped modes would need minutes of simulation per point).
const BetaCharacterization& engine_beta_characterization(const ScenarioContext& ctx);
std::vector<double> characterized_engine_beta_poly(const ScenarioContext& ctx);

}  // namespace atmd
