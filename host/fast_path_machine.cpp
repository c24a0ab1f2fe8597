// SPDX-License-Identifier: Apache-2.0
#include "host/fast_path_machine.hpp"

#include <stdexcept>

namespace atmd_hls {
namespace fastpath {
namespace {

std::int64_t sext(std::int64_t v, int w) {
  const std::uint64_t m = std::uint64_t(1) << (w - 1);
  std::uint64_t u = static_cast<std::uint64_t>(v);
  if (w < 64) u &= (std::uint64_t(1) << w) - 1;
  return static_cast<std::int64_t>((u ^ m) - m);
}

// Limb i of a register value: 15 unsigned bits, or the signed top limb.
std::int64_t limb(std::int64_t v, int i, bool top) {
  const std::int64_t s = v >> (kLimbBits * i);
  return top ? sext(s, 16) : (s & 0x7FFF);
}

// Limb pair j: 30 unsigned bits, or the signed (31-bit) top pair.
std::int64_t pair(std::int64_t v, int j, bool top) {
  const std::int64_t s = v >> (2 * kLimbBits * j);
  return top ? sext(s, 31) : (s & ((std::int64_t(1) << 30) - 1));
}

wide_t sat(wide_t r, int w) {
  const wide_t hi = (wide_t(1) << (w - 1)) - 1, lo = -(wide_t(1) << (w - 1));
  return r > hi ? hi : (r < lo ? lo : r);
}

}  // namespace

void Machine::reset() {
  prog_ = &program();
  pc_ = 0;
  running = false;
  done = false;
  go_seen_ = false;
  par_ = false;
  written_ = 0;
  u1_ = u2_ = u3_ = u3b_ = u4_ = Uop{};
  fin_v_ = r_v_ = false;
  dac = 0;
  limited = dac_saturated = window_on = false;
  ramp = 0;
  force = command = 0;
  for (int c = 0; c < 2; ++c) a[c] = v[c] = x[c] = 0;
}

bool Machine::admit(const MachineInputs& in) const {
  const std::int64_t lo = sext(in.window_lo, 40) - sext(in.window_hysteresis, 40);
  const std::int64_t hi = sext(in.window_hi, 40) + sext(in.window_hysteresis, 40);
  const std::int64_t f = sext(in.admit_fe, 40);
  return f >= lo && f <= hi;
}

void Machine::clock(const MachineInputs& in) {
  const Program& P = *prog_;
  // Stage 1: RAM read, B operand, write port, captures.
  const Uop& s1 = u1_;
  int raddr = s1.a_addr;
  if (s1.a_pp) raddr ^= (par_ ? 1 : 0) << 2;
  if (s1.a_p) raddr = (raddr & ~0xC) | (pos_ ? 0x8 : (par_ ? 4 : 0));
  raddr &= kRamWords - 1;
  // A state word not written since the last clear reads 0 (the RTL's mask,
  // looked up with the read address, applied to the registered word).
  const bool rvalid = raddr >= kStateWords || ((written_ >> raddr) & 1) != 0;
  const std::int16_t rdata_n = rvalid ? static_cast<std::int16_t>(ram[raddr]) : std::int16_t(0);
  std::int64_t bsrc = 0;
  switch (s1.b_src) {
    case kBB0:
      bsrc = sext(in.b0, 40) * 256;
      break;
    case kBA1:
      bsrc = sext(in.a1c, 40);
      break;
    case kBA2:
      bsrc = sext(in.a2c, 40);
      break;
    case kBPole:
      bsrc = sext(in.pole, 48);
      break;
    case kBGain:
      bsrc = sext(in.gain, 48);
      break;
    case kBGp:
      bsrc = sext(in.gp, 48);
      break;
    case kBGv:
      bsrc = sext(in.gv, 48);
      break;
    case kBOne:
      bsrc = 1;
      break;
    case kBRel:
      bsrc = rel_ ? -1 : 0;
      break;
    case kBClamp:
      bsrc = clamp_;
      break;
    default:
      bsrc = 0;
      break;
  }
  const std::int64_t b2_n = pair(bsrc, s1.b_pair, s1.b_top);
  bool we = false;
  int waddr = 0;
  std::uint16_t wdata = 0;
  if (s1.we) {
    we = true;
    waddr = (s1.waddr ^ (s1.w_pp && par_ ? 4 : 0)) & (kRamWords - 1);
    wdata = static_cast<std::uint16_t>(limb(out_, s1.widx, s1.w_top) & 0xFFFF);
  }
  switch (s1.cap) {
    case kCapATab:
      a[0] = out_ >> 2;
      break;
    case kCapVTab:
      v[0] = out_;
      break;
    case kCapXTab:
      x[0] = out_;
      break;
    case kCapAAbs:
      a[1] = out_ >> 2;
      break;
    case kCapVAbs:
      v[1] = out_;
      break;
    case kCapXAbs:
      x[1] = out_;
      break;
    case kCapForce:
      force = out_;
      break;
    case kCapLimited:
      limited = clamp_lim_;
      break;
    case kCapCommand: {
      command = out_;
      const std::int64_t code = (out_ >> 25) + ((out_ >> 24) & 1);
      dac = static_cast<std::int16_t>(code > 32767 ? 32767 : (code < -32768 ? -32768 : code));
      dac_saturated = code > 32768 || code < -32768;
      break;
    }
    default:
      break;
  }

  // Stage 2: A operand.
  std::int64_t a3_n = 0;
  switch (u2_.a_src) {
    case kARam:
      a3_n = rdata_;
      break;
    case kAOut:
      a3_n = limb(out_, u2_.a_addr, u2_.a_top);
      break;
    case kASum0:
      a3_n = limb(sum_[0], u2_.a_addr, u2_.a_top);
      break;
    case kASum1:
      a3_n = limb(sum_[1], u2_.a_addr, u2_.a_top);
      break;
    case kARamp:
      a3_n = limb(static_cast<std::int64_t>(ramp), u2_.a_addr, u2_.a_top);
      break;
    default:
      break;
  }
  // Stage 3: the product (the RTL's two 16 x 16 products), 3b: their sum.
  // The RTL negates B before the multiplier, which must then fit 31 bits.
  if (u3_.mac && u3_.neg && (b3_ <= -(std::int64_t(1) << 30) || b3_ >= (std::int64_t(1) << 30)))
    throw std::logic_error("fast path: a negated B operand beyond 31 bits");
  const wide_t p_n = static_cast<wide_t>(a3_) * b3_;
  // Stage 4: accumulate, retire a column, or finish.
  const Uop& s4 = u4_;
  wide_t base = s4.first ? (s4.rnd ? (wide_t(1) << s4.rpos) : 0) : acc_;
  wide_t prod = s4.mac ? (s4.neg ? -p2_ : p2_) : 0;
  const wide_t acc_d = base + prod;
  if (acc_d != sat(acc_d, kAccBits)) throw std::logic_error("fast path: accumulator overflow");
  wide_t acc_n = acc_d;
  std::uint16_t slots_n[kSlots];
  for (int s = 0; s < kSlots; ++s) slots_n[s] = slots_[s];
  if (s4.emit) {
    acc_n = acc_d >> kLimbBits;
    if (s4.keep) slots_n[s4.slot] = static_cast<std::uint16_t>(acc_d & 0x7FFF);
  }
  // Stage 5: the exact result from ACC and the kept columns, shifted by fs.
  wide_t r_n = r_;
  if (fin_v_) {
    wide_t V = fin_ * (wide_t(1) << (kLimbBits * fin_k_));
    for (int s = 0; s < fin_k_; ++s) V += static_cast<wide_t>(slots_[s]) << (kLimbBits * s);
    r_n = V >> fin_fs_;
  }
  // Stage 6: saturate into OUT.
  std::int64_t out_n = out_;
  if (r_v_) {
    const wide_t s = sat(r_, r_outw_ == kW56 ? 56 : 48);
    out_n = static_cast<std::int64_t>(r_lsh2_ ? s * 4 : s);
  }
  // The clamp, one clock behind OUT.
  const std::int64_t f48 = sext(out_, 48);
  const std::int64_t clamp_n = f48 > limit_ ? limit_ : (f48 < nlimit_ ? nlimit_ : f48);
  const bool lim_n = f48 > limit_ || f48 < nlimit_;

  // Sequencer.
  Uop u1_n{};
  int pc_n = pc_;
  bool running_n = running;
  bool done_n = false;
  // The RTL knows the wait and the last micro-ops by address (the ROM's
  // word arrives a clock after its address).
  if (running && !(pc_ == P.wait_pc && !go_seen_)) {
    u1_n = P.rom.at(pc_);
    pc_n = pc_ + 1;
    if (pc_ == P.sample_length - 1) running_n = false;
  }
  done_n = s1.done;

  // Window and ramp, on go.
  bool window_on_n = window_on;
  std::uint32_t ramp_n = ramp;
  bool go_seen_n = go_seen_;
  if (in.go) {
    bool on;
    const std::int64_t f = sext(in.fe_meas, 40);
    const std::int64_t lo = sext(in.window_lo, 40), hi = sext(in.window_hi, 40);
    if (!in.fe_valid || !in.feasible) {
      on = false;
    } else if (window_on) {
      on = f >= lo - sext(in.window_hysteresis, 40) && f <= hi + sext(in.window_hysteresis, 40);
    } else {
      on = f >= lo - sext(in.window_edge_tol, 40) && f <= hi + sext(in.window_edge_tol, 40);
    }
    window_on_n = on;
    const std::uint64_t one = std::uint64_t(1) << 31;
    const std::uint64_t up = std::uint64_t(ramp) + in.ramp_step;
    if (on)
      ramp_n = static_cast<std::uint32_t>(up >= one ? one : up);
    else
      ramp_n = ramp <= in.ramp_step ? 0 : ramp - in.ramp_step;
    go_seen_n = true;
  }

  // Registers (clear and start take precedence over the sequencer).
  bool par_n = par_;
  bool rel_n = rel_, pos_n = pos_;
  std::int64_t limit_n = limit_, nlimit_n = nlimit_;
  std::int32_t x1_n[2] = {x1_[0], x1_[1]}, x2_n[2] = {x2_[0], x2_[1]};
  std::int64_t sum_n[2] = {sum_[0], sum_[1]};
  std::uint32_t written_n = written_;
  if (we && waddr < kStateWords) written_n |= std::uint32_t(1) << waddr;
  if (in.clear) {
    // No program: the mask forgets every state word in this clock, and a
    // sample in flight is dropped (nothing after stage 1 writes the RAM).
    running_n = false;
    written_n = 0;
    u1_n = Uop{};
    par_n = false;
    go_seen_n = false;
    window_on_n = false;
    ramp_n = 0;
    for (int c = 0; c < 2; ++c) x1_n[c] = x2_n[c] = 0;
  } else if (in.start) {
    pc_n = P.sample_entry;
    running_n = true;
    u1_n = Uop{};
    par_n = !par_;
    go_seen_n = in.go;
    rel_n = in.relative;
    pos_n = in.position;
    limit_n = sext(in.limit, 48);
    nlimit_n = -sext(in.limit, 48);
    const std::int32_t xin[2] = {static_cast<std::int32_t>(sext(in.a1, 24)),
                                 static_cast<std::int32_t>(sext(in.a2, 24))};
    for (int c = 0; c < 2; ++c) {
      sum_n[c] = static_cast<std::int64_t>(xin[c]) + 2 * static_cast<std::int64_t>(x1_[c]) + x2_[c];
      x2_n[c] = x1_[c];
      x1_n[c] = xin[c];
    }
  }

  // Edge.
  if (we) ram[waddr] = wdata;
  rdata_ = rdata_n;
  b3_ = b2_;
  b2_ = b2_n;
  a3_ = a3_n;
  p2_ = p_;
  p_ = p_n;
  acc_ = acc_n;
  for (int s = 0; s < kSlots; ++s) slots_[s] = slots_n[s];
  if (s4.fin) {
    fin_ = acc_d;
    fin_k_ = s4.k;
    fin_fs_ = s4.fs;
    fin_outw_ = s4.outw;
    fin_lsh2_ = s4.lsh2;
  }
  r_v_ = fin_v_;
  if (fin_v_) {
    r_ = r_n;
    r_outw_ = fin_outw_;
    r_lsh2_ = fin_lsh2_;
  }
  fin_v_ = s4.fin;
  out_ = out_n;
  clamp_ = clamp_n;
  clamp_lim_ = lim_n;
  u4_ = u3b_;
  u3b_ = u3_;
  u3_ = u2_;
  u2_ = u1_;
  u1_ = u1_n;
  pc_ = pc_n;
  running = running_n;
  done = done_n;
  written_ = written_n;
  go_seen_ = go_seen_n;
  window_on = window_on_n;
  ramp = ramp_n;
  par_ = par_n;
  rel_ = rel_n;
  pos_ = pos_n;
  limit_ = limit_n;
  nlimit_ = nlimit_n;
  for (int c = 0; c < 2; ++c) {
    x1_[c] = x1_n[c];
    x2_[c] = x2_n[c];
    sum_[c] = sum_n[c];
  }
}

}  // namespace fastpath
}  // namespace atmd_hls
