// SPDX-License-Identifier: Apache-2.0
// Robustness to plant error: the controller keeps its nominal configuration
// (m2, k2, c2 of the design) while the rig's absorber has m2, k2 and c2 each
// off by -10, 0 or +10 % (27 plants). At every fe of 45-55 Hz (1 Hz steps)
// the exact sampled-data closed loop must be stable (spectral radius < 1:
// every eigenvalue inside the unit circle); the attenuation at fe against
// the same plant's passive TMD (coil open) is printed, worst case per plant.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/frf.hpp"
#include "sim/loop_setup.hpp"

namespace atmd {
namespace {

TEST(PlantError, StableOverTenPercentInM2K2C2AndAttenuationPrinted) {
  double worst_radius = 0, worst_att = 1e9;
  std::printf("  m2     k2     c2    worst |z|   attenuation at fe [dB], min over 45-55 Hz\n");
  for (double dm : {0.9, 1.0, 1.1})
    for (double dk : {0.9, 1.0, 1.1})
      for (double dc : {0.9, 1.0, 1.1}) {
        LoopSetup s;
        // The perfect model on purpose: the plant error is the grid's own.
        s.controller.beta_poly = {-7.0, -0.3};
        s.rig.m2 *= dm;
        s.rig.k2 *= dk;
        s.rig.c2 *= dc;
        s.rig.c2_slope *= dc;
        LoopSetup passive = s;
        passive.control = false;
        passive.rig.coil_open = true;
        double radius = 0, att = 1e9;
        for (double fe = 45.0; fe <= 55.0; fe += 1.0) {
          const SampledLoopModel loop(s, fe);
          radius = std::max(radius, loop.spectral_radius(fe));
          const LinearPlant p = loop_plant(passive, fe);
          const double a_passive = std::abs(frequency_response(p, 0, p.output_index("a1"), fe));
          const double a_active = std::abs(loop.response("a1", fe));
          att = std::min(att, 20.0 * std::log10(a_passive / a_active));
        }
        EXPECT_LT(radius, 1.0) << "m2 x" << dm << " k2 x" << dk << " c2 x" << dc;
        worst_radius = std::max(worst_radius, radius);
        worst_att = std::min(worst_att, att);
        std::printf("  %.1f    %.1f    %.1f    %.6f    %6.1f\n", dm, dk, dc, radius, att);
      }
  std::printf(
      "plant error +-10 %%: worst spectral radius %.6f (stable), worst attenuation %.1f dB\n",
      worst_radius, worst_att);
}

}  // namespace
}  // namespace atmd
