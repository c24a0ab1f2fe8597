// SPDX-License-Identifier: Apache-2.0
#pragma once
// Low-pass on the reference ahead of the period meter (fixed-point twin of
// golden_model/controller/reference_prefilter): two one-pole stages whose
// gain 2^-shift is an arithmetic shift, so no multiplier.
//
//   x (Q1.23) -> <<16 -> Q1.39
//   d1 = x - y1            Q2.39, exact (41 bits)
//   y1 = y1 + (d1 >> s)    Q1.39, the shift truncates (floor), saturated
//   d2 = y1 - y2, y2 = y2 + (d2 >> s)          the same, from the new y1
//   out = y2 truncated to Q1.23 (what the period meter takes)
// Range: each stage moves its state a fraction 2^-s <= 1 toward the input,
// so it stays within the input's [-1, 1); the saturation only guards that.
// 16 bits below the ADC's LSB keep the floor bias (< 2^-39 per step) and the
// truncation dead band far under a code. shift 0: out = x, bit for bit.
#include <stdint.h>

#include "core_config.hpp"

namespace atmd_hls {

struct ReferencePrefilterState {
  typedef ap_fixed<40, 1, AP_TRN, AP_SAT> state_t;  // Q1.39
  state_t y1, y2;
};

inline void reference_prefilter_reset(ReferencePrefilterState& s) {
  s.y1 = 0;
  s.y2 = 0;
}

template <class F>
typename F::adc_t reference_prefilter(const typename F::adc_t& x, uint8_t shift,
                                      ReferencePrefilterState& s) {
#pragma HLS INLINE
  typedef ap_fixed<41, 2> diff_t;  // Q2.39: the exact difference of two Q1.39
  const int sh = shift > 12 ? 12 : shift;
  const diff_t d1 = diff_t(x) - diff_t(s.y1);
  s.y1 = s.y1 + (d1 >> sh);
  const diff_t d2 = diff_t(s.y1) - diff_t(s.y2);
  s.y2 = s.y2 + (d2 >> sh);
  const ap_fixed<24, 1, AP_TRN, AP_SAT> out = s.y2;
  return typename F::adc_t(out);
}

}  // namespace atmd_hls
