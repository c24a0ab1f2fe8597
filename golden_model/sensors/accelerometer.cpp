// SPDX-License-Identifier: Apache-2.0
#include "sensors/accelerometer.hpp"

#include <cmath>
#include <string>

#include "io/errors.hpp"

namespace atmd {

double Accelerometer::noise_sigma_v(double fs_hz) const {
  return noise_ug_per_rthz * 1e-6 * sensitivity_v_per_g * std::sqrt(fs_hz / 2.0);
}

void Accelerometer::validate(const char* name) const {
  if (!(std::isfinite(sensitivity_v_per_g) && sensitivity_v_per_g > 0))
    throw InputError(std::string(name) + ".sensitivity_v_per_g must be positive");
  if (!(std::isfinite(noise_ug_per_rthz) && noise_ug_per_rthz >= 0))
    throw InputError(std::string(name) + ".noise_ug_per_rthz must be non-negative");
  if (!(std::isfinite(ac_corner_hz) && ac_corner_hz >= 0))
    throw InputError(std::string(name) + ".ac_corner_hz must be non-negative");
}

}  // namespace atmd
