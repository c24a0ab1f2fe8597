// SPDX-License-Identifier: Apache-2.0
// The RTL's configuration checker (atmd_config_store.sv, its rules generated
// from hls/config_rules.hpp) through the core's AXI4-Lite port: every
// boundary case of tests/config_rules_test.cpp written to the shadow and
// COMMITted; STATUS.config_rejected after the next period must be the HLS
// verdict. And the register map's edges: the last configuration word is
// stored and read back, one word past it answers SLVERR.
#include <gtest/gtest.h>

#include <cstdio>

#include "atmd_core.hpp"
#include "host/config_bounds.hpp"
#include "host/pack_config.hpp"
#include "host/register_map.hpp"
#include "rtl_core.hpp"
#include "sim/loop_setup.hpp"

namespace atmd_tb {
namespace {

typedef atmd_hls::DefaultFormats F;

TEST(RtlConfigBounds, EveryBoundAsTheHlsCore) {
  // The tuner on in the base: its conditional rules are at stake (the
  // checker's verdict only; the tuner's datapath is not exercised here).
  atmd::ControllerConfig rig = atmd::rig_controller_defaults();
  rig.tuner_enable = true;
  const atmd_hls::CoreConfig base = atmd_hls::pack_config<F>(rig);
  int skipped = 0;
  const auto cases = atmd_hls::config_bound_cases(base, &skipped);
  RtlCore core;
  core.power_on(base);
  atmd_hls::VectorRow row{};
  int n = 0, reasons = 0;
  std::uint32_t reason = 0;
  for (const auto& r : atmd_hls::status_registers())
    if (std::string(r.name) == "config_reject_reason") reason = r.address;
  ASSERT_NE(reason, 0u);
  for (const auto& c : cases) {
    ASSERT_EQ(atmd_hls::config_valid(c.cfg), c.valid) << c.what;
    core.commit(c.cfg);
    core.step(0, 0, 0, row);
    EXPECT_EQ(row.v[atmd_hls::kConfigRejected], c.valid ? 0 : 1) << c.what;
    // The reason: the first failing rule, as the HLS model names it.
    EXPECT_EQ(static_cast<int>(core.axi_read(reason)), atmd_hls::config_first_failure(c.cfg))
        << c.what;
    reasons += !c.valid;
    if (c.valid) {  // back to the base for the next case
      core.commit(base);
      core.step(0, 0, 0, row);
      ASSERT_EQ(row.v[atmd_hls::kConfigRejected], 0);
    }
    ++n;
  }
  std::printf("%d boundary cases through AXI4-Lite, as the HLS core (%d reasons)\n", n, reasons);
  EXPECT_GT(reasons, atmd_hls::cfgcheck::kRuleCount - 5);
  EXPECT_GT(n, 3 * atmd_hls::cfgcheck::kRuleCount - 10);
}

TEST(RtlConfigBounds, RegisterMapEdges) {
  RtlCore core;
  core.power_on(atmd_hls::pack_config<F>(atmd::rig_controller_defaults()));
  const std::uint32_t last =
      atmd_hls::kRegConfigBase + 4u * static_cast<std::uint32_t>(atmd_hls::config_word_count() - 1);
  const auto& fields = atmd_hls::config_fields();
  ASSERT_EQ(fields.back().address + 4u * static_cast<std::uint32_t>((fields.back().width - 1) / 32),
            last);
  // The last word's stored bits: the field's width less its lower words.
  const int top_bits = fields.back().width - 32 * ((fields.back().width - 1) / 32);
  const std::uint32_t mask = top_bits >= 32 ? 0xFFFFFFFFu : ((1u << top_bits) - 1u);
  int resp = -1;
  EXPECT_EQ(core.axi_write(last, 0x81234u), 0);
  EXPECT_EQ(core.axi_read(last, &resp), 0x81234u & mask);
  EXPECT_EQ(resp, 0);
  EXPECT_EQ(core.axi_write(last + 4, 1), 2) << "one word past the configuration";
  core.axi_read(last + 4, &resp);
  EXPECT_EQ(resp, 2);
  EXPECT_EQ(core.axi_write(atmd_hls::kRegConfigBase - 4, 1), 2) << "one word before it";
}

}  // namespace
}  // namespace atmd_tb
