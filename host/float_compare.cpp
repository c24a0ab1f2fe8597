// SPDX-License-Identifier: Apache-2.0
#include "host/float_compare.hpp"

#include <cmath>
#include <cstdlib>

#include "host/hls_controller_port.hpp"
#include "sim/closed_loop.hpp"

namespace atmd_hls {

CompareStats compare_with_float(const atmd::LoopSetup& setup, double seconds, double settle_s,
                                const std::function<void(long, long)>& progress) {
  return compare_with_float_t<DefaultFormats>(setup, seconds, settle_s, progress);
}

}  // namespace atmd_hls
