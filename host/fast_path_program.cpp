// SPDX-License-Identifier: Apache-2.0
#include "host/fast_path_program.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace atmd_hls {
namespace fastpath {
namespace {

// One operand of a product term: a value of n limbs (A) or limb pairs (B).
struct Term {
  std::uint8_t a_src;
  std::uint8_t a_addr;  // RAM base, or 0 for a register
  bool a_pp, a_p;
  int na;
  std::uint8_t b_src;
  int nb;
  bool neg;
  int off;  // column offset of the product (x 2^15)
};

// A sum of products rounded once: OUT = sat(floor((sum + 2^(drop-1)) / 2^drop)).
struct Job {
  const char* name;
  std::vector<Term> terms;
  int drop;
  bool rnd;
  std::uint8_t outw;
  bool lsh2;
  int wb_addr;  // -1: OUT is not written to the RAM
  bool wb_pp;
  std::uint8_t cap, cap_late;  // captures at OUT time, and at the clamp's time
  bool wait;
};

// RAM layout (see the header).
constexpr int kChBase[2] = {0, 16};
constexpr int kY = 0;     // two slots of 4 limbs: bit 2 is the period parity
constexpr int kPos = 8;   // x' (the p operand's address with position feedback)
constexpr int kVel = 12;  // v'
constexpr int kDiffP = 32;

Term ram(int addr, int n, std::uint8_t b, int nb, bool neg, bool pp = false, bool p = false,
         int off = 0) {
  return Term{kARam, static_cast<std::uint8_t>(addr), pp, p, n, b, nb, neg, off};
}

std::vector<Job> jobs() {
  std::vector<Job> j;
  for (int c = 0; c < 2; ++c) {
    const int b = kChBase[c];
    // y = b0 (x + 2 x1 + x2) - a1 y1 - a2 y2: b0 (Q2.38) << 8 times the sum
    // (Q4.23) at column 1 has 38 + 8 + 23 + 15 = 84 fraction bits, as a1 (Q2.38)
    // times y (Q4.44 stored x 4, 46 bits). Rounded to 44 bits, saturated to 48,
    // stored x 4 (Q10.46, the integrator's format, exact).
    j.push_back(
        Job{c == 0 ? "lowpass table" : "lowpass absorber",
            {Term{static_cast<std::uint8_t>(kASum0 + c), 0, false, false, 2, kBB0, 2, false, 1},
             ram(b + kY + 4, 4, kBA1, 2, true, true),  // y1: the other slot
             ram(b + kY, 4, kBA2, 2, true, true)},     // y2: this period's slot
            84 - 44,
            true,
            kW48,
            true,
            b + kY,
            true,
            static_cast<std::uint8_t>(c == 0 ? kCapATab : kCapAAbs),
            kCapNone,
            false});
  }
  for (int c = 0; c < 2; ++c) {
    const int b = kChBase[c];
    // v' = p v' + g a_f: Q1.47 x Q10.46 = 93 fraction bits, to Q10.46.
    j.push_back(Job{c == 0 ? "velocity table" : "velocity absorber",
                    {ram(b + kVel, 4, kBPole, 2, false), ram(b + kY, 4, kBGain, 2, false, true)},
                    93 - 46,
                    true,
                    kW56,
                    false,
                    b + kVel,
                    false,
                    static_cast<std::uint8_t>(c == 0 ? kCapVTab : kCapVAbs),
                    kCapNone,
                    false});
  }
  for (int c = 0; c < 2; ++c) {
    const int b = kChBase[c];
    j.push_back(Job{c == 0 ? "position table" : "position absorber",
                    {ram(b + kPos, 4, kBPole, 2, false), ram(b + kVel, 4, kBGain, 2, false)},
                    93 - 46,
                    true,
                    kW56,
                    false,
                    b + kPos,
                    false,
                    static_cast<std::uint8_t>(c == 0 ? kCapXTab : kCapXAbs),
                    kCapNone,
                    false});
  }
  // Relative differences, exact, saturated to Q10.46: s - rel t, where rel is
  // 1 (relative) or 0 (absolute: s unchanged). v first (to the RAM), p second
  // (forwarded from OUT to the feedback law).
  j.push_back(
      Job{"velocity difference",
          {ram(kChBase[1] + kVel, 4, kBOne, 1, false), ram(kChBase[0] + kVel, 4, kBRel, 1, false)},
          0,
          false,
          kW56,
          false,
          kDiffP + 4,
          false,
          kCapNone,
          kCapNone,
          false});
  j.push_back(Job{"position difference",
                  {ram(kChBase[1], 4, kBOne, 1, false, false, true),
                   ram(kChBase[0], 4, kBRel, 1, false, false, true)},
                  0,
                  false,
                  kW56,
                  false,
                  -1,
                  false,
                  kCapNone,
                  kCapNone,
                  false});
  // u = -(g_p p + g_v v): Q8.40 x Q10.46 = 86 fraction bits, to Q8.40.
  j.push_back(
      Job{"feedback law",
          {Term{kAOut, 0, false, false, 4, kBGp, 2, true, 0}, ram(kDiffP + 4, 4, kBGv, 2, true)},
          86 - 40,
          true,
          kW48,
          false,
          -1,
          false,
          kCapForce,
          kCapLimited,
          false});
  // command = c ramp: UQ1.31 (as 3 limbs) x Q8.40 = 71 fraction bits, to Q8.40.
  j.push_back(Job{"output stage",
                  {Term{kARamp, 0, false, false, 3, kBClamp, 2, false, 0}},
                  71 - 40,
                  true,
                  kW48,
                  false,
                  -1,
                  false,
                  kCapCommand,
                  kCapNone,
                  true});
  return j;
}

struct Scheduler {
  std::map<int, Uop> t;  // issue cycle -> micro-op
  int cursor = 0;
  // RAM words: cycle of the last write, and of the last read.
  std::map<int, int> written, read;
  int last_fin = -100;

  Uop& at(int c) { return t[c]; }

  // RAM addresses a term's limb i may read (parity and feedback select).
  static std::set<int> addrs(const Term& x, int i) {
    std::set<int> s;
    for (int par = 0; par < 2; ++par)
      for (int pos = 0; pos < 2; ++pos) {
        int a = x.a_addr + i;
        if (x.a_pp) a ^= par << 2;
        if (x.a_p) a = (a & ~0xC) | (pos ? 0x8 : (par << 2));
        s.insert(a);
      }
    return s;
  }

  void place(const Job& job) {
    // The job's micro-ops in column order.
    struct P {
      int term, i, j, col;
    };
    std::vector<P> ps;
    int c0 = 1000, cl = -1;
    for (int k = 0; k < static_cast<int>(job.terms.size()); ++k) {
      const Term& x = job.terms[k];
      for (int i = 0; i < x.na; ++i)
        for (int jj = 0; jj < x.nb; ++jj) {
          const int col = x.off + i + 2 * jj;
          ps.push_back({k, i, jj, col});
          c0 = std::min(c0, col);
          cl = std::max(cl, col);
        }
    }
    std::stable_sort(ps.begin(), ps.end(), [](const P& a, const P& b) { return a.col < b.col; });
    const int cd = job.drop / kLimbBits, fs = job.drop % kLimbBits;
    if (c0 > cd || cl < cd || cl - cd > kSlots)
      throw std::logic_error(std::string("fast path program: columns of ") + job.name);
    std::vector<Uop> u;
    for (int col = c0; col <= cl; ++col) {
      bool any = false;
      for (const P& p : ps) {
        if (p.col != col) continue;
        const Term& x = job.terms[p.term];
        Uop m;
        m.mac = true;
        m.a_src = x.a_src;
        m.a_addr = static_cast<std::uint8_t>(x.a_src == kARam ? x.a_addr + p.i : p.i);
        m.a_pp = x.a_pp;
        m.a_p = x.a_p;
        m.a_top = p.i == x.na - 1;
        m.b_src = x.b_src;
        m.b_pair = static_cast<std::uint8_t>(p.j);
        m.b_top = p.j == x.nb - 1;
        m.neg = x.neg;
        u.push_back(m);
        any = true;
      }
      if (!any) u.push_back(Uop{});  // an empty column still retires
      Uop& last = u.back();
      if (col == cl) {
        last.fin = true;
        last.k = static_cast<std::uint8_t>(cl - cd);
        last.fs = static_cast<std::uint8_t>(fs);
        last.outw = job.outw;
        last.lsh2 = job.lsh2;
      } else {
        last.emit = true;
        last.keep = col >= cd;
        last.slot = static_cast<std::uint8_t>(col >= cd ? col - cd : 0);
      }
    }
    u.front().first = true;
    if (job.rnd) {
      const int rpos = job.drop - 1 - kLimbBits * c0;
      if (rpos < 0 || rpos > 50) throw std::logic_error("fast path program: rounding position");
      u.front().rnd = true;
      u.front().rpos = static_cast<std::uint8_t>(rpos);
    }
    u.front().wait = job.wait;

    // Earliest start: RAM reads after the writes they need (and never in
    // the write's clock), OUT and the clamp after the last result.
    int s = cursor;
    for (;; ++s) {
      bool ok = true;
      for (int d = 0; d < static_cast<int>(u.size()) && ok; ++d) {
        const Uop& m = u[d];
        if (!m.mac) continue;
        const int tt = s + d;
        if (m.a_src == kARam) {
          Term x{};
          x.a_addr = static_cast<std::uint8_t>(m.a_addr);
          x.a_pp = m.a_pp;
          x.a_p = m.a_p;
          for (int a : addrs(x, 0)) {
            auto w = written.find(a);
            if (w != written.end() && tt <= w->second) ok = false;
          }
        }
        if (m.a_src == kAOut && tt < last_fin + kOutLatency - 1) ok = false;
        if (m.b_src == kBClamp && tt < last_fin + kOutLatency + 1) ok = false;
      }
      if (ok) break;
    }
    const int fin = s + static_cast<int>(u.size()) - 1;
    for (int d = 0; d < static_cast<int>(u.size()); ++d) {
      Uop& slot = at(s + d);
      const Uop& m = u[d];
      // Keep write-back / capture fields already placed on this clock.
      Uop merged = m;
      merged.we = slot.we;
      merged.w_pp = slot.w_pp;
      merged.w_top = slot.w_top;
      merged.waddr = slot.waddr;
      merged.widx = slot.widx;
      merged.cap = slot.cap;
      slot = merged;
      if (m.mac && m.a_src == kARam) {
        Term x{};
        x.a_addr = m.a_addr;
        x.a_pp = m.a_pp;
        x.a_p = m.a_p;
        for (int a : addrs(x, 0)) read[a] = std::max(read[a], s + d);
      }
    }
    // Write-back of OUT and captures, after OUT is readable, before the next
    // result can replace it (checked when the next job is placed: its fin is
    // at least its length after its start, which is after these).
    const int ready = fin + kOutLatency;
    int next = ready;
    if (job.wb_addr >= 0) {
      for (int i = 0; i < 4; ++i, ++next) {
        Uop& w = at(next);
        if (w.we) throw std::logic_error("fast path program: two write-backs in one clock");
        w.we = true;
        w.waddr = static_cast<std::uint8_t>(job.wb_addr + i);
        w.w_pp = job.wb_pp;
        w.widx = static_cast<std::uint8_t>(i);
        w.w_top = i == 3;
        for (int par = 0; par < 2; ++par) {
          const int a = (job.wb_addr + i) ^ (job.wb_pp ? par << 2 : 0);
          auto r = read.find(a);
          // A later job's read of the old value must not come after this write;
          // reads so far are all earlier jobs' (program order), so only equal
          // clocks could collide.
          if (r != read.end() && r->second >= next)
            throw std::logic_error("fast path program: write-back over a pending read");
          written[a] = next;
        }
      }
    }
    if (job.cap != kCapNone) {
      if (at(ready).cap != kCapNone) throw std::logic_error("fast path program: capture");
      at(ready).cap = job.cap;
    }
    if (job.cap_late != kCapNone) {
      if (at(ready + 1).cap != kCapNone) throw std::logic_error("fast path program: capture");
      at(ready + 1).cap = job.cap_late;
      next = std::max(next, ready + 2);
    }
    last_fin = fin;
    cursor = fin + 1;  // the next job's products follow at once
  }
};

Program build() {
  Scheduler s;
  const std::vector<Job> js = jobs();
  for (const Job& j : js) {
    s.place(j);
  }
  // Every use of a result (write-back, capture) comes before the next result
  // replaces OUT: check on the final timeline.
  {
    std::vector<int> fins;
    for (const auto& [c, u] : s.t)
      if (u.fin) fins.push_back(c);
    for (const auto& [c, u] : s.t) {
      if (!(u.we || u.cap != kCapNone)) continue;
      // The result it uses: the last fin with fin + kOutLatency <= c.
      int used = -1, nextf = 1 << 30;
      for (int f : fins) {
        if (f + kOutLatency <= c)
          used = f;
        else {
          nextf = std::min(nextf, f);
        }
      }
      if (used < 0) throw std::logic_error("fast path program: use before any result");
      if (c >= nextf + kOutLatency) throw std::logic_error("fast path program: result overwritten");
    }
  }
  Program p;
  const int last = s.t.rbegin()->first;
  p.sample_entry = 0;
  for (int c = 0; c <= last; ++c) p.rom.push_back(s.t.count(c) ? s.t[c] : Uop{});
  p.rom.back().done = true;
  p.sample_length = static_cast<int>(p.rom.size());
  p.wait_pc = -1;
  for (int k = 0; k < p.sample_length; ++k)
    if (p.rom[k].wait) {
      if (p.wait_pc >= 0) throw std::logic_error("fast path program: one wait");
      p.wait_pc = k;
    }
  return p;
}

}  // namespace

const Program& program() {
  static const Program p = build();
  return p;
}

namespace {
struct Field {
  int lsb, width;
};
// Bit layout of a ROM word (LSB first), one list for encode and decode.
#define ATMD_UOP_FIELDS(X) \
  X(mac, 1)                \
  X(a_src, 3)              \
  X(a_addr, 6)             \
  X(a_pp, 1)               \
  X(a_p, 1)                \
  X(a_top, 1)              \
  X(b_src, 4)              \
  X(b_pair, 1)             \
  X(b_top, 1)              \
  X(neg, 1)                \
  X(first, 1)              \
  X(rnd, 1)                \
  X(rpos, 6)               \
  X(emit, 1)               \
  X(keep, 1)               \
  X(slot, 2)               \
  X(fin, 1)                \
  X(k, 3)                  \
  X(fs, 4)                 \
  X(outw, 1)               \
  X(lsh2, 1)               \
  X(we, 1)                 \
  X(w_pp, 1)               \
  X(w_top, 1)              \
  X(waddr, 6)              \
  X(widx, 3)               \
  X(cap, 4)                \
  X(wait, 1)               \
  X(done, 1)
}  // namespace

std::uint64_t encode(const Uop& u) {
  std::uint64_t w = 0;
  int lsb = 0;
#define X(name, width)                                                                           \
  if (static_cast<std::uint64_t>(u.name) >> (width)) throw std::logic_error("uop field " #name); \
  w |= static_cast<std::uint64_t>(u.name) << lsb;                                                \
  lsb += (width);
  ATMD_UOP_FIELDS(X)
#undef X
  if (lsb > kUopBits) throw std::logic_error("uop wider than the ROM word");
  return w;
}

Uop decode(std::uint64_t w) {
  Uop u;
  int lsb = 0;
#define X(name, width)                                                                      \
  u.name = static_cast<decltype(u.name)>((w >> lsb) & ((std::uint64_t(1) << (width)) - 1)); \
  lsb += (width);
  ATMD_UOP_FIELDS(X)
#undef X
  return u;
}

std::string uop_sv() {
  const Program& p = program();
  std::ostringstream o;
  o << "// SPDX-License-Identifier: Apache-2.0\n";
  o << "// Generated by `atmd rtl-generate` from host/fast_path_program.cpp; do not edit.\n"
    << "// Included by atmd_fast_path.sv: the micro-op fields and the program's entry points.\n";
  int lsb = 0;
#define X(name, width)                                                                             \
  o << "localparam int Uop_" #name "_Lsb = " << lsb << ", Uop_" #name "_W = " << (width) << ";\n"; \
  lsb += (width);
  ATMD_UOP_FIELDS(X)
#undef X
  o << "localparam int UopBits = " << lsb << ";\n"
    << "localparam int RomWords = " << p.rom.size() << ";\n"
    << "localparam int SampleEntry = " << p.sample_entry << ";\n"
    << "localparam int StateWords = " << kStateWords << ";\n"
    << "localparam int SampleLength = " << p.sample_length << ";\n"
    << "localparam int WaitPc = " << p.wait_pc << ";\n";
  return o.str();
}

std::string rom_sv() {
  const Program& p = program();
  int bits = 0;
#define X(name, width) bits += (width);
  ATMD_UOP_FIELDS(X)
#undef X
  std::ostringstream o;
  o << "// SPDX-License-Identifier: Apache-2.0\n";
  o << "// Generated by `atmd rtl-generate` from host/fast_path_program.cpp; do not edit.\n"
    << "// Included by atmd_fast_path.sv: the micro-op ROM's contents (block RAM).\n"
    << "initial begin\n";
  for (size_t k = 0; k < p.rom.size(); ++k) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(encode(p.rom[k])));
    o << "  rom[" << k << "] = " << bits << "'h" << (buf + (16 - (bits + 3) / 4)) << ";\n";
  }
  o << "end\n";
  return o.str();
}

}  // namespace fastpath
}  // namespace atmd_hls
