#pragma once
// Feedback law u = -(g_x x' + g_v v' + g_a a_f) on relative (absorber minus
// table) or absolute (absorber) estimates (fixed-point twin of
// golden_model/controller/feedback_law). Products gain (Q8.40) x state
// (Q10.46) exact, summed, one rounding into force_t (Q8.40 DAC FS, sat).
#include "atmd_formats.hpp"

namespace atmd_hls {

template <class F>
struct ChannelEstimates {
  typename F::lpf_state_t a;
  typename F::integ_t v, x;
};

template <class F>
typename F::force_t feedback_law(bool relative, const typename F::gain_t& gx,
                                 const typename F::gain_t& gv, const typename F::gain_t& ga,
                                 const ChannelEstimates<F>& t, const ChannelEstimates<F>& s) {
#pragma HLS INLINE
  typedef typename F::integ_t I;
  // Differences are exact in one more integer bit (saturated back: 512 FS
  // of relative motion is far beyond any physical signal).
  const I x = relative ? I(s.x - t.x) : s.x;
  const I v = relative ? I(s.v - t.v) : s.v;
  const typename F::lpf_state_t a = relative ? typename F::lpf_state_t(s.a - t.a) : s.a;
  const typename F::force_t u = -(gx * x + gv * v + ga * a);
  return u;
}

}  // namespace atmd_hls
