// SPDX-License-Identifier: Apache-2.0
#pragma once
// RTL in the loop: the Verilated atmd_core behind the closed loop's
// ControllerPort, where the float controller or the HLS core otherwise run,
// through the same ADC/DAC boundary. Same bits as the HLS core, so the same
// plant trajectory.
#include <memory>

#include "host/pack_config.hpp"
#include "rtl_core.hpp"
#include "sim/closed_loop.hpp"

namespace atmd_tb {

class RtlControllerPort final : public atmd::ControllerPort {
 public:
  explicit RtlControllerPort(const atmd::ControllerConfig& cfg,
                             RtlCore::Pacing pacing = RtlCore::Pacing::Fast)
      : core_(std::make_unique<RtlCore>(pacing)) {
    core_->power_on(atmd_hls::pack_config<atmd_hls::DefaultFormats>(cfg));
  }
  void reconfigure(const atmd::ControllerConfig& cfg) override {
    core_->commit(atmd_hls::pack_config<atmd_hls::DefaultFormats>(cfg));
  }
  void reset() { core_->restart(); }
  atmd::ControllerOutputs step(const atmd::ControllerInputs& in) override {
    core_->step(in.accel_table, in.accel_absorber, in.reference, row_);
    atmd::ControllerOutputs o;
    o.dac_code = static_cast<std::int32_t>(row_.v[atmd_hls::kDac]);
    o.active = row_.v[atmd_hls::kActive] != 0;
    atmd::ControllerTrace& t = o.trace;
    t.fe_hz = static_cast<double>(row_.v[atmd_hls::kFe]) / 4294967296.0;  // Q8.32
    t.period_samples = static_cast<double>(row_.v[atmd_hls::kPeriod]) / 4294967296.0;
    t.fe_valid = row_.v[atmd_hls::kFeValid] != 0;
    t.ref_lost = row_.v[atmd_hls::kRefLost] != 0;
    t.window_on = core_->model().window_on_o != 0;
    t.out.ramp = static_cast<double>(row_.v[atmd_hls::kRamp]) / 2147483648.0;  // UQ1.31
    t.out.limited = row_.v[atmd_hls::kLimited] != 0;
    t.out.dac_saturated = row_.v[atmd_hls::kDacSaturated] != 0;
    t.out.dac_code = o.dac_code;
    t.sensor.clip = row_.v[atmd_hls::kAdcClip] != 0;
    t.sensor.stuck = row_.v[atmd_hls::kSensorStuck] != 0;
    t.sensor.fault = row_.v[atmd_hls::kSensorFault] != 0;
    t.force_cmd = static_cast<double>(row_.v[atmd_hls::kForce]) / 1099511627776.0;  // Q8.40
    return o;
  }
  [[nodiscard]] const atmd_hls::VectorRow& last_row() const { return row_; }
  RtlCore& core() { return *core_; }

 private:
  std::unique_ptr<RtlCore> core_;
  atmd_hls::VectorRow row_{};
};

}  // namespace atmd_tb
