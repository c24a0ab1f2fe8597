// SPDX-License-Identifier: Apache-2.0
#pragma once
// The HLS core behind the closed loop's ControllerPort: the fixed-point model
// runs where the float controller ran, through the same ADC/DAC boundary.
// Templated on the formats (the word-length study runs narrower variants).
#include <memory>

#include "atmd_core.hpp"
#include "host/pack_config.hpp"
#include "host/tuner_config.hpp"
#include "sim/closed_loop.hpp"

namespace atmd_hls {

template <class F>
class HlsControllerPortT final : public atmd::ControllerPort {
 public:
  explicit HlsControllerPortT(const atmd::ControllerConfig& cfg)
      : state_(std::make_unique<CoreStateT<F> >()), config_(pack_config<F>(cfg)), physical_(cfg) {
    core_reset(config_, *state_);
  }
  // Core reset: states cleared, the configuration in force kept.
  void reset() {
    const CoreConfigT<F> latched = state_->cfg;
    core_reset(latched, *state_);
    write_ = false;
  }
  void reconfigure(const atmd::ControllerConfig& cfg) override {
    config_ = pack_config<F>(cfg);
    physical_ = cfg;
    write_ = true;
  }
  // The core's table at fe in the float controller's units.
  atmd::TunerCorrection learned_correction(double fe_hz) override {
    const TunerUnits u = tuner_units(physical_);
    const TunerBinT<F> b = state_->tuner.correction_at(typename F::freq_t(fe_hz));
    return {b.stiffness.to_double() / u.stiffness, b.beta.to_double() / u.beta};
  }
  long tuner_updates() override { return static_cast<long>(state_->tuner.updates()); }
  // A raw register-level write, valid or not: the core checks it (tests of
  // invalid writes, which a ControllerConfig cannot even hold).
  void write_config(const CoreConfigT<F>& c) {
    config_ = c;
    write_ = true;
  }
  atmd::ControllerOutputs step(const atmd::ControllerInputs& in) override {
    const CoreInputs ci{in.accel_table, in.accel_absorber, in.reference, write_};
    write_ = false;
    step_core(ci);
    atmd::ControllerOutputs o;
    o.dac_code = out_.dac;
    o.active = out_.active;
    atmd::ControllerTrace& t = o.trace;
    t.fe_hz = trace_.fe.to_double();
    t.period_samples = trace_.period.to_double();
    t.fe_valid = trace_.fe_valid;
    t.ref_lost = trace_.ref_lost;
    t.window_on = trace_.window_on;
    t.out.ramp = trace_.ramp.to_double();
    t.out.limited = status_.limited;
    t.out.dac_saturated = status_.dac_saturated;
    t.out.dac_code = out_.dac;
    t.sensor.clip = status_.adc_clip;
    t.sensor.stuck = status_.sensor_stuck;
    t.sensor.fault = status_.sensor_fault;
    t.force_cmd = trace_.force_cmd.to_double();
    t.tuner_engaged = trace_.tuner_engaged;
    t.tuner_updated = trace_.tuner_updated;
    return o;
  }
  // One raw core call (benchmarks, vectors).
  void step_core(const CoreInputs& in);
  [[nodiscard]] const CoreOutputs& outputs() const { return out_; }
  [[nodiscard]] const CoreStatus& status() const { return status_; }
  [[nodiscard]] const CoreTraceT<F>& trace() const { return trace_; }
  [[nodiscard]] const CoreStateT<F>& state() const { return *state_; }
  // The core state for the host API's calls on it (the tuner's freeze,
  // reset to design, table load and save: atmd_core.hpp's core_tuner_*).
  [[nodiscard]] CoreStateT<F>& state() { return *state_; }

 private:
  std::unique_ptr<CoreStateT<F> > state_;
  CoreConfigT<F> config_;
  atmd::ControllerConfig physical_;  // the last configuration given (the tuner's units)
  CoreOutputs out_{};
  CoreStatus status_{};
  CoreTraceT<F> trace_{};
  bool write_ = false;
};

// The default formats go through the synthesis top itself.
template <>
inline void HlsControllerPortT<DefaultFormats>::step_core(const CoreInputs& in) {
  atmd_core(in, config_, out_, status_, trace_, *state_);
}
template <class F>
void HlsControllerPortT<F>::step_core(const CoreInputs& in) {
  core_step(in, config_, out_, status_, trace_, *state_);
}

typedef HlsControllerPortT<DefaultFormats> HlsControllerPort;

}  // namespace atmd_hls
