// SPDX-License-Identifier: Apache-2.0
#pragma once
// Continuous-time linear plant dx/dt = A x + B u, y = C x + D u, with named
// states, inputs and outputs so scenarios and tests select signals by name.
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace atmd {

struct LinearPlant {
  Eigen::MatrixXd A, B, C, D;
  std::vector<std::string> state_names, input_names, output_names;

  [[nodiscard]] int states() const { return static_cast<int>(A.rows()); }
  [[nodiscard]] int inputs() const { return static_cast<int>(B.cols()); }
  [[nodiscard]] int outputs() const { return static_cast<int>(C.rows()); }
  // Index of a named output/input/state; throws std::out_of_range if absent.
  [[nodiscard]] int output_index(const std::string& name) const;
  [[nodiscard]] int input_index(const std::string& name) const;
  [[nodiscard]] int state_index(const std::string& name) const;
};

// Appends a first-order analog high-pass y = s/(s + w_ac) * y_k to each listed
// output (the accelerometers' AC-coupled input stage). The filter states become
// plant states, so the exact discretization covers them too. The filtered
// outputs are appended with the suffix "_ac".
LinearPlant with_ac_coupling(const LinearPlant& plant, const std::vector<std::string>& outputs,
                             double corner_hz);

}  // namespace atmd
