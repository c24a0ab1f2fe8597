// SPDX-License-Identifier: Apache-2.0
#pragma once
// Shared by the subcommand files: the scenario context from the common
// options, and the one way results are reported (text, --json, report file).
#include <filesystem>
#include <string>
#include <vector>

#include "commands.hpp"
#include "scenarios/scenario.hpp"

namespace atmd {

ScenarioContext make_context(const CommonOptions& c);

// Prints the text or the JSON; returns 1 if any result failed its targets.
int report(const CommonOptions& c, const std::string& command,
           const std::vector<ScenarioResult>& rs, const std::filesystem::path& report_file = {});

// The HLS section of the demo (commands.cpp) and the RTL one (rtl_commands.cpp).
ScenarioResult hls_attenuation(const ScenarioContext& ctx);
ScenarioResult rtl_regression_result(const ScenarioContext& ctx, const std::string& which,
                                     long periods, std::uint64_t seed, bool real_rate,
                                     const std::string& fst);
// The attenuation table every table_step_hz over 45-55 Hz (after the
// converged settle), then the Fig. 20 sweep in sweep_s.
ScenarioResult rtl_loop_result(const ScenarioContext& ctx, double sweep_s, double table_step_hz);
ScenarioResult rtl_resources_result();
ScenarioResult rtl_icarus_result(const ScenarioContext& ctx, const std::string& which, long periods,
                                 std::uint64_t seed);

}  // namespace atmd
