// SPDX-License-Identifier: Apache-2.0
#include "plant/engine_plant.hpp"

#include <cmath>

#include "io/errors.hpp"
#include "io/require.hpp"

namespace atmd {

void EngineParams::validate() const {
  auto positive = [](double v, const char* name) {
    require_positive(v, std::string("engine.") + name);
  };
  auto nonneg = [](double v, const char* name) {
    require_nonnegative(v, std::string("engine.") + name);
  };
  positive(m1, "m1");
  positive(m2, "m2");
  positive(k1, "k1");
  positive(k2, "k2");
  nonneg(c1, "c1");
  nonneg(c2, "c2");
  nonneg(force_amplitude, "force_amplitude");
}

LinearPlant engine_plant(const EngineParams& p) {
  LinearPlant s;
  s.A = Eigen::MatrixXd::Zero(4, 4);
  s.B = Eigen::MatrixXd::Zero(4, 2);
  s.A(0, 2) = 1.0;
  s.A(1, 3) = 1.0;
  // m1 row: -(k1 + k2) x1 + k2 x2 - (c1 + c2) v1 + c2 v2 + F - Fa
  s.A(2, 0) = -(p.k1 + p.k2) / p.m1;
  s.A(2, 1) = p.k2 / p.m1;
  s.A(2, 2) = -(p.c1 + p.c2) / p.m1;
  s.A(2, 3) = p.c2 / p.m1;
  s.B(2, 0) = 1.0 / p.m1;
  s.B(2, 1) = -1.0 / p.m1;
  // m2 row: k2 x1 - k2 x2 + c2 v1 - c2 v2 + Fa
  s.A(3, 0) = p.k2 / p.m2;
  s.A(3, 1) = -p.k2 / p.m2;
  s.A(3, 2) = p.c2 / p.m2;
  s.A(3, 3) = -p.c2 / p.m2;
  s.B(3, 1) = 1.0 / p.m2;

  s.state_names = {"x1", "x2", "v1", "v2"};
  s.input_names = {"F", "Fa"};
  s.output_names = {"a1", "a2", "x1", "x2", "v1", "v2", "x_rel"};
  s.C = Eigen::MatrixXd::Zero(7, 4);
  s.D = Eigen::MatrixXd::Zero(7, 2);
  s.C.row(0) = s.A.row(2);
  s.D.row(0) = s.B.row(2);
  s.C.row(1) = s.A.row(3);
  s.D.row(1) = s.B.row(3);
  for (int k = 0; k < 4; ++k) s.C(2 + k, k) = 1.0;
  s.C(6, 1) = 1.0;
  s.C(6, 0) = -1.0;
  return s;
}

}  // namespace atmd
