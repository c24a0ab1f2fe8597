// SPDX-License-Identifier: Apache-2.0
#pragma once
// The fixed-point core against the float reference on the same ADC inputs:
// the plant runs in closed loop with the float controller, and the HLS core
// is fed the very same codes every period (its output is compared, not
// applied). The error budget is stated in DAC LSB while control is active.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <memory>

#include "host/hls_controller_port.hpp"
#include "sim/closed_loop.hpp"
#include "sim/loop_setup.hpp"

namespace atmd_hls {

struct CompareStats {
  long periods = 0;
  long active_periods = 0;   // float controller's ramp at 1
  double dac_err_rms = 0;    // [LSB] over active periods
  int dac_err_peak = 0;      // [LSB] over active periods
  int dac_err_peak_any = 0;  // [LSB] over all periods (ramps included)
  double fe_err_peak = 0;    // [Hz] |fe_hls - fe_float| over valid estimates after settling
  long fe_compared = 0;
  long window_mismatch = 0;  // periods where the window decision differs
  long math_errors = 0;      // periods with the core's math_error flag
  long saturations = 0;      // periods with the DAC code saturated (either model)
};

// Runs `seconds` of the loop; fe errors counted from `settle_s` on.
template <class F>
CompareStats compare_with_float_t(const atmd::LoopSetup& setup, double seconds, double settle_s,
                                  const std::function<void(long, long)>& progress) {
  atmd::ClosedLoop loop(setup, std::make_unique<atmd::FloatControllerPort>(setup.controller));
  HlsControllerPortT<F> hls(setup.controller);
  CompareStats st;
  const long n = std::lround(seconds / setup.controller.Ts);
  const long settle = std::lround(settle_s / setup.controller.Ts);
  double sum2 = 0;
  for (long k = 0; k < n; ++k) {
    const atmd::LoopSample& x = loop.step();
    const atmd::ControllerOutputs h = hls.step(x.in);
    const int err = h.dac_code - x.out.dac_code;
    st.dac_err_peak_any = std::max(st.dac_err_peak_any, std::abs(err));
    if (x.out.trace.out.ramp >= 1.0) {
      ++st.active_periods;
      sum2 += static_cast<double>(err) * err;
      st.dac_err_peak = std::max(st.dac_err_peak, std::abs(err));
    }
    if (k >= settle && x.out.trace.fe_valid && h.trace.fe_valid) {
      st.fe_err_peak = std::max(st.fe_err_peak, std::abs(h.trace.fe_hz - x.out.trace.fe_hz));
      ++st.fe_compared;
    }
    if (h.trace.window_on != x.out.trace.window_on) ++st.window_mismatch;
    if (hls.status().math_error) ++st.math_errors;
    if (hls.status().dac_saturated || x.out.trace.out.dac_saturated) ++st.saturations;
    if (progress && (k & 0xFFFF) == 0) progress(k, n);
  }
  st.periods = n;
  st.dac_err_rms = st.active_periods ? std::sqrt(sum2 / static_cast<double>(st.active_periods)) : 0;
  return st;
}

CompareStats compare_with_float(const atmd::LoopSetup& setup, double seconds, double settle_s = 0.5,
                                const std::function<void(long, long)>& progress = {});

}  // namespace atmd_hls
