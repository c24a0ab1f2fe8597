// SPDX-License-Identifier: Apache-2.0
#include "controller/sensor_monitor.hpp"

#include <cmath>

#include "atmd_units.h"

namespace atmd {

// Rounded as the driver rounds them (atmd_units.h).
std::uint32_t sensor_stuck_periods(const ControllerConfig& cfg) {
  return static_cast<std::uint32_t>(atmd_periods_of(cfg.sensor_stuck_s, cfg.Ts));
}

std::uint32_t sensor_hold_periods(const ControllerConfig& cfg) {
  return static_cast<std::uint32_t>(atmd_periods_of(cfg.sensor_hold_s, cfg.Ts));
}

void SensorMonitor::retune(const ControllerConfig& cfg) {
  rail_hi_ = static_cast<std::int32_t>((1LL << (cfg.accel_adc_bits - 1)) - 1);
  rail_lo_ = static_cast<std::int32_t>(-(1LL << (cfg.accel_adc_bits - 1)));
  stuck_periods_ = sensor_stuck_periods(cfg);
  hold_periods_ = sensor_hold_periods(cfg);
}

void SensorMonitor::reset() {
  last_.fill(0);
  same_.fill(0);
  hold_ = 0;
}

SensorStatus SensorMonitor::step(std::int32_t table_code, std::int32_t absorber_code) {
  SensorStatus s;
  const std::array<std::int32_t, 2> code = {table_code, absorber_code};
  for (size_t ch = 0; ch < 2; ++ch) {
    s.clip = s.clip || code[ch] >= rail_hi_ || code[ch] <= rail_lo_;
    same_[ch] = code[ch] == last_[ch] ? (same_[ch] < 0xFFFF ? same_[ch] + 1 : same_[ch]) : 0;
    last_[ch] = code[ch];
    s.stuck = s.stuck || same_[ch] >= stuck_periods_;
  }
  if (s.clip || s.stuck)
    hold_ = hold_periods_;
  else if (hold_ > 0)
    --hold_;
  s.fault = s.clip || s.stuck || hold_ > 0;
  return s;
}

}  // namespace atmd
