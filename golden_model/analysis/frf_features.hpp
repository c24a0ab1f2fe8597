// SPDX-License-Identifier: Apache-2.0
#pragma once
// Features of a magnitude response |H(f)|: resonance peaks, anti-resonance
// notches and the band where it stays below a limit. Found on a grid, then
// refined on the exact response (Brent), so they are as precise as the model.
#include <functional>
#include <vector>

namespace atmd {

struct FrfFeature {
  double f_hz = 0, magnitude = 0;
};

struct FrfFeatures {
  std::vector<FrfFeature> peaks, notches;
};

// mag: |H(f)|, evaluated anywhere in [lo, hi]; grid of `points` log-spaced.
FrfFeatures find_frf_features(const std::function<double(double)>& mag, double lo, double hi,
                              int points = 4000);

// The band around f_center where mag(f) <= limit: edges by bisection. Returns
// {lo, hi}; an edge is NaN if mag never rises above limit within [search_lo, search_hi].
std::pair<double, double> band_below(const std::function<double(double)>& mag, double f_center,
                                     double limit, double search_lo, double search_hi);

}  // namespace atmd
