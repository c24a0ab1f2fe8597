// SPDX-License-Identifier: Apache-2.0
// The AXI4-Lite port of atmd_core as a bus sees it: the orders and stalls a
// real interconnect produces, each hazard the old slave got wrong (READY in
// reset, sub-word stores, a torn 64-bit read, one transfer per two clocks),
// and the randomized master with its protocol checker (axil_agent.hpp) over
// a million transfers with resets in mid-transaction.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "host/pack_config.hpp"
#include "host/register_map.hpp"
#include "rtl_core.hpp"
#include "sim/loop_setup.hpp"

namespace atmd_tb {
namespace {

using atmd_hls::kRegConfigBase;

const atmd_hls::CoreConfig& rig_config() {
  static const atmd_hls::CoreConfig c = [] {
    atmd::LoopSetup rig;
    return atmd_hls::pack_config<atmd_hls::DefaultFormats>(rig.controller);
  }();
  return c;
}

// A 32-bit-wide configuration field's address (all its bits stored).
std::uint32_t full_word() {
  for (const auto& f : atmd_hls::config_fields())
    if (f.width == 32) return f.address;
  ADD_FAILURE() << "no 32-bit configuration field";
  return kRegConfigBase;
}

std::uint32_t status_address(const char* name) {
  for (const auto& r : atmd_hls::status_registers())
    if (std::string(r.name) == name) return r.address;
  ADD_FAILURE() << "no status register " << name;
  return 0;
}

struct Bus {
  RtlCore core{RtlCore::Pacing::Real};
  Vatmd_core& m = core.model();
  Bus() { core.power_on(rig_config()); }
  void idle() {
    m.s_axil_awvalid_i = m.s_axil_wvalid_i = m.s_axil_arvalid_i = 0;
    m.s_axil_bready_i = m.s_axil_rready_i = 1;
    m.eval();
  }
};

TEST(RtlAxil, NoHandshakeIsTakenInReset) {
  Bus b;
  Vatmd_core& m = b.m;
  m.rst_ni = 0;
  m.eval();
  m.s_axil_awaddr_i = full_word();
  m.s_axil_wdata_i = 0x12345678u;
  m.s_axil_wstrb_i = 0xF;
  m.s_axil_awvalid_i = m.s_axil_wvalid_i = m.s_axil_arvalid_i = 1;
  m.s_axil_araddr_i = atmd_hls::kRegId;
  int ready_in_reset = 0, responses = 0;
  for (int k = 0; k < 10; ++k) {
    m.eval();
    ready_in_reset += m.s_axil_awready_o + m.s_axil_wready_o + m.s_axil_arready_o;
    b.core.tick();
    responses += m.s_axil_bvalid_o + m.s_axil_rvalid_o;
  }
  EXPECT_EQ(ready_in_reset, 0);
  EXPECT_EQ(responses, 0);
  // Released with the transfers still offered: each is taken once, answered once.
  m.rst_ni = 1;
  m.eval();
  EXPECT_FALSE(m.s_axil_awready_o || m.s_axil_wready_o || m.s_axil_arready_o)
      << "READY in the clock after reset";
  // The responses come once the reset configuration is in the shadow RAM
  // and passed (about 160 clocks), within 400.
  int b_count = 0, r_count = 0;
  for (int k = 0; k < 400; ++k) {
    m.eval();
    const bool aw = m.s_axil_awvalid_i && m.s_axil_awready_o;
    const bool w = m.s_axil_wvalid_i && m.s_axil_wready_o;
    const bool ar = m.s_axil_arvalid_i && m.s_axil_arready_o;
    b_count += m.s_axil_bvalid_o;
    r_count += m.s_axil_rvalid_o;
    if (m.s_axil_rvalid_o) EXPECT_EQ(m.s_axil_rdata_o, atmd_hls::kIdValue);
    b.core.tick();
    if (aw) m.s_axil_awvalid_i = 0;
    if (w) m.s_axil_wvalid_i = 0;
    if (ar) m.s_axil_arvalid_i = 0;
  }
  EXPECT_EQ(b_count, 1);
  EXPECT_EQ(r_count, 1);
  b.idle();
  EXPECT_EQ(b.core.axi_read(full_word()), 0x12345678u);
}

// Write with AW and W offered `aw_at` and `w_at` clocks from now; returns
// BRESP, and the clocks from the later of the two handshakes to BVALID.
int split_write(Bus& b, std::uint32_t addr, std::uint32_t data, int aw_at, int w_at,
                int* latency = nullptr) {
  Vatmd_core& m = b.m;
  m.s_axil_awaddr_i = addr;
  m.s_axil_wdata_i = data;
  m.s_axil_wstrb_i = 0xF;
  m.s_axil_bready_i = 1;
  bool aw_done = false, w_done = false;
  int last = 0;
  for (int k = 0; k < 2000; ++k) {
    m.s_axil_awvalid_i = !aw_done && k >= aw_at;
    m.s_axil_wvalid_i = !w_done && k >= w_at;
    m.eval();
    if (m.s_axil_bvalid_o) {
      EXPECT_TRUE(aw_done && w_done) << "B before AW and W";
      if (latency) *latency = k - last;
      const int resp = m.s_axil_bresp_o;
      b.core.tick();
      b.idle();
      return resp;
    }
    const bool aw = m.s_axil_awvalid_i && m.s_axil_awready_o;
    const bool w = m.s_axil_wvalid_i && m.s_axil_wready_o;
    b.core.tick();
    if (aw) aw_done = true;
    if (w) w_done = true;
    if (aw || w) last = k;
  }
  ADD_FAILURE() << "no BVALID";
  return -1;
}

TEST(RtlAxil, AwAloneThenWFiftyClocksLaterAndWBeforeAw) {
  Bus b;
  const std::uint32_t a = full_word();
  EXPECT_EQ(split_write(b, a, 0xA5A50001u, 0, 50), 0);
  EXPECT_EQ(b.core.axi_read(a), 0xA5A50001u);
  EXPECT_EQ(split_write(b, a, 0xA5A50002u, 50, 0), 0);
  EXPECT_EQ(b.core.axi_read(a), 0xA5A50002u);
  EXPECT_EQ(split_write(b, a, 0xA5A50003u, 3, 3), 0);
  EXPECT_EQ(b.core.axi_read(a), 0xA5A50003u);
  EXPECT_EQ(split_write(b, 0x800u, 1u, 7, 2), 2) << "unmapped: SLVERR, in either order";
}

TEST(RtlAxil, ResponsesHeldUnderThousandClocksOfBackpressure) {
  Bus b;
  Vatmd_core& m = b.m;
  m.s_axil_awaddr_i = 0x800u;  // SLVERR: a non-zero BRESP to hold
  m.s_axil_wdata_i = 1;
  m.s_axil_awvalid_i = m.s_axil_wvalid_i = 1;
  m.s_axil_bready_i = 0;
  m.s_axil_araddr_i = atmd_hls::kRegVersion;
  m.s_axil_arvalid_i = 1;
  m.s_axil_rready_i = 0;
  int held_b = 0, held_r = 0;
  for (int k = 0; k < 1000; ++k) {
    m.eval();
    const bool aw = m.s_axil_awvalid_i && m.s_axil_awready_o;
    const bool w = m.s_axil_wvalid_i && m.s_axil_wready_o;
    const bool ar = m.s_axil_arvalid_i && m.s_axil_arready_o;
    if (m.s_axil_bvalid_o) held_b += m.s_axil_bresp_o == 2;
    if (m.s_axil_rvalid_o) held_r += m.s_axil_rdata_o == atmd_hls::kRegmapVersion;
    b.core.tick();
    if (aw) m.s_axil_awvalid_i = 0;
    if (w) m.s_axil_wvalid_i = 0;
    if (ar) m.s_axil_arvalid_i = 0;
  }
  EXPECT_GT(held_b, 990);
  EXPECT_GT(held_r, 990);
  // Released: each is taken once.
  m.s_axil_bready_i = m.s_axil_rready_i = 1;
  int b_count = 0, r_count = 0;
  for (int k = 0; k < 5; ++k) {
    m.eval();
    b_count += m.s_axil_bvalid_o;
    r_count += m.s_axil_rvalid_o;
    b.core.tick();
  }
  EXPECT_EQ(b_count, 1);
  EXPECT_EQ(r_count, 1);
}

TEST(RtlAxil, ByteAndHalfwordStoresWriteTheirLanes) {
  Bus b;
  const std::uint32_t a = full_word();
  ASSERT_EQ(b.core.axi_write(a, 0x11223344u), 0);
  EXPECT_EQ(b.core.axi_write(a + 1, 0x0000AB00u, 0x2), 0) << "byte store at a + 1";
  EXPECT_EQ(b.core.axi_read(a), 0x1122AB44u);
  EXPECT_EQ(b.core.axi_write(a + 2, 0xCDEF0000u, 0xC), 0) << "halfword store at a + 2";
  EXPECT_EQ(b.core.axi_read(a), 0xCDEFAB44u);
  EXPECT_EQ(b.core.axi_write(a, 0xFFFFFFFFu, 0x0), 0) << "no lanes: nothing written";
  EXPECT_EQ(b.core.axi_read(a), 0xCDEFAB44u);
  EXPECT_EQ(b.core.axi_read(a + 3), 0xCDEFAB44u) << "a read at any offset gives the word";
}

TEST(RtlAxil, SixtyFourBitReadIsNotTornByAnUpdate) {
  // fe = Q8.32: its high word holds the integer hertz. Measure 50 Hz, read
  // the low word, move the reference to 45 Hz until the estimate follows,
  // then read the high word: the value of the low word's moment.
  Bus b;
  RtlCore& core = b.core;
  atmd_hls::VectorRow row{};
  double phase = 0;
  auto run = [&](double f, long periods) {
    for (long n = 0; n < periods; ++n) {
      phase += 2 * M_PI * f * 20e-6;
      core.step(0, 0, static_cast<std::int32_t>(std::lround(3e6 * std::sin(phase))), row);
    }
  };
  const std::uint32_t fe = status_address("fe");
  run(50.3, 20000);
  core.axi_read(fe);
  EXPECT_EQ(core.axi_read(fe + 4), 50u);
  core.axi_read(fe);
  run(45.3, 20000);
  EXPECT_EQ(core.axi_read(fe + 4), 50u) << "the high word of the low word's read";
  EXPECT_EQ(core.axi_read(fe + 4), 45u) << "a high word read alone: the live value";
}

// A shadow write between COMMIT and its application (the next update) used
// to go into the applied set; now it is refused, and the set written before
// the COMMIT is applied whole.
std::uint32_t status_bit(const char* name) {
  const auto& bits = atmd_hls::status_bits();
  for (size_t k = 0; k < bits.size(); ++k)
    if (std::string(bits[k].first) == name) return 1u << k;
  ADD_FAILURE() << "no status bit " << name;
  return 0;
}

TEST(RtlAxil, ShadowWriteDuringAPendingCommitIsRefused) {
  Bus b;
  const std::uint32_t pending = status_bit("commit_pending");
  RtlCore& core = b.core;
  atmd_hls::VectorRow row{};
  core.step(0, 0, 0, row);
  // The timeout's low word to zero: the configuration would be invalid.
  std::uint32_t timeout = 0;
  for (const auto& f : atmd_hls::config_fields())
    if (std::string(f.name) == "timeout_samples") timeout = f.address;
  ASSERT_NE(timeout, 0u);
  const std::uint32_t before = core.axi_read(timeout);
  ASSERT_NE(before, 0u);
  EXPECT_EQ(core.axi_write(atmd_hls::kRegCtrl, atmd_hls::kCtrlCommit), 0);
  EXPECT_EQ(core.axi_write(timeout, 0u), 2) << "refused: a COMMIT is pending";
  EXPECT_EQ(core.axi_read(timeout), before);
  EXPECT_NE(core.axi_read(atmd_hls::kRegStatus) & pending, 0u) << "STATUS.commit_pending";
  core.step(0, 0, 0, row);
  EXPECT_EQ(row.v[atmd_hls::kConfigRejected], 0) << "the set written before the COMMIT";
  EXPECT_EQ(core.axi_read(atmd_hls::kRegStatus) & pending, 0u);
  EXPECT_EQ(core.axi_write(timeout, 0u), 0) << "accepted again once applied";
}

TEST(RtlAxil, BackToBackTransfersAtOnePerClock) {
  Bus b;
  Vatmd_core& m = b.m;
  const int n = 64;
  const std::uint32_t a = full_word();
  int sent = 0, answered = 0, clocks = 0;
  m.s_axil_bready_i = 1;
  while (answered < n && clocks < 1000) {
    m.s_axil_awaddr_i = a;
    m.s_axil_wdata_i = static_cast<std::uint32_t>(sent);
    m.s_axil_awvalid_i = m.s_axil_wvalid_i = sent < n;
    m.eval();
    const bool hs = m.s_axil_awvalid_i && m.s_axil_awready_o && m.s_axil_wready_o;
    answered += m.s_axil_bvalid_o;
    b.core.tick();
    ++clocks;
    sent += hs;
  }
  EXPECT_EQ(answered, n);
  EXPECT_LE(clocks, n + 3) << "writes: one per clock";
  b.idle();
  EXPECT_EQ(b.core.axi_read(a), static_cast<std::uint32_t>(n - 1));
  sent = answered = clocks = 0;
  while (answered < n && clocks < 1000) {
    m.s_axil_araddr_i = atmd_hls::kRegId;
    m.s_axil_arvalid_i = sent < n;
    m.eval();
    const bool hs = m.s_axil_arvalid_i && m.s_axil_arready_o;
    answered += m.s_axil_rvalid_o;
    b.core.tick();
    ++clocks;
    sent += hs;
  }
  EXPECT_EQ(answered, n);
  EXPECT_LE(clocks, n + 3) << "reads: one per clock";
}

// The passive checker RtlCore runs on every clock catches what it is for.
struct FakeBus {
  std::uint8_t rst_ni = 1;
  std::uint8_t s_axil_awvalid_i = 0, s_axil_awready_o = 0, s_axil_wvalid_i = 0, s_axil_wready_o = 0,
               s_axil_bvalid_o = 0, s_axil_bready_i = 1, s_axil_arvalid_i = 0, s_axil_arready_o = 0,
               s_axil_rvalid_o = 0, s_axil_rready_i = 1, s_axil_bresp_o = 0, s_axil_rresp_o = 0,
               s_axil_wstrb_i = 0xF;
  std::uint16_t s_axil_awaddr_i = 0, s_axil_araddr_i = 0;
  std::uint32_t s_axil_wdata_i = 0, s_axil_rdata_o = 0;
};

TEST(RtlAxil, ProtocolCheckerCatchesViolations) {
  {  // a legal write: AW, then W, then B held two clocks
    AxilChecker<FakeBus> c;
    FakeBus b;
    b.s_axil_awvalid_i = b.s_axil_awready_o = 1;
    c.before_edge(b);
    b.s_axil_awvalid_i = 0;
    b.s_axil_wvalid_i = b.s_axil_wready_o = 1;
    c.before_edge(b);
    b.s_axil_wvalid_i = 0;
    b.s_axil_bvalid_o = 1;
    b.s_axil_bready_i = 0;
    b.s_axil_bresp_o = 2;
    c.before_edge(b);
    b.s_axil_bready_i = 1;
    EXPECT_NO_THROW(c.before_edge(b));
  }
  {
    AxilChecker<FakeBus> c;
    FakeBus b;
    b.rst_ni = 0;
    b.s_axil_arready_o = 1;
    EXPECT_THROW(c.before_edge(b), std::runtime_error) << "READY in reset";
  }
  {
    AxilChecker<FakeBus> c;
    FakeBus b;
    b.s_axil_awvalid_i = b.s_axil_awready_o = 1;
    c.before_edge(b);
    b.s_axil_awvalid_i = 0;
    b.s_axil_bvalid_o = 1;
    EXPECT_THROW(c.before_edge(b), std::runtime_error) << "B before W";
  }
  {
    AxilChecker<FakeBus> c;
    FakeBus b;
    b.s_axil_arvalid_i = b.s_axil_arready_o = 1;
    c.before_edge(b);
    b.s_axil_arvalid_i = 0;
    b.s_axil_rvalid_o = 1;
    b.s_axil_rready_i = 0;
    b.s_axil_rdata_o = 5;
    c.before_edge(b);
    b.s_axil_rdata_o = 6;
    EXPECT_THROW(c.before_edge(b), std::runtime_error) << "RDATA changed under backpressure";
  }
}

// The randomized master over a running core (a strobe every 800 clocks),
// with power-on resets in mid-transaction every 400 periods.
TEST(RtlAxil, RandomMasterMillionTransfersNoProtocolViolation) {
  RtlCore core(RtlCore::Pacing::Real);
  AxilAgent<Vatmd_core> agent(20261216);
  core.attach_agent(&agent);
  core.power_on(rig_config());
  atmd_hls::VectorRow row{};
  double phase = 0;
  long periods = 0, resets = 0;
  while (agent.stats.writes + agent.stats.reads < 1000000 && periods < 100000) {
    phase += 2 * M_PI * 50.0 * 20e-6;
    core.step(static_cast<std::int32_t>(periods * 7919 % 200000) - 100000, 0,
              static_cast<std::int32_t>(std::lround(3e6 * std::sin(phase))), row);
    if (++periods % 400 == 0) {
      core.power_on(rig_config());  // rst_ni with transfers in flight
      ++resets;
    }
  }
  const AxilStats& s = agent.stats;
  std::printf(
      "AXI agent: %ld periods, %ld resets, %ld writes, %ld reads (%ld SLVERR, %ld read values "
      "checked), AW first %ld, W first %ld, together %ld, B stalled %ld clocks, R %ld; %ld "
      "violations\n",
      periods, resets, s.writes, s.reads, s.slverr, s.data_checked, s.aw_first, s.w_first,
      s.together, s.b_stalls, s.r_stalls, s.violations);
  EXPECT_EQ(s.violations, 0) << s.first_violation;
  EXPECT_GE(s.writes + s.reads, 1000000);
  EXPECT_GT(s.data_checked, 100000);
  EXPECT_GT(s.slverr, 10000);
}

}  // namespace
}  // namespace atmd_tb
