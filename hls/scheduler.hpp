// SPDX-License-Identifier: Apache-2.0
#pragma once
// Slow path, part 4: the gain scheduler (fixed-point twin of golden_model/
// controller/scheduler). Design gains in the core's units,
//   position:      gamma_n = k2_n (fe^2 / fa^2 - 1),  alpha_n = 0
//   acceleration:  alpha_n = k2_n / w_n^2 - m2_n,      gamma_n = 0
//   beta_n = eq. 9 polynomial (Horner in fe - center), clamped to the guard,
// then the realized gains from two real equations (Cramer's rule):
//   g_p (P out) + g_v (V out) = (gamma_n - alpha_n w_n^2 + j w_n beta_n) + back_emf
// The tuner's learned correction (GainCorrectionT) adds as in the float
// scheduler: its stiffness to gamma_n (position) or, divided by w_n^2, taken
// from alpha_n (acceleration); its beta to the eq. 9 beta before the guard's
// clamp; a negative learned beta also counts as absorber damping in the
// guard (c2_n - beta: the guard would otherwise forbid the very beta the
// plant needs).
#include "chain_model.hpp"
#include "stability_guard.hpp"

namespace atmd_hls {

template <class F>
struct Gains {
  typedef typename F::slow_t S;
  S gamma_n, alpha_n, beta_req_n, beta_n, beta_min_n;
  bool clamped, feasible;
  // u = -(g_p p + g_v v'), p = x' (position feedback) or a_f (acceleration)
  typename F::gain_t g_p, g_v;
};

// The learned correction at fe, in the core's units (Q20.44 both): stiffness
// added to the design stiffness [N/m] Cx (gamma_n units), beta added to the
// eq. 9 beta [Ns/m] w0 Cx (beta_n units). Zero: the design set, bit for bit.
template <class F>
struct GainCorrectionT {
  typename F::slow_t stiffness, beta;
};

template <class F>
GainCorrectionT<F> no_correction() {
  GainCorrectionT<F> c;
  c.stiffness = 0;
  c.beta = 0;
  return c;
}

template <class F>
Gains<F> schedule_gains(const typename F::freq_t& fe, const typename F::slow_t& w_n,
                        const LowpassCoefs<F>& lpf, const typename F::slow_t& pole,
                        const CoreConfigT<F>& cfg, const GainCorrectionT<F>& corr, bool* bad) {
#pragma HLS INLINE
  typedef typename F::slow_t S;
  typedef cplx<S> C;
  Gains<F> g;
  const S fe_s = fe;
  const S w2 = w_n * w_n;
  g.gamma_n = 0;
  g.alpha_n = 0;
  if (cfg.position_feedback) {
    const S r2 = S(fe_s * fe_s) * cfg.fa_inv2;
    g.gamma_n = S(cfg.k2_n * S(r2 - S(1))) + corr.stiffness;
  } else {
    g.alpha_n = S(S(cfg.k2_n - corr.stiffness) * reciprocal(w2, bad)) - cfg.m2_n;
  }
  // eq. 9 by Horner, the learned beta added in the last step's rounding
  const S d = fe_s - cfg.beta_center;
  S b = cfg.beta_poly[3];
HORNER:
  for (int i = 2; i >= 1; --i) b = S(b * d) + cfg.beta_poly[i];
  b = S(b * d) + cfg.beta_poly[0] + corr.beta;
  g.beta_req_n = b;
  CoreConfigT<F> guard_cfg = cfg;
  if (corr.beta < 0) guard_cfg.c2_n = cfg.c2_n - corr.beta;
  const GuardResult<F> guard = stability_beta_min(guard_cfg, g.alpha_n, g.gamma_n, bad);
  g.feasible = guard.feasible;
  g.beta_min_n = guard.beta_min;
  g.beta_n = b;
  g.clamped = false;
  if (b < guard.beta_min) {
    g.beta_n = guard.beta_min;
    g.clamped = true;
  }
  const S stiffness = g.gamma_n - S(g.alpha_n * w2);
  if (!cfg.chain_compensation) {
    g.g_p = cfg.position_feedback ? g.gamma_n : g.alpha_n;
    g.g_v = g.beta_n;
    return g;
  }
  const ChainGains<F> ch = chain_model(w_n, lpf, pole, cfg, bad);
  C W;
  W.re = stiffness + ch.back_emf.re;
  W.im = S(w_n * g.beta_n) + ch.back_emf.im;
  const C P = cmul(cfg.position_feedback ? ch.x_path : ch.a_path, ch.output);
  const C V = cmul(ch.v_path, ch.output);
  const S det = S(P.re * V.im) - S(P.im * V.re);
  const S inv_det = reciprocal_signed(det, bad);  // < 0 for acceleration feedback
  const S gp = S(S(W.re * V.im) - S(W.im * V.re)) * inv_det;
  const S gv = S(S(P.re * W.im) - S(P.im * W.re)) * inv_det;
  g.g_p = gp;
  g.g_v = gv;
  return g;
}

}  // namespace atmd_hls
