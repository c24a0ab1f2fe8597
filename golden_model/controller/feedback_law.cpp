// SPDX-License-Identifier: Apache-2.0
#include "controller/feedback_law.hpp"

namespace atmd {

double feedback_law(const ControllerConfig& cfg, const ScheduledGains& g, const ChannelEstimates& t,
                    const ChannelEstimates& a) {
  const bool rel = cfg.measurement == Measurement::Relative;
  const double v = rel ? a.v - t.v : a.v;
  double p;
  if (cfg.feedback == Feedback::Position)
    p = rel ? a.x - t.x : a.x;
  else
    p = rel ? a.a - t.a : a.a;
  return -(g.g_primary * p + g.g_velocity * v);
}

}  // namespace atmd
