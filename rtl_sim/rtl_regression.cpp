// SPDX-License-Identifier: Apache-2.0
#include "rtl_regression.hpp"

#include <cstdio>
#include <deque>
#include <sstream>

#include "host/pack_config.hpp"

namespace atmd_tb {

using atmd_hls::VectorRow;
using atmd_hls::VectorSet;

namespace {

// Runs the set up to `stop` periods (all if < 0); tracing from `trace_from`.
RegressionResult run(const VectorSet& set, const RegressionOptions& o, long stop, long trace_from) {
  std::vector<atmd_hls::CoreConfig> packed;
  for (const auto& c : set.configs)
    packed.push_back(atmd_hls::pack_config<atmd_hls::DefaultFormats>(c));
  RtlCore core(o.pacing);
  core.power_on(packed.at(0));
  const auto& cols = atmd_hls::vector_columns();
  std::deque<std::pair<VectorRow, VectorRow> > recent;  // expected, actual
  RegressionResult r;
  for (const VectorRow& e : set.rows) {
    const long n = static_cast<long>(e.v[atmd_hls::kN]);
    if (stop >= 0 && n > stop) break;
    if (n == trace_from) core.start_trace(o.fst_path);
    if (e.v[atmd_hls::kReset]) core.restart();
    if (e.v[atmd_hls::kConfigWrite])
      core.commit(packed.at(static_cast<size_t>(e.v[atmd_hls::kConfigId])));
    core.tuner_row_command(e);
    VectorRow got = e;
    core.step(static_cast<std::int32_t>(e.v[atmd_hls::kAccelTable]),
              static_cast<std::int32_t>(e.v[atmd_hls::kAccelAbsorber]),
              static_cast<std::int32_t>(e.v[atmd_hls::kReference]), got);
    r.max_latency = std::max(r.max_latency, core.latency_clocks());
    ++r.periods;
    recent.emplace_back(e, got);
    if (recent.size() > 6) recent.pop_front();
    for (int c = atmd_hls::kDac; c < atmd_hls::kFloatDac; ++c) {
      if (got.v[c] == e.v[c]) continue;
      RegressionMismatch m;
      m.scenario = set.scenario;
      m.period = n;
      m.signal = cols[static_cast<size_t>(c)];
      m.expected = e.v[c];
      m.actual = got.v[c];
      std::ostringstream s;
      s << "  period  reset cfg_w  accel_table accel_absorber reference   expected " << m.signal
        << "   actual\n";
      for (const auto& [x, y] : recent) {
        char b[256];
        std::snprintf(b, sizeof b, "  %7lld %5lld %5lld %12lld %14lld %9lld %20lld %20lld%s\n",
                      static_cast<long long>(x.v[atmd_hls::kN]),
                      static_cast<long long>(x.v[atmd_hls::kReset]),
                      static_cast<long long>(x.v[atmd_hls::kConfigWrite]),
                      static_cast<long long>(x.v[atmd_hls::kAccelTable]),
                      static_cast<long long>(x.v[atmd_hls::kAccelAbsorber]),
                      static_cast<long long>(x.v[atmd_hls::kReference]),
                      static_cast<long long>(x.v[c]), static_cast<long long>(y.v[c]),
                      x.v[c] != y.v[c] ? "  <--" : "");
        s << b;
      }
      m.context = s.str();
      r.mismatch = m;
      r.clocks = core.clocks();
      return r;
    }
  }
  r.clocks = core.clocks();
  return r;
}

}  // namespace

RegressionResult run_regression(const VectorSet& set, const RegressionOptions& o) {
  RegressionResult r = run(set, RegressionOptions{o.pacing, "", 0}, -1, -1);
  if (r.mismatch && !o.fst_path.empty()) {
    // Deterministic: run again up to the mismatch with the waveform on.
    const long from = std::max(0L, r.mismatch->period - o.fst_window);
    run(set, o, r.mismatch->period + 1, from);
  }
  return r;
}

std::string format_mismatch(const RegressionMismatch& m) {
  std::ostringstream s;
  s << "MISMATCH in scenario '" << m.scenario << "' at period " << m.period << ", signal '"
    << m.signal << "': expected " << m.expected << ", RTL " << m.actual << "\n"
    << m.context;
  return s.str();
}

const std::vector<RegressionJob>& ci_regression_jobs() {
  static const std::vector<RegressionJob> j = {{"fig20-entry", 40000},
                                               {"window-entry", 0},
                                               {"limits", 0},
                                               {"fig15", 60000},
                                               {"engine", 60000},
                                               {"frequency-steps", 60000},
                                               {"reference-loss", 80000},
                                               {"noisy-reference", 30000},
                                               {"adc-clipping", 75000},
                                               {"stuck-sensor", 100000},
                                               {"grid-ramp", 80000},
                                               {"window-edges", 60000},
                                               {"random-inputs", 30000},
                                               {"reset-mid-run", 0},
                                               {"config-changes", 0},
                                               {"saturation", 0},
                                               {"high-reference", 0},
                                               {"engine-extremes", 0},
                                               {"tuner", 0}};
  return j;
}

}  // namespace atmd_tb
