// SPDX-License-Identifier: Apache-2.0
#pragma once
// Gain scheduler (float reference of hls/scheduler).
//
// Design gains, the force the masses must feel at fe (paper eq. 6, doc/physics.md §3):
//   position:      gamma = k2 ((fe/fa)^2 - 1), alpha = 0
//   acceleration:  alpha = k2 / we^2 - m2,      gamma = 0
//   velocity:      beta  = eq. 9 polynomial, clamped to the stability guard
// so that the design force on m2 per unit measured displacement is
//   T = -(gamma - alpha we^2 + j we beta).
// Realized gains: the chain (chain_model.hpp) turns the command
//   u = -(g_p p + g_v v),  p = x (position) or a_f (acceleration),
// into the force -(g_p P + g_v V) * out, with P, V the paths' complex gains.
// Two real gains on two signals ~90 degrees apart reach any complex gain, so
//   g_p (P out) + g_v (V out) = -T + back_emf
// (the second term cancels the coil's back-EMF force, which the VCM adds at
// any command) is solved exactly as two real equations (Cramer's rule). The
// force realized at fe is then the design force, whatever the filters, the
// hold, the latency and the current loop do to gain and phase.
#include "controller/controller_config.hpp"
#include "controller/lowpass.hpp"
#include "controller/tuner.hpp"

namespace atmd {

struct ScheduledGains {
  double fe_hz = 0.0;
  double gamma = 0.0, alpha = 0.0;  // design stiffness / mass gains
  double beta_requested = 0.0;      // eq. 9 polynomial at fe
  double beta = 0.0;                // after the guard
  double beta_min = 0.0;
  bool beta_clamped = false;
  bool feasible = false;    // guard found a stable beta
  double g_primary = 0.0;   // applied to x (position) or a_f (acceleration) [N/m or N s^2/m]
  double g_velocity = 0.0;  // applied to v [N s/m]
};

double eq9_beta(const ControllerConfig& cfg, double fe_hz);

// correction: the self-tuner's (tuner.hpp), added to the design stiffness
// and to the eq. 9 beta before the guard, so a tuned set is guarded as any.
ScheduledGains schedule_gains(const ControllerConfig& cfg, double fe_hz,
                              const LowpassCoefficients& lpf, double integrator_pole,
                              const TunerCorrection& correction = {});

}  // namespace atmd
