// SPDX-License-Identifier: Apache-2.0
#include "controller/chain_model.hpp"

#include <numbers>

namespace atmd {

ChainResponse chain_response(const ControllerConfig& cfg, const LowpassCoefficients& c, double p,
                             double f) {
  const double w = 2.0 * std::numbers::pi * f;
  const double T = cfg.Ts;
  const cplx j(0.0, 1.0);
  const cplx zi = std::exp(-j * w * T);  // z^-1 on the unit circle
  const cplx ac = cfg.accel_ac_corner_hz > 0
                      ? j * w / (j * w + 2.0 * std::numbers::pi * cfg.accel_ac_corner_hz)
                      : cplx(1.0);
  const cplx sensor = -w * w * ac;
  const cplx lpf = (c.b0 + c.b1 * zi + c.b2 * zi * zi) / (1.0 + c.a1 * zi + c.a2 * zi * zi);
  const cplx integ = T / (1.0 - p * zi);
  // A sample held from latency to latency + Ts: fundamental gain of the hold.
  const cplx hold = std::exp(-j * w * cfg.output_latency_s) * (1.0 - zi) / (j * w * T);
  ChainResponse r;
  r.a_path = sensor * lpf;
  r.v_path = r.a_path * integ;
  r.x_path = r.v_path * integ;
  if (cfg.actuator == Actuator::VcmCurrentAmplifier) {
    const cplx Z = cfg.coil_R + cfg.amp_Kp + j * w * cfg.coil_L;
    r.output = hold * cfg.amp_Kp / Z;
    r.back_emf = -j * w * cfg.Kf * cfg.Kf / Z;
  } else {
    r.output = hold;
    r.back_emf = 0.0;
  }
  return r;
}

}  // namespace atmd
