// SPDX-License-Identifier: Apache-2.0
#pragma once
// Parameter checks shared by every validate(): a clear InputError naming the
// key ("rig.m1 must be a positive finite number").
#include <cmath>
#include <string>

#include "io/errors.hpp"

namespace atmd {

inline void require_positive(double v, const std::string& key) {
  if (!(std::isfinite(v) && v > 0.0)) throw InputError(key + " must be a positive finite number");
}
inline void require_nonnegative(double v, const std::string& key) {
  if (!(std::isfinite(v) && v >= 0.0))
    throw InputError(key + " must be a non-negative finite number");
}

}  // namespace atmd
