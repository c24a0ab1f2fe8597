// SPDX-License-Identifier: Apache-2.0
// Synthesis top of the HLS core (C++14).
#include "atmd_core.hpp"

namespace atmd_hls {

void atmd_core(const CoreInputs& in, const CoreConfig& config, CoreOutputs& out, CoreStatus& status,
               CoreTrace& trace, CoreState& state) {
#pragma HLS INTERFACE ap_none port = in
#pragma HLS INTERFACE s_axilite port = config bundle = regs
#pragma HLS INTERFACE ap_none port = out
#pragma HLS INTERFACE s_axilite port = status bundle = regs
#pragma HLS INTERFACE ap_none port = trace
#pragma HLS INTERFACE ap_memory port = state
#pragma HLS INTERFACE ap_ctrl_hs port = return
  core_step(in, config, out, status, trace, state);
}

}  // namespace atmd_hls
