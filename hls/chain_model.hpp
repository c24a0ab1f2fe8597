// SPDX-License-Identifier: Apache-2.0
#pragma once
// Slow path, part 2: the chain's complex gains at fe in the core's units
// (fixed-point twin of golden_model/controller/chain_model). Per unit true
// displacement x_n = x w0^2 / A_fs of the measured coordinate:
//   sensor  -w_n^2 * j w_n / (j w_n + wac_n)          (acceleration, AC coupled)
//   lowpass (b0 (1 + z^-1)^2) / (1 + a1 z^-1 + a2 z^-2)  at z = e^{j theta}
//   integ   theta0 / (1 - p z^-1)                      (each of v', x')
//   output  e^{-j w_n theta_lat} (1 - z^-1)/(j theta) * amp_dc / (1 + j w_n tau_n)
//   back-EMF force  -j w_n bemf_n / (1 + j w_n tau_n)   (VCM only)
// The low-pass is evaluated with the quantized coefficients the fast path uses.
#include "coefficients.hpp"

namespace atmd_hls {

template <class F>
struct ChainGains {
  cplx<typename F::slow_t> x_path, v_path, a_path, output, back_emf;
};

template <class F>
ChainGains<F> chain_model(const typename F::slow_t& w_n, const LowpassCoefs<F>& c,
                          const typename F::slow_t& pole, const CoreConfigT<F>& cfg, bool* bad) {
#pragma HLS INLINE
  typedef typename F::slow_t S;
  typedef cplx<S> C;
  const S theta = w_n * cfg.theta0;
  const C z = expj_small(theta);  // e^{j theta}
  C zi;
  zi.re = z.re;
  zi.im = -z.im;  // z^-1
  const C zi2 = cmul(zi, zi);
  // Sensor: -w_n^2 * j w_n / (j w_n + wac_n) = -w_n^2 * w_n (w_n + j wac_n) / (w_n^2 + wac_n^2)
  const S w2 = w_n * w_n;
  const S ac_den = reciprocal(S(w2 + S(cfg.wac_n * cfg.wac_n)), bad);
  C sensor;
  const S k = -S(S(w2 * w_n) * ac_den);
  sensor.re = k * w_n;
  sensor.im = k * cfg.wac_n;
  // Low-pass
  C one;
  one.re = 1;
  one.im = 0;
  const C opz = cadd(one, zi);
  const C num = cscale(cmul(opz, opz), S(c.b0));
  C den = cadd(cadd(one, cscale(zi, S(c.a1))), cscale(zi2, S(c.a2)));
  const C lpf = cdiv(num, den, bad);
  // Integrator stage
  C iden;
  iden.re = S(1) - S(pole * zi.re);
  iden.im = -S(pole * zi.im);
  C th;
  th.re = cfg.theta0;
  th.im = 0;
  const C integ = cdiv(th, iden, bad);
  ChainGains<F> g;
  g.a_path = cmul(sensor, lpf);
  g.v_path = cmul(g.a_path, integ);
  g.x_path = cmul(g.v_path, integ);
  // Output: hold, latency, current loop
  const C hold = cmul(expj_small(S(-S(w_n * cfg.theta_lat))), hold_gain(theta));
  if (cfg.vcm) {
    C z_amp;
    z_amp.re = 1;
    z_amp.im = w_n * cfg.tau_n;
    C a;
    a.re = cfg.amp_dc;
    a.im = 0;
    g.output = cmul(hold, cdiv(a, z_amp, bad));
    C b;
    b.re = 0;
    b.im = -S(w_n * cfg.bemf_n);
    g.back_emf = cdiv(b, z_amp, bad);
  } else {
    g.output = hold;
    g.back_emf.re = 0;
    g.back_emf.im = 0;
  }
  return g;
}

}  // namespace atmd_hls
