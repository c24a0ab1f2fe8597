// SPDX-License-Identifier: Apache-2.0
#pragma once
// Spring identification (paper eq. 8, Fig. 12): an SDOF absorber of unknown
// stiffness k and dynamic mass m is swept on a shaker once per known added mass
// dm_i; the peak-transmissibility frequency f_i obeys 2*pi*f_i = sqrt(k/(m+dm_i)).
// (k, m) are found by Nelder–Mead, as the paper does with fminsearch.
#include <optional>
#include <span>

#include "identification/nelder_mead.hpp"

namespace atmd {

struct SpringGuess {
  double stiffness;     // k [N/m]
  double dynamic_mass;  // m [kg]
};

struct SpringIdentificationOptions {
  // User initial guess; empty means spring_initial_guess() (linear fit).
  std::optional<SpringGuess> guess;
  // Tolerances are on the parameters in units of the guess (relative) and on Z
  // in (rad/s)^2. Tighter than fminsearch's 1e-4: evaluations are cheap and the
  // answer then is the least-squares optimum, not wherever the simplex stopped.
  NelderMeadOptions nelder_mead{1e-12, 1e-10, 10000, 20000};
};

struct SpringIdentification {
  double stiffness;        // k [N/m]
  double dynamic_mass;     // m [kg]
  double residual_rms_hz;  // RMS of f_i - sqrt(k/(m+dm_i))/(2*pi) [Hz]
  int iterations;          // Nelder–Mead iterations
  int evaluations;         // objective evaluations
  bool converged;          // Nelder–Mead met its tolerances
};

// Closed-form start: 1/w_i^2 = (m + dm_i)/k is linear in dm_i (slope 1/k,
// intercept m/k), so an ordinary least-squares line gives (k, m). A negative
// intercept (noise with a very light spring) is clamped to m = 0.
// Throws InputError on invalid data or if frequency does not fall with added mass.
SpringGuess spring_initial_guess(std::span<const double> added_mass_kg,
                                 std::span<const double> frequency_hz);

// Nelder–Mead fit of (k, m). Throws InputError unless: equal non-zero lengths,
// at least 2 distinct added masses, masses finite and >= 0, frequencies finite
// and > 0, and a user guess (if any) with k > 0 and m >= 0, both finite.
SpringIdentification identify_spring(std::span<const double> added_mass_kg,
                                     std::span<const double> frequency_hz,
                                     const SpringIdentificationOptions& options = {});

// Mass to add to the dynamic mass so that sqrt(k/(m + dm)) = 2*pi*f_target:
// dm = k/(2*pi*f_target)^2 - m. Throws InputError if that is negative (the
// spring is too soft: even the bare dynamic mass resonates below the target).
double mass_to_add(double stiffness, double dynamic_mass, double target_frequency_hz = 50.0);

}  // namespace atmd
