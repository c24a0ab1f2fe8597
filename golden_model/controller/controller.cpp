// SPDX-License-Identifier: Apache-2.0
#include "controller/controller.hpp"

#include <algorithm>
#include <cmath>

#include "sensors/accelerometer.hpp"

namespace atmd {

Controller::Controller(const ControllerConfig& cfg)
    : cfg_(cfg),
      prefilter_(cfg_.ref_prefilter_shift),
      meter_(cfg_),
      sensors_(cfg_),
      window_(cfg_),
      output_(cfg_),
      tuner_(cfg_) {
  cfg_.validate();
  accel_scale_ = cfg_.accel_adc_full_scale_v / std::ldexp(1.0, cfg_.accel_adc_bits - 1) /
                 cfg_.accel_sensitivity_v_per_g * kStandardGravity;
  ref_scale_ = cfg_.ref_adc_full_scale_v / std::ldexp(1.0, cfg_.ref_adc_bits - 1);
  reset();
}

void Controller::reset() {
  prefilter_.reset();
  meter_.reset();
  estimate_ = meter_.estimate();
  sensors_.reset();
  for (int k = 0; k < 2; ++k) {
    lpf_[k].reset();
    vel_[k] = Integrator(integrator_pole(cfg_), cfg_.Ts);
    pos_[k] = Integrator(integrator_pole(cfg_), cfg_.Ts);
  }
  window_.reset();
  output_.reset();
  // The safe set (zero filter and gains, infeasible: window off) until the
  // first computed set lands, as the fixed-point core's engine needs the time.
  active_ = CoefficientSet{};
  active_.fe_hz = cfg_.fa_hz;
  active_.gains.fe_hz = cfg_.fa_hz;
  // The output is off until the first set lands: the learned correction may
  // apply at once.
  applied_ = tuner_.correction_at(cfg_.fa_hz);
  slew_periods_ = 0;
  pending_ = compute_coefficients(cfg_, cfg_.fa_hz, applied_);
  pending_countdown_ = kCoefficientLatency;
}

TunerCorrection Controller::slewed_correction(double fe) {
  const TunerCorrection target = tuner_.correction_at(fe);
  const double dist = correction_distance(applied_, target, fe);
  const double budget = slew_budget(std::min<long>(slew_periods_, kCoefficientLatency + 1));
  if (dist <= budget) {
    applied_ = target;
  } else {
    applied_.stiffness += (target.stiffness - applied_.stiffness) * budget / dist;
    applied_.beta += (target.beta - applied_.beta) * budget / dist;
  }
  slew_periods_ = 0;
  return applied_;
}

void Controller::reconfigure(const ControllerConfig& cfg) {
  cfg.validate();
  const bool boundary_same = cfg.accel_adc_bits == cfg_.accel_adc_bits &&
                             cfg.accel_adc_full_scale_v == cfg_.accel_adc_full_scale_v &&
                             cfg.accel_sensitivity_v_per_g == cfg_.accel_sensitivity_v_per_g &&
                             cfg.ref_adc_bits == cfg_.ref_adc_bits &&
                             cfg.ref_adc_full_scale_v == cfg_.ref_adc_full_scale_v;
  cfg_ = cfg;
  if (!boundary_same) {
    accel_scale_ = cfg_.accel_adc_full_scale_v / std::ldexp(1.0, cfg_.accel_adc_bits - 1) /
                   cfg_.accel_sensitivity_v_per_g * kStandardGravity;
    ref_scale_ = cfg_.ref_adc_full_scale_v / std::ldexp(1.0, cfg_.ref_adc_bits - 1);
  }
  prefilter_.retune(cfg_.ref_prefilter_shift);
  meter_.retune(cfg_);
  sensors_.retune(cfg_);
  for (int k = 0; k < 2; ++k) {
    vel_[k].retune(integrator_pole(cfg_), cfg_.Ts);
    pos_[k].retune(integrator_pole(cfg_), cfg_.Ts);
  }
  output_.retune(cfg_);
  tuner_.retune(cfg_);
  const double fe = estimate_.valid ? estimate_.fe_hz : active_.fe_hz;
  pending_ = compute_coefficients(cfg_, fe, slewed_correction(fe));
  pending_countdown_ = kCoefficientLatency;
}

ChannelEstimates Controller::filter(int ch, double a) {
  ChannelEstimates e;
  e.a = lpf_[ch].step(a, active_.lpf);
  e.v = vel_[ch].step(e.a);
  e.x = pos_[ch].step(e.v);
  return e;
}

ControllerOutputs Controller::step(const ControllerInputs& in) {
  // Swap at the period boundary, before any sample of this period is used.
  // While the output is on, only a set for a frequency inside the window:
  // a spurious estimate must not swap in gains the ramp is fading out.
  if (pending_countdown_ > 0 && --pending_countdown_ == 0 &&
      (output_.ramp() == 0.0 || window_.admits(pending_.fe_hz)))
    active_ = pending_;

  ControllerOutputs o;
  ControllerTrace& t = o.trace;
  t.sensor = sensors_.step(in.accel_table, in.accel_absorber);
  t.table = filter(0, in.accel_table * accel_scale_);
  t.absorber = filter(1, in.accel_absorber * accel_scale_);

  t.ref_filtered = prefilter_.step(in.reference * ref_scale_);
  // The estimate as of the last period, as the fixed-point core acts on it
  // (hls/period_meter.hpp: the RTL takes a period for a crossing's divisions).
  const PeriodEstimate est = estimate_;
  estimate_ = meter_.step(t.ref_filtered);
  if (est.updated) {
    pending_ = compute_coefficients(cfg_, est.fe_hz, slewed_correction(est.fe_hz));
    pending_countdown_ = kCoefficientLatency;
  }
  t.fe_hz = est.fe_hz;
  t.period_samples = est.period_samples;
  t.fe_valid = est.valid;
  t.ref_lost = est.ref_lost;
  t.gains = active_.gains;

  t.window_on = window_.update(est.fe_hz, est.valid, active_.gains.feasible && !t.sensor.fault);
  t.force_cmd = feedback_law(cfg_, active_.gains, t.table, t.absorber);
  t.out = output_.step(t.force_cmd, t.window_on);
  o.dac_code = t.out.dac_code;
  o.active = t.out.ramp > 0.0;

  // The tuner learns only from the steady response of a set in force at full
  // output: never while the window fades or the reference or a sensor is
  // missing (under the current limit only while it makes progress: tuner.hpp).
  t.tuner_engaged = t.window_on && t.out.ramp >= 1.0 && est.valid && !est.ref_lost &&
                    !t.sensor.fault && active_.gains.feasible;
  ++slew_periods_;
  if (!cfg_.tuner_enable) return o;
  // Settled: the set in force carries what the tuner has learned at fe (to
  // within one slew step, which estimate jitter moves the target by).
  const TunerCorrection target = tuner_.correction_at(est.fe_hz);
  const bool settled =
      correction_distance(applied_, target, est.fe_hz) <= slew_budget(kCoefficientLatency + 1);
  TunerInputs ti;
  ti.table_a = t.table.a;
  ti.absorber_a = t.absorber.a;
  ti.fe_hz = est.fe_hz;
  ti.engaged = t.tuner_engaged && settled;
  ti.beta_clamped = active_.gains.beta_clamped;
  ti.limited = t.out.limited;
  t.tuner_inputs = ti;
  t.tuner_updated = tuner_.step(ti);
  // Slew towards the learned value one set at a time.
  if (pending_countdown_ == 0 && est.valid &&
      (target.stiffness != applied_.stiffness || target.beta != applied_.beta || t.tuner_updated)) {
    pending_ = compute_coefficients(cfg_, est.fe_hz, slewed_correction(est.fe_hz));
    pending_countdown_ = kCoefficientLatency;
  }
  return o;
}

}  // namespace atmd
