// SPDX-License-Identifier: Apache-2.0
// Plants and their exact discretization.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>

#include "analysis/frf.hpp"
#include "analysis/frf_features.hpp"
#include "plant/discretize.hpp"
#include "plant/engine_plant.hpp"
#include "plant/rig_plant.hpp"
#include "plant/sampled_plant.hpp"

namespace atmd {
namespace {

TEST(PlantDiscretize, AffineHoldMatchesScalarClosedForm) {
  // dx/dt = a x + b u, u = u0 + s t: closed form over h.
  const double a = -3.0, b = 2.0, h = 0.01;
  Eigen::MatrixXd A(1, 1), B(1, 1);
  A << a;
  B << b;
  const AffineHoldStep st = discretize_affine_hold(A, B, h);
  const double e = std::exp(a * h);
  EXPECT_NEAR(st.Phi(0, 0), e, 1e-15);
  EXPECT_NEAR(st.Gamma0(0, 0), b * (e - 1) / a, 1e-15);
  // int_0^h e^{a(h-t)} t dt = (e^{ah} - 1 - a h) / a^2
  EXPECT_NEAR(st.Gamma1(0, 0), b * (e - 1 - a * h) / (a * a), 1e-15);
}

// Fine-step RK4 of the same continuous system with the same input signals
// (held command switching at the latency instant, ramped excitation), one
// control period at a time.
class Rk4Reference {
 public:
  Rk4Reference(const LinearPlant& p, double Ts, double lat, int substeps)
      : p_(p), Ts_(Ts), lat_(lat), sub_(substeps) {}
  void period(Eigen::VectorXd& x, double cmd_old, double cmd_new, double e0, double e1) const {
    auto f = [&](const Eigen::VectorXd& s, double tin, double cmd) {
      Eigen::VectorXd u(2);
      u(0) = e0 + (e1 - e0) * tin / Ts_;
      u(1) = cmd;
      return (p_.A * s + p_.B * u).eval();
    };
    // Sub-steps align with the latency instant so each RK4 step sees a smooth input.
    for (int seg = 0; seg < 2; ++seg) {
      const double t0 = seg ? lat_ : 0.0, t1 = seg ? Ts_ : lat_, cmd = seg ? cmd_new : cmd_old;
      const double h = (t1 - t0) / sub_;
      for (int k = 0; k < sub_; ++k) {
        const double t = t0 + k * h;
        const Eigen::VectorXd k1 = f(x, t, cmd);
        const Eigen::VectorXd k2 = f(x + 0.5 * h * k1, t + 0.5 * h, cmd);
        const Eigen::VectorXd k3 = f(x + 0.5 * h * k2, t + 0.5 * h, cmd);
        const Eigen::VectorXd k4 = f(x + h * k3, t + h, cmd);
        x += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
      }
    }
  }

 private:
  const LinearPlant& p_;
  double Ts_, lat_;
  int sub_;
};

TEST(PlantDiscretize, RigSimulationAgreesWithFineRk4) {
  const RigParams rp;
  const LinearPlant p = with_ac_coupling(rig_plant(rp, 50.0), {"a1", "a2"}, 0.5);
  const double Ts = 20e-6, lat = 5e-6;
  SampledPlant sp(p, Ts, lat, {1}, {0});
  const Rk4Reference rk(p, Ts, lat, 20);
  auto exc = [](double t) { return 3.0 * std::sin(2 * std::numbers::pi * 50.0 * t); };
  // A command that changes every period, with a step: both the current loop
  // (80 us) and the mechanics move.
  auto cmd = [](int n) { return n < 0 ? 0.0 : 0.3 * std::sin(0.02 * n) + (n > 500 ? 0.2 : 0.0); };
  const int periods = 3000;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(p.states()), xr = x;
  Eigen::VectorXd err = Eigen::VectorXd::Zero(p.states()), peak = err;
  Eigen::VectorXd ho(1), hn(1), r0(1), r1(1);
  for (int n = 0; n < periods; ++n) {
    ho(0) = cmd(n - 1);
    hn(0) = cmd(n);
    r0(0) = exc(n * Ts);
    r1(0) = exc((n + 1) * Ts);
    sp.step(x, ho, hn, r0, r1);
    rk.period(xr, ho(0), hn(0), r0(0), r1(0));
    err = err.cwiseMax((x - xr).cwiseAbs());
    peak = peak.cwiseMax(xr.cwiseAbs());
  }
  // Relative to each state's peak over the run: the exact discretization and
  // a 1 ns RK4 differ by RK4's own truncation and rounding only.
  for (int k = 0; k < p.states(); ++k) {
    ASSERT_GT(peak(k), 0.0) << p.state_names[static_cast<size_t>(k)];
    EXPECT_LT(err(k) / peak(k), 1e-6) << p.state_names[static_cast<size_t>(k)];
  }
}

TEST(PlantFrf, EngineFeaturesMatchThePaper) {
  const EngineParams ep;
  const LinearPlant p = engine_plant(ep);
  const int ix1 = p.output_index("x1");
  auto mag = [&](double f) { return std::abs(frequency_response(p, 0, ix1, f)); };
  const FrfFeatures ft = find_frf_features(mag, 0.5, 100.0);
  ASSERT_EQ(ft.peaks.size(), 2u);
  ASSERT_EQ(ft.notches.size(), 1u);
  EXPECT_NEAR(ft.peaks[0].f_hz, 2.0, 0.3);
  EXPECT_NEAR(ft.peaks[1].f_hz, 54.8, 0.3);
  EXPECT_NEAR(ft.notches[0].f_hz, 50.0, 0.3);
  // Passive absorber holds 20 um only in about 50 +- 0.5 Hz (paper; doc/physics.md §2.1).
  const auto band =
      band_below([&](double f) { return ep.force_amplitude * mag(f); }, 50.0, 20e-6, 40.0, 54.0);
  EXPECT_NEAR(band.first, 49.5, 0.1);
  EXPECT_NEAR(band.second, 50.5, 0.1);
}

TEST(PlantFrf, RigWithCoilOpenMatchesTable2Model) {
  RigParams rp;
  rp.coil_open = true;
  const LinearPlant p0 = rig_plant(rp, 50.0);
  const int ix1 = p0.output_index("x1");
  auto mag = [&](double f) { return std::abs(frequency_response(rig_plant(rp, f), 0, ix1, f)); };
  const FrfFeatures ft = find_frf_features(mag, 5.0, 100.0);
  ASSERT_EQ(ft.peaks.size(), 2u);
  ASSERT_EQ(ft.notches.size(), 1u);
  EXPECT_GE(ft.peaks[0].f_hz, 10.0);
  EXPECT_LE(ft.peaks[0].f_hz, 11.0);
  EXPECT_GE(ft.peaks[1].f_hz, 55.0);
  EXPECT_LE(ft.peaks[1].f_hz, 57.0);
  EXPECT_GE(ft.notches[0].f_hz, 49.5);
  EXPECT_LE(ft.notches[0].f_hz, 50.5);
}

TEST(PlantFrf, TransmissibilityIsUnityAtLowFrequency) {
  // The absorber follows its base far below its resonance: x2/x1 -> 1.
  const LinearPlant p = engine_plant(EngineParams{});
  const auto x1 = frequency_response(p, 0, p.output_index("x1"), 0.5);
  const auto x2 = frequency_response(p, 0, p.output_index("x2"), 0.5);
  EXPECT_NEAR(std::abs(x2 / x1), 1.0, 1e-3);
}

TEST(PlantRig, ClampedAmplifierStepStaysWithinSupply) {
  // A command far beyond what the supply can drive: the clamped path runs and
  // the coil current rises no faster than Vsup / L allows.
  const RigParams rp;
  const LinearPlant p = rig_plant(rp, 50.0);
  SampledPlant sp(p, 20e-6, 5e-6, {1}, {0}, AmplifierClamp{5, 1, rp.Kp, rp.L, rp.Vsup});
  Eigen::VectorXd x = Eigen::VectorXd::Zero(6), h0(1), h1(1), r(1);
  h0 << 0.0;
  h1 << 10.0;  // 10 A command: Kp * 10 = 136 V >> 24 V
  r << 0.0;
  sp.step(x, h0, h1, r, r);
  EXPECT_EQ(sp.clamped_periods(), 1);
  EXPECT_GT(x(5), 0.0);
  EXPECT_LE(x(5), rp.Vsup / rp.L * 15e-6 * 1.001);
}

}  // namespace
}  // namespace atmd
