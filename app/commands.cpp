// SPDX-License-Identifier: Apache-2.0
#include "commands.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analysis/frf.hpp"
#include "analysis/frf_features.hpp"
#include "analysis/steady_state.hpp"
#include "app_support.hpp"
#include "config/project_config.hpp"
#include "host/float_compare.hpp"
#include "host/hls_controller_port.hpp"
#include "host/vector_scenarios.hpp"
#include "host/word_length_study.hpp"
#include "identification/damping_fit.hpp"
#include "identification/polyfit.hpp"
#include "identification/spring_identification.hpp"
#include "io/atomic_file.hpp"
#include "io/csv.hpp"
#include "io/errors.hpp"
#include "io/progress.hpp"
#include "scenarios/beta_source.hpp"
#include "scenarios/scenario.hpp"
#include "scenarios/scenario_impl.hpp"
#include "sim/closed_loop.hpp"

namespace atmd {

using ojson = nlohmann::ordered_json;

ScenarioContext make_context(const CommonOptions& c) {
  ScenarioContext ctx;
  if (!c.config.empty()) ctx.cfg = load_config(c.config);
  ctx.out_dir = c.out;
  std::error_code ec;
  std::filesystem::create_directories(ctx.out_dir, ec);
  if (ec) throw InputError(c.out + ": cannot create output folder: " + ec.message());
  ctx.progress = !c.json && !c.no_progress && ProgressBar::stderr_is_terminal();
  ctx.threads = c.threads;
  ctx.configured_absorber = c.configured_absorber;
  if (c.hls_core) {
    ctx.robustness_controller = [](const ControllerConfig& cfg) {
      return std::make_unique<atmd_hls::HlsControllerPort>(cfg);
    };
    ctx.robustness_controller_name = "HLS core (fixed point, its tuner)";
  }
  return ctx;
}

namespace {

ojson result_json(const ScenarioResult& r) {
  return {{"name", r.name}, {"passed", r.passed}, {"summary", r.summary}, {"files", r.files}};
}

}  // namespace

int report(const CommonOptions& c, const std::string& command,
           const std::vector<ScenarioResult>& rs, const std::filesystem::path& report_file) {
  bool ok = true;
  ojson doc = {{"command", command}, {"results", ojson::array()}};
  std::ostringstream text;
  for (const auto& r : rs) {
    ok = ok && r.passed;
    doc["results"].push_back(result_json(r));
    text << r.text << (r.passed ? "" : "  ** targets NOT met **\n") << "\n";
  }
  doc["passed"] = ok;
  if (!report_file.empty()) write_file_atomically(report_file, text.str());
  if (c.json)
    std::cout << doc.dump(2) << "\n";
  else
    std::cout << text.str();
  return ok ? 0 : 1;
}

namespace {

// The identification routines check their data but know no file: name it.
template <class Fit>
auto fit_from_file(const std::filesystem::path& file, Fit fit) {
  try {
    return fit();
  } catch (const InputError& e) {
    throw InputError(file.string() + ": " + e.what());
  }
}

const auto positive = [](double v) { return v > 0; };
const auto nonnegative = [](double v) { return v >= 0; };

}  // namespace

int run_scenarios(const CommonOptions& c, const std::vector<std::string>& names) {
  if (names.size() == 1 && names[0] == "list") {
    for (const auto& s : scenarios())
      std::printf("  %-18s %s%s\n", s.name.c_str(), s.description.c_str(),
                  s.in_demo ? "" : " [not in demo]");
    return 0;
  }
  std::vector<const ScenarioInfo*> todo;
  for (const auto& n : names) {
    if (n == "all") {
      for (const auto& s : scenarios()) todo.push_back(&s);
      continue;
    }
    const ScenarioInfo* s = find_scenario(n);
    if (!s) {
      std::string all;
      for (const auto& x : scenarios()) all += " " + x.name;
      throw InputError("unknown scenario '" + n + "' (known:" + all + ", all)");
    }
    todo.push_back(s);
  }
  const ScenarioContext ctx = make_context(c);
  std::vector<ScenarioResult> rs;
  for (const auto* s : todo) rs.push_back(s->run(ctx));
  return report(c, "scenario", rs);
}

namespace {

// The report as markdown: each result's text verbatim (its tables are
// aligned for a fixed-width font), the wall-clock tail left out so that a
// rerun on another machine changes only figures that the code changes.
std::string demo_markdown(const std::vector<ScenarioResult>& rs) {
  std::ostringstream o;
  for (const auto& r : rs) {
    if (r.name == "demo") continue;
    o << "\n### " << r.name << (r.passed ? "" : " (targets NOT met)") << "\n\n```text\n"
      << r.text << (r.text.empty() || r.text.back() == '\n' ? "" : "\n") << "```\n";
  }
  return o.str() + "\n";
}

}  // namespace

int run_demo(const CommonOptions& c, const std::string& update_doc) {
  // A missing or unmarked document fails now, not after the whole run.
  const std::string doc_text = update_doc.empty() ? "" : read_text_file(update_doc);
  if (!update_doc.empty()) (void)with_marked_block(doc_text, "demo", "", update_doc);
  const ScenarioContext ctx = make_context(c);
  std::vector<ScenarioResult> rs;
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& s : scenarios()) {
    if (!s.in_demo) continue;
    if (ctx.progress) std::fprintf(stderr, "[%s] %s\n", s.name.c_str(), s.description.c_str());
    rs.push_back(s.run(ctx));
  }
  if (ctx.progress) std::fprintf(stderr, "[hls] fixed-point core vs float, and in the loop\n");
  rs.push_back(hls_attenuation(ctx));
#ifdef ATMD_WITH_RTL
  if (ctx.progress) std::fprintf(stderr, "[rtl] Verilator regression and RTL in the loop\n");
  rs.push_back(rtl_regression_result(ctx, "ci", 0, 1, false, ""));
  // RTL in the loop at ~560 periods/s while the tuner works (Verilator, 800
  // clocks a period): three table points and a 20 s sweep keep it near a
  // quarter hour (the demo 27 min); `atmd rtl loop` runs the 21-point table
  // and the 60 s sweep.
  rs.push_back(rtl_loop_result(ctx, 20.0, 5.0));
  rs.push_back(rtl_resources_result());
#endif
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ScenarioResult tail;
  tail.name = "demo";
  tail.text = "All scenarios done in " + std::to_string(static_cast<int>(dt)) + " s; outputs in " +
              ctx.out_dir.string() + "/ (report.txt, CSV, PNG)\n";
  tail.summary["elapsed_s"] = dt;
  rs.push_back(tail);
  const std::string md = demo_markdown(rs);
  write_file_atomically(ctx.out_dir / "report.md", md);
  if (!update_doc.empty())
    write_file_atomically(update_doc, with_marked_block(doc_text, "demo", md, update_doc));
  return report(c, "demo", rs, ctx.out_dir / "report.txt");
}

int run_frf(const CommonOptions& c, const FrfOptions& o) {
  if (!(o.from_hz > 0 && o.to_hz > o.from_hz)) throw InputError("--from/--to: need 0 < from < to");
  const ScenarioContext ctx = make_context(c);
  LoopSetup s;
  s.boundary = ctx.cfg.boundary;
  if (o.plant == "rig") {
    s.kind = PlantKind::Rig;
    s.rig = ctx.cfg.rig;
    s.rig.coil_open = o.coil_open;
    s.controller = ctx.cfg.rig_controller;
  } else {
    s.kind = PlantKind::Engine;
    s.engine = ctx.cfg.engine;
    s.controller = ctx.cfg.engine_controller;
  }
  const LinearPlant p0 = loop_plant(s, 50.0);
  const std::vector<std::string> outs = {"x1", "x2", "a1", "a2"};
  std::optional<SampledLoopModel> loop;
  if (o.controlled_hz > 0) loop.emplace(s, o.controlled_hz);
  auto h = [&](const std::string& out, double f) {
    return loop ? loop->response(out, f)
                : frequency_response(loop_plant(s, f), 0, p0.output_index(out), f);
  };
  const std::string tag = o.plant + (o.controlled_hz > 0 ? "_controlled" : "_passive");
  const auto csv = ctx.out_dir / ("frf_" + tag + ".csv");
  CsvWriter w(csv,
              {"f_hz", "x1_mag", "x1_phase_deg", "x2_mag", "x2_phase_deg", "a1_mag", "a2_mag",
               "transmissibility"},
              {"Exact FRF per unit excitation (" +
               std::string(o.plant == "rig" ? "Vs [V]" : "F [N]") + "), " + tag});
  for (int k = 0; k < o.points; ++k) {
    const double f = o.from_hz + (o.to_hz - o.from_hz) * k / (o.points - 1);
    const auto x1 = h("x1", f), x2 = h("x2", f);
    w.row(f, std::abs(x1), std::arg(x1) * 180 / M_PI, std::abs(x2), std::arg(x2) * 180 / M_PI,
          std::abs(h("a1", f)), std::abs(h("a2", f)), std::abs(x2 / x1));
  }
  w.commit();
  const FrfFeatures feat =
      find_frf_features([&](double f) { return std::abs(h("x1", f)); }, o.from_hz, o.to_hz, 1000);
  ScenarioResult r;
  r.name = "frf_" + tag;
  r.files = {csv.string()};
  std::ostringstream t;
  t << "FRF " << tag << ": x1 peaks";
  r.summary["peaks_hz"] = ojson::array();
  r.summary["notches_hz"] = ojson::array();
  for (const auto& pk : feat.peaks) {
    t << " " << pk.f_hz;
    r.summary["peaks_hz"].push_back(pk.f_hz);
  }
  t << " Hz; notches";
  for (const auto& n : feat.notches) {
    t << " " << n.f_hz;
    r.summary["notches_hz"].push_back(n.f_hz);
  }
  t << " Hz\n  written " << csv.string() << "\n";
  r.text = t.str();
  return report(c, "frf", {r});
}

int run_identify_spring(const CommonOptions& c, const IdentifyOptions& o) {
  const CsvTable t = read_csv(o.csv, {"added_mass_kg", "frequency_hz"});
  t.check_column("added_mass_kg", nonnegative, "must be >= 0 kg");
  t.check_column("frequency_hz", positive, "must be > 0 Hz");
  const SpringIdentification s = fit_from_file(
      o.csv, [&] { return identify_spring(t.column("added_mass_kg"), t.column("frequency_hz")); });
  const double add = mass_to_add(s.stiffness, s.dynamic_mass, o.target_hz);
  ScenarioResult r;
  r.name = "identify_spring";
  std::ostringstream x;
  x << "Spring identification (eq. 8, Nelder-Mead) from " << t.rows() << " added masses\n"
    << "  stiffness k = " << s.stiffness << " N/m\n  dynamic mass m = " << s.dynamic_mass << " kg\n"
    << "  bare resonance " << std::sqrt(s.stiffness / s.dynamic_mass) / (2 * M_PI)
    << " Hz, residual RMS " << s.residual_rms_hz * 1e3 << " mHz, " << s.iterations
    << " iterations\n"
    << "  mass to add for " << o.target_hz << " Hz tuning: " << add << " kg\n";
  r.text = x.str();
  r.summary = {{"stiffness_n_per_m", s.stiffness},
               {"dynamic_mass_kg", s.dynamic_mass},
               {"residual_rms_hz", s.residual_rms_hz},
               {"converged", s.converged},
               {"mass_to_add_kg", add},
               {"target_hz", o.target_hz}};
  r.passed = s.converged;
  return report(c, "identify spring", {r});
}

int run_identify_damping(const CommonOptions& c, const IdentifyOptions& o) {
  if (!(std::isfinite(o.mass) && o.mass > 0)) throw InputError("--mass: must be > 0 kg");
  if (!(std::isfinite(o.stiffness) && o.stiffness >= 0))
    throw InputError("--stiffness: must be > 0 N/m (omit it to fit the stiffness)");
  const CsvTable t = read_csv(o.csv, {"frequency_hz", "transmissibility"});
  std::vector<double> phase;
  if (t.has_column("phase_rad")) phase = t.column("phase_rad");
  t.check_column("frequency_hz", positive, "must be > 0 Hz");
  t.check_column("transmissibility", positive, "must be > 0 (a linear ratio, not dB)");
  const DampingFit d = fit_from_file(o.csv, [&] {
    return o.stiffness > 0 ? fit_damping(o.stiffness, o.mass, t.column("frequency_hz"),
                                         t.column("transmissibility"), phase)
                           : fit_damping_and_stiffness(o.mass, t.column("frequency_hz"),
                                                       t.column("transmissibility"), phase);
  });
  ScenarioResult r;
  r.name = "identify_damping";
  std::ostringstream x;
  x << "Damping reverse fit of the transmissibility (" << t.rows() << " points"
    << (phase.empty() ? "" : ", with phase") << ")\n  damping c = " << d.damping
    << " Ns/m\n  stiffness k = " << d.stiffness << " N/m"
    << (o.stiffness > 0 ? " (given)" : " (fitted)") << "\n  residual RMS " << d.residual_rms_db
    << " dB\n";
  r.text = x.str();
  r.summary = {{"damping_ns_per_m", d.damping},
               {"stiffness_n_per_m", d.stiffness},
               {"residual_rms_db", d.residual_rms_db}};
  return report(c, "identify damping", {r});
}

int run_identify_beta(const CommonOptions& c, const IdentifyOptions& o) {
  const CsvTable t = read_csv(o.csv, {"fe_hz", "beta"});
  t.check_column("fe_hz", positive, "must be > 0 Hz");
  const PolyFit p =
      fit_from_file(o.csv, [&] { return polyfit(t.column("fe_hz"), t.column("beta"), o.degree); });
  ScenarioResult r;
  r.name = "identify_beta";
  std::ostringstream x;
  x << "eq. 9 fit of beta(fe), degree " << o.degree << ", centered at 50 Hz\n  \"beta_poly\": [";
  ojson coeffs = ojson::array();
  for (int i = 0; i < p.coefficients.size(); ++i) {
    x << (i ? ", " : "") << p.coefficients(i);
    coeffs.push_back(p.coefficients(i));
  }
  x << "]  (paste into rig_controller)\n  residual RMS " << p.residual_rms << " Ns/m, max "
    << p.residual_max << " Ns/m\n";
  r.text = x.str();
  r.summary = {
      {"beta_poly", coeffs}, {"beta_poly_center_hz", 50.0}, {"residual_rms", p.residual_rms}};
  return report(c, "identify beta-fit", {r});
}

int run_config(bool print_default, const std::string& check_file) {
  if (!check_file.empty()) {
    load_config(check_file);
    std::printf("%s: valid\n", check_file.c_str());
    return 0;
  }
  if (print_default || check_file.empty()) std::cout << commented_config(ProjectConfig{});
  return 0;
}

int run_bench(const CommonOptions& c, int repeats) {
  const ScenarioContext ctx = make_context(c);
  LoopSetup s = loop_setup(ctx.cfg, PlantKind::Rig);
  s.fe_of_t = [](double t) { return 40.0 + 20.0 * t / 60.0; };
  const long n = std::lround(60.0 / s.controller.Ts);
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  // 1. The golden model's closed loop (plant + float controller).
  std::vector<double> t_loop, t_hls;
  double sink = 0;
  std::vector<atmd_hls::CoreInputs> inputs;
  inputs.reserve(static_cast<size_t>(n));
  for (int r = 0; r < repeats; ++r) {
    ClosedLoop loop(s, std::make_unique<FloatControllerPort>(s.controller));
    const bool record = inputs.empty();
    const auto t0 = std::chrono::steady_clock::now();
    for (long k = 0; k < n; ++k) {
      const LoopSample& x = loop.step();
      sink += x.a1;
      if (record) inputs.push_back({x.in.accel_table, x.in.accel_absorber, x.in.reference, false});
    }
    t_loop.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  // 2. The HLS core alone on the same 3 million periods of ADC inputs,
  //    interleaved with the loop runs' machine state (same process, same load).
  for (int r = 0; r < repeats; ++r) {
    atmd_hls::HlsControllerPort core(s.controller);
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& in : inputs) {
      core.step_core(in);
      sink += core.outputs().dac;
    }
    t_hls.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  const double ml = median(t_loop), mh = median(t_hls);
  ScenarioResult r;
  r.name = "bench";
  std::ostringstream x;
  x << "Benchmark, 60 s Fig. 20 sweep = " << n << " control periods, median of " << repeats << "\n"
    << "  golden model closed loop (rig + float controller): " << ml << " s = " << n / ml / 1e6
    << " M periods/s (target: < 5 s)\n"
    << "  HLS core alone (C model, same ADC inputs):         " << mh << " s = " << n / mh / 1e6
    << " M periods/s (target: >= 10 M/s)\n"
    << "  ratio loop / core: " << ml / mh << "\n";
  r.text = x.str();
  r.summary = {{"periods", n},       {"loop_median_s", ml},         {"loop_periods_per_s", n / ml},
               {"hls_median_s", mh}, {"hls_periods_per_s", n / mh}, {"checksum", sink}};
  r.passed = ml < 5.0 && n / mh >= 10e6;
  return report(c, "bench", {r});
}

ScenarioResult hls_attenuation(const ScenarioContext& ctx) {
  ScenarioResult r;
  r.name = "hls";
  LoopSetup s = loop_setup(ctx.cfg, PlantKind::Rig);
  s.controller = rig_commissioned_controller(ctx);
  // The fixed-point budget is the fast path's, with the gains fixed: with the
  // tuner on, an update that one model makes a period before the other, or a
  // quantum apart, is a step in both DAC codes (the tuners' agreement is
  // tests/hls_tuner_core_test.cpp's). The tuner-on table then shows the core
  // converged as the float controller.
  LoopSetup fixed = s;
  fixed.controller.tuner_enable = false;
  std::ostringstream t;
  t << "HLS core (fixed point) vs float controller\n";
  // Bit accuracy on the Fig. 20 sweep, same ADC inputs.
  LoopSetup sw = fixed;
  sw.fe_of_t = [](double tt) { return 40.0 + 20.0 * std::min(tt, 60.0) / 60.0; };
  r.summary["bit_accuracy"] = ojson::array();
  for (Measurement m : {Measurement::Relative, Measurement::Absolute}) {
    sw.controller.measurement = m;
    const atmd_hls::CompareStats st = atmd_hls::compare_with_float(sw, 60.0);
    t << "  Fig. 20 sweep, tuner off, " << to_string(m) << ": " << st.periods
      << " periods, DAC error RMS " << st.dac_err_rms << " LSB, peak " << st.dac_err_peak
      << " LSB (active), frequency error peak " << st.fe_err_peak << " Hz, math/overflow flags "
      << st.math_errors + st.saturations << "\n";
    r.summary["bit_accuracy"].push_back({{"measurement", to_string(m)},
                                         {"periods", st.periods},
                                         {"dac_err_rms_lsb", st.dac_err_rms},
                                         {"dac_err_peak_lsb", st.dac_err_peak},
                                         {"fe_err_peak_hz", st.fe_err_peak},
                                         {"flags", st.math_errors + st.saturations}});
    r.passed = r.passed && st.dac_err_rms <= 0.5 && st.dac_err_peak <= 2 &&
               st.fe_err_peak <= 1e-4 && st.math_errors + st.saturations == 0;
  }
  // Closed loop with the core in the loop: tuner off (the budget: within 0.3
  // dB of the float) and on (converged: >= 60 dB, as the float).
  const std::vector<double> freqs = frequency_grid(45.0, 55.0, 0.5);
  struct Tables {
    std::vector<std::vector<AttenuationPoint>> hls, flt;
  };
  auto run_tables = [&](const LoopSetup& base, const SteadyStateOptions& opt, const char* what) {
    Tables tb;
    for (Measurement m : {Measurement::Relative, Measurement::Absolute}) {
      LoopSetup a = base;
      a.controller.measurement = m;
      ProgressBar bar(std::string("hls closed loop, ") + what + ", " + to_string(m),
                      6 * freqs.size(), ctx.progress);
      tb.hls.push_back(attenuation_table(
          a, freqs, opt, [&](size_t d, size_t) { bar.update(d); },
          [](const ControllerConfig& cc) {
            return std::make_unique<atmd_hls::HlsControllerPort>(cc);
          }));
      tb.flt.push_back(attenuation_table(
          a, freqs, opt, [&](size_t d, size_t) { bar.update(3 * freqs.size() + d); }));
      bar.finish();
    }
    return tb;
  };
  const SteadyStateOptions off_opt = converged_options(fixed.controller, ctx.threads);
  const SteadyStateOptions on_opt = converged_options(s.controller, ctx.threads);
  const Tables off = run_tables(fixed, off_opt, "tuner off");
  const Tables on = s.controller.tuner_enable ? run_tables(s, on_opt, "tuner on") : off;
  t << "  closed loop, attenuation at fe [dB], HLS / float: tuner off after " << off_opt.settle_s
    << " s, tuner on after " << on_opt.settle_s << " s"
    << (s.controller.tuner_enable ? "" : " (the configuration has it off: the same runs)")
    << "\n       fe   relative off      absolute off      relative on       absolute on\n";
  r.summary["closed_loop"] = ojson::array();
  double worst_diff = 0, worst_on = 1e9, worst_on_float = 1e9, worst_diff_on = 0;
  for (size_t i = 0; i < freqs.size(); ++i) {
    char line[200];
    std::snprintf(
        line, sizeof line,
        "    %5.1f   %5.1f / %5.1f     %5.1f / %5.1f     %5.1f / %5.1f     %5.1f / %5.1f\n",
        freqs[i], off.hls[0][i].att_db, off.flt[0][i].att_db, off.hls[1][i].att_db,
        off.flt[1][i].att_db, on.hls[0][i].att_db, on.flt[0][i].att_db, on.hls[1][i].att_db,
        on.flt[1][i].att_db);
    t << line;
    for (size_t m = 0; m < 2; ++m) {
      worst_diff = std::max(worst_diff, std::abs(off.hls[m][i].att_db - off.flt[m][i].att_db));
      worst_diff_on = std::max(worst_diff_on, std::abs(on.hls[m][i].att_db - on.flt[m][i].att_db));
      worst_on = std::min(worst_on, on.hls[m][i].att_db);
      worst_on_float = std::min(worst_on_float, on.flt[m][i].att_db);
    }
    r.summary["closed_loop"].push_back({{"fe_hz", freqs[i]},
                                        {"relative_off_hls_db", off.hls[0][i].att_db},
                                        {"relative_off_float_db", off.flt[0][i].att_db},
                                        {"absolute_off_hls_db", off.hls[1][i].att_db},
                                        {"absolute_off_float_db", off.flt[1][i].att_db},
                                        {"relative_on_hls_db", on.hls[0][i].att_db},
                                        {"relative_on_float_db", on.flt[0][i].att_db},
                                        {"absolute_on_hls_db", on.hls[1][i].att_db},
                                        {"absolute_on_float_db", on.flt[1][i].att_db}});
  }
  t << "  tuner off: largest |HLS - float| " << worst_diff << " dB (target <= 0.3)\n"
    << "  tuner on: worst HLS attenuation " << worst_on << " dB (target >= 60; float "
    << worst_on_float << " dB), largest |HLS - float| " << worst_diff_on
    << " dB (above 60 dB the residual is where each tuner's noise gate stops it)\n";
  r.summary["worst_diff_off_db"] = worst_diff;
  r.summary["worst_hls_on_db"] = worst_on;
  r.summary["worst_float_on_db"] = worst_on_float;
  r.summary["worst_diff_on_db"] = worst_diff_on;
  r.passed = r.passed && worst_on >= 60.0 && worst_diff <= 0.3;
  r.text = t.str();
  return r;
}

int run_hls_attenuation(const CommonOptions& c) {
  const ScenarioContext ctx = make_context(c);
  return report(c, "hls", {hls_attenuation(ctx)});
}

int run_vectors(const CommonOptions& c, const std::string& action,
                const std::vector<std::string>& args, std::uint64_t seed, long periods) {
  if (action == "list") {
    for (const auto& v : atmd_hls::vector_scenarios())
      std::printf("  %-16s %8ld periods  %s\n", v.name.c_str(), v.default_periods,
                  v.description.c_str());
    return 0;
  }
  if (action == "generate") {
    if (args.empty()) throw InputError("vectors generate: name at least one scenario (or 'all')");
    std::vector<std::string> names;
    for (const auto& a : args) {
      if (a == "all")
        for (const auto& v : atmd_hls::vector_scenarios()) names.push_back(v.name);
      else
        names.push_back(a);
    }
    // Every name is checked before the first file is written: a typo in the
    // last name must not leave the earlier sets behind as if the run had worked.
    for (const auto& n : names) {
      const auto& all = atmd_hls::vector_scenarios();
      if (std::none_of(all.begin(), all.end(), [&](const auto& v) { return v.name == n; })) {
        std::string known;
        for (const auto& v : all) known += " " + v.name;
        throw InputError("vectors generate: unknown scenario '" + n + "' (known:" + known +
                         ", all)");
      }
    }
    const ScenarioContext ctx = make_context(c);
    ScenarioResult r;
    r.name = "vectors";
    std::ostringstream t;
    r.summary["files"] = ojson::array();
    for (const auto& n : names) {
      long total = periods;
      for (const auto& v : atmd_hls::vector_scenarios())
        if (v.name == n && total <= 0) total = v.default_periods;
      ProgressBar bar("vectors " + n, static_cast<std::uint64_t>(std::max(total, 1L)),
                      ctx.progress);
      const atmd_hls::VectorSet set = atmd_hls::generate_vectors(
          n, seed, periods, [&](long d, long) { bar.update(static_cast<std::uint64_t>(d)); });
      bar.finish();
      const auto path = ctx.out_dir / (n + ".csv");
      atmd_hls::write_vectors(path, set);
      t << "  " << path.string() << ": " << set.rows.size() << " periods, seed " << seed << "\n";
      r.files.push_back(path.string());
      r.summary["files"].push_back({{"path", path.string()}, {"periods", set.rows.size()}});
    }
    r.text = "Vector sets (format atmd-vectors " + std::to_string(atmd_hls::kVectorFormatVersion) +
             ")\n" + t.str();
    return report(c, "vectors generate", {r});
  }
  if (action == "check") {
    if (args.empty()) throw InputError("vectors check: name at least one vector file");
    ScenarioResult r;
    r.name = "vectors_check";
    std::ostringstream t;
    long total = 0;
    for (const auto& f : args) {
      const atmd_hls::VectorSet set = atmd_hls::read_vectors(f);
      const auto mm = atmd_hls::replay_hls(set);
      total += static_cast<long>(set.rows.size());
      if (mm) {
        r.passed = false;
        t << "  " << f << ": MISMATCH at period " << mm->period << ", signal '" << mm->signal
          << "': expected " << mm->expected << ", got " << mm->actual << "\n";
        r.summary["mismatch"] = {{"file", f},
                                 {"period", mm->period},
                                 {"signal", mm->signal},
                                 {"expected", mm->expected},
                                 {"actual", mm->actual}};
      } else {
        t << "  " << f << ": " << set.rows.size() << " periods, 0 mismatches\n";
      }
    }
    r.summary["periods"] = total;
    r.text = "HLS model replayed against vector files\n" + t.str();
    return report(c, "vectors check", {r});
  }
  throw InputError("vectors: unknown action '" + action + "' (list, generate, check)");
}

int run_hls_study(const CommonOptions& c) {
  const ScenarioContext ctx = make_context(c);
  LoopSetup s = loop_setup(ctx.cfg, PlantKind::Rig);
  // The perfect model on purpose (the configured k2, fa and the plant's c2 as
  // eq. 9): the study isolates what the formats cost in attenuation (80-100
  // dB), which an identified model's ~40 dB cap (`atmd scenario attenuation`)
  // would hide.
  s.controller.beta_poly = {-7.0, -0.3};
  const auto rows = atmd_hls::word_length_study(s, ctx.threads);
  ScenarioResult r;
  r.name = "hls_word_length_study";
  std::ostringstream x;
  x << "Word-length study of the HLS core: DAC error vs the float chain (same ADC inputs,\n"
    << "45 Hz steady state and 45->55 Hz steps, 22 s) and closed-loop attenuation at fe\n"
    << "  variant     DAC rms[LSB]  peak  math  att45[dB] att50[dB] att55[dB]  formats\n";
  r.summary["rows"] = ojson::array();
  for (const auto& row : rows) {
    char line[256];
    std::snprintf(line, sizeof line, "  %-10s  %10.4f  %5d  %4ld  %8.1f  %8.1f  %8.1f   ",
                  row.name.c_str(), row.dac_rms_lsb, row.dac_peak_lsb, row.math_errors,
                  row.att_45_db, row.att_50_db, row.att_55_db);
    x << line << row.formats << "\n";
    r.summary["rows"].push_back({{"variant", row.name},
                                 {"formats", row.formats},
                                 {"dac_rms_lsb", row.dac_rms_lsb},
                                 {"dac_peak_lsb", row.dac_peak_lsb},
                                 {"math_errors", row.math_errors},
                                 {"att_45_db", row.att_45_db},
                                 {"att_50_db", row.att_50_db},
                                 {"att_55_db", row.att_55_db}});
  }
  r.text = x.str();
  return report(c, "hls-study", {r});
}

}  // namespace atmd
