// SPDX-License-Identifier: Apache-2.0
#pragma once
// Accelerometer channel supervision (twin of golden_model/controller/
// sensor_monitor; integer logic, identical in all three models):
//   clip:  a code on a rail (-2^23 or 2^23 - 1)
//   stuck: a code unchanged for cfg.sensor_stuck_periods periods in a row
//          (16-bit saturating counters per channel)
//   fault: clip or stuck, held cfg.sensor_hold_periods periods after the last
//          faulty one (16-bit down counter); it closes the control window.
#include <stdint.h>

#include "core_config.hpp"

namespace atmd_hls {

struct SensorMonitorState {
  int32_t last[2];
  uint16_t same[2];
  uint16_t hold;
};

struct SensorStatusT {
  bool clip, stuck, fault;
};

inline void sensor_monitor_reset(SensorMonitorState& s) {
  s.last[0] = s.last[1] = 0;
  s.same[0] = s.same[1] = 0;
  s.hold = 0;
}

template <class F>
SensorStatusT sensor_monitor(int32_t table_code, int32_t absorber_code, const CoreConfigT<F>& cfg,
                             SensorMonitorState& s) {
#pragma HLS INLINE
  const int32_t rail_hi = (1 << 23) - 1, rail_lo = -(1 << 23);
  SensorStatusT r;
  r.clip = false;
  r.stuck = false;
CHANNELS:
  for (int ch = 0; ch < 2; ++ch) {
    const int32_t code = ch == 0 ? table_code : absorber_code;
    r.clip = r.clip || code >= rail_hi || code <= rail_lo;
    s.same[ch] = code == s.last[ch]
                     ? static_cast<uint16_t>(s.same[ch] == 0xFFFF ? 0xFFFF : s.same[ch] + 1)
                     : static_cast<uint16_t>(0);
    s.last[ch] = code;
    r.stuck = r.stuck || s.same[ch] >= cfg.sensor_stuck_periods;
  }
  if (r.clip || r.stuck)
    s.hold = cfg.sensor_hold_periods;
  else if (s.hold > 0)
    --s.hold;
  r.fault = r.clip || r.stuck || s.hold > 0;
  return r;
}

}  // namespace atmd_hls
