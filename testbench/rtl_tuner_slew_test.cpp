// SPDX-License-Identifier: Apache-2.0
// atmd_tuner_slew against hls/atmd_core.hpp: the settled test
// (correction_distance <= slew_budget(13) && !sat) on random applied and
// target corrections, and slewed_correction() itself (on a core state whose
// tuner is off, so its target is 0) for every period count 0..13, on values
// from tiny to the format's rails.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>

#include "Vatmd_tuner_slew.h"
#include "atmd_core.hpp"
#include "verilated.h"
#include "verilator_harness.hpp"

namespace {

typedef atmd_hls::DefaultFormats F;
typedef F::slow_t S;

class Slew {
 public:
  Slew()
      : ctx_(std::make_unique<VerilatedContext>()),
        m_(std::make_unique<Vatmd_tuner_slew>(ctx_.get())) {
    Vatmd_tuner_slew& m = *m_;
    m.settle_i = m.slew_i = 0;
    atmd_tb::pulse_reset(m);
    clock();
  }
  void clock() { atmd_tb::clock(*m_); }
  // One run; the clocks it took.
  int run(bool slew, std::int64_t fe, std::int64_t as, std::int64_t ab, std::int64_t ts,
          std::int64_t tb, std::int64_t step, int n) {
    Vatmd_tuner_slew& m = *m_;
    if (m.busy_o) clock();  // the clock of the last run's done_o
    m.settle_i = !slew;
    m.slew_i = slew;
    m.fe_i = static_cast<std::uint64_t>(fe) & ((std::uint64_t(1) << 40) - 1);
    m.app_s_i = static_cast<std::uint64_t>(as);
    m.app_b_i = static_cast<std::uint64_t>(ab);
    m.tgt_s_i = static_cast<std::uint64_t>(ts);
    m.tgt_b_i = static_cast<std::uint64_t>(tb);
    m.slew_step_i = static_cast<std::uint64_t>(step);
    m.periods_i = static_cast<std::uint32_t>(n);
    clock();
    m.settle_i = m.slew_i = 0;
    int clocks = 1;
    while (!m.done_o) {
      clock();
      if (++clocks > 1000) throw std::runtime_error("atmd_tuner_slew: no done_o");
    }
    return clocks;  // the results hold; idle again after this clock
  }
  Vatmd_tuner_slew& m() { return *m_; }

 private:
  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<Vatmd_tuner_slew> m_;
};

// A random raw value of `bits` magnitude bits (sign random), or a rail.
std::int64_t value(std::mt19937_64& g) {
  const int kind = static_cast<int>(g() % 16);
  if (kind == 0) return std::numeric_limits<std::int64_t>::max();
  if (kind == 1) return std::numeric_limits<std::int64_t>::min();
  if (kind == 2) return 0;
  const int bits = static_cast<int>(g() % 63);
  const std::int64_t v = static_cast<std::int64_t>(g() >> (64 - bits - 1) >> 1);
  return (g() & 1) ? -v : v;
}

TEST(RtlTunerSlew, SettledTestAndSlewMatchTheHlsCore) {
  Slew b;
  std::mt19937_64 g(20261217);
  long settled = 0, moved = 0, within = 0, bad = 0, sat = 0;
  int max_settle = 0, max_slew = 0;
  for (int k = 0; k < 40000; ++k) {
    // fe within Q8.32 (0..127 Hz), sometimes 0.
    const std::int64_t fe =
        (k % 50 == 0) ? 0 : static_cast<std::int64_t>(g() % (std::uint64_t(127) << 32));
    const std::int64_t as = value(g), ab = value(g), ts = value(g), tb = value(g);
    const std::int64_t step =
        (k % 3 == 0) ? value(g) : static_cast<std::int64_t>(g() >> (20 + g() % 40));
    atmd_hls::GainCorrectionT<F> a, t;
    a.stiffness = atmd_from_raw<S>(as);
    a.beta = atmd_from_raw<S>(ab);
    t.stiffness = atmd_from_raw<S>(ts);
    t.beta = atmd_from_raw<S>(tb);
    const F::freq_t f = atmd_from_raw<F::freq_t>(fe);
    atmd_hls::CoreState st;
    st.cfg.tuner.slew_step = atmd_from_raw<S>(step);
    bool s = false;
    const bool want = atmd_hls::correction_distance<F>(a, t, f, &s) <=
                          atmd_hls::slew_budget<F>(st.cfg, atmd_hls::kCoefficientLatency + 1) &&
                      !s;
    max_settle = std::max(max_settle, b.run(false, fe, as, ab, ts, tb, step, 0));
    ASSERT_EQ(b.m().settled_o != 0, want) << "settle " << k;
    settled += want;
    sat += s;
    // The slew toward 0 (the tuner off: correction_at() is 0), n periods.
    const int n = static_cast<int>(g() % 14);
    st.applied = a;
    st.slew_periods = static_cast<std::uint32_t>(n);
    bool bd = false;
    const atmd_hls::GainCorrectionT<F> r = atmd_hls::slewed_correction<F>(f, st, &bd);
    max_slew = std::max(max_slew, b.run(true, fe, as, ab, 0, 0, step, n));
    ASSERT_EQ(atmd_tb::sext(b.m().app_s_o, 64), atmd_raw(r.stiffness)) << "slew " << k;
    ASSERT_EQ(atmd_tb::sext(b.m().app_b_o, 64), atmd_raw(r.beta)) << "slew " << k;
    ASSERT_EQ(b.m().bad_o != 0, bd) << "slew " << k;
    moved += r.stiffness != a.stiffness || r.beta != a.beta;
    within += r.stiffness == 0 && r.beta == 0;
    bad += bd;
  }
  std::printf(
      "atmd_tuner_slew: 40000 settled tests (%ld settled, %ld saturated), 40000 slews "
      "(%ld moved, %ld reached the target, %ld flagged); longest %d and %d clocks\n",
      settled, sat, moved, within, bad, max_settle, max_slew);
  EXPECT_GT(settled, 1000);
  EXPECT_GT(moved - within, 1000);  // partial steps, through the reciprocal
  EXPECT_GT(within, 1000);
  EXPECT_GT(sat, 0);
  EXPECT_LE(max_settle, 90);  // from the start's clock to done_o
  EXPECT_LE(max_slew, 160);
}

}  // namespace
