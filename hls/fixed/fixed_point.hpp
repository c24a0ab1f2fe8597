// SPDX-License-Identifier: Apache-2.0
#pragma once
// Header-only stand-ins for Xilinx's ap_fixed<W, I, Q, O, N>, ap_ufixed, ap_int<W> and ap_uint<W>,
// so the HLS core builds and runs bit-exactly on the host without the vendor library. Include it
// through hls/fixed/ap_types.hpp, which picks the vendor's headers instead when
// ATMD_USE_VENDOR_AP_TYPES is defined.
//
// The semantics follow the vendor's C simulation model, checked against SystemC's sc_fixed:
//  - Arithmetic between types is exact: a * b has W1 + W2 bits and I1 + I2 integer bits, a + b and
//    a - b have max(I) + 1 integer bits (one more on the unsigned side of a mixed pair) and
//    max(F) fraction bits; a - b and -a are always signed. Results carry the defaults AP_TRN and
//    AP_WRAP. Quantization (Q) and overflow (O) happen only when a value is converted to a type,
//    i.e. on construction and assignment, and then use the target's Q and O.
//  - Q: all seven modes. AP_TRN floors, AP_TRN_ZERO truncates toward zero, AP_RND rounds ties up
//    (toward +inf), AP_RND_ZERO ties toward zero, AP_RND_MIN_INF ties toward -inf, AP_RND_INF ties
//    away from zero, AP_RND_CONV ties to even.
//  - O: AP_WRAP, AP_SAT, AP_SAT_ZERO, AP_SAT_SYM (the signed range becomes [-max, max], so the most
//    negative value saturates too) and AP_WRAP_SM (signed types only). The saturation-bit count N
//    must be 0: N > 0 fails to compile rather than behave differently.
//  - << and >> keep the type and shift the stored bits, ignoring the type's Q and O (a right shift
//    floors, a left shift drops the top bits), as the vendor does unless __SC_COMPATIBLE__ is
//    defined (ap_types.hpp rejects that). A negative count shifts the other way. lshift<N>() and
//    rshift<N>() move the binary point instead and are exact.
//  - Comparisons are exact, except that, like the vendor's simulation model (which mimics C's
//    usual arithmetic conversions), a signed operand compared with an unsigned one that is at least
//    as wide, when either is 32 bits or wider, is compared as unsigned: a negative value then
//    compares above every non-negative one; and == / != compare the bit patterns extended to
//    max(W1, W2, 32) bits (so ap_int<32>(-1) == ap_uint<32>(0xFFFFFFFF)). Widths are those after
//    aligning the binary points. Both only matter when a negative value meets an unsigned one.
//  - to_int(), to_uint(), to_int64(), to_uint64() and conversion to ap_[u]int truncate toward zero
//    and keep the low bits; to_double() rounds to nearest even. ap_[u]int wrap on every assignment.
//
// Not implemented (using them fails to compile): widths above 128 bits (127 for unsigned types),
// so the widest exact products are 64 x 64 bits signed and 64 x 63 bits unsigned, and a third
// factor needs a narrowing assignment first; N != 0; division and %; bitwise & | ^ on ap_[u]fixed;
// writable bit and range references (operator[] and range() are read-only); concatenation;
// arithmetic and comparisons between ap_[u]fixed and floating point; implicit conversion of
// ap_[u]fixed to C types (use to_int() / to_double()); strings and streams; constructing ap_[u]int
// from floating point. Known divergence: for a negative ap_fixed with I <= 0, to_int() and friends
// give 0 (the value truncated toward zero); the vendor's code, as read, returns -1 there.
//
// Extensions, not in the vendor API and usable with either implementation through ap_types.hpp:
// atmd_raw(x) returns the stored two's-complement integer (int64_t / uint64_t up to 64 bits,
// __int128 / unsigned __int128 above) and atmd_from_raw<T>(r) builds a T from the low bits of r.
//
// Constraints: C++14, header-only, no heap, no exceptions, no recursion; floating point only in
// construction from double / float and in to_double(). Everything is constexpr. Storage is a 64-bit
// integer up to 64 bits and __int128 above; intermediate results use __int128 (GCC / Clang).

#ifdef ATMD_USE_VENDOR_AP_TYPES
#error "fixed_point.hpp defines the vendor's names; include hls/fixed/ap_types.hpp instead"
#endif

#include <cstdint>
#include <limits>
#include <type_traits>

enum ap_q_mode {
  AP_RND,
  AP_RND_ZERO,
  AP_RND_MIN_INF,
  AP_RND_INF,
  AP_RND_CONV,
  AP_TRN,
  AP_TRN_ZERO
};
enum ap_o_mode { AP_SAT, AP_SAT_ZERO, AP_SAT_SYM, AP_WRAP, AP_WRAP_SM };

template <int W, int I, bool S = true, ap_q_mode Q = AP_TRN, ap_o_mode O = AP_WRAP, int N = 0>
struct ap_fixed_base;
template <int W, int I, ap_q_mode Q = AP_TRN, ap_o_mode O = AP_WRAP, int N = 0>
struct ap_fixed;
template <int W, int I, ap_q_mode Q = AP_TRN, ap_o_mode O = AP_WRAP, int N = 0>
struct ap_ufixed;
template <int W, bool S>
struct ap_int_base;
template <int W>
struct ap_int;
template <int W>
struct ap_uint;

namespace atmd {
namespace fixed_detail {

__extension__ typedef __int128 wide_t;
__extension__ typedef unsigned __int128 uwide_t;

// Every value of a supported type, and every exact intermediate, fits in a signed 128-bit integer.
constexpr int kMaxSignedWidth = 128;
constexpr int kMaxUnsignedWidth = 127;

template <int W, bool S>
struct raw_type {
  typedef typename std::conditional<(W <= 64),
                                    typename std::conditional<S, std::int64_t, std::uint64_t>::type,
                                    typename std::conditional<S, wide_t, uwide_t>::type>::type type;
};

// Tags the constructor that takes stored bits as they are.
struct raw_tag {};

constexpr int max_int(int a, int b) { return a > b ? a : b; }

constexpr uwide_t low_mask(int w) {
  return w <= 0 ? uwide_t(0) : w >= 128 ? ~uwide_t(0) : (uwide_t(1) << w) - 1;
}

// The low w bits of `bits` read as a w-bit integer of signedness s.
constexpr wide_t wrap_bits(uwide_t bits, int w, bool s) {
  const uwide_t m = low_mask(w);
  const uwide_t r = bits & m;
  const bool negative = s && w < 128 && ((r >> (w - 1)) & 1) != 0;
  return static_cast<wide_t>(negative ? (r | ~m) : r);
}

constexpr wide_t min_value(int w, bool s) {
  return s ? static_cast<wide_t>(~low_mask(w - 1)) : wide_t(0);
}
constexpr wide_t max_value(int w, bool s) { return static_cast<wide_t>(low_mask(s ? w - 1 : w)); }

// Shifts through the unsigned type: a left shift of a negative signed value is undefined in C++14.
constexpr wide_t shift_left_wrapping(wide_t v, int d) {
  return d >= 128 ? wide_t(0) : static_cast<wide_t>(static_cast<uwide_t>(v) << d);
}
constexpr wide_t shift_right_floor(wide_t v, int d) { return v >> (d > 127 ? 127 : d); }

constexpr wide_t add(wide_t a, wide_t b) {
  return static_cast<wide_t>(static_cast<uwide_t>(a) + static_cast<uwide_t>(b));
}
constexpr wide_t sub(wide_t a, wide_t b) {
  return static_cast<wide_t>(static_cast<uwide_t>(a) - static_cast<uwide_t>(b));
}
constexpr wide_t mul(wide_t a, wide_t b) {
  return static_cast<wide_t>(static_cast<uwide_t>(a) * static_cast<uwide_t>(b));
}

// v * 2^d for d >= 0. `value` holds the low 128 bits; `huge` says the exact value needs more.
struct scaled {
  wide_t value;
  bool huge;
};
constexpr scaled scale_up(wide_t v, int d) {
  if (v == 0 || d == 0) return scaled{v, false};
  if (d >= 128) return scaled{0, true};
  const wide_t r = shift_left_wrapping(v, d);
  return scaled{r, (r >> d) != v};
}

// Where the part that floor(v / 2^d) drops lies, relative to half of the new LSB.
enum dropped_part { kExact, kBelowHalf, kHalf, kAboveHalf };
constexpr dropped_part dropped(wide_t v, int d) {
  if (d >= 128) {  // Every bit of v lies below the half-LSB position (or on it, for -2^127).
    if (v == 0) return kExact;
    if (v > 0) return kBelowHalf;
    return (d == 128 && v == min_value(128, true)) ? kHalf : kAboveHalf;
  }
  const uwide_t rem = static_cast<uwide_t>(v) & low_mask(d);
  const uwide_t half = uwide_t(1) << (d - 1);
  return rem == 0 ? kExact : rem < half ? kBelowHalf : rem == half ? kHalf : kAboveHalf;
}

// Whether quantization mode Q adds one LSB to the floored value.
template <ap_q_mode Q>
constexpr bool rounds_up(dropped_part part, bool negative, bool odd) {
  return Q == AP_TRN           ? false
         : Q == AP_TRN_ZERO    ? (negative && part != kExact)
         : Q == AP_RND         ? (part == kHalf || part == kAboveHalf)
         : Q == AP_RND_ZERO    ? (part == kAboveHalf || (part == kHalf && negative))
         : Q == AP_RND_MIN_INF ? part == kAboveHalf
         : Q == AP_RND_INF     ? (part == kAboveHalf || (part == kHalf && !negative))
                               : (part == kAboveHalf || (part == kHalf && odd));  // AP_RND_CONV
}

// AP_WRAP_SM on an out-of-range value q (w < 128): keep the low w bits; if the lowest deleted bit
// differs from the new sign bit, invert the bits and make the deleted bit the sign.
constexpr wide_t wrap_sign_magnitude(wide_t q, int w) {
  const uwide_t b = static_cast<uwide_t>(q);
  const bool deleted = ((b >> w) & 1) != 0;
  const bool sign = ((b >> (w - 1)) & 1) != 0;
  uwide_t r = b & low_mask(w);
  if (deleted != sign) r = (~r & low_mask(w - 1)) | (deleted ? uwide_t(1) << (w - 1) : uwide_t(0));
  return wrap_bits(r, w, true);
}

// The stored value of a (W, F fraction bits, S) type that the exact value v * 2^-fs converts to
// under Q and O. Quantization comes first, so a rounding carry can overflow.
template <int W, int F, bool S, ap_q_mode Q, ap_o_mode O>
constexpr wide_t convert(wide_t v, int fs) {
  wide_t q = v;
  bool huge = false;
  if (fs > F) {
    const int d = fs - F;
    if (Q == AP_RND && d < 127 && v < max_value(128, true) - (wide_t(1) << (d - 1))) {
      // Round half up as the hardware does it: add half an LSB, floor. Same
      // result as the general path (tested against sc_fixed), several times faster.
      q = shift_right_floor(add(v, wide_t(1) << (d - 1)), d);
    } else {
      q = shift_right_floor(v, d);
      if (rounds_up<Q>(dropped(v, d), v < 0, (q & 1) != 0)) ++q;
    }
  } else if (fs < F) {
    const scaled s = scale_up(v, F - fs);
    q = s.value;
    huge = s.huge;
  }
  const wide_t lo = min_value(W, S);
  const wide_t hi = max_value(W, S);
  const bool over = huge ? v > 0 : q > hi;
  const bool under = huge ? v < 0 : (q < lo || (O == AP_SAT_SYM && S && q == lo));
  if (!over && !under) return q;
  switch (O) {
    case AP_SAT:
      return over ? hi : lo;
    case AP_SAT_ZERO:
      return 0;
    case AP_SAT_SYM:
      return over ? hi : (S ? -hi : wide_t(0));
    case AP_WRAP_SM:
      return wrap_sign_magnitude(q, W);
    case AP_WRAP:
    default:
      return wrap_bits(static_cast<uwide_t>(q), W, S);
  }
}

// The integer part of v * 2^-f, truncated toward zero, modulo 2^128.
constexpr wide_t trunc_toward_zero(wide_t v, int f) {
  if (f <= 0) return shift_left_wrapping(v, -f);
  wide_t q = shift_right_floor(v, f);
  if (v < 0 && (static_cast<uwide_t>(v) & low_mask(f)) != 0) ++q;
  return q;
}

// An exact decomposition of a finite double: value = mantissa * 2^exponent, |mantissa| < 2^53.
struct decomposed {
  wide_t mantissa;
  int exponent;
};
constexpr double kTwo52 = 4503599627370496.0;
constexpr double kTwo53 = 9007199254740992.0;
constexpr double kTwo64 = 18446744073709551616.0;
// Scaling by a power of two is exact here because the scaled magnitude stays a normal double.
constexpr decomposed decompose(double d) {
  if (!(d == d)) return decomposed{0, 0};  // NaN: the vendor leaves it undefined; use 0.
  const bool negative = d < 0;
  double a = negative ? -d : d;
  if (a == 0) return decomposed{0, 0};
  if (a > std::numeric_limits<double>::max()) {  // Infinity: beyond every type, so it overflows.
    return decomposed{negative ? -1 : 1, 4096};
  }
  int e = 0;
  while (a >= kTwo53 * kTwo64) {
    a /= kTwo64;
    e += 64;
  }
  while (a >= kTwo53) {
    a /= 2;
    ++e;
  }
  while (a < kTwo52 / kTwo64) {
    a *= kTwo64;
    e -= 64;
  }
  while (a < kTwo52) {
    a *= 2;
    --e;
  }
  const wide_t m = static_cast<wide_t>(static_cast<std::int64_t>(a));
  return decomposed{negative ? -m : m, e};
}

// raw * 2^-f, rounded once (to nearest even) by the integer-to-double conversion.
constexpr double raw_to_double(wide_t raw, int f) {
  double r = static_cast<double>(raw);
  for (; f >= 64; f -= 64) r /= kTwo64;
  for (; f > 0; --f) r /= 2;
  for (; f <= -64; f += 64) r *= kTwo64;
  for (; f < 0; ++f) r *= 2;
  return r;
}

// A C integer type seen as an ap_[u]int of its width (bool is 1-bit unsigned, as in the vendor's).
template <class T, bool = std::is_integral<T>::value>
struct int_view {};
template <class T>
struct int_view<T, true> {
  static constexpr int w = std::is_same<T, bool>::value ? 1 : static_cast<int>(sizeof(T) * 8);
  static constexpr bool s = std::is_signed<T>::value;
};

template <int W, int I, bool S, ap_q_mode Q = AP_TRN, ap_o_mode O = AP_WRAP, int N = 0>
struct fixed_factory {
  typedef ap_fixed<W, I, Q, O, N> type;
};
template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>
struct fixed_factory<W, I, false, Q, O, N> {
  typedef ap_ufixed<W, I, Q, O, N> type;
};
template <int W, bool S>
struct int_factory {
  typedef ap_int<W> type;
};
template <int W>
struct int_factory<W, false> {
  typedef ap_uint<W> type;
};

// Result types of exact arithmetic, with the vendor's widths.
template <int W1, int I1, bool S1, int W2, int I2, bool S2>
struct fixed_rtype {
  static constexpr int F = max_int(W1 - I1, W2 - I2);
  static constexpr int plus_i = max_int(I1 + (S2 && !S1 ? 1 : 0), I2 + (S1 && !S2 ? 1 : 0)) + 1;
  typedef typename fixed_factory<plus_i + F, plus_i, S1 || S2>::type plus;
  typedef typename fixed_factory<plus_i + F, plus_i, true>::type minus;
  typedef typename fixed_factory<W1 + W2, I1 + I2, S1 || S2>::type mult;
};
template <int W1, bool S1, int W2, bool S2>
struct int_rtype {
  static constexpr int logic_w = max_int(W1 + (S2 && !S1 ? 1 : 0), W2 + (S1 && !S2 ? 1 : 0));
  typedef typename int_factory<logic_w + 1, S1 || S2>::type plus;
  typedef typename int_factory<logic_w + 1, true>::type minus;
  typedef typename int_factory<W1 + W2, S1 || S2>::type mult;
  typedef typename int_factory<logic_w, S1 || S2>::type logic;
};

// Reads stored values; the only friend of the value types.
struct access {
  template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
  static constexpr wide_t raw(const ap_fixed_base<W, I, S, Q, O, N>& x) {
    return static_cast<wide_t>(x.v_);
  }
  template <int W, bool S>
  static constexpr wide_t raw(const ap_int_base<W, S>& x) {
    return static_cast<wide_t>(x.v_);
  }
};

template <class R>
constexpr R make(wide_t raw) {
  return R(raw_tag(), raw);
}

template <class R>
constexpr R add_fixed(wide_t a, int fa, wide_t b, int fb) {
  const int f = max_int(fa, fb);
  return make<R>(add(shift_left_wrapping(a, f - fa), shift_left_wrapping(b, f - fb)));
}
template <class R>
constexpr R sub_fixed(wide_t a, int fa, wide_t b, int fb) {
  const int f = max_int(fa, fb);
  return make<R>(sub(shift_left_wrapping(a, f - fa), shift_left_wrapping(b, f - fb)));
}
template <class R>
constexpr R mul_fixed(wide_t a, int, wide_t b, int) {
  return make<R>(mul(a, b));
}

enum compare_op { kEq, kNe, kLt, kGt, kLe, kGe };

// The vendor's simulation model compares mixed signedness as C does: unsigned when the unsigned
// operand is at least as wide as the signed one and either is 32 bits or wider.
constexpr bool compares_unsigned(int wa, bool sa, int wb, bool sb) {
  return sa != sb && (wa >= 32 || wb >= 32) && (sa ? wb >= wa : wa >= wb);
}

// Compares a * 2^-fa (wa bits, signedness sa) with b * 2^-fb. The binary points are aligned as
// the vendor does (the operand with fewer fraction bits widens; the left one by one extra bit),
// because the aligned widths decide the mixed-signedness rule.
constexpr bool compare_fixed(compare_op op, wide_t a, int wa, int fa, bool sa, wide_t b, int wb,
                             int fb, bool sb) {
  const int f = max_int(fa, fb);
  const scaled x = scale_up(a, f - fa);
  const scaled y = scale_up(b, f - fb);
  const int wx = fa < fb ? max_int(wa + fb - fa + 1, 1) : wa;
  const int wy = fa > fb ? max_int(wb + fa - fb, 1) : wb;
  const bool xn = a < 0;
  const bool yn = b < 0;
  if (op == kEq || op == kNe) {
    // Bit patterns compared at max(wx, wy, 32) bits; exact whenever that reaches 128.
    const int m = max_int(max_int(wx, wy), 32);
    bool eq = false;
    if (x.huge || y.huge) {
      eq = false;
    } else if (m >= 128) {
      eq = x.value == y.value;
    } else {
      eq = (static_cast<uwide_t>(x.value) & low_mask(m)) ==
           (static_cast<uwide_t>(y.value) & low_mask(m));
    }
    return op == kEq ? eq : !eq;
  }
  int ord = 0;
  if (xn != yn && compares_unsigned(wx, sa, wy, sb)) {
    ord = xn ? 1 : -1;
  } else if (x.huge) {
    ord = xn ? -1 : 1;
  } else if (y.huge) {
    ord = yn ? 1 : -1;
  } else {
    ord = x.value < y.value ? -1 : (x.value > y.value ? 1 : 0);
  }
  return op == kLt ? ord < 0 : op == kGt ? ord > 0 : op == kLe ? ord <= 0 : ord >= 0;
}

}  // namespace fixed_detail
}  // namespace atmd

// ---------------------------------------------------------------------------------------------
// ap_int_base<W, S>, ap_int<W>, ap_uint<W>: integers that wrap to W bits on every assignment.
// ---------------------------------------------------------------------------------------------
template <int W, bool S>
struct ap_int_base {
  static_assert(W >= 1, "ap_[u]int needs at least one bit");
  static_assert(W <= (S ? atmd::fixed_detail::kMaxSignedWidth
                        : atmd::fixed_detail::kMaxUnsignedWidth),
                "ap_[u]int wider than 128 bits (127 unsigned) is not supported; if this is the "
                "exact result of an operation, narrow an operand first");

 private:
  typedef atmd::fixed_detail::wide_t wide;
  typedef atmd::fixed_detail::uwide_t uwide;
  typedef typename atmd::fixed_detail::raw_type<W, S>::type raw_t;
  typedef typename atmd::fixed_detail::int_factory<W, S>::type self_type;
  friend struct atmd::fixed_detail::access;

  static constexpr raw_t store(uwide bits) {
    return static_cast<raw_t>(atmd::fixed_detail::wrap_bits(bits, W, S));
  }
  constexpr wide value() const { return static_cast<wide>(v_); }
  constexpr self_type shifted(wide count, bool left) const {
    if (count < 0) {
      left = !left;
      count = count < -1024 ? 1024 : -count;
    }
    const int d = count > 1024 ? 1024 : static_cast<int>(count);
    return self_type(atmd::fixed_detail::raw_tag(),
                     left ? atmd::fixed_detail::shift_left_wrapping(value(), d)
                          : atmd::fixed_detail::shift_right_floor(value(), d));
  }

  raw_t v_;

 public:
  static constexpr int width = W;

  constexpr ap_int_base() : v_(0) {}
  template <class T, typename std::enable_if<std::is_integral<T>::value, int>::type = 0>
  constexpr ap_int_base(T x) : v_(store(static_cast<uwide>(x))) {}
  template <int W2, bool S2>
  constexpr ap_int_base(const ap_int_base<W2, S2>& x)
      : v_(store(static_cast<uwide>(atmd::fixed_detail::access::raw(x)))) {}
  // Like the vendor's: the integer part truncated toward zero, then wrapped.
  template <int W2, int I2, bool S2, ap_q_mode Q2, ap_o_mode O2, int N2>
  constexpr ap_int_base(const ap_fixed_base<W2, I2, S2, Q2, O2, N2>& x)
      : v_(store(static_cast<uwide>(
            atmd::fixed_detail::trunc_toward_zero(atmd::fixed_detail::access::raw(x), W2 - I2)))) {}
  constexpr ap_int_base(atmd::fixed_detail::raw_tag, wide raw)
      : v_(store(static_cast<uwide>(raw))) {}

  // The vendor converts implicitly to the C type (used for array indices and C arithmetic).
  typedef typename std::conditional<
      S, typename std::conditional<(W <= 32), int, long long>::type,
      typename std::conditional<(W <= 32), unsigned, unsigned long long>::type>::type RetType;
  constexpr operator RetType() const { return static_cast<RetType>(v_); }

  constexpr bool to_bool() const { return v_ != 0; }
  constexpr int to_int() const { return static_cast<int>(v_); }
  constexpr unsigned to_uint() const { return static_cast<unsigned>(v_); }
  constexpr long to_long() const { return static_cast<long>(v_); }
  constexpr unsigned long to_ulong() const { return static_cast<unsigned long>(v_); }
  constexpr long long to_int64() const { return static_cast<long long>(v_); }
  constexpr unsigned long long to_uint64() const { return static_cast<unsigned long long>(v_); }
  constexpr double to_double() const { return static_cast<double>(value()); }
  constexpr int length() const { return W; }
  constexpr bool is_zero() const { return v_ == 0; }
  constexpr bool sign() const { return value() < 0; }

  constexpr bool operator[](int i) const { return ((static_cast<uwide>(v_) >> i) & 1) != 0; }
  constexpr bool bit(int i) const { return (*this)[i]; }
  constexpr bool test(int i) const { return (*this)[i]; }
  // Read-only (const) so that assigning to a range fails to compile instead of doing nothing.
  constexpr const ap_uint<W> range(int hi, int lo) const;
  constexpr const ap_uint<W> range() const { return range(W - 1, 0); }
  constexpr const ap_uint<W> operator()(int hi, int lo) const { return range(hi, lo); }

  constexpr self_type operator+() const {
    return self_type(atmd::fixed_detail::raw_tag(), value());
  }
  constexpr typename atmd::fixed_detail::int_rtype<1, false, W, S>::minus operator-() const {
    return atmd::fixed_detail::make<typename atmd::fixed_detail::int_rtype<1, false, W, S>::minus>(
        atmd::fixed_detail::sub(0, value()));
  }
  constexpr self_type operator~() const {
    return self_type(atmd::fixed_detail::raw_tag(), ~value());
  }
  constexpr bool operator!() const { return v_ == 0; }

  template <class T, typename std::enable_if<std::is_integral<T>::value, int>::type = 0>
  constexpr self_type operator<<(T sh) const {
    return shifted(static_cast<wide>(sh), true);
  }
  template <class T, typename std::enable_if<std::is_integral<T>::value, int>::type = 0>
  constexpr self_type operator>>(T sh) const {
    return shifted(static_cast<wide>(sh), false);
  }
  template <int W2, bool S2>
  constexpr self_type operator<<(const ap_int_base<W2, S2>& sh) const {
    return shifted(atmd::fixed_detail::access::raw(sh), true);
  }
  template <int W2, bool S2>
  constexpr self_type operator>>(const ap_int_base<W2, S2>& sh) const {
    return shifted(atmd::fixed_detail::access::raw(sh), false);
  }
  template <class T>
  constexpr ap_int_base& operator<<=(const T& sh) {
    return *this = *this << sh;
  }
  template <class T>
  constexpr ap_int_base& operator>>=(const T& sh) {
    return *this = *this >> sh;
  }

  // Compound assignment computes exactly, then wraps to W bits.
  template <class T>
  constexpr ap_int_base& operator+=(const T& x) {
    return *this = *this + x;
  }
  template <class T>
  constexpr ap_int_base& operator-=(const T& x) {
    return *this = *this - x;
  }
  template <class T>
  constexpr ap_int_base& operator*=(const T& x) {
    return *this = *this * x;
  }
  template <class T>
  constexpr ap_int_base& operator&=(const T& x) {
    return *this = *this & x;
  }
  template <class T>
  constexpr ap_int_base& operator|=(const T& x) {
    return *this = *this | x;
  }
  template <class T>
  constexpr ap_int_base& operator^=(const T& x) {
    return *this = *this ^ x;
  }
  constexpr ap_int_base& operator++() {
    v_ = store(static_cast<uwide>(value()) + 1);
    return *this;
  }
  constexpr ap_int_base& operator--() {
    v_ = store(static_cast<uwide>(value()) - 1);
    return *this;
  }
  constexpr const self_type operator++(int) {
    const self_type old(atmd::fixed_detail::raw_tag(), value());
    ++*this;
    return old;
  }
  constexpr const self_type operator--(int) {
    const self_type old(atmd::fixed_detail::raw_tag(), value());
    --*this;
    return old;
  }
};

template <int W, bool S>
constexpr int ap_int_base<W, S>::width;

template <int W>
struct ap_int : ap_int_base<W, true> {
  using ap_int_base<W, true>::ap_int_base;
  constexpr ap_int() = default;
};

template <int W>
struct ap_uint : ap_int_base<W, false> {
  using ap_int_base<W, false>::ap_int_base;
  constexpr ap_uint() = default;
};

// Bits hi..lo, right-aligned; hi < lo returns them reversed, as the vendor's range() does.
template <int W, bool S>
constexpr const ap_uint<W> ap_int_base<W, S>::range(int hi, int lo) const {
  const uwide bits = static_cast<uwide>(v_);
  if (hi >= lo) {
    return ap_uint<W>(atmd::fixed_detail::raw_tag(),
                      static_cast<wide>((bits >> lo) & atmd::fixed_detail::low_mask(hi - lo + 1)));
  }
  uwide r = 0;
  for (int i = hi; i <= lo; ++i) r |= ((bits >> i) & 1) << (lo - i);
  return ap_uint<W>(atmd::fixed_detail::raw_tag(), static_cast<wide>(r));
}

// ---------------------------------------------------------------------------------------------
// ap_fixed_base<W, I, S, Q, O, N>, ap_fixed<W, I, Q, O, N>, ap_ufixed<W, I, Q, O, N>.
// The stored integer r represents r * 2^-(W - I).
// ---------------------------------------------------------------------------------------------
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
struct ap_fixed_base {
  static_assert(W >= 1, "ap_[u]fixed needs at least one bit");
  static_assert(W <= (S ? atmd::fixed_detail::kMaxSignedWidth
                        : atmd::fixed_detail::kMaxUnsignedWidth),
                "ap_[u]fixed wider than 128 bits (127 unsigned) is not supported; if this is the "
                "exact result of an operation, assign an operand to a narrower type first");
  static_assert(N == 0, "saturation bits N != 0 are not implemented");
  static_assert(O != AP_WRAP_SM || S, "AP_WRAP_SM needs a signed type (as in the vendor library)");
  static_assert(O != AP_WRAP_SM || W < 128, "AP_WRAP_SM is implemented up to 127 bits");

 private:
  typedef atmd::fixed_detail::wide_t wide;
  typedef atmd::fixed_detail::uwide_t uwide;
  typedef typename atmd::fixed_detail::raw_type<W, S>::type raw_t;
  typedef typename atmd::fixed_detail::fixed_factory<W, I, S, Q, O, N>::type self_type;
  friend struct atmd::fixed_detail::access;

  static constexpr int kF = W - I;
  static constexpr raw_t from(wide v, int fs) {
    return static_cast<raw_t>(atmd::fixed_detail::convert<W, W - I, S, Q, O>(v, fs));
  }
  constexpr wide value() const { return static_cast<wide>(v_); }
  constexpr self_type shifted(wide count, bool left) const {
    if (count < 0) {
      left = !left;
      count = count < -1024 ? 1024 : -count;
    }
    const int d = count > 1024 ? 1024 : static_cast<int>(count);
    return self_type(atmd::fixed_detail::raw_tag(),
                     left ? atmd::fixed_detail::shift_left_wrapping(value(), d)
                          : atmd::fixed_detail::shift_right_floor(value(), d));
  }

  constexpr explicit ap_fixed_base(atmd::fixed_detail::decomposed d)
      : v_(from(d.mantissa, -d.exponent)) {}

  raw_t v_;

 public:
  static constexpr int width = W;
  static constexpr int iwidth = I;
  static constexpr ap_q_mode qmode = Q;
  static constexpr ap_o_mode omode = O;

  constexpr ap_fixed_base() : v_(0) {}
  template <int W2, int I2, bool S2, ap_q_mode Q2, ap_o_mode O2, int N2>
  constexpr ap_fixed_base(const ap_fixed_base<W2, I2, S2, Q2, O2, N2>& x)
      : v_(from(atmd::fixed_detail::access::raw(x), W2 - I2)) {}
  template <int W2, bool S2>
  constexpr ap_fixed_base(const ap_int_base<W2, S2>& x)
      : v_(from(atmd::fixed_detail::access::raw(x), 0)) {}
  template <class T, typename std::enable_if<std::is_integral<T>::value, int>::type = 0>
  constexpr ap_fixed_base(T x) : v_(from(static_cast<wide>(x), 0)) {}
  // Exact: the double's value is quantized and overflow-handled like any other source.
  constexpr ap_fixed_base(double d) : ap_fixed_base(atmd::fixed_detail::decompose(d)) {}
  constexpr ap_fixed_base(float f) : ap_fixed_base(static_cast<double>(f)) {}
  constexpr ap_fixed_base(atmd::fixed_detail::raw_tag, wide raw)
      : v_(static_cast<raw_t>(atmd::fixed_detail::wrap_bits(static_cast<uwide>(raw), W, S))) {}

  constexpr int to_int() const { return static_cast<int>(trunc()); }
  constexpr unsigned to_uint() const { return static_cast<unsigned>(trunc()); }
  constexpr long long to_int64() const { return static_cast<long long>(trunc()); }
  constexpr unsigned long long to_uint64() const {
    return static_cast<unsigned long long>(trunc());
  }
  constexpr double to_double() const { return atmd::fixed_detail::raw_to_double(value(), kF); }
  constexpr int length() const { return W; }
  constexpr int wl() const { return W; }
  constexpr int iwl() const { return I; }
  constexpr ap_q_mode q_mode() const { return Q; }
  constexpr ap_o_mode o_mode() const { return O; }
  constexpr bool is_zero() const { return v_ == 0; }
  constexpr bool is_neg() const { return value() < 0; }

  constexpr bool operator[](int i) const { return ((static_cast<uwide>(v_) >> i) & 1) != 0; }
  constexpr bool bit(int i) const { return (*this)[i]; }
  // Stored bits hi..lo, read-only (see ap_int_base::range).
  constexpr const ap_uint<W> range(int hi, int lo) const {
    return ap_uint<W>(atmd::fixed_detail::raw_tag(), value()).range(hi, lo);
  }
  constexpr const ap_uint<W> range() const { return range(W - 1, 0); }
  constexpr const ap_uint<W> operator()(int hi, int lo) const { return range(hi, lo); }

  // Move the binary point: exact, same bits.
  template <int SH>
  constexpr typename atmd::fixed_detail::fixed_factory<W, I + SH, S>::type lshift() const {
    return atmd::fixed_detail::make<typename atmd::fixed_detail::fixed_factory<W, I + SH, S>::type>(
        value());
  }
  template <int SH>
  constexpr typename atmd::fixed_detail::fixed_factory<W, I - SH, S>::type rshift() const {
    return atmd::fixed_detail::make<typename atmd::fixed_detail::fixed_factory<W, I - SH, S>::type>(
        value());
  }

  // Shift the stored bits within the type (see the header comment).
  template <class T, typename std::enable_if<std::is_integral<T>::value, int>::type = 0>
  constexpr self_type operator<<(T sh) const {
    return shifted(static_cast<wide>(sh), true);
  }
  template <class T, typename std::enable_if<std::is_integral<T>::value, int>::type = 0>
  constexpr self_type operator>>(T sh) const {
    return shifted(static_cast<wide>(sh), false);
  }
  template <int W2, bool S2>
  constexpr self_type operator<<(const ap_int_base<W2, S2>& sh) const {
    return shifted(atmd::fixed_detail::access::raw(sh), true);
  }
  template <int W2, bool S2>
  constexpr self_type operator>>(const ap_int_base<W2, S2>& sh) const {
    return shifted(atmd::fixed_detail::access::raw(sh), false);
  }
  template <class T>
  constexpr ap_fixed_base& operator<<=(const T& sh) {
    return *this = *this << sh;
  }
  template <class T>
  constexpr ap_fixed_base& operator>>=(const T& sh) {
    return *this = *this >> sh;
  }

  // Compound assignment computes exactly, then applies this type's Q and O.
  template <class T>
  constexpr ap_fixed_base& operator+=(const T& x) {
    return *this = *this + x;
  }
  template <class T>
  constexpr ap_fixed_base& operator-=(const T& x) {
    return *this = *this - x;
  }
  template <class T>
  constexpr ap_fixed_base& operator*=(const T& x) {
    return *this = *this * x;
  }
  constexpr ap_fixed_base& operator++() { return *this += 1; }
  constexpr ap_fixed_base& operator--() { return *this -= 1; }
  constexpr const self_type operator++(int) {
    const self_type old(atmd::fixed_detail::raw_tag(), value());
    ++*this;
    return old;
  }
  constexpr const self_type operator--(int) {
    const self_type old(atmd::fixed_detail::raw_tag(), value());
    --*this;
    return old;
  }

  constexpr self_type operator+() const {
    return self_type(atmd::fixed_detail::raw_tag(), value());
  }
  // Exact: one more bit, always signed.
  constexpr ap_fixed<W + 1, I + 1> operator-() const {
    return ap_fixed<W + 1, I + 1>(atmd::fixed_detail::raw_tag(),
                                  atmd::fixed_detail::sub(0, value()));
  }
  // Like the vendor's, the complement has the default Q and O.
  constexpr typename atmd::fixed_detail::fixed_factory<W, I, S>::type operator~() const {
    return atmd::fixed_detail::make<typename atmd::fixed_detail::fixed_factory<W, I, S>::type>(
        ~value());
  }
  constexpr bool operator!() const { return v_ == 0; }

 private:
  constexpr wide trunc() const { return atmd::fixed_detail::trunc_toward_zero(value(), kF); }
};

template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
constexpr int ap_fixed_base<W, I, S, Q, O, N>::width;
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
constexpr int ap_fixed_base<W, I, S, Q, O, N>::iwidth;
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
constexpr ap_q_mode ap_fixed_base<W, I, S, Q, O, N>::qmode;
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
constexpr ap_o_mode ap_fixed_base<W, I, S, Q, O, N>::omode;
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
constexpr int ap_fixed_base<W, I, S, Q, O, N>::kF;

template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>
struct ap_fixed : ap_fixed_base<W, I, true, Q, O, N> {
  using ap_fixed_base<W, I, true, Q, O, N>::ap_fixed_base;
  constexpr ap_fixed() = default;
};

template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>
struct ap_ufixed : ap_fixed_base<W, I, false, Q, O, N> {
  using ap_fixed_base<W, I, false, Q, O, N>::ap_fixed_base;
  constexpr ap_ufixed() = default;
};

// ---------------------------------------------------------------------------------------------
// Binary operators. C integers act as ap_[u]int of their width, ap_[u]int as ap_[u]fixed<W, W>.
// ---------------------------------------------------------------------------------------------
#define ATMD_FX_PARAMS(n) int W##n, int I##n, bool S##n, ap_q_mode Q##n, ap_o_mode O##n, int N##n
#define ATMD_FX_TYPE(n) ap_fixed_base<W##n, I##n, S##n, Q##n, O##n, N##n>
#define ATMD_FX_RAW(x) atmd::fixed_detail::access::raw(x)
#define ATMD_FX_RTYPE(W1, I1, S1, W2, I2, S2, kind) \
  typename atmd::fixed_detail::fixed_rtype<W1, I1, S1, W2, I2, S2>::kind
#define ATMD_CINT_W(T) atmd::fixed_detail::int_view<T>::w
#define ATMD_CINT_S(T) atmd::fixed_detail::int_view<T>::s

#define ATMD_FX_ARITH(op, kind, core)                                                             \
  template <ATMD_FX_PARAMS(1), ATMD_FX_PARAMS(2)>                                                 \
  constexpr ATMD_FX_RTYPE(W1, I1, S1, W2, I2, S2, kind) operator op(const ATMD_FX_TYPE(1) & a,    \
                                                                    const ATMD_FX_TYPE(2) & b) {  \
    return atmd::fixed_detail::core<ATMD_FX_RTYPE(W1, I1, S1, W2, I2, S2, kind)>(                 \
        ATMD_FX_RAW(a), W1 - I1, ATMD_FX_RAW(b), W2 - I2);                                        \
  }                                                                                               \
  template <ATMD_FX_PARAMS(1), int W2, bool S2>                                                   \
  constexpr ATMD_FX_RTYPE(W1, I1, S1, W2, W2, S2, kind) operator op(                              \
      const ATMD_FX_TYPE(1) & a, const ap_int_base<W2, S2>& b) {                                  \
    return atmd::fixed_detail::core<ATMD_FX_RTYPE(W1, I1, S1, W2, W2, S2, kind)>(                 \
        ATMD_FX_RAW(a), W1 - I1, ATMD_FX_RAW(b), 0);                                              \
  }                                                                                               \
  template <int W1, bool S1, ATMD_FX_PARAMS(2)>                                                   \
  constexpr ATMD_FX_RTYPE(W1, W1, S1, W2, I2, S2, kind) operator op(const ap_int_base<W1, S1>& a, \
                                                                    const ATMD_FX_TYPE(2) & b) {  \
    return atmd::fixed_detail::core<ATMD_FX_RTYPE(W1, W1, S1, W2, I2, S2, kind)>(                 \
        ATMD_FX_RAW(a), 0, ATMD_FX_RAW(b), W2 - I2);                                              \
  }                                                                                               \
  template <ATMD_FX_PARAMS(1), class T>                                                           \
  constexpr ATMD_FX_RTYPE(W1, I1, S1, ATMD_CINT_W(T), ATMD_CINT_W(T), ATMD_CINT_S(T), kind)       \
  operator op(const ATMD_FX_TYPE(1) & a, T b) {                                                   \
    return atmd::fixed_detail::core<ATMD_FX_RTYPE(W1, I1, S1, ATMD_CINT_W(T), ATMD_CINT_W(T),     \
                                                  ATMD_CINT_S(T), kind)>(                         \
        ATMD_FX_RAW(a), W1 - I1, static_cast<atmd::fixed_detail::wide_t>(b), 0);                  \
  }                                                                                               \
  template <class T, ATMD_FX_PARAMS(2)>                                                           \
  constexpr ATMD_FX_RTYPE(ATMD_CINT_W(T), ATMD_CINT_W(T), ATMD_CINT_S(T), W2, I2, S2, kind)       \
  operator op(T a, const ATMD_FX_TYPE(2) & b) {                                                   \
    return atmd::fixed_detail::core<ATMD_FX_RTYPE(ATMD_CINT_W(T), ATMD_CINT_W(T), ATMD_CINT_S(T), \
                                                  W2, I2, S2, kind)>(                             \
        static_cast<atmd::fixed_detail::wide_t>(a), 0, ATMD_FX_RAW(b), W2 - I2);                  \
  }

ATMD_FX_ARITH(+, plus, add_fixed)
ATMD_FX_ARITH(-, minus, sub_fixed)
ATMD_FX_ARITH(*, mult, mul_fixed)

#define ATMD_FX_COMPARE(op, code)                                                                 \
  template <ATMD_FX_PARAMS(1), ATMD_FX_PARAMS(2)>                                                 \
  constexpr bool operator op(const ATMD_FX_TYPE(1) & a, const ATMD_FX_TYPE(2) & b) {              \
    return atmd::fixed_detail::compare_fixed(atmd::fixed_detail::code, ATMD_FX_RAW(a), W1,        \
                                             W1 - I1, S1, ATMD_FX_RAW(b), W2, W2 - I2, S2);       \
  }                                                                                               \
  template <ATMD_FX_PARAMS(1), int W2, bool S2>                                                   \
  constexpr bool operator op(const ATMD_FX_TYPE(1) & a, const ap_int_base<W2, S2>& b) {           \
    return atmd::fixed_detail::compare_fixed(atmd::fixed_detail::code, ATMD_FX_RAW(a), W1,        \
                                             W1 - I1, S1, ATMD_FX_RAW(b), W2, 0, S2);             \
  }                                                                                               \
  template <int W1, bool S1, ATMD_FX_PARAMS(2)>                                                   \
  constexpr bool operator op(const ap_int_base<W1, S1>& a, const ATMD_FX_TYPE(2) & b) {           \
    return atmd::fixed_detail::compare_fixed(atmd::fixed_detail::code, ATMD_FX_RAW(a), W1, 0, S1, \
                                             ATMD_FX_RAW(b), W2, W2 - I2, S2);                    \
  }                                                                                               \
  template <ATMD_FX_PARAMS(1), class T, int = ATMD_CINT_W(T)>                                     \
  constexpr bool operator op(const ATMD_FX_TYPE(1) & a, T b) {                                    \
    return atmd::fixed_detail::compare_fixed(                                                     \
        atmd::fixed_detail::code, ATMD_FX_RAW(a), W1, W1 - I1, S1,                                \
        static_cast<atmd::fixed_detail::wide_t>(b), ATMD_CINT_W(T), 0, ATMD_CINT_S(T));           \
  }                                                                                               \
  template <class T, ATMD_FX_PARAMS(2), int = ATMD_CINT_W(T)>                                     \
  constexpr bool operator op(T a, const ATMD_FX_TYPE(2) & b) {                                    \
    return atmd::fixed_detail::compare_fixed(                                                     \
        atmd::fixed_detail::code, static_cast<atmd::fixed_detail::wide_t>(a), ATMD_CINT_W(T), 0,  \
        ATMD_CINT_S(T), ATMD_FX_RAW(b), W2, W2 - I2, S2);                                         \
  }                                                                                               \
  template <int W1, bool S1, int W2, bool S2>                                                     \
  constexpr bool operator op(const ap_int_base<W1, S1>& a, const ap_int_base<W2, S2>& b) {        \
    return atmd::fixed_detail::compare_fixed(atmd::fixed_detail::code, ATMD_FX_RAW(a), W1, 0, S1, \
                                             ATMD_FX_RAW(b), W2, 0, S2);                          \
  }                                                                                               \
  template <int W1, bool S1, class T, int = ATMD_CINT_W(T)>                                       \
  constexpr bool operator op(const ap_int_base<W1, S1>& a, T b) {                                 \
    return atmd::fixed_detail::compare_fixed(atmd::fixed_detail::code, ATMD_FX_RAW(a), W1, 0, S1, \
                                             static_cast<atmd::fixed_detail::wide_t>(b),          \
                                             ATMD_CINT_W(T), 0, ATMD_CINT_S(T));                  \
  }                                                                                               \
  template <class T, int W2, bool S2, int = ATMD_CINT_W(T)>                                       \
  constexpr bool operator op(T a, const ap_int_base<W2, S2>& b) {                                 \
    return atmd::fixed_detail::compare_fixed(                                                     \
        atmd::fixed_detail::code, static_cast<atmd::fixed_detail::wide_t>(a), ATMD_CINT_W(T), 0,  \
        ATMD_CINT_S(T), ATMD_FX_RAW(b), W2, 0, S2);                                               \
  }

ATMD_FX_COMPARE(==, kEq)
ATMD_FX_COMPARE(!=, kNe)
ATMD_FX_COMPARE(<, kLt)
ATMD_FX_COMPARE(>, kGt)
ATMD_FX_COMPARE(<=, kLe)
ATMD_FX_COMPARE(>=, kGe)

#define ATMD_INT_RTYPE(W1, S1, W2, S2, kind) \
  typename atmd::fixed_detail::int_rtype<W1, S1, W2, S2>::kind

// Integer results are exact in their (wider) type, so the raw operation never loses bits except
// for & | ^, whose operands are sign- or zero-extended to the common width first.
#define ATMD_INT_ARITH(op, kind, core)                                                             \
  template <int W1, bool S1, int W2, bool S2>                                                      \
  constexpr ATMD_INT_RTYPE(W1, S1, W2, S2, kind) operator op(const ap_int_base<W1, S1>& a,         \
                                                             const ap_int_base<W2, S2>& b) {       \
    return atmd::fixed_detail::make<ATMD_INT_RTYPE(W1, S1, W2, S2, kind)>(                         \
        core(ATMD_FX_RAW(a), ATMD_FX_RAW(b)));                                                     \
  }                                                                                                \
  template <int W1, bool S1, class T>                                                              \
  constexpr ATMD_INT_RTYPE(W1, S1, ATMD_CINT_W(T), ATMD_CINT_S(T), kind) operator op(              \
      const ap_int_base<W1, S1>& a, T b) {                                                         \
    return atmd::fixed_detail::make<ATMD_INT_RTYPE(W1, S1, ATMD_CINT_W(T), ATMD_CINT_S(T), kind)>( \
        core(ATMD_FX_RAW(a), static_cast<atmd::fixed_detail::wide_t>(b)));                         \
  }                                                                                                \
  template <class T, int W2, bool S2>                                                              \
  constexpr ATMD_INT_RTYPE(ATMD_CINT_W(T), ATMD_CINT_S(T), W2, S2, kind) operator op(              \
      T a, const ap_int_base<W2, S2>& b) {                                                         \
    return atmd::fixed_detail::make<ATMD_INT_RTYPE(ATMD_CINT_W(T), ATMD_CINT_S(T), W2, S2, kind)>( \
        core(static_cast<atmd::fixed_detail::wide_t>(a), ATMD_FX_RAW(b)));                         \
  }

namespace atmd {
namespace fixed_detail {
constexpr wide_t bit_and(wide_t a, wide_t b) { return a & b; }
constexpr wide_t bit_or(wide_t a, wide_t b) { return a | b; }
constexpr wide_t bit_xor(wide_t a, wide_t b) { return a ^ b; }
}  // namespace fixed_detail
}  // namespace atmd

ATMD_INT_ARITH(+, plus, atmd::fixed_detail::add)
ATMD_INT_ARITH(-, minus, atmd::fixed_detail::sub)
ATMD_INT_ARITH(*, mult, atmd::fixed_detail::mul)
ATMD_INT_ARITH(&, logic, atmd::fixed_detail::bit_and)
ATMD_INT_ARITH(|, logic, atmd::fixed_detail::bit_or)
ATMD_INT_ARITH(^, logic, atmd::fixed_detail::bit_xor)

#undef ATMD_INT_ARITH
#undef ATMD_INT_RTYPE
#undef ATMD_FX_COMPARE
#undef ATMD_FX_ARITH
#undef ATMD_CINT_S
#undef ATMD_CINT_W
#undef ATMD_FX_RTYPE
#undef ATMD_FX_RAW
#undef ATMD_FX_TYPE
#undef ATMD_FX_PARAMS

// ---------------------------------------------------------------------------------------------
// Raw access (extension; ap_types.hpp provides the same for the vendor's types).
// ---------------------------------------------------------------------------------------------
template <int W, int I, bool S, ap_q_mode Q, ap_o_mode O, int N>
constexpr typename atmd::fixed_detail::raw_type<W, S>::type atmd_raw(
    const ap_fixed_base<W, I, S, Q, O, N>& x) {
  return static_cast<typename atmd::fixed_detail::raw_type<W, S>::type>(
      atmd::fixed_detail::access::raw(x));
}
template <int W, bool S>
constexpr typename atmd::fixed_detail::raw_type<W, S>::type atmd_raw(const ap_int_base<W, S>& x) {
  return static_cast<typename atmd::fixed_detail::raw_type<W, S>::type>(
      atmd::fixed_detail::access::raw(x));
}
// A T whose stored bits are the low T::width bits of r.
template <class T>
constexpr T atmd_from_raw(atmd::fixed_detail::wide_t r) {
  return T(atmd::fixed_detail::raw_tag(), r);
}
