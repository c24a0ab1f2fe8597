// SPDX-License-Identifier: Apache-2.0
// The C driver (driver/) against the Verilated core through its AXI4-Lite
// port: the committed vector files replayed with every configuration, COMMIT
// and RESTART made by the driver from the file's physical configuration
// (not from the host's register image) give the file's DAC codes, flags and
// trace, period by period; a configuration the core's rules reject comes
// back with its reason; the shadow lock and the trace read as the driver
// reports them.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "atmd_driver.h"
#include "atmd_rig_defaults.h"
#include "host/pack_config.hpp"
#include "host/physical_config.hpp"
#include "host/register_map.hpp"
#include "host/vector_format.hpp"
#include "rtl_core.hpp"

namespace atmd_tb {
namespace {

// The driver's bus: single AXI4-Lite transfers of the harness (each a few
// clocks of the core, as a processor's accesses are).
std::uint32_t bus_read(void* ctx, std::uint32_t off) {
  return static_cast<RtlCore*>(ctx)->axi_read(off);
}
int bus_write(void* ctx, std::uint32_t off, std::uint32_t v) {
  return static_cast<RtlCore*>(ctx)->axi_write(off, v);  // 0 OKAY, 2 SLVERR
}

struct DriverRig {
  RtlCore core{RtlCore::Pacing::Fast};
  atmd_bus bus{bus_read, bus_write, &core};
  atmd_dev dev{};
  DriverRig() {
    core.power_on(atmd_hls::reset_config());  // the core's reset image, output off
    EXPECT_EQ(atmd_init(&dev, &bus), ATMD_OK);
  }
  void step(const atmd_hls::VectorRow& in, atmd_hls::VectorRow& out) {
    out = in;
    core.step(static_cast<std::int32_t>(in.v[atmd_hls::kAccelTable]),
              static_cast<std::int32_t>(in.v[atmd_hls::kAccelAbsorber]),
              static_cast<std::int32_t>(in.v[atmd_hls::kReference]), out);
  }
};

void replay_with_driver(const std::string& file) {
  const atmd_hls::VectorSet set = atmd_hls::read_vectors(std::string(ATMD_SOURCE_DIR) + "/" + file);
  std::vector<atmd_config_image> images(set.configs.size());
  for (size_t k = 0; k < set.configs.size(); ++k) {
    atmd_error err{};
    const atmd_physical_config p = atmd_hls::physical_config(set.configs[k]);
    ASSERT_EQ(atmd_pack(&p, &images[k], &err), ATMD_OK)
        << file << " config " << k << ": " << (err.field ? err.field : "");
  }
  DriverRig rig;
  // Power-on as the vector file means it: the first configuration, by
  // RESTART | LOAD.
  ASSERT_EQ(atmd_write_shadow(&rig.dev, &images[0]), ATMD_OK);
  ASSERT_EQ(atmd_restart(&rig.dev, 1), ATMD_OK);
  long mismatches = 0, commits = 0, restarts = 0;
  bool verdict_due = false;
  for (const atmd_hls::VectorRow& e : set.rows) {
    const long n = static_cast<long>(e.v[atmd_hls::kN]);
    // The driver has no tuner calls yet; the committed sets give it none.
    ASSERT_EQ(e.v[atmd_hls::kTunerCmd], 0) << file << " period " << n;
    if (e.v[atmd_hls::kReset]) {
      ASSERT_EQ(atmd_restart(&rig.dev, 0), ATMD_OK) << "period " << n;
      ++restarts;
    }
    if (e.v[atmd_hls::kConfigWrite]) {
      const auto& img = images.at(static_cast<size_t>(e.v[atmd_hls::kConfigId]));
      ASSERT_EQ(atmd_write_shadow(&rig.dev, &img), ATMD_OK) << "period " << n;
      ASSERT_EQ(atmd_commit(&rig.dev), ATMD_OK) << "period " << n;
      // Until the core takes it, the shadow is locked: the driver says so
      // without touching it.
      EXPECT_EQ(atmd_write_shadow(&rig.dev, &img), ATMD_E_BUSY) << "period " << n;
      ++commits;
    }
    atmd_hls::VectorRow got;
    rig.step(e, got);
    for (int c = atmd_hls::kDac; c < atmd_hls::kFloatDac; ++c)
      if (got.v[c] != e.v[c] && mismatches++ < 5)
        ADD_FAILURE() << file << " period " << n << " " << atmd_hls::vector_columns()[c]
                      << ": expected " << e.v[c] << ", got " << got.v[c];
    if (e.v[atmd_hls::kConfigWrite] || n == 0) verdict_due = true;
    if (verdict_due) {  // the driver's verdict is the file's
      atmd_error err{};
      EXPECT_EQ(atmd_commit_result(&rig.dev, &err),
                e.v[atmd_hls::kConfigRejected] ? ATMD_E_REJECTED : ATMD_OK)
          << file << " period " << n;
      verdict_due = false;
    }
  }
  EXPECT_EQ(mismatches, 0) << file;
  // The trace as the driver decodes it: the last period's values.
  const atmd_hls::VectorRow& last = set.rows.back();
  atmd_trace t;
  ASSERT_EQ(atmd_read_trace(&rig.dev, &t), ATMD_OK);
  EXPECT_EQ(t.fe, std::ldexp(static_cast<double>(last.v[atmd_hls::kFe]), -32));
  EXPECT_EQ(t.period, std::ldexp(static_cast<double>(last.v[atmd_hls::kPeriod]), -32));
  EXPECT_EQ(t.g_p, std::ldexp(static_cast<double>(last.v[atmd_hls::kGp]), -40));
  EXPECT_EQ(t.g_v, std::ldexp(static_cast<double>(last.v[atmd_hls::kGv]), -40));
  EXPECT_EQ((t.status & ATMD_STATUS_ACTIVE) != 0, last.v[atmd_hls::kActive] != 0);
  EXPECT_EQ((t.status & ATMD_STATUS_FE_VALID) != 0, last.v[atmd_hls::kFeValid] != 0);
  EXPECT_EQ(t.periods, static_cast<std::uint32_t>(set.rows.size()));
  std::printf("%s: %zu periods through the driver, %ld COMMITs, %ld RESTARTs, 0 mismatches\n",
              file.c_str(), set.rows.size(), commits, restarts);
}

TEST(RtlDriver, SmokeVectorsThroughTheDriver) { replay_with_driver("vectors/smoke.csv"); }
TEST(RtlDriver, EventVectorsThroughTheDriver) { replay_with_driver("vectors/smoke-events.csv"); }

// A configuration the core refuses: the driver returns the core's reason,
// and the set in force stays (the DAC keeps running on it).
TEST(RtlDriver, RejectionComesBackWithItsRule) {
  DriverRig rig;
  atmd_error err{};
  ASSERT_EQ(atmd_configure(&rig.dev, &atmd_rig_default_config, ATMD_APPLY_COMMIT, 20, &err),
            ATMD_E_TIMEOUT);  // no strobe, no period: no verdict (and the driver says so)
  atmd_hls::VectorRow in{}, out;
  rig.step(in, out);
  ASSERT_EQ(atmd_commit_result(&rig.dev, &err), ATMD_OK);
  // The shortest accepted period above the longest: representable, refused
  // by the range rules at COMMIT.
  atmd_physical_config bad = atmd_rig_default_config;
  bad.f_valid_min_hz = 120.0;  // period_max < period_min
  atmd_config_image img;
  ASSERT_EQ(atmd_pack(&bad, &img, &err), ATMD_OK);
  ASSERT_EQ(atmd_write_shadow(&rig.dev, &img), ATMD_OK);
  ASSERT_EQ(atmd_commit(&rig.dev), ATMD_OK);
  rig.step(in, out);
  ASSERT_EQ(atmd_commit_result(&rig.dev, &err), ATMD_E_REJECTED);
  const std::string why = err.message;
  EXPECT_NE(why.find("period_max"), std::string::npos) << why;
  EXPECT_EQ(atmd_status(&rig.dev) & ATMD_STATUS_CONFIG_REJECTED, ATMD_STATUS_CONFIG_REJECTED);
  // A raw write while a COMMIT is pending: the core's SLVERR reaches the
  // driver's bus as an error.
  ASSERT_EQ(atmd_commit(&rig.dev), ATMD_OK);
  EXPECT_NE(rig.bus.write32(rig.bus.ctx, ATMD_CONFIG_BASE, 0), 0);
  rig.step(in, out);
  EXPECT_EQ(atmd_commit_result(&rig.dev, &err), ATMD_E_REJECTED);  // the same shadow again
  // Fixed, and taken.
  ASSERT_EQ(atmd_configure(&rig.dev, &atmd_rig_default_config, ATMD_APPLY_RESTART, 1, &err),
            ATMD_E_TIMEOUT);
  rig.step(in, out);
  EXPECT_EQ(atmd_commit_result(&rig.dev, &err), ATMD_OK);
  EXPECT_EQ(atmd_status(&rig.dev) & ATMD_STATUS_CONFIG_REJECTED, 0u);
}

}  // namespace
}  // namespace atmd_tb
