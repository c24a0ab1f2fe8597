// SPDX-License-Identifier: Apache-2.0
#pragma once
// Host side (C++20, not synthesized): the fixed-point tuner's configuration
// (hls/tuner.hpp) from the float controller's, every physical value in the
// core's units with the same scales as the core itself (pack_config.hpp and
// driver/src/atmd_units.c): stiffness [N/m] Cx, beta [Ns/m] w0 Cx,
// accelerations in accelerometer full scale A_fs. Also the conversion of
// the float tuner's inputs into the core's formats (replay tests).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "atmd_units.h"
#include "controller/controller_config.hpp"
#include "controller/tuner.hpp"
#include "host/pack_config.hpp"
#include "host/physical_config.hpp"
#include "io/errors.hpp"
#include "tuner.hpp"

namespace atmd_hls {

// The physical scales of the core's units.
struct TunerUnits {
  double A_fs;       // acceleration at the accelerometer ADC's full scale [m/s^2]
  double stiffness;  // Cx: core stiffness units per N/m
  double beta;       // w0 Cx: core beta units per Ns/m
};

inline TunerUnits tuner_units(const atmd::ControllerConfig& c) {
  const atmd_physical_config p = physical_config(c, true);
  const atmd_scales s = atmd_scales_of(&p);
  return {s.A_fs, s.Cx, ATMD_W0 * s.Cx};
}

// Throws atmd::InputError where the configuration exceeds the block's static
// bounds (bins, lock-in length, period length) or the core's formats. `core`
// is the core's own packing of c (pack_config.hpp calls this with it): the
// values the tuner shares with the engine are the core's bits.
template <class F>
TunerConfigT<F> pack_tuner_config(const atmd::ControllerConfig& c, const CoreConfigT<F>& core) {
  c.validate();
  typedef typename F::slow_t S;
  typedef typename F::freq_t Fq;
  if (c.tuner_max_periods > kTunerMaxPeriods)
    throw atmd::InputError("controller.tuner_max_periods: the fixed-point tuner allows at most " +
                           std::to_string(kTunerMaxPeriods));
  const double lowest = c.window_lo_hz - c.window_edge_tol_hz;
  if (!(lowest > 0.0) ||
      std::lround(1.0 / (lowest * c.Ts)) > static_cast<long>(kTunerMaxPeriodSamples))
    throw atmd::InputError("controller.window_lo_hz: an excitation period longer than " +
                           std::to_string(kTunerMaxPeriodSamples) + " samples");
  if (c.Ts * std::ldexp(1.0, kPhaseBits) >= std::ldexp(1.0, 34))
    throw atmd::InputError("controller.Ts: beyond the tuner's phase-rate format");
  // The values in the core's units: the C conversion shared with the driver
  // (driver/src/atmd_units.c), asked with the tuner on so that a replay of
  // a tuner-off configuration still gets them.
  atmd_physical_config p = physical_config(c, true);
  p.tuner_enable = 1;
  atmd_core_values v{};
  atmd_units_error err{};
  if (atmd_core_values_from_physical(&p, &v, &err) != 0)
    throw atmd::InputError(std::string("controller.") + err.field + ": " + err.message);
  // The float tuner's bin count over the window, as the C conversion finds it.
  if (v.tuner_bins > kTunerMaxBins)
    throw atmd::InputError("controller.tuner_bin_hz: more than " + std::to_string(kTunerMaxBins) +
                           " bins over the window");
  TunerConfigT<F> t{};
  t.enable = c.tuner_enable;
  t.relative = core.relative;
  t.phase_rate = TunerFormats::phase_rate_t(v.tuner_phase_rate);
  t.fs_hz = core.fs_hz;
  t.window_lo = core.window_lo;
  t.window_hi = core.window_hi;
  t.window_edge_tol = core.window_edge_tol;
  t.quarter_bin = Fq(v.tuner_quarter_bin);
  t.inv_bin = S(v.tuner_inv_bin);
  t.bins = static_cast<uint16_t>(v.tuner_bins);
  t.periods = static_cast<uint16_t>(v.tuner_periods);
  t.max_periods = static_cast<uint16_t>(v.tuner_max_periods);
  t.settle_periods = static_cast<uint16_t>(v.tuner_settle_periods);
  t.holdoff_samples = static_cast<uint32_t>(v.tuner_holdoff_samples);
  t.step = S(v.tuner_step);
  t.noise_c2 = S(v.tuner_noise_c2);
  t.shrink_ratio = S(v.tuner_shrink_ratio);
  t.max_step = S(v.tuner_max_step);
  t.max_s = S(v.tuner_max_s);
  t.max_b = S(v.tuner_max_b);
  t.reflex_beta = S(v.tuner_reflex_beta);
  t.growth = TunerFormats::growth_t(v.tuner_growth);
  t.k2_n = core.k2_n;
  t.m2_n = core.m2_n;
  t.c2_n = core.c2_n;
  t.slew_step = S(v.tuner_slew_step);
  if (c.tuner_enable && !(t.slew_step > 0))
    throw atmd::InputError("controller.tuner_slew_rel_per_s: below the core's resolution");
  return t;
}

// The same from the float configuration alone (the tuner's own tests).
template <class F>
TunerConfigT<F> pack_tuner_config(const atmd::ControllerConfig& c) {
  atmd::ControllerConfig core_cfg = c;
  core_cfg.tuner_enable = false;
  return pack_tuner_config<F>(c, pack_config<F>(core_cfg));
}

// The float tuner's inputs in the core's formats.
template <class F>
TunerSampleT<F> tuner_sample(const atmd::TunerInputs& in, const TunerUnits& u) {
  TunerSampleT<F> s;
  s.table_a = typename F::lpf_state_t(in.table_a / u.A_fs);
  s.absorber_a = typename F::lpf_state_t(in.absorber_a / u.A_fs);
  s.fe = typename F::freq_t(in.fe_hz);
  s.engaged = in.engaged;
  s.limited = in.limited;
  s.beta_clamped = in.beta_clamped;
  return s;
}

// The same inputs as the float tuner sees them once quantized: what both
// tuners of a replay are fed.
template <class F>
atmd::TunerInputs quantized_inputs(const atmd::TunerInputs& in, const TunerUnits& u) {
  const TunerSampleT<F> s = tuner_sample<F>(in, u);
  atmd::TunerInputs q = in;
  q.table_a = s.table_a.to_double() * u.A_fs;
  q.absorber_a = s.absorber_a.to_double() * u.A_fs;
  q.fe_hz = s.fe.to_double();
  return q;
}

}  // namespace atmd_hls
