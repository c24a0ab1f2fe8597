// SPDX-License-Identifier: Apache-2.0
#pragma once
// Period measurement of the excitation reference (fixed-point twin of
// golden_model/controller/period_meter).
//
//   ref (Q1.23) --hysteresis arm--> rising crossing between prev < 0 <= r
//     offset = -r / (r - prev) in (-1, 0]      (Q16.32, via reciprocal)
//     period = since + offset - offset_last    (Q16.32 samples)
//     mean of the last N periods (N = 1..8)    (x 1/N, Q1.38 table)
//     fe = fs * (1 / mean)                      (Q8.32 Hz, via reciprocal)
// A period outside [period_min, period_max] restarts the average; no crossing
// for timeout_samples drops validity (reference lost), the last fe is held.
//
// The core acts on the estimate one period late (period_meter_estimate
// before period_meter): the RTL computes a crossing's two divisions and
// three products over the period after it, on one sequential multiplier,
// instead of inside the sample's computation.
#include <stdint.h>

#include "core_config.hpp"
#include "slow_math.hpp"

namespace atmd_hls {

template <class F>
struct PeriodMeterState {
  typedef typename F::period_t period_t;
  bool armed, have_prev, have_crossing;
  typename F::adc_t prev;
  uint32_t since;
  period_t offset_last;
  period_t periods[8];
  uint8_t head, good;
  // Outputs
  typename F::freq_t fe;
  period_t period_avg;
  bool valid, ref_lost, updated, math_error;
};

// What the rest of the core sees of the meter.
template <class F>
struct PeriodEstimateT {
  typename F::freq_t fe;
  typename F::period_t period;
  bool valid, ref_lost, updated, math_error;
};

template <class F>
PeriodEstimateT<F> period_meter_estimate(const PeriodMeterState<F>& s) {
#pragma HLS INLINE
  PeriodEstimateT<F> e;
  e.fe = s.fe;
  e.period = s.period_avg;
  e.valid = s.valid;
  e.ref_lost = s.ref_lost;
  e.updated = s.updated;
  e.math_error = s.math_error;
  return e;
}

template <class F>
void period_meter_reset(PeriodMeterState<F>& s) {
  s.armed = s.have_prev = s.have_crossing = false;
  s.prev = 0;
  s.since = 0;
  s.offset_last = 0;
RESET:
  for (int k = 0; k < 8; ++k) s.periods[k] = 0;
  s.head = s.good = 0;
  s.fe = 0;
  s.period_avg = 0;
  s.valid = false;
  s.ref_lost = true;
  s.updated = false;
  s.math_error = false;
}

namespace pm_detail {
// 1/N for N = 1..8 as ratios (index N - 1).
template <class S>
inline S inverse_count(uint8_t n) {
#pragma HLS INLINE
  return ratio<S>(1, n < 1 ? 1 : (n > 8 ? 8 : n));
}
}  // namespace pm_detail

template <class F>
void period_meter(const typename F::adc_t& r, const CoreConfigT<F>& cfg, PeriodMeterState<F>& s) {
#pragma HLS INLINE
  typedef typename F::period_t period_t;
  typedef typename F::slow_t slow_t;
  // The crossing's division: r - prev can be one LSB (2^-23), so its
  // reciprocal needs 24 integer bits.
  typedef ap_fixed<64, 26, AP_RND, AP_SAT> div_t;
  const uint8_t n_avg =
      cfg.period_average < 1 ? 1 : (cfg.period_average > 8 ? 8 : cfg.period_average);
  s.updated = false;
  if (s.have_crossing && s.since < cfg.timeout_samples) ++s.since;
  if (r < typename F::adc_t(-cfg.ref_hysteresis)) s.armed = true;
  if (s.armed && s.have_prev && s.prev < 0 && r >= 0) {
    s.armed = false;
    bool bad = false;
    const div_t d = div_t(r) - div_t(s.prev);  // > 0
    const div_t inv = reciprocal(d, &bad);
    const period_t offset = -(r * inv);  // -r / (r - prev), in (-1, 0]
    if (s.have_crossing && s.since < cfg.timeout_samples) {
      const period_t period = period_t(s.since) + offset - s.offset_last;
      if (period >= cfg.period_min && period <= cfg.period_max) {
        s.periods[s.head] = period;
        s.head = static_cast<uint8_t>(s.head + 1 >= n_avg ? 0 : s.head + 1);
        if (s.good < n_avg) ++s.good;
      } else {
        s.good = 0;
      }
      if (s.good == n_avg) {
        ap_fixed<52, 20> sum = 0;  // up to 8 periods of < 2^15 samples
      SUM:
        for (int k = 0; k < 8; ++k)
          if (k < n_avg) sum += s.periods[k];
        s.period_avg = sum * pm_detail::inverse_count<slow_t>(n_avg);
        const slow_t inv_p = reciprocal(slow_t(s.period_avg), &bad);
        s.fe = cfg.fs_hz * inv_p;
        s.valid = true;
        s.updated = true;
      }
    }
    s.math_error = s.math_error || bad;
    s.have_crossing = true;
    s.ref_lost = false;
    s.since = 0;
    s.offset_last = offset;
  }
  if (s.have_crossing && s.since >= cfg.timeout_samples) {
    s.have_crossing = false;
    s.good = 0;
    s.valid = false;
    s.ref_lost = true;
  }
  s.prev = r;
  s.have_prev = true;
}

}  // namespace atmd_hls
