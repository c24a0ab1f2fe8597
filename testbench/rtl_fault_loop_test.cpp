// SPDX-License-Identifier: Apache-2.0
// The RTL core driving the rig through the fault scenarios, beside the HLS
// core in its own loop: the same DAC code and flags every period, so the
// behaviour tests/fault_behaviour_test.cpp asserts of the HLS core holds for
// the RTL in closed loop too (not only on replayed vectors).
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>

#include "host/hls_controller_port.hpp"
#include "host/vector_scenarios.hpp"
#include "rtl_controller_port.hpp"

namespace {

class RtlFaultLoop : public ::testing::TestWithParam<const char*> {};

TEST_P(RtlFaultLoop, SameCodeAndFlagsAsTheHlsCoreEveryPeriod) {
  const atmd_hls::ScenarioLoop sc = atmd_hls::scenario_loop(GetParam());
  atmd::ClosedLoop hls(sc.setup,
                       std::make_unique<atmd_hls::HlsControllerPort>(sc.setup.controller));
  atmd::ClosedLoop rtl(sc.setup, std::make_unique<atmd_tb::RtlControllerPort>(sc.setup.controller));
  const long n = std::lround(sc.seconds / sc.setup.controller.Ts);
  long mismatch = -1, faulty = 0, lost = 0;
  for (long k = 0; k < n && mismatch < 0; ++k) {
    const atmd::LoopSample& h = hls.step();
    const atmd::LoopSample& r = rtl.step();
    const auto &ht = h.out.trace, &rt = r.out.trace;
    if (h.out.dac_code != r.out.dac_code || ht.sensor.fault != rt.sensor.fault ||
        ht.sensor.stuck != rt.sensor.stuck || ht.ref_lost != rt.ref_lost ||
        ht.fe_valid != rt.fe_valid || ht.sensor.clip != rt.sensor.clip)
      mismatch = k;
    faulty += ht.sensor.fault;
    lost += ht.ref_lost;
  }
  std::printf("%s: %ld periods in closed loop, %ld with a sensor fault, %ld reference lost\n",
              GetParam(), n, faulty, lost);
  EXPECT_EQ(mismatch, -1) << "first differing period";
  EXPECT_GT(faulty + lost, 0);  // the fault was exercised
}

INSTANTIATE_TEST_SUITE_P(Faults, RtlFaultLoop,
                         ::testing::Values("reference-loss", "stuck-sensor", "adc-clipping"),
                         [](const auto& info) {
                           std::string s = info.param;
                           for (char& c : s)
                             if (c == '-') c = '_';
                           return s;
                         });

}  // namespace
