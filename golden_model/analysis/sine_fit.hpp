// SPDX-License-Identifier: Apache-2.0
#pragma once
// Least-squares fit y ~ c cos(phi) + s sin(phi) + d against a known phase
// track phi(t) (the excitation's own phase): the steady-state amplitude at fe
// that the attenuation figures are stated in, robust to a window that is not a
// whole number of periods and to a DC offset.
#include <complex>

namespace atmd {

class SineFit {
 public:
  void add(double phase, double y);
  // Complex amplitude A with y ~ Re(A e^{j phi}); magnitude is the amplitude.
  [[nodiscard]] std::complex<double> amplitude() const;
  [[nodiscard]] double rms() const;  // RMS of y itself (everything, not only fe)
  [[nodiscard]] long count() const { return n_; }
  void clear() { *this = SineFit{}; }

 private:
  double cc_ = 0, ss_ = 0, cs_ = 0, c1_ = 0, s1_ = 0, yc_ = 0, ys_ = 0, y1_ = 0, yy_ = 0;
  long n_ = 0;
};

}  // namespace atmd
