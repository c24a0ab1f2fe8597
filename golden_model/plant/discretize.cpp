// SPDX-License-Identifier: Apache-2.0
#include "plant/discretize.hpp"

#include <unsupported/Eigen/MatrixFunctions>

namespace atmd {

AffineHoldStep discretize_affine_hold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                      double h) {
  const Eigen::Index n = A.rows(), m = B.cols();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 2 * m, n + 2 * m);
  M.topLeftCorner(n, n) = A * h;
  M.block(0, n, n, m) = B * h;
  M.block(n, n + m, m, m) = Eigen::MatrixXd::Identity(m, m) * h;
  const Eigen::MatrixXd E = M.exp();
  AffineHoldStep s;
  s.Phi = E.topLeftCorner(n, n);
  s.Gamma0 = E.block(0, n, n, m);
  // Read as an ODE: u' = w, w' = 0, so with w(0) = I the input is u = tau and
  // the (0,2) block is int_0^h e^{A(h-tau)} B tau dtau.
  s.Gamma1 = E.block(0, n + m, n, m);
  return s;
}

}  // namespace atmd
