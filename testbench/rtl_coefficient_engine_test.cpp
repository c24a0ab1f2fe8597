// SPDX-License-Identifier: Apache-2.0
// atmd_coefficient_engine against the HLS engine (hls/coefficient_engine.hpp):
// every result field and the clock count, bit for bit, for the rig and engine
// configurations over frequency and for perturbed configurations that reach
// every branch (clamped and infeasible guards, saturating reciprocals). Also
// a restart in mid-run: the last start wins; and runs with the shared unit
// lent to the meter's stand-in in bursts: the same bits and clock count.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <random>

#include "Vatmd_coefficient_engine.h"
#include "atmd_core.hpp"
#include "host/config_perturbation.hpp"
#include "host/pack_config.hpp"
#include "host/register_map.hpp"
#include "sim/loop_setup.hpp"
#include "verilator_harness.hpp"

namespace atmd_hls {
namespace {

using atmd_tb::bits;
using atmd_tb::sext;
typedef DefaultFormats F;

class EngineBench {
 public:
  EngineBench() : m_(std::make_unique<Vatmd_coefficient_engine>()) {
    m_->start_i = 0;
    m_->cfg_we_i = 0;
    m_->cfg_swap_i = 0;
    m_->lend_i = 0;
    m_->clk_i = 0;
    m_->rst_ni = 1;
    m_->eval();
    m_->rst_ni = 0;
    m_->eval();
    m_->rst_ni = 1;
    m_->eval();
  }
  // The configuration into the staged input bank (one word per clock, as
  // the core's configuration pass writes it), and the vector in force for
  // the bits and theta0 the engine reads outside its banks.
  void load(const F::freq_t& fe, const CoreConfig& cfg) {
    const std::vector<std::uint32_t> w = config_words(cfg);
    for (size_t k = 0; k < w.size(); ++k) {
      m_->cfg_we_i = 1;
      m_->cfg_word_i = static_cast<std::uint8_t>(k);
      m_->cfg_wdata_i = w[k];
      atmd_tb::clock(*m_);
    }
    m_->cfg_we_i = 0;
    for (size_t k = 0; k < w.size(); ++k) m_->cfg_i[k] = w[k];
    m_->fe_i = bits(fe) & ((std::uint64_t(1) << 40) - 1);
    m_->corr_stiff_i = static_cast<std::uint64_t>(atmd_raw(corr.stiffness));
    m_->corr_beta_i = static_cast<std::uint64_t>(atmd_raw(corr.beta));
  }
  // A start; with swap the staged bank goes in force.
  void start(bool swap) {
    m_->start_i = 1;
    m_->cfg_swap_i = swap;
    atmd_tb::clock(*m_);
    m_->start_i = 0;
    m_->cfg_swap_i = 0;
  }
  // Load, start, then clock until done; returns the clocks the engine ran
  // (those it was not held). restart_after: a start with fe2 (same
  // configuration, no swap) after that many clocks. lend: the unit lent in
  // bursts of 1..150 clocks, one every ~300 clocks on average (a crossing's
  // arithmetic is ~120).
  int run(const F::freq_t& fe, const CoreConfig& cfg, int restart_after = -1,
          const F::freq_t* fe2 = nullptr, std::mt19937_64* lend = nullptr) {
    load(fe, cfg);
    start(true);
    int n = 0, burst = 0;
    while (m_->busy_o && n < 10000) {
      if (n == restart_after) {
        m_->fe_i = bits(*fe2) & ((std::uint64_t(1) << 40) - 1);
        start(false);
        n = 0;
        restart_after = -1;
        continue;
      }
      if (lend) {
        if (burst == 0 && (*lend)() % 300 == 0) burst = 1 + static_cast<int>((*lend)() % 150);
        m_->lend_i = burst > 0;
        if (burst > 0) --burst;
      }
      m_->eval();
      const bool held = m_->held_o;
      atmd_tb::clock(*m_);
      if (held) ++held_clocks;
      else ++n;
    }
    m_->lend_i = 0;
    return n;
  }
  long held_clocks = 0;
  GainCorrectionT<F> corr = no_correction<F>();  // the tuner's correction ports
  Vatmd_coefficient_engine& m() { return *m_; }

 private:
  std::unique_ptr<Vatmd_coefficient_engine> m_;
};

long g_mismatches = 0;

void expect_same(EngineBench& b, const F::freq_t& fe, const CoreConfig& cfg, int clocks,
                 const char* what) {
  EngineRun run{};
  const CoefficientSet<F> e = run_coefficient_engine<F>(fe, b.corr, cfg, &run);
  Vatmd_coefficient_engine& m = b.m();
  const long before =
      ::testing::UnitTest::GetInstance()->current_test_info()->result()->total_part_count();
#define ATMD_CMP(port, w, value) EXPECT_EQ(sext(m.port, w), atmd_raw(value)) << what << ": " #port
  ATMD_CMP(fe_o, 40, e.fe);
  ATMD_CMP(b0_o, 40, e.lpf.b0);
  ATMD_CMP(a1_o, 40, e.lpf.a1);
  ATMD_CMP(a2_o, 40, e.lpf.a2);
  ATMD_CMP(pole_o, 48, e.pole);
  ATMD_CMP(gain_o, 48, e.gain);
  ATMD_CMP(gp_o, 48, e.gains.g_p);
  ATMD_CMP(gv_o, 48, e.gains.g_v);
  ATMD_CMP(gamma_o, 64, e.gains.gamma_n);
  ATMD_CMP(alpha_o, 64, e.gains.alpha_n);
  ATMD_CMP(beta_o, 64, e.gains.beta_n);
#undef ATMD_CMP
  EXPECT_EQ(m.clamped_o != 0, e.gains.clamped) << what;
  EXPECT_EQ(m.feasible_o != 0, e.gains.feasible) << what;
  EXPECT_EQ(m.math_error_o != 0, e.math_error) << what;
  EXPECT_EQ(static_cast<int>(m.cycles_o), run.cycles) << what;
  EXPECT_EQ(clocks, run.cycles) << what;
  if (::testing::UnitTest::GetInstance()->current_test_info()->result()->total_part_count() !=
      before)
    ++g_mismatches;
}

std::vector<atmd::ControllerConfig> variants() {
  std::vector<atmd::ControllerConfig> v;
  atmd::LoopSetup rig;
  rig.controller.beta_poly = {-7.0, -0.3};
  for (auto fb : {atmd::Feedback::Position, atmd::Feedback::Acceleration})
    for (auto ms : {atmd::Measurement::Relative, atmd::Measurement::Absolute}) {
      atmd::ControllerConfig c = rig.controller;
      c.feedback = fb;
      c.measurement = ms;
      v.push_back(c);
    }
  v.push_back(atmd::engine_controller_defaults());
  return v;
}

TEST(RtlCoefficientEngine, SameBitsOverFrequency) {
  EngineBench b;
  int runs = 0;
  for (const auto& c : variants()) {
    const CoreConfig cfg = pack_config<F>(c);
    for (double f = 40.0; f <= 60.0; f += 0.25, ++runs) {
      const F::freq_t fe(f);
      expect_same(b, fe, cfg, b.run(fe, cfg), "sweep");
    }
  }
  std::printf("engine RTL vs HLS: %d runs over frequency\n", runs);
}

TEST(RtlCoefficientEngine, SameBitsOnPerturbedConfigurations) {
  EngineBench b;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> freq(1.0, 120.0);
  const auto base = variants();
  int flagged = 0;
  const int runs = 1500;
  for (int it = 0; it < runs; ++it) {
    const CoreConfig cfg = perturb_config(
        pack_config<F>(base[static_cast<size_t>(it) % base.size()]), rng, 1 + it % 3);
    const F::freq_t fe(freq(rng));
    expect_same(b, fe, cfg, b.run(fe, cfg), "perturbed");
    flagged += b.m().math_error_o;
  }
  EXPECT_GT(flagged, 10);
  std::printf("engine RTL vs HLS: %d perturbed runs (%d flagged), %ld mismatching\n", runs, flagged,
              g_mismatches);
}

// The tuner's correction on the engine's ports (atmd_core ties them to 0
// until the RTL tuner): the HLS engine's bits and clocks for random
// corrections of both signs of beta (the guard's learned c2).
TEST(RtlCoefficientEngine, SameBitsWithTheTunersCorrection) {
  EngineBench b;
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0), freq(40.0, 60.0);
  int runs = 0;
  for (const auto& c : variants()) {
    const CoreConfig cfg = pack_config<F>(c);
    for (int it = 0; it < 40; ++it, ++runs) {
      const F::freq_t fe(freq(rng));
      b.corr.stiffness = F::slow_t(0.4 * cfg.k2_n.to_double() * u(rng));
      b.corr.beta = F::slow_t(2.0 * cfg.c2_n.to_double() * u(rng));
      expect_same(b, fe, cfg, b.run(fe, cfg), "corrected");
    }
  }
  b.corr = no_correction<F>();
  std::printf("engine RTL vs HLS: %d runs with a correction, %ld mismatching\n", runs,
              g_mismatches);
}

TEST(RtlCoefficientEngine, RestartInMidRunGivesTheLastRequest) {
  EngineBench b;
  const CoreConfig cfg = pack_config<F>(variants()[0]);
  const F::freq_t f1(47.0), f2(52.5);
  const int clocks = b.run(f1, cfg, 500, &f2);
  expect_same(b, f2, cfg, clocks, "restart");
}

// The meter borrows the unit between the engine's operations and the engine
// stands still meanwhile: with the unit lent in bursts (the stand-in's
// products moving its done and result under the held engine), every result
// and the clock count stay the HLS engine's.
TEST(RtlCoefficientEngine, SameBitsAndClocksWithTheUnitLent) {
  EngineBench b;
  std::mt19937_64 lend(11), rng(13);
  std::uniform_real_distribution<double> freq(1.0, 120.0);
  const auto base = variants();
  const int runs = 200;
  for (int it = 0; it < runs; ++it) {
    const CoreConfig cfg = it % 2 ? perturb_config(pack_config<F>(base[it % base.size()]), rng, 1)
                                  : pack_config<F>(base[it % base.size()]);
    const F::freq_t fe(it % 2 ? freq(rng) : 40.0 + 0.1 * it);
    expect_same(b, fe, cfg, b.run(fe, cfg, -1, nullptr, &lend), "lent");
  }
  // ~27 bursts of ~75 clocks per run of ~8 000: the holds really happened.
  EXPECT_GT(b.held_clocks, runs * 1000L);
  std::printf("engine RTL vs HLS: %d runs with the unit lent %ld clocks\n", runs, b.held_clocks);
}

}  // namespace
}  // namespace atmd_hls
