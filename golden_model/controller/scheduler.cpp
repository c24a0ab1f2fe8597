// SPDX-License-Identifier: Apache-2.0
#include "controller/scheduler.hpp"

#include <numbers>

#include "controller/chain_model.hpp"
#include "controller/stability_guard.hpp"

namespace atmd {

double eq9_beta(const ControllerConfig& cfg, double fe) {
  const double d = fe - cfg.beta_poly_center_hz;
  double acc = 0.0;
  for (auto it = cfg.beta_poly.rbegin(); it != cfg.beta_poly.rend(); ++it) acc = acc * d + *it;
  return acc;
}

ScheduledGains schedule_gains(const ControllerConfig& cfg, double fe,
                              const LowpassCoefficients& lpf, double pole,
                              const TunerCorrection& corr) {
  ScheduledGains g;
  g.fe_hz = fe;
  const double we = 2.0 * std::numbers::pi * fe;
  const double k2 = cfg.k2;
  if (cfg.feedback == Feedback::Position) {
    const double r = fe / cfg.fa_hz;
    g.gamma = k2 * (r * r - 1.0) + corr.stiffness;
  } else {
    g.alpha = k2 / (we * we) - cfg.m2() - corr.stiffness / (we * we);
  }
  g.beta_requested = eq9_beta(cfg, fe) + corr.beta;
  // A negative learned beta is measured damping the model lacks (the net
  // damping at fe, c2 + beta, is what the tuner nulls): the guard counts it
  // as absorber damping, or it would forbid the very beta that the plant
  // needs (c2 x1.3). A positive one (less damping) leaves the model's c2:
  // the guard stays as strict as designed and the tuner's growth reflex
  // covers what the model overstates.
  GuardResult guard;
  if (corr.beta < 0.0) {
    ControllerConfig learned = cfg;
    learned.guard_c2 -= corr.beta;
    guard = stability_beta_min(learned, g.alpha, g.gamma);
  } else {
    guard = stability_beta_min(cfg, g.alpha, g.gamma);
  }
  g.feasible = guard.feasible;
  g.beta_min = guard.beta_min;
  g.beta = g.beta_requested;
  if (g.beta < guard.beta_min) {
    g.beta = guard.beta_min;
    g.beta_clamped = true;
  }
  const double stiffness = g.gamma - g.alpha * we * we;
  if (!cfg.chain_compensation) {
    // Literal law: the chain is assumed ideal.
    g.g_primary = cfg.feedback == Feedback::Position ? g.gamma : g.alpha;
    g.g_velocity = g.beta;
    return g;
  }
  const ChainResponse ch = chain_response(cfg, lpf, pole, fe);
  const cplx j(0.0, 1.0);
  const cplx target = -(stiffness + j * we * g.beta);  // design force per unit displacement
  const cplx rhs = -target + ch.back_emf;
  const cplx P = (cfg.feedback == Feedback::Position ? ch.x_path : ch.a_path) * ch.output;
  const cplx V = ch.v_path * ch.output;
  const double det = P.real() * V.imag() - P.imag() * V.real();
  g.g_primary = (rhs.real() * V.imag() - rhs.imag() * V.real()) / det;
  g.g_velocity = (P.real() * rhs.imag() - P.imag() * rhs.real()) / det;
  return g;
}

}  // namespace atmd
