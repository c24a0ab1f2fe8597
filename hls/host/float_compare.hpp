#pragma once
// The fixed-point core against the float reference on the same ADC inputs:
// the plant runs in closed loop with the float controller, and the HLS core
// is fed the very same codes every period (its output is compared, not
// applied). The error budget is stated in DAC LSB while control is active.
#include <cstdint>
#include <functional>

#include "sim/loop_setup.hpp"

namespace atmd_hls {

struct CompareStats {
  long periods = 0;
  long active_periods = 0;    // float controller's ramp at 1
  double dac_err_rms = 0;     // [LSB] over active periods
  int dac_err_peak = 0;       // [LSB] over active periods
  int dac_err_peak_any = 0;   // [LSB] over all periods (ramps included)
  double fe_err_peak = 0;     // [Hz] |fe_hls - fe_float| over valid estimates after settling
  long fe_compared = 0;
  long window_mismatch = 0;   // periods where the window decision differs
  long math_errors = 0;       // periods with the core's math_error flag
  long saturations = 0;       // periods with the DAC code saturated (either model)
};

// Runs `seconds` of the loop; fe errors counted from `settle_s` on.
template <class F>
CompareStats compare_with_float_t(const atmd::LoopSetup& setup, double seconds, double settle_s,
                                  const std::function<void(long, long)>& progress);
CompareStats compare_with_float(const atmd::LoopSetup& setup, double seconds, double settle_s = 0.5,
                                const std::function<void(long, long)>& progress = {});

}  // namespace atmd_hls
