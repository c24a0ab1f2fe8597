// SPDX-License-Identifier: Apache-2.0
// `atmd scenario robustness`: the attenuation at fe on 81 perturbed rigs
// (m2, k2, Kf +-10 %, c2 x0.7..1.3) at 45, 47.5, 50, 52.5 and 55 Hz, relative
// and absolute measurement, with the self-tuner off and on.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "analysis/robustness.hpp"
#include "io/csv.hpp"
#include "io/progress.hpp"
#include "scenarios/beta_source.hpp"
#include "scenarios/scenario_impl.hpp"

namespace atmd {

ScenarioResult run_robustness(const ScenarioContext& ctx) {
  ScenarioResult r;
  r.name = "robustness";
  LoopSetup base = loop_setup(ctx.cfg, PlantKind::Rig);
  base.controller = rig_commissioned_controller(ctx);
  const std::vector<PlantPerturbation> plants = robustness_grid();
  const std::vector<double> freqs = {45.0, 47.5, 50.0, 52.5, 55.0};
  const std::vector<Measurement> meas = {Measurement::Relative, Measurement::Absolute};
  RobustnessOptions opt;
  opt.threads = ctx.threads;
  ProgressBar bar("robustness", plants.size() * freqs.size(), ctx.progress);
  const std::vector<RobustnessPoint> pts = robustness_runs(
      base, plants, freqs, meas, opt, [&](size_t d, size_t) { bar.update(d); },
      ctx.robustness_controller ? ctx.robustness_controller : float_controller_factory());
  bar.finish();

  const auto csv = ctx.out_dir / "robustness.csv";
  CsvWriter w(csv,
              {"m2_rel", "k2_rel", "kf_rel", "c2_scale", "fe_hz", "absolute", "current_needed_a",
               "att_off_db", "att_on_db", "i_peak_off_a", "i_peak_on_a", "stable", "tuner_updates",
               "t40_s", "t60_s", "first_update_s"},
              {"Rig attenuation at fe on perturbed plants, self-tuner off and on",
               "t40_s, t60_s, first_update_s: tuner on, from the design values; -1: not within "
               "the run"});
  // The CSV takes finite values only: "never" is -1.
  auto csv_time = [](double t) { return std::isfinite(t) ? t : -1.0; };
  for (const auto& p : pts)
    w.row(p.plant.m2_rel, p.plant.k2_rel, p.plant.kf_rel, p.plant.c2_scale, p.fe_hz,
          p.measurement == Measurement::Absolute ? 1.0 : 0.0, p.current_needed_a, p.att_off_db,
          p.att_on_db, p.i_peak_off_a, p.i_peak_on_a, p.stable ? 1.0 : 0.0,
          static_cast<double>(p.tuner_updates), csv_time(p.t40_s), csv_time(p.t60_s),
          csv_time(p.first_update_s));
  w.commit();
  r.files.push_back(csv.string());

  constexpr double kInf = std::numeric_limits<double>::infinity();
  double worst_on = kInf, worst_off = kInf, i_max = 0.0;
  long feasible = 0, infeasible = 0, unstable = 0;
  // Convergence from the design values, tuner on, over the feasible points.
  double slowest40 = 0.0, slowest60 = 0.0;
  std::string slow40_at, slow60_at;
  auto at = [](const RobustnessPoint& p) {
    return p.plant.label() + " " + fmt(p.fe_hz, 1) + " Hz " + to_string(p.measurement);
  };
  auto secs = [](double t) { return std::isfinite(t) ? fmt(t, 1) : std::string("never"); };
  std::ostringstream t;
  t << "Rig attenuation at fe vs the same plant's passive TMD, " << ctx.robustness_controller_name
    << ", " << plants.size()
    << " plants (m2, k2, Kf -10/0/+10 %, c2 x0.7/1/1.3; the controller keeps its model), "
       "tuner off and on measured over the same second after "
    << fmt(opt.settle_s, 0) << " s from the design values\n"
    << "  worst case over the plants whose perfectly tuned state needs <= "
    << fmt(opt.feasible_current_a, 2) << " A:\n"
    << "    meas      fe[Hz]  plants  off[dB]  on[dB]  t40max[s]  t60max[s]  worst plant (on)      "
       "     over-limit: n  on-min[dB]  |i|pk[A]\n";
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (Measurement m : meas)
    for (double fe : freqs) {
      double off = kInf, on = kInf, lim_on = kInf, lim_i = 0.0, t40 = 0.0, t60 = 0.0;
      long n = 0, n_lim = 0;
      std::string worst;
      for (const auto& p : pts) {
        if (p.measurement != m || p.fe_hz != fe) continue;
        i_max = std::max(i_max, p.i_peak_on_a);
        if (!p.stable) ++unstable;
        if (p.feasible) {
          ++n;
          off = std::min(off, p.att_off_db);
          t40 = std::max(t40, p.t40_s);
          t60 = std::max(t60, p.t60_s);
          if (p.t40_s > slowest40 || slow40_at.empty()) {
            slowest40 = p.t40_s;
            slow40_at = at(p);
          }
          if (p.t60_s > slowest60 || slow60_at.empty()) {
            slowest60 = p.t60_s;
            slow60_at = at(p);
          }
          if (p.att_on_db < on) {
            on = p.att_on_db;
            worst = p.plant.label();
          }
        } else {
          ++n_lim;
          lim_on = std::min(lim_on, p.att_on_db);
          lim_i = std::max(lim_i, p.i_peak_on_a);
        }
      }
      feasible += n;
      infeasible += n_lim;
      worst_on = std::min(worst_on, on);
      worst_off = std::min(worst_off, off);
      t << "    " << to_string(m) << (m == Measurement::Relative ? "  " : "  ") << fmt(fe, 1)
        << "    " << n << "      " << fmt(off, 1) << "    " << fmt(on, 1) << "    " << secs(t40)
        << "       " << secs(t60) << "       " << worst << "   "
        << n_lim << "  " << (n_lim ? fmt(lim_on, 1) : "-") << "  " << (n_lim ? fmt(lim_i, 3) : "-")
        << "\n";
      rows.push_back({{"measurement", to_string(m)},
                      {"fe_hz", fe},
                      {"feasible_plants", n},
                      {"worst_off_db", off},
                      {"worst_on_db", on},
                      {"worst_plant", worst},
                      {"slowest_t40_s", t40},
                      {"slowest_t60_s", t60},
                      {"over_limit_plants", n_lim},
                      {"over_limit_min_on_db", n_lim ? lim_on : 0.0},
                      {"over_limit_current_peak_a", lim_i}});
    }
  const double limit = base.controller.i_limit_a;
  t << "  worst attenuation, tuner on: " << fmt(worst_on, 1) << " dB (off: " << fmt(worst_off, 1)
    << " dB) over " << feasible << " points; " << infeasible
    << " points need more than the limit allows; peak current " << fmt(i_max, 3) << " A (limit "
    << fmt(limit, 2) << " A); " << unstable << " runs with a growing response\n"
    << "  slowest convergence from the design values, tuner on, feasible points: 40 dB after "
    << secs(slowest40) << " s (" << slow40_at << "), 60 dB after " << secs(slowest60) << " s ("
    << slow60_at << ")\n";
  r.text = t.str();
  r.summary["worst_attenuation_db"] = worst_on;
  r.summary["worst_attenuation_off_db"] = worst_off;
  r.summary["feasible_points"] = feasible;
  r.summary["over_limit_points"] = infeasible;
  r.summary["current_peak_a"] = i_max;
  r.summary["unstable_runs"] = unstable;
  // Infinite (JSON null): a feasible point that never got there in the run.
  r.summary["slowest_t40_s"] = slowest40;
  r.summary["slowest_t40_point"] = slow40_at;
  r.summary["slowest_t60_s"] = slowest60;
  r.summary["slowest_t60_point"] = slow60_at;
  r.summary["rows"] = rows;
  // The current is commanded through a limit of i_limit_a; the amplifier's
  // measured current may overshoot it by its small tracking error.
  r.passed = worst_on >= 60.0 && unstable == 0 && i_max <= 1.02 * limit;
  return r;
}

}  // namespace atmd
