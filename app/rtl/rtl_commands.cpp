// SPDX-License-Identifier: Apache-2.0
// atmd rtl: the Verilated RTL core from the command line.
//   regress  the bit-accuracy regression over vector sets (ci | long | names)
//   loop     RTL in the loop: attenuation table and the Fig. 20 sweep, against the HLS core
//   bench    Verilator throughput at the real strobe rate and skipping idle clocks
//   icarus   the same vectors under Icarus Verilog (testbench/icarus/), timed
//            against Verilator in the same run
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "../app_support.hpp"
#include "../commands.hpp"
#include "analysis/steady_state.hpp"
#include "host/hls_controller_port.hpp"
#include "host/register_map.hpp"
#include "host/vector_scenarios.hpp"
#include "io/errors.hpp"
#include "io/progress.hpp"
#include "rtl_controller_port.hpp"
#include "rtl_regression.hpp"
#include "scenarios/beta_source.hpp"
#include "scenarios/scenario_impl.hpp"
#include "sim/closed_loop.hpp"
#include "sim_vectors.hpp"

namespace atmd {

namespace {

using ojson = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

struct Job {
  std::string scenario;
  long periods;
};

std::vector<Job> ci_jobs() {
  std::vector<Job> j;
  for (const auto& c : atmd_tb::ci_regression_jobs()) j.push_back({c.scenario, c.periods});
  return j;
}

std::vector<Job> jobs_for(const std::string& which, long periods) {
  if (which == "ci") return ci_jobs();
  std::vector<Job> j;
  if (which == "long" || which == "all") {
    for (const auto& v : atmd_hls::vector_scenarios())
      if (v.name.rfind("smoke", 0) != 0) j.push_back({v.name, periods});
    return j;
  }
  std::stringstream s(which);
  std::string name;
  while (std::getline(s, name, ',')) {
    const auto& all = atmd_hls::vector_scenarios();
    if (std::none_of(all.begin(), all.end(), [&](const auto& v) { return v.name == name; }))
      throw InputError("rtl regress: unknown scenario '" + name + "' (atmd vectors list)");
    j.push_back({name, periods});
  }
  return j;
}

}  // namespace

ScenarioResult rtl_regression_result(const ScenarioContext& ctx, const std::string& which,
                                     long periods, std::uint64_t seed, bool real_rate,
                                     const std::string& fst) {
  const std::vector<Job> jobs = jobs_for(which, periods);
  ScenarioResult r;
  r.name = "rtl_regression";
  struct Done {
    Job job;
    atmd_tb::RegressionResult res;
    double seconds = 0;
  };
  std::vector<Done> done(jobs.size());
  std::atomic<size_t> next{0};
  std::mutex mu;
  std::atomic<bool> failed{false};
  const auto t0 = Clock::now();
  auto worker = [&] {
    for (;;) {
      const size_t k = next++;
      if (k >= jobs.size() || failed) return;
      const atmd_hls::VectorSet set =
          atmd_hls::generate_vectors(jobs[k].scenario, seed, jobs[k].periods);
      atmd_tb::RegressionOptions o;
      o.pacing = real_rate ? atmd_tb::RtlCore::Pacing::Real : atmd_tb::RtlCore::Pacing::Fast;
      o.fst_path = fst;
      const auto t1 = Clock::now();
      done[k] = {jobs[k], atmd_tb::run_regression(set, o),
                 std::chrono::duration<double>(Clock::now() - t1).count()};
      std::lock_guard<std::mutex> lock(mu);
      if (ctx.progress)
        std::fprintf(stderr, "  rtl %-16s %9ld periods  %s\n", jobs[k].scenario.c_str(),
                     done[k].res.periods, done[k].res.mismatch ? "MISMATCH" : "0 mismatches");
      if (done[k].res.mismatch) failed = true;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, ctx.threads); ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  std::ostringstream t;
  t << "RTL regression (Verilator, atmd_core vs the HLS model, every output and trace signal "
       "every period; "
    << (real_rate ? "strobe every 800 clocks" : "idle clocks skipped") << ")\n";
  long total = 0, mismatches = 0;
  int latency = 0;
  r.summary["scenarios"] = ojson::array();
  for (const Done& d : done) {
    if (d.job.scenario.empty()) continue;  // not run: stopped at a mismatch elsewhere
    total += d.res.periods;
    latency = std::max(latency, d.res.max_latency);
    mismatches += d.res.mismatch ? 1 : 0;
    char line[200];
    std::snprintf(line, sizeof line, "  %-16s %9ld periods %11llu clocks  %7.0f periods/s  %s\n",
                  d.job.scenario.c_str(), d.res.periods,
                  static_cast<unsigned long long>(d.res.clocks), d.res.periods / d.seconds,
                  d.res.mismatch ? "MISMATCH" : "0 mismatches");
    t << line;
    if (d.res.mismatch) t << atmd_tb::format_mismatch(*d.res.mismatch);
    r.summary["scenarios"].push_back({{"scenario", d.job.scenario},
                                      {"periods", d.res.periods},
                                      {"clocks", d.res.clocks},
                                      {"mismatch", d.res.mismatch.has_value()}});
  }
  t << "  total " << total << " periods, " << mismatches << " mismatching scenario(s), latency "
    << latency << " clocks strobe -> valid (limit 200), " << static_cast<long>(wall) << " s with "
    << ctx.threads << " thread(s)\n";
  r.summary["periods"] = total;
  r.summary["mismatches"] = mismatches;
  r.summary["latency_clocks"] = latency;
  r.summary["seconds"] = wall;
  r.passed = mismatches == 0 && latency <= 200;
  r.text = t.str();
  return r;
}

ScenarioResult rtl_loop_result(const ScenarioContext& ctx, double sweep_s, double table_step_hz) {
  ScenarioResult r;
  r.name = "rtl_in_the_loop";
  LoopSetup s = loop_setup(ctx.cfg, PlantKind::Rig);
  s.controller = rig_commissioned_controller(ctx);
  std::ostringstream t;
  t << "RTL in the loop (Verilated atmd_core drives the rig plant; the HLS core alongside)\n";
  // Attenuation table: the RTL's must equal the HLS core's exactly.
  const std::vector<double> freqs = frequency_grid(45.0, 55.0, table_step_hz);
  const SteadyStateOptions opt = converged_options(s.controller, ctx.threads);
  t << "  table after " << opt.settle_s << " s"
    << (s.controller.tuner_enable ? " (the tuner's convergence)" : "") << ", measured over "
    << opt.measure_s << " s\n";
  ProgressBar bar("rtl attenuation table", 6 * freqs.size(), ctx.progress);
  const auto rtl = attenuation_table(
      s, freqs, opt, [&](size_t d, size_t) { bar.update(d); },
      [](const ControllerConfig& cc) { return std::make_unique<atmd_tb::RtlControllerPort>(cc); });
  const auto hls = attenuation_table(
      s, freqs, opt, [&](size_t d, size_t) { bar.update(3 * freqs.size() + d); },
      [](const ControllerConfig& cc) { return std::make_unique<atmd_hls::HlsControllerPort>(cc); });
  bar.finish();
  int differing = 0;
  double worst = 1e9, i_peak = 0;
  t << "  fe [Hz]   attenuation at fe [dB] RTL / HLS   total RMS [dB]   |i| peak [A]\n";
  r.summary["table"] = ojson::array();
  for (size_t k = 0; k < freqs.size(); ++k) {
    const bool same = rtl[k].att_db == hls[k].att_db && rtl[k].att_rms_db == hls[k].att_rms_db &&
                      rtl[k].active.i_peak == hls[k].active.i_peak;
    differing += same ? 0 : 1;
    worst = std::min(worst, rtl[k].att_db);
    i_peak = std::max(i_peak, rtl[k].active.i_peak);
    char line[200];
    std::snprintf(line, sizeof line, "  %6.1f      %7.2f / %7.2f %s        %7.2f         %.3f\n",
                  freqs[k], rtl[k].att_db, hls[k].att_db, same ? "same" : "DIFFER",
                  rtl[k].att_rms_db, rtl[k].active.i_peak);
    t << line;
    r.summary["table"].push_back({{"fe_hz", freqs[k]},
                                  {"rtl_db", rtl[k].att_db},
                                  {"hls_db", hls[k].att_db},
                                  {"rms_db", rtl[k].att_rms_db},
                                  {"i_peak_a", rtl[k].active.i_peak},
                                  {"identical", same}});
  }
  // The Fig. 20 sweep with both cores, period by period.
  LoopSetup sw = s;
  sw.fe_of_t = [sweep_s](double tt) { return 40.0 + 20.0 * std::min(tt, sweep_s) / sweep_s; };
  ClosedLoop with_rtl(sw, std::make_unique<atmd_tb::RtlControllerPort>(sw.controller));
  ClosedLoop with_hls(sw, std::make_unique<atmd_hls::HlsControllerPort>(sw.controller));
  const long n = std::lround(sweep_s / sw.controller.Ts);
  long dac_diff = 0;
  double sweep_i_peak = 0;
  ProgressBar sbar("rtl Fig. 20 sweep", static_cast<std::uint64_t>(n), ctx.progress);
  for (long k = 0; k < n; ++k) {
    const LoopSample& a = with_rtl.step();
    const LoopSample& b = with_hls.step();
    if (a.out.dac_code != b.out.dac_code || a.x1 != b.x1) ++dac_diff;
    sweep_i_peak = std::max(sweep_i_peak, std::abs(a.current));
    if ((k & 0xFFFF) == 0) sbar.update(static_cast<std::uint64_t>(k));
  }
  sbar.finish();
  t << "  table: " << freqs.size() - static_cast<size_t>(differing) << "/" << freqs.size()
    << " points identical to the HLS core; worst " << worst << " dB (target >= 60); |i| peak "
    << i_peak << " A\n";
  t << "  Fig. 20 sweep 40 -> 60 Hz in " << sweep_s << " s: " << n << " periods, " << dac_diff
    << " periods where DAC code or plant state differ from the HLS loop; |i| peak " << sweep_i_peak
    << " A\n";
  r.summary["table_identical"] = differing == 0;
  r.summary["worst_db"] = worst;
  r.summary["i_peak_a"] = i_peak;
  r.summary["sweep_periods"] = n;
  r.summary["sweep_differences"] = dac_diff;
  r.summary["sweep_i_peak_a"] = sweep_i_peak;
  r.passed = differing == 0 && dac_diff == 0 && worst >= 60.0;
  r.text = t.str();
  return r;
}

ScenarioResult rtl_resources_result() {
  ScenarioResult r;
  r.name = "synthesis";
  const std::string path = std::string(ATMD_SOURCE_DIR) + "/scripts/synth/baseline.json";
  std::ifstream f(path);
  if (!f) throw InputError(path + ": cannot read the synthesis baseline");
  ojson b;
  try {
    b = ojson::parse(f);
  } catch (const std::exception& e) {
    throw InputError(path + ": " + e.what());
  }
  std::ostringstream t;
  t << "Synthesis (the recorded baseline, scripts/synth/baseline.json; bash scripts/synth.sh "
       "runs it again, ~20 min)\n";
  for (const auto& [top, v] : b.items()) {
    const ojson& c = v.at("counts");
    auto n = [&](const char* k) { return c.contains(k) ? c.at(k).dump() : std::string("-"); };
    t << "  " << top << ": Xilinx 7-series LUT " << n("xilinx.LUT") << ", FF " << n("xilinx.FF")
      << ", DSP48 " << n("xilinx.DSP48") << ", BRAM " << n("xilinx.BRAM") << "; iCE40 UP5K "
      << (v.value("fits_up5k", false) ? "fits" : "does not fit") << " ("
      << n("ice40.pnr.ICESTORM_LC") << " LCs of 5280, " << n("ice40.pnr.ICESTORM_DSP")
      << " MAC16 of 8)";
    if (c.contains("xilinx.logic_levels"))
      t << "; longest register-to-register path " << n("xilinx.logic_levels") << " logic levels";
    if (v.contains("params") && !v.at("params").empty()) {
      t << "; built with";
      for (const auto& p : v.at("params")) t << " " << p.get<std::string>();
    }
    if (v.contains("fmax_mhz") && !v.at("fmax_mhz").is_null())
      t << ", fmax " << v.at("fmax_mhz").dump() << " MHz";
    t << "\n";
    r.summary[top] = v;
  }
  r.text = t.str();
  return r;
}

namespace {

// Runs a shell command, returns its exit status and output.
int shell(const std::string& cmd, std::string* out) {
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  while (fgets(buf, sizeof buf, p)) *out += buf;
  return pclose(p);
}

}  // namespace

ScenarioResult rtl_icarus_result(const ScenarioContext& ctx, const std::string& which, long periods,
                                 std::uint64_t seed) {
  ScenarioResult r;
  r.name = "rtl_icarus";
  const std::vector<Job> jobs = jobs_for(which, periods);
  const std::string src = ATMD_SOURCE_DIR;
  const auto tb = ctx.out_dir / "atmd_core_tb.vvp";
  const auto rtl_copy = ctx.out_dir / "icarus_rtl";
  std::string log;
  // Icarus 11 re-triggers an always_comb forever when the block assigns a
  // vector twice and also reads a constant select of it (it puts the whole
  // vector in the sensitivity); the RTL's blocks are equivalent as always @*
  // (each reads signals that change after time zero), so Icarus gets that
  // textual copy.
  const std::string copy = "rm -rf " + rtl_copy.string() + " && mkdir -p " + rtl_copy.string() +
                           " && for f in " + src + "/rtl/*.sv; do sed 's/always_comb/always @*/' " +
                           "\"$f\" > " + rtl_copy.string() + "/$(basename \"$f\"); done";
  // The generated package first: the modules name its constants.
  if (shell(copy, &log) != 0) throw InputError("rtl icarus: cannot prepare the sources:\n" + log);
  // -I rtl: atmd_assert.svh (its macros empty: Icarus runs without ATMD_ASSERT_ON).
  const std::string compile = "iverilog -g2012 -I " + src + "/rtl -I " + src +
                              "/rtl/generated -o " + tb.string() + " " + src +
                              "/rtl/generated/atmd_pkg.sv " + rtl_copy.string() + "/*.sv " + src +
                              "/testbench/icarus/atmd_core_tb.sv";
  if (shell(compile, &log) != 0) throw InputError("rtl icarus: iverilog failed:\n" + log);
  std::ostringstream t;
  t << "Icarus Verilog (second simulator) on the Verilator regression's vectors\n";
  long total = 0;
  double t_icarus = 0, t_verilator = 0;
  bool ok = true;
  r.summary["scenarios"] = ojson::array();
  for (const Job& j : jobs) {
    const atmd_hls::VectorSet set = atmd_hls::generate_vectors(j.scenario, seed, j.periods);
    const auto file = ctx.out_dir / (j.scenario + ".simvec");
    atmd_tb::write_sim_vectors(file, set);
    std::string out;
    const auto t0 = Clock::now();
    const int rc = shell("vvp -n " + tb.string() + " +vectors=" + file.string(), &out);
    const double ti = std::chrono::duration<double>(Clock::now() - t0).count();
    const auto t1 = Clock::now();
    const auto res = atmd_tb::run_regression(set);
    const double tv = std::chrono::duration<double>(Clock::now() - t1).count();
    const bool pass = rc == 0 && out.find("PASS: " + std::to_string(set.rows.size()) +
                                          " periods") != std::string::npos;
    ok = ok && pass && !res.mismatch;
    total += static_cast<long>(set.rows.size());
    t_icarus += ti;
    t_verilator += tv;
    char line[256];
    std::snprintf(line, sizeof line, "  %-16s %8zu periods  Icarus %s %.1f s, Verilator %.2f s\n",
                  j.scenario.c_str(), set.rows.size(), pass ? "PASS" : "FAIL", ti, tv);
    t << line;
    if (!pass) t << out;
    r.summary["scenarios"].push_back({{"scenario", j.scenario},
                                      {"periods", set.rows.size()},
                                      {"pass", pass},
                                      {"icarus_s", ti},
                                      {"verilator_s", tv}});
  }
  char line[256];
  std::snprintf(line, sizeof line,
                "  total %ld periods: Icarus %.1f s (%.0f periods/s), Verilator %.2f s (%.0f "
                "periods/s): Verilator %.0fx faster\n",
                total, t_icarus, total / t_icarus, t_verilator, total / t_verilator,
                t_icarus / t_verilator);
  t << line;
  r.summary["periods"] = total;
  r.summary["icarus_s"] = t_icarus;
  r.summary["verilator_s"] = t_verilator;
  r.passed = ok;
  r.text = t.str();
  return r;
}

int run_rtl(const CommonOptions& c, const std::string& action, const std::string& which,
            long periods, std::uint64_t seed, bool real_rate, const std::string& fst,
            double sweep_s, double table_step_hz) {
  const ScenarioContext ctx = make_context(c);
  if (action == "regress")
    return report(c, "rtl regress",
                  {rtl_regression_result(ctx, which, periods, seed, real_rate, fst)});
  if (action == "loop")
    return report(c, "rtl loop", {rtl_loop_result(ctx, sweep_s, table_step_hz)});
  if (action == "icarus")
    return report(
        c, "rtl icarus",
        {rtl_icarus_result(ctx, which == "ci" ? "smoke,smoke-events" : which, periods, seed)});
  // bench: one vector set, both pacings, side by side, medians of three.
  const long n = periods > 0 ? periods : 20000;
  const atmd_hls::VectorSet set = atmd_hls::generate_vectors("fig20-relative", seed, n);
  auto time_it = [&](atmd_tb::RtlCore::Pacing p, std::uint64_t* clocks) {
    std::vector<double> ts;
    for (int k = 0; k < 3; ++k) {
      atmd_tb::RegressionOptions o;
      o.pacing = p;
      const auto t0 = Clock::now();
      const auto res = atmd_tb::run_regression(set, o);
      ts.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
      *clocks = res.clocks;
      if (res.mismatch)
        throw InputError("rtl bench: mismatch: " + atmd_tb::format_mismatch(*res.mismatch));
    }
    std::sort(ts.begin(), ts.end());
    return ts[1];
  };
  std::uint64_t clk_real = 0, clk_fast = 0;
  const double t_real = time_it(atmd_tb::RtlCore::Pacing::Real, &clk_real);
  const double t_fast = time_it(atmd_tb::RtlCore::Pacing::Fast, &clk_fast);
  ScenarioResult r;
  r.name = "rtl_bench";
  std::ostringstream t;
  char line[1024];
  std::snprintf(line, sizeof line,
                "RTL benchmark (Verilator, fig20-relative, %ld periods, median of 3)\n"
                "  real strobe rate (800 clocks/period): %.3f s, %.0f periods/s, %.2f Mclocks/s\n"
                "  idle clocks skipped (%.1f clocks/period): %.3f s, %.0f periods/s (%.1fx)\n"
                "  10 million periods: %.1f min at the real rate, %.1f min skipping idle clocks "
                "(one thread)\n",
                n, t_real, n / t_real, clk_real / t_real / 1e6,
                static_cast<double>(clk_fast) / static_cast<double>(n), t_fast, n / t_fast,
                t_real / t_fast, 1e7 / (n / t_real) / 60, 1e7 / (n / t_fast) / 60);
  t << line;
  r.summary = {{"periods", n},
               {"real_s", t_real},
               {"real_periods_per_s", n / t_real},
               {"fast_s", t_fast},
               {"fast_periods_per_s", n / t_fast},
               {"real_clocks", clk_real},
               {"fast_clocks", clk_fast}};
  r.text = t.str();
  return report(c, "rtl bench", {r});
}

}  // namespace atmd
