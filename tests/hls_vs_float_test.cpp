// SPDX-License-Identifier: Apache-2.0
// The fixed-point core against the float reference, same ADC inputs every
// period (issue: HLS core): frequency within 0.1 mHz in steady state, DAC
// code error RMS <= 0.5 LSB and peak <= 2 LSB while control is active, no
// overflow or math flag with in-range inputs.
#include <gtest/gtest.h>

#include <cmath>

#include "host/float_compare.hpp"
#include "identification/absorber_identification.hpp"
#include "sim/loop_setup.hpp"

namespace atmd {
namespace {

LoopSetup rig() {
  LoopSetup s;
  // The identified absorber (eq. 8 on noisy bench sweeps), not the plant's:
  // the budget holds for the model a real controller starts from.
  s.controller = identified_controller(s.controller, s.rig);
  // The fixed schedule: this is the fast path's and the engine's fixed-point
  // budget. The tuner's float-vs-HLS agreement has its own tests
  // (hls_tuner_core_test.cpp: a look near the noise gate may pass in one
  // model and not the other, which no per-period DAC budget can absorb).
  s.controller.tuner_enable = false;
  return s;
}

void expect_within_budget(const atmd_hls::CompareStats& st, const char* what) {
  EXPECT_GT(st.active_periods, st.periods / 10) << what;
  EXPECT_LE(st.dac_err_rms, 0.5) << what;
  EXPECT_LE(st.dac_err_peak, 2) << what;
  EXPECT_LE(st.fe_err_peak, 1e-4) << what;
  EXPECT_EQ(st.math_errors, 0) << what;
  EXPECT_EQ(st.saturations, 0) << what;
  EXPECT_EQ(st.window_mismatch, 0) << what;
  std::printf(
      "%s: %ld periods, %ld active, DAC error RMS %.4f LSB, peak %d LSB, fe error %.2e Hz\n", what,
      st.periods, st.active_periods, st.dac_err_rms, st.dac_err_peak, st.fe_err_peak);
}

TEST(HlsVsFloat, Fig20SweepRelative) {
  LoopSetup s = rig();
  s.fe_of_t = [](double t) { return 40.0 + 20.0 * std::min(t, 60.0) / 60.0; };
  expect_within_budget(atmd_hls::compare_with_float(s, 60.0), "fig20 relative");
}

TEST(HlsVsFloat, Fig20SweepAbsolute) {
  LoopSetup s = rig();
  s.controller.measurement = Measurement::Absolute;
  s.fe_of_t = [](double t) { return 40.0 + 20.0 * std::min(t, 60.0) / 60.0; };
  expect_within_budget(atmd_hls::compare_with_float(s, 60.0), "fig20 absolute");
}

TEST(HlsVsFloat, Fig14StepsPositionAndFig15Acceleration) {
  for (Feedback fb : {Feedback::Position, Feedback::Acceleration}) {
    LoopSetup s = rig();
    s.controller.feedback = fb;
    s.fe_of_t = [](double t) { return 45.0 + std::min(std::floor(t / 5.0), 10.0); };
    expect_within_budget(atmd_hls::compare_with_float(s, 60.0),
                         fb == Feedback::Position ? "fig14 steps" : "fig15 steps");
  }
}

TEST(HlsVsFloat, EngineGridCodeRamp) {
  LoopSetup s;
  s.kind = PlantKind::Engine;
  s.controller = engine_controller_defaults();
  s.fe_of_t = [](double t) { return 47.0 + 6.0 * std::min(t, 20.0) / 20.0; };
  expect_within_budget(atmd_hls::compare_with_float(s, 20.0), "engine 47->53 Hz");
}

}  // namespace
}  // namespace atmd
