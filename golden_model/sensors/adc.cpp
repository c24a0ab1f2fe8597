// SPDX-License-Identifier: Apache-2.0
#include "sensors/adc.hpp"

#include <cmath>
#include <string>

#include "io/errors.hpp"

namespace atmd {

double Adc::lsb_v() const { return full_scale_v / std::ldexp(1.0, bits - 1); }
std::int32_t Adc::max_code() const { return static_cast<std::int32_t>((1LL << (bits - 1)) - 1); }
std::int32_t Adc::min_code() const { return static_cast<std::int32_t>(-(1LL << (bits - 1))); }

Adc::Sample Adc::convert(double volts) const {
  if (std::isnan(volts)) return {0, true};  // a broken input is a clipped one, never garbage
  const double c = std::nearbyint(volts / lsb_v());
  if (c > max_code()) return {max_code(), true};
  if (c < min_code()) return {min_code(), true};
  return {static_cast<std::int32_t>(c), false};
}

void Adc::validate(const char* name) const {
  if (bits < 2 || bits > 31) throw InputError(std::string(name) + ".bits must be in 2..31");
  if (!(std::isfinite(full_scale_v) && full_scale_v > 0))
    throw InputError(std::string(name) + ".full_scale_v must be positive");
}

}  // namespace atmd
