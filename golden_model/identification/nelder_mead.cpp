// SPDX-License-Identifier: Apache-2.0
#include "identification/nelder_mead.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "io/errors.hpp"

namespace atmd {
namespace {

// MATLAB's eps(x): spacing of doubles at |x|. fminsearch floors its
// tolerances at 10*eps so that tol = 0 still terminates.
double spacing(double x) {
  const double a = std::abs(x);
  if (!std::isfinite(a)) return 0.0;
  return std::nextafter(a, std::numeric_limits<double>::infinity()) - a;
}

}  // namespace

NelderMeadResult nelder_mead(const std::function<double(const Eigen::VectorXd&)>& f,
                             Eigen::VectorXd x0, NelderMeadOptions options) {
  const Eigen::Index n = x0.size();
  if (n == 0) throw InputError("nelder_mead: the starting point is empty");
  if (!x0.allFinite()) throw InputError("nelder_mead: the starting point has a non-finite entry");
  if (!(options.tol_fun >= 0.0) || !(options.tol_x >= 0.0)) {
    throw InputError("nelder_mead: tol_fun and tol_x must be non-negative");
  }
  if (options.max_iterations < 0 || options.max_evaluations < 0) {
    throw InputError("nelder_mead: max_iterations and max_evaluations must be >= 0");
  }
  const int default_limit = 200 * static_cast<int>(n);
  const int max_iter = options.max_iterations > 0 ? options.max_iterations : default_limit;
  const int max_fun = options.max_evaluations > 0 ? options.max_evaluations : default_limit;

  // Lagarias et al. / fminsearch coefficients.
  constexpr double kRho = 1.0;    // reflection
  constexpr double kChi = 2.0;    // expansion
  constexpr double kPsi = 0.5;    // contraction
  constexpr double kSigma = 0.5;  // shrink

  int evaluations = 0;
  auto eval = [&](const Eigen::VectorXd& x) {
    ++evaluations;
    const double v = f(x);
    return std::isnan(v) ? std::numeric_limits<double>::infinity() : v;
  };

  // Vertices are columns of v; fv holds their values, kept sorted ascending.
  Eigen::MatrixXd v(n, n + 1);
  std::vector<double> fv(static_cast<size_t>(n + 1));
  v.col(0) = x0;
  fv[0] = eval(x0);
  for (Eigen::Index j = 0; j < n; ++j) {
    Eigen::VectorXd y = x0;
    y(j) = y(j) != 0.0 ? 1.05 * y(j) : 0.00025;  // 5 % step, or 0.00025 for zero entries
    v.col(j + 1) = y;
    fv[static_cast<size_t>(j + 1)] = eval(y);
  }

  // Stable sort, as MATLAB's sort, so ties resolve the same way.
  auto sort_simplex = [&]() {
    std::vector<Eigen::Index> order(static_cast<size_t>(n + 1));
    std::iota(order.begin(), order.end(), Eigen::Index{0});
    std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
      return fv[static_cast<size_t>(a)] < fv[static_cast<size_t>(b)];
    });
    Eigen::MatrixXd v_sorted(n, n + 1);
    std::vector<double> fv_sorted(fv.size());
    for (size_t i = 0; i < order.size(); ++i) {
      v_sorted.col(static_cast<Eigen::Index>(i)) = v.col(order[i]);
      fv_sorted[i] = fv[static_cast<size_t>(order[i])];
    }
    v = std::move(v_sorted);
    fv = std::move(fv_sorted);
  };

  auto tolerances_met = [&]() {
    const double f_best = fv[0];
    if (!std::isfinite(f_best)) return false;
    double df = 0.0;
    for (size_t i = 1; i < fv.size(); ++i) df = std::max(df, std::abs(fv[i] - f_best));
    double dx = 0.0;
    for (Eigen::Index j = 1; j <= n; ++j) {
      dx = std::max(dx, (v.col(j) - v.col(0)).cwiseAbs().maxCoeff());
    }
    return df <= std::max(options.tol_fun, 10.0 * spacing(f_best)) &&
           dx <= std::max(options.tol_x, 10.0 * spacing(v.col(0).maxCoeff()));
  };

  sort_simplex();
  int iterations = 1;  // fminsearch counts the initial simplex as an iteration
  bool converged = false;
  const size_t last = static_cast<size_t>(n);
  while (evaluations < max_fun && iterations < max_iter) {
    if (tolerances_met()) {
      converged = true;
      break;
    }
    // Centroid of the n best vertices (all but the worst).
    const Eigen::VectorXd xbar = v.leftCols(n).rowwise().mean();
    const Eigen::VectorXd worst = v.col(n);
    const Eigen::VectorXd xr = (1.0 + kRho) * xbar - kRho * worst;
    const double fxr = eval(xr);
    bool shrink = false;
    if (fxr < fv[0]) {
      const Eigen::VectorXd xe = (1.0 + kRho * kChi) * xbar - kRho * kChi * worst;
      const double fxe = eval(xe);
      if (fxe < fxr) {
        v.col(n) = xe;
        fv[last] = fxe;
      } else {
        v.col(n) = xr;
        fv[last] = fxr;
      }
    } else if (fxr < fv[last - 1]) {
      v.col(n) = xr;
      fv[last] = fxr;
    } else if (fxr < fv[last]) {
      // Outside contraction.
      const Eigen::VectorXd xc = (1.0 + kPsi * kRho) * xbar - kPsi * kRho * worst;
      const double fxc = eval(xc);
      if (fxc <= fxr) {
        v.col(n) = xc;
        fv[last] = fxc;
      } else {
        shrink = true;
      }
    } else {
      // Inside contraction.
      const Eigen::VectorXd xcc = (1.0 - kPsi) * xbar + kPsi * worst;
      const double fxcc = eval(xcc);
      if (fxcc < fv[last]) {
        v.col(n) = xcc;
        fv[last] = fxcc;
      } else {
        shrink = true;
      }
    }
    if (shrink) {
      for (Eigen::Index j = 1; j <= n; ++j) {
        v.col(j) = v.col(0) + kSigma * (v.col(j) - v.col(0));
        fv[static_cast<size_t>(j)] = eval(v.col(j));
      }
    }
    sort_simplex();
    ++iterations;
  }
  // fminsearch reports a limit hit even when the last step happened to converge;
  // we check once more so a converged simplex is never reported as a failure.
  if (!converged) converged = tolerances_met();
  return NelderMeadResult{v.col(0), fv[0], iterations, evaluations, converged};
}

}  // namespace atmd
