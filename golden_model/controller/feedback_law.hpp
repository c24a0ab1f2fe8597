// SPDX-License-Identifier: Apache-2.0
#pragma once
// Feedback law (paper eq. 4) with the realized gains (float reference of
// hls/feedback_law): u = -(g_p p + g_v v) [N], where p, v are relative
// (absorber minus table) or absolute (absorber) estimates, and p is the
// displacement (position feedback) or the filtered acceleration (acceleration
// feedback).
#include "controller/controller_config.hpp"
#include "controller/scheduler.hpp"

namespace atmd {

struct ChannelEstimates {
  double a = 0.0, v = 0.0, x = 0.0;  // filtered acceleration, velocity, displacement
};

double feedback_law(const ControllerConfig& cfg, const ScheduledGains& g,
                    const ChannelEstimates& table, const ChannelEstimates& absorber);

}  // namespace atmd
