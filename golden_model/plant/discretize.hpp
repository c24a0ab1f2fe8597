// SPDX-License-Identifier: Apache-2.0
#pragma once
// Exact discretization of dx/dt = A x + B u over an interval of length h for an
// input that is affine in time inside the interval, u(t0 + tau) = u0 + s*tau:
//
//   x(t0 + h) = Phi x(t0) + Gamma0 u0 + Gamma1 s
//   Phi = e^{A h},  Gamma0 = int_0^h e^{A(h-tau)} B dtau,
//   Gamma1 = int_0^h e^{A(h-tau)} B tau dtau.
//
// All three come from one matrix exponential of the block matrix
// [[A, B, 0], [0, 0, I], [0, 0, 0]] * h (Van Loan). A zero-order-hold input has
// s = 0; a first-order-hold input (the shaker drive, the engine force) uses s.
// Eigen's MatrixFunctions (scaling and squaring with Pade) does the exponential.
#include <Eigen/Dense>

namespace atmd {

struct AffineHoldStep {
  Eigen::MatrixXd Phi, Gamma0, Gamma1;
};

AffineHoldStep discretize_affine_hold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double h);

}  // namespace atmd
