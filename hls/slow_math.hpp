// SPDX-License-Identifier: Apache-2.0
#pragma once
// Arithmetic of the coefficient engine, all in one format S (slow_t):
// complex numbers, small-angle series, reciprocal-based division. Each
// operation is exact and then rounded once into S (AP_RND, AP_SAT), so the
// RTL engine reproduces it with one multiplier and one adder.
#include "reciprocal.hpp"

namespace atmd_hls {

// The constant n/d in S, rounded to nearest, from integers only (no floating
// point anywhere in the synthesizable sources). Requires |n| < 2^(63-F).
template <class S>
inline S ratio(int64_t n, int64_t d) {
#pragma HLS INLINE
  const int F = S::width - S::iwidth;
  const int64_t num = n * (int64_t(1) << F);
  const int64_t q = (num + (num >= 0 ? d / 2 : -d / 2)) / d;
  return atmd_from_raw<S>(q);
}

// A constant given as round(c 2^62) (|c| < 2), rounded to S's fraction bits.
template <class S>
inline S from_q62(int64_t c_q62) {
#pragma HLS INLINE
  const int sh = 62 - (S::width - S::iwidth);
  return atmd_from_raw<S>((c_q62 + (int64_t(1) << (sh - 1))) >> sh);
}
const int64_t kSqrt2Q62 = 6521908912666391106LL;  // round(sqrt(2) 2^62)

template <class S>
struct cplx {
  S re, im;
};

template <class S>
inline cplx<S> cmul(const cplx<S>& a, const cplx<S>& b) {
#pragma HLS INLINE
  cplx<S> r;
  r.re = S(a.re * b.re) - S(a.im * b.im);
  r.im = S(a.re * b.im) + S(a.im * b.re);
  return r;
}

template <class S>
inline cplx<S> cscale(const cplx<S>& a, const S& k) {
#pragma HLS INLINE
  cplx<S> r;
  r.re = a.re * k;
  r.im = a.im * k;
  return r;
}

template <class S>
inline cplx<S> cadd(const cplx<S>& a, const cplx<S>& b) {
#pragma HLS INLINE
  cplx<S> r;
  r.re = a.re + b.re;
  r.im = a.im + b.im;
  return r;
}

template <class S>
inline cplx<S> csub(const cplx<S>& a, const cplx<S>& b) {
#pragma HLS INLINE
  cplx<S> r;
  r.re = a.re - b.re;
  r.im = a.im - b.im;
  return r;
}

// a / b = a conj(b) / |b|^2, with one reciprocal.
template <class S>
inline cplx<S> cdiv(const cplx<S>& a, const cplx<S>& b, bool* bad) {
#pragma HLS INLINE
  const S n2 = S(b.re * b.re) + S(b.im * b.im);
  const S inv = reciprocal(n2, bad);
  cplx<S> c;
  c.re = b.re;
  c.im = -b.im;
  return cscale(cmul(a, c), inv);
}

// cos and sin of a small angle (|x| < 0.02 here): Taylor to x^5 / x^4, error
// below x^6 / 720 ~ 1e-13 at 0.02 rad.
template <class S>
inline cplx<S> expj_small(const S& x) {
#pragma HLS INLINE
  const S x2 = x * x;
  const S x3 = x2 * x;
  cplx<S> r;
  // cos = 1 - x^2/2 + x^4/24, sin = x - x^3/6 + x^5/120
  r.re = S(1) - S(x2 * ratio<S>(1, 2)) + S(S(x2 * x2) * ratio<S>(1, 24));
  r.im = x - S(x3 * ratio<S>(1, 6)) + S(S(x3 * x2) * ratio<S>(1, 120));
  return r;
}

// sin(x)/x and (1 - cos x)/x for the hold's (1 - e^{-jx}) / (jx) without a
// division: sin x / x = 1 - x^2/6 + x^4/120, (1 - cos x)/x = x/2 - x^3/24 + x^5/720.
template <class S>
inline cplx<S> hold_gain(const S& x) {
#pragma HLS INLINE
  const S x2 = x * x;
  cplx<S> r;
  r.re = S(1) - S(x2 * ratio<S>(1, 6)) + S(S(x2 * x2) * ratio<S>(1, 120));
  r.im = -(S(x * ratio<S>(1, 2)) - S(S(x2 * x) * ratio<S>(1, 24)) +
           S(S(S(x2 * x2) * x) * ratio<S>(1, 720)));
  return r;
}

// tan of a small angle (x < 0.02): x + x^3/3 + 2 x^5/15, error ~ 17 x^7 / 315.
template <class S>
inline S tan_small(const S& x) {
#pragma HLS INLINE
  const S x2 = x * x;
  const S x3 = x2 * x;
  return x + S(x3 * ratio<S>(1, 3)) + S(S(x3 * x2) * ratio<S>(2, 15));
}

// exp(-x) for small x >= 0 (the integrator pole, x = 2 pi f_hp Ts ~ 3e-4):
// 1 - x + x^2/2 - x^3/6 + x^4/24, error ~ x^5 / 120 ~ 2e-20.
template <class S>
inline S exp_neg_small(const S& x) {
#pragma HLS INLINE
  const S x2 = x * x;
  return S(1) - x + S(x2 * ratio<S>(1, 2)) - S(S(x2 * x) * ratio<S>(1, 6)) +
         S(S(x2 * x2) * ratio<S>(1, 24));
}

}  // namespace atmd_hls
