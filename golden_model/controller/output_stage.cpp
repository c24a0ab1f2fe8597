// SPDX-License-Identifier: Apache-2.0
#include "controller/output_stage.hpp"

#include <algorithm>
#include <cmath>

namespace atmd {

OutputStage::OutputStage(const ControllerConfig& cfg) { retune(cfg); }

void OutputStage::retune(const ControllerConfig& cfg) {
  cfg_ = &cfg;
  ramp_step_ = cfg.ramp_time_s > 0 ? cfg.Ts / cfg.ramp_time_s : 1.0;
  volts_per_unit_ = cfg.actuator == Actuator::VcmCurrentAmplifier ? 1.0 / cfg.amp_gain_a_per_v
                                                                  : 1.0 / cfg.ideal_force_n_per_v;
  lsb_v_ = cfg.dac_full_scale_v / std::ldexp(1.0, cfg.dac_bits - 1);
  max_code_ = static_cast<std::int32_t>((1LL << (cfg.dac_bits - 1)) - 1);
  min_code_ = static_cast<std::int32_t>(-(1LL << (cfg.dac_bits - 1)));
}

OutputResult OutputStage::step(double force_cmd, bool on) {
  const ControllerConfig& c = *cfg_;
  OutputResult r;
  ramp_ = on ? std::min(1.0, ramp_ + ramp_step_) : std::max(0.0, ramp_ - ramp_step_);
  r.ramp = ramp_;
  double cmd = c.actuator == Actuator::VcmCurrentAmplifier ? force_cmd / c.Kf : force_cmd;
  const double limit = c.actuator == Actuator::VcmCurrentAmplifier ? c.i_limit_a : c.force_limit_n;
  if (std::abs(cmd) > limit) {
    cmd = std::copysign(limit, cmd);
    r.limited = true;
  }
  r.i_ref = cmd * ramp_;
  const double code = std::nearbyint(r.i_ref * volts_per_unit_ / lsb_v_);
  r.dac_code = static_cast<std::int32_t>(std::clamp(code, double(min_code_), double(max_code_)));
  // Beyond +-1 FS; +1 FS itself is one code past the range (not counted).
  r.dac_saturated = code > max_code_ + 1 || code < min_code_;
  return r;
}

}  // namespace atmd
