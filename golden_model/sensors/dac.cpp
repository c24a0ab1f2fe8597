// SPDX-License-Identifier: Apache-2.0
#include "sensors/dac.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "io/errors.hpp"

namespace atmd {

double Dac::lsb_v() const { return full_scale_v / std::ldexp(1.0, bits - 1); }
std::int32_t Dac::max_code() const { return static_cast<std::int32_t>((1LL << (bits - 1)) - 1); }
std::int32_t Dac::min_code() const { return static_cast<std::int32_t>(-(1LL << (bits - 1))); }

double Dac::volts(std::int32_t code) const {
  return static_cast<double>(std::clamp(code, min_code(), max_code())) * lsb_v();
}

void Dac::validate(const char* name) const {
  if (bits < 2 || bits > 31) throw InputError(std::string(name) + ".bits must be in 2..31");
  if (!(std::isfinite(full_scale_v) && full_scale_v > 0))
    throw InputError(std::string(name) + ".full_scale_v must be positive");
}

}  // namespace atmd
