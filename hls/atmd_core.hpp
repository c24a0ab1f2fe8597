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
//   self-tuner (tuner.hpp, cfg.tuner.enable): every sample, after the DAC
//            code, with the low-pass outputs and the estimate in force; its
//            learned correction at fe goes, slewed, into each new set (the
//            engine's correction inputs), as the float controller does it
//            (golden_model/controller/controller.cpp).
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
#include "tuner.hpp"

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
  // Self-tuner: it may measure this period (the float's engagement rules,
  // before the settled test), it changed its table this period, and the
  // correction in the newest set (gamma_n and beta_n units).
  bool tuner_engaged, tuner_updated;
  GainCorrectionT<F> correction;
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
  // Self-tuner: its table survives core_reset() (a RESTART), as the float's.
  TunerT<F> tuner;
  GainCorrectionT<F> applied;  // the correction in the newest set
  uint32_t slew_periods;       // periods since that set was computed (saturating)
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
CoefficientSet<F> compute_coefficients(const typename F::freq_t& fe, const GainCorrectionT<F>& corr,
                                       const CoreConfigT<F>& cfg) {
#pragma HLS INLINE
  return run_coefficient_engine<F>(fe, corr, cfg);
}

// The tuner's copies of core fields (its relative, fs_hz, window and
// absorber values) are the core's: the register map has each field once
// (hls/config_rules.hpp checks the tuner's own fields with the rest).
template <class F>
CoreConfigT<F> with_shared_tuner_fields(CoreConfigT<F> c) {
  c.tuner.relative = c.relative;
  c.tuner.fs_hz = c.fs_hz;
  c.tuner.window_lo = c.window_lo;
  c.tuner.window_hi = c.window_hi;
  c.tuner.window_edge_tol = c.window_edge_tol;
  c.tuner.k2_n = c.k2_n;
  c.tuner.m2_n = c.m2_n;
  c.tuner.c2_n = c.c2_n;
  return c;
}

// The correction distance of the float's correction_distance(),
// |Ds + j w_n Dbeta_n| in gamma_n units (w_n = fe / 50 Hz: the beta_n units
// carry w0 already), and the slew budget over `periods` periods.
template <class F>
typename F::slow_t correction_distance(const GainCorrectionT<F>& a, const GainCorrectionT<F>& b,
                                       const typename F::freq_t& fe, bool* sat) {
#pragma HLS INLINE
  typedef typename F::slow_t S;
  cplx<S> d;
  d.re = b.stiffness - a.stiffness;
  d.im = S(S(fe) * ratio<S>(1, 50)) * S(b.beta - a.beta);
  return tuner_detail::cmag(d, sat);
}
template <class F>
typename F::slow_t slew_budget(const CoreConfigT<F>& cfg, uint32_t periods) {
#pragma HLS INLINE
  typedef typename F::slow_t S;
  const uint32_t n =
      periods < uint32_t(kCoefficientLatency + 1) ? periods : uint32_t(kCoefficientLatency + 1);
  return cfg.tuner.slew_step * S(n);
}

// The correction for a new set (the float's slewed_correction): toward what
// the tuner has learned at fe, by at most the slew budget since the last
// set; the periods count restarts. Fixed point (slow_t, Q20.44): one
// magnitude (the tuner's cmag: normalize, square root), one reciprocal and
// three products, once per set request (in the RTL, the next step: on the
// engine's multiplier and reciprocal before its program runs, ~130 clocks
// with the bit-serial root). A saturated magnitude or bad reciprocal keeps
// the applied correction (no step) and flags the set's math_error.
template <class F>
GainCorrectionT<F> slewed_correction(const typename F::freq_t& fe, CoreStateT<F>& st, bool* bad) {
#pragma HLS INLINE
  typedef typename F::slow_t S;
  const TunerBinT<F> t = st.tuner.correction_at(fe);
  GainCorrectionT<F> target;
  target.stiffness = t.stiffness;
  target.beta = t.beta;
  bool sat = false;
  const S dist = correction_distance(st.applied, target, fe, &sat);
  const S budget = slew_budget(st.cfg, st.slew_periods);
  if (sat) {
    *bad = true;
  } else if (dist <= budget) {
    st.applied = target;
  } else {
    const S k = budget * reciprocal(dist, bad);  // in (0, 1)
    st.applied.stiffness = st.applied.stiffness + S(S(target.stiffness - st.applied.stiffness) * k);
    st.applied.beta = st.applied.beta + S(S(target.beta - st.applied.beta) * k);
  }
  st.slew_periods = 0;
  return st.applied;
}

// A new set for fe with the slewed correction.
template <class F>
void request_coefficients(const typename F::freq_t& fe, CoreStateT<F>& st) {
#pragma HLS INLINE
  bool bad = false;
  const GainCorrectionT<F> corr = slewed_correction(fe, st, &bad);
  st.pending = compute_coefficients(fe, corr, st.cfg);
  st.pending.math_error = st.pending.math_error || bad;
  st.countdown = kCoefficientLatency;
}

template <class F>
void core_reset(const CoreConfigT<F>& cfg_in, CoreStateT<F>& st) {
  st.cfg = with_shared_tuner_fields(cfg_in);
  const CoreConfigT<F>& cfg = st.cfg;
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
  // The table is kept (if its bins still fit); the measurement restarts.
  st.tuner.configure(cfg.tuner);
  // The output is off until the first set lands: the learned correction
  // applies at once.
  const TunerBinT<F> t = st.tuner.correction_at(cfg.fa_hz);
  st.applied.stiffness = t.stiffness;
  st.applied.beta = t.beta;
  st.slew_periods = 0;
  st.pending = compute_coefficients(cfg.fa_hz, st.applied, cfg);
  st.countdown = kCoefficientLatency;
  st.config_rejected = false;
}

// Host API of the tuner (AXI access is the RTL step's): freeze, reset to
// design, save and load of the table (n entries: false, nothing done, unless
// n is the table's bin count), and of one bin (TUNER_CTRL's load: false for a
// bin past the count). Each acts at once; the next set request (a
// new estimate, the tuner's own slew) carries the result.
template <class F>
void core_tuner_freeze(CoreStateT<F>& st, bool frozen) {
  st.tuner.set_frozen(frozen);
}
template <class F>
void core_tuner_reset_to_design(CoreStateT<F>& st) {
  st.tuner.reset_to_design();
}
template <class F>
bool core_tuner_save(const CoreStateT<F>& st, TunerBinT<F>* out, int n) {
  return st.tuner.save_table(out, n);
}
template <class F>
bool core_tuner_load(CoreStateT<F>& st, const TunerBinT<F>* in, int n) {
  return st.tuner.load_table(in, n);
}

template <class F>
bool core_tuner_load_bin(CoreStateT<F>& st, int bin, const TunerBinT<F>& b) {
  return st.tuner.load_bin(bin, b);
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
  if (est.updated) request_coefficients(est.fe, st);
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

  // The self-tuner learns only from the steady response of a set in force at
  // full output (the float controller's rules): never while the window
  // fades or the reference or a sensor is missing, and only once the set in
  // force carries what it has learned at fe (to within one slew step).
  tr.tuner_engaged =
      on && st.ramp >= 1 && est.valid && !est.ref_lost && !sensor.fault && c.gains.feasible;
  tr.tuner_updated = false;
  if (st.slew_periods < 0xffffffffu) ++st.slew_periods;
  if (cfg.tuner.enable) {
    const TunerBinT<F> t = st.tuner.correction_at(est.fe);
    GainCorrectionT<F> target;
    target.stiffness = t.stiffness;
    target.beta = t.beta;
    bool sat = false;
    const bool settled = correction_distance(st.applied, target, est.fe, &sat) <=
                             slew_budget(cfg, kCoefficientLatency + 1) &&
                         !sat;
    TunerSampleT<F> ts;
    ts.table_a = tr.table.a;
    ts.absorber_a = tr.absorber.a;
    ts.fe = est.fe;
    ts.engaged = tr.tuner_engaged && settled;
    ts.limited = o.limited;
    ts.beta_clamped = c.gains.clamped;
    tr.tuner_updated = st.tuner.step(ts);
    // Slew towards the learned value one set at a time.
    if (st.countdown == 0 && est.valid &&
        (target.stiffness != st.applied.stiffness || target.beta != st.applied.beta ||
         tr.tuner_updated))
      request_coefficients(est.fe, st);
  }
  tr.correction = st.applied;

  // A configuration write is latched after this period's outputs: it acts
  // from the next period on, and never half-way through one.
  if (in.config_write) {
    if (config_valid(cfg_in)) {
      st.cfg = with_shared_tuner_fields(cfg_in);
      st.tuner.configure(st.cfg.tuner);  // the table kept if its bins still fit
      const typename F::freq_t fe = est.valid ? est.fe : st.active.fe;
      request_coefficients(fe, st);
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
