// SPDX-License-Identifier: Apache-2.0
#pragma once
// The HLS core: one call per 20 us control period (fixed-point twin of
// golden_model/controller/controller). ADC codes in, DAC code out, every
// intermediate on the trace.
//
//   in.accel_* (24 bit) -> lowpass -> integrate -> integrate   per channel
//   in.accel_* -> sensor_monitor (clip, stuck) -> fault closes the window
//   in.reference -> reference_prefilter -> period_meter -> fe (a period
//            late: period_meter.hpp) --+
//            slow path on each new fe or config: the coefficient engine
//            (coefficient_engine.hpp) runs the program of coefficients,
//            chain_model, stability_guard, scheduler -> pending set, swapped
//            in whole kCoefficientLatency periods later (the RTL engine's
//            budget). After a reset the safe set (zero gains, window off) is
//            in force until the first computed set lands.
//   feedback_law -> output_stage (limit, window ramp) -> dac (16 bit)
#include <stdint.h>

#include "coefficient_engine.hpp"
#include "coefficients.hpp"
#include "config_rules.hpp"
#include "control_window.hpp"
#include "core_config.hpp"
#include "feedback_law.hpp"
#include "integrator.hpp"
#include "lowpass.hpp"
#include "output_stage.hpp"
#include "period_meter.hpp"
#include "reference_prefilter.hpp"
#include "scheduler.hpp"
#include "sensor_monitor.hpp"

namespace atmd_hls {

// Periods from a request to its coefficient set, as the float model: the
// engine's worst run (tests/hls_coefficient_engine_test.cpp) in
// kEngineMaxCycles = 12 x 750 clocks.
const int kCoefficientLatency = 12;
static_assert(kEngineMaxCycles == kCoefficientLatency * 750,
              "the engine's budget: the latency's periods at the shortest strobe spacing");

struct CoreInputs {
  int32_t accel_table;  // 24-bit ADC codes (sign-extended)
  int32_t accel_absorber;
  int32_t reference;
  bool config_write;  // latch `config` this period
};

template <class F>
struct CoreTraceT {
  typename F::freq_t fe;
  typename F::period_t period;
  bool fe_valid, ref_lost;
  ChannelEstimates<F> table, absorber;
  // Of the set in force this period: design and realized gains.
  typename F::slow_t gamma_n, alpha_n, beta_n;
  typename F::gain_t g_p, g_v;
  typename F::force_t force_cmd;  // feedback law output [DAC FS]
  typename F::force_t command;    // after limit and ramp: i_ref [DAC FS]
  typename F::ramp_t ramp;
  bool window_on;
};

// The sample port: what the DAC gets every period.
struct CoreOutputs {
  int16_t dac;
  bool active;  // ramp > 0
};

// Status, read over the AXI4-Lite bundle with the configuration.
struct CoreStatus {
  bool limited;  // current limit clipped the command
  bool dac_saturated;
  bool adc_clip;      // an accelerometer code on a rail
  bool sensor_stuck;  // an accelerometer code unchanged for sensor_stuck_periods
  bool sensor_fault;  // clip or stuck, or held after one: window closed
  bool ref_lost;
  bool fe_valid;
  bool config_rejected;  // the last config write was invalid and not applied
  bool math_error;       // the slow path saturated (flagged, never garbage)
};

template <class F>
struct CoreStateT {
  CoreConfigT<F> cfg;  // the configuration in force
  ReferencePrefilterState prefilter;
  PeriodMeterState<F> meter;
  SensorMonitorState sensors;
  LowpassState<F> lpf[2];
  typename F::integ_t vel[2], pos[2];
  bool window_on;
  typename F::ramp_t ramp;
  CoefficientSet<F> active, pending;
  int countdown;
  bool config_rejected;
};

typedef CoreStateT<DefaultFormats> CoreState;
typedef CoreTraceT<DefaultFormats> CoreTrace;

// The slow path as structured code: the specification the engine's program
// is written from (tests require the same bits from both).
template <class F>
CoefficientSet<F> compute_coefficients_structured(const typename F::freq_t& fe,
                                                  const GainCorrectionT<F>& corr,
                                                  const CoreConfigT<F>& cfg) {
  typedef typename F::slow_t S;
  bool bad = false;
  CoefficientSet<F> s;
  s.fe = fe;
  const S w_n = S(fe) * ratio<S>(1, 50);
  const LowpassDesign<F> lp = design_lowpass(w_n, cfg, &bad);
  s.K = lp.K;
  s.lpf = lp.c;
  const S pole = exp_neg_small(cfg.hpf_x);
  s.pole = pole;
  s.gain = cfg.theta0;
  s.gains = schedule_gains(fe, w_n, s.lpf, S(s.pole), cfg, corr, &bad);
  s.math_error = bad;
  return s;
}
template <class F>
CoefficientSet<F> compute_coefficients_structured(const typename F::freq_t& fe,
                                                  const CoreConfigT<F>& cfg) {
  return compute_coefficients_structured<F>(fe, no_correction<F>(), cfg);
}

template <class F>
CoefficientSet<F> compute_coefficients(const typename F::freq_t& fe, const CoreConfigT<F>& cfg) {
#pragma HLS INLINE
  return run_coefficient_engine<F>(fe, cfg);
}

template <class F>
void core_reset(const CoreConfigT<F>& cfg, CoreStateT<F>& st) {
  st.cfg = cfg;
  reference_prefilter_reset(st.prefilter);
  period_meter_reset(st.meter);
  sensor_monitor_reset(st.sensors);
  for (int k = 0; k < 2; ++k) {
    lowpass_reset(st.lpf[k]);
    st.vel[k] = 0;
    st.pos[k] = 0;
  }
  st.window_on = false;
  st.ramp = 0;
  st.active = safe_coefficients<F>(cfg.fa_hz);
  st.pending = compute_coefficients(cfg.fa_hz, cfg);
  st.countdown = kCoefficientLatency;
  st.config_rejected = false;
}

template <class F>
void core_step(const CoreInputs& in, const CoreConfigT<F>& cfg_in, CoreOutputs& out,
               CoreStatus& status, CoreTraceT<F>& tr, CoreStateT<F>& st) {
#pragma HLS INLINE
  typedef typename F::adc_t A;
  const CoreConfigT<F>& cfg = st.cfg;
  // Swap at the period boundary, before any sample of this period is used;
  // while the output is on, only a set for a frequency inside the window.
  if (st.countdown > 0 && --st.countdown == 0 &&
      (st.ramp == 0 || window_admits<F>(st.pending.fe, cfg)))
    st.active = st.pending;

  const A a1 = atmd_from_raw<A>(in.accel_table);
  const A a2 = atmd_from_raw<A>(in.accel_absorber);
  const A r = atmd_from_raw<A>(in.reference);
  const SensorStatusT sensor = sensor_monitor<F>(
      static_cast<int32_t>(atmd_raw(a1)), static_cast<int32_t>(atmd_raw(a2)), cfg, st.sensors);
  status.adc_clip = sensor.clip;
  status.sensor_stuck = sensor.stuck;
  status.sensor_fault = sensor.fault;

  const CoefficientSet<F>& c = st.active;
CHANNELS:
  for (int ch = 0; ch < 2; ++ch) {
    ChannelEstimates<F>& e = ch == 0 ? tr.table : tr.absorber;
    e.a = lowpass(ch == 0 ? a1 : a2, c.lpf, st.lpf[ch]);
    e.v = integrate<F>(e.a, c.pole, c.gain, st.vel[ch]);
    e.x = integrate<F>(e.v, c.pole, c.gain, st.pos[ch]);
  }

  // The estimate as of the last period (period_meter.hpp: the RTL's meter
  // takes a period for a crossing's arithmetic), then this sample's step.
  const PeriodEstimateT<F> est = period_meter_estimate(st.meter);
  period_meter(reference_prefilter<F>(r, cfg.ref_prefilter_shift, st.prefilter), cfg, st.meter);
  if (est.updated) {
    st.pending = compute_coefficients(est.fe, cfg);
    st.countdown = kCoefficientLatency;
  }
  tr.fe = est.fe;
  tr.period = est.period;
  tr.fe_valid = est.valid;
  tr.ref_lost = est.ref_lost;
  tr.gamma_n = c.gains.gamma_n;
  tr.alpha_n = c.gains.alpha_n;
  tr.beta_n = c.gains.beta_n;
  tr.g_p = c.gains.g_p;
  tr.g_v = c.gains.g_v;

  const bool on = control_window(est.fe, est.valid, c.gains.feasible && cfg.enable && !sensor.fault,
                                 cfg, st.window_on);
  tr.window_on = on;
  tr.force_cmd = feedback_law<F>(cfg.relative, cfg.position_feedback, c.gains.g_p, c.gains.g_v,
                                 tr.table, tr.absorber);
  const OutputResult<F> o = output_stage(tr.force_cmd, on, cfg, st.ramp);
  tr.ramp = st.ramp;
  tr.command = o.command;
  out.dac = o.dac;
  out.active = st.ramp > 0;
  status.limited = o.limited;
  status.dac_saturated = o.dac_saturated;
  status.ref_lost = est.ref_lost;
  status.fe_valid = est.valid;
  status.math_error = c.math_error || est.math_error;
  // A configuration write is latched after this period's outputs: it acts
  // from the next period on, and never half-way through one.
  if (in.config_write) {
    if (config_valid(cfg_in)) {
      st.cfg = cfg_in;
      const typename F::freq_t fe = est.valid ? est.fe : st.active.fe;
      st.pending = compute_coefficients(fe, st.cfg);
      st.countdown = kCoefficientLatency;
      st.config_rejected = false;
    } else {
      st.config_rejected = true;
    }
  }
  status.config_rejected = st.config_rejected;
}

// The synthesis top: one call per period; state in `state` (the
// testbench can run many cores side by side).
void atmd_core(const CoreInputs& in, const CoreConfig& config, CoreOutputs& out, CoreStatus& status,
               CoreTrace& trace, CoreState& state);

}  // namespace atmd_hls
