// SPDX-License-Identifier: Apache-2.0
#pragma once
// Low-pass on the excitation reference ahead of the period meter (float
// reference of hls/reference_prefilter): two one-pole stages
//   y1 += (x - y1) 2^-shift,   y2 += (y1 - y2) 2^-shift
// Multiplier-free in hardware (the gain is a shift), unity gain at DC. At a
// steady frequency the filter's delay is constant, so crossings move but
// periods do not; what it removes is the sample-to-sample noise that would
// move each crossing separately. shift 0 passes x through unchanged.
#include <cmath>

namespace atmd {

class ReferencePrefilter {
 public:
  explicit ReferencePrefilter(int shift = 0) { retune(shift); }
  void retune(int shift) { k_ = std::ldexp(1.0, -shift); }
  void reset() { y1_ = y2_ = 0.0; }
  double step(double x) {
    y1_ += (x - y1_) * k_;
    y2_ += (y1_ - y2_) * k_;
    return y2_;
  }

 private:
  double k_ = 1.0, y1_ = 0.0, y2_ = 0.0;
};

}  // namespace atmd
