// SPDX-License-Identifier: Apache-2.0
#pragma once
// Routh-Hurwitz stability guard on the closed-loop denominator of paper eq. 5
// (doc/physics.md §3), with a relative-stability margin: every root of D(s) must
// lie left of -sigma, tested as D(s - sigma) being Hurwitz.
//
// Quartic a4 s^4 + a3 s^3 + a2 s^2 + a1 s + a0 (a4 > 0) is Hurwitz iff all
// a_i > 0, a3 a2 - a4 a1 > 0 and (a3 a2 - a4 a1) a1 - a3^2 a0 > 0.
#include <array>

#include "controller/controller_config.hpp"

namespace atmd {

// Coefficients {a0..a4} of D(s) for given gains and measurement type.
std::array<double, 5> closed_loop_denominator(const ControllerConfig& cfg, double alpha,
                                              double beta, double gamma);
bool hurwitz_with_margin(const std::array<double, 5>& d, double sigma);

struct GuardResult {
  double beta_min = 0.0;  // smallest admissible beta at these alpha, gamma
  bool feasible = false;  // false: no beta makes the loop stable (control must stay off)
};
// Fixed-iteration bisection (the HLS engine runs the same steps): the bound
// to span / 2^24 (~3e-5 Ns/m on the rig).
inline constexpr int kGuardIterations = 24;
GuardResult stability_beta_min(const ControllerConfig& cfg, double alpha, double gamma);

}  // namespace atmd
