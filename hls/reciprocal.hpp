// SPDX-License-Identifier: Apache-2.0
#pragma once
// Fixed-point reciprocal: a 64-entry seed table and three Newton steps on the
// normalized mantissa (C++14, synthesizable; bounded iterations, no division).
//
//   x = m 2^e, m in [1, 2) rounded to 40 bits (39 fraction bits)
//   y0 = table[top 6 fraction bits of m]   (|y0 m - 1| < 2^-7)
//   y <- y (2 - m y), three times          (error squares: < 2^-56)
//   1/x = y 2^-e
// The result is rounded to 41 significant bits: relative error below 2^-39
// (2e-12) including the input rounding, and monotone non-increasing in m
// (tests/hls_reciprocal_test.cpp checks every one of the 2^23 values of the
// top 23 fraction bits, with the low bits zero, one and random). The gains
// need ~1e-9: the low-pass cutoff's error feeds straight into how the
// accelerometer noise near the cutoff is filtered, and the DAC budget is
// 0.5 LSB of 32768 at full current.
#include <stdint.h>

#include "fixed/ap_types.hpp"

namespace atmd_hls {

namespace recip_detail {

// Seed for the mantissa interval [1 + i/64, 1 + (i+1)/64): the reciprocal of
// its midpoint, in Q1.15, generated at compile time from integers only.
struct SeedTable {
  uint16_t v[64];
  constexpr SeedTable() : v() {
    for (int i = 0; i < 64; ++i) {
      // 2^15 / (1 + (i + 0.5) / 64) = 2^15 * 128 / (128 + 2i + 1), rounded
      const uint32_t num = (1u << 15) * 128u, den = 128u + 2u * static_cast<uint32_t>(i) + 1u;
      v[i] = static_cast<uint16_t>((num + den / 2) / den);
    }
  }
};
constexpr SeedTable kSeeds{};

}  // namespace recip_detail

const int kRecipInBits = 39;   // mantissa fraction bits
const int kRecipOutBits = 40;  // result fraction bits (Q1.40)

// Mantissa in [1, 2) as Q1.39 raw bits (bit 39 set) -> 1/m in (0.5, 1] as
// Q1.40 raw bits (2^40 = 1.0).
inline uint64_t reciprocal_mantissa(uint64_t m_q39) {
#pragma HLS INLINE
  typedef ap_ufixed<40, 1> m_t;          // m, Q1.39
  typedef ap_ufixed<62, 2, AP_RND> y_t;  // iterate, Q2.60
  const m_t m = atmd_from_raw<m_t>(static_cast<int64_t>(m_q39));
  const unsigned idx = static_cast<unsigned>((m_q39 >> (kRecipInBits - 6)) & 63u);
  y_t y = atmd_from_raw<ap_ufixed<16, 1> >(recip_detail::kSeeds.v[idx]);
NEWTON:
  for (int it = 0; it < 3; ++it) {
    const ap_fixed<63, 3, AP_RND> e = ap_fixed<63, 3>(2) - m * y;  // 2 - m y, ~1
    y = y * e;
  }
  const ap_ufixed<41, 1, AP_RND, AP_SAT> r = y;  // (0.5, 1], Q1.40
  return static_cast<uint64_t>(atmd_raw(r));
}

// 1/x for x > 0 in format T (any ap_fixed up to 64 bits): normalized by the
// leading one, rounded to 40 significant bits, reciprocal, denormalized.
// x <= 0 returns the largest value of T (saturated) and sets *bad.
template <class T>
T reciprocal(const T& x, bool* bad = 0) {
#pragma HLS INLINE
  const int W = T::width, F = T::width - T::iwidth;
  const int64_t raw = static_cast<int64_t>(atmd_raw(x));
  if (raw <= 0) {
    if (bad) *bad = true;
    return atmd_from_raw<T>(static_cast<int64_t>((uint64_t(1) << (W - 1)) - 1));
  }
  // Leading one at bit k: x = raw 2^-F, m = raw 2^-k in [1, 2).
  int k = 0;
LEADING_ONE:
  for (int b = W - 2; b >= 0; --b)
    if (((raw >> b) & 1) != 0 && k == 0) k = b;
  // m to Q1.39 with rounding (a carry to 2.0 is caught below).
  const int IB = kRecipInBits;
  uint64_t m;
  if (k >= IB) {
    const int sh = k - IB;
    m = sh > 0 ? ((static_cast<uint64_t>(raw) + (uint64_t(1) << (sh - 1))) >> sh)
               : static_cast<uint64_t>(raw);
  } else {
    m = static_cast<uint64_t>(raw) << (IB - k);
  }
  if (m >> (IB + 1)) {  // rounded up to 2.0
    m >>= 1;
    ++k;
  }
  const uint64_t r = reciprocal_mantissa(m);  // 1/m, Q1.40
  // 1/x = (1/m) 2^(F - k): raw result = r 2^(F - k) 2^F / 2^40.
  const int sh = 2 * F - k - kRecipOutBits;
  const uint64_t max = (uint64_t(1) << (W - 1)) - 1;
  uint64_t out;
  if (sh >= 0) {
    // 2^40 <= r < 2^41: a shift of 23 or more leaves 64 bits; saturate.
    out = sh >= 23 ? ~uint64_t(0) : (r << sh);
  } else {
    out = (-sh >= 60) ? 0 : ((r + (uint64_t(1) << (-sh - 1))) >> (-sh));
  }
  if (out > max) {
    if (bad) *bad = true;
    out = max;
  }
  return atmd_from_raw<T>(static_cast<int64_t>(out));
}

}  // namespace atmd_hls

namespace atmd_hls {
// 1/x for x != 0 of either sign.
template <class T>
T reciprocal_signed(const T& x, bool* bad = 0) {
#pragma HLS INLINE
  if (x < 0) return T(-reciprocal(T(-x), bad));
  return reciprocal(x, bad);
}
}  // namespace atmd_hls
