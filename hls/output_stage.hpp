// SPDX-License-Identifier: Apache-2.0
#pragma once
// Output stage (fixed-point twin of golden_model/controller/output_stage):
// command (DAC FS) -> limit -> bumpless ramp -> 16-bit DAC code.
//   ramp (UQ1.31) moves by ramp_step toward 1 (on) or 0 (off) each period
//   i = u_limited * ramp, rounded and saturated to Q1.15: the code.
#include <stdint.h>

#include "core_config.hpp"

namespace atmd_hls {

template <class F>
struct OutputResult {
  typename F::force_t command;  // limited and ramped [DAC FS]
  int16_t dac;
  bool limited, dac_saturated;
};

template <class F>
OutputResult<F> output_stage(const typename F::force_t& u, bool on, const CoreConfigT<F>& cfg,
                             typename F::ramp_t& ramp) {
#pragma HLS INLINE
  typedef typename F::force_t Fo;
  typedef typename F::ramp_t R;
  if (on) {
    ramp = (ramp + cfg.ramp_step >= R(1)) ? R(1) : R(ramp + cfg.ramp_step);
  } else {
    ramp = (ramp <= cfg.ramp_step) ? R(0) : R(ramp - cfg.ramp_step);
  }
  OutputResult<F> r;
  Fo c = u;
  r.limited = false;
  if (c > cfg.limit) {
    c = cfg.limit;
    r.limited = true;
  } else if (c < Fo(-cfg.limit)) {
    c = Fo(-cfg.limit);
    r.limited = true;
  }
  r.command = c * ramp;
  const ap_fixed<24, 9, AP_RND, AP_SAT> code_wide = r.command;  // Q9.15: detects saturation
  const ap_fixed<16, 1, AP_RND, AP_SAT> code = r.command;
  // Beyond +-1 FS. +1 FS (1 A at the default limit) is code 32768, one more
  // than the range: that one-LSB asymmetry is not counted, limited or not.
  r.dac_saturated = code_wide > ap_fixed<24, 9>(1) || code_wide < ap_fixed<24, 9>(-1);
  r.dac = static_cast<int16_t>(atmd_raw(code));
  return r;
}

}  // namespace atmd_hls
