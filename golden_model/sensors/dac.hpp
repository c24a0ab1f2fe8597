// SPDX-License-Identifier: Apache-2.0
#pragma once
// Bipolar DAC (NI 9263: 16 bit, +-10 V): signed code -> volts, and the
// saturating volts -> code conversion the output stage uses.
#include <cstdint>

namespace atmd {

struct Dac {
  int bits = 16;
  double full_scale_v = 10.0;  // volts at code 2^(bits-1)

  [[nodiscard]] double volts(std::int32_t code) const;
  [[nodiscard]] std::int32_t max_code() const;
  [[nodiscard]] std::int32_t min_code() const;
  [[nodiscard]] double lsb_v() const;
  void validate(const char* name) const;
};

}  // namespace atmd
