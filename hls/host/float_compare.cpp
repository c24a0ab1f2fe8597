#include "host/float_compare.hpp"

#include <cmath>
#include <cstdlib>

#include "host/hls_controller_port.hpp"
#include "sim/closed_loop.hpp"

namespace atmd_hls {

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
    if (hls.outputs().math_error) ++st.math_errors;
    if (hls.outputs().dac_saturated || x.out.trace.out.dac_saturated) ++st.saturations;
    if (progress && (k & 0xFFFF) == 0) progress(k, n);
  }
  st.periods = n;
  st.dac_err_rms = st.active_periods ? std::sqrt(sum2 / static_cast<double>(st.active_periods)) : 0;
  return st;
}

CompareStats compare_with_float(const atmd::LoopSetup& setup, double seconds, double settle_s,
                                const std::function<void(long, long)>& progress) {
  return compare_with_float_t<DefaultFormats>(setup, seconds, settle_s, progress);
}

}  // namespace atmd_hls
