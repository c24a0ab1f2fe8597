// SPDX-License-Identifier: Apache-2.0
#pragma once
// Control window with hysteresis (fixed-point twin of golden_model/
// controller/control_window): edges count as inside up to edge_tol; once on,
// off only beyond hysteresis, on reference loss, or without stable gains.
// It decides on the measured frequency. window_admits: whether a new
// coefficient set may replace the one in force while the output is on (its
// frequency within the stays-on window); one outside is dropped, so a
// spurious estimate never swaps in gains for a frequency the ramp is leaving.
#include "core_config.hpp"

namespace atmd_hls {

template <class F>
bool control_window(const typename F::freq_t& fe, bool valid, bool feasible,
                    const CoreConfigT<F>& cfg, bool& on) {
#pragma HLS INLINE
  typedef typename F::freq_t Fq;
  if (!valid || !feasible) {
    on = false;
  } else if (on) {
    on = fe >= Fq(cfg.window_lo - cfg.window_hysteresis) &&
         fe <= Fq(cfg.window_hi + cfg.window_hysteresis);
  } else {
    on = fe >= Fq(cfg.window_lo - cfg.window_edge_tol) &&
         fe <= Fq(cfg.window_hi + cfg.window_edge_tol);
  }
  return on;
}

template <class F>
bool window_admits(const typename F::freq_t& fe, const CoreConfigT<F>& cfg) {
#pragma HLS INLINE
  typedef typename F::freq_t Fq;
  return fe >= Fq(cfg.window_lo - cfg.window_hysteresis) &&
         fe <= Fq(cfg.window_hi + cfg.window_hysteresis);
}

}  // namespace atmd_hls
