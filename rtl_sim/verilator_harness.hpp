// SPDX-License-Identifier: Apache-2.0
#pragma once
// Shared by RtlCore and the block benches (testbench/): raw-bit conversions
// between the HLS model's fixed-point values and a Verilated model's ports,
// and the clock and reset sequences every block uses.
#include <cstdint>

#include "fixed/ap_types.hpp"

namespace atmd_tb {

// The low w bits of v, sign-extended (a Verilated port holds unsigned bits).
inline std::int64_t sext(std::uint64_t v, int w) {
  const std::uint64_t m = std::uint64_t(1) << (w - 1);
  v &= (w == 64) ? ~std::uint64_t(0) : ((std::uint64_t(1) << w) - 1);
  return static_cast<std::int64_t>((v ^ m) - m);
}

// A fixed-point value's stored bits, for a port.
template <class T>
std::uint64_t bits(const T& x) {
  return static_cast<std::uint64_t>(atmd_raw(x));
}

// One rising clock edge (state advances if strobe_i is high).
template <class M>
void clock(M& m) {
  m.clk_i = 0;
  m.eval();
  m.clk_i = 1;
  m.eval();
}

// Asynchronous reset through a real falling edge of rst_ni (at time zero a
// low rst_ni is no edge, and the registers would keep their random start).
// For a block without a strobe: its other inputs set by the caller first.
template <class M>
void pulse_reset(M& m) {
  m.clk_i = 0;
  m.rst_ni = 1;
  m.eval();
  m.rst_ni = 0;
  m.eval();
  m.rst_ni = 1;
  m.eval();
}

// The same with the strobe low (the datapath blocks).
template <class M>
void reset(M& m) {
  m.strobe_i = 0;
  pulse_reset(m);
}

}  // namespace atmd_tb
