// SPDX-License-Identifier: Apache-2.0
#include "plant/rig_plant.hpp"

#include <algorithm>
#include <cmath>

#include "io/errors.hpp"
#include "io/require.hpp"

namespace atmd {

void RigParams::validate() const {
  auto positive = [](double v, const char* name) {
    require_positive(v, std::string("rig.") + name);
  };
  auto nonneg = [](double v, const char* name) {
    require_nonnegative(v, std::string("rig.") + name);
  };
  positive(m1, "m1");
  positive(m2, "m2");
  positive(k1, "k1");
  positive(k2, "k2");
  nonneg(c1, "c1");
  nonneg(c2, "c2");
  if (!std::isfinite(c2_slope)) throw InputError("rig.c2_slope must be finite");
  positive(c2_ref_hz, "c2_ref_hz");
  positive(Ls, "Ls");
  positive(Rs, "Rs");
  nonneg(Ks, "Ks");
  positive(L, "L");
  positive(R, "R");
  positive(Kf, "Kf");
  nonneg(Kp, "Kp");
  positive(Vsup, "Vsup");
  positive(amp_gain, "amp_gain");
  positive(amp_i_max, "amp_i_max");
  nonneg(shaker_amplitude, "shaker_amplitude");
}

double RigParams::c2_at(double fe_hz) const {
  return std::max(0.0, c2 + c2_slope * (fe_hz - c2_ref_hz));
}

LinearPlant rig_plant(const RigParams& p, double fe_hz) {
  const double c2 = p.c2_at(fe_hz);
  LinearPlant s;
  s.A = Eigen::MatrixXd::Zero(6, 6);
  s.B = Eigen::MatrixXd::Zero(6, 2);
  const double kf = p.coil_open ? 0.0 : p.Kf;
  s.A(0, 2) = 1.0;
  s.A(1, 3) = 1.0;
  // table
  s.A(2, 0) = -(p.k1 + p.k2) / p.m1;
  s.A(2, 1) = p.k2 / p.m1;
  s.A(2, 2) = -(p.c1 + c2) / p.m1;
  s.A(2, 3) = c2 / p.m1;
  s.A(2, 4) = p.Ks / p.m1;
  s.A(2, 5) = -kf / p.m1;
  // absorber
  s.A(3, 0) = p.k2 / p.m2;
  s.A(3, 1) = -p.k2 / p.m2;
  s.A(3, 2) = c2 / p.m2;
  s.A(3, 3) = -c2 / p.m2;
  s.A(3, 5) = kf / p.m2;
  // shaker coil
  s.A(4, 2) = -p.Ks / p.Ls;
  s.A(4, 4) = -p.Rs / p.Ls;
  s.B(4, 0) = 1.0 / p.Ls;
  // VCM coil with the amplifier in its linear range; open coil keeps i = 0.
  if (!p.coil_open) {
    s.A(5, 2) = p.Kf / p.L;
    s.A(5, 3) = -p.Kf / p.L;
    s.A(5, 5) = -(p.R + p.Kp) / p.L;
    s.B(5, 1) = p.Kp / p.L;
  }

  s.state_names = {"x1", "x2", "v1", "v2", "is", "i"};
  s.input_names = {"Vs", "i_ref"};
  s.output_names = {"a1", "a2", "x1", "x2", "v1", "v2", "x_rel", "is", "i", "u_amp", "F_act"};
  s.C = Eigen::MatrixXd::Zero(11, 6);
  s.D = Eigen::MatrixXd::Zero(11, 2);
  s.C.row(0) = s.A.row(2);
  s.C.row(1) = s.A.row(3);
  for (int k = 0; k < 4; ++k) s.C(2 + k, k) = 1.0;
  s.C(6, 1) = 1.0;
  s.C(6, 0) = -1.0;
  s.C(7, 4) = 1.0;
  s.C(8, 5) = 1.0;
  if (!p.coil_open) {
    s.C(9, 5) = -p.Kp;
    s.D(9, 1) = p.Kp;
  }
  s.C(10, 5) = kf;
  return s;
}

double rig_amplifier_voltage(const RigParams& p, const Eigen::VectorXd& x, double i_ref) {
  if (p.coil_open) return 0.0;
  return std::clamp(p.Kp * (i_ref - x(5)), -p.Vsup, p.Vsup);
}

Eigen::VectorXd rig_derivative(const RigParams& p, double c2, const Eigen::VectorXd& x, double vs,
                               double i_ref) {
  const double x_rel = x(1) - x(0), v_rel = x(3) - x(2);
  const double kf = p.coil_open ? 0.0 : p.Kf;
  Eigen::VectorXd d(6);
  d(0) = x(2);
  d(1) = x(3);
  d(2) = (p.Ks * x(4) - p.k1 * x(0) - p.c1 * x(2) + p.k2 * x_rel + c2 * v_rel - kf * x(5)) / p.m1;
  d(3) = (-p.k2 * x_rel - c2 * v_rel + kf * x(5)) / p.m2;
  d(4) = (vs - p.Rs * x(4) - p.Ks * x(2)) / p.Ls;
  d(5) = p.coil_open ? 0.0 : (rig_amplifier_voltage(p, x, i_ref) - p.R * x(5) - p.Kf * v_rel) / p.L;
  return d;
}

}  // namespace atmd
