// SPDX-License-Identifier: Apache-2.0
#include "controller/coefficients.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace atmd {

LowpassRule lowpass_rule(const ControllerConfig& cfg) {
  const double s2 = std::numbers::sqrt2;
  double amp_tau = 0.0;
  if (cfg.actuator == Actuator::VcmCurrentAmplifier)
    amp_tau = cfg.coil_L / (cfg.coil_R + cfg.amp_Kp);
  LowpassRule r;
  r.lead = cfg.lpf_lead >= 0 ? cfg.lpf_lead : (cfg.accel_ac_corner_hz + 2.0 * cfg.hpf_hz) / s2;
  r.lag = cfg.lpf_lag >= 0
              ? cfg.lpf_lag
              : s2 * std::numbers::pi * (cfg.output_latency_s + amp_tau - 0.5 * cfg.Ts);
  r.lag = std::max(r.lag, 0.0);
  return r;
}

double lowpass_tangent(const ControllerConfig& cfg, double fe) {
  const LowpassRule rule = lowpass_rule(cfg);
  const double u = rule.lead / fe - rule.lag * fe;
  const double k_min = std::tan(std::numbers::pi * cfg.lpf_fc_min_hz * cfg.Ts);
  const double k_max = std::tan(std::numbers::pi * cfg.lpf_fc_max_hz * cfg.Ts);
  if (!(u > 0.0)) return k_max;  // no lag wanted: widest filter allowed
  return std::clamp(std::tan(std::numbers::pi * fe * cfg.Ts) / u, k_min, k_max);
}

double integrator_pole(const ControllerConfig& cfg) {
  return std::exp(-2.0 * std::numbers::pi * cfg.hpf_hz * cfg.Ts);
}

CoefficientSet compute_coefficients(const ControllerConfig& cfg, double fe,
                                    const TunerCorrection& corr) {
  CoefficientSet s;
  s.fe_hz = fe;
  s.lpf_K = lowpass_tangent(cfg, fe);
  s.lpf = butterworth_lowpass(s.lpf_K);
  s.integrator_pole = integrator_pole(cfg);
  s.gains = schedule_gains(cfg, fe, s.lpf, s.integrator_pole, corr);
  return s;
}

}  // namespace atmd
