// SPDX-License-Identifier: Apache-2.0
#pragma once
// A named experiment of the paper: it runs on the golden model, writes its data
// (CSV) and a plot (PNG) into the output folder, and returns a summary, both as
// text for a person and as JSON for a machine.
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "analysis/steady_state.hpp"
#include "config/project_config.hpp"

namespace atmd {

struct ScenarioContext {
  ProjectConfig cfg;
  std::filesystem::path out_dir = "out";
  bool progress = false;  // draw progress bars on stderr
  int threads = 2;
  // The rig controller takes the added-mass identification's k2 and fa_hz
  // (false, the default: scenarios/beta_source.hpp, the plant's truth never
  // reaches the controller; the self-tuner, on by default, learns what the
  // identification's error costs) or keeps the configuration's (true,
  // `--configured-absorber`: for the default rig the plant's own values, the
  // perfect model, for the runs that want it).
  bool configured_absorber = false;
  // The controller under test in the robustness scenario (empty: the float
  // controller; the CLI's --hls-core gives the HLS core, tuner included).
  ControllerFactory robustness_controller;
  std::string robustness_controller_name = "float controller";
};

struct ScenarioResult {
  std::string name;
  std::string text;                // human summary (printed)
  nlohmann::ordered_json summary;  // machine summary (--json)
  std::vector<std::string> files;  // written outputs
  bool passed = true;              // the scenario's own acceptance figures hold
};

struct ScenarioInfo {
  std::string name, description;
  std::function<ScenarioResult(const ScenarioContext&)> run;
  bool in_demo = true;  // false: too long for `atmd demo`, run by name
};

const std::vector<ScenarioInfo>& scenarios();
const ScenarioInfo* find_scenario(const std::string& name);

// Writes a plot next to a CSV; a missing gnuplot is a warning in the text, not a failure.
struct PlotSpec;
void add_plot(ScenarioResult& r, const std::filesystem::path& csv, const std::filesystem::path& png,
              const PlotSpec& spec);

}  // namespace atmd
