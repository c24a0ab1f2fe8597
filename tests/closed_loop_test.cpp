// SPDX-License-Identifier: Apache-2.0
// Closed-loop acceptance figures of the golden model (issue: golden model).
// These run real simulations (about a minute in all on two cores).
#include "sim/closed_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "analysis/frf.hpp"
#include "analysis/steady_state.hpp"
#include "identification/beta_characterization.hpp"
#include "scenarios/scenario.hpp"

namespace atmd {
namespace {

std::filesystem::path temp_out(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("atmd_test_" + name);
  std::filesystem::create_directories(d);
  return d;
}

// One characterization shared by the tests below (3 s of simulation). The
// perfect model on purpose (LoopSetup{}: the design k2, fa): these tests check
// what the law and the chain compensation reach when the model is right; the
// identified model's figures are the scenarios' (`atmd scenario attenuation`).
const BetaCharacterization& characterization() {
  static const BetaCharacterization bc = characterize_beta(LoopSetup{}, {});
  return bc;
}

std::vector<double> fitted_beta() {
  const auto& c = characterization().fit.coefficients;
  return {c.data(), c.data() + c.size()};
}

TEST(ClosedLoopBeta, CharacterizationFindsThePlantDamping) {
  // The controller never sees c2(f); the procedure must find beta = -c2(f)
  // (the realized force is exact, so no residual damping is left).
  const RigParams rig;
  for (const BetaPoint& p : characterization().points) {
    EXPECT_NEAR(p.beta, -rig.c2_at(p.fe_hz), 5e-3) << p.fe_hz;
    EXPECT_FALSE(p.at_guard) << p.fe_hz;
  }
  EXPECT_LT(characterization().fit.residual_rms, 2e-3);
}

class AttenuationTable : public ::testing::TestWithParam<Measurement> {};

TEST_P(AttenuationTable, AtLeast60dBAtEveryHalfHertzWithin45To55) {
  LoopSetup s;
  s.controller.measurement = GetParam();
  s.controller.beta_poly = fitted_beta();
  ASSERT_EQ(s.boundary.accel.noise_ug_per_rthz, 100.0);
  ASSERT_EQ(s.boundary.accel_adc.bits, 24);
  const auto tab = attenuation_table(s, frequency_grid(45.0, 55.0, 0.5), {});
  ASSERT_EQ(tab.size(), 21u);
  for (const auto& p : tab) {
    EXPECT_GE(p.att_db, 60.0) << p.fe_hz;
    EXPECT_GE(p.att_rms_db, 45.0) << p.fe_hz;
    EXPECT_LE(p.active.i_peak, 1.0) << p.fe_hz;
    EXPECT_EQ(p.active.limited_periods, 0) << p.fe_hz;
    EXPECT_TRUE(p.active.window_on) << p.fe_hz;
    EXPECT_NEAR(p.active.fe_measured, p.fe_hz, 1e-3) << p.fe_hz;
  }
}

INSTANTIATE_TEST_SUITE_P(Measurements, AttenuationTable,
                         ::testing::Values(Measurement::Relative, Measurement::Absolute));

TEST(ClosedLoopChain, LiteralLawLosesMostOfTheAttenuation) {
  // i_ref = Fa / Kf without the chain correction: the zero lands off fe.
  LoopSetup s;
  s.controller.beta_poly = fitted_beta();
  s.controller.chain_compensation = false;
  s.controller.tuner_enable = false;  // the fixed schedule: the tuner would learn the chain's error
  const auto tab = attenuation_table(s, {45.0, 55.0}, {});
  for (const auto& p : tab) EXPECT_LT(p.att_db, 40.0) << p.fe_hz;
}

TEST(ClosedLoopFrf, ExactLoopModelPredictsTheSimulation) {
  // The literal law leaves a response large enough to compare precisely.
  LoopSetup s;
  s.controller.chain_compensation = false;
  s.controller.tuner_enable = false;  // the model's fixed gains
  s.boundary.accel.noise_ug_per_rthz = 0.0;
  for (double fe : {46.0, 53.0}) {
    const SteadyStateMetrics m = measure_steady_state(s, fe, {});
    const double model =
        s.rig.shaker_amplitude * std::abs(SampledLoopModel(s, fe).response("a1", fe));
    EXPECT_NEAR(m.a1_amp / model, 1.0, 2e-3) << fe;
  }
}

TEST(ClosedLoopStability, AllPolesInsideTheUnitCircleAcrossTheWindow) {
  for (Feedback fb : {Feedback::Position, Feedback::Acceleration}) {
    for (Measurement ms : {Measurement::Relative, Measurement::Absolute}) {
      LoopSetup s;
      s.controller.feedback = fb;
      s.controller.measurement = ms;
      s.controller.beta_poly = fitted_beta();
      for (double fe = 45.0; fe <= 55.0 + 1e-9; fe += 1.0)
        EXPECT_LT(SampledLoopModel(s, fe).spectral_radius(fe), 1.0)
            << to_string(fb) << " " << to_string(ms) << " " << fe;
    }
  }
}

TEST(ClosedLoopScenarios, Fig14ReachesFortyDecibelsWithinOneSecondOfEachStep) {
  ScenarioContext ctx;
  // The perfect model on purpose, as above: this is the schedule's own step
  // response. With the identified absorber (the scenario's default) the
  // tuner takes the 50 Hz step to 59.9 dB, 40 dB after 0.98 s (doc/results.md).
  ctx.configured_absorber = true;
  ctx.out_dir = temp_out("fig14");
  const ScenarioResult r = find_scenario("fig14")->run(ctx);
  ASSERT_TRUE(r.summary.contains("steps"));
  for (size_t i = 1; i < r.summary["steps"].size(); ++i) {
    const auto& st = r.summary["steps"][i];
    const double t = st["time_to_40db_s"].get<double>();
    EXPECT_GE(t, 0.0) << st["fe_hz"];
    EXPECT_LE(t, 1.0) << st["fe_hz"];
    EXPECT_GE(st["attenuation_db"].get<double>(), 60.0) << st["fe_hz"];
  }
  EXPECT_TRUE(r.passed);
}

TEST(ClosedLoopScenarios, EngineStaysBelowOneMicrometreOver47To53Hz) {
  ScenarioContext ctx;
  ctx.out_dir = temp_out("engine");
  const ScenarioResult r = find_scenario("engine")->run(ctx);
  for (const auto& p : r.summary["points"]) {
    EXPECT_LT(p["x1_active_um"].get<double>(), 1.0) << p["fe_hz"];
    EXPECT_GT(p["x1_passive_um"].get<double>(), 0.8) << p["fe_hz"];  // the passive notch is 0.87 um
  }
  for (const auto& p : r.summary["time_domain"]) EXPECT_LT(p["x1_active_um"].get<double>(), 1.0);
  EXPECT_TRUE(r.passed);
}

}  // namespace
}  // namespace atmd
