// SPDX-License-Identifier: Apache-2.0
#pragma once
// Boundary cases of the configuration's range rules (hls/config_rules.hpp),
// shared by the HLS and RTL tests: for every rule, the field set just
// outside, on and just inside its bound (one stored LSB apart), starting from
// a valid configuration, each case with the verdict the rule alone gives.
// Cases where the change also breaks another rule, or leaves the field's
// stored width, and the rules whose flag (tuner_enable) the base has off,
// are left out (counted).
#include <cstdint>
#include <string>
#include <vector>

#include "config_rules.hpp"

namespace atmd_hls {

struct ConfigBoundCase {
  std::string what;  // "timeout_samples < 32768 at 32768"
  CoreConfig cfg;
  bool valid;
};

// Sets a field's stored bits (the inverse of cfgcheck::field_raw).
void set_field_raw(CoreConfig& c, int field, std::int64_t raw);

// The cases around every rule's bound from `base` (which must be valid);
// *skipped counts the left-out ones.
std::vector<ConfigBoundCase> config_bound_cases(const CoreConfig& base, int* skipped);

}  // namespace atmd_hls
