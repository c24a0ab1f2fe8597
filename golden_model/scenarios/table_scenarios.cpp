// SPDX-License-Identifier: Apache-2.0
// Steady-state tables: the rig attenuation table (45-55 Hz, and a widened
// window), the beta characterization, and the engine grid-code case.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <sstream>
#include <thread>

#include "analysis/frf.hpp"
#include "analysis/steady_state.hpp"
#include "controller/scheduler.hpp"
#include "io/csv.hpp"
#include "io/progress.hpp"
#include "scenarios/beta_source.hpp"
#include "scenarios/scenario_impl.hpp"

namespace atmd {

namespace {

nlohmann::ordered_json point_json(const AttenuationPoint& p) {
  return {{"fe_hz", p.fe_hz},
          {"attenuation_db", p.att_db},
          {"attenuation_rms_db", p.att_rms_db},
          {"attenuation_vs_zero_command_db", p.att_vs_zero_cmd_db},
          {"passive_mps2", p.passive.a1_amp},
          {"active_mps2", p.active.a1_amp},
          {"current_peak_a", p.active.i_peak},
          {"current_rms_a", p.active.i_rms},
          {"force_amp_n", p.active.force_amp},
          {"stroke_amp_m", p.active.stroke_amp},
          {"voltage_peak_v", p.active.voltage_peak},
          {"power_mean_w", p.active.power_mean},
          {"current_limited_periods", p.active.limited_periods},
          {"window_on", p.active.window_on}};
}

}  // namespace

ScenarioResult run_attenuation(const ScenarioContext& ctx, double lo, double hi,
                               const std::string& name) {
  ScenarioResult r;
  r.name = name;
  LoopSetup base = loop_setup(ctx.cfg, PlantKind::Rig);
  base.controller = rig_commissioned_controller(ctx);
  base.controller.window_lo_hz = lo;
  base.controller.window_hi_hz = hi;
  const std::vector<double> freqs = frequency_grid(lo, hi, 0.5);
  const SteadyStateOptions opt = converged_options(base.controller, ctx.threads);
  std::ostringstream t;
  t << "Rig steady-state attenuation at fe vs passive TMD (coil open), window " << fmt(lo, 1) << "-"
    << fmt(hi, 1) << " Hz, measured frequency, accel noise "
    << ctx.cfg.boundary.accel.noise_ug_per_rthz << " ug/rtHz, " << ctx.cfg.boundary.accel_adc.bits
    << "-bit ADC, k2 " << fmt(base.controller.k2, 1) << " N/m and fa "
    << fmt(base.controller.fa_hz, 4) << " Hz "
    << (ctx.configured_absorber ? "as configured" : "identified (eq. 8)")
    << ", beta from characterization"
    << (base.controller.tuner_enable ? ", self-tuner on from the design values" : "")
    << ", measured over " << fmt(opt.measure_s, 0) << " s after " << fmt(opt.settle_s, 0) << " s\n";
  const auto csv = ctx.out_dir / (name + ".csv");
  CsvWriter w(csv,
              {"fe_hz", "relative_att_db", "relative_att_rms_db", "absolute_att_db",
               "absolute_att_rms_db", "relative_current_peak_a", "absolute_current_peak_a"},
              {"Rig attenuation table: table acceleration at fe, passive (coil open) / active"});
  std::vector<std::vector<AttenuationPoint>> tables;
  bool ok = true;
  std::vector<double> limited_at;
  for (Measurement m : {Measurement::Relative, Measurement::Absolute}) {
    LoopSetup s = base;
    s.controller.measurement = m;
    ProgressBar bar(name + std::string(" ") + to_string(m), 3 * freqs.size(), ctx.progress);
    tables.push_back(attenuation_table(s, freqs, opt, [&](size_t d, size_t) { bar.update(d); }));
    bar.finish();
    const auto& tab = tables.back();
    t << "  " << to_string(m) << " measurement\n"
      << "    fe[Hz]  att@fe[dB]  attRMS[dB]  vs0cmd[dB]  |i|pk[A]  i_rms[A]  force[N]  stroke[mm] "
         " |V|pk[V]  P[W]  limited\n";
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const auto& p : tab) {
      const bool in_band = p.fe_hz >= 45.0 - 1e-9 && p.fe_hz <= 55.0 + 1e-9;
      const bool limited = p.active.limited_periods > 0;
      if (limited && std::find(limited_at.begin(), limited_at.end(), p.fe_hz) == limited_at.end())
        limited_at.push_back(p.fe_hz);
      if (in_band && (p.att_db < 60.0 || p.att_rms_db < 45.0 || p.active.i_peak > 1.0)) ok = false;
      t << "    " << fmt(p.fe_hz, 1) << "    " << fmt(p.att_db, 1) << "        "
        << fmt(p.att_rms_db, 1) << "        " << fmt(p.att_vs_zero_cmd_db, 1) << "        "
        << fmt(p.active.i_peak, 3) << "     " << fmt(p.active.i_rms, 3) << "     "
        << fmt(p.active.force_amp, 3) << "     " << fmt(p.active.stroke_amp * 1e3, 3) << "      "
        << fmt(p.active.voltage_peak, 2) << "      " << fmt(p.active.power_mean, 3) << "  "
        << (limited ? "yes" : "no") << "\n";
      rows.push_back(point_json(p));
    }
    r.summary[to_string(m)] = rows;
  }
  for (size_t i = 0; i < freqs.size(); ++i)
    w.row(freqs[i], tables[0][i].att_db, tables[0][i].att_rms_db, tables[1][i].att_db,
          tables[1][i].att_rms_db, tables[0][i].active.i_peak, tables[1][i].active.i_peak);
  w.commit();
  r.files.push_back(csv.string());
  PlotSpec spec;
  spec.title = "Rig attenuation at fe, window " + fmt(lo, 0) + "-" + fmt(hi, 0) + " Hz";
  spec.xlabel = "excitation frequency [Hz]";
  spec.panels = {{"",
                  "attenuation [dB]",
                  "",
                  false,
                  false,
                  {{"fe_hz", "relative_att_db", "relative, at fe", 1},
                   {"fe_hz", "absolute_att_db", "absolute, at fe", 1},
                   {"fe_hz", "relative_att_rms_db", "relative, total RMS", 1},
                   {"fe_hz", "absolute_att_rms_db", "absolute, total RMS", 1}}},
                 {"",
                  "peak current [A]",
                  "",
                  false,
                  false,
                  {{"fe_hz", "relative_current_peak_a", "relative", 1},
                   {"fe_hz", "absolute_current_peak_a", "absolute", 1}}}};
  add_plot(r, csv, ctx.out_dir / (name + ".png"), spec);
  t << "  targets in 45-55 Hz: >= 60 dB at fe, >= 45 dB RMS, |i| <= 1 A: "
    << (ok ? "met" : "NOT met") << "\n";
  std::sort(limited_at.begin(), limited_at.end());
  if (limited_at.empty()) {
    t << "  the " << fmt(base.controller.i_limit_a, 1)
      << " A current limit never binds in this window\n";
  } else {
    t << "  the " << fmt(base.controller.i_limit_a, 1) << " A current limit binds at";
    for (double f : limited_at) t << " " << fmt(f, 1);
    t << " Hz\n";
  }
  r.summary["targets_met"] = ok;
  r.summary["current_limit_binds_at_hz"] = limited_at;
  r.passed = ok;
  r.text = t.str();
  return r;
}

ScenarioResult run_beta_characterization(const ScenarioContext& ctx) {
  ScenarioResult r;
  r.name = "beta";
  const BetaCharacterization& bc = rig_beta_characterization(ctx);
  const auto csv = ctx.out_dir / "beta_characterization.csv";
  CsvWriter w(
      csv,
      {"fe_hz", "beta_found", "beta_fit", "minus_c2_plant", "beta_min_guard", "a1_at_beta_mps2"},
      {"Beta characterization (paper Fig. 19, eq. 9) on the simulated rig",
       "minus_c2_plant is the plant's truth, which the controller never sees"});
  std::ostringstream t;
  t << "Beta characterization on the rig (position feedback, secant search on the lock-in "
       "amplitude)\n"
    << "   fe[Hz]  beta found  beta fit  -c2(plant)  guard min  iterations\n";
  r.summary["points"] = nlohmann::ordered_json::array();
  double worst = 0;
  for (const auto& p : bc.points) {
    const double fit = polyval(bc.fit, p.fe_hz), truth = -ctx.cfg.rig.c2_at(p.fe_hz);
    worst = std::max(worst, std::abs(p.beta - truth));
    w.row(p.fe_hz, p.beta, fit, truth, p.beta_min, p.a1_amp);
    t << "   " << fmt(p.fe_hz, 1) << "   " << fmt(p.beta, 4) << "    " << fmt(fit, 4) << "   "
      << fmt(truth, 4) << "    " << fmt(p.beta_min, 3) << "    " << p.iterations << "\n";
    r.summary["points"].push_back({{"fe_hz", p.fe_hz},
                                   {"beta", p.beta},
                                   {"minus_c2_plant", truth},
                                   {"beta_min", p.beta_min},
                                   {"iterations", p.iterations}});
  }
  w.commit();
  r.files.push_back(csv.string());
  t << "  eq. 9 fit: beta(fe) =";
  r.summary["eq9_coefficients"] = nlohmann::ordered_json::array();
  for (int i = 0; i < bc.fit.coefficients.size(); ++i) {
    t << (i ? " + " : " ") << fmt(bc.fit.coefficients(i), 5)
      << (i ? " (fe-" + fmt(bc.fit.x0, 0) + ")" : "") << (i > 1 ? "^" + std::to_string(i) : "");
    r.summary["eq9_coefficients"].push_back(bc.fit.coefficients(i));
  }
  t << "\n  fit residual RMS " << fmt(bc.fit.residual_rms * 1e3, 3)
    << " mNs/m; largest |beta - (-c2)| " << fmt(worst * 1e3, 3) << " mNs/m\n";
  r.summary["max_error_vs_plant"] = worst;
  PlotSpec spec;
  spec.title = "Beta characterization (Fig. 19) and eq. 9 fit";
  spec.xlabel = "excitation frequency [Hz]";
  spec.ylabel = "beta [Ns/m]";
  spec.series = {{"fe_hz", "beta_found", "found", 1},
                 {"fe_hz", "beta_fit", "eq. 9 fit", 1},
                 {"fe_hz", "minus_c2_plant", "-c2(fe) of the plant", 1}};
  add_plot(r, csv, ctx.out_dir / "beta_characterization.png", spec);
  r.text = t.str();
  return r;
}

ScenarioResult run_engine_grid(const ScenarioContext& ctx) {
  ScenarioResult r;
  r.name = "engine";
  LoopSetup s = loop_setup(ctx.cfg, PlantKind::Engine);
  s.controller.beta_poly = characterized_engine_beta_poly(ctx);
  const double F = ctx.cfg.engine.force_amplitude;
  const std::vector<double> freqs = frequency_grid(47.0, 53.0, 0.5);
  const LinearPlant plant = engine_plant(ctx.cfg.engine);
  const int ix1 = plant.output_index("x1");
  // Exact steady state (sampled-data loop model); time-domain check at three
  // frequencies, started from the passive steady state and let settle 60 s:
  // the mounts leave the coupled modes decaying at only ~0.1-0.3 1/s.
  SteadyStateOptions opt;
  opt.threads = ctx.threads;
  opt.settle_s = 60.0;
  opt.measure_s = 4.0;
  const std::vector<double> check = {47.0, 50.0, 53.0};
  LoopSetup active = s;
  ProgressBar bar("engine grid code (time domain)", check.size(), ctx.progress);
  std::vector<SteadyStateMetrics> td(check.size());
  {
    std::atomic<size_t> next{0};
    auto work = [&] {
      for (size_t i; (i = next.fetch_add(1)) < check.size();)
        td[i] = measure_steady_state(active, check[i], opt);
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < ctx.threads; ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
  }
  bar.finish();
  const auto csv = ctx.out_dir / "engine_grid_code.csv";
  CsvWriter w(csv, {"fe_hz", "x1_passive_um", "x1_active_um", "force_amp_n", "beta"},
              {"Engine case displacement at fe, F = 1000 N, passive vs active (ideal force "
               "actuator, 20 us chain)",
               "exact steady state of the sampled loop; beta from the model characterization"});
  std::ostringstream t;
  t << "Engine grid-code case, 47-53 Hz, F = " << F << " N (limit 20 um), exact steady state\n"
    << "   fe[Hz]  passive[um]  active[um]  force[N]  beta[Ns/m]\n";
  bool ok = true;
  double worst = 0, fmax = 0;
  r.summary["points"] = nlohmann::ordered_json::array();
  for (double fe : freqs) {
    const SampledLoopModel m(s, fe);
    const double xp = F * std::abs(frequency_response(plant, 0, ix1, fe)) * 1e6;
    const double xa = F * std::abs(m.response("x1", fe)) * 1e6;
    // Actuator force: the command path's held input is the force itself.
    const double fa = F * std::abs(m.held_input_response(fe));
    const double beta = eq9_beta(s.controller, fe);
    worst = std::max(worst, xa);
    fmax = std::max(fmax, fa);
    ok = ok && xa < 1.0 && m.spectral_radius(fe) < 1.0;
    w.row(fe, xp, xa, fa, beta);
    t << "   " << fmt(fe, 1) << "    " << fmt(xp, 3) << "      " << fmt(xa, 4) << "     "
      << fmt(fa, 2) << "    " << fmt(beta, 3) << "\n";
    r.summary["points"].push_back({{"fe_hz", fe},
                                   {"x1_passive_um", xp},
                                   {"x1_active_um", xa},
                                   {"force_amp_n", fa},
                                   {"beta", beta}});
  }
  w.commit();
  r.files.push_back(csv.string());
  t << "  worst active displacement " << fmt(worst, 3)
    << " um (target < 1 um), largest actuator force " << fmt(fmax, 1)
    << " N\n  time-domain check (60 s settle, 4 s lock-in):";
  r.summary["time_domain"] = nlohmann::ordered_json::array();
  for (size_t i = 0; i < check.size(); ++i) {
    t << " " << fmt(check[i], 0) << " Hz " << fmt(td[i].x1_amp * 1e6, 3) << " um;";
    r.summary["time_domain"].push_back({{"fe_hz", check[i]},
                                        {"x1_active_um", td[i].x1_amp * 1e6},
                                        {"force_amp_n", td[i].force_amp}});
    ok = ok && td[i].x1_amp * 1e6 < 1.0;
  }
  t << "\n";
  r.summary["worst_active_um"] = worst;
  r.summary["max_force_n"] = fmax;
  r.passed = ok;
  PlotSpec spec;
  spec.title = "Engine grid-code case: case displacement at fe";
  spec.xlabel = "excitation frequency [Hz]";
  spec.ylabel = "|x1| [um]";
  spec.logy = true;
  spec.series = {{"fe_hz", "x1_passive_um", "passive absorber", 1},
                 {"fe_hz", "x1_active_um", "active", 1}};
  add_plot(r, csv, ctx.out_dir / "engine_grid_code.png", spec);
  r.text = t.str();
  return r;
}

}  // namespace atmd
