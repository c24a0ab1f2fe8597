// SPDX-License-Identifier: Apache-2.0
#pragma once
// The one include for arbitrary-precision types in the HLS core. With ATMD_USE_VENDOR_AP_TYPES
// defined it takes Xilinx's ap_fixed.h / ap_int.h, otherwise the bit-compatible stand-ins in
// fixed_point.hpp. Either way it provides the testbench extensions
//   atmd_raw(x)           the stored two's-complement integer: std::int64_t / std::uint64_t up to
//                         64 bits, __int128 / unsigned __int128 above (sign from the type);
//   atmd_from_raw<T>(r)   a T whose stored bits are the low T::width bits of r;
// which are not part of the vendor's API.

#ifdef ATMD_USE_VENDOR_AP_TYPES

// With __SC_COMPATIBLE__ the vendor's << and >> apply quantization and overflow; the stand-ins
// (and the code written against them) assume the default, plain bit shifts.
#ifdef __SC_COMPATIBLE__
#error "__SC_COMPATIBLE__ changes ap_fixed shift semantics; the HLS core assumes it is not defined"
#endif

#include <ap_fixed.h>
#include <ap_int.h>

#include <cstdint>
#include <type_traits>

namespace atmd {
namespace ap_vendor_detail {

__extension__ typedef __int128 wide_t;
__extension__ typedef unsigned __int128 uwide_t;

template <int W, bool S>
struct raw_type {
  typedef typename std::conditional<(W <= 64),
                                    typename std::conditional<S, std::int64_t, std::uint64_t>::type,
                                    typename std::conditional<S, wide_t, uwide_t>::type>::type type;
};

// Through range(), which every vendor type has; two 64-bit halves above 64 bits.
template <int W, bool S, class T>
inline typename raw_type<W, S>::type read_raw(const T& x) {
  uwide_t bits = static_cast<unsigned long long>(x.range(W < 64 ? W - 1 : 63, 0).to_uint64());
  if (W > 64) bits |= static_cast<uwide_t>(x.range(W - 1, 64).to_uint64()) << 64;
  if (S && W < 128 && ((bits >> (W - 1)) & 1) != 0) bits |= ~((uwide_t(1) << W) - 1);
  return static_cast<typename raw_type<W, S>::type>(bits);
}

template <class T>
inline T write_raw(wide_t r) {
  const int w = T::width;
  const uwide_t bits = static_cast<uwide_t>(r);
  T x;
  x.range(w < 64 ? w - 1 : 63, 0) = static_cast<unsigned long long>(bits);
  if (w > 64) x.range(w - 1, 64) = static_cast<unsigned long long>(bits >> 64);
  return x;
}

}  // namespace ap_vendor_detail
}  // namespace atmd

template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>
inline typename atmd::ap_vendor_detail::raw_type<W, true>::type atmd_raw(
    const ap_fixed<W, I, Q, O, N>& x) {
  return atmd::ap_vendor_detail::read_raw<W, true>(x);
}
template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>
inline typename atmd::ap_vendor_detail::raw_type<W, false>::type atmd_raw(
    const ap_ufixed<W, I, Q, O, N>& x) {
  return atmd::ap_vendor_detail::read_raw<W, false>(x);
}
template <int W>
inline typename atmd::ap_vendor_detail::raw_type<W, true>::type atmd_raw(const ap_int<W>& x) {
  return atmd::ap_vendor_detail::read_raw<W, true>(x);
}
template <int W>
inline typename atmd::ap_vendor_detail::raw_type<W, false>::type atmd_raw(const ap_uint<W>& x) {
  return atmd::ap_vendor_detail::read_raw<W, false>(x);
}
template <class T>
inline T atmd_from_raw(atmd::ap_vendor_detail::wide_t r) {
  return atmd::ap_vendor_detail::write_raw<T>(r);
}

#else
#include "fixed_point.hpp"
#endif
