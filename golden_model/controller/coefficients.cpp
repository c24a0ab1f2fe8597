// SPDX-License-Identifier: Apache-2.0
#include "controller/coefficients.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "atmd_units.h"

namespace atmd {

// The rule's derivation is the C driver's (atmd_units.h), so the registers a
// processor writes carry the very lead and lag the float controller uses.
LowpassRule lowpass_rule(const ControllerConfig& cfg) {
  const double amp_tau =
      cfg.actuator == Actuator::VcmCurrentAmplifier ? cfg.coil_L / (cfg.coil_R + cfg.amp_Kp) : 0.0;
  LowpassRule r;
  r.lead = atmd_lowpass_lead(cfg.lpf_lead, cfg.accel_ac_corner_hz, cfg.hpf_hz);
  r.lag = atmd_lowpass_lag(cfg.lpf_lag, cfg.output_latency_s, amp_tau, cfg.Ts);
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
