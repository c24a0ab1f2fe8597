// SPDX-License-Identifier: Apache-2.0
#pragma once
// The floating-point controller: the whole FPGA signal chain in double, block
// for block what hls/atmd_core computes in fixed point. One call per 20 us
// control period: ADC codes in, DAC code out, every intermediate on the trace.
#include <cstdint>

#include "controller/coefficients.hpp"
#include "controller/control_window.hpp"
#include "controller/controller_config.hpp"
#include "controller/feedback_law.hpp"
#include "controller/integrator.hpp"
#include "controller/lowpass.hpp"
#include "controller/output_stage.hpp"
#include "controller/period_meter.hpp"
#include "controller/reference_prefilter.hpp"
#include "controller/sensor_monitor.hpp"
#include "controller/tuner.hpp"

namespace atmd {

struct ControllerInputs {
  std::int32_t accel_table = 0;     // ADC code, a1
  std::int32_t accel_absorber = 0;  // ADC code, a2
  std::int32_t reference = 0;       // ADC code of the excitation reference
};

struct ControllerTrace {
  double fe_hz = 0.0, period_samples = 0.0;
  bool fe_valid = false, ref_lost = true;
  ChannelEstimates table, absorber;
  ScheduledGains gains;  // the set in force this period
  double force_cmd = 0.0;
  OutputResult out;
  bool window_on = false;
  SensorStatus sensor;         // clip, stuck channel, fault (held): window closed
  double ref_filtered = 0.0;   // the prefiltered reference the period meter sees [V]
  bool tuner_engaged = false;  // the tuner may measure this period
  bool tuner_updated = false;  // it changed its table this period
  TunerInputs tuner_inputs;    // what the tuner was given this period (tuner_enable only)
};

struct ControllerOutputs {
  std::int32_t dac_code = 0;
  bool active = false;  // ramp > 0
  ControllerTrace trace;
};

class Controller {
 public:
  // Slow-path results become active this many periods after the estimate that
  // triggered them (the RTL coefficient engine's time budget: its products
  // run on a 64 x 16 multiplier; same in HLS).
  static constexpr int kCoefficientLatency = 12;

  explicit Controller(const ControllerConfig& cfg);
  // Blocks hold a pointer to cfg_: no copies.
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;
  ControllerOutputs step(const ControllerInputs& in);
  void reset();
  // A configuration write in mid-run: validated first (InputError leaves the
  // running configuration untouched), then the filters keep their state and a
  // coefficient set for the current estimate is computed and swapped in whole
  // after the usual slow-path latency, like any new frequency estimate.
  void reconfigure(const ControllerConfig& cfg);
  [[nodiscard]] const ControllerConfig& config() const { return cfg_; }
  [[nodiscard]] const CoefficientSet& coefficients() const { return active_; }
  // The learned table: read, save, restore, freeze, reset to design. It
  // survives reset() (a RESTART) and is cleared only by reset_to_design().
  Tuner& tuner() { return tuner_; }

 private:
  ChannelEstimates filter(int ch, double accel_si);
  // The tuner's correction for a new set: toward what it has learned at fe,
  // by at most the slew budget since the last set (the gains move in small
  // steps, so a learned correction never jumps the DAC code).
  TunerCorrection slewed_correction(double fe_hz);
  // How far the correction may move over this many periods [N/m].
  [[nodiscard]] double slew_budget(long periods) const {
    return cfg_.tuner_slew_rel_per_s * cfg_.k2 * cfg_.Ts * static_cast<double>(periods);
  }

  ControllerConfig cfg_;
  double accel_scale_, ref_scale_;  // code -> m/s^2, code -> V
  ReferencePrefilter prefilter_;
  PeriodMeter meter_;
  PeriodEstimate estimate_;  // the meter's after the last step, used a period late
  SensorMonitor sensors_;
  Lowpass lpf_[2];
  Integrator vel_[2], pos_[2];
  ControlWindow window_;
  OutputStage output_;
  Tuner tuner_;
  TunerCorrection applied_;  // the correction in the newest set
  long slew_periods_ = 0;    // since that set was computed
  CoefficientSet active_, pending_;
  int pending_countdown_ = 0;
};

}  // namespace atmd
