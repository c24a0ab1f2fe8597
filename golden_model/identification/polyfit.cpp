// SPDX-License-Identifier: Apache-2.0
#include "identification/polyfit.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "io/errors.hpp"

namespace atmd {

PolyFit polyfit(std::span<const double> x, std::span<const double> y, int degree, double x0) {
  if (degree < 0) throw InputError("polyfit: degree must be >= 0");
  if (x.size() != y.size()) {
    std::ostringstream msg;
    msg << "polyfit: " << x.size() << " x values but " << y.size() << " y values";
    throw InputError(msg.str());
  }
  const size_t terms = static_cast<size_t>(degree) + 1;
  if (x.size() < terms) {
    std::ostringstream msg;
    msg << "polyfit: degree " << degree << " needs at least " << terms << " points, got "
        << x.size();
    throw InputError(msg.str());
  }
  if (!std::isfinite(x0)) throw InputError("polyfit: the expansion point x0 must be finite");
  for (size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      std::ostringstream msg;
      msg << "polyfit: point #" << i << " (" << x[i] << ", " << y[i] << ") is not finite";
      throw InputError(msg.str());
    }
  }

  // Columns in u = (x - x0)/scale with |u| <= 1, so that all columns have
  // comparable norms whatever the units; the coefficients are unscaled after.
  double scale = 0.0;
  for (double xi : x) scale = std::max(scale, std::abs(xi - x0));
  if (scale == 0.0) scale = 1.0;
  const Eigen::Index n = static_cast<Eigen::Index>(x.size());
  const Eigen::Index cols = static_cast<Eigen::Index>(terms);
  Eigen::MatrixXd a(n, cols);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double u = (x[static_cast<size_t>(i)] - x0) / scale;
    double power = 1.0;
    for (Eigen::Index j = 0; j < cols; ++j) {
      a(i, j) = power;
      power *= u;
    }
    b(i) = y[static_cast<size_t>(i)];
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < cols) {
    std::ostringstream msg;
    msg << "polyfit: degree " << degree << " needs at least " << terms
        << " distinct x values; the fit is not unique";
    throw InputError(msg.str());
  }
  Eigen::VectorXd p = qr.solve(b);
  double unit = 1.0;
  for (Eigen::Index j = 0; j < cols; ++j) {
    p(j) /= unit;
    unit *= scale;
  }

  PolyFit fit{p, x0, 0.0, 0.0};
  double sum_sq = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double r = y[i] - polyval(fit, x[i]);
    sum_sq += r * r;
    fit.residual_max = std::max(fit.residual_max, std::abs(r));
  }
  fit.residual_rms = std::sqrt(sum_sq / static_cast<double>(x.size()));
  return fit;
}

double polyval(const Eigen::VectorXd& coefficients, double x0, double x) {
  const double u = x - x0;
  double value = 0.0;
  for (Eigen::Index j = coefficients.size(); j-- > 0;) value = value * u + coefficients(j);
  return value;
}

double polyval(const PolyFit& fit, double x) { return polyval(fit.coefficients, fit.x0, x); }

}  // namespace atmd
