// SPDX-License-Identifier: Apache-2.0
#include "analysis/sine_fit.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace atmd {

void SineFit::add(double phase, double y) {
  const double c = std::cos(phase), s = std::sin(phase);
  cc_ += c * c;
  ss_ += s * s;
  cs_ += c * s;
  c1_ += c;
  s1_ += s;
  yc_ += y * c;
  ys_ += y * s;
  y1_ += y;
  yy_ += y * y;
  ++n_;
}

std::complex<double> SineFit::amplitude() const {
  if (n_ < 3) return {0.0, 0.0};
  Eigen::Matrix3d N;
  N << cc_, cs_, c1_, cs_, ss_, s1_, c1_, s1_, static_cast<double>(n_);
  const Eigen::Vector3d b(yc_, ys_, y1_);
  const Eigen::Vector3d p = N.ldlt().solve(b);
  // y = a cos + b sin = Re((a - j b) e^{j phi})
  return {p(0), -p(1)};
}

double SineFit::rms() const { return n_ ? std::sqrt(yy_ / static_cast<double>(n_)) : 0.0; }

}  // namespace atmd
