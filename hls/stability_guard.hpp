// SPDX-License-Identifier: Apache-2.0
#pragma once
// Slow path, part 3: Routh-Hurwitz guard on the eq. 5 denominator with decay
// margin sigma (fixed-point twin of golden_model/controller/stability_guard).
// Normalized: s_n = s / w0 and every mass, damping and stiffness in the
// core's units (core_config.hpp), so D's coefficients are O(1e3); dividing
// by a4 (which does not depend on beta) makes the polynomial monic, with
// coefficients O(1) whose Hurwitz products stay inside slow_t.
#include "core_config.hpp"
#include "slow_math.hpp"

namespace atmd_hls {

const int kGuardIterations = 24;  // as the float model

template <class F>
struct GuardResult {
  typename F::slow_t beta_min;
  bool feasible;
};

template <class F>
struct GuardPoly {
  typename F::slow_t a[5];  // a0..a4
};

template <class F>
GuardPoly<F> guard_denominator(const CoreConfigT<F>& cfg, const typename F::slow_t& alpha,
                               const typename F::slow_t& beta, const typename F::slow_t& gamma) {
#pragma HLS INLINE
  typedef typename F::slow_t S;
  const S ma = cfg.m2_n + alpha, cb = cfg.c2_n + beta, kg = cfg.k2_n + gamma;
  GuardPoly<F> d;
  d.a[0] = cfg.k1_n * kg;
  d.a[1] = S(cfg.c1_n * kg) + S(cfg.k1_n * cb);
  if (cfg.relative) {
    d.a[2] = S(cfg.m1_n * kg) + S(cfg.c1_n * cb) + S(cfg.k1_n * ma) + S(cfg.m2_n * kg);
    d.a[3] = S(cfg.m1_n * cb) + S(cfg.c1_n * ma) + S(cfg.m2_n * cb);
    d.a[4] = S(cfg.m1_n * ma) + S(cfg.m2_n * alpha);
  } else {
    d.a[2] = S(cfg.m1_n * kg) + S(cfg.c1_n * cb) + S(cfg.k1_n * ma) + S(cfg.m2_n * cfg.k2_n);
    d.a[3] = S(cfg.m1_n * cb) + S(cfg.c1_n * ma) + S(cfg.m2_n * cfg.c2_n);
    d.a[4] = cfg.m1_n * ma;
  }
  return d;
}

// Monic p(s) = d(s - sigma) / a4 Hurwitz?  inv_a4 = 1 / a4 (> 0).
template <class F>
bool guard_hurwitz(const GuardPoly<F>& d, const typename F::slow_t& inv_a4,
                   const typename F::slow_t& sigma) {
#pragma HLS INLINE
  typedef typename F::slow_t S;
  S m[5];
MONIC:
  for (int k = 0; k < 4; ++k) m[k] = d.a[k] * inv_a4;
  m[4] = 1;
  // Taylor shift by -sigma: p_k = sum_{i>=k} m_i C(i,k) (-sigma)^(i-k).
  static const int binom[5][5] = {
      {1, 0, 0, 0, 0}, {1, 1, 0, 0, 0}, {1, 2, 1, 0, 0}, {1, 3, 3, 1, 0}, {1, 4, 6, 4, 1}};
  S p[5];
SHIFT:
  for (int k = 0; k < 5; ++k) {
    S acc = 0, pw = 1;
    for (int i = k; i < 5; ++i) {
      acc = acc + S(S(m[i] * S(binom[i][k])) * pw);
      pw = pw * sigma;  // rounded first: the negation of a 128-bit product needs 129
      pw = -pw;
    }
    p[k] = acc;
  }
  bool ok = true;
POSITIVE:
  for (int k = 0; k < 5; ++k) ok = ok && p[k] > 0;
  const S h2 = S(p[3] * p[2]) - S(p[4] * p[1]);
  const S h3 = S(h2 * p[1]) - S(S(p[3] * p[3]) * p[0]);
  return ok && h2 > 0 && h3 > 0;
}

template <class F>
GuardResult<F> stability_beta_min(const CoreConfigT<F>& cfg, const typename F::slow_t& alpha,
                                  const typename F::slow_t& gamma, bool* bad) {
#pragma HLS INLINE
  typedef typename F::slow_t S;
  GuardResult<F> r;
  r.beta_min = 0;
  r.feasible = false;
  const S span = S(4) * S(cfg.c1_n + cfg.c2_n);
  S hi = cfg.c2_n + span, lo = S(-cfg.c2_n) - span;
  const GuardPoly<F> d_hi = guard_denominator(cfg, alpha, hi, gamma);
  if (!(d_hi.a[4] > 0)) return r;  // negative effective mass: never stable
  const S inv_a4 = reciprocal(d_hi.a[4], bad);
  if (!guard_hurwitz(d_hi, inv_a4, cfg.sigma_n)) return r;
  r.feasible = true;
  if (guard_hurwitz(guard_denominator(cfg, alpha, lo, gamma), inv_a4, cfg.sigma_n)) {
    r.beta_min = lo;
    return r;
  }
BISECT:
  for (int it = 0; it < kGuardIterations; ++it) {
    const S mid = S(lo + hi) * ratio<S>(1, 2);
    if (guard_hurwitz(guard_denominator(cfg, alpha, mid, gamma), inv_a4, cfg.sigma_n))
      hi = mid;
    else
      lo = mid;
  }
  r.beta_min = hi;
  return r;
}

}  // namespace atmd_hls
