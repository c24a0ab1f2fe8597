// SPDX-License-Identifier: Apache-2.0
#pragma once
// A randomized AXI4-Lite master with a protocol checker, for the Verilated
// atmd_core (any model with its s_axil_* ports). Called around every rising
// clock edge: before_edge() sees the values the edge samples (handshakes,
// the slave's obligations), after_edge() drives the next ones.
//
// The master: AW and W of a write issued independently, each after its own
// random delay (so AW first, W first, together), up to kOutstanding per
// channel; reads likewise; BREADY and RREADY low at random, now and then for
// a long stretch; addresses over the configuration words (any byte offset,
// random WSTRB), the read-only registers, the 64-bit pairs and unmapped
// words; never CTRL (the harness owns the core's commands).
//
// The checker, on every edge:
//   - in reset and the clock after: no READY, no BVALID, no RVALID;
//   - BVALID/RVALID, once high, stay high with BRESP/RDATA/RRESP unchanged
//     until their READY;
//   - a B only after both AW and W of its write, an R only after its AR, in
//     order, with the expected response (OKAY on a configuration word, SLVERR
//     elsewhere) and, where the value is known, the expected data: the
//     shadow as the master wrote it (from the reset values), ID, VERSION.
// Violations are counted with the first one described.
#include <cstdint>
#include <cstdio>
#include <deque>
#include <random>
#include <string>
#include <vector>

#include "host/register_map.hpp"

namespace atmd_tb {

struct AxilStats {
  long writes = 0, reads = 0;  // responses taken
  long slverr = 0, data_checked = 0;
  long locked = 0;  // configuration writes refused while a COMMIT was pending
  long aw_first = 0, w_first = 0, together = 0;
  long b_stalls = 0, r_stalls = 0;  // clocks a response waited for READY
  long violations = 0;
  std::string first_violation;
};

template <class M>
class AxilAgent {
 public:
  static constexpr int kOutstanding = 4;

  explicit AxilAgent(std::uint64_t seed) : rng_(seed) {
    const auto& fields = atmd_hls::config_fields();
    words_ = atmd_hls::config_word_count();
    mask_.assign(static_cast<size_t>(words_), 0);
    for (const auto& f : fields)
      for (int k = 0; 32 * k < f.width; ++k) {
        const int bits = f.width - 32 * k >= 32 ? 32 : f.width - 32 * k;
        const size_t w = (f.address - atmd_hls::kRegConfigBase) / 4 + static_cast<size_t>(k);
        mask_[w] = bits == 32 ? 0xFFFFFFFFu : ((1u << bits) - 1u);
      }
    on_reset();
  }

  // Traffic on or off (off: nothing new is issued; outstanding ones finish).
  void set_active(bool on) { active_ = on; }
  // Yielded (when idle): the agent drives nothing and checks only reset
  // behaviour, while someone else uses the bus.
  void yield(bool y) {
    yielded_ = y;
    b_held_ = r_held_ = false;
  }
  [[nodiscard]] bool idle() const { return writes_.empty() && reads_.empty(); }
  // Someone else wrote the shadow: its words are unknown until written here.
  void forget_shadow() { known_.assign(static_cast<size_t>(words_), false); }
  // The long BREADY/RREADY stalls on or off (off for the mixed runs, where
  // the harness waits for the bus to drain).
  void set_long_stalls(bool on) { long_stalls_ = on; }
  // Beside a harness that COMMITs: a configuration write may be refused
  // (SLVERR, nothing written) while a COMMIT is pending.
  void set_commits_may_lock(bool on) { may_lock_ = on; }

  // rst_ni asserted: everything outstanding is dropped, the shadow is reset.
  void on_reset() {
    writes_.clear();
    reads_.clear();
    in_reset_ = 1;
    b_held_ = r_held_ = false;
    shadow_ = atmd_hls::config_words(atmd_hls::reset_config());
    for (int k = 0; k < words_; ++k)
      shadow_[static_cast<size_t>(k)] &= mask_[static_cast<size_t>(k)];
    known_.assign(static_cast<size_t>(words_), true);
    epoch_.assign(static_cast<size_t>(words_), 0);
  }

  void before_edge(M& m) {
    if (!m.rst_ni) in_reset_ = 1;
    if (in_reset_ > 0) {
      if (m.s_axil_awready_o || m.s_axil_wready_o || m.s_axil_arready_o || m.s_axil_bvalid_o ||
          m.s_axil_rvalid_o)
        violation("READY or a response in reset or the clock after it");
      if (!m.rst_ni) {
        on_reset();
        return;
      }
    }
    if (yielded_) {
      if (in_reset_ > 0 && m.rst_ni) --in_reset_;
      return;
    }
    // Held responses
    if (b_held_ && (!m.s_axil_bvalid_o || m.s_axil_bresp_o != b_resp_))
      violation("BVALID/BRESP changed before BREADY");
    if (r_held_ &&
        (!m.s_axil_rvalid_o || m.s_axil_rdata_o != r_data_ || m.s_axil_rresp_o != r_resp_))
      violation("RVALID/RDATA/RRESP changed before RREADY");
    aw_hs_ = m.s_axil_awvalid_i && m.s_axil_awready_o;
    w_hs_ = m.s_axil_wvalid_i && m.s_axil_wready_o;
    ar_hs_ = m.s_axil_arvalid_i && m.s_axil_arready_o;
    const bool b_hs = m.s_axil_bvalid_o && m.s_axil_bready_i;
    const bool r_hs = m.s_axil_rvalid_o && m.s_axil_rready_i;
    b_held_ = m.s_axil_bvalid_o && !m.s_axil_bready_i;
    r_held_ = m.s_axil_rvalid_o && !m.s_axil_rready_i;
    b_resp_ = m.s_axil_bresp_o;
    r_data_ = m.s_axil_rdata_o;
    r_resp_ = m.s_axil_rresp_o;
    stats.b_stalls += b_held_;
    stats.r_stalls += r_held_;
    if (b_hs) take_b(m.s_axil_bresp_o);
    if (r_hs) take_r(m.s_axil_rdata_o, m.s_axil_rresp_o);
    if (aw_hs_) mark_aw();
    if (w_hs_) mark_w();
    if (ar_hs_) mark_ar();
    if (in_reset_ > 0 && m.rst_ni) --in_reset_;
  }

  void after_edge(M& m) {
    if (yielded_) return;
    if (!m.rst_ni) {
      m.s_axil_awvalid_i = m.s_axil_wvalid_i = m.s_axil_arvalid_i = 0;
      return;
    }
    if (active_) issue();
    drive(m);
    // Response readiness: mostly ready, at times a stall
    m.s_axil_bready_i = next_ready(b_stall_);
    m.s_axil_rready_i = next_ready(r_stall_);
  }

  AxilStats stats;

 private:
  struct Write {
    std::uint32_t addr, data, strb;
    int aw_delay, w_delay;
    bool aw_done = false, w_done = false;
    int resp;
  };
  struct Read {
    std::uint32_t addr;
    int delay;
    bool ar_done = false;
    int resp;
    bool check;
    std::uint32_t data;
    long epoch;  // writes issued to the word before the AR was taken
  };

  void violation(const std::string& what) {
    if (stats.violations++ == 0) stats.first_violation = what;
  }

  bool chance(int percent) { return static_cast<int>(rng_() % 100) < percent; }
  int delay() {
    const int r = static_cast<int>(rng_() % 100);
    if (r < 50) return 0;
    if (r < 90) return static_cast<int>(rng_() % 4);
    return static_cast<int>(rng_() % 60);  // now and then, long apart
  }
  bool next_ready(int& stall) {
    if (stall > 0) {
      --stall;
      return false;
    }
    const int r = static_cast<int>(rng_() % 1000);
    if (long_stalls_ && r < 2)
      stall = 200 + static_cast<int>(rng_() % 1000);
    else if (r < 150)
      stall = static_cast<int>(rng_() % 5);
    return stall == 0;
  }

  bool is_cfg(std::uint32_t addr) const {
    const std::uint32_t a = addr & ~3u;
    return a >= atmd_hls::kRegConfigBase &&
           a < atmd_hls::kRegConfigBase + 4u * static_cast<std::uint32_t>(words_);
  }

  void issue() {
    if (writes_.size() < kOutstanding && chance(30)) {
      Write w{};
      const int kind = static_cast<int>(rng_() % 10);
      if (kind < 7) {
        w.addr = atmd_hls::kRegConfigBase + 4u * static_cast<std::uint32_t>(rng_() % words_) +
                 static_cast<std::uint32_t>(rng_() % 4);  // any byte offset: WSTRB selects
      } else if (kind < 9) {
        static const std::uint32_t ro[] = {atmd_hls::kRegId, atmd_hls::kRegVersion,
                                           atmd_hls::kRegStatus, 0xFF0u, 0x0FCu};
        w.addr = ro[rng_() % 5];
      } else {
        w.addr = 0x800u + 4u * static_cast<std::uint32_t>(rng_() % 64);  // unmapped
      }
      w.data = static_cast<std::uint32_t>(rng_());
      w.strb = chance(60) ? 0xFu : static_cast<std::uint32_t>(rng_() % 16);
      w.aw_delay = delay();
      w.w_delay = delay();
      w.resp = is_cfg(w.addr) ? 0 : 2;
      if (is_cfg(w.addr)) ++epoch_[(w.addr - atmd_hls::kRegConfigBase) / 4];
      if (w.aw_delay < w.w_delay)
        ++stats.aw_first;
      else if (w.w_delay < w.aw_delay)
        ++stats.w_first;
      else
        ++stats.together;
      writes_.push_back(w);
    }
    if (reads_.size() < kOutstanding && chance(30)) {
      Read r{};
      const int kind = static_cast<int>(rng_() % 10);
      if (kind < 5) {
        r.addr = atmd_hls::kRegConfigBase + 4u * static_cast<std::uint32_t>(rng_() % words_) +
                 static_cast<std::uint32_t>(rng_() % 4);
      } else if (kind < 8) {
        const auto& regs = atmd_hls::status_registers();
        const auto& reg = regs[rng_() % regs.size()];
        r.addr = reg.address + (reg.width > 32 && chance(50) ? 4u : 0u);
      } else if (kind < 9) {
        r.addr = chance(50) ? atmd_hls::kRegId : atmd_hls::kRegVersion;
      } else {
        r.addr = 0x800u + 4u * static_cast<std::uint32_t>(rng_() % 64);
      }
      r.delay = delay();
      reads_.push_back(r);
    }
  }

  // The oldest write whose AW (W) is not yet taken gets the AW (W) channel.
  Write* next_aw() {
    for (auto& w : writes_)
      if (!w.aw_done) return &w;
    return nullptr;
  }
  Write* next_w() {
    for (auto& w : writes_)
      if (!w.w_done) return &w;
    return nullptr;
  }
  Read* next_ar() {
    for (auto& r : reads_)
      if (!r.ar_done) return &r;
    return nullptr;
  }

  void drive(M& m) {
    Write* aw = next_aw();
    if (aw && aw->aw_delay > 0) {
      --aw->aw_delay;
      aw = nullptr;
    }
    m.s_axil_awvalid_i = aw != nullptr;
    if (aw) m.s_axil_awaddr_i = aw->addr;
    Write* w = next_w();
    if (w && w->w_delay > 0) {
      --w->w_delay;
      w = nullptr;
    }
    m.s_axil_wvalid_i = w != nullptr;
    if (w) {
      m.s_axil_wdata_i = w->data;
      m.s_axil_wstrb_i = w->strb;
    }
    Read* ar = next_ar();
    if (ar && ar->delay > 0) {
      --ar->delay;
      ar = nullptr;
    }
    m.s_axil_arvalid_i = ar != nullptr;
    if (ar) m.s_axil_araddr_i = ar->addr;
  }

  void mark_aw() {
    if (Write* w = next_aw())
      w->aw_done = true;
    else
      violation("AW handshake with no AW offered");
  }
  void mark_w() {
    if (Write* w = next_w())
      w->w_done = true;
    else
      violation("W handshake with no W offered");
  }
  void mark_ar() {
    Read* r = next_ar();
    if (!r) {
      violation("AR handshake with no AR offered");
      return;
    }
    r->ar_done = true;
    // The expected answer, from the state when the read is taken (writes
    // answered before it are in the shadow model).
    r->resp = 0;
    r->check = false;
    const std::uint32_t a = r->addr & ~3u;
    if (is_cfg(a)) {
      const size_t k = (a - atmd_hls::kRegConfigBase) / 4;
      r->check = known_[k] && !write_pending_to(a);
      r->data = shadow_[k];
      r->epoch = epoch_[k];
    } else if (a == atmd_hls::kRegId) {
      r->check = true;
      r->data = atmd_hls::kIdValue;
    } else if (a == atmd_hls::kRegVersion) {
      r->check = true;
      r->data = atmd_hls::kRegmapVersion;
    } else if (a >= 0x800u) {
      r->resp = 2;
    }
  }
  bool write_pending_to(std::uint32_t word) const {
    for (const auto& w : writes_)
      if ((w.addr & ~3u) == word) return true;
    return false;
  }

  void take_b(int resp) {
    if (writes_.empty() || !writes_.front().aw_done || !writes_.front().w_done) {
      violation("B before its write's AW and W");
      return;
    }
    const Write w = writes_.front();
    writes_.pop_front();
    ++stats.writes;
    stats.slverr += resp == 2;
    const bool locked = may_lock_ && is_cfg(w.addr) && resp == 2;
    stats.locked += locked;
    if (resp != w.resp && !locked)
      violation("BRESP " + std::to_string(resp) + " for a write to " + hex(w.addr));
    if (is_cfg(w.addr) && !locked) {
      const size_t k = (w.addr - atmd_hls::kRegConfigBase) / 4;
      std::uint32_t lanes = 0;
      for (int b = 0; b < 4; ++b)
        if (w.strb & (1u << b)) lanes |= 0xFFu << (8 * b);
      shadow_[k] = (shadow_[k] & ~lanes) | (w.data & lanes & mask_[k]);
      if (w.strb == 0xFu) known_[k] = true;
    }
  }
  void take_r(std::uint32_t data, int resp) {
    if (reads_.empty() || !reads_.front().ar_done) {
      violation("R before its AR");
      return;
    }
    const Read r = reads_.front();
    reads_.pop_front();
    ++stats.reads;
    stats.slverr += resp == 2;
    if (resp != r.resp)
      violation("RRESP " + std::to_string(resp) + " for a read of " + hex(r.addr));
    // A write issued after the AR may land before the read is done (the
    // read waits for RREADY): then the value is not known.
    const std::uint32_t a = r.addr & ~3u;
    const bool stale = is_cfg(a) && epoch_[(a - atmd_hls::kRegConfigBase) / 4] != r.epoch;
    if (r.check && !stale) {
      ++stats.data_checked;
      if (data != r.data)
        violation("RDATA " + hex(data) + " for " + hex(r.addr) + ", expected " + hex(r.data));
    }
  }
  static std::string hex(std::uint32_t v) {
    char b[16];
    std::snprintf(b, sizeof b, "0x%08x", v);
    return b;
  }

  std::mt19937_64 rng_;
  int words_ = 0;
  std::vector<std::uint32_t> mask_, shadow_;
  std::vector<bool> known_;
  std::vector<long> epoch_;
  std::deque<Write> writes_;
  std::deque<Read> reads_;
  bool active_ = true, long_stalls_ = true, yielded_ = false, may_lock_ = false;
  int in_reset_ = 0;
  bool aw_hs_ = false, w_hs_ = false, ar_hs_ = false;
  bool b_held_ = false, r_held_ = false;
  int b_resp_ = 0, r_resp_ = 0;
  std::uint32_t r_data_ = 0;
  int b_stall_ = 0, r_stall_ = 0;
};

}  // namespace atmd_tb
