// SPDX-License-Identifier: Apache-2.0
#pragma once
// Host side (C++20, not synthesized): the register image for the HLS core from
// the float controller's configuration, every physical value folded into the
// core's units (hls/core_config.hpp). This is what a driver writes over
// AXI4-Lite; the testbenches use it so the float and fixed-point chains run
// the very same configuration.
#include <cmath>
#include <numbers>

#include "atmd_core.hpp"
#include "controller/coefficients.hpp"
#include "controller/controller_config.hpp"
#include "controller/sensor_monitor.hpp"
#include "core_config.hpp"
#include "io/errors.hpp"

namespace atmd_hls {

struct PackedUnits {
  double A_fs;  // accelerometer ADC full scale [m/s^2]
  double F_fs;  // force at DAC full scale [N]
  double Cx;    // A_fs / (w0^2 F_fs)
};

PackedUnits packed_units(const atmd::ControllerConfig& c);
namespace pack_detail {
constexpr double kW0 = 2.0 * std::numbers::pi * 50.0;
}

// Throws atmd::InputError if a value cannot be represented (e.g. a timeout
// beyond the period format). Templated on the formats for the word-length study.
template <class F>
CoreConfigT<F> pack_config(const atmd::ControllerConfig& c, bool enable = true) {
  c.validate();
  if (c.accel_adc_bits != 24 || c.ref_adc_bits != 24 || c.dac_bits != 16)
    throw atmd::InputError("controller: the HLS core is built for 24-bit ADCs and a 16-bit DAC");
  // The self-tuner exists in the float model only so far: refusing it beats
  // a fixed-point run that silently differs from its float reference.
  if (c.tuner_enable)
    throw atmd::InputError(
        "controller.tuner_enable: the self-tuner is not in the fixed-point core yet (float only)");
  const PackedUnits u = packed_units(c);
  typedef typename F::slow_t S;
  CoreConfigT<F> r{};
  r.enable = enable;
  r.position_feedback = c.feedback == atmd::Feedback::Position;
  r.relative = c.measurement == atmd::Measurement::Relative;
  r.vcm = c.actuator == atmd::Actuator::VcmCurrentAmplifier;
  r.chain_compensation = c.chain_compensation;
  r.theta0 = pack_detail::kW0 * c.Ts;
  r.fs_hz = 1.0 / c.Ts;
  r.theta_lat = pack_detail::kW0 * c.output_latency_s;
  r.wac_n = c.accel_ac_corner_hz / 50.0;
  r.ref_hysteresis = c.ref_hysteresis_v / c.ref_adc_full_scale_v;
  r.ref_prefilter_shift = static_cast<uint8_t>(c.ref_prefilter_shift);
  r.period_average = static_cast<uint8_t>(c.period_average);
  const double timeout = std::round(c.ref_timeout_s / c.Ts);
  if (timeout >= 32768) throw atmd::InputError("controller.ref_timeout_s: at most 32767 periods");
  r.timeout_samples = static_cast<uint32_t>(timeout);
  r.period_min = 1.0 / (c.f_valid_max_hz * c.Ts);
  r.period_max = std::min(1.0 / (c.f_valid_min_hz * c.Ts), 32767.0);
  r.fa_hz = c.fa_hz;
  r.k2_n = c.k2 * u.Cx;
  r.m2_n = c.m2() * pack_detail::kW0 * pack_detail::kW0 * u.Cx;
  r.fa_inv2 = 1.0 / (c.fa_hz * c.fa_hz);
  for (int i = 0; i < 4; ++i)
    r.beta_poly[i] = i < static_cast<int>(c.beta_poly.size())
                         ? S(c.beta_poly[static_cast<size_t>(i)] * pack_detail::kW0 * u.Cx)
                         : S(0);
  r.beta_center = c.beta_poly_center_hz;
  const double RK = c.coil_R + c.amp_Kp;
  r.amp_dc = c.amp_Kp / RK;
  r.tau_n = pack_detail::kW0 * c.coil_L / RK;
  r.bemf_n = pack_detail::kW0 * c.Kf * c.Kf / RK * u.Cx;
  r.hpf_x = 2.0 * std::numbers::pi * c.hpf_hz * c.Ts;
  const atmd::LowpassRule rule = atmd::lowpass_rule(c);
  r.lpf_lead_n = rule.lead / 50.0;
  r.lpf_lag_n = rule.lag * 50.0;
  r.lpf_k_min = std::tan(std::numbers::pi * c.lpf_fc_min_hz * c.Ts);
  r.lpf_k_max = std::tan(std::numbers::pi * c.lpf_fc_max_hz * c.Ts);
  r.window_lo = c.window_lo_hz;
  r.window_hi = c.window_hi_hz;
  r.window_edge_tol = c.window_edge_tol_hz;
  r.window_hysteresis = c.window_hysteresis_hz;
  r.ramp_step = c.ramp_time_s > 0 ? c.Ts / c.ramp_time_s : 1.0;
  r.m1_n = c.guard_m1 * pack_detail::kW0 * pack_detail::kW0 * u.Cx;
  r.c1_n = c.guard_c1 * pack_detail::kW0 * u.Cx;
  r.k1_n = c.guard_k1 * u.Cx;
  r.c2_n = c.guard_c2 * pack_detail::kW0 * u.Cx;
  r.sigma_n = c.guard_sigma / pack_detail::kW0;
  const double limit = c.actuator == atmd::Actuator::VcmCurrentAmplifier
                           ? c.i_limit_a / (c.amp_gain_a_per_v * c.dac_full_scale_v)
                           : c.force_limit_n / (c.ideal_force_n_per_v * c.dac_full_scale_v);
  r.limit = limit;
  r.sensor_stuck_periods = static_cast<uint16_t>(atmd::sensor_stuck_periods(c));
  r.sensor_hold_periods = static_cast<uint16_t>(atmd::sensor_hold_periods(c));
  if (!config_valid(r)) throw atmd::InputError("controller: values out of the HLS core's ranges");
  return r;
}

}  // namespace atmd_hls
