// SPDX-License-Identifier: Apache-2.0
// Frequency-domain scenarios: paper Figs. 2, 9 and 13.
#include <cmath>
#include <complex>
#include <numbers>
#include <sstream>

#include "analysis/frf.hpp"
#include "analysis/frf_features.hpp"
#include "io/csv.hpp"
#include "io/plot.hpp"
#include "scenarios/beta_source.hpp"
#include "scenarios/scenario_impl.hpp"

namespace atmd {

namespace {

double deg(std::complex<double> z) { return std::arg(z) * 180.0 / std::numbers::pi; }

}  // namespace

LoopSetup loop_setup(const ProjectConfig& c, PlantKind kind) {
  LoopSetup s;
  s.kind = kind;
  s.rig = c.rig;
  s.engine = c.engine;
  s.boundary = c.boundary;
  s.controller = kind == PlantKind::Rig ? c.rig_controller : c.engine_controller;
  return s;
}

ScenarioResult run_fig2(const ScenarioContext& ctx) {
  ScenarioResult r;
  r.name = "fig2";
  const LinearPlant p = engine_plant(ctx.cfg.engine);
  const int ix1 = p.output_index("x1"), ix2 = p.output_index("x2"), ia1 = p.output_index("a1");
  const auto csv = ctx.out_dir / "fig2_engine_passive_frf.csv";
  {
    CsvWriter w(
        csv, {"f_hz", "x1_m_per_n", "x1_phase_deg", "x2_m_per_n", "x2_phase_deg", "a1_mps2_per_n"},
        {"Engine passive FRF (paper Fig. 2): displacement per excitation force"});
    for (int k = 0; k <= 2000; ++k) {
      const double f = 0.5 * std::pow(200.0, k / 2000.0);
      const auto h1 = frequency_response(p, 0, ix1, f), h2 = frequency_response(p, 0, ix2, f);
      w.row(f, std::abs(h1), deg(h1), std::abs(h2), deg(h2),
            std::abs(frequency_response(p, 0, ia1, f)));
    }
    w.commit();
  }
  r.files.push_back(csv.string());
  PlotSpec spec;
  spec.title = "Fig. 2: engine passive FRF";
  spec.xlabel = "frequency [Hz]";
  spec.logx = true;
  spec.panels = {
      {"",
       "|X1/F|, |X2/F| [m/N]",
       "",
       true,
       false,
       {{"f_hz", "x1_m_per_n", "engine case x1", 1}, {"f_hz", "x2_m_per_n", "absorber x2", 1}}},
      {"",
       "phase [deg]",
       "",
       false,
       false,
       {{"f_hz", "x1_phase_deg", "x1", 1}, {"f_hz", "x2_phase_deg", "x2", 1}}}};
  add_plot(r, csv, ctx.out_dir / "fig2_engine_passive_frf.png", spec);

  const double F = ctx.cfg.engine.force_amplitude;
  auto mag = [&](double f) { return std::abs(frequency_response(p, 0, ix1, f)); };
  const FrfFeatures feat = find_frf_features(mag, 0.5, 100.0);
  const auto band =
      band_below([&](double f) { return F * mag(f); },
                 feat.notches.empty() ? 50.0 : feat.notches[0].f_hz, 20e-6, 40.0, 54.0);
  std::ostringstream t;
  t << "Fig. 2 engine passive FRF (F = " << F << " N)\n  peaks:";
  for (const auto& pk : feat.peaks) t << " " << fmt(pk.f_hz, 3) << " Hz";
  t << "\n  notch:";
  for (const auto& n : feat.notches) t << " " << fmt(n.f_hz, 3) << " Hz";
  t << "\n  |x1| <= 20 um for " << fmt(band.first, 3) << " .. " << fmt(band.second, 3)
    << " Hz\n  |x1| at";
  for (double f : {47.0, 49.5, 50.0, 50.5, 53.0})
    t << " " << f << " Hz: " << fmt(F * mag(f) * 1e6, 3) << " um;";
  t << "\n";
  r.text = t.str();
  r.summary["peaks_hz"] = nlohmann::ordered_json::array();
  for (const auto& pk : feat.peaks) r.summary["peaks_hz"].push_back(pk.f_hz);
  r.summary["notches_hz"] = nlohmann::ordered_json::array();
  for (const auto& n : feat.notches) r.summary["notches_hz"].push_back(n.f_hz);
  r.summary["band_20um_hz"] = {band.first, band.second};
  return r;
}

ScenarioResult run_fig9(const ScenarioContext& ctx) {
  ScenarioResult r;
  r.name = "fig9";
  LoopSetup s = loop_setup(ctx.cfg, PlantKind::Engine);
  s.controller.beta_poly = characterized_engine_beta_poly(ctx);
  const LinearPlant p = engine_plant(ctx.cfg.engine);
  const int ix1 = p.output_index("x1");
  const std::vector<double> designs = {46, 48, 50, 52, 54, 56};
  std::vector<SampledLoopModel> models;
  for (double fe : designs) models.emplace_back(s, fe);
  std::vector<std::string> cols = {"f_hz", "passive_m_per_n"};
  for (double fe : designs) cols.push_back("control_" + fmt(fe, 0) + "hz_m_per_n");
  const auto csv = ctx.out_dir / "fig9_engine_controlled_frf.csv";
  {
    CsvWriter w(
        csv, cols,
        {"Engine FRF x1/F with control tuned at each design frequency (paper Fig. 9)",
         "controller coefficients frozen at the design frequency; exact sampled-data loop"});
    for (int k = 0; k <= 800; ++k) {
      const double f = 40.0 + 20.0 * k / 800.0;
      std::vector<double> row = {f, std::abs(frequency_response(p, 0, ix1, f))};
      for (const auto& m : models) row.push_back(std::abs(m.response("x1", f)));
      w.row(row);
    }
    w.commit();
  }
  r.files.push_back(csv.string());
  PlotSpec spec;
  spec.title = "Fig. 9: engine FRF with position + velocity feedback";
  spec.xlabel = "frequency [Hz]";
  spec.ylabel = "|X1/F| [m/N]";
  spec.logy = true;
  spec.series.push_back({"f_hz", "passive_m_per_n", "passive", 1});
  for (size_t k = 0; k < designs.size(); ++k)
    spec.series.push_back({"f_hz", cols[k + 2], "control at " + fmt(designs[k], 0) + " Hz", 1});
  add_plot(r, csv, ctx.out_dir / "fig9_engine_controlled_frf.png", spec);

  std::ostringstream t;
  const double F = ctx.cfg.engine.force_amplitude;
  t << "Fig. 9 engine FRF with control (F = " << F
    << " N), beta from the model characterization: |x1| at the design frequency\n";
  r.summary["points"] = nlohmann::ordered_json::array();
  for (size_t k = 0; k < designs.size(); ++k) {
    const double fe = designs[k];
    const double pas = F * std::abs(frequency_response(p, 0, ix1, fe));
    const double act = F * std::abs(models[k].response("x1", fe));
    const double rho = models[k].spectral_radius(fe);
    t << "  " << fmt(fe, 0) << " Hz: passive " << fmt(pas * 1e6, 4) << " um, controlled "
      << fmt(act * 1e6, 4) << " um (" << fmt(20 * std::log10(pas / act), 1)
      << " dB), closed-loop spectral radius " << fmt(rho, 8) << "\n";
    r.summary["points"].push_back({{"fe_hz", fe},
                                   {"passive_um", pas * 1e6},
                                   {"controlled_um", act * 1e6},
                                   {"spectral_radius", rho}});
    const bool in_window = fe >= s.controller.window_lo_hz && fe <= s.controller.window_hi_hz;
    if (in_window && !(rho < 1.0)) r.passed = false;
  }
  r.text = t.str();
  return r;
}

ScenarioResult run_fig13(const ScenarioContext& ctx) {
  ScenarioResult r;
  r.name = "fig13";
  LoopSetup s = loop_setup(ctx.cfg, PlantKind::Rig);
  s.rig.coil_open = true;
  const LinearPlant p0 = loop_plant(s, 50.0);
  const int ix1 = p0.output_index("x1"), ix2 = p0.output_index("x2"), iis = p0.output_index("is");
  const double Ks = s.rig.Ks;
  auto h = [&](int out, double f) { return frequency_response(loop_plant(s, f), 0, out, f); };
  const auto csv = ctx.out_dir / "fig13_rig_passive_frf.csv";
  {
    CsvWriter w(csv,
                {"f_hz", "x1_m_per_v", "x2_m_per_v", "transmissibility", "shaker_force_n_per_v"},
                {"Rig passive FRF, VCM coil open (paper Fig. 13), per volt of shaker drive"});
    for (int k = 0; k <= 1900; ++k) {
      const double f = 5.0 + 0.05 * k;
      const auto x1 = h(ix1, f), x2 = h(ix2, f);
      w.row(f, std::abs(x1), std::abs(x2), std::abs(x2 / x1), Ks * std::abs(h(iis, f)));
    }
    w.commit();
  }
  r.files.push_back(csv.string());
  PlotSpec spec;
  spec.title = "Fig. 13: rig passive FRF (coil open)";
  spec.xlabel = "frequency [Hz]";
  spec.panels = {
      {"", "|X1/Vs| [m/V]", "", true, false, {{"f_hz", "x1_m_per_v", "table", 1}}},
      {"", "|X2/Vs| [m/V]", "", true, false, {{"f_hz", "x2_m_per_v", "absorber", 1}}},
      {"", "|X2/X1|", "", true, false, {{"f_hz", "transmissibility", "transmissibility", 1}}},
      {"", "shaker force [N/V]", "", false, false, {{"f_hz", "shaker_force_n_per_v", "Ks is", 1}}}};
  add_plot(r, csv, ctx.out_dir / "fig13_rig_passive_frf.png", spec);
  const FrfFeatures feat =
      find_frf_features([&](double f) { return std::abs(h(ix1, f)); }, 5.0, 100.0);
  std::ostringstream t;
  t << "Fig. 13 rig passive FRF (coil open)\n  table peaks:";
  r.summary["peaks_hz"] = nlohmann::ordered_json::array();
  r.summary["notches_hz"] = nlohmann::ordered_json::array();
  for (const auto& pk : feat.peaks) {
    t << " " << fmt(pk.f_hz, 3) << " Hz";
    r.summary["peaks_hz"].push_back(pk.f_hz);
  }
  t << "\n  notch:";
  for (const auto& n : feat.notches) {
    t << " " << fmt(n.f_hz, 3) << " Hz";
    r.summary["notches_hz"].push_back(n.f_hz);
  }
  t << "\n";
  r.text = t.str();
  return r;
}

}  // namespace atmd
