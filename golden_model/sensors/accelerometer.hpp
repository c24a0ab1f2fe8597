// SPDX-License-Identifier: Apache-2.0
#pragma once
// Accelerometer at the FPGA boundary: acceleration (already through the analog
// AC coupling, which is part of the plant's state) -> volts, plus white noise of
// a given one-sided density, sampled at fs. The per-sample standard deviation
// of band-limited white noise is density * sqrt(fs / 2).
#include <random>

namespace atmd {

inline constexpr double kStandardGravity = 9.80665;  // [m/s^2 per g]

struct Accelerometer {
  double sensitivity_v_per_g = 0.1;  // 100 mV/g (paper)
  double noise_ug_per_rthz = 100.0;  // noise density [micro-g / sqrt(Hz)]
  double ac_corner_hz = 0.5;         // AC-coupled input stage corner (assumed)

  [[nodiscard]] double volts(double accel_si) const {
    return accel_si / kStandardGravity * sensitivity_v_per_g;
  }
  [[nodiscard]] double noise_sigma_v(double fs_hz) const;
  void validate(const char* name) const;
};

}  // namespace atmd
