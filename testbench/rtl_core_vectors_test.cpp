// SPDX-License-Identifier: Apache-2.0
// The core's bit-accuracy regression under ctest: vector sets from the
// golden model (the CI subset of rtl_regression.hpp, 1 236 800 periods)
// through the Verilated atmd_core, every output and trace signal every
// period; the committed sets too; the latency bound; and a flipped bit in
// an expected value must be caught at exactly its period and signal.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <utility>
#include <vector>

#include "atmd_core.hpp"
#include "host/pack_config.hpp"
#include "host/register_map.hpp"
#include "host/vector_format.hpp"
#include "host/vector_scenarios.hpp"
#include "rtl_regression.hpp"
#include "verilator_harness.hpp"

namespace atmd_tb {
namespace {

long g_total = 0;

void expect_clean(const atmd_hls::VectorSet& set, RtlCore::Pacing pacing = RtlCore::Pacing::Fast) {
  RegressionOptions o;
  o.pacing = pacing;
  const RegressionResult r = run_regression(set, o);
  if (r.mismatch) ADD_FAILURE() << format_mismatch(*r.mismatch);
  EXPECT_EQ(r.periods, static_cast<long>(set.rows.size()));
  EXPECT_LE(r.max_latency, 200);  // the 5 us output latency the plant models
  g_total += r.periods;
  std::printf("%-18s %8ld periods, %10llu clocks, latency %d clocks, 0 mismatches\n",
              set.scenario.c_str(), r.periods, static_cast<unsigned long long>(r.clocks),
              r.max_latency);
}

class CiScenario : public ::testing::TestWithParam<std::pair<const char*, long> > {};

TEST_P(CiScenario, BitExactEveryPeriod) {
  expect_clean(atmd_hls::generate_vectors(GetParam().first, 1, GetParam().second));
}

// The CI subset, shared with `atmd rtl regress --scenarios ci`.
INSTANTIATE_TEST_SUITE_P(RtlCore, CiScenario, ::testing::ValuesIn([] {
                           std::vector<std::pair<const char*, long> > v;
                           for (const auto& j : atmd_tb::ci_regression_jobs())
                             v.emplace_back(j.scenario, j.periods);
                           return v;
                         }()),
                         [](const auto& info) {
                           std::string s = info.param.first;
                           for (char& c : s)
                             if (c == '-') c = '_';
                           return s;
                         });

TEST(RtlCore, CommittedSetsAtTheRealStrobeRate) {
  for (const char* f : {"smoke.csv", "smoke-events.csv"})
    expect_clean(atmd_hls::read_vectors(std::string(ATMD_SOURCE_DIR) + "/vectors/" + f),
                 RtlCore::Pacing::Real);
}

TEST(RtlCore, FlippedExpectedBitIsCaughtAtItsPeriodAndSignal) {
  atmd_hls::VectorSet set =
      atmd_hls::read_vectors(std::string(ATMD_SOURCE_DIR) + "/vectors/smoke.csv");
  const long period = 7321;
  set.rows.at(period).v[atmd_hls::kX2] ^= std::int64_t(1) << 17;
  const RegressionResult r = run_regression(set);
  ASSERT_TRUE(r.mismatch.has_value());
  EXPECT_EQ(r.mismatch->period, period);
  EXPECT_EQ(r.mismatch->signal, "x2");
  EXPECT_EQ(r.periods, period + 1);  // stopped there
  std::printf("%s", format_mismatch(*r.mismatch).c_str());
}

TEST(RtlCore, RegistersReadBackAndUnmappedAddressesAnswerSlverr) {
  RtlCore core;
  const atmd_hls::CoreConfig& cfg = atmd_hls::reset_config();
  core.power_on(cfg);
  int resp = -1;
  EXPECT_EQ(core.axi_read(atmd_hls::kRegId, &resp), atmd_hls::kIdValue);
  EXPECT_EQ(resp, 0);
  EXPECT_EQ(core.axi_read(atmd_hls::kRegVersion), atmd_hls::kRegmapVersion);
  const auto words = atmd_hls::config_words(cfg);
  for (size_t k = 0; k < words.size(); ++k)
    EXPECT_EQ(core.axi_read(atmd_hls::kRegConfigBase + 4u * static_cast<std::uint32_t>(k)),
              words[k])
        << k;
  core.axi_read(0xFF0, &resp);
  EXPECT_EQ(resp, 2);
  EXPECT_EQ(core.axi_write(0xFF0, 1), 2);
  // A field's bits beyond its width are not stored (the enable flag is 1 bit).
  core.axi_write(atmd_hls::config_fields()[0].address, 0xFFFFFFFFu);
  EXPECT_EQ(core.axi_read(atmd_hls::config_fields()[0].address), 1u);
}

// STATUS and the trace registers after a run read what the HLS model
// computed for the last period (and what the ports show).
TEST(RtlCore, StatusAndTraceRegistersReadTheLastPeriod) {
  const atmd_hls::VectorSet set = atmd_hls::generate_vectors("smoke", 1, 3000);
  RtlCore core;
  core.power_on(atmd_hls::pack_config<atmd_hls::DefaultFormats>(set.configs[0]));
  atmd_hls::VectorRow got{};
  for (const auto& r : set.rows)
    core.step(static_cast<std::int32_t>(r.v[atmd_hls::kAccelTable]),
              static_cast<std::int32_t>(r.v[atmd_hls::kAccelAbsorber]),
              static_cast<std::int32_t>(r.v[atmd_hls::kReference]), got);
  const atmd_hls::VectorRow& want = set.rows.back();
  auto addr = [](const char* name) {
    for (const auto& r : atmd_hls::status_registers())
      if (std::string(r.name) == name) return r.address;
    ADD_FAILURE() << name;
    return 0u;
  };
  auto wide = [&](const char* name, int bits) {
    const std::uint64_t lo = core.axi_read(addr(name)), hi = core.axi_read(addr(name) + 4);
    return sext(lo | (hi << 32), bits);
  };
  EXPECT_EQ(wide("fe", 40), want.v[atmd_hls::kFe]);
  EXPECT_EQ(wide("period", 48), want.v[atmd_hls::kPeriod]);
  EXPECT_EQ(wide("g_p", 48), want.v[atmd_hls::kGp]);
  EXPECT_EQ(wide("g_v", 48), want.v[atmd_hls::kGv]);
  EXPECT_EQ(wide("beta", 64), want.v[atmd_hls::kBeta]);
  EXPECT_EQ(core.axi_read(addr("periods")), 3000u);
  const std::uint32_t cycles = core.axi_read(addr("engine_cycles"));
  EXPECT_GT(cycles, 0u);
  EXPECT_LE(cycles, static_cast<std::uint32_t>(atmd_hls::kEngineMaxCycles));
  const std::uint32_t status = core.axi_read(atmd_hls::kRegStatus);
  const std::pair<int, int> bits[] = {{0, atmd_hls::kActive},         {1, atmd_hls::kLimited},
                                      {2, atmd_hls::kDacSaturated},   {3, atmd_hls::kAdcClip},
                                      {4, atmd_hls::kRefLost},        {5, atmd_hls::kFeValid},
                                      {6, atmd_hls::kConfigRejected}, {7, atmd_hls::kMathError},
                                      {13, atmd_hls::kSensorStuck},   {14, atmd_hls::kSensorFault}};
  for (const auto& [bit, col] : bits)
    EXPECT_EQ((status >> bit) & 1u, static_cast<std::uint32_t>(want.v[col])) << "bit " << bit;
  EXPECT_EQ(status >> 15, 0u);              // no bits beyond the map
  EXPECT_EQ(want.v[atmd_hls::kActive], 1);  // the run got to control
}

// STATUS's state bits against the HLS core's state, read after every
// period and after each COMMIT (before its period): window_on (bit 8) is
// st.window_on, commit_pending (10) a configuration write the HLS core
// takes with the coming period (set from the COMMIT until that period's
// end), swap_pending (11) a countdown running, beta_clamped (12) the set in
// force's flag. (engine_busy, bit 9, depends on the clock within the
// period, which the HLS model does not count.)
struct StatusRun {
  long periods = 0, mismatches = 0, window_on = 0, window_changes = 0, pending = 0,
       pending_changes = 0, clamped = 0, clamped_changes = 0, commits = 0;
};

StatusRun status_against_hls(const atmd_hls::VectorSet& set) {
  std::vector<atmd_hls::CoreConfig> packed;
  for (const auto& c : set.configs)
    packed.push_back(atmd_hls::pack_config<atmd_hls::DefaultFormats>(c));
  RtlCore core;
  core.power_on(packed.at(0));
  auto st = std::make_unique<atmd_hls::CoreState>();
  atmd_hls::core_reset(packed.at(0), *st);
  StatusRun n;
  auto compare = [&](bool commit_pending) {
    const std::uint32_t s = core.axi_read(atmd_hls::kRegStatus);
    const std::pair<int, bool> want[] = {{8, st->window_on},
                                         {10, commit_pending},
                                         {11, st->countdown != 0},
                                         {12, static_cast<bool>(st->active.gains.clamped)}};
    for (const auto& [bit, v] : want) n.mismatches += (((s >> bit) & 1u) != 0) != v;
  };
  bool was_on = false, was_pending = false, was_clamped = false;
  atmd_hls::VectorRow got{};
  for (const auto& r : set.rows) {
    const auto& cfg = packed.at(static_cast<size_t>(r.v[atmd_hls::kConfigId]));
    if (r.v[atmd_hls::kReset]) {
      core.restart();
      const atmd_hls::CoreConfig latched = st->cfg;  // a restart keeps the configuration
      atmd_hls::core_reset(latched, *st);
    }
    const bool write = r.v[atmd_hls::kConfigWrite] != 0;
    if (write) {
      core.commit(cfg);
      compare(true);
      ++n.commits;
    }
    core.tuner_row_command(r);
    atmd_hls::apply_tuner_command(r, *st);
    const auto a = static_cast<std::int32_t>(r.v[atmd_hls::kAccelTable]);
    const auto b = static_cast<std::int32_t>(r.v[atmd_hls::kAccelAbsorber]);
    const auto ref = static_cast<std::int32_t>(r.v[atmd_hls::kReference]);
    core.step(a, b, ref, got);
    atmd_hls::CoreInputs in{a, b, ref, write};
    atmd_hls::CoreOutputs out{};
    atmd_hls::CoreStatus status{};
    atmd_hls::CoreTrace tr{};
    atmd_hls::core_step(in, cfg, out, status, tr, *st);
    compare(false);
    const bool pending = st->countdown != 0, clamped = st->active.gains.clamped;
    n.window_on += st->window_on;
    n.window_changes += st->window_on != was_on;
    n.pending += pending;
    n.pending_changes += pending != was_pending;
    n.clamped += clamped;
    n.clamped_changes += clamped != was_clamped;
    was_on = st->window_on;
    was_pending = pending;
    was_clamped = clamped;
    ++n.periods;
  }
  std::printf(
      "STATUS vs HLS state, %s: %ld periods, window on %ld (%ld changes), swap pending %ld (%ld "
      "changes), clamped %ld (%ld changes), %ld COMMITs pending\n",
      set.scenario.c_str(), n.periods, n.window_on, n.window_changes, n.pending, n.pending_changes,
      n.clamped, n.clamped_changes, n.commits);
  return n;
}

// window-entry: start-up, the window switching on, new estimates;
// engine-extremes: COMMITs, sets clamped and not, the window off and on
// again, a restart.
TEST(RtlCore, StatusStateBitsFollowTheHlsCoreEveryPeriod) {
  const StatusRun entry = status_against_hls(atmd_hls::generate_vectors("window-entry", 1, 0));
  EXPECT_EQ(entry.mismatches, 0);
  EXPECT_GT(entry.window_on, 1000);  // the window switched on
  EXPECT_GT(entry.pending, 10);      // new sets were pending
  const StatusRun ext = status_against_hls(atmd_hls::generate_vectors("engine-extremes", 1, 0));
  EXPECT_EQ(ext.mismatches, 0);
  EXPECT_EQ(ext.commits, 11);
  EXPECT_GE(ext.window_changes, 3) << "on, off and on again";
  EXPECT_GE(ext.clamped_changes, 2) << "clamped and released";
  EXPECT_GE(ext.pending_changes, 2 * ext.commits);
}

}  // namespace
}  // namespace atmd_tb
