// SPDX-License-Identifier: Apache-2.0
#pragma once
// Slow path: everything that depends only on the measured frequency, computed
// once per new estimate and swapped in whole at a period boundary (float
// reference of hls/coefficients).
//
// Low-pass cutoff rule (zero net phase of the position path at fe). Phases at
// fe relative to the ideal chain, to first order in small angles:
//   AC coupling lead       f_ac / fe
//   2 integrators' high-pass leads   2 f_hp / fe
//   2 backward-Euler integrators     lead w Ts / 2 each (time advance Ts)
//   hold + latency                   lag  w (Ts/2 + t_lat)
//   current loop                     lag  w L / (R + Kp)
//   Butterworth low-pass             lag  sqrt2 u,  u = tan(pi fe Ts) / K
// (the last is exact in u, because the bilinear map gives H(u) = 1/(1 - u^2 +
// j sqrt2 u)). Zero net phase gives
//   u = lead / fe - lag * fe,  lead = (f_ac + 2 f_hp) / sqrt2,
//   lag = sqrt2 pi (t_lat + L/(R + Kp) - Ts/2),
// so K = tan(pi fe Ts) / u: two constants, a tangent of a small angle and one
// division, cheap in fixed point. What this first-order rule leaves (under
// 0.02 degrees over 40-60 Hz) is removed exactly by the gain solve in
// scheduler.hpp, so the rule's job is to keep the position path phase-neutral,
// not to be exact.
#include "controller/controller_config.hpp"
#include "controller/lowpass.hpp"
#include "controller/scheduler.hpp"

namespace atmd {

struct LowpassRule {
  double lead, lag;
};
LowpassRule lowpass_rule(const ControllerConfig& cfg);              // config values or derived
double lowpass_tangent(const ControllerConfig& cfg, double fe_hz);  // K, clamped to fc limits
double integrator_pole(const ControllerConfig& cfg);

struct CoefficientSet {
  double fe_hz = 0.0;
  double lpf_K = 0.0;
  LowpassCoefficients lpf;
  double integrator_pole = 0.0;
  ScheduledGains gains;
};

CoefficientSet compute_coefficients(const ControllerConfig& cfg, double fe_hz,
                                    const TunerCorrection& correction = {});

}  // namespace atmd
