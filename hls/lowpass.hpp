// SPDX-License-Identifier: Apache-2.0
#pragma once
// Second-order Butterworth low-pass, Direct Form 1 (fixed-point twin of
// golden_model/controller/lowpass).
//
//   x (Q1.23) --+
//     z^-1 x1 --+-- x + 2 x1 + x2 (Q4.23, exact) -- b0 --+
//     z^-1 x2 --+                                         +-- sum (92 bits)
//     z^-1 y1 ------------------------------------- -a1 --+   one rounding
//     z^-1 y2 ------------------------------------- -a2 --+   --> y (Q4.44, sat)
// Coefficients Q2.38, products exact. The Butterworth numerator is
// b0 (1 + z^-1)^2, i.e. b1 = 2 b0 and b2 = b0 exactly, so the three feed-
// forward products fold into one: the same bits as b0 x + b1 x1 + b2 x2,
// with three multiplies instead of five.
// DF1: the state is past inputs and outputs, so a coefficient set swapped in
// at a period boundary acts on consistent state, and there is a single
// rounding point (the output), whose noise the poles amplify by ~150.
#include "atmd_formats.hpp"

namespace atmd_hls {

template <class F>
struct LowpassCoefs {
  typename F::lpf_coef_t b0, b1, b2, a1, a2;
};

template <class F>
struct LowpassState {
  typename F::adc_t x1, x2;
  typename F::lpf_state_t y1, y2;
};

template <class F>
void lowpass_reset(LowpassState<F>& s) {
  s.x1 = s.x2 = 0;
  s.y1 = s.y2 = 0;
}

template <class F>
typename F::lpf_state_t lowpass(const typename F::adc_t& x, const LowpassCoefs<F>& c,
                                LowpassState<F>& s) {
#pragma HLS INLINE
  const ap_fixed<F::adc_t::width + 3, F::adc_t::iwidth + 3> sum = x + 2 * s.x1 + s.x2;  // exact
  const typename F::lpf_state_t y = c.b0 * sum - c.a1 * s.y1 - c.a2 * s.y2;
  s.x2 = s.x1;
  s.x1 = x;
  s.y2 = s.y1;
  s.y1 = y;
  return y;
}

}  // namespace atmd_hls
