// The core's bit-accuracy regression under ctest: vector sets from the
// golden model (the CI subset of rtl_regression.hpp, 985 000 periods)
// through the Verilated atmd_core, every output and trace signal every
// period; the committed sets too; the latency bound; and a flipped bit in
// an expected value must be caught at exactly its period and signal.
#include <gtest/gtest.h>

#include <cstdio>

#include "host/register_map.hpp"
#include "host/vector_format.hpp"
#include "host/vector_scenarios.hpp"
#include "rtl_regression.hpp"

namespace atmd_tb {
namespace {

long g_total = 0;

void expect_clean(const atmd_hls::VectorSet& set, RtlCore::Pacing pacing = RtlCore::Pacing::Fast) {
  RegressionOptions o;
  o.pacing = pacing;
  const RegressionResult r = run_regression(set, o);
  if (r.mismatch) ADD_FAILURE() << format_mismatch(*r.mismatch);
  EXPECT_EQ(r.periods, static_cast<long>(set.rows.size()));
  EXPECT_LE(r.max_latency, 80);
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

}  // namespace
}  // namespace atmd_tb
