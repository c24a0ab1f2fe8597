// SPDX-License-Identifier: Apache-2.0
#pragma once
// Slow path, part 1: low-pass coefficients from the measured frequency, and
// the integrator constants (fixed-point twin of golden_model/controller/
// coefficients). All arithmetic in slow_t (slow_math.hpp).
//
//   w_n = fe / 50                       theta = w_n theta0  (= 2 pi fe Ts)
//   u   = lead_n / w_n - lag_n w_n      (zero net phase of the position path)
//   K   = tan(theta / 2) / u, clamped to [k_min, k_max]   (k_max if u <= 0)
//   n   = 1 / (1 + sqrt2 K + K^2)
//   b0 = K^2 n, b1 = 2 b0, b2 = b0, a1 = 2 (K^2 - 1) n, a2 = (1 - sqrt2 K + K^2) n
#include "core_config.hpp"
#include "lowpass.hpp"
#include "slow_math.hpp"

namespace atmd_hls {

template <class F>
struct LowpassDesign {
  typename F::slow_t K;
  LowpassCoefs<F> c;
};

template <class F>
LowpassDesign<F> design_lowpass(const typename F::slow_t& w_n, const CoreConfigT<F>& cfg,
                                bool* bad) {
#pragma HLS INLINE
  typedef typename F::slow_t S;
  const S inv_w = reciprocal(w_n, bad);
  const S u = S(cfg.lpf_lead_n * inv_w) - S(cfg.lpf_lag_n * w_n);
  S K = cfg.lpf_k_max;
  if (u > 0) {
    const S half_theta = S(w_n * cfg.theta0) * ratio<S>(1, 2);
    K = tan_small(half_theta) * reciprocal(u, bad);
    if (K < cfg.lpf_k_min) K = cfg.lpf_k_min;
    if (K > cfg.lpf_k_max) K = cfg.lpf_k_max;
  }
  const S sqrt2 = from_q62<S>(kSqrt2Q62);
  const S K2 = K * K;
  const S s2K = sqrt2 * K;
  const S n = reciprocal(S(S(1) + s2K + K2), bad);
  LowpassDesign<F> d;
  d.K = K;
  const S b0 = K2 * n;
  d.c.b0 = b0;
  d.c.b1 = S(2 * b0);
  d.c.b2 = b0;
  d.c.a1 = S(2 * S(K2 - S(1))) * n;
  d.c.a2 = S(S(1) - s2K + K2) * n;
  return d;
}

}  // namespace atmd_hls
