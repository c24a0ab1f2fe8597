// SPDX-License-Identifier: Apache-2.0
#pragma once
// Bounded 1-D minimization by Brent's method (golden section + parabolic
// interpolation), with the semantics of MATLAB's fminbnd. Used for the damping
// fit, where c >= 0 is a hard bound that Nelder–Mead cannot respect.
#include <functional>

namespace atmd {

struct BrentOptions {
  double tol_x = 1e-4;        // absolute tolerance on x (fminbnd's TolX)
  int max_evaluations = 500;  // fminbnd's default MaxFunEvals
};

struct BrentResult {
  double x;         // minimizer in [lower, upper] (never exactly at a bound)
  double fval;      // objective at x
  int evaluations;  // objective calls
  bool converged;   // interval shrunk below tolerance before the evaluation limit
};

// Minimizes f on [lower, upper]. Finds the global minimum only if f is
// unimodal there: bracket first (see damping_fit.cpp). NaN counts as +inf.
// Throws InputError if the bounds are not finite with lower < upper.
BrentResult brent_minimize(const std::function<double(double)>& f, double lower, double upper,
                           BrentOptions options = {});

}  // namespace atmd
