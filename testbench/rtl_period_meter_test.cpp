// SPDX-License-Identifier: Apache-2.0
// The RTL period meter against the HLS model, every sample: sweeps, steps,
// a noisy reference, a flat and a stuck reference, tiny amplitudes (the
// crossing division at its limits), random codes, several averaging lengths.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <random>

#include "Vatmd_period_meter.h"
#include "host/pack_config.hpp"
#include "period_meter.hpp"
#include "verilated.h"
#include "verilator_harness.hpp"

namespace {

using atmd_tb::bits;
using atmd_tb::clock;
using atmd_tb::reset;
using atmd_tb::sext;
using F = atmd_hls::DefaultFormats;

struct Result {
  long period = -1;
  std::string signal;
  long crossings = 0, invalid = 0, lost = 0;
  long max_clocks = 0;  // of a crossing's arithmetic, strobe to !busy_o
};

// The core's fast path delivers 171 clocks after its strobe; the meter's
// arithmetic (started the clock after) must be done before the next strobe
// could be taken, and well inside the fast path's time.
const long kMeterClockBound = 160;

using Cfg = decltype(atmd_hls::pack_config<F>(atmd::ControllerConfig{}));

// ref(k) gives the reference code of sample k; tweak edits the packed
// configuration (the block's inputs) before the run.
Result run(
    int average, const std::function<std::int32_t(long)>& ref, long n,
    const std::function<void(Cfg&)>& tweak = [](Cfg&) {}) {
  atmd::ControllerConfig c = atmd::rig_controller_defaults();
  c.period_average = average;
  auto cfg = atmd_hls::pack_config<F>(c);
  tweak(cfg);
  atmd_hls::PeriodMeterState<F> st;
  atmd_hls::period_meter_reset(st);
  auto ctx = std::make_unique<VerilatedContext>();
  Vatmd_period_meter rtl(ctx.get());
  rtl.clear_i = 0;
  reset(rtl);
  rtl.hysteresis_i = static_cast<std::uint32_t>(atmd_raw(cfg.ref_hysteresis)) & 0xFFFFFF;
  rtl.average_i = cfg.period_average;
  rtl.timeout_i = cfg.timeout_samples;
  rtl.period_min_i = static_cast<std::uint64_t>(atmd_raw(cfg.period_min));
  rtl.period_max_i = static_cast<std::uint64_t>(atmd_raw(cfg.period_max));
  rtl.fs_i = static_cast<std::uint64_t>(atmd_raw(cfg.fs_hz));
  Result res;
  for (long k = 0; k < n; ++k) {
    const std::int32_t code = ref(k);
    atmd_hls::period_meter(atmd_from_raw<F::adc_t>(code), cfg, st);
    rtl.ref_i = static_cast<std::uint32_t>(code) & 0xFFFFFF;
    rtl.strobe_i = 1;
    clock(rtl);
    rtl.strobe_i = 0;
    long clocks = 1;
    while (rtl.busy_o && clocks <= 2 * kMeterClockBound) {
      clock(rtl);
      ++clocks;
    }
    res.max_clocks = std::max(res.max_clocks, clocks);
    const struct {
      const char* name;
      std::int64_t e, a;
    } cmp[] = {{"fe", atmd_raw(st.fe), sext(rtl.fe_o, 40)},
               {"period", atmd_raw(st.period_avg), sext(rtl.period_o, 48)},
               {"valid", st.valid, rtl.valid_o},
               {"ref_lost", st.ref_lost, rtl.ref_lost_o},
               {"updated", st.updated, rtl.updated_o},
               {"math_error", st.math_error, rtl.math_error_o}};
    for (const auto& m : cmp)
      if (m.e != m.a) {
        std::printf("k %ld %s hls %lld rtl %lld | period hls %lld rtl %lld\n", k, m.name,
                    static_cast<long long>(m.e), static_cast<long long>(m.a),
                    static_cast<long long>(atmd_raw(st.period_avg)),
                    static_cast<long long>(sext(rtl.period_o, 48)));
        res.period = k;
        res.signal = m.name;
        return res;
      }
    res.crossings += st.updated;
    res.invalid += !st.valid;
    res.lost += st.ref_lost;
  }
  return res;
}

std::int32_t volts_to_code(double v) {
  return static_cast<std::int32_t>(
      std::clamp(std::nearbyint(v / 10.0 * 8388608.0), -8388608.0, 8388607.0));
}

TEST(RtlPeriodMeter, SweepStepsAndAveragingLengths) {
  for (int avg : {1, 3, 8}) {
    double phase = 0;
    const Result r = run(
        avg,
        [&](long k) {
          const double t = k * 20e-6;
          const double f = t < 4.0 ? 40.0 + 5.0 * t : (t < 6.0 ? 47.0 : 53.0);
          phase += 2 * M_PI * f * 20e-6;
          return volts_to_code(3.0 * std::sin(phase));
        },
        400000);
    EXPECT_EQ(r.period, -1) << "average " << avg << ": first mismatch at " << r.period << " on "
                            << r.signal;
    EXPECT_GT(r.crossings, 300);
    std::printf("average %d: a crossing's arithmetic took at most %ld clocks\n", avg, r.max_clocks);
    EXPECT_LE(r.max_clocks, kMeterClockBound);
    EXPECT_GT(r.max_clocks, 100);  // the averaged branch (two reciprocals) was timed
  }
}

TEST(RtlPeriodMeter, NoisyFlatStuckTinyAndRandomReferences) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 0.21);
  double phase = 0;
  const Result r = run(
      1,
      [&](long k) {
        const double t = k * 20e-6;
        phase += 2 * M_PI * 50.0 * 20e-6;
        if (t < 1.0) return volts_to_code(3.0 * std::sin(phase) + g(rng));  // 20 dB below
        if (t < 1.3) return 0;                                              // flat
        if (t < 1.6) return 8388607;                                        // stuck at the rail
        if (t < 2.4) return volts_to_code(0.2 * std::sin(phase));  // small, over hysteresis
        if (t < 2.8)
          return static_cast<std::int32_t>(
              std::lround(1.2e-5 * 8388608 * std::sin(phase)));        // ~1 LSB steps
        return static_cast<std::int32_t>(rng() % 16777216) - 8388608;  // random codes
      },
      160000);
  EXPECT_EQ(r.period, -1) << "first mismatch at " << r.period << " on " << r.signal;
  EXPECT_GT(r.lost, 0);  // the timeout was exercised
  EXPECT_GT(r.invalid, 0);
}

// The estimate's saturation: a reference far above the Q8.32 range (a
// crossing every few samples) with the shortest period accepted, and the
// sample rate of either sign (the product's sign path). Out of the core's
// valid configurations (fs > 0 there), but the block's rounding is pinned
// for any input, as the HLS routine defines it.
// A crossing every five samples (10 kHz at 50 kHz).
const std::int32_t kFastPattern[] = {-400000, 300000, 500000, -200000, 600000};

TEST(RtlPeriodMeter, EstimateSaturatesAsTheHls) {
  for (const double fs_sign : {1.0, -1.0}) {
    const Result r = run(
        2, [](long k) { return kFastPattern[k % 5]; }, 4000,
        [&](Cfg& cfg) {
          cfg.period_min = atmd_from_raw<decltype(cfg.period_min)>(1);
          cfg.fs_hz = decltype(cfg.fs_hz)(fs_sign * 50000.0);
        });
    EXPECT_EQ(r.period, -1) << "first mismatch at " << r.period << " on " << r.signal;
    EXPECT_GT(r.crossings, 100);
    // In range, the negative product's rounding (floor of -p, then half up).
    const Result n = run(
        1, [](long k) { return volts_to_code(5.0 * std::sin(2 * M_PI * 49.3 * k * 20e-6)); }, 20000,
        [&](Cfg& cfg) { cfg.fs_hz = decltype(cfg.fs_hz)(fs_sign * 50000.0); });
    EXPECT_EQ(n.period, -1) << "first mismatch at " << n.period << " on " << n.signal;
    EXPECT_GT(n.crossings, 15);
  }
  // The HLS model itself saturates here (a reference at 10 kHz reads as
  // the format's limit, 128 Hz less one LSB): the branch is reached.
  atmd::ControllerConfig c = atmd::rig_controller_defaults();
  auto cfg = atmd_hls::pack_config<F>(c);
  cfg.period_min = atmd_from_raw<decltype(cfg.period_min)>(1);
  atmd_hls::PeriodMeterState<F> st;
  atmd_hls::period_meter_reset(st);
  for (long k = 0; k < 100; ++k)
    atmd_hls::period_meter(atmd_from_raw<F::adc_t>(kFastPattern[k % 5]), cfg, st);
  EXPECT_EQ(atmd_raw(st.fe), (std::int64_t(1) << 39) - 1);
}

}  // namespace
