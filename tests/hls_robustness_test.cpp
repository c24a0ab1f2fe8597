// SPDX-License-Identifier: Apache-2.0
// The robustness runs (analysis/robustness.hpp) with the HLS core as the
// controller under test, its tuner on, against the float controller on the
// same plants and noise: a reduced grid (the full one is `atmd scenario
// robustness --hls-core`, minutes of both cores).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "analysis/robustness.hpp"
#include "host/hls_controller_port.hpp"

namespace atmd {
namespace {

TEST(HlsRobustness, TheCoreLearnsAsTheFloatControllerOnPerturbedPlants) {
  LoopSetup base;
  // The perfect model on purpose: the plant error is the grid's own.
  base.controller.beta_poly = {-7.0, -0.3};
  const std::vector<PlantPerturbation> plants = {{0.0, 0.03, 0.0, 1.0}, {0.0, -0.1, 0.0, 1.0}};
  const std::vector<double> freqs = {50.0, 52.5};
  RobustnessOptions opt;
  const ControllerFactory hls = [](const ControllerConfig& c) {
    return std::make_unique<atmd_hls::HlsControllerPort>(c);
  };
  const auto h = robustness_runs(base, plants, freqs, {Measurement::Relative}, opt, {}, hls);
  const auto f = robustness_runs(base, plants, freqs, {Measurement::Relative}, opt);
  ASSERT_EQ(h.size(), f.size());
  for (size_t i = 0; i < h.size(); ++i) {
    const std::string what = h[i].plant.label() + " " + std::to_string(h[i].fe_hz);
    std::printf(
        "%-28s %4.1f Hz: HLS off %5.1f on %5.1f dB (%ld updates); float off %5.1f on %5.1f dB "
        "(%ld updates)\n",
        h[i].plant.label().c_str(), h[i].fe_hz, h[i].att_off_db, h[i].att_on_db, h[i].tuner_updates,
        f[i].att_off_db, f[i].att_on_db, f[i].tuner_updates);
    EXPECT_TRUE(h[i].stable) << what;
    EXPECT_GT(h[i].tuner_updates, 0) << what;
    // Tuner off the core is the float controller to its quantization: the
    // same model-limited figure (hls_closed_loop_test: within 1/3 dB).
    EXPECT_NEAR(h[i].att_off_db, f[i].att_off_db, 0.3) << what;
    // Tuner on: the same updates to within one (hls_tuner_core_test); the
    // tuned state is noise-limited (70-80 dB), where the core's rounding
    // moves the last step a little (measured: 3 points equal to 0.1 dB, one
    // 2.3 dB apart at 81-84 dB).
    EXPECT_NEAR(static_cast<double>(h[i].tuner_updates), static_cast<double>(f[i].tuner_updates),
                1.0)
        << what;
    EXPECT_GE(h[i].att_on_db, h[i].att_off_db + 10.0) << what;
    EXPECT_NEAR(h[i].att_on_db, f[i].att_on_db, 3.0) << what;
  }
}

}  // namespace
}  // namespace atmd
