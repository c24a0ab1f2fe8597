// SPDX-License-Identifier: Apache-2.0
// The fixed-point core in the closed loop, through the exact DAC/ADC boundary
// (issue: HLS core): >= 60 dB at fe at every 0.5 Hz from 45 to 55 Hz for
// relative and absolute measurement, and within 0.3 dB of the float
// controller (measured: 0.25 dB relative, 0.08 dB absolute, at worst).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/steady_state.hpp"
#include "host/hls_controller_port.hpp"
#include "identification/beta_characterization.hpp"

namespace atmd {
namespace {

// The perfect model on purpose: HLS vs float within 1/3 dB needs the 60-100
// dB a right model reaches, where the formats' effect shows.
const std::vector<double>& characterized_beta() {
  static const std::vector<double> b = [] {
    const BetaCharacterization bc = characterize_beta(LoopSetup{}, {});
    return std::vector<double>(bc.fit.coefficients.data(),
                               bc.fit.coefficients.data() + bc.fit.coefficients.size());
  }();
  return b;
}

class HlsAttenuation : public ::testing::TestWithParam<Measurement> {};

TEST_P(HlsAttenuation, AtLeast60dBAndWithinAThirdOfADecibelOfTheFloatController) {
  LoopSetup s;
  s.controller.measurement = GetParam();
  s.controller.beta_poly = characterized_beta();
  const std::vector<double> freqs = frequency_grid(45.0, 55.0, 0.5);
  const auto hls = attenuation_table(s, freqs, {}, {}, [](const ControllerConfig& c) {
    return std::make_unique<atmd_hls::HlsControllerPort>(c);
  });
  const auto flt = attenuation_table(s, freqs, {});
  double worst = 0;
  for (size_t i = 0; i < freqs.size(); ++i) {
    worst = std::max(worst, std::abs(hls[i].att_db - flt[i].att_db));
    std::printf("%5.1f Hz: HLS %6.1f dB, float %6.1f dB\n", freqs[i], hls[i].att_db, flt[i].att_db);
    EXPECT_GE(hls[i].att_db, 60.0) << freqs[i];
    EXPECT_NEAR(hls[i].att_db, flt[i].att_db, 0.3) << freqs[i];
    EXPECT_LE(hls[i].active.i_peak, 1.0) << freqs[i];
    EXPECT_EQ(hls[i].active.limited_periods, 0) << freqs[i];
  }
  std::printf("largest HLS-float difference %.2f dB\n", worst);
}

INSTANTIATE_TEST_SUITE_P(Measurements, HlsAttenuation,
                         ::testing::Values(Measurement::Relative, Measurement::Absolute));

}  // namespace
}  // namespace atmd
