// SPDX-License-Identifier: Apache-2.0
#pragma once
// Integration followed by the 2.5 Hz high-pass (float reference of
// hls/integrator).
//
// Backward-Euler integration Ts / (1 - z^-1) followed by the first-order
// high-pass (1 - z^-1) / (1 - p z^-1): the integrator's pole at z = 1 and the
// high-pass's zero at z = 1 cancel exactly, so the pair is implemented as the
// one leaky integrator it equals,
//   y[n] = p y[n-1] + Ts x[n],   p = exp(-2 pi f_hp Ts)   (0.999686 at 2.5 Hz)
// which has no unbounded state (a pure integrator in front of a high-pass
// would drift with any input offset before the high-pass removes it).
namespace atmd {

class Integrator {
 public:
  Integrator() = default;
  Integrator(double pole, double gain) : p_(pole), g_(gain) {}
  double step(double x) {
    y_ = p_ * y_ + g_ * x;
    return y_;
  }
  void reset() { y_ = 0.0; }
  void retune(double pole, double gain) {  // keeps the state: no bump on reconfiguration
    p_ = pole;
    g_ = gain;
  }
  [[nodiscard]] double value() const { return y_; }

 private:
  double p_ = 0.0, g_ = 0.0, y_ = 0.0;
};

}  // namespace atmd
