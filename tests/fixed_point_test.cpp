// SPDX-License-Identifier: Apache-2.0
// Tests for hls/fixed/fixed_point.hpp: every operation and every quantization / overflow mode,
// bit for bit against SystemC's sc_fixed / sc_ufixed, over randomized operands (fixed seeds) plus
// the edge cases: most negative and largest values, rounding ties of both signs, overflow by one
// LSB, most-negative squared, and conversions that widen and narrow. Behaviour where the vendor's
// simulation model differs from SystemC (shifts, mixed-signedness comparisons) is checked against
// hand-derived expectations instead.
//
// Built with -DATMD_FIXED_POINT_COMPILE_FAIL=n, this file is instead a snippet that must not
// compile (see tests/CMakeLists.txt): unsupported features fail loudly.
#ifdef ATMD_FIXED_POINT_COMPILE_FAIL
#include "fixed/ap_types.hpp"
#if ATMD_FIXED_POINT_COMPILE_FAIL == 1
ap_fixed<16, 4, AP_TRN, AP_WRAP, 2> with_saturation_bits;  // N != 0
#elif ATMD_FIXED_POINT_COMPILE_FAIL == 2
ap_ufixed<16, 4, AP_TRN, AP_WRAP_SM> unsigned_sign_magnitude;
#elif ATMD_FIXED_POINT_COMPILE_FAIL == 3
auto too_wide = ap_fixed<64, 8>(1) * ap_fixed<64, 8>(1) * ap_fixed<2, 1>(0);  // 130 bits
#elif ATMD_FIXED_POINT_COMPILE_FAIL == 4
auto with_double = ap_fixed<16, 4>(1) * 0.5;  // no floating point in arithmetic
#endif
int main() { return 0; }
#else

#ifndef SC_INCLUDE_FX
#define SC_INCLUDE_FX
#endif
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <systemc>
#include <type_traits>
#include <vector>

#include "fixed/ap_types.hpp"

// libsystemc refers to sc_main; only its datatypes are used here, no simulation is started.
int sc_main(int, char**) { return 0; }

namespace {

__extension__ typedef __int128 i128;
__extension__ typedef unsigned __int128 u128;

constexpr int kCases = 100000;         // per operation and configuration
constexpr int kCasesPerMode = 20000;   // per (configuration, Q, O) in the mode cross-products
constexpr int kCasesPerModeOp = 5000;  // per (operation result, Q, O)

constexpr ap_q_mode kAllQ[] = {AP_RND,      AP_RND_ZERO, AP_RND_MIN_INF, AP_RND_INF,
                               AP_RND_CONV, AP_TRN,      AP_TRN_ZERO};

constexpr sc_dt::sc_q_mode to_sc(ap_q_mode q) {
  switch (q) {
    case AP_RND:
      return sc_dt::SC_RND;
    case AP_RND_ZERO:
      return sc_dt::SC_RND_ZERO;
    case AP_RND_MIN_INF:
      return sc_dt::SC_RND_MIN_INF;
    case AP_RND_INF:
      return sc_dt::SC_RND_INF;
    case AP_RND_CONV:
      return sc_dt::SC_RND_CONV;
    case AP_TRN:
      return sc_dt::SC_TRN;
    case AP_TRN_ZERO:
      return sc_dt::SC_TRN_ZERO;
  }
  return sc_dt::SC_TRN;
}
constexpr sc_dt::sc_o_mode to_sc(ap_o_mode o) {
  switch (o) {
    case AP_SAT:
      return sc_dt::SC_SAT;
    case AP_SAT_ZERO:
      return sc_dt::SC_SAT_ZERO;
    case AP_SAT_SYM:
      return sc_dt::SC_SAT_SYM;
    case AP_WRAP:
      return sc_dt::SC_WRAP;
    case AP_WRAP_SM:
      return sc_dt::SC_WRAP_SM;
  }
  return sc_dt::SC_WRAP;
}

// Parameters of one of our fixed types, and the SystemC type with the same format and modes.
template <class T>
struct fx;
template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>
struct fx<ap_fixed<W, I, Q, O, N> > {
  static constexpr int w = W, i = I, f = W - I;
  static constexpr bool s = true;
  using sc = sc_dt::sc_fixed<W, I, to_sc(Q), to_sc(O)>;
  using plain_sc = sc_dt::sc_fixed<W, I>;
};
template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>
struct fx<ap_ufixed<W, I, Q, O, N> > {
  static constexpr int w = W, i = I, f = W - I;
  static constexpr bool s = false;
  using sc = sc_dt::sc_ufixed<W, I, to_sc(Q), to_sc(O)>;
  using plain_sc = sc_dt::sc_ufixed<W, I>;
};

template <int W, int I, bool S, ap_q_mode Q = AP_TRN, ap_o_mode O = AP_WRAP>
using fixed_t = std::conditional_t<S, ap_fixed<W, I, Q, O>, ap_ufixed<W, I, Q, O> >;

// ---- 128-bit helpers -------------------------------------------------------------------------

u128 mask(int w) { return w >= 128 ? ~u128(0) : (u128(1) << w) - 1; }
i128 wrap(u128 bits, int w, bool s) {
  u128 r = bits & mask(w);
  if (s && w < 128 && ((r >> (w - 1)) & 1)) r |= ~mask(w);
  return static_cast<i128>(r);
}
i128 min_raw(int w, bool s) { return s ? static_cast<i128>(~mask(w - 1)) : 0; }
i128 max_raw(int w, bool s) { return static_cast<i128>(mask(s ? w - 1 : w)); }

std::string hex(i128 v) {
  const bool neg = v < 0;
  u128 m = neg ? u128(0) - static_cast<u128>(v) : static_cast<u128>(v);
  std::string s;
  do {
    s.insert(s.begin(), "0123456789abcdef"[static_cast<int>(m & 15)]);
    m >>= 4;
  } while (m != 0);
  return (neg ? "-0x" : "0x") + s;
}

// Stored bits of a SystemC value of width w, sign-extended when s.
i128 sc_raw(const sc_dt::sc_fxnum& v, int w, bool s) {
  u128 bits = v.range(std::min(w, 64) - 1, 0).to_uint64();
  if (w > 64) bits |= static_cast<u128>(v.range(w - 1, 64).to_uint64()) << 64;
  return wrap(bits, w, s);
}

// Builds a SystemC value from stored bits (w <= 128).
template <class Sc>
Sc sc_from_raw(i128 raw, int w) {
  Sc v;
  const u128 bits = static_cast<u128>(raw);
  v.range(std::min(w, 64) - 1, 0) = static_cast<sc_dt::uint64>(bits);
  if (w > 64) v.range(w - 1, 64) = static_cast<sc_dt::uint64>(bits >> 64);
  return v;
}

template <class T>
i128 raw_of(const T& x) {
  return static_cast<i128>(atmd_raw(x));
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : rng_(seed) {}
  std::uint64_t next() { return rng_(); }
  u128 bits() { return (static_cast<u128>(rng_()) << 64) | rng_(); }
  int below(int n) { return static_cast<int>(rng_() % static_cast<std::uint64_t>(n)); }

  // Stored values of a w-bit type: extremes, uniform bit patterns and values of every magnitude.
  i128 raw(int w, bool s) {
    const int kind = below(16);
    if (kind == 0) {
      const i128 edges[] = {min_raw(w, s),     min_raw(w, s) + 1, -1, 0, 1,
                            max_raw(w, s) - 1, max_raw(w, s)};
      return wrap(static_cast<u128>(edges[below(7)]), w, s);
    }
    if (kind < 6) return wrap(bits(), w, s);
    const int k = 1 + below(w);
    const i128 v = static_cast<i128>(bits() & mask(k));
    return wrap(static_cast<u128>(s && (next() & 1) ? -v : v), w, s);
  }

 private:
  std::mt19937_64 rng_;
};

// ---- conversions (assignment between formats, every Q and O) ---------------------------------

// Source values around the target's boundaries and rounding points, in source LSBs: the target's
// extremes and one target LSB beyond them, exact ties (+-half a target LSB), one source LSB off.
std::vector<i128> conversion_edges(int ws, int fs, bool ss, int wd, int fd, bool sd, Rng& rng) {
  std::vector<i128> out = {min_raw(ws, ss), max_raw(ws, ss), 0, 1, -1, min_raw(ws, ss) + 1};
  const i128 lo = min_raw(ws, ss), hi = max_raw(ws, ss);
  auto add = [&](i128 v) {
    if (v >= lo && v <= hi) out.push_back(v);
  };
  const int d = fs - fd;  // source LSBs per target LSB is 2^d
  if (d >= 0 && d < 60) {
    const i128 step = i128(1) << d;
    for (const i128 b : {min_raw(wd, sd), max_raw(wd, sd), i128(0)}) {
      if (b > (i128(1) << 66) || b < -(i128(1) << 66)) continue;
      for (int off = -2; off <= 2; ++off) {
        const i128 c = (b + off) * step;
        add(c);
        add(c + 1);
        add(c - 1);
        if (d >= 1) {
          add(c + step / 2);
          add(c - step / 2);
        }
      }
    }
    for (int k = 0; k < 40 && d >= 1; ++k) {  // ties at random places, both signs
      const i128 base = wrap(rng.bits(), std::max(1, ws - d), true) * step;
      add(base + step / 2);
      add(-base - step / 2);
    }
  } else if (d < 0 && -d < 60) {
    const int e = -d;  // target LSBs per source LSB is 2^e
    for (const i128 b : {min_raw(wd, sd), max_raw(wd, sd)}) {
      if (b > (i128(1) << 100) || b < -(i128(1) << 100)) continue;
      const i128 q = b >= 0 ? b >> e : -((-b) >> e);
      for (int off = -2; off <= 2; ++off) add(q + off);
    }
  }
  return out;
}

template <class Src, class Dst>
void check_conversion(std::uint64_t seed, int n) {
  using S = fx<Src>;
  using D = fx<Dst>;
  Rng rng(seed);
  std::vector<i128> values = conversion_edges(S::w, S::f, S::s, D::w, D::f, D::s, rng);
  for (int k = 0; k < n; ++k) values.push_back(rng.raw(S::w, S::s));
  int failures = 0;
  for (const i128 raw : values) {
    const Src a = atmd_from_raw<Src>(raw);
    const Dst ours = a;
    const typename D::sc expected = sc_from_raw<typename S::plain_sc>(raw, S::w);
    const i128 want = sc_raw(expected, D::w, D::s);
    if (raw_of(ours) != want && ++failures <= 5) {
      ADD_FAILURE() << "convert <" << S::w << "," << S::i << (S::s ? ",s" : ",u") << "> -> <"
                    << D::w << "," << D::i << (D::s ? ",s" : ",u") << "> Q=" << Dst::qmode
                    << " O=" << Dst::omode << ": src " << hex(raw) << " got " << hex(raw_of(ours))
                    << " want " << hex(want);
    }
  }
  EXPECT_EQ(failures, 0);
}

template <class Src, int Wd, int Id, bool Sd, ap_q_mode Q>
void check_conversion_all_o(std::uint64_t seed, int n) {
  check_conversion<Src, fixed_t<Wd, Id, Sd, Q, AP_WRAP> >(seed, n);
  check_conversion<Src, fixed_t<Wd, Id, Sd, Q, AP_SAT> >(seed + 1, n);
  check_conversion<Src, fixed_t<Wd, Id, Sd, Q, AP_SAT_ZERO> >(seed + 2, n);
  check_conversion<Src, fixed_t<Wd, Id, Sd, Q, AP_SAT_SYM> >(seed + 3, n);
  if constexpr (Sd) check_conversion<Src, fixed_t<Wd, Id, Sd, Q, AP_WRAP_SM> >(seed + 4, n);
}

template <class Src, int Wd, int Id, bool Sd>
void check_conversion_all_modes(std::uint64_t seed, int n) {
  check_conversion_all_o<Src, Wd, Id, Sd, AP_TRN>(seed, n);
  check_conversion_all_o<Src, Wd, Id, Sd, AP_TRN_ZERO>(seed + 10, n);
  check_conversion_all_o<Src, Wd, Id, Sd, AP_RND>(seed + 20, n);
  check_conversion_all_o<Src, Wd, Id, Sd, AP_RND_ZERO>(seed + 30, n);
  check_conversion_all_o<Src, Wd, Id, Sd, AP_RND_MIN_INF>(seed + 40, n);
  check_conversion_all_o<Src, Wd, Id, Sd, AP_RND_INF>(seed + 50, n);
  check_conversion_all_o<Src, Wd, Id, Sd, AP_RND_CONV>(seed + 60, n);
}

TEST(FixedPointConvert, NarrowBothEnds) {
  check_conversion_all_modes<ap_fixed<48, 16>, 24, 4, true>(100, kCasesPerMode);
  check_conversion_all_modes<ap_fixed<24, 4>, 18, 1, true>(200, kCasesPerMode);
  check_conversion_all_modes<ap_fixed<64, 32>, 12, 2, true>(300, kCasesPerMode);
}

TEST(FixedPointConvert, DropAllFractionBits) {
  check_conversion_all_modes<ap_fixed<32, 8>, 16, 16, true>(400, kCasesPerMode);
  check_conversion_all_modes<ap_fixed<64, 0>, 64, 63, true>(500, kCasesPerMode);
}

TEST(FixedPointConvert, Widen) {
  check_conversion_all_modes<ap_fixed<18, 1>, 32, 8, true>(600, kCasesPerMode);
  check_conversion_all_modes<ap_fixed<24, 4>, 48, 16, true>(700, kCasesPerMode);
}

TEST(FixedPointConvert, NegativeAndLargeIntegerWidths) {
  check_conversion_all_modes<ap_fixed<16, 16>, 8, -2, true>(800, kCasesPerMode);
  check_conversion_all_modes<ap_fixed<8, -2>, 24, 4, true>(900, kCasesPerMode);
  check_conversion_all_modes<ap_fixed<20, 30>, 24, 4, true>(1000, kCasesPerMode);
  // Scaling up by 2^76 needs more than 128 bits before the overflow handling.
  check_conversion_all_modes<ap_fixed<64, 64>, 16, -60, true>(1100, kCasesPerMode);
}

TEST(FixedPointConvert, Unsigned) {
  check_conversion_all_modes<ap_ufixed<32, 8>, 16, 4, true>(1200, kCasesPerMode);
  check_conversion_all_modes<ap_fixed<24, 4>, 16, 2, false>(1300, kCasesPerMode);
  check_conversion_all_modes<ap_ufixed<64, 32>, 40, 20, false>(1400, kCasesPerMode);
}

// ---- arithmetic ------------------------------------------------------------------------------

enum class Op { kAdd, kSub, kMul };

template <Op op, class A, class B>
auto apply(const A& a, const B& b) {
  if constexpr (op == Op::kAdd) {
    return a + b;
  } else if constexpr (op == Op::kSub) {
    return a - b;
  } else {
    return a * b;
  }
}

// The vendor's result formats.
template <Op op, class A, class B>
constexpr void check_result_type() {
  using R = decltype(apply<op>(std::declval<A>(), std::declval<B>()));
  constexpr int fa = fx<A>::f, fb = fx<B>::f;
  constexpr bool sa = fx<A>::s, sb = fx<B>::s;
  constexpr int ia = fx<A>::i + (sb && !sa), ib = fx<B>::i + (sa && !sb);
  constexpr int plus_i = std::max(ia, ib) + 1;
  if constexpr (op == Op::kMul) {
    static_assert(fx<R>::w == fx<A>::w + fx<B>::w && fx<R>::i == fx<A>::i + fx<B>::i);
    static_assert(fx<R>::s == (sa || sb));
  } else {
    static_assert(fx<R>::i == plus_i && fx<R>::f == std::max(fa, fb));
    static_assert(fx<R>::s == (op == Op::kSub || sa || sb));
  }
  static_assert(R::qmode == AP_TRN && R::omode == AP_WRAP);
}

template <Op op, class A, class B>
void check_arith(std::uint64_t seed, int n) {
  check_result_type<op, A, B>();
  using R = decltype(apply<op>(std::declval<A>(), std::declval<B>()));
  Rng rng(seed);
  std::vector<std::pair<i128, i128> > cases;
  const i128 edges_a[] = {min_raw(fx<A>::w, fx<A>::s), max_raw(fx<A>::w, fx<A>::s), 0, 1, -1};
  const i128 edges_b[] = {min_raw(fx<B>::w, fx<B>::s), max_raw(fx<B>::w, fx<B>::s), 0, 1, -1};
  for (const i128 x : edges_a) {
    for (const i128 y : edges_b) {
      cases.emplace_back(wrap(static_cast<u128>(x), fx<A>::w, fx<A>::s),
                         wrap(static_cast<u128>(y), fx<B>::w, fx<B>::s));
    }
  }
  for (int k = 0; k < n; ++k) {
    cases.emplace_back(rng.raw(fx<A>::w, fx<A>::s), rng.raw(fx<B>::w, fx<B>::s));
  }
  int failures = 0;
  for (const auto& c : cases) {
    const A a = atmd_from_raw<A>(c.first);
    const B b = atmd_from_raw<B>(c.second);
    const R r = apply<op>(a, b);
    const auto sa = sc_from_raw<typename fx<A>::plain_sc>(c.first, fx<A>::w);
    const auto sb = sc_from_raw<typename fx<B>::plain_sc>(c.second, fx<B>::w);
    // SystemC computes exactly (sc_fxval); the result format holds the exact value.
    const typename fx<R>::plain_sc sr = apply<op>(sa, sb);
    const i128 want = sc_raw(sr, fx<R>::w, fx<R>::s);
    if (raw_of(r) != want && ++failures <= 5) {
      ADD_FAILURE() << "op " << static_cast<int>(op) << " a=" << hex(c.first)
                    << " b=" << hex(c.second) << " got " << hex(raw_of(r)) << " want " << hex(want);
    }
  }
  EXPECT_EQ(failures, 0);
}

template <class A, class B>
void check_all_arith(std::uint64_t seed) {
  check_arith<Op::kAdd, A, B>(seed, kCases);
  check_arith<Op::kSub, A, B>(seed + 1, kCases);
  check_arith<Op::kMul, A, B>(seed + 2, kCases);
  check_arith<Op::kAdd, B, A>(seed + 3, kCases / 10);
  check_arith<Op::kSub, B, A>(seed + 4, kCases / 10);
}

TEST(FixedPointArith, Signed) {
  check_all_arith<ap_fixed<24, 4>, ap_fixed<24, 4> >(2000);
  check_all_arith<ap_fixed<32, 8>, ap_fixed<18, 1> >(2100);
  check_all_arith<ap_fixed<18, 1>, ap_fixed<18, 1> >(2200);
  check_all_arith<ap_fixed<16, 16>, ap_fixed<8, -2> >(2300);
  check_all_arith<ap_fixed<20, 30>, ap_fixed<18, 1> >(2400);
}

TEST(FixedPointArith, WideResults) {
  check_all_arith<ap_fixed<48, 16>, ap_fixed<48, 16> >(2500);  // 96-bit product
  check_all_arith<ap_fixed<64, 32>, ap_fixed<64, 32> >(2600);  // 128-bit product
  check_all_arith<ap_fixed<12, 2>, ap_fixed<64, 60> >(2700);
  check_all_arith<ap_fixed<63, 0>, ap_fixed<64, 64> >(2800);  // 128-bit sum
}

TEST(FixedPointArith, UnsignedAndMixed) {
  check_all_arith<ap_ufixed<16, 8>, ap_fixed<12, 4> >(2900);
  check_all_arith<ap_ufixed<32, 0>, ap_ufixed<32, 0> >(3000);
  check_all_arith<ap_ufixed<63, 30>, ap_ufixed<64, 32> >(3100);  // 127-bit unsigned product
  check_all_arith<ap_fixed<64, 20>, ap_ufixed<40, 40> >(3200);
}

TEST(FixedPointArith, MostNegativeSquared) {
  const ap_fixed<18, 1> m = atmd_from_raw<ap_fixed<18, 1> >(min_raw(18, true));
  EXPECT_EQ(m.to_double(), -1.0);
  const auto p = m * m;  // +1.0 needs the extra integer bit of the <36, 2> product
  EXPECT_EQ(p.to_double(), 1.0);
  const ap_fixed<18, 1> wrapped = p;
  const ap_fixed<18, 1, AP_TRN, AP_SAT> saturated = p;
  EXPECT_EQ(wrapped.to_double(), -1.0);
  EXPECT_EQ(raw_of(saturated), max_raw(18, true));
  const ap_fixed<64, 32> m64 = atmd_from_raw<ap_fixed<64, 32> >(min_raw(64, true));
  const auto p64 = m64 * m64;  // 2^62, the largest 128-bit product
  EXPECT_EQ(raw_of(p64), i128(1) << 126);
  const ap_fixed<48, 16, AP_RND, AP_SAT> p64_sat = p64;
  EXPECT_EQ(raw_of(p64_sat), max_raw(48, true));
}

// Exact results assigned with each Q and O (what `ap_fixed<..., Q, O> y = a * b;` does).
template <Op op, class A, class B, class Dst>
void check_arith_assign(std::uint64_t seed, int n) {
  Rng rng(seed);
  int failures = 0;
  for (int k = 0; k < n; ++k) {
    const i128 x = rng.raw(fx<A>::w, fx<A>::s), y = rng.raw(fx<B>::w, fx<B>::s);
    const Dst ours = apply<op>(atmd_from_raw<A>(x), atmd_from_raw<B>(y));
    const typename fx<Dst>::sc want = apply<op>(sc_from_raw<typename fx<A>::plain_sc>(x, fx<A>::w),
                                                sc_from_raw<typename fx<B>::plain_sc>(y, fx<B>::w));
    if (raw_of(ours) != sc_raw(want, fx<Dst>::w, fx<Dst>::s) && ++failures <= 5) {
      ADD_FAILURE() << "Q=" << Dst::qmode << " O=" << Dst::omode << " a=" << hex(x)
                    << " b=" << hex(y) << " got " << hex(raw_of(ours));
    }
  }
  EXPECT_EQ(failures, 0);
}

template <Op op, class A, class B, int Wd, int Id, ap_q_mode Q>
void check_arith_assign_all_o(std::uint64_t seed, int n) {
  check_arith_assign<op, A, B, ap_fixed<Wd, Id, Q, AP_WRAP> >(seed, n);
  check_arith_assign<op, A, B, ap_fixed<Wd, Id, Q, AP_SAT> >(seed + 1, n);
  check_arith_assign<op, A, B, ap_fixed<Wd, Id, Q, AP_SAT_ZERO> >(seed + 2, n);
  check_arith_assign<op, A, B, ap_fixed<Wd, Id, Q, AP_SAT_SYM> >(seed + 3, n);
  check_arith_assign<op, A, B, ap_fixed<Wd, Id, Q, AP_WRAP_SM> >(seed + 4, n);
}

template <Op op, class A, class B, int Wd, int Id>
void check_arith_assign_all_modes(std::uint64_t seed, int n) {
  check_arith_assign_all_o<op, A, B, Wd, Id, AP_TRN>(seed, n);
  check_arith_assign_all_o<op, A, B, Wd, Id, AP_TRN_ZERO>(seed + 10, n);
  check_arith_assign_all_o<op, A, B, Wd, Id, AP_RND>(seed + 20, n);
  check_arith_assign_all_o<op, A, B, Wd, Id, AP_RND_ZERO>(seed + 30, n);
  check_arith_assign_all_o<op, A, B, Wd, Id, AP_RND_MIN_INF>(seed + 40, n);
  check_arith_assign_all_o<op, A, B, Wd, Id, AP_RND_INF>(seed + 50, n);
  check_arith_assign_all_o<op, A, B, Wd, Id, AP_RND_CONV>(seed + 60, n);
}

TEST(FixedPointArith, AssignWithEveryMode) {
  check_arith_assign_all_modes<Op::kMul, ap_fixed<24, 4>, ap_fixed<18, 1>, 24, 4>(3300,
                                                                                  kCasesPerModeOp);
  check_arith_assign_all_modes<Op::kMul, ap_fixed<64, 32>, ap_fixed<64, 32>, 48, 16>(
      3400, kCasesPerModeOp);
  check_arith_assign_all_modes<Op::kAdd, ap_fixed<32, 8>, ap_fixed<18, 1>, 16, 2>(3500,
                                                                                  kCasesPerModeOp);
  check_arith_assign_all_modes<Op::kSub, ap_fixed<24, 4>, ap_ufixed<24, 4>, 24, 4>(3600,
                                                                                   kCasesPerModeOp);
}

TEST(FixedPointArith, CompoundAssignmentQuantizesOnce) {
  // acc += a * b rounds and saturates the exact a * b + acc, as vendor's operator+= does.
  Rng rng(3700);
  int failures = 0;
  for (int k = 0; k < kCases; ++k) {
    const i128 x = rng.raw(24, true), y = rng.raw(18, true), z = rng.raw(32, true);
    ap_fixed<32, 8, AP_RND_CONV, AP_SAT> acc = atmd_from_raw<ap_fixed<32, 8> >(z);
    acc += atmd_from_raw<ap_fixed<24, 4> >(x) * atmd_from_raw<ap_fixed<18, 1> >(y);
    sc_dt::sc_fixed<32, 8, sc_dt::SC_RND_CONV, sc_dt::SC_SAT> want =
        sc_from_raw<sc_dt::sc_fixed<32, 8> >(z, 32);
    want +=
        sc_from_raw<sc_dt::sc_fixed<24, 4> >(x, 24) * sc_from_raw<sc_dt::sc_fixed<18, 1> >(y, 18);
    if (raw_of(acc) != sc_raw(want, 32, true)) ++failures;
  }
  EXPECT_EQ(failures, 0);
  ap_fixed<8, 4, AP_TRN, AP_SAT> c = 7.5;
  c++;
  EXPECT_EQ(c.to_double(), 7.9375);
  ++c;
  EXPECT_EQ(c.to_double(), 7.9375);
  c -= 20;
  EXPECT_EQ(c.to_double(), -8.0);
  --c;
  EXPECT_EQ(c.to_double(), -8.0);
  c *= -1;  // 8 saturates
  EXPECT_EQ(c.to_double(), 7.9375);
}

TEST(FixedPointArith, WithIntegers) {
  // C integers act as ap_int of their width, ap_[u]int as ap_[u]fixed<W, W>.
  static_assert(std::is_same<decltype(ap_fixed<16, 4>() * 3), ap_fixed<48, 36> >::value);
  static_assert(std::is_same<decltype(2u + ap_fixed<16, 4>()), ap_fixed<46, 34> >::value);
  static_assert(std::is_same<decltype(ap_ufixed<16, 4>() - ap_uint<8>()), ap_fixed<21, 9> >::value);
  static_assert(std::is_same<decltype(ap_int<8>() * ap_fixed<16, 4>()), ap_fixed<24, 12> >::value);
  Rng rng(3800);
  for (int k = 0; k < kCases; ++k) {
    const i128 x = rng.raw(24, true);
    const int m = static_cast<int>(rng.next());
    const ap_fixed<24, 4> a = atmd_from_raw<ap_fixed<24, 4> >(x);
    const auto sa = sc_from_raw<sc_dt::sc_fixed<24, 4> >(x, 24);
    const sc_dt::sc_fixed<56, 36> p = sa * m;
    const sc_dt::sc_fixed<53, 33> s = sa + m;
    const int m12 = static_cast<int>(wrap(static_cast<u128>(m), 12, true));
    ASSERT_EQ(raw_of(a * m), sc_raw(p, 56, true));
    ASSERT_EQ(raw_of(m - a), sc_raw(sc_dt::sc_fixed<53, 33>(m - sa), 53, true));
    ASSERT_EQ(raw_of(a + ap_int<12>(m)), sc_raw(sc_dt::sc_fixed<33, 13>(sa + m12), 33, true));
    ASSERT_EQ(raw_of(a + m), sc_raw(s, 53, true));
  }
}

// ---- negation --------------------------------------------------------------------------------

template <class A>
void check_negation(std::uint64_t seed) {
  using R = decltype(-std::declval<A>());
  static_assert(std::is_same<R, ap_fixed<fx<A>::w + 1, fx<A>::i + 1> >::value);
  Rng rng(seed);
  for (int k = 0; k < kCases; ++k) {
    const i128 x = rng.raw(fx<A>::w, fx<A>::s);
    const A a = atmd_from_raw<A>(x);
    const typename fx<R>::plain_sc want = -sc_from_raw<typename fx<A>::plain_sc>(x, fx<A>::w);
    ASSERT_EQ(raw_of(-a), sc_raw(want, fx<R>::w, true)) << hex(x);
    ASSERT_EQ(raw_of(+a), x);
  }
  // -min back into the same type: wraps to min, saturates to max.
  const A m = atmd_from_raw<A>(min_raw(fx<A>::w, fx<A>::s));
  const fixed_t<fx<A>::w, fx<A>::i, fx<A>::s> wrapped = -m;
  const fixed_t<fx<A>::w, fx<A>::i, fx<A>::s, AP_TRN, AP_SAT> saturated = -m;
  if (fx<A>::s) {
    EXPECT_EQ(raw_of(wrapped), min_raw(fx<A>::w, true));
    EXPECT_EQ(raw_of(saturated), max_raw(fx<A>::w, true));
  }
}

TEST(FixedPointNegate, AllFormats) {
  check_negation<ap_fixed<24, 4> >(4000);
  check_negation<ap_fixed<64, 32> >(4100);
  check_negation<ap_fixed<8, -2> >(4200);
  check_negation<ap_ufixed<32, 8> >(4300);
  check_negation<ap_ufixed<64, 64> >(4400);
}

// ---- comparisons -----------------------------------------------------------------------------

template <class A, class B>
void check_compare(std::uint64_t seed) {
  Rng rng(seed);
  int failures = 0;
  for (int k = 0; k < kCases; ++k) {
    const i128 x = rng.raw(fx<A>::w, fx<A>::s);
    i128 y = rng.raw(fx<B>::w, fx<B>::s);
    const A a = atmd_from_raw<A>(x);
    if (k % 4 == 0) y = raw_of(B(a));  // often equal or nearly so
    if (k % 8 == 1) y = wrap(static_cast<u128>(raw_of(B(a)) + 1), fx<B>::w, fx<B>::s);
    const B b = atmd_from_raw<B>(y);
    const auto sa = sc_from_raw<typename fx<A>::plain_sc>(x, fx<A>::w);
    const auto sb = sc_from_raw<typename fx<B>::plain_sc>(y, fx<B>::w);
    const bool ok = (a == b) == (sa == sb) && (a != b) == (sa != sb) && (a < b) == (sa < sb) &&
                    (a > b) == (sa > sb) && (a <= b) == (sa <= sb) && (a >= b) == (sa >= sb) &&
                    (b < a) == (sb < sa) && (b == a) == (sb == sa);
    if (!ok && ++failures <= 5) ADD_FAILURE() << "a=" << hex(x) << " b=" << hex(y);
  }
  EXPECT_EQ(failures, 0);
}

TEST(FixedPointCompare, SameSignedness) {
  check_compare<ap_fixed<24, 4>, ap_fixed<24, 4> >(5000);
  check_compare<ap_fixed<32, 8>, ap_fixed<18, 1> >(5100);
  check_compare<ap_fixed<48, 16>, ap_fixed<64, 0> >(5200);
  check_compare<ap_fixed<16, 16>, ap_fixed<8, -2> >(5300);
  check_compare<ap_fixed<64, 64>, ap_fixed<64, 0> >(5400);  // aligning needs 128+ bits
  check_compare<ap_ufixed<32, 8>, ap_ufixed<64, 40> >(5500);
}

TEST(FixedPointCompare, MixedSignednessNonNegativeIsExact) {
  Rng rng(5600);
  for (int k = 0; k < kCases; ++k) {
    const i128 x = rng.raw(24, true) & max_raw(24, true), y = rng.raw(40, false);
    const ap_fixed<24, 4> a = atmd_from_raw<ap_fixed<24, 4> >(x);
    const ap_ufixed<40, 8> b = atmd_from_raw<ap_ufixed<40, 8> >(y);
    const auto sa = sc_from_raw<sc_dt::sc_fixed<24, 4> >(x, 24);
    const auto sb = sc_from_raw<sc_dt::sc_ufixed<40, 8> >(y, 40);
    ASSERT_EQ(a < b, sa < sb);
    ASSERT_EQ(a == b, sa == sb);
    ASSERT_EQ(b >= a, sb >= sa);
  }
}

TEST(FixedPointCompare, MixedSignednessFollowsVendorSimulation) {
  // Exact while both aligned widths are below 32 bits or the signed side is wider.
  EXPECT_TRUE(ap_int<16>(-1) < ap_uint<16>(1));
  EXPECT_TRUE(ap_int<40>(-1) < ap_uint<32>(1));
  EXPECT_TRUE((ap_fixed<16, 8>(-1) < ap_ufixed<16, 8>(1)));
  EXPECT_TRUE(ap_uint<8>(5) > -1);
  EXPECT_FALSE(ap_int<8>(-1) == ap_uint<8>(255));
  // Otherwise unsigned, as C's usual arithmetic conversions: negative compares above.
  EXPECT_FALSE(ap_int<32>(-1) < ap_uint<32>(1));
  EXPECT_FALSE(ap_int<32>(-1) < ap_uint<40>(1));
  EXPECT_TRUE(ap_uint<32>(5) < -1);
  EXPECT_TRUE(ap_int<32>(-1) == ap_uint<32>(0xFFFFFFFFu));
  EXPECT_TRUE(ap_int<8>(-1) == ap_uint<32>(0xFFFFFFFFu));
  EXPECT_FALSE(ap_int<40>(-1) == ap_uint<32>(0xFFFFFFFFu));
  EXPECT_FALSE((ap_fixed<32, 16>(-1) < ap_ufixed<32, 16>(1)));
  EXPECT_TRUE((ap_ufixed<64, 64>(1) < -1));
  // Fixed-point vs int: the int aligns to ap_fixed<32 + F, 32>, so exact for small I.
  EXPECT_TRUE((ap_ufixed<16, 8>(1) > -1));
  EXPECT_TRUE((ap_ufixed<16, 8>(0) >= 0));
}

TEST(FixedPointCompare, WithIntegers) {
  const ap_fixed<24, 4> a = 2.5;
  EXPECT_TRUE(a > 2 && a < 3 && a != 2 && 3 > a && 2 <= a && a >= -8);
  EXPECT_TRUE((ap_fixed<24, 4>(3) == 3 && 3 == ap_fixed<24, 4>(3)));
  EXPECT_TRUE(a > ap_int<4>(2) && ap_uint<2>(3) > a);
  EXPECT_TRUE((ap_fixed<8, -2>(0.1) < 1 && ap_fixed<8, -2>(-0.1) > -1));
}

// ---- shifts ----------------------------------------------------------------------------------

// The vendor shifts the stored bits within the type, ignoring Q and O: SystemC's shift-assign on
// a type with SC_TRN / SC_WRAP does the same.
template <class A>
void check_shifts(std::uint64_t seed) {
  Rng rng(seed);
  using Plain = typename fx<A>::plain_sc;
  for (int k = 0; k < kCases / 4; ++k) {
    const i128 x = rng.raw(fx<A>::w, fx<A>::s);
    const int sh = rng.below(fx<A>::w + 3);
    const A a = atmd_from_raw<A>(x);
    static_assert(std::is_same<decltype(a << sh), A>::value);
    Plain l = sc_from_raw<Plain>(x, fx<A>::w);
    Plain r = l;
    l <<= sh;
    r >>= sh;
    ASSERT_EQ(raw_of(a << sh), sc_raw(l, fx<A>::w, fx<A>::s)) << hex(x) << " << " << sh;
    ASSERT_EQ(raw_of(a >> sh), sc_raw(r, fx<A>::w, fx<A>::s)) << hex(x) << " >> " << sh;
    ASSERT_EQ(raw_of(a << -sh), raw_of(a >> sh));
    ASSERT_EQ(raw_of(a >> ap_int<8>(-sh)), raw_of(a << sh));
    ASSERT_EQ(raw_of(a >> static_cast<unsigned>(sh)), raw_of(a >> sh));
    A c = a;
    c <<= sh;
    ASSERT_EQ(raw_of(c), raw_of(a << sh));
    c = a;
    c >>= ap_uint<7>(sh);
    ASSERT_EQ(raw_of(c), raw_of(a >> sh));
    // lshift / rshift move the binary point: exact.
    const typename fx<decltype(a.template lshift<3>())>::plain_sc up =
        sc_from_raw<Plain>(x, fx<A>::w) << 3;
    const typename fx<decltype(a.template rshift<5>())>::plain_sc down =
        sc_from_raw<Plain>(x, fx<A>::w) >> 5;
    ASSERT_EQ(raw_of(a.template lshift<3>()), sc_raw(up, fx<A>::w, fx<A>::s));
    ASSERT_EQ(raw_of(a.template rshift<5>()), sc_raw(down, fx<A>::w, fx<A>::s));
  }
}

TEST(FixedPointShift, BitsStayInType) {
  check_shifts<ap_fixed<24, 4, AP_RND, AP_SAT> >(6000);
  check_shifts<ap_fixed<64, 32> >(6100);
  check_shifts<ap_ufixed<18, 1, AP_RND_CONV, AP_SAT_SYM> >(6200);
  check_shifts<ap_fixed<8, -2> >(6300);
  // Not quantized or saturated by the type's modes:
  EXPECT_EQ((ap_fixed<8, 4, AP_RND, AP_SAT>(7) << 1).to_double(), -2.0);
  EXPECT_EQ((ap_fixed<8, 4, AP_RND, AP_SAT>(-0.0625) >> 1).to_double(), -0.0625);
  EXPECT_EQ((ap_fixed<8, 4>(3.5) >> 100).to_double(), 0.0);
  EXPECT_EQ((ap_fixed<8, 4>(-3.5) >> 100).to_double(), -0.0625);
  EXPECT_EQ((ap_fixed<8, 4>(3.5) << 100).to_double(), 0.0);
}

// ---- construction from double, conversion to double and to integers -------------------------

// Doubles spread over the target's range, its rounding ties and beyond it.
std::vector<double> test_doubles(int w, int f, Rng& rng, int n) {
  std::vector<double> out = {0.0,
                             -0.0,
                             std::numeric_limits<double>::denorm_min(),
                             -std::numeric_limits<double>::min(),
                             std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::lowest(),
                             1e300,
                             -1e-300};
  const double lsb = std::ldexp(1.0, -f);
  for (int k = -3; k <= 3; ++k) {  // ties and near-ties around zero and the range ends
    out.push_back((k + 0.5) * lsb);
    out.push_back(std::ldexp(1.0, w - f - 1) + (k + 0.5) * lsb);
    out.push_back(-std::ldexp(1.0, w - f - 1) + (k + 0.5) * lsb);
    out.push_back(std::ldexp(1.0, w - f - 1) + k * lsb);
    out.push_back(-std::ldexp(1.0, w - f - 1) + k * lsb);
  }
  for (int k = 0; k < n; ++k) {
    const std::int64_t m = static_cast<std::int64_t>(rng.next()) >> (11 + rng.below(40));
    const int e = -f - 60 + rng.below(w + 70);
    double d = std::ldexp(static_cast<double>(m), e - 52);
    if (k % 4 == 0) d = (std::floor(d / lsb) + 0.5) * lsb;  // an exact tie where representable
    out.push_back(d);
  }
  return out;
}

template <class Dst>
void check_from_double(std::uint64_t seed, int n) {
  Rng rng(seed);
  int failures = 0;
  for (const double d : test_doubles(fx<Dst>::w, fx<Dst>::f, rng, n)) {
    const Dst ours = d;
    const typename fx<Dst>::sc want = d;
    if (raw_of(ours) != sc_raw(want, fx<Dst>::w, fx<Dst>::s) && ++failures <= 5) {
      ADD_FAILURE() << "Q=" << Dst::qmode << " O=" << Dst::omode << " d=" << d << " got "
                    << hex(raw_of(ours)) << " want " << hex(sc_raw(want, fx<Dst>::w, fx<Dst>::s));
    }
  }
  EXPECT_EQ(failures, 0);
}

template <int W, int I, bool S, ap_q_mode Q>
void check_from_double_all_o(std::uint64_t seed, int n) {
  check_from_double<fixed_t<W, I, S, Q, AP_WRAP> >(seed, n);
  check_from_double<fixed_t<W, I, S, Q, AP_SAT> >(seed + 1, n);
  check_from_double<fixed_t<W, I, S, Q, AP_SAT_ZERO> >(seed + 2, n);
  check_from_double<fixed_t<W, I, S, Q, AP_SAT_SYM> >(seed + 3, n);
  if constexpr (S) check_from_double<fixed_t<W, I, S, Q, AP_WRAP_SM> >(seed + 4, n);
}

template <int W, int I, bool S>
void check_from_double_all_modes(std::uint64_t seed, int n) {
  check_from_double_all_o<W, I, S, AP_TRN>(seed, n);
  check_from_double_all_o<W, I, S, AP_TRN_ZERO>(seed + 10, n);
  check_from_double_all_o<W, I, S, AP_RND>(seed + 20, n);
  check_from_double_all_o<W, I, S, AP_RND_ZERO>(seed + 30, n);
  check_from_double_all_o<W, I, S, AP_RND_MIN_INF>(seed + 40, n);
  check_from_double_all_o<W, I, S, AP_RND_INF>(seed + 50, n);
  check_from_double_all_o<W, I, S, AP_RND_CONV>(seed + 60, n);
}

TEST(FixedPointDouble, Construction) {
  check_from_double_all_modes<24, 4, true>(7000, kCasesPerMode);
  check_from_double_all_modes<18, 1, true>(7100, kCasesPerMode);
  check_from_double_all_modes<64, 32, true>(7200, kCasesPerMode);
  check_from_double_all_modes<16, 16, true>(7300, kCasesPerMode);
  check_from_double_all_modes<8, -2, true>(7400, kCasesPerMode);
  check_from_double_all_modes<32, 8, false>(7500, kCasesPerMode);
  check_from_double_all_modes<12, 40, true>(7600, kCasesPerMode);
}

TEST(FixedPointDouble, DocumentedExamples) {
  // Vitis HLS user guide (UG1399) examples of each mode.
  EXPECT_EQ((ap_fixed<3, 2, AP_RND, AP_SAT>(1.25)).to_double(), 1.5);
  EXPECT_EQ((ap_fixed<3, 2, AP_RND, AP_SAT>(-1.25)).to_double(), -1.0);
  EXPECT_EQ((ap_fixed<3, 2, AP_RND_ZERO, AP_SAT>(-1.25)).to_double(), -1.0);
  EXPECT_EQ((ap_fixed<3, 2, AP_RND_MIN_INF, AP_SAT>(-1.25)).to_double(), -1.5);
  EXPECT_EQ((ap_fixed<3, 2, AP_RND_INF, AP_SAT>(1.25)).to_double(), 1.5);
  EXPECT_EQ((ap_fixed<3, 2, AP_RND_INF, AP_SAT>(-1.25)).to_double(), -1.5);
  EXPECT_EQ((ap_fixed<3, 2, AP_RND_CONV, AP_SAT>(0.75)).to_double(), 1.0);
  EXPECT_EQ((ap_fixed<3, 2, AP_RND_CONV, AP_SAT>(-1.25)).to_double(), -1.0);
  EXPECT_EQ((ap_fixed<3, 2, AP_TRN, AP_SAT>(-1.25)).to_double(), -1.5);
  EXPECT_EQ((ap_fixed<3, 2, AP_TRN_ZERO, AP_SAT>(-1.25)).to_double(), -1.0);
  EXPECT_EQ((ap_fixed<4, 4, AP_RND, AP_SAT>(19.0)).to_double(), 7.0);
  EXPECT_EQ((ap_fixed<4, 4, AP_RND, AP_SAT>(-19.0)).to_double(), -8.0);
  EXPECT_EQ((ap_ufixed<4, 4, AP_RND, AP_SAT>(-19.0)).to_double(), 0.0);
  EXPECT_EQ((ap_fixed<4, 4, AP_RND, AP_SAT_ZERO>(19.0)).to_double(), 0.0);
  EXPECT_EQ((ap_fixed<4, 4, AP_RND, AP_SAT_SYM>(-19.0)).to_double(), -7.0);
  EXPECT_EQ((ap_fixed<4, 4, AP_RND, AP_WRAP>(31.0)).to_double(), -1.0);
  // Floats, infinities and NaN (the vendor leaves NaN undefined; here it is 0).
  EXPECT_EQ((ap_fixed<16, 4>(0.1f).to_double()),
            (ap_fixed<16, 4>(static_cast<double>(0.1f)).to_double()));
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(raw_of(ap_fixed<16, 4, AP_TRN, AP_SAT>(inf)), max_raw(16, true));
  EXPECT_EQ(raw_of(ap_fixed<16, 4, AP_TRN, AP_SAT>(-inf)), min_raw(16, true));
  EXPECT_EQ(raw_of(ap_fixed<16, 4>(std::nan(""))), 0);
}

template <class A>
void check_to_double_and_int(std::uint64_t seed) {
  Rng rng(seed);
  for (int k = 0; k < kCases; ++k) {
    const i128 x = rng.raw(fx<A>::w, fx<A>::s);
    const A a = atmd_from_raw<A>(x);
    const auto sa = sc_from_raw<typename fx<A>::plain_sc>(x, fx<A>::w);
    // long double holds every value up to 64 bits exactly; one rounding to double follows.
    const double exact = static_cast<double>(std::ldexp(static_cast<long double>(x), -fx<A>::f));
    ASSERT_EQ(a.to_double(), exact) << hex(x);
    if (a.to_double() != sa.to_double()) {
      // SystemC rounds ties away from zero; the vendor (and we) round them to even.
      const long double e = std::ldexp(static_cast<long double>(x), -fx<A>::f);
      const long double ours = a.to_double(), theirs = sa.to_double();
      ASSERT_EQ(e - ours, theirs - e) << hex(x);
      ASSERT_GT(std::fabs(theirs), std::fabs(ours)) << hex(x);
    }
    // SystemC returns 0 for the most negative value when I > 32 (a SystemC bug); the reference
    // below covers that case.
    if (x != min_raw(fx<A>::w, fx<A>::s) || fx<A>::i <= 32) {
      ASSERT_EQ(a.to_int64(), sa.to_int64()) << hex(x);
      ASSERT_EQ(a.to_uint64(), sa.to_uint64()) << hex(x);
      ASSERT_EQ(a.to_int(), sa.to_int()) << hex(x);
      ASSERT_EQ(a.to_uint(), sa.to_uint()) << hex(x);
    }
    const long double t = std::trunc(std::ldexp(static_cast<long double>(x), -fx<A>::f));
    if (std::fabs(t) < 9e18L) {
      ASSERT_EQ(a.to_int64(), static_cast<long long>(t)) << hex(x);
    }
  }
}

TEST(FixedPointDouble, ToDoubleAndIntegers) {
  check_to_double_and_int<ap_fixed<24, 4> >(8000);
  check_to_double_and_int<ap_fixed<64, 32> >(8100);
  check_to_double_and_int<ap_fixed<64, 10> >(8200);
  check_to_double_and_int<ap_ufixed<64, 50> >(8300);
  check_to_double_and_int<ap_fixed<20, 30> >(8400);
  check_to_double_and_int<ap_fixed<40, 40> >(8500);
  EXPECT_EQ((ap_fixed<8, 4>(-7.5).to_int()), -7);
  EXPECT_EQ((ap_fixed<8, 4>(-0.5).to_int()), 0);
  EXPECT_EQ((ap_fixed<8, -2>(-0.1).to_int()), 0);
  EXPECT_EQ((atmd_from_raw<ap_fixed<40, 40> >(min_raw(40, true)).to_int64()), -(1LL << 39));
  EXPECT_EQ((atmd_from_raw<ap_fixed<40, 40> >(min_raw(40, true)).to_uint64()),
            0xFFFFFF8000000000ull);
}

// ---- bit access and raw access ---------------------------------------------------------------

template <class A>
void check_bits(std::uint64_t seed) {
  Rng rng(seed);
  constexpr int w = fx<A>::w;
  for (int k = 0; k < kCases / 4; ++k) {
    const i128 x = rng.raw(w, fx<A>::s);
    const A a = atmd_from_raw<A>(x);
    const auto sa = sc_from_raw<typename fx<A>::plain_sc>(x, w);
    int hi = rng.below(w), lo = rng.below(w);
    if (hi - lo >= 64) lo = hi - 63;
    if (lo - hi >= 64) hi = lo - 63;
    ASSERT_EQ(a.range(hi, lo).to_uint64(), sa.range(hi, lo).to_uint64()) << hi << ":" << lo;
    ASSERT_EQ(a[hi], static_cast<bool>(sa[hi]));
    ASSERT_EQ(raw_of(atmd_from_raw<A>(atmd_raw(a))), x);
    static_assert(std::is_same<decltype(a.range(1, 0)), const ap_uint<w> >::value);
  }
  const A a = atmd_from_raw<A>(min_raw(w, fx<A>::s));
  EXPECT_EQ(raw_of(a.range()),
            static_cast<i128>(static_cast<u128>(min_raw(w, fx<A>::s)) & mask(w)));
}

TEST(FixedPointBits, RangeAndIndex) {
  check_bits<ap_fixed<24, 4> >(9000);
  check_bits<ap_fixed<64, 32> >(9100);
  check_bits<ap_ufixed<18, 1> >(9200);
  check_bits<ap_fixed<12, 12> >(9300);
}

TEST(FixedPointBits, RawAccess) {
  static_assert(std::is_same<decltype(atmd_raw(ap_fixed<24, 4>())), std::int64_t>::value);
  static_assert(std::is_same<decltype(atmd_raw(ap_ufixed<64, 4>())), std::uint64_t>::value);
  static_assert(std::is_same<decltype(atmd_raw(ap_fixed<65, 4>())), i128>::value);
  static_assert(std::is_same<decltype(atmd_raw(ap_uint<100>())), u128>::value);
  EXPECT_EQ((atmd_raw(ap_fixed<24, 4>(-1.5))), -(std::int64_t(3) << 19));
  EXPECT_EQ((atmd_raw(ap_ufixed<8, 4>(15.9375))), 255u);
  EXPECT_EQ((atmd_raw(atmd_from_raw<ap_fixed<8, 4> >(0x1F0))), -16);  // low 8 bits
  EXPECT_EQ((atmd_from_raw<ap_fixed<8, 4> >(-16).to_double()), -1.0);
  EXPECT_EQ(atmd_raw(atmd_from_raw<ap_int<70> >(-(i128(1) << 69))), -(i128(1) << 69));
}

// ---- ap_int / ap_uint ------------------------------------------------------------------------

template <int W, bool S>
using int_t = std::conditional_t<S, ap_int<W>, ap_uint<W> >;

template <int W1, bool S1, int W2, bool S2>
void check_int_ops(std::uint64_t seed) {
  using A = int_t<W1, S1>;
  using B = int_t<W2, S2>;
  constexpr int wl = std::max(W1 + (S2 && !S1), W2 + (S1 && !S2));
  static_assert(std::is_same<decltype(A() + B()), int_t<wl + 1, S1 || S2> >::value);
  static_assert(std::is_same<decltype(A() - B()), int_t<wl + 1, true> >::value);
  static_assert(std::is_same<decltype(A() * B()), int_t<W1 + W2, S1 || S2> >::value);
  static_assert(std::is_same<decltype(A() & B()), int_t<wl, S1 || S2> >::value);
  static_assert(std::is_same<decltype(A() << 3), A>::value);
  Rng rng(seed);
  for (int k = 0; k < kCases / 4; ++k) {
    const i128 x = rng.raw(W1, S1), y = rng.raw(W2, S2);
    const A a = atmd_from_raw<A>(x);
    const B b = atmd_from_raw<B>(y);
    ASSERT_EQ(raw_of(a + b), x + y);
    ASSERT_EQ(raw_of(a - b), x - y);
    ASSERT_EQ(raw_of(a * b), static_cast<i128>(static_cast<u128>(x) * static_cast<u128>(y)));
    ASSERT_EQ(raw_of(a & b), wrap(static_cast<u128>(x & y), wl, S1 || S2));
    ASSERT_EQ(raw_of(a | b), wrap(static_cast<u128>(x | y), wl, S1 || S2));
    ASSERT_EQ(raw_of(a ^ b), wrap(static_cast<u128>(x ^ y), wl, S1 || S2));
    const int sh = rng.below(W1 + 2);
    ASSERT_EQ(raw_of(a << sh), sh >= 128 ? 0 : wrap(static_cast<u128>(x) << sh, W1, S1));
    ASSERT_EQ(raw_of(a >> sh), x >> std::min(sh, 127));
    ASSERT_EQ(raw_of(A(b)), wrap(static_cast<u128>(y), W1, S1));  // wraps on assignment
    A c = a;
    c += b;
    ASSERT_EQ(raw_of(c), wrap(static_cast<u128>(x + y), W1, S1));
    c = a;
    c *= b;
    ASSERT_EQ(raw_of(c), wrap(static_cast<u128>(x) * static_cast<u128>(y), W1, S1));
    ASSERT_EQ(raw_of(-a), -x);
    ASSERT_EQ(raw_of(~a), wrap(~static_cast<u128>(x), W1, S1));
    if (S1 == S2) {  // exact comparisons
      ASSERT_EQ(a < b, x < y);
      ASSERT_EQ(a == b, x == y);
      ASSERT_EQ(a >= b, x >= y);
    }
  }
}

TEST(FixedPointInt, Arithmetic) {
  check_int_ops<12, true, 12, true>(10000);
  check_int_ops<32, false, 16, false>(10100);
  check_int_ops<64, true, 64, true>(10200);
  check_int_ops<64, false, 63, false>(10300);
  check_int_ops<20, true, 33, false>(10400);
  check_int_ops<7, false, 48, true>(10500);
}

TEST(FixedPointInt, WrapAndCounters) {
  ap_uint<4> c = 14;
  c++;
  EXPECT_EQ(c, 15u);
  ++c;
  EXPECT_EQ(c, 0u);
  c--;
  EXPECT_EQ(c.to_int(), 15);
  ap_int<8> s = 127;
  s += 1;
  EXPECT_EQ(s, -128);
  s = 300;
  EXPECT_EQ(s.to_int(), 44);
  s = -129;
  EXPECT_EQ(s.to_int(), 127);
  EXPECT_EQ(ap_uint<8>(-1).to_uint(), 255u);
  EXPECT_EQ((ap_uint<8>(200) + 100).to_int(), 300);  // widened
  EXPECT_EQ(ap_uint<8>(ap_uint<8>(200) + 100).to_int(), 44);
  EXPECT_EQ((ap_int<8>(ap_fixed<16, 8>(-7.5))), -7);  // toward zero, like the vendor's
  EXPECT_EQ((ap_uint<4>(ap_fixed<16, 8>(19.75))), 3u);
  int table[16] = {};
  table[ap_uint<4>(9)] = 1;  // implicit conversion to the C type
  EXPECT_EQ(table[9], 1);
  EXPECT_EQ(ap_int<12>(-5).to_int64(), -5);
  EXPECT_EQ(ap_int<12>(-5).to_uint(), 0xFFFFFFFBu);
  EXPECT_TRUE(ap_uint<12>(0xABC)[3] && !ap_uint<12>(0xABC)[1]);
  EXPECT_EQ(ap_uint<12>(0xABC).range(11, 4), 0xABu);
  EXPECT_EQ(ap_uint<12>(0xABC).range(4, 11), 0xD5u);  // reversed
  EXPECT_EQ(ap_uint<8>(0x81) << -1, 0x40u);
  EXPECT_EQ(ap_int<8>(-128) >> 7, -1);
  EXPECT_EQ(ap_uint<8>(0x80) >> 7, 1u);
  ap_uint<8> m = 0xF0;
  m >>= 4;
  m |= ap_uint<8>(0x30);
  m &= 0x3E;
  m ^= 1;
  m <<= 1;
  EXPECT_EQ(m, 0x7Eu);
}

// ---- constant evaluation ---------------------------------------------------------------------

TEST(FixedPointConstexpr, EvaluatesAtCompileTime) {
  constexpr ap_fixed<18, 2, AP_RND> k = 0.70710678118654752;
  static_assert(atmd_raw(k) == 46341);
  constexpr ap_fixed<24, 4, AP_RND_CONV, AP_SAT> y = k * k * 16;
  static_assert(y == ap_fixed<24, 4, AP_RND_CONV, AP_SAT>(7.999999046325684));
  constexpr ap_uint<4> n = ap_uint<4>(15) + 1;
  static_assert(n == 0);
  SUCCEED();
}

}  // namespace

#endif  // ATMD_FIXED_POINT_COMPILE_FAIL
