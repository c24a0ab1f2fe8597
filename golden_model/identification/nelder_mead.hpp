// SPDX-License-Identifier: Apache-2.0
#pragma once
// Nelder–Mead simplex minimizer with the semantics of MATLAB's fminsearch
// (Lagarias, Reeds, Wright & Wright 1998): the paper identifies its spring with
// fminsearch, so reproducing the same algorithm keeps our numbers comparable.
#include <Eigen/Core>
#include <functional>

namespace atmd {

struct NelderMeadOptions {
  double tol_fun = 1e-4;    // stop when max |f_i - f_best| <= tol_fun ...
  double tol_x = 1e-4;      // ... and max |x_i - x_best| (infinity norm) <= tol_x
  int max_iterations = 0;   // 0 means fminsearch's default, 200 * n
  int max_evaluations = 0;  // 0 means fminsearch's default, 200 * n
};

struct NelderMeadResult {
  Eigen::VectorXd x;  // best vertex
  double fval;        // objective at x
  int iterations;     // counted like fminsearch: the initial simplex is iteration 1
  int evaluations;    // objective calls
  bool converged;     // both tolerances met (false: an iteration/evaluation limit hit)
};

// Minimizes f from x0. NaN objective values are treated as +inf, so an
// objective can reject infeasible points by returning NaN or +inf.
// Throws InputError on empty or non-finite x0 or negative tolerances.
NelderMeadResult nelder_mead(const std::function<double(const Eigen::VectorXd&)>& f,
                             Eigen::VectorXd x0, NelderMeadOptions options = {});

}  // namespace atmd
