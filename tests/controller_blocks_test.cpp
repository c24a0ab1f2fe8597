// SPDX-License-Identifier: Apache-2.0
// The float controller's blocks, each against a physical or mathematical fact.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "controller/chain_model.hpp"
#include "controller/coefficients.hpp"
#include "controller/control_window.hpp"
#include "controller/controller.hpp"
#include "controller/output_stage.hpp"
#include "controller/period_meter.hpp"
#include "controller/stability_guard.hpp"
#include "io/errors.hpp"
#include "sensors/adc.hpp"

namespace atmd {
namespace {

constexpr double kPi = std::numbers::pi;

// Runs the meter on a sine and returns the estimate after `seconds`.
PeriodEstimate measure(PeriodMeter& m, double f, double seconds, double amp, const Adc* adc,
                       double phase0 = 0.3) {
  const double Ts = 20e-6;
  PeriodEstimate e;
  for (long n = 0, N = std::lround(seconds / Ts); n < N; ++n) {
    double v = amp * std::sin(2 * kPi * f * n * Ts + phase0);
    if (adc) v = adc->convert(v).code * adc->lsb_v();
    e = m.step(v);
  }
  return e;
}

TEST(PeriodMeter, SteadyStateErrorBelowOneMilliHertz) {
  const ControllerConfig cfg;
  const Adc adc{24, 10.0};
  for (double f = 40.0; f <= 60.0 + 1e-9; f += 0.37) {
    for (const Adc* a : {static_cast<const Adc*>(nullptr), &adc}) {
      PeriodMeter m(cfg);
      const PeriodEstimate e = measure(m, f, 0.5, 3.0, a);
      ASSERT_TRUE(e.valid);
      EXPECT_LT(std::abs(e.fe_hz - f), 1e-3) << "f " << f << (a ? " quantized" : " clean");
    }
  }
}

TEST(PeriodMeter, SettlesWithinThreePeriodsOfAStep) {
  const ControllerConfig cfg;
  const double Ts = 20e-6;
  for (auto [f0, f1] : {std::pair{50.0, 47.0}, {47.0, 53.0}, {45.0, 55.0}, {55.0, 45.0}}) {
    PeriodMeter m(cfg);
    double phase = 0.0;
    long n = 0;
    for (; n < 20000; ++n) {  // 0.4 s at f0
      m.step(3.0 * std::sin(phase));
      phase += 2 * kPi * f0 * Ts;
    }
    const long step_at = n;
    long settled_at = -1;
    for (; n < step_at + 50000; ++n) {
      const PeriodEstimate e = m.step(3.0 * std::sin(phase));
      phase += 2 * kPi * f1 * Ts;
      const bool ok = e.valid && std::abs(e.fe_hz - f1) < 1e-3;
      if (ok && settled_at < 0) settled_at = n;
      if (!ok) settled_at = -1;
    }
    ASSERT_GE(settled_at, 0);
    EXPECT_LE((settled_at - step_at) * Ts, 3.0 / f1) << f0 << " -> " << f1;
  }
}

TEST(PeriodMeter, FlatOrRailReferenceTimesOut) {
  ControllerConfig cfg;
  for (double level : {0.0, 10.0, -10.0}) {
    PeriodMeter m(cfg);
    measure(m, 50.0, 0.2, 3.0, nullptr);
    ASSERT_TRUE(m.estimate().valid);
    PeriodEstimate e;
    for (long n = 0; n < std::lround(cfg.ref_timeout_s / cfg.Ts) + 2; ++n) e = m.step(level);
    EXPECT_FALSE(e.valid);
    EXPECT_TRUE(e.ref_lost);
    EXPECT_NEAR(e.fe_hz, 50.0, 1e-3);  // last value held for display
    // Recovery when the reference returns.
    const PeriodEstimate r = measure(m, 51.0, 0.2, 3.0, nullptr);
    EXPECT_TRUE(r.valid);
    EXPECT_NEAR(r.fe_hz, 51.0, 1e-3);
  }
}

TEST(PeriodMeter, HysteresisRejectsNoiseAroundZero) {
  // Noise well inside the hysteresis band never produces a crossing.
  ControllerConfig cfg;
  PeriodMeter m(cfg);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, cfg.ref_hysteresis_v / 5);
  PeriodEstimate e;
  for (int n = 0; n < 100000; ++n) e = m.step(g(rng));
  EXPECT_FALSE(e.valid);
}

TEST(Lowpass, ButterworthUnityDcAndHalfPowerAtCutoff) {
  const double Ts = 20e-6;
  for (double fc : {200.0, 900.0, 3000.0}) {
    const LowpassCoefficients c = butterworth_lowpass(std::tan(kPi * fc * Ts));
    const double dc = (c.b0 + c.b1 + c.b2) / (1 + c.a1 + c.a2);
    EXPECT_NEAR(dc, 1.0, 1e-12);
    const std::complex<double> zi = std::exp(std::complex<double>(0, -2 * kPi * fc * Ts));
    const auto h = (c.b0 + c.b1 * zi + c.b2 * zi * zi) / (1.0 + c.a1 * zi + c.a2 * zi * zi);
    EXPECT_NEAR(std::abs(h), 1.0 / std::sqrt(2.0), 1e-9);
    EXPECT_NEAR(std::arg(h), -kPi / 2, 1e-9);  // Butterworth: -90 degrees at the cutoff
  }
}

TEST(Lowpass, DirectForm1MatchesItsTransferFunction) {
  const double Ts = 20e-6, f = 50.0;
  const LowpassCoefficients c = butterworth_lowpass(std::tan(kPi * 800.0 * Ts));
  Lowpass lp;
  double yc = 0, ys = 0;
  const long N = 100000;  // 2 s, 100 periods: the 800 Hz transient is long gone
  for (long n = 0; n < N; ++n) {
    const double y = lp.step(std::sin(2 * kPi * f * n * Ts), c);
    if (n >= N / 2) {
      yc += y * std::cos(2 * kPi * f * n * Ts);
      ys += y * std::sin(2 * kPi * f * n * Ts);
    }
  }
  const std::complex<double> meas(2 * ys / (N / 2), 2 * yc / (N / 2));
  const std::complex<double> zi = std::exp(std::complex<double>(0, -2 * kPi * f * Ts));
  const auto h = (c.b0 + c.b1 * zi + c.b2 * zi * zi) / (1.0 + c.a1 * zi + c.a2 * zi * zi);
  EXPECT_NEAR(std::abs(meas - h), 0.0, 1e-6);
}

TEST(Coefficients, IntegratorPoleAndLowpassRuleGiveZeroNetPhase) {
  const ControllerConfig cfg;
  EXPECT_NEAR(integrator_pole(cfg), 0.999686, 1e-6);
  // The first-order rule leaves the position path within 0.05 degrees of
  // zero net phase over 40-60 Hz (the gain solve removes the rest).
  for (double f = 40.0; f <= 60.0; f += 1.0) {
    const CoefficientSet cs = compute_coefficients(cfg, f);
    const ChainResponse ch = chain_response(cfg, cs.lpf, cs.integrator_pole, f);
    EXPECT_LT(std::abs(std::arg(ch.x_path * ch.output)) * 180 / kPi, 0.05) << f;
  }
}

TEST(Scheduler, IdealChainGivesTheDesignGains) {
  // With the chain uncorrected, gains are the paper's formulas.
  ControllerConfig cfg;
  cfg.chain_compensation = false;
  const double fe = 47.0;
  const CoefficientSet cs = compute_coefficients(cfg, fe);
  EXPECT_NEAR(cs.gains.gamma, cfg.k2 * ((fe / cfg.fa_hz) * (fe / cfg.fa_hz) - 1), 1e-9);
  EXPECT_DOUBLE_EQ(cs.gains.g_primary, cs.gains.gamma);
  EXPECT_DOUBLE_EQ(cs.gains.g_velocity, cs.gains.beta);
  cfg.feedback = Feedback::Acceleration;
  const CoefficientSet ca = compute_coefficients(cfg, fe);
  const double we = 2 * kPi * fe;
  EXPECT_NEAR(ca.gains.alpha, cfg.k2 / (we * we) - cfg.m2(), 1e-12);
  EXPECT_EQ(ca.gains.gamma, 0.0);
}

TEST(Scheduler, CorrectedGainsRealizeTheDesignForceAtFe) {
  // Through the chain model, the corrected command reproduces the design
  // force -(gamma + j we beta) x plus the back-EMF cancellation, exactly.
  for (Feedback fb : {Feedback::Position, Feedback::Acceleration}) {
    ControllerConfig cfg;
    cfg.feedback = fb;
    for (double fe : {45.0, 50.0, 55.0}) {
      const CoefficientSet cs = compute_coefficients(cfg, fe);
      const ChainResponse ch = chain_response(cfg, cs.lpf, cs.integrator_pole, fe);
      const ScheduledGains& g = cs.gains;
      const cplx P = fb == Feedback::Position ? ch.x_path : ch.a_path;
      const cplx force = -(g.g_primary * P + g.g_velocity * ch.v_path) * ch.output + ch.back_emf;
      const double we = 2 * kPi * fe;
      const cplx design = -(g.gamma - g.alpha * we * we + cplx(0, we * g.beta));
      EXPECT_LT(std::abs(force - design), 1e-9 * std::abs(design) + 1e-9) << fe;
    }
  }
}

TEST(StabilityGuard, HurwitzTestOnKnownPolynomials) {
  // (s+1)(s+2)(s+3)(s+4) = s^4 + 10 s^3 + 35 s^2 + 50 s + 24: roots at -1..-4.
  const std::array<double, 5> d = {24, 50, 35, 10, 1};
  EXPECT_TRUE(hurwitz_with_margin(d, 0.0));
  EXPECT_TRUE(hurwitz_with_margin(d, 0.99));
  EXPECT_FALSE(hurwitz_with_margin(d, 1.01));
  // (s^2 + 1)(s + 1)^2: imaginary roots are not strictly stable.
  EXPECT_FALSE(hurwitz_with_margin({1, 2, 2, 2, 1}, 0.0));
}

TEST(StabilityGuard, BetaBoundSeparatesStableFromUnstable) {
  const ControllerConfig cfg;
  const double gamma = cfg.k2 * ((47.0 / cfg.fa_hz) * (47.0 / cfg.fa_hz) - 1);
  const GuardResult g = stability_beta_min(cfg, 0.0, gamma);
  ASSERT_TRUE(g.feasible);
  EXPECT_LT(g.beta_min, -cfg.guard_c2);  // the rig can lose all its absorber damping
  EXPECT_TRUE(hurwitz_with_margin(closed_loop_denominator(cfg, 0, g.beta_min + 1e-6, gamma),
                                  cfg.guard_sigma));
  EXPECT_FALSE(hurwitz_with_margin(closed_loop_denominator(cfg, 0, g.beta_min - 1e-3, gamma),
                                   cfg.guard_sigma));
  // Negative absorber stiffness (gamma < -k2) is never stable.
  EXPECT_FALSE(stability_beta_min(cfg, 0.0, -1.5 * cfg.k2).feasible);
}

TEST(ControlWindow, EdgesCountAsInsideAndHysteresisPreventsChatter) {
  const ControllerConfig cfg;
  ControlWindow w(cfg);
  EXPECT_TRUE(w.update(45.0 - 0.01, true, true));   // on the edge, jittering low
  EXPECT_TRUE(w.update(45.0 - 0.15, true, true));   // inside the hysteresis: stays on
  EXPECT_FALSE(w.update(45.0 - 0.25, true, true));  // beyond it: off
  EXPECT_FALSE(w.update(45.0 - 0.15, true, true));  // and does not come back until inside
  EXPECT_TRUE(w.update(45.0, true, true));
  EXPECT_FALSE(w.update(50.0, false, true));  // reference lost
  EXPECT_FALSE(w.update(50.0, true, false));  // guard: no stable gains
}

TEST(OutputStage, RampIsBumplessAndLimitsHold) {
  ControllerConfig cfg;
  OutputStage o(cfg);
  const double per_period = cfg.Ts / cfg.ramp_time_s;
  double prev = 0.0;
  for (int k = 0; k < 10000; ++k) {            // 0.2 s on
    const OutputResult r = o.step(4.0, true);  // 0.5 A command
    EXPECT_LE(r.ramp - prev, per_period + 1e-15);
    prev = r.ramp;
  }
  EXPECT_DOUBLE_EQ(prev, 1.0);
  const OutputResult big = o.step(100.0, true);  // 12.5 A requested
  EXPECT_TRUE(big.limited);
  EXPECT_DOUBLE_EQ(big.i_ref, cfg.i_limit_a);
  EXPECT_EQ(big.dac_code, 32767);  // 1 A = 10 V = full scale: saturates, never wraps
  const OutputResult neg = o.step(-100.0, true);
  EXPECT_EQ(neg.dac_code, -32768);
}

TEST(Controller, ReconfigureRejectsInvalidAndKeepsRunning) {
  Controller c(rig_controller_defaults());
  ControllerConfig bad = rig_controller_defaults();
  bad.window_lo_hz = 56.0;  // inverted window
  EXPECT_THROW(c.reconfigure(bad), InputError);
  EXPECT_EQ(c.config().window_lo_hz, 45.0);
  bad = rig_controller_defaults();
  bad.k2 = -1.0;
  EXPECT_THROW(c.reconfigure(bad), InputError);
}

}  // namespace
}  // namespace atmd
