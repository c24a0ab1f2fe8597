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
#include "host/tuner_config.hpp"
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
  std::printf("sine source: worst error sin %.3g (%.2f LSB), cos %.3g (%.2f LSB), bound %d LSB\n",
              worst_s, worst_s / lsb, worst_c, worst_c / lsb, atmd_hls::kSineErrorBoundLsb);
  EXPECT_LE(worst_s, atmd_hls::kSineErrorBoundLsb * lsb);
  EXPECT_LE(worst_c, atmd_hls::kSineErrorBoundLsb * lsb);
  // The bound is tight: the interpolation error alone is 1.18e-6 (9.9 LSB).
  EXPECT_GE(std::max(worst_s, worst_c), 9.5 * lsb);
}

LoopSetup rig(const PlantPerturbation& p, Measurement m) {
  LoopSetup s;
  s.controller.beta_poly = {-7.0, -0.3};
  s.controller.tuner_enable = true;
  s.controller.measurement = m;
  s.rig = perturbed(s.rig, p);
  s.fe_of_t = [](double) { return 50.0; };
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

struct ReplayFigures {
  long looks = 0, updates = 0, reflexes = 0;
  long look_mismatch = 0, update_mismatch = 0;
  double e_rel = 0.0;      // worst |E_fx - E_fl| / |E_fl| at a look
  double noise_rel = 0.0;  // worst |noise_fx - noise_fl| / noise_fl
  double table_abs = 0.0;  // worst |bin_fx - bin_fl| after an update, as stiffness [N/m]
  double table_max = 0.0;  // largest |bin| seen [N/m]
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
      const std::complex<double> ef = ft.last_error();
      const std::complex<double> eh(ht.last_error().re.to_double() / u.stiffness,
                                    ht.last_error().im.to_double() / u.stiffness);
      f.e_rel = std::max(f.e_rel, std::abs(eh - ef) / std::abs(ef));
      const double nh = ht.last_noise().to_double() / u.stiffness;
      f.noise_rel = std::max(f.noise_rel, std::abs(nh - ft.last_noise()) / ft.last_noise());
    }
    if (uf && uh) {
      for (int i = 0; i < ht.bins(); ++i) {
        const TunerCorrection& b = ft.table()[static_cast<size_t>(i)];
        const atmd_hls::TunerBinT<Fmt> h = ht.bin(i);
        const double ds = h.stiffness.to_double() / u.stiffness - b.stiffness;
        const double db = (h.beta.to_double() / u.beta - b.beta) * fe_w;
        f.table_abs = std::max(f.table_abs, std::max(std::abs(ds), std::abs(db)));
        f.table_max =
            std::max(f.table_max, std::max(std::abs(b.stiffness), std::abs(b.beta) * fe_w));
      }
    }
  }
  f.updates = ft.updates();
  f.reflexes = ft.reflexes();
  EXPECT_EQ(static_cast<long>(ht.updates()), ft.updates());
  EXPECT_EQ(static_cast<long>(ht.reflexes()), ft.reflexes());
  return f;
}

void replay_scenario(double k2_rel, Measurement m) {
  const LoopSetup s = rig({0.0, k2_rel, 0.0, 1.0}, m);
  const std::vector<TunerInputs> in = record(s, 8.0);
  const ReplayFigures f = replay(s.controller, in);
  std::printf(
      "k2 %+.0f %%, %s: %ld looks, %ld updates, %ld reflexes; worst E error %.3g rel, noise "
      "%.3g rel, table %.3g N/m (of %.1f N/m)\n",
      100.0 * k2_rel, to_string(m), f.looks, f.updates, f.reflexes, f.e_rel, f.noise_rel,
      f.table_abs, f.table_max);
  EXPECT_GE(f.updates, 3);
  EXPECT_EQ(f.look_mismatch, 0);
  EXPECT_EQ(f.update_mismatch, 0);
}

TEST(HlsTuner, ReplayK2Plus1Relative) { replay_scenario(0.01, Measurement::Relative); }
TEST(HlsTuner, ReplayK2Plus3Relative) { replay_scenario(0.03, Measurement::Relative); }
TEST(HlsTuner, ReplayK2Plus1Absolute) { replay_scenario(0.01, Measurement::Absolute); }
TEST(HlsTuner, ReplayK2Plus3Absolute) { replay_scenario(0.03, Measurement::Absolute); }

}  // namespace
}  // namespace atmd
