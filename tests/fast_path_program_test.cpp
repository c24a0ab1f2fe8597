// SPDX-License-Identifier: Apache-2.0
// The fast path's micro-op program (host/fast_path_program.cpp), run by
// the cycle-accurate model of the RTL machine (fast_path_machine.cpp),
// against the structured HLS fast path it was written from (lowpass,
// integrate, feedback_law, control_window, output_stage): every output and
// trace value, bit for bit, every period. Realistic coefficient sets and
// signals, and random raw coefficients and codes that drive every
// saturation (low-pass output, integrators, relative differences, feedback
// sum, command) and the current limit; all four feedback/measurement
// combinations; the window decision arriving early, late and with the
// sample; restarts.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "atmd_core.hpp"
#include "host/fast_path_machine.hpp"
#include "host/pack_config.hpp"
#include "sim/loop_setup.hpp"

namespace atmd_hls {
namespace {

typedef DefaultFormats F;
using fastpath::Machine;
using fastpath::MachineInputs;

// The structured fast path's state (as in core_step).
struct HlsState {
  LowpassState<F> lpf[2];
  F::integ_t vel[2], pos[2];
  bool window_on = false;
  F::ramp_t ramp = 0;
  void reset() {
    for (int c = 0; c < 2; ++c) {
      lowpass_reset(lpf[c]);
      vel[c] = 0;
      pos[c] = 0;
    }
    window_on = false;
    ramp = 0;
  }
};

struct Counts {
  long periods = 0, lpf_sat = 0, integ_sat = 0, force_sat = 0, limited = 0, dac_sat = 0;
  long on = 0;
};

template <class T>
T raw_t(std::int64_t r) {
  return atmd_from_raw<T>(r);
}

// One period of both; returns the first mismatching signal or "".
std::string period(Machine& m, HlsState& h, MachineInputs in, const CoreConfig& cfg,
                   const CoefficientSet<F>& c, int go_at, int* cycles, Counts* n) {
  // HLS
  const F::adc_t x[2] = {raw_t<F::adc_t>(in.a1), raw_t<F::adc_t>(in.a2)};
  ChannelEstimates<F> e[2];
  for (int ch = 0; ch < 2; ++ch) {
    e[ch].a = lowpass(x[ch], c.lpf, h.lpf[ch]);
    e[ch].v = integrate<F>(e[ch].a, c.pole, c.gain, h.vel[ch]);
    e[ch].x = integrate<F>(e[ch].v, c.pole, c.gain, h.pos[ch]);
  }
  const bool on =
      control_window<F>(raw_t<F::freq_t>(in.fe_meas), in.fe_valid, in.feasible, cfg, h.window_on);
  const F::force_t u =
      feedback_law<F>(cfg.relative, cfg.position_feedback, c.gains.g_p, c.gains.g_v, e[0], e[1]);
  const OutputResult<F> o = output_stage(u, on, cfg, h.ramp);
  // Machine: start, the window decision go_at clocks later, until done.
  in.start = true;
  in.go = go_at == 0;
  m.clock(in);
  in.start = false;
  int k = 1;
  for (; !m.done; ++k) {
    in.go = k == go_at;
    m.clock(in);
    if (k > 1000) return "no done";
  }
  *cycles = k;
  const struct {
    const char* name;
    std::int64_t hls, rtl;
  } cmp[] = {
      {"a1", atmd_raw(e[0].a), m.a[0]},
      {"v1", atmd_raw(e[0].v), m.v[0]},
      {"x1", atmd_raw(e[0].x), m.x[0]},
      {"a2", atmd_raw(e[1].a), m.a[1]},
      {"v2", atmd_raw(e[1].v), m.v[1]},
      {"x2", atmd_raw(e[1].x), m.x[1]},
      {"force", atmd_raw(u), m.force},
      {"command", atmd_raw(o.command), m.command},
      {"ramp", static_cast<std::int64_t>(atmd_raw(h.ramp)), m.ramp},
      {"window_on", on, m.window_on},
      {"dac", o.dac, m.dac},
      {"limited", o.limited, m.limited},
      {"dac_saturated", o.dac_saturated, m.dac_saturated},
  };
  for (const auto& s : cmp)
    if (s.hls != s.rtl) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s: hls %lld, machine %lld", s.name,
                    static_cast<long long>(s.hls), static_cast<long long>(s.rtl));
      return buf;
    }
  ++n->periods;
  const std::int64_t lmax = (std::int64_t(1) << 47) - 1;
  for (int ch = 0; ch < 2; ++ch) {
    if (atmd_raw(e[ch].a) == lmax || atmd_raw(e[ch].a) == -lmax - 1) ++n->lpf_sat;
    const std::int64_t imax = (std::int64_t(1) << 55) - 1;
    if (atmd_raw(e[ch].x) == imax || atmd_raw(e[ch].x) == -imax - 1 || atmd_raw(e[ch].v) == imax ||
        atmd_raw(e[ch].v) == -imax - 1)
      ++n->integ_sat;
  }
  if (atmd_raw(u) == lmax || atmd_raw(u) == -lmax - 1) ++n->force_sat;
  n->limited += o.limited;
  n->dac_sat += o.dac_saturated;
  n->on += on;
  return "";
}

MachineInputs inputs_for(const CoefficientSet<F>& c, const CoreConfig& cfg) {
  MachineInputs in;
  in.b0 = atmd_raw(c.lpf.b0);
  in.a1c = atmd_raw(c.lpf.a1);
  in.a2c = atmd_raw(c.lpf.a2);
  in.pole = atmd_raw(c.pole);
  in.gain = atmd_raw(c.gain);
  in.gp = atmd_raw(c.gains.g_p);
  in.gv = atmd_raw(c.gains.g_v);
  in.relative = cfg.relative;
  in.position = cfg.position_feedback;
  in.window_lo = atmd_raw(cfg.window_lo);
  in.window_hi = atmd_raw(cfg.window_hi);
  in.window_edge_tol = atmd_raw(cfg.window_edge_tol);
  in.window_hysteresis = atmd_raw(cfg.window_hysteresis);
  in.limit = atmd_raw(cfg.limit);
  in.ramp_step = static_cast<std::uint32_t>(atmd_raw(cfg.ramp_step));
  return in;
}

std::int64_t rand_raw(std::mt19937_64& g, int w) {
  const std::int64_t r = static_cast<std::int64_t>(g());
  return (r << (64 - w)) >> (64 - w);
}

TEST(FastPathProgram, ScheduleFitsTheLatencyBudget) {
  const fastpath::Program& p = fastpath::program();
  int macs = 0;
  for (const auto& u : p.rom) macs += u.mac;
  std::printf("fast path program: %d micro-ops (%d products), ROM %zu words, %d state words\n",
              p.sample_length, macs, p.rom.size(), fastpath::kStateWords);
  // 200 clocks from the strobe to the DAC code, less the core's strobe
  // register, start and output register.
  EXPECT_LE(p.sample_length, 190);
  for (const auto& u : p.rom)
    EXPECT_EQ(fastpath::encode(fastpath::decode(fastpath::encode(u))), fastpath::encode(u));
}

// A designed coefficient set and realistic signals, all feedback modes.
TEST(FastPathProgram, RealisticSetsAllModes) {
  std::mt19937_64 g(1);
  atmd::ControllerConfig fc;
  for (int mode = 0; mode < 4; ++mode) {
    CoreConfig cfg = pack_config<F>(fc);
    cfg.relative = mode & 1;
    cfg.position_feedback = mode & 2;
    Machine m;
    HlsState h;
    h.reset();
    MachineInputs clr;
    clr.clear = true;
    m.clock(clr);
    for (int k = 0; k < 40; ++k) m.clock(MachineInputs{});
    Counts n;
    int cycles = 0;
    for (int seg = 0; seg < 20; ++seg) {
      const double fe = 45.0 + 0.5 * seg;
      const CoefficientSet<F> c = compute_coefficients_structured<F>(F::freq_t(fe), cfg);
      MachineInputs in = inputs_for(c, cfg);
      in.feasible = c.gains.feasible;
      in.fe_valid = true;
      in.fe_meas = atmd_raw(F::freq_t(fe));
      for (int k = 0; k < 2000; ++k) {
        const double t = k * 2e-5;
        in.a1 = static_cast<std::int32_t>(std::lround(2e6 * std::sin(2 * M_PI * fe * t)) +
                                          static_cast<int>(g() % 2001) - 1000);
        in.a2 = static_cast<std::int32_t>(std::lround(3e6 * std::sin(2 * M_PI * fe * t + 1)) +
                                          static_cast<int>(g() % 2001) - 1000);
        const int go_at = static_cast<int>(g() % 150);
        const std::string e = period(m, h, in, cfg, c, go_at, &cycles, &n);
        ASSERT_EQ(e, "") << "mode " << mode << " fe " << fe << " period " << k;
      }
    }
    EXPECT_GT(n.on, n.periods / 2) << "the window must be on most of the run";
    std::printf("mode %d: %ld periods, %d clocks from start to done\n", mode, n.periods, cycles);
  }
}

// Random raw coefficients and codes: every saturation and the limit, and
// restarts between segments.
TEST(FastPathProgram, RandomRawValuesSaturateEverywhere) {
  std::mt19937_64 g(7);
  atmd::ControllerConfig fc;
  Machine m;
  HlsState h;
  Counts n;
  int cycles = 0;
  for (int seg = 0; seg < 400; ++seg) {
    CoreConfig cfg = pack_config<F>(fc);
    cfg.relative = g() & 1;
    cfg.position_feedback = g() & 1;
    cfg.limit = raw_t<F::force_t>(std::llabs(rand_raw(g, 48 - static_cast<int>(g() % 12))) + 1);
    cfg.ramp_step = raw_t<F::ramp_t>(static_cast<std::int64_t>(g() % (std::uint64_t(1) << 30)) + 1);
    CoefficientSet<F> c = compute_coefficients_structured<F>(F::freq_t(50.0), cfg);
    const int narrow = static_cast<int>(g() % 16);  // smaller raw values now and then
    c.lpf.b0 = raw_t<F::lpf_coef_t>(rand_raw(g, 40 - narrow));
    c.lpf.a1 = raw_t<F::lpf_coef_t>(rand_raw(g, 40 - narrow));
    c.lpf.a2 = raw_t<F::lpf_coef_t>(rand_raw(g, 40 - narrow));
    c.pole = raw_t<F::pole_t>(rand_raw(g, 48 - narrow));
    c.gain = raw_t<F::pole_t>(rand_raw(g, 48 - narrow));
    c.gains.g_p = raw_t<F::gain_t>(rand_raw(g, 48 - narrow));
    c.gains.g_v = raw_t<F::gain_t>(rand_raw(g, 48 - narrow));
    if (seg % 3 == 1) {  // a pole at +-1: the integrators run into their limits
      const std::int64_t one = (std::int64_t(1) << 47) - 1 - static_cast<std::int64_t>(g() % 64);
      c.pole = raw_t<F::pole_t>(g() & 1 ? one : -one);
      c.gain = raw_t<F::pole_t>(one / static_cast<std::int64_t>(1 + g() % 4));
    }
    MachineInputs in = inputs_for(c, cfg);
    in.feasible = g() % 4 != 0;
    in.fe_valid = g() % 8 != 0;
    if (seg % 5 == 0) {
      // A restart, and the next sample up to 40 clocks later: from the very
      // next clock on (the state reads as cleared at once).
      MachineInputs clr;
      clr.clear = true;
      m.clock(clr);
      const int idle = seg % 10 == 0 ? 0 : static_cast<int>(g() % 41);
      for (int k = 0; k < idle; ++k) m.clock(MachineInputs{});
      h.reset();
    }
    for (int k = 0; k < 200; ++k) {
      const int kind = static_cast<int>(g() % 4);
      in.a1 =
          kind == 0 ? (g() & 1 ? 0x7FFFFF : -0x800000) : static_cast<std::int32_t>(rand_raw(g, 24));
      in.a2 =
          kind == 1 ? (g() & 1 ? 0x7FFFFF : -0x800000) : static_cast<std::int32_t>(rand_raw(g, 24));
      in.fe_meas = atmd_raw(F::freq_t(40.0 + (g() % 2000) * 0.01));
      const int go_at = static_cast<int>(g() % 170);
      const std::string e = period(m, h, in, cfg, c, go_at, &cycles, &n);
      ASSERT_EQ(e, "") << "segment " << seg << " period " << k;
    }
  }
  std::printf(
      "%ld periods: low-pass saturated %ld, integrators %ld, force %ld, limited %ld, "
      "DAC beyond FS %ld, window on %ld\n",
      n.periods, n.lpf_sat, n.integ_sat, n.force_sat, n.limited, n.dac_sat, n.on);
  EXPECT_GT(n.lpf_sat, 100);
  EXPECT_GT(n.integ_sat, 100);
  EXPECT_GT(n.force_sat, 100);
  EXPECT_GT(n.limited, 100);
  EXPECT_GT(n.dac_sat, 100);
  EXPECT_GT(n.on, 100);
}

}  // namespace
}  // namespace atmd_hls
