// SPDX-License-Identifier: Apache-2.0
#pragma once
// The core's configuration registers, in the core's own units (see
// atmd_formats.hpp). The host computes them from physical values
// (host/pack_config.cpp); each field's comment gives that mapping, with
//   w0 = 2 pi 50 rad/s,  A_fs = accel ADC full scale [m/s^2],
//   F_fs = force at DAC full scale [N],  Cx = A_fs / (w0^2 F_fs).
// A configuration is applied whole: the core copies it at a period boundary
// and computes a new coefficient set from it, like for a new frequency.
#include <stdint.h>

#include "atmd_formats.hpp"
#include "tuner.hpp"

namespace atmd_hls {

template <class F>
struct CoreConfigT {
  typedef typename F::slow_t slow_t;
  bool enable;              // master enable: false holds the output ramped down
  bool position_feedback;   // gamma (true) or alpha (false), with beta
  bool relative;            // x2 - x1 (true) or x2
  bool vcm;                 // current amplifier + coil (true) or ideal force actuator
  bool chain_compensation;  // correct gains for the chain (false: literal law)

  // Boundary and timing
  slow_t theta0;     // w0 Ts [rad] (0.0062832 at 20 us)
  slow_t fs_hz;      // 1 / Ts [Hz]
  slow_t theta_lat;  // w0 t_latency [rad]
  slow_t wac_n;      // AC-coupling corner / 50 Hz
  // Period measurement
  typename F::adc_t ref_hysteresis;  // hysteresis +- [ref FS]
  uint8_t ref_prefilter_shift;       // reference low-pass 2^-shift, 0..12 (0: off)
  uint8_t period_average;            // 1..8 periods
  uint32_t timeout_samples;          // no crossing this long: reference lost
  typename F::period_t period_min;   // shortest accepted period [samples]
  typename F::period_t period_max;   // longest accepted period [samples]
  // Absorber design, normalized
  typename F::freq_t fa_hz;  // passive tuning [Hz]: coefficients until the first estimate
  slow_t k2_n;               // k2 Cx
  slow_t m2_n;               // m2 w0^2 Cx = k2_n (50 / fa)^2
  slow_t fa_inv2;            // 1 / fa^2 [1/Hz^2]
  slow_t beta_poly[4];       // b_i w0 Cx [per Hz^i], unused terms 0
  slow_t beta_center;        // [Hz]
  // Actuator chain
  slow_t amp_dc;  // Kp / (R + Kp)
  slow_t tau_n;   // w0 L / (R + Kp)
  slow_t bemf_n;  // w0 Kf^2 / (R + Kp) Cx
  // Filters
  slow_t hpf_x;                 // 2 pi f_hp Ts (the integrator pole is exp(-hpf_x))
  slow_t lpf_lead_n;            // lead / 50 Hz
  slow_t lpf_lag_n;             // lag 50 Hz
  slow_t lpf_k_min, lpf_k_max;  // tan(pi fc_min Ts), tan(pi fc_max Ts)
  // Control window [Hz] and ramp
  typename F::freq_t window_lo, window_hi, window_edge_tol, window_hysteresis;
  typename F::ramp_t ramp_step;  // Ts / ramp_time (1: no ramp)
  // Stability guard, normalized
  slow_t m1_n, c1_n, k1_n, c2_n;  // m1 w0^2 Cx, c1 w0 Cx, k1 Cx, c2 w0 Cx
  slow_t sigma_n;                 // sigma / w0
  // Output
  typename F::force_t limit;  // command limit [DAC FS] (1 A / (amp gain * V_fs))
  // Sensor monitor [periods]
  uint16_t sensor_stuck_periods;  // a code unchanged this long: stuck, >= 16
  uint16_t sensor_hold_periods;   // fault held after the last faulty period, >= 1
  // The self-tuner (hls/tuner.hpp; its formats and units there, computed by
  // host/tuner_config.hpp). Its own fields are in the register map (version
  // 4; its copies of core fields are the core's: atmd_core.hpp's
  // with_shared_tuner_fields). The RTL core runs it too (rtl/atmd_tuner.sv
  // in rtl/atmd_core.sv, bit-exact).
  // Disabled (all zero), the core computes exactly the design sets.
  TunerConfigT<F> tuner;
};

typedef CoreConfigT<DefaultFormats> CoreConfig;

}  // namespace atmd_hls
