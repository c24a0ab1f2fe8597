// SPDX-License-Identifier: Apache-2.0
#include "controller/lowpass.hpp"

#include <numbers>

namespace atmd {

LowpassCoefficients butterworth_lowpass(double K) {
  const double s2 = std::numbers::sqrt2;
  const double n = 1.0 / (1.0 + s2 * K + K * K);
  LowpassCoefficients c;
  c.b0 = K * K * n;
  c.b1 = 2.0 * c.b0;
  c.b2 = c.b0;
  c.a1 = 2.0 * (K * K - 1.0) * n;
  c.a2 = (1.0 - s2 * K + K * K) * n;
  return c;
}

}  // namespace atmd
