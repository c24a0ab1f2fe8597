// SPDX-License-Identifier: Apache-2.0
#include "controller/stability_guard.hpp"

namespace atmd {

std::array<double, 5> closed_loop_denominator(const ControllerConfig& cfg, double alpha,
                                              double beta, double gamma) {
  const double m1 = cfg.guard_m1, c1 = cfg.guard_c1, k1 = cfg.guard_k1;
  const double m2 = cfg.m2(), c2 = cfg.guard_c2, k2 = cfg.k2;
  const double ma = m2 + alpha, cb = c2 + beta, kg = k2 + gamma;
  std::array<double, 5> d{};
  d[0] = k1 * kg;
  d[1] = c1 * kg + k1 * cb;
  if (cfg.measurement == Measurement::Relative) {
    d[2] = m1 * kg + c1 * cb + k1 * ma + m2 * kg;
    d[3] = m1 * cb + c1 * ma + m2 * cb;
    d[4] = m1 * ma + m2 * alpha;
  } else {
    d[2] = m1 * kg + c1 * cb + k1 * ma + m2 * k2;
    d[3] = m1 * cb + c1 * ma + m2 * c2;
    d[4] = m1 * ma;
  }
  return d;
}

bool hurwitz_with_margin(const std::array<double, 5>& d, double sigma) {
  // Taylor shift: p(s) = d(s - sigma), p_k = sum_{i>=k} d_i C(i,k) (-sigma)^(i-k).
  static constexpr double binom[5][5] = {
      {1, 0, 0, 0, 0}, {1, 1, 0, 0, 0}, {1, 2, 1, 0, 0}, {1, 3, 3, 1, 0}, {1, 4, 6, 4, 1}};
  std::array<double, 5> p{};
  for (int k = 0; k < 5; ++k) {
    double acc = 0.0, pw = 1.0;
    for (int i = k; i < 5; ++i) {
      acc += d[static_cast<size_t>(i)] * binom[i][k] * pw;
      pw *= -sigma;
    }
    p[static_cast<size_t>(k)] = acc;
  }
  for (double a : p)
    if (!(a > 0.0)) return false;
  const double h2 = p[3] * p[2] - p[4] * p[1];
  if (!(h2 > 0.0)) return false;
  return h2 * p[1] - p[3] * p[3] * p[0] > 0.0;
}

GuardResult stability_beta_min(const ControllerConfig& cfg, double alpha, double gamma) {
  // Bracket: strong extra damping is stable whenever anything is; removing far
  // more damping than the absorber has is not.
  const double span = 4.0 * (cfg.guard_c1 + cfg.guard_c2);
  double hi = cfg.guard_c2 + span, lo = -cfg.guard_c2 - span;
  GuardResult r;
  if (!hurwitz_with_margin(closed_loop_denominator(cfg, alpha, hi, gamma), cfg.guard_sigma))
    return r;  // infeasible
  r.feasible = true;
  if (hurwitz_with_margin(closed_loop_denominator(cfg, alpha, lo, gamma), cfg.guard_sigma)) {
    r.beta_min = lo;
    return r;
  }
  for (int it = 0; it < kGuardIterations; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (hurwitz_with_margin(closed_loop_denominator(cfg, alpha, mid, gamma), cfg.guard_sigma))
      hi = mid;
    else
      lo = mid;
  }
  r.beta_min = hi;
  return r;
}

}  // namespace atmd
