// SPDX-License-Identifier: Apache-2.0
// The fixed-point self-tuner (hls/tuner.hpp) against the float one
// (golden_model/controller/tuner.hpp): its sine/cosine source, a replay of
// the float closed loop's tuner inputs into both tuners, and the table's
// operations and clamps on synthetic inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <vector>

#include "analysis/robustness.hpp"
#include "atmd_units.h"
#include "host/tuner_config.hpp"
#include "io/errors.hpp"
#include "sim/closed_loop.hpp"

namespace atmd {
namespace {

typedef atmd_hls::DefaultFormats Fmt;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

TEST(HlsTuner, SineCosineSourceWithinItsStatedBound) {
  // The table's ends are exact, its entries rise.
  EXPECT_EQ(atmd_hls::tuner_detail::kSine.v[0], 0u);
  EXPECT_EQ(atmd_hls::tuner_detail::kSine.v[atmd_hls::kSineEntries - 1], 1u << 23);
  for (int i = 1; i < atmd_hls::kSineEntries; ++i)
    EXPECT_GT(atmd_hls::tuner_detail::kSine.v[i], atmd_hls::tuner_detail::kSine.v[i - 1]);
  // Every one of the 2^24 values of the phase's top 24 bits (the index and
  // the interpolation's top 13 bits), the low 8 bits varied, plus the
  // quadrant edges.
  const double lsb = std::ldexp(1.0, -23);
  double worst_s = 0.0, worst_c = 0.0;
  uint32_t lcg = 12345u;
  auto check = [&](uint32_t p) {
    const atmd_hls::SinCos r = atmd_hls::sincos_turns(p);
    const double x = kTwoPi * std::ldexp(static_cast<double>(p), -32);
    worst_s = std::max(worst_s, std::abs(r.s.to_double() - std::sin(x)));
    worst_c = std::max(worst_c, std::abs(r.c.to_double() - std::cos(x)));
  };
  for (uint32_t k = 0; k < (1u << 24); ++k) {
    lcg = lcg * 1664525u + 1013904223u;
    check((k << 8) | (lcg >> 24));
  }
  for (uint32_t q = 0; q < 4; ++q)
    for (int d = -2; d <= 2; ++d) check((q << 30) + static_cast<uint32_t>(d));
  // And every phase, to the last bit, of the intervals at the quarter's
  // ends and middle (steepest, most curved, between) in all four quadrants.
  for (uint32_t q = 0; q < 4; ++q)
    for (const uint32_t idx : {0u, 256u, 511u})
      for (uint32_t fr = 0; fr < (1u << atmd_hls::kSineFracBits); ++fr)
        check((q << 30) | (idx << atmd_hls::kSineFracBits) | fr);
  std::printf("sine source: worst error sin %.3g (%.2f LSB), cos %.3g (%.2f LSB), bound %d LSB\n",
              worst_s, worst_s / lsb, worst_c, worst_c / lsb, atmd_hls::kSineErrorBoundLsb);
  EXPECT_LE(worst_s, atmd_hls::kSineErrorBoundLsb * lsb);
  EXPECT_LE(worst_c, atmd_hls::kSineErrorBoundLsb * lsb);
  // The bound is tight: the interpolation error alone is 1.18e-6 (9.9 LSB).
  EXPECT_GE(std::max(worst_s, worst_c), 9.5 * lsb);
}

LoopSetup rig(const PlantPerturbation& p, Measurement m, double fe) {
  LoopSetup s;
  // The perfect model on purpose: the plant error is the test's own perturbation.
  s.controller.beta_poly = {-7.0, -0.3};
  s.controller.tuner_enable = true;
  s.controller.measurement = m;
  s.rig = perturbed(s.rig, p);
  s.fe_of_t = [fe](double) { return fe; };
  s.start_steady = true;
  return s;
}

std::vector<TunerInputs> record(const LoopSetup& s, double seconds) {
  auto port = std::make_unique<FloatControllerPort>(s.controller);
  ClosedLoop loop(s, std::move(port));
  std::vector<TunerInputs> r;
  const long n = std::lround(seconds / s.controller.Ts);
  r.reserve(static_cast<size_t>(n));
  for (long k = 0; k < n; ++k) r.push_back(loop.step().out.trace.tuner_inputs);
  return r;
}

// Budgets. The engine arithmetic after normalization is ~1e-10 relative,
// the accumulators ~1e-12; what remains is the sine source's 1.3e-6: its
// fundamental is a gain common to both channels (cancels in E and q), the
// rest mixes each channel's content away from fe (noise, transients) into
// its phasors, relative to what is at fe (with an exact sine in its place,
// an experiment, E's error falls to <= 5e-10 and the table's to 1e-8 N/m).
//  * E: measured 0.7e-9 .. 2.0e-7 relative where E stands out of its
//    noise; where it does not (a look the gate refuses, near the optimum)
//    the error is absolute, at most 3.8e-7 of the noise (k2 +1 % absolute:
//    1.2e-6 of an |E| far inside its noise). Budget 5e-7 of |E| plus 1e-6
//    of the noise.
//  * The noise |E| sqrt(q), q = var(a1) / |a1|^2 = (m Q - |S0|^2) /
//    ((m - 1) |S0|^2): where the table's phasor barely varies from period
//    to period the difference cancels and q's error is absolute (~1e-10),
//    so the budget is 5e-8 of the noise plus 5e-9 of |E| (measured: up to
//    2.3e-8 of itself where the noise matters; 2.3e-7 of itself but 4e-10
//    of |E| where it is 1/55 of |E|, far from the shrink threshold; at most
//    0.45 of the budget).
//  * The table: an update moves the bins by the split of d = -step shrink
//    E, so its error is E's relative error times the move plus the shrink's
//    error c^2 dq times the unshrunk step (q's error dominates), plus the
//    reciprocals' 3 x 2^-39 and 4 LSB of rounding. That budget, summed per
//    bin over the updates from the errors measured at their looks, must
//    cover the table's error with 25 % margin (measured 0.60 .. 0.96 of it;
//    0.4e-10 .. 2.3e-9 of the largest correction): the update arithmetic
//    adds no error beyond what the looks carry.
constexpr double kBudgetENoise = 1e-6;
constexpr double kBudgetE = 5e-7, kBudgetNoise = 5e-8, kBudgetNoiseE = 5e-9, kTableMargin = 1.25;

struct ReplayFigures {
  long looks = 0, updates = 0, reflexes = 0;
  long longest = 0;  // periods of the longest lock-in looked at
  long look_mismatch = 0, update_mismatch = 0;
  double e_rel = 0.0;      // worst |E_fx - E_fl| / |E_fl| at a look
  double e_noise = 0.0;    // worst |E_fx - E_fl| / noise_fl
  double e_fit = 0.0;      // worst |E_fx - E_fl| / (budget |E| + budget noise)
  double noise_rel = 0.0;  // worst |noise_fx - noise_fl| / noise_fl
  double noise_e = 0.0;    // worst |noise_fx - noise_fl| / |E_fl|
  double noise_fit = 0.0;  // worst |noise_fx - noise_fl| / (budget rel noise + budget |E|)
  double table_abs = 0.0;  // worst |bin_fx - bin_fl| after an update, as stiffness [N/m]
  double table_max = 0.0;  // largest |bin| seen [N/m]
  double table_fit = 0.0;  // worst |bin_fx - bin_fl| / its propagated budget
  // Closest approach of the float's shrink decision to its threshold:
  // min over looks of |c^2 noise^2 / |E|^2 - 1|.
  double shrink_margin = 1e300;
};

// Both tuners on the same quantized inputs, open loop; compared at every
// sample (decisions), every look (E, noise) and after every update (table).
ReplayFigures replay(const ControllerConfig& cfg, const std::vector<TunerInputs>& in) {
  const atmd_hls::TunerUnits u = atmd_hls::tuner_units(cfg);
  Tuner ft(cfg);
  atmd_hls::Tuner ht(atmd_hls::pack_tuner_config<Fmt>(cfg));
  ReplayFigures f;
  std::complex<double> prev_e = ft.last_error();
  double prev_noise = ft.last_noise();
  uint32_t prev_looks = 0;
  const double fe_w = kTwoPi * 50.0;
  const double lsb = std::ldexp(1.0, -44) / u.stiffness;  // slow_t's LSB [N/m]
  std::vector<TunerCorrection> prev_table = ft.table();
  std::vector<double> budget(prev_table.size(), 0.0);  // per bin [N/m]
  for (size_t k = 0; k < in.size(); ++k) {
    const bool uf = ft.step(atmd_hls::quantized_inputs<Fmt>(in[k], u));
    const bool uh = ht.step(atmd_hls::tuner_sample<Fmt>(in[k], u));
    const bool look_f = ft.last_error() != prev_e || ft.last_noise() != prev_noise;
    const bool look_h = ht.looks() != prev_looks;
    prev_e = ft.last_error();
    prev_noise = ft.last_noise();
    prev_looks = ht.looks();
    if (look_f != look_h) {
      ++f.look_mismatch;
      ADD_FAILURE() << "look at sample " << k << ": float " << look_f << ", fixed " << look_h;
    }
    if (uf != uh) {
      ++f.update_mismatch;
      ADD_FAILURE() << "update at sample " << k << ": float " << uf << ", fixed " << uh;
    }
    if (look_f && look_h) {
      ++f.looks;
      f.longest = std::max(f.longest, static_cast<long>(ht.debug().periods));
      const std::complex<double> ef = ft.last_error();
      const std::complex<double> eh(ht.last_error().re.to_double() / u.stiffness,
                                    ht.last_error().im.to_double() / u.stiffness);
      f.e_rel = std::max(f.e_rel, std::abs(eh - ef) / std::abs(ef));
      f.e_noise = std::max(f.e_noise, std::abs(eh - ef) / ft.last_noise());
      f.e_fit = std::max(
          f.e_fit, std::abs(eh - ef) / (kBudgetE * std::abs(ef) + kBudgetENoise * ft.last_noise()));
      const double nh = ht.last_noise().to_double() / u.stiffness;
      const double dn = std::abs(nh - ft.last_noise());
      f.noise_rel = std::max(f.noise_rel, dn / ft.last_noise());
      f.noise_e = std::max(f.noise_e, dn / std::abs(ef));
      f.noise_fit = std::max(f.noise_fit,
                             dn / (kBudgetNoise * ft.last_noise() + kBudgetNoiseE * std::abs(ef)));
      const double c2 = atmd_tuner_gate_c2(cfg.tuner_noise_sigmas, cfg.tuner_periods);
      f.shrink_margin = std::min(f.shrink_margin,
                                 std::abs(c2 * std::norm(ft.last_noise()) / std::norm(ef) - 1.0));
    }
    if (uf && uh) {
      // This update's errors carried onto the bins it moved: E's relative
      // error times the move, plus the shrink's error c^2 dq times the
      // unshrunk step (split factor <= 1.21), plus 4 LSB of rounding.
      double e_rel = 0.0, dstep = 0.0;
      if (look_f) {
        const std::complex<double> ef = ft.last_error();
        e_rel = std::abs(std::complex<double>(ht.last_error().re.to_double() / u.stiffness,
                                              ht.last_error().im.to_double() / u.stiffness) -
                         ef) /
                std::abs(ef);
        const double c2 = cfg.tuner_shrink_sigmas * cfg.tuner_shrink_sigmas;
        const double dq =
            std::abs(ht.debug().q.to_double() - std::norm(ft.last_noise()) / std::norm(ef));
        dstep = 1.21 * cfg.tuner_step * std::abs(ef) * c2 * dq * 50.0 / std::min(50.0, in[k].fe_hz);
      }
      for (int i = 0; i < ht.bins(); ++i) {
        const TunerCorrection b = ft.table()[static_cast<size_t>(i)];
        const TunerCorrection& a = prev_table[static_cast<size_t>(i)];
        const double moved =
            std::max(std::abs(b.stiffness - a.stiffness), std::abs(b.beta - a.beta) * fe_w);
        if (moved > 0.0)
          budget[static_cast<size_t>(i)] +=
              moved * (e_rel + 3.0 * std::ldexp(1.0, -39)) + dstep + 4.0 * lsb;
        const atmd_hls::TunerBinT<Fmt> h = ht.bin(i);
        const double ds = h.stiffness.to_double() / u.stiffness - b.stiffness;
        const double db = (h.beta.to_double() / u.beta - b.beta) * fe_w;
        const double err = std::max(std::abs(ds), std::abs(db));
        f.table_abs = std::max(f.table_abs, err);
        f.table_max =
            std::max(f.table_max, std::max(std::abs(b.stiffness), std::abs(b.beta) * fe_w));
        if (err > 0.0) f.table_fit = std::max(f.table_fit, err / budget[static_cast<size_t>(i)]);
      }
      prev_table = ft.table();
    }
  }
  f.updates = ft.updates();
  f.reflexes = ft.reflexes();
  EXPECT_EQ(static_cast<long>(ht.updates()), ft.updates());
  EXPECT_EQ(static_cast<long>(ht.reflexes()), ft.reflexes());
  // No accumulator, sum or look ever reached its format's bound.
  EXPECT_EQ(ht.debug().accumulator_saturations, 0);
  EXPECT_EQ(ht.debug().look_saturations, 0);
  return f;
}

void replay_scenario(const LoopSetup& s, double seconds, const char* label, long min_updates,
                     long min_reflexes = 0) {
  const std::vector<TunerInputs> in = record(s, seconds);
  const ReplayFigures f = replay(s.controller, in);
  std::printf(
      "%s, %s: %ld looks (longest %ld periods), %ld updates, %ld reflexes; worst E error %.3g rel, "
      "noise %.3g rel "
      "(%.3g of |E|, %.2f of its budget), table %.3g N/m (%.2g of the largest bin, %.1f N/m; "
      "%.2f of the propagated budget); "
      "shrink decision margin %.3g; E error %.3g of the noise, %.2f of its budget\n",
      label, to_string(s.controller.measurement), f.looks, f.longest, f.updates, f.reflexes,
      f.e_rel, f.noise_rel, f.noise_e, f.noise_fit, f.table_abs, f.table_abs / f.table_max,
      f.table_max, f.table_fit, f.shrink_margin, f.e_noise, f.e_fit);
  EXPECT_GE(f.updates, min_updates);
  EXPECT_GE(f.reflexes, min_reflexes);
  EXPECT_EQ(f.look_mismatch, 0);
  EXPECT_EQ(f.update_mismatch, 0);
  EXPECT_LE(f.e_fit, 1.0);
  EXPECT_LE(f.noise_fit, 1.0);
  EXPECT_LE(f.table_fit, kTableMargin);
}

TEST(HlsTuner, ReplayK2Plus1Relative) {
  replay_scenario(rig({0.0, 0.01, 0.0, 1.0}, Measurement::Relative, 50.0), 8.0, "k2 +1 %", 3);
}
TEST(HlsTuner, ReplayK2Plus3Relative) {
  replay_scenario(rig({0.0, 0.03, 0.0, 1.0}, Measurement::Relative, 50.0), 8.0, "k2 +3 %", 3);
}
TEST(HlsTuner, ReplayK2Plus1Absolute) {
  replay_scenario(rig({0.0, 0.01, 0.0, 1.0}, Measurement::Absolute, 50.0), 8.0, "k2 +1 %", 3);
}
TEST(HlsTuner, ReplayK2Plus3Absolute) {
  replay_scenario(rig({0.0, 0.03, 0.0, 1.0}, Measurement::Absolute, 50.0), 8.0, "k2 +3 %", 3);
}
TEST(HlsTuner, ReplayLongLockInsNearTheOptimum) {
  // 30 s: after convergence the lock-in doubles up to tuner_max_periods
  // (640) and starts over, E within its noise (the shrink's threshold).
  replay_scenario(rig({0.0, 0.01, 0.0, 1.0}, Measurement::Relative, 50.0), 30.0, "k2 +1 %, 30 s",
                  3);
}
TEST(HlsTuner, ReplayFrequencySteps) {
  // k2 +3 %, 50 -> 47.3 -> 52.8 Hz, 6 s each: lock-ins restarted by the
  // step, the window's ramp, updates split between two bins.
  LoopSetup s = rig({0.0, 0.03, 0.0, 1.0}, Measurement::Relative, 50.0);
  s.fe_of_t = [](double t) { return t < 6.0 ? 50.0 : (t < 12.0 ? 47.3 : 52.8); };
  replay_scenario(s, 18.0, "k2 +3 %, 50 / 47.3 / 52.8 Hz",
                  5);  // 47.3 and 52.8 Hz start from the fill
}
TEST(HlsTuner, ReplayGrowthReflexPlant) {
  // c2 x0.7, m2 -10 %, Kf +10 % at 52.5 Hz: the design set is unstable, the
  // growth reflex acts twice (tuner_test.cpp: NoUpdateDestabilizesTheTrueLoop).
  replay_scenario(rig({-0.1, 0.0, 0.1, 0.7}, Measurement::Relative, 52.5), 10.0,
                  "m2 -10 %, Kf +10 %, c2 x0.7, 52.5 Hz", 1, 1);
}
TEST(HlsTuner, ReplayOverLimitPlant) {
  // 45 Hz with k2 +10 %: the tuned state needs more than the current limit.
  replay_scenario(rig({0.0, 0.1, 0.0, 1.0}, Measurement::Relative, 45.0), 12.0, "k2 +10 %, 45 Hz",
                  1, 1);
}

// --- the table's operations on synthetic inputs --------------------------
// Both tuners side by side on a stream whose E is known: a1 and a2 pure
// phasors at fe (relative measurement, E = m2 we^2 A1 / (A2 - A1)).
struct Pair {
  explicit Pair(const ControllerConfig& c)
      : cfg(c), u(atmd_hls::tuner_units(cfg)), ft(cfg), ht(atmd_hls::pack_tuner_config<Fmt>(cfg)) {}
  ControllerConfig cfg;
  atmd_hls::TunerUnits u;
  Tuner ft;
  atmd_hls::Tuner ht;
  long n = 0;
  double fe = 50.0;
  std::complex<double> a1{0.0, 0.0}, a2{0.02, 0.0};  // [FS]
  double a2_growth = 1.0;                            // absorber amplitude factor per sample
  bool beta_clamped = false;

  // The stream that measures E (N/m, complex) with the absorber at 0.02 FS.
  void measure(std::complex<double> e) {
    const double we = kTwoPi * fe;
    const std::complex<double> d(0.02, 0.0);
    a1 = e * d / (cfg.m2() * we * we);
    a2 = a1 + d;
  }
  // Runs `samples` periods; returns the updates, asserting both agree.
  long run(long samples) {
    long updates = 0;
    for (long k = 0; k < samples; ++k, ++n) {
      const double ph = kTwoPi * fe * cfg.Ts * static_cast<double>(n);
      const std::complex<double> rot = std::polar(1.0, ph);
      a2 *= a2_growth;
      TunerInputs in;
      in.table_a = (a1 * rot).real() * u.A_fs;
      in.absorber_a = (a2 * rot).real() * u.A_fs;
      in.fe_hz = fe;
      in.engaged = true;
      in.beta_clamped = beta_clamped;
      const bool uf = ft.step(atmd_hls::quantized_inputs<Fmt>(in, u));
      const bool uh = ht.step(atmd_hls::tuner_sample<Fmt>(in, u));
      EXPECT_EQ(uf, uh) << "sample " << n;
      if (uf) ++updates;
    }
    EXPECT_EQ(static_cast<long>(ht.updates()), ft.updates());
    EXPECT_EQ(static_cast<long>(ht.reflexes()), ft.reflexes());
    expect_tables_agree();
    return updates;
  }
  double s_of(const atmd_hls::TunerBinT<Fmt>& b) const {
    return b.stiffness.to_double() / u.stiffness;
  }
  double b_of(const atmd_hls::TunerBinT<Fmt>& b) const { return b.beta.to_double() / u.beta; }
  void expect_tables_agree() const {
    ASSERT_EQ(static_cast<size_t>(ht.bins()), ft.table().size());
    for (int i = 0; i < ht.bins(); ++i) {
      const TunerCorrection f = ft.table()[static_cast<size_t>(i)];
      EXPECT_NEAR(s_of(ht.bin(i)), f.stiffness, 1e-9 * std::abs(f.stiffness) + 1e-9) << "bin " << i;
      EXPECT_NEAR(b_of(ht.bin(i)), f.beta, 1e-9 * std::abs(f.beta) + 1e-11) << "bin " << i;
    }
  }
  [[nodiscard]] std::complex<double> correction_fx(double f) const {
    const atmd_hls::TunerBinT<Fmt> c = ht.correction_at(atmd_hls::DefaultFormats::freq_t(f));
    return {s_of(c), b_of(c)};
  }
};

ControllerConfig tuner_config() {
  ControllerConfig c;
  c.beta_poly = {-7.0, -0.3};  // the design values: a valid configuration is all it needs
  c.tuner_enable = true;
  return c;
}
constexpr long kSecond = 50000;  // samples at 20 us

TEST(HlsTuner, FrozenItLearnsNothingAndResumesWhenReleased) {
  Pair p(tuner_config());
  p.measure({100.0, 0.0});
  p.ft.set_frozen(true);
  p.ht.set_frozen(true);
  EXPECT_TRUE(p.ht.frozen());
  EXPECT_EQ(p.run(kSecond), 0);
  EXPECT_EQ(p.ht.looks(), 0u);
  for (int i = 0; i < p.ht.bins(); ++i) EXPECT_EQ(p.ht.bin(i).stiffness, 0);
  p.ft.set_frozen(false);
  p.ht.set_frozen(false);
  // Settle 5 periods, look at 10: an update every 15 periods (0.3 s).
  EXPECT_EQ(p.run(kSecond), 3);
  // Each removes 0.8 of the (unchanging) E = 100 N/m at 50 Hz.
  EXPECT_NEAR(p.correction_fx(50.0).real(), -240.0, 1e-6);
}

TEST(HlsTuner, ResetToDesignClearsTheTable) {
  ControllerConfig c = tuner_config();
  c.tuner_reflex_holdoff_s = 0.0;
  Pair p(c);
  p.measure({100.0, 50.0});
  EXPECT_GE(p.run(kSecond), 1);
  EXPECT_NE(p.ht.correction_at(Fmt::freq_t(50.0)).stiffness, 0);
  p.ft.reset_to_design();
  p.ht.reset_to_design();
  for (int i = 0; i < p.ht.bins(); ++i) {
    EXPECT_EQ(p.ht.bin(i).stiffness, 0) << i;
    EXPECT_EQ(p.ht.bin(i).beta, 0) << i;
  }
  p.expect_tables_agree();
}

TEST(HlsTuner, SavedTableRestoresBitExactAndWrongSizesAreRefused) {
  Pair p(tuner_config());
  p.measure({300.0, -120.0});
  EXPECT_GE(p.run(kSecond), 1);
  const int n = p.ht.bins();
  EXPECT_EQ(n, 21);  // 45..55 Hz in 0.5 Hz bins
  std::vector<atmd_hls::TunerBinT<Fmt>> saved(static_cast<size_t>(n));
  EXPECT_FALSE(p.ht.save_table(saved.data(), n - 1));
  ASSERT_TRUE(p.ht.save_table(saved.data(), n));
  const std::vector<TunerCorrection> saved_f = p.ft.table();
  p.ht.reset_to_design();
  p.ft.reset_to_design();
  EXPECT_FALSE(p.ht.load_table(saved.data(), n + 1));
  EXPECT_EQ(p.ht.bin(10).stiffness, 0);  // unchanged by the refusal
  ASSERT_TRUE(p.ht.load_table(saved.data(), n));
  p.ft.load_table(saved_f);
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(p.ht.bin(i).stiffness, saved[static_cast<size_t>(i)].stiffness) << i;
    EXPECT_EQ(p.ht.bin(i).beta, saved[static_cast<size_t>(i)].beta) << i;
  }
  // Learning goes on from the restored table as the float's does.
  p.run(kSecond);
}

TEST(HlsTuner, BinEdgesInterpolationAndTheLeastSquaresSplit) {
  Pair p(tuner_config());
  const int n = p.ht.bins();
  std::vector<atmd_hls::TunerBinT<Fmt>> t(static_cast<size_t>(n));
  std::vector<TunerCorrection> tf(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    tf[static_cast<size_t>(i)] = {10.0 * i, -0.01 * i};
    t[static_cast<size_t>(i)].stiffness = Fmt::slow_t(10.0 * i * p.u.stiffness);
    t[static_cast<size_t>(i)].beta = Fmt::slow_t(-0.01 * i * p.u.beta);
  }
  ASSERT_TRUE(p.ht.load_table(t.data(), n));
  p.ft.load_table(tf);
  // On a bin edge: that bin; between: linear; outside: the end bins.
  const double lsb = std::ldexp(1.0, -44) / p.u.stiffness;
  for (const double f : {45.0, 45.5, 47.0, 45.25, 50.1, 54.9, 55.0, 44.0, 56.0}) {
    const std::complex<double> c = p.correction_fx(f);
    const TunerCorrection cf = p.ft.correction_at(Fmt::freq_t(f).to_double());
    EXPECT_NEAR(c.real(), cf.stiffness, 4 * lsb) << f << " Hz";
    EXPECT_NEAR(c.imag(), cf.beta, 4 * lsb) << f << " Hz";
  }
  EXPECT_EQ(p.ht.correction_at(Fmt::freq_t(47.0)).stiffness, t[4].stiffness);
  EXPECT_EQ(p.ht.correction_at(Fmt::freq_t(44.0)).stiffness, t[0].stiffness);
  EXPECT_EQ(p.ht.correction_at(Fmt::freq_t(55.0)).stiffness, t[20].stiffness);
  EXPECT_EQ(p.ht.correction_at(Fmt::freq_t(56.0)).stiffness, t[20].stiffness);
  // An update on a bin edge moves that bin alone; between two bins it moves
  // both, and the interpolated value at fe by exactly the step.
  p.fe = 47.0;
  p.measure({100.0, 0.0});
  ASSERT_EQ(p.run(15 * 1064), 1);
  const std::complex<double> after_edge = p.correction_fx(47.0);
  EXPECT_NEAR(after_edge.real() - 40.0, -80.0, 1e-6);
  EXPECT_EQ(p.ht.bin(3).stiffness, t[3].stiffness);
  EXPECT_EQ(p.ht.bin(5).stiffness, t[5].stiffness);
  p.fe = 47.25;
  p.measure({100.0, 0.0});
  const std::complex<double> before_mid = p.correction_fx(47.25);
  const Fmt::slow_t b6 = p.ht.bin(6).stiffness;
  const long k = p.run(kSecond / 2);
  ASSERT_GE(k, 1);
  EXPECT_NEAR(p.correction_fx(47.25).real() - before_mid.real(), -80.0 * static_cast<double>(k),
              1e-6 * static_cast<double>(k));
  EXPECT_EQ(p.ht.bin(6).stiffness, b6);
}

TEST(HlsTuner, MaxStepMaxCorrectionAndBetaBoundClamp) {
  Pair p(tuner_config());
  const double max_step = p.cfg.tuner_max_step_rel * p.cfg.k2;  // 2035.7 N/m
  const double lsb = std::ldexp(1.0, -44) / p.u.stiffness;
  // E = 20 000 N/m asks for 16 000 N/m: the step is clamped to max_step.
  p.measure({20000.0, 0.0});
  ASSERT_EQ(p.run(15 * 1000), 1);
  // To the reciprocal's 2^-39 of the clamp factor max_step / |d|.
  EXPECT_NEAR(p.correction_fx(50.0).real(), -max_step, max_step * std::ldexp(1.0, -39) + 8 * lsb);
  // Near the bound: the next steps stop exactly on tuner_max_rel k2.
  const double max_s = p.cfg.tuner_max_rel * p.cfg.k2;
  EXPECT_EQ(p.run(15 * 1000 * 12), 12);
  EXPECT_EQ(p.ht.bin(10).stiffness, Fmt::slow_t(-max_s * p.u.stiffness));
  EXPECT_DOUBLE_EQ(p.ft.table()[10].stiffness, -max_s);
  // Beta: an E that asks for more damping stops at the beta bound.
  p.measure({0.0, -20000.0});
  p.run(15 * 1000 * 40);
  const double max_b = p.cfg.tuner_max_rel * p.cfg.k2 / (kTwoPi * p.cfg.window_hi_hz);
  EXPECT_EQ(p.ht.bin(10).beta, Fmt::slow_t(max_b * p.u.beta));
  EXPECT_DOUBLE_EQ(p.ft.table()[10].beta, max_b);
}

TEST(HlsTuner, GrowthReflexSetsABetaFloorThatNewtonStepsRespect) {
  ControllerConfig c = tuner_config();
  c.tuner_reflex_holdoff_s = 0.0;
  Pair p(c);
  // Table still (nothing to measure), absorber growing 14 % a block of 10
  // periods (power x1.3 > tuner_growth 1.1): the reflex at the second block.
  p.a1 = 0.0;
  p.a2 = 0.02;
  p.a2_growth = std::pow(1.14, 1.0 / 10000.0);
  p.run(20 * 1000 + 1);
  ASSERT_EQ(p.ht.reflexes(), 1u);
  EXPECT_EQ(p.ht.updates(), 0u);
  const double reflex = c.tuner_reflex_beta_rel * c.guard_c2;  // 0.7 Ns/m on bins 10, 11
  EXPECT_NEAR(p.b_of(p.ht.bin(10)), reflex, 1e-12);
  EXPECT_NEAR(p.b_of(p.ht.bin(11)), reflex, 1e-12);
  // An E that asks for less damping: the stiffness moves, beta stays on the floor.
  p.a2_growth = 1.0;
  p.measure({50.0, 400.0});
  EXPECT_GE(p.run(kSecond), 2);
  EXPECT_NEAR(p.b_of(p.ht.bin(10)), reflex, 1e-12);
  EXPECT_LT(p.s_of(p.ht.bin(10)), -10.0);
  // Reset to design clears the floor: the same E now removes damping.
  p.ft.reset_to_design();
  p.ht.reset_to_design();
  EXPECT_GE(p.run(kSecond), 2);
  EXPECT_LT(p.b_of(p.ht.bin(10)), -0.1);
  // Beta held by the guard: no negative beta step either.
  p.ft.reset_to_design();
  p.ht.reset_to_design();
  p.beta_clamped = true;
  EXPECT_GE(p.run(kSecond), 2);
  EXPECT_EQ(p.ht.bin(10).beta, 0);
}

TEST(HlsTuner, ConverterRefusesWhatTheBlockCannotHold) {
  ControllerConfig c = tuner_config();
  EXPECT_NO_THROW(atmd_hls::pack_tuner_config<Fmt>(c));
  c.tuner_max_periods = atmd_hls::kTunerMaxPeriods + 1;
  EXPECT_THROW(atmd_hls::pack_tuner_config<Fmt>(c), InputError);
  c = tuner_config();
  c.window_lo_hz = 10.0;  // 5000-sample periods
  c.f_valid_min_hz = 5.0;
  EXPECT_THROW(atmd_hls::pack_tuner_config<Fmt>(c), InputError);
  // The holdoff in samples is where the float's double test first passes.
  c = tuner_config();
  const atmd_hls::TunerConfig t = atmd_hls::pack_tuner_config<Fmt>(c);
  EXPECT_GE(static_cast<double>(t.holdoff_samples) * c.Ts, c.tuner_reflex_holdoff_s);
  EXPECT_LT(static_cast<double>(t.holdoff_samples - 1) * c.Ts, c.tuner_reflex_holdoff_s);
}

}  // namespace
}  // namespace atmd
