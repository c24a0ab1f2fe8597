// SPDX-License-Identifier: Apache-2.0
#pragma once
// Feedback law u = -(g_p p + g_v v') on relative (absorber minus table) or
// absolute (absorber) estimates, p = x' (position feedback) or a_f
// (acceleration feedback) (fixed-point twin of golden_model/controller/
// feedback_law). Products gain (Q8.40) x state (Q10.46) exact, summed, one
// rounding into force_t (Q8.40 DAC FS, sat).
#include "atmd_formats.hpp"

namespace atmd_hls {

template <class F>
struct ChannelEstimates {
  typename F::lpf_state_t a;
  typename F::integ_t v, x;
};

template <class F>
typename F::force_t feedback_law(bool relative, bool position, const typename F::gain_t& gp,
                                 const typename F::gain_t& gv, const ChannelEstimates<F>& t,
                                 const ChannelEstimates<F>& s) {
#pragma HLS INLINE
  typedef typename F::integ_t I;
  // Differences are exact in one more integer bit (saturated back: 512 FS
  // of relative motion is far beyond any physical signal); a_f (Q4.44) fits
  // the integrator format exactly.
  const I sp = position ? s.x : I(s.a);
  const I tp = position ? t.x : I(t.a);
  const I p = relative ? I(sp - tp) : sp;
  const I v = relative ? I(s.v - t.v) : s.v;
  const typename F::force_t u = -(gp * p + gv * v);
  return u;
}

}  // namespace atmd_hls
