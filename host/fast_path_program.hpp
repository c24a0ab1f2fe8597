// SPDX-License-Identifier: Apache-2.0
#pragma once
// The fast path as a program for one time-multiplexed multiply-accumulate
// unit (rtl/atmd_fast_path.sv), and its generator. The program is the
// structured fast path (lowpass.hpp, integrator.hpp, feedback_law.hpp,
// output_stage.hpp) written out product by product; the cycle-accurate model
// (fast_path_machine.hpp) runs it and tests require the same bits as the
// structured code, and the RTL executes the same words from a ROM generated
// from this table (rtl/generated/atmd_fast_path_rom.svh).
//
// Datapath (one micro-op per clock, no decisions in the machine):
//   A operand: a 15-bit limb (16-bit signed word; lower limbs have bit 15
//     clear, the top limb of a value is signed) from the data RAM, the
//     result register OUT, a channel's low-pass input sum or the ramp.
//   B operand: a 30-bit limb pair (31-bit signed word) of a coefficient, the
//     clamped force or a constant.
//   p = A * B (16 x 31 signed, 47 bits), added or subtracted into a column
//     accumulator ACC (56 bits) at weight 2^(15 c). "emit" retires the
//     column: its 15 low bits go to a result slot, ACC >>>= 15. Products are
//     issued in ascending column order, so every carry stays inside ACC and
//     no adder is wider than ACC.
//   "fin": the exact sum is ACC 2^(15 k) + slots[0..k-1] (relative to the
//     first kept column); shifted right by fs, saturated to 48 or 56 bits
//     (optionally times 4), it becomes OUT, nine clocks after the micro-op
//     (the product takes two clocks, two 16 x 16 multipliers then their
//     sum; the accumulator's carry-saving digits two more to resolve).
//   Rounding (AP_RND): 2^rpos added with the job's first product.
// Data RAM (64 x 16): per channel c (base 16 c) the low-pass output y in two
// slots (ping-pong by period parity: y1 in one, y2 in the other, the new y
// over y2), the integrator states v' and x'; the relative differences at 32.
// A RESTART clears the state words (0 .. kStateWords - 1) in one clock: a
// mask of written words, cleared, makes an unwritten one read as 0, so the
// core takes a sample in the very next clock.
#include <cstdint>
#include <string>
#include <vector>

namespace atmd_hls {
namespace fastpath {

constexpr int kLimbBits = 15;  // A limb; a B limb pair is 30 bits
constexpr int kStateWords = 32;  // the RAM words that carry state across periods
constexpr int kAccBits = 56;
constexpr int kSlots = 3;  // kept result columns
constexpr int kRamWords = 64;
constexpr int kOutLatency = 9;  // clocks from a fin micro-op to OUT readable

enum ASrc : std::uint8_t { kARam = 0, kAOut = 1, kASum0 = 2, kASum1 = 3, kARamp = 4 };
enum BSrc : std::uint8_t {
  kBZero = 0,
  kBB0 = 1,  // b0 << 8
  kBA1 = 2,
  kBA2 = 3,
  kBPole = 4,
  kBGain = 5,
  kBGp = 6,
  kBGv = 7,
  kBOne = 8,
  kBRel = 9,    // -1 with relative measurement, else 0
  kBClamp = 10  // clamp(OUT, -limit, limit), one clock behind OUT
};
enum OutWidth : std::uint8_t { kW56 = 0, kW48 = 1 };
// Trace captures from OUT (cap field), at the micro-op's first stage.
enum Cap : std::uint8_t {
  kCapNone = 0,
  kCapATab = 1,  // OUT >> 2 (y stored as Q10.46)
  kCapVTab = 2,
  kCapXTab = 3,
  kCapAAbs = 4,
  kCapVAbs = 5,
  kCapXAbs = 6,
  kCapForce = 7,
  kCapLimited = 8,  // the clamp's flag, with kBClamp's timing
  kCapCommand = 9   // command, DAC code, DAC saturation
};

struct Uop {
  // Operand fetch and product
  bool mac = false;  // a product this clock (else none is accumulated)
  std::uint8_t a_src = kARam;
  std::uint8_t a_addr = 0;  // RAM address, or limb index of a register
  bool a_pp = false;        // RAM address bit 2 ^= period parity
  bool a_p = false;         // RAM address bits 3:2 = position ? 2'b10 : {0, parity} (the p operand)
  bool a_top = false;       // register limb: the value's top (signed) limb
  std::uint8_t b_src = kBZero;
  std::uint8_t b_pair = 0;
  bool b_top = false;
  // Accumulate
  bool neg = false;
  bool first = false;  // ACC = 2^rpos (rnd) or 0, plus the product
  bool rnd = false;
  std::uint8_t rpos = 0;
  bool emit = false, keep = false;
  std::uint8_t slot = 0;
  bool fin = false;
  std::uint8_t k = 0, fs = 0, outw = kW56;
  bool lsh2 = false;
  // Write port (OUT limb to the RAM) and trace captures
  bool we = false, w_pp = false, w_top = false;
  std::uint8_t waddr = 0, widx = 0;
  std::uint8_t cap = kCapNone;
  // Sequencing
  bool wait = false;  // hold here until the period's window decision (go)
  bool done = false;  // last micro-op of the sample program
};

struct Program {
  std::vector<Uop> rom;
  int sample_entry = 0;
  int sample_length = 0;  // micro-ops of the sample program, start to done
  int wait_pc = 0;        // the micro-op that waits for the window decision
};

// The one program, generated once (a schedule: hazards checked, asserted).
const Program& program();

// ROM word encoding shared by the SV generator and the tests.
constexpr int kUopBits = 64;
std::uint64_t encode(const Uop& u);
Uop decode(std::uint64_t w);

// rtl/generated/atmd_fast_path_uop.svh (field layout, entry points) and
// atmd_fast_path_rom.svh (the ROM's initial contents).
std::string uop_sv();
std::string rom_sv();

}  // namespace fastpath
}  // namespace atmd_hls
