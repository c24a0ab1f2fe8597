// SPDX-License-Identifier: Apache-2.0
#pragma once
// Bipolar ADC at the FPGA boundary: volts -> signed code, rounding to nearest,
// clipped at the rails with a flag (the controller sees only the code).
#include <cstdint>

namespace atmd {

struct Adc {
  int bits = 24;              // code range [-2^(bits-1), 2^(bits-1) - 1]
  double full_scale_v = 7.1;  // volts at code 2^(bits-1)

  struct Sample {
    std::int32_t code;
    bool clipped;
  };
  [[nodiscard]] Sample convert(double volts) const;
  [[nodiscard]] double lsb_v() const;
  [[nodiscard]] std::int32_t max_code() const;
  [[nodiscard]] std::int32_t min_code() const;
  void validate(const char* name) const;
};

}  // namespace atmd
