// SPDX-License-Identifier: Apache-2.0
#pragma once
// Cycle-accurate model of rtl/atmd_fast_path.sv: the micro-op sequencer,
// the limb multiply-accumulate pipeline, the data RAM, the window and ramp,
// register for register (each member is a flip-flop or RAM of the RTL, and
// clock() is one rising edge). It runs fast_path_program.hpp's ROM; tests
// compare it with the structured HLS fast path, and the Verilator bench
// compares the RTL with both.
#include <array>
#include <cstdint>

#include "host/fast_path_program.hpp"

namespace atmd_hls {
namespace fastpath {

// The model's wide values (products, accumulator, the assembled result).
__extension__ typedef __int128 wide_t;

struct MachineInputs {
  bool start = false;           // a sample: a1, a2 and the configuration bits latched
  bool clear = false;           // restart: state words cleared (the written mask), ramp and window off
  bool go = false;              // the period's window decision: fe, valid, feasible valid now
  std::int32_t a1 = 0, a2 = 0;  // 24-bit ADC codes
  // Coefficient set in force (raw bits)
  std::int64_t b0 = 0, a1c = 0, a2c = 0;  // Q2.38
  std::int64_t pole = 0, gain = 0;        // Q1.47
  std::int64_t gp = 0, gv = 0;            // Q8.40
  bool feasible = false;
  // Measurement and configuration
  std::int64_t fe_meas = 0;  // Q8.32
  bool fe_valid = false;
  bool relative = false, position = false;
  std::int64_t window_lo = 0, window_hi = 0, window_edge_tol = 0, window_hysteresis = 0;
  std::int64_t limit = 0;       // Q8.40
  std::uint32_t ramp_step = 0;  // UQ1.31
  std::int64_t admit_fe = 0;
};

class Machine {
 public:
  Machine() { reset(); }
  void reset();  // rst_ni: control registers and the written mask; the RAM keeps its contents
  void clock(const MachineInputs& in);
  [[nodiscard]] bool admit(const MachineInputs& in) const;

  // Registered outputs
  bool done = false, running = false;
  std::int16_t dac = 0;
  bool limited = false, dac_saturated = false, window_on = false;
  std::uint32_t ramp = 0;
  std::int64_t force = 0, command = 0;
  std::int64_t a[2] = {0, 0}, v[2] = {0, 0}, x[2] = {0, 0};
  std::array<std::uint16_t, kRamWords> ram{};

 private:
  const Program* prog_;
  int pc_ = 0;
  bool go_seen_ = false;
  std::uint32_t written_ = 0;  // state words written since the last clear (others read 0)
  bool par_ = false;
  bool rel_ = false, pos_ = false;
  std::int64_t limit_ = 0, nlimit_ = 0;
  std::int32_t x1_[2] = {0, 0}, x2_[2] = {0, 0};
  std::int64_t sum_[2] = {0, 0};
  // Pipeline
  Uop u1_, u2_, u3_, u3b_, u4_;
  std::int16_t rdata_ = 0;
  std::int64_t b2_ = 0, b3_ = 0, a3_ = 0;
  wide_t p_ = 0, p2_ = 0, acc_ = 0, fin_ = 0, r_ = 0;
  std::uint16_t slots_[kSlots] = {};
  std::uint8_t fin_k_ = 0, fin_fs_ = 0, fin_outw_ = 0, r_outw_ = 0;
  bool fin_lsh2_ = false, r_lsh2_ = false, fin_v_ = false, r_v_ = false;
  std::int64_t out_ = 0, clamp_ = 0;
  bool clamp_lim_ = false;
};

}  // namespace fastpath
}  // namespace atmd_hls
