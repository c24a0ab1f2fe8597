// SPDX-License-Identifier: Apache-2.0
#include "host/pack_config.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "atmd_core.hpp"
#include "controller/coefficients.hpp"
#include "io/errors.hpp"
#include "sensors/accelerometer.hpp"

namespace atmd_hls {

PackedUnits packed_units(const atmd::ControllerConfig& c) {
  PackedUnits u;
  u.A_fs = c.accel_adc_full_scale_v / c.accel_sensitivity_v_per_g * atmd::kStandardGravity;
  u.F_fs = c.actuator == atmd::Actuator::VcmCurrentAmplifier
               ? c.Kf * c.amp_gain_a_per_v * c.dac_full_scale_v
               : c.ideal_force_n_per_v * c.dac_full_scale_v;
  u.Cx = u.A_fs / (pack_detail::kW0 * pack_detail::kW0 * u.F_fs);
  return u;
}

}  // namespace atmd_hls
