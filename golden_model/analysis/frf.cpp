// SPDX-License-Identifier: Apache-2.0
#include "analysis/frf.hpp"

#include <numbers>
#include <unsupported/Eigen/MatrixFunctions>

#include "controller/coefficients.hpp"
#include "plant/discretize.hpp"

namespace atmd {

using cd = std::complex<double>;

std::complex<double> frequency_response(const LinearPlant& p, int input, int output, double f) {
  const double w = 2.0 * std::numbers::pi * f;
  const int n = p.states();
  const Eigen::MatrixXcd M = cd(0, w) * Eigen::MatrixXcd::Identity(n, n) - p.A.cast<cd>();
  const Eigen::VectorXcd x = M.partialPivLu().solve(p.B.col(input).cast<cd>());
  return (p.C.row(output).cast<cd>() * x)(0) + p.D(output, input);
}

LinearPlant loop_plant(const LoopSetup& s, double f) {
  return s.kind == PlantKind::Rig ? rig_plant(s.rig, f) : engine_plant(s.engine);
}

SampledLoopModel::SampledLoopModel(const LoopSetup& setup, double fe_design,
                                   const TunerCorrection& correction)
    : setup_(setup), fe_design_(fe_design), correction_(correction) {}

SampledLoopModel::Loop SampledLoopModel::build(double f) const {
  const ControllerConfig& cfg = setup_.controller;
  const double T = cfg.Ts, lat = cfg.output_latency_s;
  Loop L;
  L.plant =
      with_ac_coupling(loop_plant(setup_, f), {"a1", "a2"}, setup_.boundary.accel.ac_corner_hz);
  const LinearPlant& P = L.plant;
  const int n = P.states();
  L.n_plant = n;
  const AffineHoldStep s1 = discretize_affine_hold(P.A, P.B, lat);
  const AffineHoldStep s2 = discretize_affine_hold(P.A, P.B, T - lat);
  L.Phi = s2.Phi * s1.Phi;
  L.Ap = P.A;
  L.Bp_e = P.B.col(0);
  const Eigen::VectorXd G_prev = s2.Phi * s1.Gamma0.col(1);
  const Eigen::VectorXd G_new = s2.Gamma0.col(1);

  // Controller, frozen at the design frequency.
  const CoefficientSet cs = compute_coefficients(cfg, fe_design_, correction_);
  const LowpassCoefficients& c = cs.lpf;
  const double p = cs.integrator_pole;
  // Per channel: state [a(n-1), a(n-2), y(n-1), y(n-2), v(n-1), x(n-1)], input a(n).
  Eigen::MatrixXd est(3, 7);  // rows: y (filtered a), v, x
  est.setZero();
  est.row(0) << c.b1, c.b2, -c.a1, -c.a2, 0, 0, c.b0;
  est.row(1) = T * est.row(0);
  est(1, 4) += p;
  est.row(2) = T * est.row(1);
  est(2, 5) += p;
  Eigen::MatrixXd upd = Eigen::MatrixXd::Zero(6, 7);
  upd(0, 6) = 1.0;  // a(n-1) <- a(n)
  upd(1, 0) = 1.0;  // a(n-2) <- a(n-1)
  upd.row(2) = est.row(0);
  upd(3, 2) = 1.0;
  upd.row(4) = est.row(1);
  upd.row(5) = est.row(2);

  // Feedback law on the two channels' estimates -> held input.
  const ScheduledGains& g = cs.gains;
  const double to_input = cfg.actuator == Actuator::VcmCurrentAmplifier ? 1.0 / cfg.Kf : 1.0;
  const int prow = cfg.feedback == Feedback::Position ? 2 : 0;
  const Eigen::RowVectorXd law =
      -(g.g_primary * est.row(prow) + g.g_velocity * est.row(1)) * to_input;
  // Channel c uses loop-state columns of its own 6 states and its own input.
  const int nc = 12, N = n + 1 + nc;
  Eigen::MatrixXd Ku = Eigen::MatrixXd::Zero(1, nc + 2);  // over [s0, s1, a0, a1]
  const bool rel = cfg.measurement == Measurement::Relative;
  Ku.block(0, 6, 1, 6) = law.head(6);
  Ku(0, nc + 1) = law(6);
  if (rel) {
    Ku.block(0, 0, 1, 6) = -law.head(6);
    Ku(0, nc) = -law(6);
  }
  // Sampled accelerometer signals in terms of the loop state and excitation.
  const int ia1 = P.output_index("a1_ac"), ia2 = P.output_index("a2_ac");
  Eigen::MatrixXd Ca = Eigen::MatrixXd::Zero(2, N);
  Eigen::VectorXd Da = Eigen::VectorXd::Zero(2);
  for (int k = 0; k < 2; ++k) {
    const int row = k == 0 ? ia1 : ia2;
    Ca.block(k, 0, 1, n) = P.C.row(row);
    Ca(k, n) = P.D(row, 1);
    Da(k) = P.D(row, 0);
  }
  // u[n] = Ku_s s + Ku_a (Ca xi + Da e)
  Eigen::MatrixXd Us = Eigen::MatrixXd::Zero(1, N);
  Us.block(0, n + 1, 1, nc) = Ku.block(0, 0, 1, nc);
  const Eigen::RowVectorXd Ua = Ku.block(0, nc, 1, 2);
  const Eigen::RowVectorXd U = Us + Ua * Ca;  // times xi
  const double Ue = (Ua * Da)(0);             // times e

  L.A = Eigen::MatrixXd::Zero(N, N);
  L.A.topLeftCorner(n, n) = L.Phi;
  L.A.block(0, n, n, 1) = G_prev;
  L.A.topRows(n) += G_new * U;
  L.A.row(n) = U;
  for (int ch = 0; ch < 2; ++ch) {
    const int off = n + 1 + 6 * ch;
    Eigen::MatrixXd sel = Eigen::MatrixXd::Zero(6, N);
    sel.block(0, off, 6, 6) = Eigen::MatrixXd::Identity(6, 6);
    L.A.block(off, 0, 6, N) = upd.leftCols(6) * sel + upd.col(6) * Ca.row(ch);
  }
  // Direct excitation terms (other than E): through u and the accelerometer feed.
  L.C = Eigen::MatrixXd::Zero(P.outputs(), N);
  L.C.leftCols(n) = P.C;
  L.C.col(n) = P.D.col(1);
  L.Dexc = Eigen::MatrixXd::Zero(N + P.outputs(), 1);
  L.Dexc.topRows(n) = G_new * Ue;
  L.Dexc(n, 0) = Ue;
  for (int ch = 0; ch < 2; ++ch) L.Dexc.block(n + 1 + 6 * ch, 0, 6, 1) = upd.col(6) * Da(ch);
  L.Dexc.bottomRows(P.outputs()) = P.D.col(0);
  return L;
}

std::complex<double> SampledLoopModel::response(const std::string& output, double f) const {
  return solve(f, output);
}

std::complex<double> SampledLoopModel::held_input_response(double f) const { return solve(f, ""); }

std::complex<double> SampledLoopModel::solve(double f, const std::string& output) const {
  const Loop L = build(f);
  const double w = 2.0 * std::numbers::pi * f, T = setup_.controller.Ts;
  const int n = L.n_plant, N = static_cast<int>(L.A.rows());
  const cd z = std::exp(cd(0, w * T));
  // Exact sinusoidal excitation over one period.
  const Eigen::MatrixXcd In = Eigen::MatrixXcd::Identity(n, n);
  const Eigen::VectorXcd E = (cd(0, w) * In - L.Ap.cast<cd>())
                                 .partialPivLu()
                                 .solve((z * In - L.Phi.cast<cd>()) * L.Bp_e.cast<cd>());
  Eigen::VectorXcd B = L.Dexc.topRows(N).cast<cd>();
  B.head(n) += E;
  const Eigen::VectorXcd xi =
      (z * Eigen::MatrixXcd::Identity(N, N) - L.A.cast<cd>()).partialPivLu().solve(B);
  // The held input u[n-1] is a loop state; its phasor times z is u[n].
  if (output.empty()) return xi(n) * z;
  const int row = L.plant.output_index(output);
  return (L.C.row(row).cast<cd>() * xi)(0) + L.Dexc(N + row, 0);
}

Eigen::VectorXcd SampledLoopModel::eigenvalues(double f) const {
  return Eigen::EigenSolver<Eigen::MatrixXd>(build(f).A).eigenvalues();
}

double SampledLoopModel::spectral_radius(double f) const {
  return eigenvalues(f).cwiseAbs().maxCoeff();
}

}  // namespace atmd
