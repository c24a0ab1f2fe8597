// SPDX-License-Identifier: Apache-2.0
// The core's reciprocal: error bound and monotonicity over its whole input
// range (every value of the top 23 mantissa bits, low bits zero, one, random).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "atmd_formats.hpp"
#include "reciprocal.hpp"

namespace atmd_hls {
namespace {

TEST(HlsReciprocal, MantissaErrorBelow2ToMinus40AndMonotone) {
  const int IB = kRecipInBits, OB = kRecipOutBits;
  std::mt19937_64 rng(7);
  const uint64_t low_mask = (uint64_t(1) << (IB - 23)) - 1;
  double worst = 0;
  uint64_t prev_out = ~uint64_t(0);
  for (uint64_t top = 0; top < (uint64_t(1) << 23); ++top) {
    const uint64_t base = (uint64_t(1) << IB) | (top << (IB - 23));
    const uint64_t lows[3] = {0, low_mask, rng() & low_mask};
    for (uint64_t low : lows) {
      const uint64_t m = base | low;
      const uint64_t r = reciprocal_mantissa(m);
      const double exact = std::ldexp(1.0, IB + OB) / static_cast<double>(m);
      worst = std::max(worst, std::abs(static_cast<double>(r) - exact));
      if (low == 0) {  // monotone along the increasing sequence of base values
        ASSERT_LE(r, prev_out) << "at mantissa " << m;
        prev_out = r;
      }
    }
  }
  // Within one output LSB (2^-40) everywhere, the rounding included.
  EXPECT_LE(worst, 1.0);
}

TEST(HlsReciprocal, GeneralFormatsKeepRelativeErrorTiny) {
  typedef DefaultFormats::slow_t S;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> e(-12.0, 18.0);
  for (int k = 0; k < 200000; ++k) {
    const double x = std::pow(2.0, e(rng));
    const S xs = x;
    const double xq = xs.to_double();
    bool bad = false;
    const double r = reciprocal(xs, &bad).to_double();
    ASSERT_FALSE(bad) << x;
    // Relative 2^-39 from the mantissa, plus the result's own LSB (2^-44).
    EXPECT_LE(std::abs(r - 1.0 / xq), 1.0 / xq * std::ldexp(1.0, -39) + std::ldexp(1.0, -44)) << x;
  }
}

TEST(HlsReciprocal, NonPositiveOrOverflowingInputsFlagAndSaturate) {
  typedef DefaultFormats::slow_t S;
  bool bad = false;
  EXPECT_GT(reciprocal(S(0), &bad).to_double(), 524287.0);  // saturated, flagged
  EXPECT_TRUE(bad);
  bad = false;
  reciprocal(S(-3), &bad);
  EXPECT_TRUE(bad);
  bad = false;
  const S tiny = atmd_from_raw<S>(1);  // 2^-44: reciprocal 2^44 overflows Q20.44
  const S r = reciprocal(tiny, &bad);
  EXPECT_TRUE(bad);
  EXPECT_GT(r.to_double(), 524287.0);
  bad = false;
  EXPECT_NEAR(reciprocal_signed(S(-4), &bad).to_double(), -0.25, 1e-15);
  EXPECT_FALSE(bad);
}

}  // namespace
}  // namespace atmd_hls
