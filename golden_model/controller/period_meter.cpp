// SPDX-License-Identifier: Apache-2.0
#include "controller/period_meter.hpp"

#include <cmath>

namespace atmd {

PeriodMeter::PeriodMeter(const ControllerConfig& cfg)
    : hysteresis_(cfg.ref_hysteresis_v),
      p_min_(1.0 / (cfg.f_valid_max_hz * cfg.Ts)),
      p_max_(1.0 / (cfg.f_valid_min_hz * cfg.Ts)),
      Ts_(cfg.Ts),
      n_avg_(cfg.period_average),
      timeout_samples_(std::lround(cfg.ref_timeout_s / cfg.Ts)) {}

void PeriodMeter::retune(const ControllerConfig& cfg) {
  const int old_avg = n_avg_;
  hysteresis_ = cfg.ref_hysteresis_v;
  p_min_ = 1.0 / (cfg.f_valid_max_hz * cfg.Ts);
  p_max_ = 1.0 / (cfg.f_valid_min_hz * cfg.Ts);
  Ts_ = cfg.Ts;
  n_avg_ = cfg.period_average;
  timeout_samples_ = std::lround(cfg.ref_timeout_s / cfg.Ts);
  if (n_avg_ != old_avg) {
    head_ = good_ = 0;
  }
}

void PeriodMeter::reset() {
  armed_ = have_prev_ = have_crossing_ = false;
  prev_ = 0.0;
  since_ = 0;
  offset_last_ = 0.0;
  periods_.fill(0.0);
  head_ = good_ = 0;
  est_ = PeriodEstimate{};
}

PeriodEstimate PeriodMeter::step(double r) {
  est_.updated = false;
  if (have_crossing_ && since_ < timeout_samples_) ++since_;
  if (r < -hysteresis_) armed_ = true;
  if (armed_ && have_prev_ && prev_ < 0.0 && r >= 0.0) {
    armed_ = false;
    // Zero is crossed at (n - 1) + f with f = -prev / (r - prev); relative to
    // this sample n that is f - 1 = -r / (r - prev), in (-1, 0].
    const double offset = -r / (r - prev_);
    if (have_crossing_ && since_ < timeout_samples_) {
      const double period = static_cast<double>(since_) + offset - offset_last_;
      if (period >= p_min_ && period <= p_max_) {
        periods_[static_cast<size_t>(head_)] = period;
        head_ = (head_ + 1) % n_avg_;
        if (good_ < n_avg_) ++good_;
      } else {
        good_ = 0;
      }
      if (good_ == n_avg_) {
        double sum = 0.0;
        for (int k = 0; k < n_avg_; ++k) sum += periods_[static_cast<size_t>(k)];
        est_.period_samples = sum / n_avg_;
        est_.fe_hz = 1.0 / (est_.period_samples * Ts_);
        est_.valid = true;
        est_.updated = true;
      }
    }
    have_crossing_ = true;
    est_.ref_lost = false;
    since_ = 0;
    offset_last_ = offset;
  }
  if (have_crossing_ && since_ >= timeout_samples_) {
    // Reference lost: forget the history, keep the last frequency for display.
    have_crossing_ = false;
    good_ = 0;
    est_.valid = false;
    est_.ref_lost = true;
  }
  prev_ = r;
  have_prev_ = true;
  return est_;
}

}  // namespace atmd
