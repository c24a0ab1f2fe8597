// SPDX-License-Identifier: Apache-2.0
// The RTL fast path (atmd_fast_path.sv, the time-multiplexed datapath)
// against the HLS core, bit for bit, every period of closed-loop runs: the
// HLS core drives the plant, the RTL gets the same ADC codes and the
// coefficient set the core used that period (start_i, then the window
// decision go_i some clocks later), and every output and trace signal is
// compared at done_o, which must come SampleLength + 2 clocks after start_i.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <random>

#include "Vatmd_fast_path.h"
#include "host/fast_path_machine.hpp"
#include "host/fast_path_program.hpp"
#include "host/hls_controller_port.hpp"
#include "sim/closed_loop.hpp"
#include "verilated.h"
#include "verilator_harness.hpp"

namespace {

using atmd_tb::bits;
using atmd_tb::clock;
using atmd_tb::sext;
using F = atmd_hls::DefaultFormats;

struct Mismatch {
  long period = -1;
  std::string signal;
  std::int64_t expected = 0, actual = 0;
};

Mismatch run(const atmd::LoopSetup& setup, double seconds) {
  atmd::ClosedLoop loop(setup, std::make_unique<atmd_hls::HlsControllerPort>(setup.controller));
  auto& hls = static_cast<atmd_hls::HlsControllerPort&>(loop.controller());
  auto ctx = std::make_unique<VerilatedContext>();
  Vatmd_fast_path rtl(ctx.get());
  rtl.start_i = 0;
  rtl.go_i = 0;
  rtl.clear_i = 0;
  rtl.clk_i = 0;
  rtl.rst_ni = 1;
  rtl.eval();
  rtl.rst_ni = 0;  // a real falling edge
  rtl.eval();
  rtl.rst_ni = 1;
  rtl.eval();
  rtl.clear_i = 1;
  clock(rtl);
  rtl.clear_i = 0;
  while (rtl.busy_o) clock(rtl);
  const int expect_clocks = atmd_hls::fastpath::program().sample_length + 2;
  const long n = std::lround(seconds / setup.controller.Ts);
  for (long k = 0; k < n; ++k) {
    const atmd::LoopSample& x = loop.step();
    const auto& st = hls.state();
    const auto& c = st.active;
    const auto& cfg = st.cfg;
    const auto& tr = hls.trace();
    const auto& out = hls.outputs();
    rtl.a1_i = static_cast<std::uint32_t>(x.in.accel_table) & 0xFFFFFF;
    rtl.a2_i = static_cast<std::uint32_t>(x.in.accel_absorber) & 0xFFFFFF;
    rtl.b0_i = bits(c.lpf.b0);
    rtl.a1c_i = bits(c.lpf.a1);
    rtl.a2c_i = bits(c.lpf.a2);
    rtl.pole_i = bits(c.pole);
    rtl.gain_i = bits(c.gain);
    rtl.gp_i = bits(c.gains.g_p);
    rtl.gv_i = bits(c.gains.g_v);
    rtl.fe_meas_i = bits(tr.fe);
    rtl.admit_fe_i = bits(st.pending.fe);  // whatever set waits: the comparison is the test
    rtl.feasible_i = c.gains.feasible && cfg.enable && !hls.status().sensor_fault;
    rtl.fe_valid_i = tr.fe_valid;
    rtl.relative_i = cfg.relative;
    rtl.position_i = cfg.position_feedback;
    rtl.window_lo_i = bits(cfg.window_lo);
    rtl.window_hi_i = bits(cfg.window_hi);
    rtl.window_edge_tol_i = bits(cfg.window_edge_tol);
    rtl.window_hysteresis_i = bits(cfg.window_hysteresis);
    rtl.limit_i = bits(cfg.limit);
    rtl.ramp_step_i = static_cast<std::uint32_t>(bits(cfg.ramp_step));
    rtl.start_i = 1;
    clock(rtl);
    rtl.start_i = 0;
    int clocks = 1;
    for (; !rtl.done_o; ++clocks) {
      rtl.go_i = clocks == 1 + static_cast<int>(k % 120);  // the meter's update, anywhere
      clock(rtl);
      if (clocks > 400) return Mismatch{k, "no done_o", 0, 0};
    }
    rtl.go_i = 0;
    if (clocks != expect_clocks) return Mismatch{k, "clocks to done_o", expect_clocks, clocks};
    const struct {
      const char* name;
      std::int64_t expected, actual;
    } cmp[] = {
        {"a1", atmd_raw(tr.table.a), sext(rtl.a_tab_o, 48)},
        {"v1", atmd_raw(tr.table.v), sext(rtl.v_tab_o, 56)},
        {"x1", atmd_raw(tr.table.x), sext(rtl.x_tab_o, 56)},
        {"a2", atmd_raw(tr.absorber.a), sext(rtl.a_abs_o, 48)},
        {"v2", atmd_raw(tr.absorber.v), sext(rtl.v_abs_o, 56)},
        {"x2", atmd_raw(tr.absorber.x), sext(rtl.x_abs_o, 56)},
        {"force", atmd_raw(tr.force_cmd), sext(rtl.force_o, 48)},
        {"command", atmd_raw(tr.command), sext(rtl.command_o, 48)},
        {"ramp", static_cast<std::int64_t>(atmd_raw(tr.ramp)),
         static_cast<std::int64_t>(rtl.ramp_o)},
        {"window_on", tr.window_on, rtl.window_on_o},
        {"admit", atmd_hls::window_admits<atmd_hls::DefaultFormats>(st.pending.fe, cfg),
         rtl.admit_o},
        {"dac", out.dac, sext(static_cast<std::uint16_t>(rtl.dac_o), 16)},
        {"limited", hls.status().limited, rtl.limited_o},
        {"dac_saturated", hls.status().dac_saturated, rtl.dac_saturated_o},
    };
    for (const auto& m : cmp)
      if (m.expected != m.actual) return Mismatch{k, m.name, m.expected, m.actual};
  }
  return Mismatch{};
}

void expect_clean(const atmd::LoopSetup& s, double seconds, const char* what) {
  const Mismatch m = run(s, seconds);
  EXPECT_EQ(m.period, -1) << what << ": period " << m.period << ", signal " << m.signal
                          << ": expected " << m.expected << ", got " << m.actual;
}

// ATMD_LONG_RTL=1 runs the scenarios' full 60 s.
double length(double short_s, double full_s) {
  return std::getenv("ATMD_LONG_RTL") ? full_s : short_s;
}

TEST(RtlFastPath, Fig20SweepRelativeAndAbsolute) {
  for (auto m : {atmd::Measurement::Relative, atmd::Measurement::Absolute}) {
    atmd::LoopSetup s;
    s.controller.beta_poly = {-7.0, -0.3};
    s.controller.measurement = m;
    const double T = length(15.0, 60.0);
    // The window's lower edge and its middle inside the short run.
    s.fe_of_t = [T](double t) { return 44.0 + (T > 20 ? 16.0 / 60.0 : 8.0 / 15.0) * t; };
    expect_clean(s, T, atmd::to_string(m));
  }
}

TEST(RtlFastPath, StepsWithAccelerationFeedbackAndTheEngine) {
  atmd::LoopSetup s;
  s.controller.beta_poly = {-7.0, -0.3};
  s.controller.feedback = atmd::Feedback::Acceleration;
  s.fe_of_t = [](double t) { return 45.0 + std::min(std::floor(t / 2.0), 10.0); };
  expect_clean(s, length(8.0, 22.0), "acceleration steps");
  atmd::LoopSetup e;
  e.kind = atmd::PlantKind::Engine;
  e.controller = atmd::engine_controller_defaults();
  e.fe_of_t = [](double t) { return 47.0 + 0.5 * t; };
  expect_clean(e, length(4.0, 12.0), "engine");
}

}  // namespace

namespace {

// Random raw coefficients, limits and codes (every saturation: low-pass
// output, integrators, differences, feedback sum, command, the current limit,
// the DAC beyond full scale), restarts, the window decision anywhere: the
// RTL against the cycle-accurate model (host/fast_path_machine.cpp),
// which tests/fast_path_program_test.cpp holds to the structured HLS fast
// path on the same kind of stimulus. Every output at every done_o, and
// done_o in the same clock.
std::int64_t rand_raw(std::mt19937_64& g, int w) {
  const std::int64_t r = static_cast<std::int64_t>(g());
  return (r << (64 - w)) >> (64 - w);
}

TEST(RtlFastPath, RandomRawValuesMatchTheMachineModel) {
  namespace fp = atmd_hls::fastpath;
  std::mt19937_64 g(11);
  auto ctx = std::make_unique<VerilatedContext>();
  Vatmd_fast_path rtl(ctx.get());
  rtl.start_i = rtl.go_i = rtl.clear_i = 0;
  rtl.clk_i = 0;
  rtl.rst_ni = 1;
  rtl.eval();
  rtl.rst_ni = 0;
  rtl.eval();
  rtl.rst_ni = 1;
  rtl.eval();
  fp::Machine m;
  fp::MachineInputs in;
  long clocks = 0;
  auto both = [&]() {
    rtl.start_i = in.start;
    rtl.clear_i = in.clear;
    rtl.go_i = in.go;
    rtl.a1_i = static_cast<std::uint32_t>(in.a1) & 0xFFFFFF;
    rtl.a2_i = static_cast<std::uint32_t>(in.a2) & 0xFFFFFF;
    rtl.b0_i = static_cast<std::uint64_t>(in.b0);
    rtl.a1c_i = static_cast<std::uint64_t>(in.a1c);
    rtl.a2c_i = static_cast<std::uint64_t>(in.a2c);
    rtl.pole_i = static_cast<std::uint64_t>(in.pole);
    rtl.gain_i = static_cast<std::uint64_t>(in.gain);
    rtl.gp_i = static_cast<std::uint64_t>(in.gp);
    rtl.gv_i = static_cast<std::uint64_t>(in.gv);
    rtl.feasible_i = in.feasible;
    rtl.fe_meas_i = static_cast<std::uint64_t>(in.fe_meas);
    rtl.fe_valid_i = in.fe_valid;
    rtl.relative_i = in.relative;
    rtl.position_i = in.position;
    rtl.window_lo_i = static_cast<std::uint64_t>(in.window_lo);
    rtl.window_hi_i = static_cast<std::uint64_t>(in.window_hi);
    rtl.window_edge_tol_i = static_cast<std::uint64_t>(in.window_edge_tol);
    rtl.window_hysteresis_i = static_cast<std::uint64_t>(in.window_hysteresis);
    rtl.limit_i = static_cast<std::uint64_t>(in.limit);
    rtl.ramp_step_i = in.ramp_step;
    rtl.admit_fe_i = static_cast<std::uint64_t>(in.admit_fe);
    rtl.eval();
    // The window's bounds are registered a clock after its inputs (held
    // throughout here): admit_o from the second clock on.
    if (clocks++ > 0) ASSERT_EQ(rtl.admit_o, m.admit(in));
    clock(rtl);
    m.clock(in);
  };
  auto mask = [](std::int64_t v, int w) { return v & ((std::int64_t(1) << w) - 1); };
  long periods = 0, limited = 0, sat = 0;
  for (int seg = 0; seg < 300; ++seg) {
    const int narrow = static_cast<int>(g() % 16);
    in = fp::MachineInputs{};
    in.b0 = mask(rand_raw(g, 40 - narrow), 40);
    in.a1c = mask(rand_raw(g, 40 - narrow), 40);
    in.a2c = mask(rand_raw(g, 40 - narrow), 40);
    in.pole = mask(rand_raw(g, 48 - narrow), 48);
    in.gain = mask(rand_raw(g, 48 - narrow), 48);
    if (seg % 3 == 1) in.pole = mask((std::int64_t(1) << 47) - 1 - (g() % 64), 48);
    in.gp = mask(rand_raw(g, 48 - narrow), 48);
    in.gv = mask(rand_raw(g, 48 - narrow), 48);
    in.limit = std::llabs(rand_raw(g, 47 - static_cast<int>(g() % 12))) + 1;
    in.ramp_step = static_cast<std::uint32_t>(g() % (1u << 30)) + 1;
    in.relative = g() & 1;
    in.position = g() & 1;
    in.window_lo = atmd_raw(F::freq_t(45.0));
    in.window_hi = atmd_raw(F::freq_t(55.0));
    in.window_edge_tol = atmd_raw(F::freq_t(0.05));
    in.window_hysteresis = atmd_raw(F::freq_t(1.0));
    in.feasible = g() % 4 != 0;
    in.fe_valid = g() % 8 != 0;
    if (seg % 5 == 0) {
      in.clear = true;
      both();
      in.clear = false;
      while (rtl.busy_o) both();
    }
    for (int k = 0; k < 100; ++k) {
      const int kind = static_cast<int>(g() % 4);
      in.a1 =
          kind == 0 ? (g() & 1 ? 0x7FFFFF : -0x800000) : static_cast<std::int32_t>(rand_raw(g, 24));
      in.a2 =
          kind == 1 ? (g() & 1 ? 0x7FFFFF : -0x800000) : static_cast<std::int32_t>(rand_raw(g, 24));
      in.fe_meas = atmd_raw(F::freq_t(40.0 + static_cast<double>(g() % 2000) * 0.01));
      in.admit_fe = atmd_raw(F::freq_t(40.0 + static_cast<double>(g() % 2000) * 0.01));
      const int go_at = static_cast<int>(g() % 170);
      in.start = true;
      in.go = go_at == 0;
      both();
      in.start = false;
      for (int c = 1; !rtl.done_o; ++c) {
        in.go = c == go_at;
        both();
        ASSERT_EQ(static_cast<bool>(rtl.done_o), m.done) << "segment " << seg << " period " << k;
        ASSERT_LT(c, 400);
      }
      ASSERT_TRUE(m.done);
      const struct {
        const char* name;
        std::int64_t model, rtl;
      } cmp[] = {
          {"a1", m.a[0], sext(rtl.a_tab_o, 48)},
          {"v1", m.v[0], sext(rtl.v_tab_o, 56)},
          {"x1", m.x[0], sext(rtl.x_tab_o, 56)},
          {"a2", m.a[1], sext(rtl.a_abs_o, 48)},
          {"v2", m.v[1], sext(rtl.v_abs_o, 56)},
          {"x2", m.x[1], sext(rtl.x_abs_o, 56)},
          {"force", m.force, sext(rtl.force_o, 48)},
          {"command", m.command, sext(rtl.command_o, 48)},
          {"ramp", m.ramp, rtl.ramp_o},
          {"window_on", m.window_on, rtl.window_on_o},
          {"dac", m.dac, sext(static_cast<std::uint16_t>(rtl.dac_o), 16)},
          {"limited", m.limited, rtl.limited_o},
          {"dac_saturated", m.dac_saturated, rtl.dac_saturated_o},
      };
      for (const auto& s : cmp)
        ASSERT_EQ(s.model, s.rtl) << s.name << ", segment " << seg << " period " << k;
      ++periods;
      limited += m.limited;
      sat += m.dac_saturated;
    }
  }
  std::printf("RTL = model on %ld random periods (%ld limited, %ld DAC beyond FS)\n", periods,
              limited, sat);
  EXPECT_GT(limited, 100);
  EXPECT_GT(sat, 100);
}

}  // namespace
