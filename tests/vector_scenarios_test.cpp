// SPDX-License-Identifier: Apache-2.0
// The CI regression's scenarios reach what they are in the list for
// (rtl_sim/rtl_regression.cpp): the window's entry and full ramp, the
// current limit, and the DAC code beyond full scale, in the HLS model's
// expected columns that the RTL is compared against.
#include "host/vector_scenarios.hpp"

#include <gtest/gtest.h>

namespace atmd_hls {
namespace {

TEST(VectorScenarios, WindowEntrySwitchesOnAndRampsUp) {
  const VectorSet s = generate_vectors("window-entry", 1, 0);
  ASSERT_EQ(s.rows.size(), 150000u);
  EXPECT_EQ(s.rows.front().v[kActive], 0);
  long on = 0, full = 0;
  for (const auto& r : s.rows) {
    on += r.v[kActive] != 0;
    full += r.v[kRamp] == (std::int64_t(1) << 31);
  }
  EXPECT_GT(on, 50000) << "the window opens at 45 Hz, 1 s in";
  EXPECT_GT(full, 20000) << "and the ramp reaches 1";
}

TEST(VectorScenarios, LimitsBindAndTheDacSaturates) {
  const VectorSet s = generate_vectors("limits", 1, 0);
  long limited_before = 0, saturated_after = 0, saturated_before = 0;
  for (size_t k = 0; k < s.rows.size(); ++k) {
    const bool after = k >= 50000;  // the 1.6 A limit from 1 s on
    if (!after) limited_before += s.rows[k].v[kLimited] != 0;
    if (!after) saturated_before += s.rows[k].v[kDacSaturated] != 0;
    if (after) saturated_after += s.rows[k].v[kDacSaturated] != 0;
  }
  EXPECT_GT(limited_before, 1000);
  EXPECT_EQ(saturated_before, 0) << "within the DAC's range while the limit is 1 A";
  EXPECT_GT(saturated_after, 1000);
}

}  // namespace
}  // namespace atmd_hls
