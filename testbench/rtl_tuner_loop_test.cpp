// SPDX-License-Identifier: Apache-2.0
// The self-tuner in the RTL core (rtl/atmd_core.sv with rtl/atmd_tuner.sv),
// in closed loop with the rig plant beside the HLS core in its own loop:
// the same DAC code and status flags every period, the tuner's updates
// happening and the attenuation rising as the HLS core's does
// (tests/hls_tuner_core_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "analysis/robustness.hpp"
#include "analysis/sine_fit.hpp"
#include "analysis/steady_state.hpp"
#include "host/hls_controller_port.hpp"
#include "rtl_controller_port.hpp"
#include "sim/closed_loop.hpp"

namespace {

using atmd::LoopSample;
using atmd::LoopSetup;

LoopSetup rig(double fe, double k2_rel, atmd::Measurement m) {
  LoopSetup s;
  s.controller.beta_poly = {-7.0, -0.3};  // the nominal characterization (tests/tuner_test.cpp)
  s.controller.measurement = m;
  s.controller.tuner_enable = true;
  s.rig = atmd::perturbed(s.rig, {0.0, k2_rel, 0.0, 1.0});
  s.fe_of_t = [fe](double) { return fe; };
  s.start_steady = true;
  return s;
}

bool same_flags(const atmd::ControllerTrace& h, const atmd::ControllerTrace& r) {
  return h.sensor.fault == r.sensor.fault && h.sensor.stuck == r.sensor.stuck &&
         h.sensor.clip == r.sensor.clip && h.ref_lost == r.ref_lost && h.fe_valid == r.fe_valid &&
         h.out.limited == r.out.limited && h.out.dac_saturated == r.out.dac_saturated &&
         h.window_on == r.window_on;
}

typedef atmd_hls::DefaultFormats F;

// Both cores in their loops, compared every period (DAC code and flags).
struct Pair {
  LoopSetup s;
  atmd_hls::HlsControllerPort* hp;
  atmd_tb::RtlControllerPort* rp;
  std::unique_ptr<atmd::ClosedLoop> hls, rtl;
  long periods = 0, mismatches = 0, first = -1;
  explicit Pair(const LoopSetup& setup) : s(setup) {
    auto h = std::make_unique<atmd_hls::HlsControllerPort>(s.controller);
    auto r = std::make_unique<atmd_tb::RtlControllerPort>(s.controller);
    hp = h.get();
    rp = r.get();
    hls = std::make_unique<atmd::ClosedLoop>(s, std::move(h));
    rtl = std::make_unique<atmd::ClosedLoop>(s, std::move(r));
  }
  // seconds of both loops; the RTL loop's a1 amplitude over the run
  double run(double seconds) {
    const long n = std::lround(seconds / s.controller.Ts);
    atmd::SineFit f;
    for (long k = 0; k < n; ++k, ++periods) {
      const LoopSample& h = hls->step();
      const LoopSample& r = rtl->step();
      if (h.out.dac_code != r.out.dac_code || !same_flags(h.out.trace, r.out.trace)) {
        ++mismatches;
        if (first < 0) first = periods;
      }
      f.add(r.phase, r.a1);
    }
    return std::abs(f.amplitude());
  }
  atmd_hls::CoreState& st() { return hp->state(); }
  atmd_tb::RtlCore& core() { return rp->core(); }
  std::uint32_t rtl_reg(std::uint32_t a) { return core().axi_read(a); }
};

constexpr std::uint32_t kTunerStatus = 0x074, kTunerLooks = 0x070;

// k2 +3 %, relative measurement, from the design set: both cores in closed
// loop, the same DAC code and flags every period, throughout.
//   1.2 s learning: the tuner's first updates (the HLS core alone: the
//     first at 0.5 s, the second at 1.0 s), TUNER_UPDATES and TUNER_LOOKS
//     equal to the HLS core's, the attenuation of 1.0-1.2 s at least 20 dB
//     (2 dB in the first 0.2 s; the HLS core alone: 25 dB there, 40 dB at
//     1.8-2.0 s, 59 dB at 4 s: DISABLED_ test below);
//   then the host commands over AXI4-Lite (TUNER_CTRL, TUNER_BIN,
//     TUNER_STIFFNESS, TUNER_BETA) and core_tuner_* on the HLS core between
//     the same two periods: freeze 0.1 s (the frozen bit), unfreeze, every
//     bin read equal to core_tuner_save's, reset to design 0.05 s (every
//     bin reads 0), the saved table restored bin by bin (core_tuner_load)
//     0.1 s. 1.45 s of the Verilated core (72 500 periods): 1.5 to 4
//     minutes on this two-core machine, shared (1.7 s took 4.4 minutes
//     with two other simulations beside it).
TEST(RtlTunerLoop, SameCodeAsTheHlsCoreLearningAndUnderHostCommands) {
  Pair p(rig(50.0, 0.03, atmd::Measurement::Relative));
  const double passive = atmd::passive_amplitude(p.s, 50.0);
  const double first_db = 20.0 * std::log10(passive / p.run(0.2));
  p.run(0.8);
  const double learned_db = 20.0 * std::log10(passive / p.run(0.2));
  const std::uint32_t u0 = p.st().tuner.updates(), l0 = p.st().tuner.looks();
  EXPECT_LT(first_db, 10.0);  // the design set on this plant
  EXPECT_GE(u0, 2u);
  EXPECT_GE(learned_db, 20.0);
  EXPECT_EQ(p.rtl_reg(atmd_hls::kRegTunerUpdates), u0);
  EXPECT_EQ(p.rtl_reg(kTunerLooks), p.st().tuner.looks());
  EXPECT_EQ(p.mismatches, 0) << "first differing period " << p.first;
  // Freeze
  p.core().tuner_command(atmd_hls::kTunerCmdFreeze);
  atmd_hls::core_tuner_freeze(p.st(), true);
  EXPECT_EQ(p.rtl_reg(kTunerStatus) >> 9 & 1u, 1u);
  EXPECT_TRUE(p.st().tuner.frozen());
  p.run(0.1);
  p.core().tuner_command(atmd_hls::kTunerCmdUnfreeze);
  atmd_hls::core_tuner_freeze(p.st(), false);
  EXPECT_EQ(p.rtl_reg(kTunerStatus) >> 9 & 1u, 0u);
  // Save: every bin read over AXI equals the HLS core's saved table.
  const int bins = static_cast<int>(p.rtl_reg(kTunerStatus) & 0x1FFu);
  ASSERT_EQ(bins, p.st().tuner.bins());
  std::vector<atmd_hls::TunerBinT<F>> saved(static_cast<size_t>(bins));
  ASSERT_TRUE(atmd_hls::core_tuner_save(p.st(), saved.data(), bins));
  int learned_bins = 0, differ = 0;
  for (int b = 0; b < bins; ++b) {
    std::int64_t rs = 0, rb = 0;
    p.core().tuner_read_bin(b, &rs, &rb);
    const atmd_hls::TunerBinT<F>& h = saved[static_cast<size_t>(b)];
    differ += rs != atmd_raw(h.stiffness) || rb != atmd_raw(h.beta);
    learned_bins += rs != 0 || rb != 0;
  }
  EXPECT_EQ(differ, 0);
  EXPECT_GT(learned_bins, 0);
  // Reset to design: the table cleared on both.
  p.core().tuner_command(atmd_hls::kTunerCmdResetToDesign);
  atmd_hls::core_tuner_reset_to_design(p.st());
  p.run(0.05);
  for (int b = 0; b < bins; ++b) {
    std::int64_t rs = 1, rb = 1;
    p.core().tuner_read_bin(b, &rs, &rb);
    differ += rs != 0 || rb != 0;
  }
  EXPECT_EQ(differ, 0) << "a bin left after the reset to design";
  // Restore: bin by bin over AXI, whole on the HLS core.
  for (int b = 0; b < bins; ++b)
    p.core().tuner_load_bin(b, atmd_raw(saved[static_cast<size_t>(b)].stiffness),
                            atmd_raw(saved[static_cast<size_t>(b)].beta));
  ASSERT_TRUE(atmd_hls::core_tuner_load(p.st(), saved.data(), bins));
  p.run(0.1);
  std::printf(
      "RTL tuner loop: %ld periods, %ld mismatches (first %ld); %u updates and %u looks "
      "in the first 1.2 s, %u and %u at the end; attenuation %.1f dB in the first 0.2 s, "
      "%.1f dB at 1.0-1.2 s; %d of %d bins learned\n",
      p.periods, p.mismatches, p.first, u0, l0, p.st().tuner.updates(), p.st().tuner.looks(),
      first_db, learned_db, learned_bins, bins);
  EXPECT_EQ(p.mismatches, 0) << "first differing period " << p.first;
  EXPECT_EQ(p.rtl_reg(atmd_hls::kRegTunerUpdates), p.st().tuner.updates());
  EXPECT_EQ(p.rtl_reg(kTunerLooks), p.st().tuner.looks());
}

// The same loop for 4 s (200 000 periods, about five minutes here: run it
// with --gtest_also_run_disabled_tests): measured 0 mismatches, 10
// updates, 59 dB in the last 0.2 s.
TEST(RtlTunerLoop, DISABLED_FourSecondsReachFortyDecibels) {
  Pair p(rig(50.0, 0.03, atmd::Measurement::Relative));
  const double passive = atmd::passive_amplitude(p.s, 50.0);
  p.run(3.8);
  const double last_db = 20.0 * std::log10(passive / p.run(0.2));
  std::printf(
      "RTL tuner loop, 4 s: %ld periods, %ld mismatches (first %ld); %u updates; %.1f dB "
      "in the last 0.2 s\n",
      p.periods, p.mismatches, p.first, p.st().tuner.updates(), last_db);
  EXPECT_EQ(p.mismatches, 0) << "first differing period " << p.first;
  EXPECT_GT(p.st().tuner.updates(), 0u);
  EXPECT_EQ(p.rtl_reg(atmd_hls::kRegTunerUpdates), p.st().tuner.updates());
  EXPECT_GE(last_db, 40.0);
}

}  // namespace
