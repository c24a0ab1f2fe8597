// SPDX-License-Identifier: Apache-2.0
#pragma once
// Second-order Butterworth low-pass, bilinear transform prewarped at its cutoff
// (float reference of hls/lowpass).
//
// With K = tan(pi fc Ts) and n = 1 / (1 + sqrt2 K + K^2):
//   b0 = K^2 n, b1 = 2 b0, b2 = b0, a1 = 2 (K^2 - 1) n, a2 = (1 - sqrt2 K + K^2) n
//   y[n] = b0 x[n] + b1 x[n-1] + b2 x[n-2] - a1 y[n-1] - a2 y[n-2]
// Direct Form 1: its state is the past inputs and outputs themselves, so a new
// coefficient set swapped in at a period boundary acts on consistent state (no
// internal node rescaled by the old coefficients), and in fixed point it has a
// single rounding point at the accumulator.
// The bilinear map makes the discrete response at f equal the analog
// prototype's at u = tan(pi f Ts) / K: H = 1 / (1 - u^2 + j sqrt2 u) (times the
// (1+z^-1)^2 numerator's exact match), the fact the cutoff rule builds on.
namespace atmd {

struct LowpassCoefficients {
  double b0 = 0, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
};

// Coefficients from the prewarped tangent K = tan(pi fc Ts).
LowpassCoefficients butterworth_lowpass(double K);

class Lowpass {
 public:
  double step(double x, const LowpassCoefficients& c) {
    const double y = c.b0 * x + c.b1 * x1_ + c.b2 * x2_ - c.a1 * y1_ - c.a2 * y2_;
    x2_ = x1_;
    x1_ = x;
    y2_ = y1_;
    y1_ = y;
    return y;
  }
  void reset() { x1_ = x2_ = y1_ = y2_ = 0.0; }

 private:
  double x1_ = 0, x2_ = 0, y1_ = 0, y2_ = 0;
};

}  // namespace atmd
