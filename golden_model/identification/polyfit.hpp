// SPDX-License-Identifier: Apache-2.0
#pragma once
// Least-squares polynomial fit in powers of (x - x0), used for the beta(fe)
// characterization (paper eq. 9). Centering at x0 (default 50 Hz, the tuning
// frequency) keeps the fit well conditioned over 45..55 Hz and is the form
// the fixed-point core evaluates (Horner in fe - 50).
#include <Eigen/Core>
#include <span>

namespace atmd {

struct PolyFit {
  Eigen::VectorXd coefficients;  // p_0..p_deg: y = sum_i p_i * (x - x0)^i
  double x0;                     // expansion point
  double residual_rms;           // RMS of y_i - fit(x_i)
  double residual_max;           // max |y_i - fit(x_i)|
};

// Fits a polynomial of the given degree by column-pivoted Householder QR (the
// normal equations would square the condition number). Throws InputError on
// negative degree, mismatched lengths, non-finite data, fewer than degree+1
// points, or fewer than degree+1 distinct x (the fit would not be unique).
PolyFit polyfit(std::span<const double> x, std::span<const double> y, int degree, double x0 = 50.0);

// Evaluates sum_i p_i * (x - x0)^i by Horner's rule.
double polyval(const Eigen::VectorXd& coefficients, double x0, double x);
double polyval(const PolyFit& fit, double x);

}  // namespace atmd
