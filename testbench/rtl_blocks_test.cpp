// RTL blocks against the HLS model, bit for bit, on random stimuli that cover
// the formats' full ranges (saturation included) and on realistic signals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <random>

#include "Vatmd_integrator_a.h"
#include "Vatmd_integrator_v.h"
#include "Vatmd_lowpass.h"
#include "Vatmd_reciprocal_div.h"
#include "Vatmd_reciprocal_slow.h"
#include "Vatmd_reference_prefilter.h"
#include "Vatmd_sensor_monitor.h"
#include "Vatmd_strobe.h"
#include "atmd_core.hpp"
#include "host/pack_config.hpp"
#include "reference_prefilter.hpp"
#include "sensor_monitor.hpp"
#include "verilated.h"
#include "verilator_harness.hpp"

namespace {

using atmd_tb::bits;
using atmd_tb::clock;
using atmd_tb::reset;
using atmd_tb::sext;
using F = atmd_hls::DefaultFormats;

// Realistic coefficient sets from the core's own slow path over 20-100 Hz.
atmd_hls::LowpassCoefs<F> coefs_for(double fe) {
  const auto cfg = atmd_hls::pack_config<F>(atmd::rig_controller_defaults());
  return atmd_hls::compute_coefficients(F::freq_t(fe), cfg).lpf;
}

TEST(RtlBlocks, LowpassMatchesHlsEveryPeriod) {
  auto ctx = std::make_unique<VerilatedContext>();
  Vatmd_lowpass rtl(ctx.get());
  reset(rtl);
  std::mt19937_64 rng(1);
  atmd_hls::LowpassState<F> st;
  atmd_hls::lowpass_reset(st);
  long mismatches = 0;
  const long n = 400000;
  atmd_hls::LowpassCoefs<F> c = coefs_for(50.0);
  for (long k = 0; k < n; ++k) {
    if (k % 20000 == 0) c = coefs_for(20.0 + 80.0 * static_cast<double>(rng() % 1000) / 1000.0);
    // Mostly a sine with noise; every 1000th period a full-scale extreme.
    std::int32_t code = static_cast<std::int32_t>(4e6 * std::sin(0.003 * k)) +
                        static_cast<std::int32_t>(rng() % 20001) - 10000;
    if (k % 1000 == 0) code = (k / 1000) % 2 ? (1 << 23) - 1 : -(1 << 23);
    const F::adc_t x = atmd_from_raw<F::adc_t>(code);
    const F::lpf_state_t y = atmd_hls::lowpass(x, c, st);
    rtl.x_i = static_cast<std::uint32_t>(code) & 0xFFFFFF;
    rtl.b0_i = bits(c.b0);
    rtl.a1_i = bits(c.a1);
    rtl.a2_i = bits(c.a2);
    rtl.strobe_i = 1;
    rtl.eval();
    if (sext(rtl.y_o, 48) != atmd_raw(y)) ++mismatches;
    clock(rtl);
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(RtlBlocks, LowpassSaturatesLikeHls) {
  // An unstable coefficient set (a1 = -2, a2 = 1 + eps) drives the output to
  // the rails: both must clamp, never wrap, identically.
  auto ctx = std::make_unique<VerilatedContext>();
  Vatmd_lowpass rtl(ctx.get());
  reset(rtl);
  atmd_hls::LowpassState<F> st;
  atmd_hls::lowpass_reset(st);
  atmd_hls::LowpassCoefs<F> c;
  c.b0 = 0.25;
  c.b1 = 0.5;
  c.b2 = 0.25;
  c.a1 = -1.999;
  c.a2 = 0.9999;
  long mismatches = 0, at_rail = 0;
  for (long k = 0; k < 20000; ++k) {
    const std::int32_t code = (k / 50) % 2 ? (1 << 23) - 1 : -(1 << 23);
    const F::lpf_state_t y = atmd_hls::lowpass(atmd_from_raw<F::adc_t>(code), c, st);
    rtl.x_i = static_cast<std::uint32_t>(code) & 0xFFFFFF;
    rtl.b0_i = bits(c.b0);
    rtl.a1_i = bits(c.a1);
    rtl.a2_i = bits(c.a2);
    rtl.strobe_i = 1;
    rtl.eval();
    if (sext(rtl.y_o, 48) != atmd_raw(y)) ++mismatches;
    if (std::abs(y.to_double()) > 7.999) ++at_rail;
    clock(rtl);
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(at_rail, 0);  // the test reached saturation
}

template <class M, class In>
long run_integrator(M& rtl, int in_w, const std::function<In(long)>& input, long n, long* at_rail) {
  reset(rtl);
  const F::pole_t p = atmd_hls::exp_neg_small(F::slow_t(2 * 3.14159265358979 * 2.5 * 20e-6));
  const F::pole_t g = F::slow_t(2 * 3.14159265358979 * 50 * 20e-6);
  F::integ_t y = 0;
  long mismatches = 0;
  for (long k = 0; k < n; ++k) {
    const In x = input(k);
    const F::integ_t out = atmd_hls::integrate<F>(x, p, g, y);
    rtl.x_i = bits(x) & ((in_w == 64) ? ~0ull : ((1ull << in_w) - 1));
    rtl.pole_i = bits(p) & ((1ull << 48) - 1);
    rtl.gain_i = bits(g) & ((1ull << 48) - 1);
    rtl.strobe_i = 1;
    rtl.eval();
    if (sext(rtl.y_o, 56) != atmd_raw(out)) ++mismatches;
    if (std::abs(out.to_double()) > 511.99) ++*at_rail;
    clock(rtl);
  }
  return mismatches;
}

TEST(RtlBlocks, IntegratorsMatchHlsIncludingSaturation) {
  auto ctx = std::make_unique<VerilatedContext>();
  std::mt19937_64 rng(2);
  {
    Vatmd_integrator_a rtl(ctx.get());
    long rail = 0;
    // Random a_f over the whole Q4.44 range, then the worst in-range input,
    // a constant just under 8 FS: the first stage's DC gain of 20 holds it at
    // 160 FS, inside Q10.46's +-512, so it never saturates.
    const long m = run_integrator<Vatmd_integrator_a, F::lpf_state_t>(
        rtl, 48,
        [&](long k) {
          if (k > 200000) return F::lpf_state_t(7.99);
          return atmd_from_raw<F::lpf_state_t>(sext(rng(), 48));
        },
        300000, &rail);
    EXPECT_EQ(m, 0);
    EXPECT_EQ(rail, 0);
  }
  {
    Vatmd_integrator_v rtl(ctx.get());
    long rail = 0;
    // The second stage does saturate on a large constant input: both clamp.
    const long m = run_integrator<Vatmd_integrator_v, F::integ_t>(
        rtl, 56,
        [&](long k) {
          if (k > 200000) return F::integ_t(-300.0);
          return atmd_from_raw<F::integ_t>(sext(rng(), 56));
        },
        300000, &rail);
    EXPECT_EQ(m, 0);
    EXPECT_GT(rail, 0);
  }
}

}  // namespace

namespace {

// The reciprocal for the two formats the core uses it in, against the HLS
// routine: random magnitudes over the whole range, powers of two, all-ones
// mantissas (rounding carries), the smallest values (saturation) and x <= 0.
template <class M, class T>
long reciprocal_mismatches(M& rtl, std::mt19937_64& rng, long n) {
  long bad_count = 0, mismatches = 0;
  for (long k = 0; k < n; ++k) {
    std::int64_t raw;
    switch (k % 6) {
      case 0:
        raw = static_cast<std::int64_t>(rng() >> (1 + rng() % 63));
        break;
      case 1:
        raw = std::int64_t(1) << (rng() % 63);
        break;
      case 2:
        raw = static_cast<std::int64_t>((std::uint64_t(1) << (1 + rng() % 62)) - 1);
        break;
      case 3:
        raw = 1 + static_cast<std::int64_t>(rng() % 64);
        break;
      case 4:
        raw = -static_cast<std::int64_t>(rng() >> 2);
        break;
      default:
        raw = static_cast<std::int64_t>(rng() >> 1);
        break;
    }
    const T x = atmd_from_raw<T>(raw);
    bool bad = false;
    const T y = atmd_hls::reciprocal(x, &bad);
    rtl.x_i = static_cast<std::uint64_t>(raw);
    rtl.eval();
    if (static_cast<std::int64_t>(rtl.y_o) != atmd_raw(y) || static_cast<bool>(rtl.bad_o) != bad)
      ++mismatches;
    bad_count += bad;
  }
  EXPECT_GT(bad_count, 0);  // the edge cases were reached
  return mismatches;
}

TEST(RtlBlocks, ReciprocalMatchesHlsInBothFormats) {
  auto ctx = std::make_unique<VerilatedContext>();
  std::mt19937_64 rng(3);
  Vatmd_reciprocal_slow slow(ctx.get());
  EXPECT_EQ((reciprocal_mismatches<Vatmd_reciprocal_slow, F::slow_t>(slow, rng, 300000)), 0);
  Vatmd_reciprocal_div div(ctx.get());
  typedef ap_fixed<64, 26, AP_RND, AP_SAT> div_t;  // the period meter's
  EXPECT_EQ((reciprocal_mismatches<Vatmd_reciprocal_div, div_t>(div, rng, 300000)), 0);
}

}  // namespace

namespace {

// One strobe every 800 clocks at the defaults (40 MHz, 50 kHz), none while
// disabled, and the count restarts on enable.
// Every shift 0..15 (13..15 count as 12) on a noisy sine with rail-to-rail
// steps: the saturation bounds and the floor of each shift reached.
TEST(RtlBlocks, ReferencePrefilterMatchesHlsAtEveryShift) {
  auto ctx = std::make_unique<VerilatedContext>();
  Vatmd_reference_prefilter rtl(ctx.get());
  std::mt19937_64 rng(7);
  long mismatches = 0, periods = 0, passthrough_errors = 0;
  for (int shift = 0; shift < 16; ++shift) {
    reset(rtl);
    atmd_hls::ReferencePrefilterState st;
    atmd_hls::reference_prefilter_reset(st);
    for (long k = 0; k < 30000; ++k) {
      std::int32_t code = static_cast<std::int32_t>(3e6 * std::sin(0.0063 * k)) +
                          static_cast<std::int32_t>(rng() % 400001) - 200000;
      if ((k / 3000) % 3 == 2) code = (k / 9000) % 2 ? (1 << 23) - 1 : -(1 << 23);
      const F::adc_t x = atmd_from_raw<F::adc_t>(code);
      const F::adc_t y = atmd_hls::reference_prefilter<F>(x, static_cast<uint8_t>(shift), st);
      if (shift == 0 && atmd_raw(y) != code) ++passthrough_errors;
      rtl.ref_i = static_cast<std::uint32_t>(code) & 0xFFFFFF;
      rtl.shift_i = static_cast<std::uint8_t>(shift);
      rtl.strobe_i = 1;
      rtl.eval();
      if (sext(rtl.ref_o, 24) != atmd_raw(y)) ++mismatches;
      clock(rtl);
      ++periods;
    }
  }
  EXPECT_EQ(periods, 480000);
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(passthrough_errors, 0);
}

// Random codes with frozen and railed stretches and random thresholds,
// counters driven to their saturation and back.
TEST(RtlBlocks, SensorMonitorMatchesHls) {
  auto ctx = std::make_unique<VerilatedContext>();
  Vatmd_sensor_monitor rtl(ctx.get());
  reset(rtl);
  atmd_hls::SensorMonitorState st;
  atmd_hls::sensor_monitor_reset(st);
  auto cfg = atmd_hls::pack_config<F>(atmd::rig_controller_defaults());
  std::mt19937_64 rng(11);
  long mismatches = 0, faults = 0, stucks = 0, clips = 0;
  std::int32_t a = 0, b = 0;
  int mode = 0;
  for (long k = 0; k < 400000; ++k) {
    if (k % 5000 == 0) {
      mode = static_cast<int>(rng() % 4);
      cfg.sensor_stuck_periods = static_cast<uint16_t>(16 + rng() % 3000);
      cfg.sensor_hold_periods = static_cast<uint16_t>(1 + rng() % 4000);
    }
    if (k == 200000) cfg.sensor_stuck_periods = 0xFFFF;  // the counter's own saturation
    const std::int32_t r1 = static_cast<std::int32_t>(rng() % 16777216) - 8388608;
    const std::int32_t r2 = static_cast<std::int32_t>(rng() % 16777216) - 8388608;
    if (mode == 0 || k % 97 == 0) a = r1;  // live, or a rare change while frozen
    if (mode != 2) b = r2;                 // mode 2: absorber frozen
    if (mode == 3 && k % 7 == 0) b = (k % 2) ? (1 << 23) - 1 : -(1 << 23);  // rails
    const auto s = atmd_hls::sensor_monitor<F>(a, b, cfg, st);
    rtl.table_i = static_cast<std::uint32_t>(a) & 0xFFFFFF;
    rtl.absorber_i = static_cast<std::uint32_t>(b) & 0xFFFFFF;
    rtl.stuck_periods_i = cfg.sensor_stuck_periods;
    rtl.hold_periods_i = cfg.sensor_hold_periods;
    rtl.strobe_i = 1;
    rtl.eval();
    if (rtl.clip_o != s.clip || rtl.stuck_o != s.stuck || rtl.fault_o != s.fault) ++mismatches;
    faults += s.fault;
    stucks += s.stuck;
    clips += s.clip;
    clock(rtl);
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(stucks, 10000);  // the stimulus reached every flag
  EXPECT_GT(clips, 1000);
  EXPECT_GT(faults, stucks);  // and the holds
}

TEST(RtlBlocks, StrobeEvery800Clocks) {
  Vatmd_strobe s;
  s.clk_i = 0;
  s.enable_i = 0;
  s.rst_ni = 1;
  s.eval();
  s.rst_ni = 0;
  s.eval();
  s.rst_ni = 1;
  s.eval();
  long last = -1, strobes = 0, bad = 0;
  for (long n = 0; n < 100000; ++n) {
    s.enable_i = n >= 1000 && !(n >= 50000 && n < 50500);
    atmd_tb::clock(s);
    if (!s.strobe_o) continue;
    if (n <= 1000 || (n > 50000 && n <= 50500)) ++bad;  // disabled
    const bool across_pause = last < 50000 && n > 50000;
    if (last >= 0 && !across_pause && n - last != 800) ++bad;
    last = n;
    ++strobes;
  }
  EXPECT_EQ(bad, 0);
  EXPECT_GE(strobes, 120);  // (49 000 + 49 500) / 800 = 123, less the restart
}

}  // namespace
