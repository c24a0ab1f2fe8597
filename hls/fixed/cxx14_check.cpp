// SPDX-License-Identifier: Apache-2.0
// Compile-only check that fixed_point.hpp is valid, warning-free C++14 (the dialect of the HLS
// sources). Templates are only fully checked when instantiated, so this uses every operation,
// mostly in constant expressions, which also rejects undefined behaviour at compile time.
#include "fixed/ap_types.hpp"

namespace {

typedef ap_fixed<18, 2> coef_t;
typedef ap_fixed<24, 4, AP_RND_CONV, AP_SAT> sample_t;
typedef ap_ufixed<12, 1, AP_RND, AP_SAT_SYM> gain_t;
typedef ap_fixed<48, 16, AP_RND_ZERO, AP_SAT_ZERO> acc_t;

constexpr coef_t kCoef = 0.70710678118654752;
constexpr sample_t kSample = -1.5;
constexpr gain_t kGain = 0.25f;

// Exact arithmetic, then one conversion with the target's Q and O.
constexpr acc_t kAcc = kCoef * kSample + kGain - kCoef;
// kCoef is 46340 / 2^16 (AP_TRN), so the exact result is representable.
static_assert(kAcc == acc_t(-1.517730712890625), "mac");
static_assert(sample_t(kCoef * kSample * kSample * 8) == sample_t(1000), "both saturate to max");
static_assert((kCoef >> 1) < kCoef && (kCoef << 2) < 0 && -kCoef < 0, "shifts wrap, negation");
static_assert(kCoef.rshift<2>() == kCoef * ap_ufixed<3, -1>(0.25), "binary point moves exactly");
static_assert(ap_fixed<8, 4, AP_TRN>(-7.5).to_int() == -7, "to_int truncates toward zero");
static_assert(ap_fixed<8, 4, AP_RND_INF>(-7.5).to_double() == -7.5, "exact");
static_assert(ap_fixed<4, 4, AP_RND, AP_SAT_SYM>(-8) == -7, "symmetric saturation");
static_assert(ap_fixed<8, 4, AP_TRN, AP_WRAP_SM>(9).to_double() == 6.9375, "sign-magnitude wrap");
static_assert(ap_fixed<64, 32>(3) * ap_fixed<64, 32>(-2) == -6, "128-bit product");
static_assert(kCoef.range(15, 12) == 0xB && kCoef[17] == false, "bit access");
static_assert(atmd_from_raw<coef_t>(atmd_raw(kCoef)) == kCoef, "raw round trip");

// ap_[u]int: wrap on assignment, widening arithmetic.
constexpr ap_uint<4> kNibble = 17;
constexpr ap_int<9> kSum = ap_int<8>(-128) + ap_uint<7>(127);
static_assert(kNibble == 1 && kSum == -1 && (ap_uint<8>(200) + 100) == 300, "ints");
static_assert((ap_uint<8>(0xF0) >> 4) == 0xF && (ap_int<8>(-16) >> 2) == -4, "int shifts");
static_assert((ap_uint<8>(0xF0) & ap_uint<8>(0x3C)) == 0x30 && ~ap_uint<4>(5) == 10, "bitwise");

constexpr int count_to(int n) {
  ap_uint<3> c = 0;
  int wraps = 0;
  for (int i = 0; i < n; ++i) {
    c++;
    if (c == 0) ++wraps;
  }
  return wraps;
}
static_assert(count_to(17) == 2, "counter wraps");

constexpr double accumulate() {
  acc_t acc = 0;
  sample_t x = kSample;
  for (int i = 0; i < 4; ++i) {
    acc += x * kCoef;
    acc -= 1;
    acc *= kGain;
    x <<= 1;
    x >>= ap_uint<2>(1);
    --x;
    ++x;
  }
  return acc.to_double();
}
static_assert(accumulate() < 0, "compound assignment");

}  // namespace

// Keeps a run-time use too, so nothing is only checked in constant evaluation.
double atmd_hls_cxx14_check(double in) {
  sample_t x = in;
  acc_t acc = x * kCoef + ap_int<12>(3) - 2;
  ap_int<16> i = acc;
  if (x > kSample && i != 0 && x.is_neg()) acc -= x;
  return acc.to_double() + static_cast<double>(i.to_int64()) + static_cast<double>(x.to_uint64());
}
