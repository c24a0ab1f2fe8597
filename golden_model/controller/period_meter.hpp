// SPDX-License-Identifier: Apache-2.0
#pragma once
// Period measurement of the excitation reference (float reference of
// hls/period_meter).
//
// A rising zero crossing counts only after the signal has been below
// -hysteresis since the last one (noise near zero cannot double-count). Its
// instant is interpolated linearly between the two samples that straddle zero:
// a sine is straight at its zero crossing (its curvature is zero there), so the
// interpolation error is third order, ~(w Ts)^3 / 6 of a sample. Periods are
// kept as durations (samples since the last crossing plus the two fractional
// offsets), so no timestamp grows without bound. The estimate is the mean of
// the last `period_average` periods, updated at every crossing; any single
// period outside [1/f_valid_max, 1/f_valid_min] or a gap longer than the
// timeout drops validity until `period_average` good periods follow.
#include <array>

#include "controller/controller_config.hpp"

namespace atmd {

struct PeriodEstimate {
  double fe_hz = 0.0;           // measured frequency (last valid value held when invalid)
  double period_samples = 0.0;  // averaged period in control periods
  bool valid = false;           // fe_hz is a current measurement
  bool ref_lost = true;         // no crossing within the timeout (or none yet)
  bool updated = false;         // a new estimate arrived this sample
};

class PeriodMeter {
 public:
  static constexpr int kMaxAverage = 8;
  explicit PeriodMeter(const ControllerConfig& cfg);
  PeriodEstimate step(double ref_volts);
  void reset();
  // New limits/hysteresis/averaging; the measurement in progress carries on
  // (a changed averaging length restarts the average).
  void retune(const ControllerConfig& cfg);
  [[nodiscard]] const PeriodEstimate& estimate() const { return est_; }

 private:
  double hysteresis_, p_min_, p_max_, Ts_;
  int n_avg_;
  long timeout_samples_;

  bool armed_ = false;
  bool have_prev_ = false;
  bool have_crossing_ = false;
  double prev_ = 0.0;
  long since_ = 0;            // samples since the sample that saw the last crossing
  double offset_last_ = 0.0;  // crossing instant relative to that sample, in (-1, 0]
  std::array<double, kMaxAverage> periods_{};
  int head_ = 0, good_ = 0;
  PeriodEstimate est_;
};

}  // namespace atmd
