// SPDX-License-Identifier: Apache-2.0
#pragma once
// The beta(f) characterization of paper section 5.1 (Fig. 19, eq. 9), run on a
// rig (simulated or not): at each fe in 45..55 Hz, step 0.5 Hz, with position
// feedback on, adjust beta until the table acceleration at fe is minimal,
// never below the stability guard's bound; then fit eq. 9's polynomial.
//
// The paper turned a knob by hand. Here the knob is turned by a secant search
// on the *complex* amplitude at fe (lock-in against the excitation's phase):
// near its zero the table response is close to affine in beta, a(b) ~ u + v b,
// so from the last two settings the next is the b minimizing |u + v b|,
//   b_next = b - Re(conj(v) a(b)) / |v|^2,  v = (a(b) - a(b_prev)) / (b - b_prev).
// Each setting is written to the running controller as a configuration change
// and measured after it settles, as on the real rig.
// The self-tuner is off throughout, whatever the configuration says: the
// characterization measures the design's beta, not a learned correction.
#include <functional>
#include <vector>

#include "identification/polyfit.hpp"
#include "sim/loop_setup.hpp"

namespace atmd {

struct BetaCharacterizationOptions {
  double f_lo_hz = 45.0, f_hi_hz = 55.0, step_hz = 0.5;
  double settle_s = 2.0;    // after start-up
  double resettle_s = 1.0;  // after each beta change
  double measure_s = 0.5;   // lock-in window
  int max_iterations = 8;
  double tolerance = 1e-4;  // beta change that ends the search [Ns/m]
  double margin = 0.0;      // keep beta this far above the guard's bound [Ns/m]
  // Every closed-loop pole of the exact sampled loop (analysis/frf.hpp) must
  // decay at least this fast [1/s]: the paper's "slight damping to ensure
  // stability", made explicit. The bound is found by bisection on beta.
  double min_decay_per_s = 0.1;
  int degree = 2;  // eq. 9 polynomial degree
  int threads = 2;
};

struct BetaPoint {
  double fe_hz = 0, beta = 0, a1_amp = 0, beta_min = 0;
  int iterations = 0;
  bool at_guard = false;   // the minimum lay beyond the guard's / stability bound
  double beta_stable = 0;  // smallest beta meeting min_decay_per_s
};

struct BetaCharacterization {
  std::vector<BetaPoint> points;
  PolyFit fit;          // centered at the controller's beta_poly_center_hz
  double fit_lift = 0;  // added to the fit so it respects every point's bound
};

// On the time-domain rig (or engine) simulation, lock-in measurements.
BetaCharacterization characterize_beta(const LoopSetup& setup,
                                       const BetaCharacterizationOptions& opt,
                                       const std::function<void(size_t, size_t)>& progress = {});

// The same procedure on the exact steady-state loop model: minimize |a1| at fe
// over beta by Brent's method. For plants whose lightly damped modes take
// tens of seconds to settle (the engine), where a time-domain search would
// spend minutes per point for the same answer.
BetaCharacterization characterize_beta_model(const LoopSetup& setup,
                                             const BetaCharacterizationOptions& opt);

// Smallest beta (position feedback, design frequency fe) for which every pole
// of the exact closed loop decays at min_decay_per_s or faster.
double stability_limited_beta(const LoopSetup& setup, double fe_hz, double min_decay_per_s,
                              double beta_lo, double beta_hi);

}  // namespace atmd
