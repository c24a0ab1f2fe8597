#pragma once
// Control window with hysteresis (fixed-point twin of golden_model/
// controller/control_window): edges count as inside up to edge_tol; once on,
// off only beyond hysteresis, on reference loss, or without stable gains.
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

}  // namespace atmd_hls
