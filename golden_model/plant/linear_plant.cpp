// SPDX-License-Identifier: Apache-2.0
#include "plant/linear_plant.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>

namespace atmd {

namespace {
int find_name(const std::vector<std::string>& names, const std::string& name, const char* kind) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end())
    throw std::out_of_range(std::string("no ") + kind + " named '" + name + "'");
  return static_cast<int>(it - names.begin());
}
}  // namespace

int LinearPlant::output_index(const std::string& name) const {
  return find_name(output_names, name, "output");
}
int LinearPlant::input_index(const std::string& name) const {
  return find_name(input_names, name, "input");
}
int LinearPlant::state_index(const std::string& name) const {
  return find_name(state_names, name, "state");
}

LinearPlant with_ac_coupling(const LinearPlant& p, const std::vector<std::string>& outputs,
                             double corner_hz) {
  const int n = p.states(), m = p.inputs(), q = p.outputs();
  const int k = static_cast<int>(outputs.size());
  const double w = 2.0 * std::numbers::pi * corner_hz;
  LinearPlant r;
  r.A = Eigen::MatrixXd::Zero(n + k, n + k);
  r.B = Eigen::MatrixXd::Zero(n + k, m);
  r.C = Eigen::MatrixXd::Zero(q + k, n + k);
  r.D = Eigen::MatrixXd::Zero(q + k, m);
  r.A.topLeftCorner(n, n) = p.A;
  r.B.topRows(n) = p.B;
  r.C.topLeftCorner(q, n) = p.C;
  r.D.topRows(q) = p.D;
  r.state_names = p.state_names;
  r.input_names = p.input_names;
  r.output_names = p.output_names;
  for (int j = 0; j < k; ++j) {
    const int row = p.output_index(outputs[static_cast<size_t>(j)]);
    // dz/dt = -w z + y, filtered output = y - w z.
    r.A.block(n + j, 0, 1, n) = p.C.row(row);
    r.A(n + j, n + j) = -w;
    r.B.row(n + j) = p.D.row(row);
    r.C.block(q + j, 0, 1, n) = p.C.row(row);
    r.C(q + j, n + j) = -w;
    r.D.row(q + j) = p.D.row(row);
    r.state_names.push_back("ac_" + outputs[static_cast<size_t>(j)]);
    r.output_names.push_back(outputs[static_cast<size_t>(j)] + "_ac");
  }
  return r;
}

}  // namespace atmd
