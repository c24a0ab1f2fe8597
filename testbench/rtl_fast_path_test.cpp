// The RTL fast path (atmd_fast_path.sv) against the HLS core, bit for bit,
// every period of closed-loop runs: the HLS core drives the plant, the RTL
// gets the same ADC codes and the coefficient set the core used that period,
// and every output and trace signal is compared.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <memory>

#include "Vatmd_fast_path.h"
#include "host/hls_controller_port.hpp"
#include "sim/closed_loop.hpp"
#include "verilated.h"
#include "verilator_harness.hpp"

namespace {

using atmd_tb::bits;
using atmd_tb::clock;
using atmd_tb::reset;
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
  reset(rtl);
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
    rtl.strobe_i = 1;
    rtl.eval();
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
    clock(rtl);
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
