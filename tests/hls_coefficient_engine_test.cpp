// SPDX-License-Identifier: Apache-2.0
// The coefficient engine's program against the structured slow path it was
// written from: the same bits in every field, for the rig and engine
// configurations, both feedbacks and measurements, with and without the VCM
// and chain compensation, over the frequency range and over randomly
// perturbed (also unstable and out-of-range) configurations. The program
// must halt within the RTL's clock budget and never read a scratch register
// before writing it (the RTL does not reset them).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include "atmd_core.hpp"
#include "host/config_perturbation.hpp"
#include "host/pack_config.hpp"
#include "sim/loop_setup.hpp"

namespace atmd_hls {
namespace {

typedef DefaultFormats F;
typedef F::slow_t S;

int g_max_cycles = 0;

void expect_same(const CoefficientSet<F>& e, const CoefficientSet<F>& r, const char* what) {
#define ATMD_SAME(field) EXPECT_EQ(atmd_raw(e.field), atmd_raw(r.field)) << what << ": " #field
  ATMD_SAME(fe);
  ATMD_SAME(K);
  ATMD_SAME(lpf.b0);
  ATMD_SAME(lpf.b1);
  ATMD_SAME(lpf.b2);
  ATMD_SAME(lpf.a1);
  ATMD_SAME(lpf.a2);
  ATMD_SAME(pole);
  ATMD_SAME(gain);
  ATMD_SAME(gains.gamma_n);
  ATMD_SAME(gains.alpha_n);
  ATMD_SAME(gains.beta_req_n);
  ATMD_SAME(gains.beta_n);
  ATMD_SAME(gains.beta_min_n);
  ATMD_SAME(gains.g_p);
  ATMD_SAME(gains.g_v);
#undef ATMD_SAME
  EXPECT_EQ(e.gains.clamped, r.gains.clamped) << what;
  EXPECT_EQ(e.gains.feasible, r.gains.feasible) << what;
  EXPECT_EQ(e.math_error, r.math_error) << what;
}

void check(const F::freq_t& fe, const CoreConfigT<F>& cfg, const char* what) {
  EngineRun run{};
  const CoefficientSet<F> e = run_coefficient_engine<F>(fe, cfg, &run);
  const CoefficientSet<F> r = compute_coefficients_structured<F>(fe, cfg);
  EXPECT_TRUE(run.halted) << what;
  EXPECT_FALSE(run.read_unwritten) << what;
  EXPECT_LE(run.cycles, kEngineMaxCycles) << what;
  g_max_cycles = std::max(g_max_cycles, run.cycles);
  expect_same(e, r, what);
}

std::vector<atmd::ControllerConfig> variants() {
  std::vector<atmd::ControllerConfig> v;
  atmd::LoopSetup rig;
  rig.controller.beta_poly = {-7.0, -0.3};  // the design values: bit level, any valid set
  for (auto fb : {atmd::Feedback::Position, atmd::Feedback::Acceleration})
    for (auto m : {atmd::Measurement::Relative, atmd::Measurement::Absolute}) {
      atmd::ControllerConfig c = rig.controller;
      c.feedback = fb;
      c.measurement = m;
      v.push_back(c);
    }
  atmd::ControllerConfig literal = rig.controller;
  literal.chain_compensation = false;
  v.push_back(literal);
  v.push_back(atmd::engine_controller_defaults());
  return v;
}

TEST(CoefficientEngine, SameBitsAsStructuredOverFrequency) {
  for (const auto& c : variants()) {
    const CoreConfigT<F> cfg = pack_config<F>(c);
    for (double f = 40.0; f <= 60.0; f += 0.0625) check(F::freq_t(f), cfg, "sweep");
    check(cfg.fa_hz, cfg, "fa");
  }
  std::printf("engine: %d instructions, at most %d clocks of %d\n", engine::kProgram.size,
              g_max_cycles, kEngineMaxCycles);
}

// Each slow-format field scaled by a random factor in [-2, 3] or replaced by
// a random raw value: unstable plants, clamped and infeasible guards,
// saturating reciprocals. The two must still agree bit for bit.
TEST(CoefficientEngine, SameBitsOnPerturbedConfigurations) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> freq(1.0, 120.0);
  const auto base = variants();
  int clamped = 0, infeasible = 0, bad = 0;
  for (int it = 0; it < 4000; ++it) {
    const CoreConfigT<F> cfg =
        perturb_config(pack_config<F>(base[it % base.size()]), rng, 1 + it % 3);
    const F::freq_t fe = F::freq_t(freq(rng));
    char what[96];
    std::snprintf(what, sizeof what, "perturbed #%d pos %d rel %d vcm %d chain %d", it,
                  cfg.position_feedback, cfg.relative, cfg.vcm, cfg.chain_compensation);
    check(fe, cfg, what);
    const CoefficientSet<F> e = run_coefficient_engine<F>(fe, cfg);
    clamped += e.gains.clamped;
    infeasible += !e.gains.feasible;
    bad += e.math_error;
  }
  // The perturbations must reach the program's branches, or the test proves little.
  EXPECT_GT(clamped, 100);
  EXPECT_GT(infeasible, 100);
  EXPECT_GT(bad, 10);
  std::printf("perturbed: %d clamped, %d infeasible, %d math errors; at most %d clocks\n", clamped,
              infeasible, bad, g_max_cycles);
}

// The tuner's correction as the engine's inputs: the same bits as the
// structured schedule_gains for random corrections (both signs of the learned
// beta: the guard's learned c2), over the variants and frequency; a zero
// correction is the design set itself.
TEST(CoefficientEngine, SameBitsWithTheTunersCorrection) {
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> u(-1.0, 1.0), freq(40.0, 60.0);
  int runs = 0, learned_c2 = 0, differ = 0;
  for (const auto& c : variants()) {
    const CoreConfigT<F> cfg = pack_config<F>(c);
    const double k2 = cfg.k2_n.to_double(), b_scale = cfg.c2_n.to_double();
    for (int it = 0; it < 300; ++it, ++runs) {
      const F::freq_t fe = F::freq_t(freq(rng));
      GainCorrectionT<F> corr;
      corr.stiffness = S(0.4 * k2 * u(rng));  // the default tuner_max_rel bound
      corr.beta = S(2.0 * b_scale * u(rng));
      if (it % 10 == 0) corr.beta = 0;
      learned_c2 += corr.beta < 0;
      EngineRun run{};
      const CoefficientSet<F> e = run_coefficient_engine<F>(fe, corr, cfg, &run);
      const CoefficientSet<F> r = compute_coefficients_structured<F>(fe, corr, cfg);
      EXPECT_TRUE(run.halted);
      EXPECT_FALSE(run.read_unwritten);
      EXPECT_LE(run.cycles, kEngineMaxCycles);
      g_max_cycles = std::max(g_max_cycles, run.cycles);
      expect_same(e, r, "corrected");
      const CoefficientSet<F> d = run_coefficient_engine<F>(fe, cfg);
      differ += atmd_raw(d.gains.g_p) != atmd_raw(e.gains.g_p);
      // Zero correction: the design set, bit for bit.
      expect_same(run_coefficient_engine<F>(fe, no_correction<F>(), cfg), d, "zero correction");
    }
  }
  EXPECT_GT(learned_c2, runs / 3);
  EXPECT_GT(differ, runs / 2);  // the correction reaches the gains
  std::printf("corrected: %d runs, %d with a learned c2; at most %d clocks\n", runs, learned_c2,
              g_max_cycles);
}

// The RTL takes the correction ports as never Min64 (no negation check on
// them): the program only adds and subtracts them, never negates them.
TEST(CoefficientEngine, CorrectionInputsAreNeverNegated) {
  int reads = 0;
  for (int k = 0; k < engine::kProgram.size; ++k) {
    const engine::Instr& in = engine::kProgram.code[k];
    const bool reads_corr = in.op != engine::kOpBranchCfg && in.op != engine::kOpJump &&
                            in.op != engine::kOpHalt &&
                            (in.a == engine::kCorrStiff || in.a == engine::kCorrBeta ||
                             in.b == engine::kCorrStiff || in.b == engine::kCorrBeta);
    if (!reads_corr) continue;
    ++reads;
    EXPECT_FALSE(in.op == engine::kOpMul && in.neg) << "instruction " << k;
    EXPECT_NE(static_cast<int>(in.op), static_cast<int>(engine::kOpRecipSigned)) << k;
  }
  EXPECT_GE(reads, 4);
}

}  // namespace
}  // namespace atmd_hls
