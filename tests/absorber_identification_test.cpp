// SPDX-License-Identifier: Apache-2.0
// The absorber as the controller learns it (identification/
// absorber_identification.hpp): eq. 8 on the quadrature frequencies of noisy
// bench sweeps and the damping fit of each, against the true rig.
#include "identification/absorber_identification.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "io/errors.hpp"
#include "scenarios/beta_source.hpp"
#include "scenarios/scenario.hpp"

namespace atmd {
namespace {

double true_fa_hz(const RigParams& r) { return std::sqrt(r.k2 / r.m2) / (2.0 * std::numbers::pi); }

TEST(AbsorberIdentification, NoiseFreeSweepsGiveTheTruth) {
  // Quadrature is the undamped resonance whatever the damping: without
  // noise only the sweep's 0.1 Hz steps (a 4-point line through an arctan,
  // odd about the resonance to first order only) separate the result from
  // the truth, by ~1e-4.
  const RigParams truth;
  AddedMassExperiment e;
  e.magnitude_noise_rel = 0.0;
  e.phase_noise_rad = 0.0;
  const AbsorberIdentification id = identify_absorber(truth, e);
  EXPECT_TRUE(id.spring.converged);
  EXPECT_NEAR(id.k2 / truth.k2, 1.0, 3e-4);
  EXPECT_NEAR(id.m2 / truth.m2, 1.0, 3e-4);
  EXPECT_NEAR(id.fa_hz, true_fa_hz(truth), 1e-3);
  std::printf("[ measured ] noise-free: k2 %+.2e, m2 %+.2e, fa %+.3f mHz, c2 %.4f, slope %.4f\n",
              id.k2 / truth.k2 - 1, id.m2 / truth.m2 - 1, 1e3 * (id.fa_hz - true_fa_hz(truth)),
              id.c2_ref, id.c2_slope);
  // The damping fit with constant c on a sweep whose c2 varies 0.3 Ns/m/Hz:
  // the local value to a few per cent, the slope to ~10 %.
  EXPECT_NEAR(id.c2_ref, truth.c2, 0.05 * truth.c2);
  EXPECT_NEAR(id.c2_slope, truth.c2_slope, 0.1 * truth.c2_slope);
}

TEST(AbsorberIdentification, NoisySweepsOverSeeds) {
  // 2 % / 0.02 rad per step: eq. 8 gives k2 and m2 each to ~0.2 % and fa to
  // ~20 mHz (measured: 0.12 %, 0.21 %, 22 mHz worst of 20), never the truth
  // exactly. Bounds about twice the worst seen.
  const RigParams truth;
  double worst_k = 0, worst_m = 0, worst_fa = 0, worst_c = 0, worst_s = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    AddedMassExperiment e;
    e.seed = seed;
    const AbsorberIdentification id = identify_absorber(truth, e);
    EXPECT_TRUE(id.spring.converged) << seed;
    const double ek = id.k2 / truth.k2 - 1, em = id.m2 / truth.m2 - 1;
    const double efa = id.fa_hz - true_fa_hz(truth);
    EXPECT_LT(std::abs(ek), 0.005) << seed;
    EXPECT_LT(std::abs(em), 0.005) << seed;
    EXPECT_LT(std::abs(efa), 0.04) << seed;
    EXPECT_NE(id.k2, truth.k2) << seed;
    EXPECT_NE(id.fa_hz, true_fa_hz(truth)) << seed;
    EXPECT_NEAR(id.c2_ref, truth.c2, 0.2) << seed;
    EXPECT_NEAR(id.c2_slope, truth.c2_slope, 0.03) << seed;
    worst_k = std::max(worst_k, std::abs(ek));
    worst_m = std::max(worst_m, std::abs(em));
    worst_fa = std::max(worst_fa, std::abs(efa));
    worst_c = std::max(worst_c, std::abs(id.c2_ref - truth.c2));
    worst_s = std::max(worst_s, std::abs(id.c2_slope - truth.c2_slope));
  }
  std::printf(
      "[ measured ] absorber identification, 20 seeds, worst error: k2 %.3f %%, m2 %.3f %%, "
      "fa %.1f mHz, c2(50 Hz) %.3f Ns/m, dc2/df %.3f Ns/m/Hz\n",
      100 * worst_k, 100 * worst_m, 1e3 * worst_fa, worst_c, worst_s);
}

TEST(AbsorberIdentification, TheControllerGetsTheIdentifiedValuesOnly) {
  const RigParams truth;
  const AbsorberIdentification id = identify_absorber(truth);
  const ControllerConfig c = identified_controller(rig_controller_defaults(), truth);
  EXPECT_EQ(c.k2, id.k2);
  EXPECT_EQ(c.fa_hz, id.fa_hz);
  ASSERT_EQ(c.beta_poly.size(), 2u);
  EXPECT_EQ(c.beta_poly[0], -id.c2_ref);
  EXPECT_EQ(c.beta_poly[1], -id.c2_slope);
  EXPECT_EQ(c.guard_c2, id.c2_ref);
  EXPECT_NE(c.k2, truth.k2);
  EXPECT_NE(c.m2(), truth.m2);
  EXPECT_NE(c.guard_c2, truth.c2);
  EXPECT_NO_THROW(c.validate());
  std::printf(
      "[ measured ] default experiment (seed %llu): k2 %.2f N/m (%+.3f %%), m2 %.5f kg "
      "(%+.3f %%), fa %.5f Hz (%+.2f mHz), c2 %.4f Ns/m, dc2/df %.4f Ns/m/Hz\n",
      static_cast<unsigned long long>(AddedMassExperiment{}.seed), id.k2,
      100 * (id.k2 / truth.k2 - 1), id.m2, 100 * (id.m2 / truth.m2 - 1), id.fa_hz,
      1e3 * (id.fa_hz - true_fa_hz(truth)), id.c2_ref, id.c2_slope);
}

TEST(AbsorberIdentification, ScenariosDefaultToTheIdentifiedAbsorber) {
  // The rig scenarios' controller: the identification's k2 and fa unless a
  // run asks for the configuration's (`--configured-absorber`).
  ScenarioContext ctx;
  EXPECT_FALSE(ctx.configured_absorber);
  const AbsorberIdentification id = identify_absorber(ctx.cfg.rig);
  const ControllerConfig c = rig_identified_controller(ctx);
  EXPECT_EQ(c.k2, id.k2);
  EXPECT_EQ(c.fa_hz, id.fa_hz);
  EXPECT_NE(c.k2, ctx.cfg.rig.k2);
  EXPECT_NE(c.fa_hz, true_fa_hz(ctx.cfg.rig));
  EXPECT_TRUE(c.tuner_enable);  // it learns what the identification misses
  ctx.configured_absorber = true;
  EXPECT_EQ(rig_identified_controller(ctx).k2, ctx.cfg.rig_controller.k2);
  EXPECT_EQ(rig_identified_controller(ctx).fa_hz, ctx.cfg.rig_controller.fa_hz);
}

TEST(AbsorberIdentification, Deterministic) {
  const RigParams truth;
  EXPECT_EQ(identify_absorber(truth).k2, identify_absorber(truth).k2);
}

TEST(AbsorberIdentification, RejectsBadExperiments) {
  const RigParams truth;
  AddedMassExperiment e;
  e.sweep_lo_hz = 52.0;  // the bare absorber's 50 Hz lies below the sweep
  EXPECT_THROW(identify_absorber(truth, e), InputError);
  e = {};
  e.added_mass_kg = {0.1};  // one mass cannot separate k from m
  EXPECT_THROW(identify_absorber(truth, e), InputError);
  e = {};
  e.phase_noise_rad = -1.0;
  EXPECT_THROW(identify_absorber(truth, e), InputError);
}

}  // namespace
}  // namespace atmd
