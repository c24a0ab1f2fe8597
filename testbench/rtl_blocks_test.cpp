// SPDX-License-Identifier: Apache-2.0
// RTL blocks against the HLS model, bit for bit, on random stimuli that cover
// the formats' full ranges (saturation included) and on realistic signals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <random>

#include "Vatmd_reciprocal.h"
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

}  // namespace

namespace {

// The reciprocal for the two formats the core uses it in, against the HLS
// routine: random magnitudes over the whole range, powers of two, all-ones
// mantissas (rounding carries), the smallest values (saturation) and x <= 0.
// Each from its start_i to done_o; clocks counted (the meter's and the
// engine's budgets assume them).
template <class T>
long reciprocal_mismatches(Vatmd_reciprocal& rtl, int frac, std::mt19937_64& rng, long n,
                           long* max_clocks) {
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
    rtl.f_i = static_cast<std::uint8_t>(frac);
    rtl.start_i = 1;
    clock(rtl);
    rtl.start_i = 0;
    rtl.x_i = 0x5555555555555555ull;  // the input is taken at the start only
    long clocks = 1;
    while (!rtl.done_o && clocks < 200) {
      clock(rtl);
      ++clocks;
    }
    *max_clocks = std::max(*max_clocks, clocks);
    if (!rtl.done_o || static_cast<std::int64_t>(rtl.y_o) != atmd_raw(y) ||
        static_cast<bool>(rtl.bad_o) != bad)
      ++mismatches;
    bad_count += bad;
  }
  EXPECT_GT(bad_count, 0);  // the edge cases were reached
  return mismatches;
}

TEST(RtlBlocks, ReciprocalMatchesHlsInBothFormats) {
  auto ctx = std::make_unique<VerilatedContext>();
  std::mt19937_64 rng(3);
  Vatmd_reciprocal rtl(ctx.get());
  rtl.clear_i = 0;
  rtl.start_i = 0;
  rtl.clk_i = 0;
  rtl.rst_ni = 1;
  rtl.eval();
  rtl.rst_ni = 0;
  rtl.eval();
  rtl.rst_ni = 1;
  rtl.eval();
  long clocks = 0;
  EXPECT_EQ((reciprocal_mismatches<F::slow_t>(rtl, 44, rng, 300000, &clocks)), 0);
  typedef ap_fixed<64, 26, AP_RND, AP_SAT> div_t;  // the period meter's
  EXPECT_EQ((reciprocal_mismatches<div_t>(rtl, 38, rng, 300000, &clocks)), 0);
  std::printf("reciprocal: %ld clocks from start to done\n", clocks);
  EXPECT_LE(clocks, 50);  // atmd_reciprocal.sv's count (the meter's bound uses it)
}

}  // namespace

namespace {

// One strobe every 800 clocks at the defaults (40 MHz, 50 kHz), none while
// disabled, and the count restarts on enable.
// Every shift 0..15 (13..15 count as 12) on a noisy sine with rail-to-rail
// steps: the saturation bounds and the floor of each shift reached. An
// update takes four clocks after its strobe (valid_o, then ref_o held); the
// inputs are taken at the strobe only; strobes four (the closest the block
// takes) or five clocks apart.
TEST(RtlBlocks, ReferencePrefilterMatchesHlsAtEveryShift) {
  auto ctx = std::make_unique<VerilatedContext>();
  Vatmd_reference_prefilter rtl(ctx.get());
  rtl.clear_i = 0;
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
      clock(rtl);
      rtl.strobe_i = 0;
      rtl.ref_i = static_cast<std::uint32_t>(rng()) & 0xFFFFFF;  // taken at the strobe only
      rtl.shift_i = static_cast<std::uint8_t>(rng() % 16);
      int clocks = 1;
      while (!rtl.valid_o && clocks < 8) {
        clock(rtl);
        ++clocks;
      }
      if (clocks != 4 || sext(rtl.ref_o, 24) != atmd_raw(y)) ++mismatches;
      if (k % 2) clock(rtl);  // ref_o holds past valid_o
      if (sext(rtl.ref_o, 24) != atmd_raw(y)) ++mismatches;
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
  rtl.clear_i = 0;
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
  // Its own context: without one, the model takes the thread's default,
  // which after an earlier test's context was destroyed is left dangling
  // (the whole binary run in one process hung here).
  auto ctx = std::make_unique<VerilatedContext>();
  Vatmd_strobe s(ctx.get());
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
