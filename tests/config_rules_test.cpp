// SPDX-License-Identifier: Apache-2.0
// The configuration's range rules (hls/config_rules.hpp) as config_valid()
// applies them: every field just outside, on and just inside each of its
// bounds (one stored LSB apart), from the rig's and the engine's default
// configurations. The RTL checker, generated from the same table, gets the
// same cases through its AXI4-Lite port (testbench/rtl_config_bounds_test.cpp).
#include <gtest/gtest.h>

#include <cstdio>

#include "atmd_core.hpp"
#include "host/config_bounds.hpp"
#include "host/pack_config.hpp"
#include "sim/loop_setup.hpp"

namespace atmd_hls {
namespace {

typedef DefaultFormats F;

void check(const CoreConfig& base, const char* what) {
  int skipped = 0;
  const std::vector<ConfigBoundCase> cases = config_bound_cases(base, &skipped);
  int rejected = 0;
  for (const ConfigBoundCase& c : cases) {
    EXPECT_EQ(config_valid(c.cfg), c.valid) << what << ": " << c.what;
    rejected += !c.valid;
  }
  std::printf("%s: %zu boundary cases (%d rejected), %d left out\n", what, cases.size(), rejected,
              skipped);
  // Three cases a rule, less those at the edge of a field's stored range
  // (an unsigned field at 0) or that break a second rule (a field-to-field
  // bound moved onto another): at most 10 of the 102.
  EXPECT_GE(static_cast<int>(cases.size()), 3 * cfgcheck::kRuleCount - 10);
  EXPECT_GE(rejected, cfgcheck::kRuleCount - 2);  // one side of every bound
}

// The bases have the self-tuner on, so that its conditional rules are at stake.
CoreConfig with_tuner(atmd::ControllerConfig c) {
  c.tuner_enable = true;
  return pack_config<F>(c);
}

TEST(ConfigRules, EveryBoundJustOutsideOnAndInside) {
  check(with_tuner(atmd::rig_controller_defaults()), "rig");
  check(with_tuner(atmd::engine_controller_defaults()), "engine");
}

// The tuner's rules hold only with tuner_enable: off, its fields are free.
TEST(ConfigRules, TunerRulesOnlyWithTheTunerOn) {
  CoreConfig c = with_tuner(atmd::rig_controller_defaults());
  ASSERT_TRUE(config_valid(c));
  c.tuner.bins = 1;
  EXPECT_FALSE(config_valid(c));
  const int reason = config_first_failure(c);
  ASSERT_GT(reason, 0);
  EXPECT_EQ(cfgcheck::kRules[reason - 1].field, cfgcheck::kTunerBins);
  c.tuner.enable = false;
  EXPECT_TRUE(config_valid(c));
  c.tuner.enable = true;
  c.tuner.bins = kTunerMaxBins;
  EXPECT_TRUE(config_valid(c));
  c.tuner.max_periods = static_cast<uint16_t>(c.tuner.periods - 1);
  EXPECT_FALSE(config_valid(c)) << "a longest lock-in below the shortest";
}

// A few cases by hand, as a reader would check them against the table.
TEST(ConfigRules, NamedBounds) {
  CoreConfig c = pack_config<F>(atmd::rig_controller_defaults());
  ASSERT_TRUE(config_valid(c));
  CoreConfig t = c;
  t.timeout_samples = 0;
  EXPECT_FALSE(config_valid(t)) << "a zero reference timeout";
  t.timeout_samples = 32767;
  EXPECT_TRUE(config_valid(t));
  t.timeout_samples = 32768;
  EXPECT_FALSE(config_valid(t));
  t = c;
  t.window_hi = t.window_lo;
  EXPECT_FALSE(config_valid(t)) << "an empty window";
  t = c;
  t.hpf_x = F::slow_t(1.0);
  EXPECT_FALSE(config_valid(t));
  t = c;
  t.sensor_stuck_periods = 15;
  EXPECT_FALSE(config_valid(t));
  t.sensor_stuck_periods = 16;
  EXPECT_TRUE(config_valid(t));
}

}  // namespace
}  // namespace atmd_hls
