// SPDX-License-Identifier: Apache-2.0
// Tests of the identification procedures (doc/physics.md §4): Nelder–Mead,
// spring identification (paper eq. 8), damping reverse fit, beta polynomial.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <iostream>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "identification/brent_minimize.hpp"
#include "identification/damping_fit.hpp"
#include "identification/nelder_mead.hpp"
#include "identification/polyfit.hpp"
#include "identification/spring_identification.hpp"
#include "io/errors.hpp"

namespace atmd {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// ---------------------------------------------------------------- Nelder–Mead

TEST(IdentificationNelderMead, RosenbrockFromClassicStart) {
  auto rosenbrock = [](const Eigen::VectorXd& x) {
    return 100.0 * std::pow(x(1) - x(0) * x(0), 2) + std::pow(1.0 - x(0), 2);
  };
  const NelderMeadResult r = nelder_mead(rosenbrock, Eigen::Vector2d(-1.2, 1.0));
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x(0), 1.0, 1e-3);
  EXPECT_NEAR(r.x(1), 1.0, 1e-3);
  EXPECT_LT(r.fval, 1e-6);
  // MATLAB's documented fminsearch run on this problem: 85 iterations, 159
  // evaluations. Matching them shows the same algorithm, not just a minimizer.
  EXPECT_EQ(r.iterations, 85);
  EXPECT_EQ(r.evaluations, 159);
}

TEST(IdentificationNelderMead, QuadraticBowlExactly) {
  auto bowl = [](const Eigen::VectorXd& x) {
    return std::pow(x(0) - 3.0, 2) + 2.0 * std::pow(x(1) + 1.0, 2) + 0.5 * std::pow(x(2) - 2.0, 2);
  };
  NelderMeadOptions opt;
  opt.tol_x = 1e-12;
  opt.tol_fun = 1e-20;
  opt.max_iterations = 5000;
  opt.max_evaluations = 10000;
  const NelderMeadResult r = nelder_mead(bowl, Eigen::Vector3d(0.0, 0.0, 0.0), opt);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x(0), 3.0, 1e-9);
  EXPECT_NEAR(r.x(1), -1.0, 1e-9);
  EXPECT_NEAR(r.x(2), 2.0, 1e-9);
  EXPECT_LT(r.fval, 1e-18);
}

TEST(IdentificationNelderMead, NaNIsTreatedAsInfeasible) {
  // Minimum at the edge of the domain the objective rejects with NaN.
  auto f = [](const Eigen::VectorXd& x) {
    return x(0) < 0.5 ? std::numeric_limits<double>::quiet_NaN() : std::pow(x(0) - 0.5, 2) + 1.0;
  };
  const NelderMeadResult r = nelder_mead(f, Eigen::VectorXd::Constant(1, 2.0));
  EXPECT_TRUE(std::isfinite(r.fval));
  EXPECT_GE(r.x(0), 0.5);
  EXPECT_NEAR(r.x(0), 0.5, 1e-3);
}

TEST(IdentificationNelderMead, ReportsIterationLimit) {
  auto f = [](const Eigen::VectorXd& x) { return x.squaredNorm(); };
  NelderMeadOptions opt;
  opt.max_iterations = 5;
  const NelderMeadResult r = nelder_mead(f, Eigen::Vector2d(10.0, -7.0), opt);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 5);
}

TEST(IdentificationNelderMead, RejectsBadStart) {
  auto f = [](const Eigen::VectorXd& x) { return x.squaredNorm(); };
  EXPECT_THROW(nelder_mead(f, Eigen::VectorXd()), InputError);
  EXPECT_THROW(nelder_mead(f, Eigen::Vector2d(1.0, std::nan(""))), InputError);
}

TEST(IdentificationBrent, FindsInteriorMinimum) {
  const BrentResult r =
      brent_minimize([](double x) { return std::cos(x); }, 3.0, 4.0, BrentOptions{1e-10, 500});
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x, std::numbers::pi, 1e-8);
  EXPECT_THROW(brent_minimize([](double x) { return x; }, 1.0, 1.0), InputError);
}

// ------------------------------------------------------ spring identification

// |T| of a damped SDOF on a moving base; mass M = dynamic + added mass.
double base_transmissibility(double k, double mass, double c, double w) {
  return std::abs(std::complex<double>(k, w * c) / std::complex<double>(k - mass * w * w, w * c));
}

// The frequency of maximum |T| located numerically, as a sweep would measure
// it: golden-section search around the undamped resonance.
double measured_peak_hz(double k, double mass, double c) {
  const double wn = std::sqrt(k / mass);
  double a = 0.8 * wn;
  double b = 1.2 * wn;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  while (b - a > 1e-12 * wn) {
    const double x1 = b - g * (b - a);
    const double x2 = a + g * (b - a);
    if (base_transmissibility(k, mass, c, x1) > base_transmissibility(k, mass, c, x2)) {
      b = x2;
    } else {
      a = x1;
    }
  }
  return 0.5 * (a + b) / kTwoPi;
}

struct SpringTruth {
  double k = 40714.0;                                // paper Table 2
  double m = 40714.0 / std::pow(kTwoPi * 104.0, 2);  // bare resonance 104 Hz
  double c = 0.5;                                    // small damping, Ns/m
  std::vector<double> dm{0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4};
};

std::vector<double> synthetic_peaks(const SpringTruth& t, double noise_hz, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_hz);
  std::vector<double> f;
  for (double dm : t.dm) f.push_back(measured_peak_hz(t.k, t.m + dm, t.c) + noise(rng));
  return f;
}

TEST(IdentificationSpring, DampedPeakIsCloseToUndampedResonance) {
  // Base-excitation peak sits at r = sqrt(sqrt(1 + 8 zeta^2) - 1)/(2 zeta) < 1.
  const SpringTruth t;
  for (double dm : t.dm) {
    const double mass = t.m + dm;
    const double zeta = t.c / (2.0 * std::sqrt(t.k * mass));
    const double r = std::sqrt(std::sqrt(1.0 + 8.0 * zeta * zeta) - 1.0) / (2.0 * zeta);
    const double fn = std::sqrt(t.k / mass) / kTwoPi;
    EXPECT_NEAR(measured_peak_hz(t.k, mass, t.c), r * fn, 1e-7 * fn);
    EXPECT_LT(fn - r * fn, 2e-3);  // ~zeta^2*fn: under 5 % of the 0.05 Hz noise
  }
}

TEST(IdentificationSpring, RecoversNoiseFreeDampedTruth) {
  const SpringTruth t;
  const std::vector<double> f = synthetic_peaks(t, 0.0, 1);
  const SpringIdentification id = identify_spring(t.dm, f);
  EXPECT_TRUE(id.converged);
  // Only the damping's peak shift separates data from model: ~1e-5 relative.
  EXPECT_NEAR(id.stiffness / t.k, 1.0, 1e-4);
  EXPECT_NEAR(id.dynamic_mass / t.m, 1.0, 1e-4);
  EXPECT_LT(id.residual_rms_hz, 1e-3);
}

TEST(IdentificationSpring, RecoversTruthWithinOnePercentOverSeeds) {
  const SpringTruth t;
  const double dm_truth = mass_to_add(t.k, t.m, 50.0);
  EXPECT_NEAR(dm_truth, 0.317, 0.001);
  double worst_k = 0.0, worst_m = 0.0, worst_dm = 0.0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const std::vector<double> f = synthetic_peaks(t, 0.05, seed);
    const SpringIdentification id = identify_spring(t.dm, f);
    EXPECT_TRUE(id.converged) << "seed " << seed;
    const double ek = std::abs(id.stiffness / t.k - 1.0);
    const double em = std::abs(id.dynamic_mass / t.m - 1.0);
    const double edm = std::abs(mass_to_add(id.stiffness, id.dynamic_mass, 50.0) / dm_truth - 1.0);
    EXPECT_LT(ek, 0.01) << "seed " << seed;
    EXPECT_LT(em, 0.01) << "seed " << seed;
    EXPECT_LT(edm, 0.01) << "seed " << seed;
    // Residual RMS estimates the 0.05 Hz noise (9 points, 2 parameters).
    EXPECT_GT(id.residual_rms_hz, 0.005) << "seed " << seed;
    EXPECT_LT(id.residual_rms_hz, 0.12) << "seed " << seed;
    worst_k = std::max(worst_k, ek);
    worst_m = std::max(worst_m, em);
    worst_dm = std::max(worst_dm, edm);
  }
  std::cout << "[ measured ] spring, 20 seeds, worst relative error: k " << worst_k << ", m "
            << worst_m << ", mass_to_add(50 Hz) " << worst_dm << "\n";
}

TEST(IdentificationSpring, UserGuessConvergesToSameOptimum) {
  const SpringTruth t;
  const std::vector<double> f = synthetic_peaks(t, 0.05, 7);
  const SpringIdentification automatic = identify_spring(t.dm, f);
  SpringIdentificationOptions opt;
  opt.guess = SpringGuess{30000.0, 0.2};  // 26 % and 110 % off
  const SpringIdentification guided = identify_spring(t.dm, f, opt);
  EXPECT_TRUE(guided.converged);
  EXPECT_NEAR(guided.stiffness / automatic.stiffness, 1.0, 1e-6);
  EXPECT_NEAR(guided.dynamic_mass / automatic.dynamic_mass, 1.0, 1e-6);
}

TEST(IdentificationSpring, LinearInitialGuessIsExactOnExactData) {
  const SpringTruth t;
  std::vector<double> f;
  for (double dm : t.dm) f.push_back(std::sqrt(t.k / (t.m + dm)) / kTwoPi);
  const SpringGuess g = spring_initial_guess(t.dm, f);
  EXPECT_NEAR(g.stiffness / t.k, 1.0, 1e-9);
  EXPECT_NEAR(g.dynamic_mass / t.m, 1.0, 1e-9);
}

TEST(IdentificationSpring, MassToAddFor50Hz) {
  // Table 2: k2 = 40714 N/m tunes 0.4125 kg to 50 Hz.
  EXPECT_NEAR(mass_to_add(40714.0, 0.0, 50.0), 0.4125, 0.0002);
  EXPECT_THROW(mass_to_add(40714.0, 0.5, 50.0), InputError);  // too soft
  EXPECT_THROW(mass_to_add(-1.0, 0.1, 50.0), InputError);
  EXPECT_THROW(mass_to_add(40714.0, 0.1, 0.0), InputError);
}

TEST(IdentificationSpring, RejectsBadInput) {
  const std::vector<double> dm{0.0, 0.1, 0.2};
  const std::vector<double> f{104.0, 80.0, 65.0};
  const std::vector<double> empty;
  EXPECT_THROW(identify_spring(empty, empty), InputError);
  EXPECT_THROW(identify_spring(std::vector<double>{0.1}, std::vector<double>{70.0}), InputError);
  EXPECT_THROW(identify_spring(std::vector<double>{0.1, 0.1}, std::vector<double>{70.0, 70.1}),
               InputError);
  EXPECT_THROW(identify_spring(dm, std::vector<double>{104.0, 80.0}), InputError);
  EXPECT_THROW(identify_spring(dm, std::vector<double>{104.0, std::nan(""), 65.0}), InputError);
  EXPECT_THROW(identify_spring(dm, std::vector<double>{104.0, -80.0, 65.0}), InputError);
  EXPECT_THROW(identify_spring(dm, std::vector<double>{104.0, 0.0, 65.0}), InputError);
  EXPECT_THROW(identify_spring(std::vector<double>{0.0, -0.1, 0.2}, f), InputError);
  EXPECT_THROW(identify_spring(std::vector<double>{0.0, INFINITY, 0.2}, f), InputError);
  // Frequency rising with added mass is not a spring-mass system.
  EXPECT_THROW(identify_spring(dm, std::vector<double>{65.0, 80.0, 104.0}), InputError);
  SpringIdentificationOptions opt;
  opt.guess = SpringGuess{-5.0, 0.1};
  EXPECT_THROW(identify_spring(dm, f, opt), InputError);
}

// --------------------------------------------------------------- damping fit

struct Sweep {
  std::vector<double> f, mag, phase;
};

// Transmissibility sampled on [f_lo, f_hi] with multiplicative magnitude
// noise (sensor gain error) of relative standard deviation `noise`.
Sweep sweep(double k, double m, double c, double f_lo, double f_hi, double step, double noise,
            uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  Sweep s;
  const int count = static_cast<int>(std::lround((f_hi - f_lo) / step));
  for (int i = 0; i <= count; ++i) {
    const double f = f_lo + step * i;
    const std::complex<double> t = absorber_transmissibility(k, m, c, f);
    s.f.push_back(f);
    s.mag.push_back(std::abs(t) * (1.0 + noise * n01(rng)));
    s.phase.push_back(std::arg(t));
  }
  return s;
}

TEST(IdentificationDamping, TransmissibilityModelFacts) {
  // Tuned at 50 Hz: |T(50 Hz)| = sqrt(1 + (k/(w c))^2), about m*w/c.
  const double k = 40714.0, m = 0.4125, c = 7.0;
  const double w = std::sqrt(k / m);
  const std::complex<double> t = absorber_transmissibility(k, m, c, w / kTwoPi);
  EXPECT_NEAR(std::abs(t), std::hypot(1.0, k / (w * c)), 1e-9);
  EXPECT_NEAR(std::abs(absorber_transmissibility(k, m, c, 1e-3)), 1.0, 1e-6);
}

TEST(IdentificationDamping, RecoversExactDamping) {
  const Sweep s = sweep(40714.0, 0.4125, 7.0, 40.0, 60.0, 0.1, 0.0, 1);
  const DampingFit fit = fit_damping(40714.0, 0.4125, s.f, s.mag);
  EXPECT_NEAR(fit.damping, 7.0, 1e-6);
  EXPECT_LT(fit.residual_rms_db, 1e-6);
  const DampingFit with_phase = fit_damping(40714.0, 0.4125, s.f, s.mag, s.phase);
  EXPECT_NEAR(with_phase.damping, 7.0, 1e-6);
  EXPECT_LT(with_phase.residual_rms_phase_rad, 1e-8);
}

TEST(IdentificationDamping, RigDampingWithinFivePercentOverSeeds) {
  const double k = 40714.0, m = 0.4125, c = 7.0;
  double worst = 0.0, worst_phase = 0.0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const Sweep s = sweep(k, m, c, 40.0, 60.0, 0.1, 0.02, seed);
    const DampingFit fit = fit_damping(k, m, s.f, s.mag);
    const double e = std::abs(fit.damping / c - 1.0);
    EXPECT_LT(e, 0.05) << "seed " << seed;
    // 2 % magnitude noise is 0.17 dB RMS; the fit should explain all but that.
    EXPECT_NEAR(fit.residual_rms_db, 20.0 * std::log10(1.02), 0.05) << "seed " << seed;
    const DampingFit fp = fit_damping(k, m, s.f, s.mag, s.phase);
    const double ep = std::abs(fp.damping / c - 1.0);
    EXPECT_LT(ep, 0.05) << "seed " << seed;
    worst = std::max(worst, e);
    worst_phase = std::max(worst_phase, ep);
  }
  std::cout << "[ measured ] rig c = 7 Ns/m, 10 seeds, worst relative error: magnitude only "
            << worst << ", with phase " << worst_phase << "\n";
}

TEST(IdentificationDamping, EngineAbsorberDampingOverSeeds) {
  // c = 2.7 Ns/m on 10 kg at 50 Hz: Q ~ 1160, half-power bandwidth 0.043 Hz, so
  // the sweep needs 0.01 Hz steps to see the peak that determines c.
  const double k = 986960.0, m = 10.0, c = 2.7;
  double worst = 0.0;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    const Sweep s = sweep(k, m, c, 40.0, 60.0, 0.01, 0.02, seed);
    const DampingFit fit = fit_damping(k, m, s.f, s.mag);
    const double e = std::abs(fit.damping / c - 1.0);
    EXPECT_LT(e, 0.05) << "seed " << seed;
    worst = std::max(worst, e);
  }
  std::cout << "[ measured ] engine c = 2.7 Ns/m, 5 seeds, worst relative error " << worst << "\n";
}

TEST(IdentificationDamping, FitsDampingAndStiffnessFromMassOnly) {
  const double k = 40714.0, m = 0.4125, c = 7.0;
  double worst_c = 0.0, worst_k = 0.0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const Sweep s = sweep(k, m, c, 40.0, 60.0, 0.1, 0.02, seed);
    const DampingFit fit = fit_damping_and_stiffness(m, s.f, s.mag);
    const double ec = std::abs(fit.damping / c - 1.0);
    const double ek = std::abs(fit.stiffness / k - 1.0);
    EXPECT_LT(ec, 0.05) << "seed " << seed;
    EXPECT_LT(ek, 0.002) << "seed " << seed;  // 0.1 % in tuning frequency
    worst_c = std::max(worst_c, ec);
    worst_k = std::max(worst_k, ek);
  }
  // A poor user guess (resonance 10 % off) still lands on the same optimum.
  const Sweep s = sweep(k, m, c, 40.0, 60.0, 0.1, 0.02, 3);
  const DampingFit a = fit_damping_and_stiffness(m, s.f, s.mag);
  const DampingFit b = fit_damping_and_stiffness(m, s.f, s.mag, {}, k * 1.21);
  EXPECT_NEAR(b.stiffness / a.stiffness, 1.0, 1e-6);
  EXPECT_NEAR(b.damping / a.damping, 1.0, 1e-4);
  std::cout << "[ measured ] rig (c, k) from m only, 10 seeds, worst relative error: c " << worst_c
            << ", k " << worst_k << "\n";
}

TEST(IdentificationDamping, EngineDampingAndStiffnessFromMassOnly) {
  const double k = 986960.0, m = 10.0, c = 2.7;
  const Sweep s = sweep(k, m, c, 40.0, 60.0, 0.01, 0.02, 11);
  const DampingFit fit = fit_damping_and_stiffness(m, s.f, s.mag);
  EXPECT_NEAR(fit.damping / c, 1.0, 0.05);
  EXPECT_NEAR(fit.stiffness / k, 1.0, 1e-4);
}

TEST(IdentificationDamping, RejectsBadInput) {
  const std::vector<double> f{45.0, 50.0, 55.0};
  const std::vector<double> mag{1.5, 18.0, 1.2};
  const std::vector<double> empty;
  EXPECT_THROW(fit_damping(40714.0, 0.4125, empty, empty), InputError);
  EXPECT_THROW(fit_damping(0.0, 0.4125, f, mag), InputError);
  EXPECT_THROW(fit_damping(40714.0, -1.0, f, mag), InputError);
  EXPECT_THROW(fit_damping(40714.0, 0.4125, f, std::vector<double>{1.5, 18.0}), InputError);
  EXPECT_THROW(fit_damping(40714.0, 0.4125, f, std::vector<double>{1.5, 0.0, 1.2}), InputError);
  EXPECT_THROW(fit_damping(40714.0, 0.4125, f, std::vector<double>{1.5, std::nan(""), 1.2}),
               InputError);
  EXPECT_THROW(fit_damping(40714.0, 0.4125, std::vector<double>{45.0, -50.0, 55.0}, mag),
               InputError);
  EXPECT_THROW(fit_damping(40714.0, 0.4125, f, mag, std::vector<double>{0.0}), InputError);
  EXPECT_THROW(fit_damping_and_stiffness(0.4125, std::vector<double>{45.0, 50.0},
                                         std::vector<double>{1.5, 18.0}),
               InputError);
  EXPECT_THROW(fit_damping_and_stiffness(0.4125, f, mag, {}, -3.0), InputError);
}

// ------------------------------------------------------------------- polyfit

TEST(IdentificationPolyfit, RecoversExactCubic) {
  const std::vector<double> p_true{1.5, -2.0, 0.25, -0.01};
  std::vector<double> x, y;
  for (double f = 45.0; f <= 55.0 + 1e-9; f += 0.5) {
    x.push_back(f);
    const double u = f - 50.0;
    y.push_back(p_true[0] + u * (p_true[1] + u * (p_true[2] + u * p_true[3])));
  }
  const PolyFit fit = polyfit(x, y, 3);
  ASSERT_EQ(fit.coefficients.size(), 4);
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(fit.coefficients(i), p_true[static_cast<size_t>(i)], 1e-9);
  EXPECT_LT(fit.residual_max, 1e-9);
  EXPECT_NEAR(polyval(fit, 52.3),
              p_true[0] + 2.3 * (p_true[1] + 2.3 * (p_true[2] + 2.3 * p_true[3])), 1e-9);
  // Expanding about 0 Hz is the badly conditioned form; QR still represents it.
  const PolyFit about_zero = polyfit(x, y, 3, 0.0);
  EXPECT_NEAR(polyval(about_zero, 52.3), polyval(fit, 52.3), 1e-7);
}

TEST(IdentificationPolyfit, NoisyLinearBeta) {
  // beta(fe) = -(7 + 0.3*(fe - 50)) sampled 45..55 Hz every 0.5 Hz with
  // 0.05 Ns/m noise: standard errors are 0.011 (p0) and 0.0036 (p1); the
  // tolerances are about 5 sigma.
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.05);
    std::vector<double> x, y;
    for (int i = 0; i <= 20; ++i) {
      const double f = 45.0 + 0.5 * i;
      x.push_back(f);
      y.push_back(-(7.0 + 0.3 * (f - 50.0)) + noise(rng));
    }
    const PolyFit fit = polyfit(x, y, 1);
    EXPECT_NEAR(fit.coefficients(0), -7.0, 0.055) << "seed " << seed;
    EXPECT_NEAR(fit.coefficients(1), -0.3, 0.018) << "seed " << seed;
    EXPECT_GT(fit.residual_rms, 0.02) << "seed " << seed;
    EXPECT_LT(fit.residual_rms, 0.08) << "seed " << seed;
    EXPECT_GE(fit.residual_max, fit.residual_rms);
  }
}

TEST(IdentificationPolyfit, RejectsBadInput) {
  const std::vector<double> x{45.0, 50.0, 55.0};
  const std::vector<double> y{-5.5, -7.0, -8.5};
  EXPECT_THROW(polyfit(x, y, 3), InputError);  // 3 points, 4 coefficients
  EXPECT_THROW(polyfit(x, y, -1), InputError);
  EXPECT_THROW(polyfit(x, std::vector<double>{-5.5, -7.0}, 1), InputError);
  EXPECT_THROW(polyfit(x, std::vector<double>{-5.5, std::nan(""), -8.5}, 1), InputError);
  EXPECT_THROW(polyfit(std::vector<double>{50.0, 50.0, 55.0}, y, 2), InputError);  // 2 distinct x
  const std::vector<double> empty;
  EXPECT_THROW(polyfit(empty, empty, 0), InputError);
}

}  // namespace
}  // namespace atmd
