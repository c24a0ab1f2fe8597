// SPDX-License-Identifier: Apache-2.0
#pragma once
// Errors raised by the tools on bad user input (files, configs, parameters).
// The message always names where the problem is (file, line, field) so the
// CLI can print it as is and exit non-zero.
#include <stdexcept>
#include <string>

namespace atmd {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace atmd
