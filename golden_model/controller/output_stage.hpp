// SPDX-License-Identifier: Apache-2.0
#pragma once
// Output stage (float reference of hls/output_stage): force command -> current
// command -> current limit -> bumpless window ramp -> DAC code.
// The ramp r moves toward 1 (window on) or 0 (off) by Ts / ramp_time per
// period, and scales the command, so switching never steps the output.
#include <cstdint>

#include "controller/controller_config.hpp"

namespace atmd {

struct OutputResult {
  double i_ref = 0.0;    // limited, ramped current command [A] (or force [N] for IdealForce)
  double ramp = 0.0;     // 0..1
  bool limited = false;  // the current limit clipped the command
  std::int32_t dac_code = 0;
  bool dac_saturated = false;
};

class OutputStage {
 public:
  explicit OutputStage(const ControllerConfig& cfg);
  OutputResult step(double force_cmd_n, bool window_on);
  void reset() { ramp_ = 0.0; }
  [[nodiscard]] double ramp() const { return ramp_; }
  void retune(const ControllerConfig& cfg);  // keeps the ramp where it is

 private:
  const ControllerConfig* cfg_;
  double ramp_ = 0.0, ramp_step_, volts_per_unit_, lsb_v_;
  std::int32_t max_code_, min_code_;
};

}  // namespace atmd
