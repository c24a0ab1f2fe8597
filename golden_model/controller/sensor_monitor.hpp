// SPDX-License-Identifier: Apache-2.0
#pragma once
// Accelerometer channel supervision (float reference of hls/sensor_monitor;
// integer logic, so the float, HLS and RTL models agree exactly):
//   clip:  a code on a rail of the ADC
//   stuck: a code unchanged for stuck_periods periods in a row
//   fault: clip or stuck, held for hold_periods periods after the last faulty
//          one (the hold_periods-th clean period is the first without it)
// A fault closes the control window, so the output ramps to passive.
#include <array>
#include <cstdint>

#include "controller/controller_config.hpp"

namespace atmd {

struct SensorStatus {
  bool clip = false, stuck = false, fault = false;
};

class SensorMonitor {
 public:
  explicit SensorMonitor(const ControllerConfig& cfg) { retune(cfg); }
  void retune(const ControllerConfig& cfg);
  void reset();
  SensorStatus step(std::int32_t table_code, std::int32_t absorber_code);

 private:
  std::int32_t rail_hi_ = 0, rail_lo_ = 0;
  std::uint32_t stuck_periods_ = 1, hold_periods_ = 1;
  std::array<std::int32_t, 2> last_{};
  std::array<std::uint32_t, 2> same_{};  // saturating 16-bit counters, as the core's
  std::uint32_t hold_ = 0;
};

// The sensor timings in periods, as the core's registers hold them.
std::uint32_t sensor_stuck_periods(const ControllerConfig& cfg);
std::uint32_t sensor_hold_periods(const ControllerConfig& cfg);

}  // namespace atmd
