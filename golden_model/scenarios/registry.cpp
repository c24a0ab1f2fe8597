// SPDX-License-Identifier: Apache-2.0
#include <iostream>

#include "io/plot.hpp"
#include "scenarios/scenario_impl.hpp"

namespace atmd {

void add_plot(ScenarioResult& r, const std::filesystem::path& csv, const std::filesystem::path& png,
              const PlotSpec& spec) {
  std::string err;
  if (plot_png(csv, png, spec, &err))
    r.files.push_back(png.string());
  else
    r.text += "  (no plot " + png.filename().string() + ": " + err + ")\n";
}

const std::vector<ScenarioInfo>& scenarios() {
  static const std::vector<ScenarioInfo> list = {
      {"fig2", "engine passive FRF (peaks 2 and 54.8 Hz, notch 50 Hz)", run_fig2},
      {"fig9", "engine FRF with control at 46, 48, ..., 56 Hz", run_fig9},
      {"fig13", "rig passive FRF 5-100 Hz, coil open", run_fig13},
      {"beta", "beta(f) characterization on the rig and eq. 9 fit (Fig. 19)",
       run_beta_characterization},
      {"attenuation", "rig steady-state attenuation table 45-55 Hz, relative and absolute",
       [](const ScenarioContext& c) { return run_attenuation(c, 45.0, 55.0, "attenuation"); }},
      {"attenuation-wide", "the same table with the window widened to 44-60 Hz",
       [](const ScenarioContext& c) { return run_attenuation(c, 44.0, 60.0, "attenuation-wide"); }},
      {"robustness",
       "81 perturbed rigs x 5 frequencies x 2 measurements, self-tuner off and on (minutes)",
       run_robustness, false},
      {"fig14", "rig, 60 s stepped 45->55 Hz, position + velocity feedback",
       [](const ScenarioContext& c) { return run_stepped(c, Feedback::Position); }},
      {"fig15", "rig, 60 s stepped 45->55 Hz, acceleration + velocity feedback",
       [](const ScenarioContext& c) { return run_stepped(c, Feedback::Acceleration); }},
      {"fig20", "rig, sweep 40->60 Hz in 60 s, relative and absolute measurement", run_fig20},
      {"engine", "engine grid-code case 47-53 Hz, passive vs active", run_engine_grid},
  };
  return list;
}

const ScenarioInfo* find_scenario(const std::string& name) {
  for (const auto& s : scenarios())
    if (s.name == name) return &s;
  return nullptr;
}

}  // namespace atmd
