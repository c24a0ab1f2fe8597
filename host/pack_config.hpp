// SPDX-License-Identifier: Apache-2.0
#pragma once
// Host side (C++20, not synthesized): the register image for the HLS core from
// the float controller's configuration, every physical value folded into the
// core's units (hls/core_config.hpp). This is what a driver writes over
// AXI4-Lite; the testbenches use it so the float and fixed-point chains run
// the very same configuration.
#include <string>

#include "atmd_core.hpp"
#include "atmd_units.h"
#include "controller/coefficients.hpp"
#include "controller/controller_config.hpp"
#include "controller/sensor_monitor.hpp"
#include "core_config.hpp"
#include "host/physical_config.hpp"
#include "io/errors.hpp"

namespace atmd_hls {

// host/tuner_config.hpp (included at the end of this file): the tuner's
// configuration from the float one and the core's packing of it.
template <class F>
TunerConfigT<F> pack_tuner_config(const atmd::ControllerConfig& c, const CoreConfigT<F>& core);

// Throws atmd::InputError if a value cannot be represented (e.g. a timeout
// beyond the period format). Templated on the formats for the word-length study.
template <class F>
CoreConfigT<F> pack_config(const atmd::ControllerConfig& c, bool enable = true) {
  c.validate();
  if (c.accel_adc_bits != 24 || c.ref_adc_bits != 24 || c.dac_bits != 16)
    throw atmd::InputError("controller: the HLS core is built for 24-bit ADCs and a 16-bit DAC");
  // The one conversion to the core's units, shared with the C driver.
  atmd_core_values v;
  atmd_units_error err{};
  const atmd_physical_config p = physical_config(c, enable);
  if (atmd_core_values_from_physical(&p, &v, &err) != 0)
    throw atmd::InputError(std::string("controller.") + err.field + ": " + err.message);
  typedef typename F::slow_t S;
  CoreConfigT<F> r{};
  r.enable = v.enable != 0;
  r.position_feedback = v.position_feedback != 0;
  r.relative = v.relative != 0;
  r.vcm = v.vcm != 0;
  r.chain_compensation = v.chain_compensation != 0;
  r.theta0 = v.theta0;
  r.fs_hz = v.fs_hz;
  r.theta_lat = v.theta_lat;
  r.wac_n = v.wac_n;
  r.ref_hysteresis = v.ref_hysteresis;
  r.ref_prefilter_shift = static_cast<uint8_t>(v.ref_prefilter_shift);
  r.period_average = static_cast<uint8_t>(v.period_average);
  r.timeout_samples = static_cast<uint32_t>(v.timeout_samples);
  r.period_min = v.period_min;
  r.period_max = v.period_max;
  r.fa_hz = v.fa_hz;
  r.k2_n = v.k2_n;
  r.m2_n = v.m2_n;
  r.fa_inv2 = v.fa_inv2;
  r.beta_poly[0] = S(v.beta_poly0);
  r.beta_poly[1] = S(v.beta_poly1);
  r.beta_poly[2] = S(v.beta_poly2);
  r.beta_poly[3] = S(v.beta_poly3);
  r.beta_center = v.beta_center;
  r.amp_dc = v.amp_dc;
  r.tau_n = v.tau_n;
  r.bemf_n = v.bemf_n;
  r.hpf_x = v.hpf_x;
  r.lpf_lead_n = v.lpf_lead_n;
  r.lpf_lag_n = v.lpf_lag_n;
  r.lpf_k_min = v.lpf_k_min;
  r.lpf_k_max = v.lpf_k_max;
  r.window_lo = v.window_lo;
  r.window_hi = v.window_hi;
  r.window_edge_tol = v.window_edge_tol;
  r.window_hysteresis = v.window_hysteresis;
  r.ramp_step = v.ramp_step;
  r.m1_n = v.m1_n;
  r.c1_n = v.c1_n;
  r.k1_n = v.k1_n;
  r.c2_n = v.c2_n;
  r.sigma_n = v.sigma_n;
  r.limit = v.limit;
  r.sensor_stuck_periods = static_cast<uint16_t>(v.sensor_stuck_periods);
  r.sensor_hold_periods = static_cast<uint16_t>(v.sensor_hold_periods);
  if (!config_valid(r)) throw atmd::InputError("controller: values out of the HLS core's ranges");
  // The self-tuner (hls/tuner.hpp) runs in the HLS core; off, its fields stay
  // zero and the core computes the design sets bit for bit (the RTL core's
  // tuner too: rtl/atmd_core.sv).
  r.tuner = TunerConfigT<F>();
  if (c.tuner_enable) {
    r.tuner = pack_tuner_config<F>(c, r);
    if (!config_valid(r))
      throw atmd::InputError("controller: tuner values out of the HLS core's ranges");
  }
  return r;
}

}  // namespace atmd_hls

// pack_tuner_config's definition (that header includes this one first).
#include "host/tuner_config.hpp"
