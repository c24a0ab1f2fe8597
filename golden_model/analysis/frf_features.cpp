// SPDX-License-Identifier: Apache-2.0
#include "analysis/frf_features.hpp"

#include <cmath>
#include <limits>

#include "identification/brent_minimize.hpp"

namespace atmd {

FrfFeatures find_frf_features(const std::function<double(double)>& mag, double lo, double hi,
                              int points) {
  std::vector<double> f(static_cast<size_t>(points)), m(f.size());
  for (size_t k = 0; k < f.size(); ++k) {
    f[k] = lo * std::pow(hi / lo, static_cast<double>(k) / (points - 1));
    m[k] = mag(f[k]);
  }
  FrfFeatures out;
  BrentOptions opt;
  opt.tol_x = 1e-7;
  for (size_t k = 1; k + 1 < f.size(); ++k) {
    if (m[k] > m[k - 1] && m[k] >= m[k + 1]) {
      const auto r = brent_minimize([&](double x) { return -mag(x); }, f[k - 1], f[k + 1], opt);
      out.peaks.push_back({r.x, -r.fval});
    } else if (m[k] < m[k - 1] && m[k] <= m[k + 1]) {
      const auto r = brent_minimize(mag, f[k - 1], f[k + 1], opt);
      out.notches.push_back({r.x, r.fval});
    }
  }
  return out;
}

std::pair<double, double> band_below(const std::function<double(double)>& mag, double fc,
                                     double limit, double search_lo, double search_hi) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto edge = [&](double inside, double outside) {
    if (mag(outside) <= limit) return nan;
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (inside + outside);
      (mag(mid) <= limit ? inside : outside) = mid;
    }
    return 0.5 * (inside + outside);
  };
  if (mag(fc) > limit) return {nan, nan};
  return {edge(fc, search_lo), edge(fc, search_hi)};
}

}  // namespace atmd
