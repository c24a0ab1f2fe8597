// SPDX-License-Identifier: Apache-2.0
#pragma once
// Shared by the scenario implementations (not part of the public API).
#include <cstdio>
#include <string>

#include "io/plot.hpp"
#include "scenarios/scenario.hpp"
#include "sim/loop_setup.hpp"

namespace atmd {

inline std::string fmt(double v, int decimals) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

// The closed loop of one plant with the configuration's parameters.
LoopSetup loop_setup(const ProjectConfig& c, PlantKind kind);

ScenarioResult run_fig2(const ScenarioContext& ctx);
ScenarioResult run_fig9(const ScenarioContext& ctx);
ScenarioResult run_fig13(const ScenarioContext& ctx);
ScenarioResult run_stepped(const ScenarioContext& ctx, Feedback fb);  // Figs. 14, 15
ScenarioResult run_fig20(const ScenarioContext& ctx);
ScenarioResult run_engine_grid(const ScenarioContext& ctx);
ScenarioResult run_beta_characterization(const ScenarioContext& ctx);
ScenarioResult run_robustness(const ScenarioContext& ctx);
ScenarioResult run_attenuation(const ScenarioContext& ctx, double window_lo, double window_hi,
                               const std::string& name);

}  // namespace atmd
