// SPDX-License-Identifier: Apache-2.0
// The core's pins as a board meets them: the state after reset, the reset
// synchronizer, a level strobe, a strobe while busy, RESTART's effect on the
// DAC, every CTRL combination, a COMMIT cancelled by RESTART, the
// configuration pass (the reset configuration in the shadow, the engine's
// first set from it, a COMMIT answered after its pass), and the
// synchronized-strobe build.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>

#include "Vatmd_core_sync.h"
#include "atmd_core.hpp"
#include "coefficient_engine.hpp"
#include "host/pack_config.hpp"
#include "host/register_map.hpp"
#include "rtl_core.hpp"
#include "sim/loop_setup.hpp"
#include "verilated.h"
#include "verilator_harness.hpp"

namespace atmd_tb {
namespace {

using atmd_hls::kRegCtrl;
using atmd_hls::kRegStatus;

std::uint32_t status_bit(const char* name) {
  const auto& bits = atmd_hls::status_bits();
  for (size_t k = 0; k < bits.size(); ++k)
    if (std::string(bits[k].first) == name) return 1u << k;
  ADD_FAILURE() << "no status bit " << name;
  return 0;
}

std::uint32_t reg(const char* name) {
  for (const auto& r : atmd_hls::status_registers())
    if (std::string(r.name) == name) return r.address;
  for (const auto& f : atmd_hls::config_fields())
    if (std::string(f.name) == name) return f.address;
  ADD_FAILURE() << "no register " << name;
  return 0;
}

const atmd_hls::CoreConfig& rig_config() {
  static const atmd_hls::CoreConfig c = [] {
    atmd::LoopSetup rig;
    return atmd_hls::pack_config<atmd_hls::DefaultFormats>(rig.controller);
  }();
  return c;
}

// rst_ni pulsed, nothing loaded: the reset configuration in force.
void reset_only(RtlCore& core) {
  Vatmd_core& m = core.model();
  m.rst_ni = 0;
  m.eval();
  core.tick();
  m.rst_ni = 1;
  m.eval();
}

// A 50 Hz reference and table/absorber signals that open the window.
struct Drive {
  double phase = 0;
  void step(RtlCore& core, atmd_hls::VectorRow& row) {
    phase += 2 * M_PI * 50.0 * 20e-6;
    const auto a = static_cast<std::int32_t>(std::lround(2e5 * std::sin(phase)));
    core.step(a, -a, static_cast<std::int32_t>(std::lround(3e6 * std::sin(phase))), row);
  }
};

TEST(RtlPins, AfterResetTheOutputIsOffUntilSoftwareEnablesIt) {
  RtlCore core(RtlCore::Pacing::Fast);
  reset_only(core);
  EXPECT_EQ(core.axi_read(reg("enable")), 0u) << "ENABLE resets to 0";
  atmd_hls::VectorRow row{};
  Drive d;
  long nonzero = 0;
  for (int n = 0; n < 25000; ++n) {  // 0.5 s: a valid estimate, gains, the window's frequency
    d.step(core, row);
    nonzero += row.v[atmd_hls::kDac] != 0 || row.v[atmd_hls::kActive] != 0;
  }
  EXPECT_EQ(nonzero, 0);
  EXPECT_NE(row.v[atmd_hls::kFeValid], 0) << "the core runs, only the output is off";
  // Enabled by software: the output comes on.
  EXPECT_EQ(core.axi_write(reg("enable"), 1u), 0);
  EXPECT_EQ(core.axi_write(kRegCtrl, atmd_hls::kCtrlCommit), 0);
  for (int n = 0; n < 10000; ++n) {
    d.step(core, row);
    nonzero += row.v[atmd_hls::kActive] != 0;
  }
  EXPECT_GT(nonzero, 0);
}

// After reset the core writes the reset configuration into its shadow RAM
// itself (no LOAD): every word reads back as the packed reset configuration.
TEST(RtlPins, AfterResetTheShadowHoldsTheResetConfiguration) {
  RtlCore core(RtlCore::Pacing::Fast);
  reset_only(core);
  const auto words = atmd_hls::config_words(atmd_hls::reset_config());
  for (size_t k = 0; k < words.size(); ++k)
    EXPECT_EQ(core.axi_read(atmd_hls::kRegConfigBase + 4u * static_cast<std::uint32_t>(k)),
              words[k])
        << "word " << k;
}

// The engine's first run after reset reads the reset configuration from its
// input banks, filled by the reset's configuration pass: the set that lands
// is the HLS engine's for that configuration at its fa.
TEST(RtlPins, TheFirstSetAfterResetIsComputedFromThePassedResetConfiguration) {
  RtlCore core(RtlCore::Pacing::Fast);
  reset_only(core);
  atmd_hls::VectorRow row{};
  for (int n = 0; n < atmd_hls::kCoefficientLatency + 2; ++n) core.step(0, 0, 0, row);
  const atmd_hls::CoreConfig& cfg = atmd_hls::reset_config();
  atmd_hls::EngineRun run{};
  const auto set = atmd_hls::run_coefficient_engine<atmd_hls::DefaultFormats>(cfg.fa_hz, cfg, &run);
  EXPECT_EQ(row.v[atmd_hls::kGp], atmd_raw(set.gains.g_p));
  EXPECT_EQ(row.v[atmd_hls::kGv], atmd_raw(set.gains.g_v));
  EXPECT_EQ(row.v[atmd_hls::kGamma], atmd_raw(set.gains.gamma_n));
  EXPECT_EQ(row.v[atmd_hls::kBeta], atmd_raw(set.gains.beta_n));
  EXPECT_NE(row.v[atmd_hls::kGp], 0) << "a set landed";
}

// Clocks from a CTRL write's handshake to its response.
int ctrl_response_clocks(RtlCore& core, std::uint32_t value) {
  Vatmd_core& m = core.model();
  m.s_axil_awaddr_i = kRegCtrl;
  m.s_axil_wdata_i = value;
  m.s_axil_wstrb_i = 0xF;
  m.s_axil_awvalid_i = m.s_axil_wvalid_i = 1;
  m.s_axil_bready_i = 1;
  m.eval();
  for (int guard = 0; !(m.s_axil_awready_o && m.s_axil_wready_o) && guard < 1000; ++guard)
    core.tick();
  core.tick();
  m.s_axil_awvalid_i = m.s_axil_wvalid_i = 0;
  m.eval();
  int n = 0;
  while (!m.s_axil_bvalid_o && n < 1000) {
    core.tick();
    ++n;
  }
  core.tick();
  return n;
}

// A COMMIT answers once its check pass (one shadow word per clock) is done,
// a RESTART | LOAD once its check and its copy into the configuration in
// force are (two passes: the restart follows the copy), so a master holding
// the response knows the command taken; a plain RESTART has no pass and
// answers at once.
TEST(RtlPins, ACommitIsAnsweredAfterItsConfigurationPass) {
  RtlCore core(RtlCore::Pacing::Fast);
  core.power_on(rig_config());
  const int words = atmd_hls::config_word_count();
  const int commit = ctrl_response_clocks(core, atmd_hls::kCtrlCommit);
  EXPECT_GE(commit, words);
  EXPECT_LE(commit, words + 8);
  const int load = ctrl_response_clocks(core, atmd_hls::kCtrlRestart | atmd_hls::kCtrlLoad);
  EXPECT_GE(load, 2 * words);
  EXPECT_LE(load, 2 * words + 12);
  EXPECT_LE(ctrl_response_clocks(core, atmd_hls::kCtrlRestart), 2);
  std::printf("CTRL response: COMMIT %d, RESTART | LOAD %d clocks (%d configuration words)\n",
              commit, load, words);
}

TEST(RtlPins, ResetIsReleasedSynchronouslyTwoClocksLater) {
  RtlCore core(RtlCore::Pacing::Fast);
  Vatmd_core& m = core.model();
  m.s_axil_arvalid_i = 1;
  m.s_axil_araddr_i = atmd_hls::kRegId;
  m.rst_ni = 0;
  m.eval();
  core.tick();
  m.rst_ni = 1;
  m.eval();
  int low = 0;
  while (!m.s_axil_arready_o && low < 10) {
    core.tick();
    ++low;
  }
  EXPECT_EQ(low, 3) << "two synchronizer clocks, then READY's register";
  core.tick();  // the handshake
  m.s_axil_arvalid_i = 0;
  m.eval();
  for (int k = 0; k < 3; ++k) core.tick();
}

// Strobe held high for `high` clocks; returns the valid_o pulses seen over
// `clocks` clocks from its rise.
int samples_for_strobe(Vatmd_core& m, RtlCore& core, int high, int clocks) {
  int valid = 0;
  for (int k = 0; k < clocks; ++k) {
    m.strobe_i = k < high;
    m.eval();
    core.tick();
    valid += m.valid_o;
  }
  m.strobe_i = 0;
  m.eval();
  return valid;
}

TEST(RtlPins, ALevelStrobeStartsOneSample) {
  RtlCore core(RtlCore::Pacing::Fast);
  core.power_on(rig_config());
  Vatmd_core& m = core.model();
  for (int k = 0; k < 4000; ++k) core.tick();  // the first set computed
  const std::uint32_t before = core.axi_read(reg("periods"));
  EXPECT_EQ(samples_for_strobe(m, core, 1500, 3000), 1) << "data-ready held high 1 500 clocks";
  EXPECT_EQ(core.axi_read(reg("periods")), before + 1);
  EXPECT_EQ(core.axi_read(reg("strobe_overruns")), 0u);
}

TEST(RtlPins, AStrobeWhileBusyIsCountedAndFlagged) {
  RtlCore core(RtlCore::Pacing::Fast);
  core.power_on(rig_config());
  Vatmd_core& m = core.model();
  for (int k = 0; k < 4000; ++k) core.tick();
  const std::uint32_t overrun = status_bit("strobe_overrun");
  EXPECT_EQ(core.axi_read(kRegStatus) & overrun, 0u);
  int valid = 0;
  for (int k = 0; k < 1000; ++k) {  // edges at 0 and 50: the second in flight
    m.strobe_i = k == 0 || k == 50;
    m.eval();
    core.tick();
    valid += m.valid_o;
  }
  m.strobe_i = 0;
  EXPECT_EQ(valid, 1);
  EXPECT_EQ(core.axi_read(reg("strobe_overruns")), 1u);
  EXPECT_NE(core.axi_read(kRegStatus) & overrun, 0u);
  core.restart();
  EXPECT_EQ(core.axi_read(kRegStatus) & overrun, 0u) << "RESTART clears the flag";
  EXPECT_EQ(core.axi_read(reg("strobe_overruns")), 1u) << "the count stays";
}

TEST(RtlPins, RestartBringsTheDacToZeroAtOnce) {
  RtlCore core(RtlCore::Pacing::Fast);
  core.power_on(rig_config());
  atmd_hls::VectorRow row{};
  Drive d;
  for (int n = 0; n < 40000 && row.v[atmd_hls::kDac] == 0; ++n) d.step(core, row);
  for (int n = 0; n < 5000; ++n) d.step(core, row);
  Vatmd_core& m = core.model();
  ASSERT_NE(m.dac_o, 0) << "the output is on before the restart";
  core.axi_write(kRegCtrl, atmd_hls::kCtrlRestart);  // returns after its B
  EXPECT_EQ(m.dac_o, 0);
  EXPECT_EQ(m.active_o, 0);
}

TEST(RtlPins, ARestartInAnyClockOfASampleLeavesTheDacAtZero) {
  // A RESTART lands at every clock offset around the fast path's done (valid_o
  // at 171): the sample in flight is dropped, and its done must not write
  // its code after the RESTART zeroed the DAC (it did at one offset).
  RtlCore core(RtlCore::Pacing::Fast);
  core.power_on(rig_config());
  Vatmd_core& m = core.model();
  atmd_hls::VectorRow row{};
  Drive d;
  for (int offset = 150; offset <= 180; offset += 1) {
    for (int n = 0; n < 40000 && row.v[atmd_hls::kDac] == 0; ++n) d.step(core, row);
    for (int n = 0; n < 200; ++n) d.step(core, row);
    ASSERT_NE(m.dac_o, 0) << "the output is on before the restart";
    m.strobe_i = 1;  // one more sample, by hand
    core.tick();
    m.strobe_i = 0;
    for (int k = 1; k < offset; ++k) core.tick();
    core.axi_write(kRegCtrl, atmd_hls::kCtrlRestart);
    for (int k = 0; k < 400; ++k) core.tick();
    EXPECT_EQ(m.dac_o, 0) << "RESTART " << offset << " clocks after the strobe";
    row.v[atmd_hls::kDac] = 0;
  }
}

TEST(RtlPins, AStrobeRightAfterARestartIsASample) {
  // The state is cleared in the RESTART's clock (the fast path's written
  // mask), so a strobe in any clock after it starts a sample with the usual
  // latency; it is not dropped, and not counted as an overrun. (The core
  // once ran a 32-clock clear program there, and a strobe inside it started
  // the sample program over the clear.)
  RtlCore core(RtlCore::Pacing::Fast);
  core.power_on(rig_config());
  Vatmd_core& m = core.model();
  atmd_hls::VectorRow row{};
  Drive d;
  for (int n = 0; n < 2000; ++n) d.step(core, row);
  const std::uint32_t overruns = core.axi_read(reg("strobe_overruns"));
  for (int wait = 0; wait <= 40; ++wait) {
    for (int k = 0; k < 900; ++k) core.tick();  // idle
    ASSERT_EQ(core.axi_write(kRegCtrl, atmd_hls::kCtrlRestart), 0);  // returns after its B
    for (int k = 0; k < wait; ++k) core.tick();
    m.strobe_i = 1;
    core.tick();
    m.strobe_i = 0;
    int latency = 1;
    while (!m.valid_o && latency < 400) {
      core.tick();
      ++latency;
    }
    EXPECT_EQ(latency, 171) << "a strobe " << wait << " clocks after the RESTART's response";
  }
  EXPECT_EQ(core.axi_read(reg("strobe_overruns")), overruns);
}

// A strobe edge in the very clock a RESTART takes effect is taken in the
// next clock (valid_o one clock later than usual), not dropped and not an
// overrun; one a clock earlier is a sample that the RESTART drops (as any
// sample in flight); one a clock later is an ordinary sample.
TEST(RtlPins, AStrobeInTheClockOfARestartIsTakenInTheNext) {
  RtlCore core(RtlCore::Pacing::Fast);
  core.power_on(rig_config());
  Vatmd_core& m = core.model();
  atmd_hls::VectorRow row{};
  Drive d;
  for (int n = 0; n < 40000 && row.v[atmd_hls::kDac] == 0; ++n) d.step(core, row);
  for (int n = 0; n < 500; ++n) d.step(core, row);
  // A CTRL RESTART written from an idle bus at clock 0, a one-clock strobe
  // at clock `strobe_at` (< 0: none); returns the clock whose edge zeroed
  // the DAC (the restart's) and the strobe-to-valid_o latency (0: none).
  struct Outcome {
    int restart_at = -1, latency = 0;
  };
  auto run = [&](int strobe_at) {
    Outcome o;
    for (int n = 0; n < 40000 && m.dac_o == 0; ++n) d.step(core, row);  // the output on again
    // The sample done (valid_o); the meter's arithmetic too after 300
    // clocks (the engine may run on for periods: not waited for, or the
    // strobe watchdog would trip).
    for (int k = 0; k < 300; ++k) core.tick();
    EXPECT_NE(m.dac_o, 0);
    m.s_axil_awaddr_i = kRegCtrl;
    m.s_axil_wdata_i = atmd_hls::kCtrlRestart;
    m.s_axil_wstrb_i = 0xF;
    m.s_axil_awvalid_i = m.s_axil_wvalid_i = 1;
    m.s_axil_bready_i = 1;
    int strobe_edge_clock = -1;
    for (int c = 0; c < 600; ++c) {
      m.strobe_i = c == strobe_at;
      m.eval();
      const bool handshake = m.s_axil_awvalid_i && m.s_axil_awready_o && m.s_axil_wready_o;
      const bool dac_on = m.dac_o != 0;
      core.tick();
      if (handshake) m.s_axil_awvalid_i = m.s_axil_wvalid_i = 0;
      if (dac_on && m.dac_o == 0 && o.restart_at < 0) o.restart_at = c;
      if (c == strobe_at) strobe_edge_clock = c;
      if (m.valid_o && strobe_edge_clock >= 0 && o.latency == 0) o.latency = c - strobe_edge_clock + 1;
    }
    m.strobe_i = 0;
    m.eval();
    return o;
  };
  const std::uint32_t overruns = core.axi_read(reg("strobe_overruns"));
  const int r = run(-1).restart_at;
  ASSERT_GT(r, 0) << "the RESTART zeroes the DAC";
  const Outcome before = run(r - 1), same = run(r), after = run(r + 1);
  EXPECT_EQ(same.restart_at, r);
  EXPECT_EQ(before.latency, 0) << "a sample the RESTART drops";
  EXPECT_EQ(same.latency, 172) << "taken in the clock after the RESTART's";
  EXPECT_EQ(after.latency, 171);
  EXPECT_EQ(core.axi_read(reg("strobe_overruns")), overruns) << "none is an overrun";
}

TEST(RtlPins, EveryCtrlCombinationHasItsMeaning) {
  RtlCore core(RtlCore::Pacing::Fast);
  core.power_on(rig_config());
  atmd_hls::VectorRow row{};
  // No crossings: once the boot set has landed, nothing is pending.
  for (int n = 0; n < atmd_hls::kCoefficientLatency + 2; ++n) core.step(0, 0, 0, row);
  const std::uint32_t swap = status_bit("swap_pending"), pending = status_bit("commit_pending");
  ASSERT_EQ(core.axi_read(kRegStatus) & (swap | pending), 0u);
  for (std::uint32_t v : {3u, 4u, 5u, 7u}) {
    EXPECT_EQ(core.axi_write(kRegCtrl, v), 2) << "CTRL = " << v << " refused";
    EXPECT_EQ(core.axi_read(kRegStatus) & (swap | pending), 0u) << "CTRL = " << v << " did nothing";
  }
  EXPECT_EQ(core.axi_write(kRegCtrl, 0u), 0) << "0: no command";
  EXPECT_EQ(core.axi_write(kRegCtrl, 0x7u, 0x2), 0) << "lane 0 not written: no command";
  EXPECT_EQ(core.axi_read(kRegStatus) & (swap | pending), 0u);
  EXPECT_EQ(core.axi_write(kRegCtrl, atmd_hls::kCtrlCommit), 0);
  EXPECT_NE(core.axi_read(kRegStatus) & pending, 0u) << "1: COMMIT";
  core.step(0, 0, 0, row);
  EXPECT_NE(core.axi_read(kRegStatus) & swap, 0u) << "the committed set is being computed";
  for (int n = 0; n < 5; ++n) core.step(0, 0, 0, row);
  EXPECT_EQ(core.axi_write(kRegCtrl, atmd_hls::kCtrlRestart), 0);
  EXPECT_NE(core.axi_read(kRegStatus) & swap, 0u) << "2: RESTART (the first set computed anew)";
  for (int n = 0; n < 5; ++n) core.step(0, 0, 0, row);
  EXPECT_EQ(core.axi_write(kRegCtrl, atmd_hls::kCtrlRestart | atmd_hls::kCtrlLoad), 0);
  EXPECT_NE(core.axi_read(kRegStatus) & swap, 0u) << "6: RESTART | LOAD";
}

TEST(RtlPins, ARestartCancellingACommitIsReported) {
  RtlCore core(RtlCore::Pacing::Fast);
  core.power_on(rig_config());
  atmd_hls::VectorRow row{};
  for (int n = 0; n < atmd_hls::kCoefficientLatency + 2; ++n) core.step(0, 0, 0, row);
  const std::uint32_t cancelled = status_bit("commit_cancelled");
  EXPECT_EQ(core.axi_write(kRegCtrl, atmd_hls::kCtrlCommit), 0);
  EXPECT_EQ(core.axi_write(kRegCtrl, atmd_hls::kCtrlRestart), 0);
  EXPECT_NE(core.axi_read(kRegStatus) & cancelled, 0u);
  core.step(0, 0, 0, row);
  EXPECT_NE(core.axi_read(kRegStatus) & cancelled, 0u) << "held";
  EXPECT_EQ(core.axi_write(kRegCtrl, atmd_hls::kCtrlCommit), 0);
  EXPECT_EQ(core.axi_read(kRegStatus) & cancelled, 0u) << "cleared by the next COMMIT";
  // With LOAD the pending COMMIT's shadow is what the restart loads: no report.
  core.step(0, 0, 0, row);
  EXPECT_EQ(core.axi_write(kRegCtrl, atmd_hls::kCtrlCommit), 0);
  EXPECT_EQ(core.axi_write(kRegCtrl, atmd_hls::kCtrlRestart | atmd_hls::kCtrlLoad), 0);
  EXPECT_EQ(core.axi_read(kRegStatus) & cancelled, 0u);
}

// A two-word field with only its low word written since the last COMMIT is
// refused whole (reason 63); with both words it goes in.
TEST(RtlPins, AHalfWrittenTwoWordFieldIsRejected) {
  RtlCore core(RtlCore::Pacing::Fast);
  core.power_on(rig_config());
  atmd_hls::VectorRow row{};
  core.step(0, 0, 0, row);
  const std::uint32_t k2 = reg("k2_n"), reason = reg("config_reject_reason");
  const std::uint32_t lo = core.axi_read(k2), hi = core.axi_read(k2 + 4);
  EXPECT_EQ(core.axi_write(k2, lo ^ 0x100u), 0);  // a small change of the low word alone
  EXPECT_EQ(core.axi_write(kRegCtrl, atmd_hls::kCtrlCommit), 0);
  core.step(0, 0, 0, row);
  EXPECT_EQ(row.v[atmd_hls::kConfigRejected], 1);
  EXPECT_EQ(core.axi_read(reason), 63u);
  // Both words (high first: either order) since the last COMMIT: applied.
  EXPECT_EQ(core.axi_write(k2 + 4, hi), 0);
  EXPECT_EQ(core.axi_write(k2, lo), 0);
  EXPECT_EQ(core.axi_write(kRegCtrl, atmd_hls::kCtrlCommit), 0);
  core.step(0, 0, 0, row);
  EXPECT_EQ(row.v[atmd_hls::kConfigRejected], 0);
  EXPECT_EQ(core.axi_read(reason), 0u);
  // The record restarts at each COMMIT: the high word alone now is half.
  EXPECT_EQ(core.axi_write(k2 + 4, hi), 0);
  EXPECT_EQ(core.axi_write(kRegCtrl, atmd_hls::kCtrlCommit), 0);
  core.step(0, 0, 0, row);
  EXPECT_EQ(core.axi_read(reason), 63u);
}

// Strobes stop for 10 ms with the output on: after WATCHDOG (4 000) clocks
// the DAC is stepped to 0 and STATUS.strobe_watchdog set; when strobes
// return, the first edge restarts the datapath and the core runs on bit
// for bit as an HLS core restarted there.
TEST(RtlPins, StrobesStoppingTripTheWatchdogAndTheCoreResumesFromTheSafeState) {
  RtlCore core(RtlCore::Pacing::Real);
  const atmd_hls::CoreConfig& cfg = rig_config();
  core.power_on(cfg);
  atmd_hls::VectorRow row{};
  Drive d;
  for (int n = 0; n < 40000 && row.v[atmd_hls::kDac] == 0; ++n) d.step(core, row);
  for (int n = 0; n < 3000; ++n) d.step(core, row);
  Vatmd_core& m = core.model();
  const int held = static_cast<std::int16_t>(m.dac_o);
  ASSERT_NE(held, 0);
  const std::uint32_t wd = status_bit("strobe_watchdog");
  EXPECT_EQ(core.axi_read(kRegStatus) & wd, 0u);
  long clocks = 0, zero_at = -1, steps = 0, trip_at = -1;
  int last = held;
  bool monotone = true;
  for (; clocks < 400000; ++clocks) {  // 10 ms at 40 MHz
    core.tick();
    const int code = static_cast<std::int16_t>(m.dac_o);
    if (m.valid_o) ++steps;
    if (trip_at < 0 && code != held) trip_at = clocks;
    if (std::abs(code) > std::abs(last) || (code != 0 && (code > 0) != (held > 0)))
      monotone = false;
    last = code;
    if (code == 0 && zero_at < 0) zero_at = clocks;
  }
  EXPECT_NEAR(trip_at, 4000 - 171, 10) << "4 000 clocks after the last sample";
  EXPECT_GE(zero_at, 0);
  EXPECT_LE(zero_at - trip_at, 65 * 256) << "at most 64 steps of 256 clocks";
  EXPECT_TRUE(monotone);
  EXPECT_GE(steps, 2);
  EXPECT_EQ(m.active_o, 0);
  EXPECT_NE(core.axi_read(kRegStatus) & wd, 0u);
  // Strobes return: the first edge restarts, then samples as an HLS core
  // restarted with the configuration in force.
  m.strobe_i = 1;
  m.eval();
  core.tick();
  m.strobe_i = 0;
  m.eval();
  for (int k = 0; k < 800; ++k) core.tick();
  auto st = std::make_unique<atmd_hls::CoreState>();
  atmd_hls::core_reset(cfg, *st);
  long mismatches = 0, on = 0;
  for (int n = 0; n < 30000; ++n) {
    d.phase += 2 * M_PI * 50.0 * 20e-6;
    const auto a = static_cast<std::int32_t>(std::lround(2e5 * std::sin(d.phase)));
    const auto r = static_cast<std::int32_t>(std::lround(3e6 * std::sin(d.phase)));
    core.step(a, -a, r, row);
    atmd_hls::CoreInputs in{a, -a, r, false};
    atmd_hls::CoreOutputs out{};
    atmd_hls::CoreStatus status{};
    atmd_hls::CoreTrace tr{};
    atmd_hls::core_step(in, cfg, out, status, tr, *st);
    mismatches += row.v[atmd_hls::kDac] != out.dac;
    on += out.dac != 0;
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(on, 1000) << "the output came back on";
  EXPECT_NE(core.axi_read(kRegStatus) & wd, 0u) << "held until a CTRL RESTART";
  core.restart();
  EXPECT_EQ(core.axi_read(kRegStatus) & wd, 0u);
}

// StrobeSync = 1: the strobe through two flops, the ADC codes taken two
// clocks later; one sample per edge, valid_o two clocks later than without.
TEST(RtlPins, SynchronizedStrobeBuild) {
  auto ctx = std::make_unique<VerilatedContext>();
  Vatmd_core_sync m(ctx.get());
  auto tick = [&] { atmd_tb::clock(m); };
  m.s_axil_awvalid_i = m.s_axil_wvalid_i = m.s_axil_arvalid_i = 0;
  m.s_axil_bready_i = m.s_axil_rready_i = 1;
  atmd_tb::reset(m);
  for (int k = 0; k < 4000; ++k) tick();
  int latency = -1, valid = 0;
  for (int k = 0; k < 1500; ++k) {
    m.strobe_i = k < 600;  // a level strobe
    tick();
    if (m.valid_o) {
      ++valid;
      if (latency < 0) latency = k + 1;
    }
  }
  EXPECT_EQ(valid, 1);
  EXPECT_EQ(latency, 171 + 2);
}

// The production build (TracePorts = 0, with the synchronized strobe): the
// trace ports are 0, and the DAC, every status pin and the trace registers
// read over AXI4-Lite are the HLS model's bits, period for period, through
// the window's entry, its ramp and the engine's sets (20 000 periods).
TEST(RtlPins, TracePortsOffBuildHasTheSameBits) {
  auto ctx = std::make_unique<VerilatedContext>();
  Vatmd_core_sync m(ctx.get());
  auto tick = [&] { atmd_tb::clock(m); };
  m.s_axil_awvalid_i = m.s_axil_wvalid_i = m.s_axil_arvalid_i = 0;
  m.s_axil_bready_i = m.s_axil_rready_i = 1;
  atmd_tb::reset(m);
  auto wait_for = [&](auto&& done, const char* what) {
    for (int k = 0; !done(); ++k) {
      ASSERT_LT(k, 1000) << what;
      tick();
    }
  };
  auto write = [&](std::uint32_t addr, std::uint32_t data) {
    m.s_axil_awaddr_i = addr;
    m.s_axil_wdata_i = data;
    m.s_axil_wstrb_i = 0xF;
    m.s_axil_awvalid_i = m.s_axil_wvalid_i = 1;
    m.eval();
    wait_for([&] { return m.s_axil_awready_o && m.s_axil_wready_o; }, "AWREADY/WREADY");
    tick();
    m.s_axil_awvalid_i = m.s_axil_wvalid_i = 0;
    m.eval();
    wait_for([&] { return m.s_axil_bvalid_o != 0; }, "BVALID");
    EXPECT_EQ(m.s_axil_bresp_o, 0) << "write 0x" << std::hex << addr;
    tick();
  };
  auto read = [&](std::uint32_t addr) {
    m.s_axil_araddr_i = addr;
    m.s_axil_arvalid_i = 1;
    m.eval();
    wait_for([&] { return m.s_axil_arready_o != 0; }, "ARREADY");
    tick();
    m.s_axil_arvalid_i = 0;
    m.eval();
    wait_for([&] { return m.s_axil_rvalid_o != 0; }, "RVALID");
    const std::uint32_t d = m.s_axil_rdata_o;
    tick();
    return d;
  };
  auto read64 = [&](const char* name) {  // low word first: it latches the high word
    const std::uint32_t a = reg(name);
    const std::uint64_t lo = read(a);
    return lo | (static_cast<std::uint64_t>(read(a + 4)) << 32);
  };
  for (int k = 0; k < 4000; ++k) tick();
  const atmd_hls::CoreConfig& cfg = rig_config();
  const std::vector<std::uint32_t> words = atmd_hls::config_words(cfg);
  for (size_t k = 0; k < words.size(); ++k)
    write(atmd_hls::kRegConfigBase + 4u * static_cast<std::uint32_t>(k), words[k]);
  write(kRegCtrl, atmd_hls::kCtrlRestart | atmd_hls::kCtrlLoad);
  for (int k = 0; k < 4000; ++k) tick();

  auto st = std::make_unique<atmd_hls::CoreState>();
  atmd_hls::core_reset(cfg, *st);
  long mismatches = 0, on = 0, trace_nonzero = 0, reads = 0, read_mismatches = 0;
  double phase = 0;
  for (int n = 0; n < 20000; ++n) {
    phase += 2 * M_PI * 50.0 * 20e-6;
    const auto a = static_cast<std::int32_t>(std::lround(2e5 * std::sin(phase)));
    const auto r = static_cast<std::int32_t>(std::lround(3e6 * std::sin(phase)));
    m.accel_table_i = static_cast<std::uint32_t>(a) & 0xFFFFFFu;
    m.accel_absorber_i = static_cast<std::uint32_t>(-a) & 0xFFFFFFu;
    m.reference_i = static_cast<std::uint32_t>(r) & 0xFFFFFFu;
    m.strobe_i = 1;
    int clocks = 0;
    for (; clocks < 400 && !m.valid_o; ++clocks) tick();
    m.strobe_i = 0;
    ASSERT_TRUE(m.valid_o) << "no valid_o, period " << n;
    atmd_hls::CoreInputs in{a, -a, r, false};
    atmd_hls::CoreOutputs out{};
    atmd_hls::CoreStatus status{};
    atmd_hls::CoreTrace tr{};
    atmd_hls::core_step(in, cfg, out, status, tr, *st);
    mismatches += sext(m.dac_o, 16) != out.dac;
    mismatches += m.active_o != out.active;
    mismatches += m.limited_o != status.limited;
    mismatches += m.dac_saturated_o != status.dac_saturated;
    mismatches += m.fe_valid_o != status.fe_valid;
    mismatches += m.adc_clip_o != status.adc_clip;
    mismatches += m.sensor_fault_o != status.sensor_fault;
    mismatches += m.ref_lost_o != status.ref_lost;
    mismatches += m.math_error_o != status.math_error;
    mismatches += m.window_on_o != tr.window_on;
    on += out.dac != 0;
    trace_nonzero += m.fe_o != 0 || m.period_o != 0 || m.a1_o != 0 || m.v1_o != 0 ||
                     m.x1_o != 0 || m.a2_o != 0 || m.v2_o != 0 || m.x2_o != 0 ||
                     m.gamma_o != 0 || m.alpha_o != 0 || m.beta_o != 0 || m.gp_o != 0 ||
                     m.gv_o != 0 || m.force_o != 0 || m.command_o != 0 || m.ramp_o != 0;
    if (n % 500 == 499) {  // the trace registers, between two samples
      ++reads;
      read_mismatches += sext(read64("fe"), 40) != static_cast<std::int64_t>(bits(tr.fe));
      read_mismatches += sext(read64("g_p"), 48) != static_cast<std::int64_t>(bits(tr.g_p));
      read_mismatches += sext(read64("g_v"), 48) != static_cast<std::int64_t>(bits(tr.g_v));
      read_mismatches += static_cast<std::int64_t>(read64("beta")) !=
                         static_cast<std::int64_t>(bits(tr.beta_n));
    }
    for (int k = 0; k < 3; ++k) tick();  // the strobe seen low through the synchronizer
    for (int k = clocks + 3; k < 800 && m.busy_o; ++k) tick();  // idle clocks skipped
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(on, 10000) << "the output came on";
  EXPECT_EQ(trace_nonzero, 0) << "the trace ports are tied to 0";
  EXPECT_EQ(reads, 40);
  EXPECT_EQ(read_mismatches, 0);
}

}  // namespace
}  // namespace atmd_tb
