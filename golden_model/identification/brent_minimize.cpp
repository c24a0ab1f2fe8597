// SPDX-License-Identifier: Apache-2.0
#include "identification/brent_minimize.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "io/errors.hpp"

namespace atmd {

BrentResult brent_minimize(const std::function<double(double)>& f, double lower, double upper,
                           BrentOptions options) {
  if (!std::isfinite(lower) || !std::isfinite(upper) || !(lower < upper)) {
    throw InputError("brent_minimize: bounds must be finite with lower < upper");
  }
  if (!(options.tol_x > 0.0)) throw InputError("brent_minimize: tol_x must be positive");
  if (options.max_evaluations < 1) {
    throw InputError("brent_minimize: max_evaluations must be >= 1");
  }

  int evaluations = 0;
  auto eval = [&](double x) {
    ++evaluations;
    const double v = f(x);
    return std::isnan(v) ? std::numeric_limits<double>::infinity() : v;
  };
  auto sign_or_one = [](double d) { return d >= 0.0 ? 1.0 : -1.0; };

  const double seps = std::sqrt(std::numeric_limits<double>::epsilon());
  const double golden = 0.5 * (3.0 - std::sqrt(5.0));
  const double tol = options.tol_x;
  double a = lower;
  double b = upper;
  double v = a + golden * (b - a);
  double w = v;
  double x = v;
  double d = 0.0;
  double e = 0.0;
  double fx = eval(x);
  double fv = fx;
  double fw = fx;
  double xm = 0.5 * (a + b);
  double tol1 = seps * std::abs(x) + tol / 3.0;
  double tol2 = 2.0 * tol1;
  bool converged = true;

  while (std::abs(x - xm) > tol2 - 0.5 * (b - a)) {
    if (evaluations >= options.max_evaluations) {
      converged = false;
      break;
    }
    bool golden_step = true;
    if (std::abs(e) > tol1) {
      // Parabola through (v, fv), (w, fw), (x, fx).
      double r = (x - w) * (fx - fv);
      double q = (x - v) * (fx - fw);
      double p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0) p = -p;
      q = std::abs(q);
      r = e;
      e = d;
      // Accept only a step that shrinks (halves the step before last) and stays inside.
      if (std::abs(p) < std::abs(0.5 * q * r) && p > q * (a - x) && p < q * (b - x)) {
        golden_step = false;
        d = p / q;
        const double u = x + d;
        if (u - a < tol2 || b - u < tol2) d = tol1 * sign_or_one(xm - x);
      }
    }
    if (golden_step) {
      e = (x >= xm) ? a - x : b - x;
      d = golden * e;
    }
    // Never evaluate closer than tol1 to x: the difference would be rounding noise.
    const double u = x + sign_or_one(d) * std::max(std::abs(d), tol1);
    const double fu = eval(u);
    if (fu <= fx) {
      if (u >= x) {
        a = x;
      } else {
        b = x;
      }
      v = w;
      fv = fw;
      w = x;
      fw = fx;
      x = u;
      fx = fu;
    } else {
      if (u < x) {
        a = u;
      } else {
        b = u;
      }
      if (fu <= fw || w == x) {
        v = w;
        fv = fw;
        w = u;
        fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u;
        fv = fu;
      }
    }
    xm = 0.5 * (a + b);
    tol1 = seps * std::abs(x) + tol / 3.0;
    tol2 = 2.0 * tol1;
  }
  return BrentResult{x, fx, evaluations, converged};
}

}  // namespace atmd
