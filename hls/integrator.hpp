// SPDX-License-Identifier: Apache-2.0
#pragma once
// Integration followed by the high-pass, as the one leaky integrator it equals
// (fixed-point twin of golden_model/controller/integrator):
//   y[n] = p y[n-1] + g x[n],  p = exp(-2 pi f_hp Ts) (Q1.47), g = w0 Ts (Q1.47)
//   products exact (104 bits), one rounding into Q10.46 with saturation.
// g = w0 Ts instead of Ts scales the output by w0 = 2 pi 50: v' = v w0,
// x' = x w0^2 stay ~ the input's size near 50 Hz.
#include "atmd_formats.hpp"

namespace atmd_hls {

template <class F, class In>
typename F::integ_t integrate(const In& x, const typename F::pole_t& p, const typename F::pole_t& g,
                              typename F::integ_t& y) {
#pragma HLS INLINE
  y = p * y + g * x;
  return y;
}

}  // namespace atmd_hls
