// SPDX-License-Identifier: Apache-2.0
// Time-domain scenarios: paper Figs. 14/15 (stepped excitation) and Fig. 20
// (linear sweep, relative and absolute measurement).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "analysis/sine_fit.hpp"
#include "io/csv.hpp"
#include "io/progress.hpp"
#include "scenarios/beta_source.hpp"
#include "scenarios/scenario_impl.hpp"
#include "sim/closed_loop.hpp"

namespace atmd {

namespace {

constexpr int kLogStride = 25;    // CSV rows at 2 kHz: 36 per period at 55 Hz
constexpr double kBlockS = 0.02;  // envelope blocks for settling and sweep plots

std::unique_ptr<ClosedLoop> make_loop(const LoopSetup& s) {
  return std::make_unique<ClosedLoop>(s, std::make_unique<FloatControllerPort>(s.controller));
}

}  // namespace

ScenarioResult run_stepped(const ScenarioContext& ctx, Feedback fb) {
  ScenarioResult r;
  const bool pos = fb == Feedback::Position;
  r.name = pos ? "fig14" : "fig15";
  LoopSetup act = loop_setup(ctx.cfg, PlantKind::Rig);
  act.controller = rig_commissioned_controller(ctx);
  act.controller.feedback = fb;
  const double step_s = 5.0, duration = 60.0;
  act.fe_of_t = [=](double t) { return 45.0 + std::min(std::floor(t / step_s), 10.0); };
  LoopSetup pas = act;
  pas.control = false;
  pas.rig.coil_open = true;
  auto la = make_loop(act), lp = make_loop(pas);
  const double Ts = act.controller.Ts;
  const long n = std::lround(duration / Ts), per_step = std::lround(step_s / Ts);
  const long block = std::lround(kBlockS / Ts);
  const auto csv = ctx.out_dir / (r.name + "_stepped_time.csv");
  CsvWriter w(csv,
              {"t_s", "fe_hz", "a1_passive", "a1_active", "force_n", "stroke_m", "voltage_v",
               "current_a", "power_w", "fe_measured_hz", "ramp"},
              {std::string("Rig, excitation stepped 45->55 Hz every 5 s, ") +
                   (pos ? "position" : "acceleration") + " + velocity feedback (paper Fig. " +
                   (pos ? "14" : "15") + ")",
               "a1 [m/s^2] true table acceleration; control active vs passive TMD (coil open)"});
  struct Segment {
    SineFit pas, act, force, stroke;
    double i_peak = 0, v_peak = 0, p_sum = 0;
    long p_n = 0;
    std::vector<double> block_att;  // per block: passive_ref / active amplitude, filled later
    std::vector<double> block_amp;
  };
  std::vector<Segment> seg(12);
  SineFit blk;
  ProgressBar bar(r.name, static_cast<std::uint64_t>(n), ctx.progress);
  for (long k = 0; k < n; ++k) {
    const LoopSample& a = la->step();
    const LoopSample& p = lp->step();
    const long si = std::min(k / per_step, 11L), in_seg = k - si * per_step;
    Segment& sg = seg[static_cast<size_t>(si)];
    if (in_seg >= per_step - std::lround(2.0 / Ts)) {  // last 2 s: steady state
      sg.pas.add(p.phase, p.a1);
      sg.act.add(a.phase, a.a1);
      sg.force.add(a.phase, a.force);
      sg.stroke.add(a.phase, a.x_rel);
      sg.i_peak = std::max(sg.i_peak, std::abs(a.current));
      sg.v_peak = std::max(sg.v_peak, std::abs(a.voltage));
      sg.p_sum += a.power;
      ++sg.p_n;
    }
    blk.add(a.phase, a.a1);
    if ((in_seg + 1) % block == 0) {
      sg.block_amp.push_back(std::abs(blk.amplitude()));
      blk.clear();
    }
    if (k % kLogStride == 0)
      w.row(a.t, a.fe, p.a1, a.a1, a.force, a.x_rel, a.voltage, a.current, a.power,
            a.out.trace.fe_hz, a.out.trace.out.ramp);
    bar.update(static_cast<std::uint64_t>(k));
  }
  bar.finish();
  w.commit();
  r.files.push_back(csv.string());
  PlotSpec spec;
  spec.title = std::string("Fig. ") + (pos ? "14" : "15") + ": stepped excitation, " +
               (pos ? "position" : "acceleration") + " + velocity feedback";
  spec.xlabel = "time [s]";
  spec.stride = 4;
  spec.panels = {{"",
                  "table accel [m/s^2]",
                  "",
                  false,
                  false,
                  {{"t_s", "a1_passive", "control off", 1}, {"t_s", "a1_active", "control on", 1}}},
                 {"", "force [N]", "", false, false, {{"t_s", "force_n", "actuator force", 1}}},
                 {"", "stroke [m]", "", false, false, {{"t_s", "stroke_m", "x2 - x1", 1}}},
                 {"", "voltage [V]", "", false, false, {{"t_s", "voltage_v", "VCM voltage", 1}}},
                 {"", "current [A]", "", false, false, {{"t_s", "current_a", "VCM current", 1}}},
                 {"", "power [W]", "", false, false, {{"t_s", "power_w", "VCM power", 1}}}};
  add_plot(r, csv, ctx.out_dir / (r.name + "_stepped_time.png"), spec);

  std::ostringstream t;
  t << "Fig. " << (pos ? "14" : "15") << " rig, stepped 45->55 Hz, "
    << (pos ? "position" : "acceleration")
    << " + velocity feedback (steady state = last 2 s of each step)\n"
    << "   fe[Hz]  passive[m/s2]  active[m/s2]  att[dB]  40dB-after[s]  force[N]  stroke[mm]  "
       "|V|pk  |i|pk[A]  P[W]\n";
  r.summary["steps"] = nlohmann::ordered_json::array();
  double worst_settle = 0;
  for (size_t si = 0; si < 11; ++si) {
    Segment& sg = seg[si];
    const double fe = 45.0 + static_cast<double>(si);
    const double ap = std::abs(sg.pas.amplitude()), aa = std::abs(sg.act.amplitude());
    // 40 dB reached: end of the first block after which every block stays 40 dB under passive.
    double settle = -1;
    for (size_t b = sg.block_amp.size(); b-- > 0;) {
      if (sg.block_amp[b] > ap / 100.0) {
        settle = (static_cast<double>(b) + 1.0) * kBlockS;
        break;
      }
      settle = 0;
    }
    if (settle >= step_s - 1e-9) settle = -1;  // never reached
    if (si > 0) worst_settle = settle < 0 ? 1e9 : std::max(worst_settle, settle);
    const double att = 20 * std::log10(ap / aa);
    t << "   " << fmt(fe, 1) << "    " << fmt(ap, 4) << "        " << fmt(aa, 6) << "     "
      << fmt(att, 1) << "     " << (settle < 0 ? std::string("never") : fmt(settle, 2))
      << "         " << fmt(std::abs(sg.force.amplitude()), 3) << "    "
      << fmt(std::abs(sg.stroke.amplitude()) * 1e3, 3) << "     " << fmt(sg.v_peak, 2) << "   "
      << fmt(sg.i_peak, 3) << "    " << fmt(sg.p_sum / static_cast<double>(std::max(1L, sg.p_n)), 3)
      << "\n";
    r.summary["steps"].push_back(
        {{"fe_hz", fe},
         {"passive_mps2", ap},
         {"active_mps2", aa},
         {"attenuation_db", att},
         {"time_to_40db_s", settle},
         {"force_amp_n", std::abs(sg.force.amplitude())},
         {"stroke_amp_m", std::abs(sg.stroke.amplitude())},
         {"voltage_peak_v", sg.v_peak},
         {"current_peak_a", sg.i_peak},
         {"power_mean_w", sg.p_sum / static_cast<double>(std::max(1L, sg.p_n))}});
  }
  t << "  slowest step to 40 dB: "
    << (worst_settle > 1e8 ? std::string("never") : fmt(worst_settle, 2) + " s")
    << " (first segment is start-up, not a step)\n";
  r.summary["worst_step_time_to_40db_s"] = worst_settle;
  r.passed = worst_settle <= 1.0;
  r.text = t.str();
  return r;
}

ScenarioResult run_fig20(const ScenarioContext& ctx) {
  ScenarioResult r;
  r.name = "fig20";
  LoopSetup rel = loop_setup(ctx.cfg, PlantKind::Rig);
  rel.controller = rig_commissioned_controller(ctx);
  rel.controller.measurement = Measurement::Relative;
  const double f0 = 40.0, f1 = 60.0, duration = 60.0;
  rel.fe_of_t = [=](double t) { return f0 + (f1 - f0) * std::min(t, duration) / duration; };
  LoopSetup abs_ = rel;
  abs_.controller.measurement = Measurement::Absolute;
  LoopSetup pas = rel;
  pas.control = false;
  pas.rig.coil_open = true;
  auto lr = make_loop(rel), la = make_loop(abs_), lp = make_loop(pas);
  const double Ts = rel.controller.Ts;
  const long n = std::lround(duration / Ts), block = std::lround(kBlockS / Ts);
  const auto csv = ctx.out_dir / "fig20_sweep_time.csv";
  const auto csv_f = ctx.out_dir / "fig20_sweep_amplitude.csv";
  CsvWriter w(
      csv,
      {"t_s", "fe_hz", "a1_passive", "a1_relative", "a1_absolute", "current_relative_a",
       "current_absolute_a"},
      {"Rig, linear sweep 40->60 Hz in 60 s, control active in the window only (paper Fig. 20)"});
  CsvWriter wf(
      csv_f, {"fe_hz", "passive_mps2", "relative_mps2", "absolute_mps2"},
      {"Table acceleration amplitude at the instantaneous excitation frequency, 20 ms blocks"});
  SineFit bp, br, ba;
  struct Band {
    double min_att = 1e9, sum_att = 0;
    long n = 0;
  } in_rel, in_abs;
  double i_peak = 0;
  ProgressBar bar("fig20", static_cast<std::uint64_t>(n), ctx.progress);
  for (long k = 0; k < n; ++k) {
    const LoopSample& p = lp->step();
    const LoopSample& x = lr->step();
    const LoopSample& y = la->step();
    bp.add(p.phase, p.a1);
    br.add(x.phase, x.a1);
    ba.add(y.phase, y.a1);
    i_peak = std::max({i_peak, std::abs(x.current), std::abs(y.current)});
    if ((k + 1) % block == 0) {
      const double fe =
          rel.fe_of_t((static_cast<double>(k) + 0.5 - 0.5 * static_cast<double>(block)) * Ts);
      const double ap = std::abs(bp.amplitude()), ar = std::abs(br.amplitude()),
                   aa = std::abs(ba.amplitude());
      wf.row(fe, ap, ar, aa);
      if (fe >= 45.5 && fe <= 54.5) {
        const double dr = 20 * std::log10(ap / ar), da = 20 * std::log10(ap / aa);
        in_rel.min_att = std::min(in_rel.min_att, dr);
        in_rel.sum_att += dr;
        ++in_rel.n;
        in_abs.min_att = std::min(in_abs.min_att, da);
        in_abs.sum_att += da;
        ++in_abs.n;
      }
      bp.clear();
      br.clear();
      ba.clear();
    }
    if (k % kLogStride == 0) w.row(x.t, x.fe, p.a1, x.a1, y.a1, x.current, y.current);
    bar.update(static_cast<std::uint64_t>(k));
  }
  bar.finish();
  w.commit();
  wf.commit();
  r.files = {csv.string(), csv_f.string()};
  PlotSpec st;
  st.title = "Fig. 20: sweep 40->60 Hz, table acceleration";
  st.xlabel = "time [s]";
  st.stride = 4;
  st.panels = {{"", "passive [m/s^2]", "", false, false, {{"t_s", "a1_passive", "passive TMD", 1}}},
               {"",
                "relative [m/s^2]",
                "",
                false,
                false,
                {{"t_s", "a1_relative", "relative measurement", 1}}},
               {"",
                "absolute [m/s^2]",
                "",
                false,
                false,
                {{"t_s", "a1_absolute", "absolute measurement", 1}}}};
  add_plot(r, csv, ctx.out_dir / "fig20_sweep_time.png", st);
  PlotSpec sf;
  sf.title = "Fig. 20: table acceleration at the excitation frequency";
  sf.xlabel = "excitation frequency [Hz]";
  sf.ylabel = "amplitude [m/s^2]";
  sf.logy = true;
  sf.series = {{"fe_hz", "passive_mps2", "passive TMD", 1},
               {"fe_hz", "relative_mps2", "relative", 1},
               {"fe_hz", "absolute_mps2", "absolute", 1}};
  add_plot(r, csv_f, ctx.out_dir / "fig20_sweep_amplitude.png", sf);
  std::ostringstream t;
  t << "Fig. 20 rig sweep 40->60 Hz in 60 s (0.33 Hz/s), control window "
    << fmt(rel.controller.window_lo_hz, 1) << "-" << fmt(rel.controller.window_hi_hz, 1) << " Hz\n"
    << "  attenuation while sweeping, 45.5-54.5 Hz (20 ms blocks): relative min "
    << fmt(in_rel.min_att, 1) << " dB, mean " << fmt(in_rel.sum_att / std::max(1L, in_rel.n), 1)
    << " dB; absolute min " << fmt(in_abs.min_att, 1) << " dB, mean "
    << fmt(in_abs.sum_att / std::max(1L, in_abs.n), 1) << " dB; peak current " << fmt(i_peak, 3)
    << " A\n";
  r.text = t.str();
  r.summary["sweep_rate_hz_per_s"] = (f1 - f0) / duration;
  r.summary["relative"] = {{"min_attenuation_db", in_rel.min_att},
                           {"mean_attenuation_db", in_rel.sum_att / std::max(1L, in_rel.n)}};
  r.summary["absolute"] = {{"min_attenuation_db", in_abs.min_att},
                           {"mean_attenuation_db", in_abs.sum_att / std::max(1L, in_abs.n)}};
  r.summary["current_peak_a"] = i_peak;
  return r;
}

}  // namespace atmd
