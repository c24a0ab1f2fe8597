// SPDX-License-Identifier: Apache-2.0
// Faults the core must survive, with the HLS core driving the rig in closed
// loop (the RTL matches it bit for bit on the same scenarios' vectors: the
// regression in testbench/, and testbench/rtl_fault_loop_test.cpp in the loop).
// Each test states the behaviour it asserts and prints the measured figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "host/hls_controller_port.hpp"
#include "host/vector_scenarios.hpp"
#include "sim/closed_loop.hpp"

namespace atmd {
namespace {

using atmd_hls::HlsControllerPort;

struct Period {
  double t, fe_true, a1;
  int dac;
  double ramp, fe;
  bool ref_lost, fe_valid, window_on, clip, stuck, fault;
};

struct LoopRun {
  std::vector<Period> p;
  double Ts = 20e-6;
  long at(double t) const { return std::lround(t / Ts); }
  // RMS of the table acceleration over [t0, t1).
  double a1_rms(double t0, double t1) const {
    double s = 0;
    long n = 0;
    for (long k = at(t0); k < at(t1); ++k, ++n)
      s += p[static_cast<size_t>(k)].a1 * p[static_cast<size_t>(k)].a1;
    return std::sqrt(s / static_cast<double>(std::max(n, 1L)));
  }
  // Largest DAC step between consecutive periods in [k0, k1).
  int max_step(long k0, long k1) const {
    int m = 0;
    for (long k = std::max(k0, 1L); k < k1; ++k)
      m = std::max(m, std::abs(p[static_cast<size_t>(k)].dac - p[static_cast<size_t>(k - 1)].dac));
    return m;
  }
  // First period >= k0 where pred holds (-1: none before k1).
  template <class P>
  long first(long k0, long k1, P pred) const {
    for (long k = k0; k < std::min<long>(k1, static_cast<long>(p.size())); ++k)
      if (pred(p[static_cast<size_t>(k)])) return k;
    return -1;
  }
  int window_transitions(long k0, long k1) const {
    int n = 0;
    for (long k = k0 + 1; k < k1; ++k)
      n += p[static_cast<size_t>(k)].window_on != p[static_cast<size_t>(k - 1)].window_on;
    return n;
  }
};

template <class Writes>
LoopRun run(const LoopSetup& setup, double seconds, Writes writes) {
  auto port = std::make_unique<HlsControllerPort>(setup.controller);
  HlsControllerPort* hls = port.get();
  ClosedLoop loop(setup, std::move(port));
  LoopRun r;
  r.Ts = setup.controller.Ts;
  const long n = std::lround(seconds / r.Ts);
  r.p.reserve(static_cast<size_t>(n));
  for (long k = 0; k < n; ++k) {
    writes(k, *hls);
    const LoopSample& x = loop.step();
    const ControllerTrace& t = x.out.trace;
    r.p.push_back({x.t, x.fe, x.a1, x.out.dac_code, t.out.ramp, t.fe_hz, t.ref_lost, t.fe_valid,
                   t.window_on, t.sensor.clip, t.sensor.stuck, t.sensor.fault});
  }
  return r;
}

LoopRun run(const LoopSetup& setup, double seconds) {
  return run(setup, seconds, [](long, HlsControllerPort&) {});
}

LoopRun run(const std::string& scenario) {
  const atmd_hls::ScenarioLoop sc = atmd_hls::scenario_loop(scenario);
  return run(sc.setup, sc.seconds);
}

double db(double passive, double active) { return 20.0 * std::log10(passive / active); }

const ControllerConfig kCfg = atmd_hls::scenario_loop("smoke").setup.controller;
const long kTimeout = std::lround(kCfg.ref_timeout_s / kCfg.Ts);  // 5000
const long kRamp = std::lround(kCfg.ramp_time_s / kCfg.Ts);       // 5000
// The ramp's own contribution to a DAC step: limit x ramp step, in codes
// (1 FS x 2e-4 x 32768 = 6.6), plus one for rounding.
const int kRampStepCodes = static_cast<int>(std::ceil(32768.0 / static_cast<double>(kRamp))) + 1;

// Loss at t0, return at t1: ref_lost within the timeout (plus 10 ms for the
// prefilter's tail), passive within timeout + ramp, no DAC step beyond the
// steady-state steps plus the ramp's own, the ramp bounding the output, and
// control back, with the attenuation, after the reference returns.
void expect_loss_and_recovery(const LoopRun& r, double t0, double t1, double t_next) {
  const long n0 = r.at(t0), n1 = r.at(t1);
  const long lost = r.first(n0, n1, [](const Period& p) { return p.ref_lost; });
  ASSERT_GE(lost, 0) << t0;
  EXPECT_LE(lost - n0, kTimeout + 500) << t0;
  const long passive = r.first(n0, n1, [](const Period& p) { return p.ramp == 0.0; });
  ASSERT_GE(passive, 0) << t0;
  EXPECT_LE(passive - lost, kRamp + 1) << t0;
  const int steady_step = r.max_step(n0 - 25000, n0);
  const int fade_step = r.max_step(n0, passive + 1);
  EXPECT_LE(fade_step, steady_step + kRampStepCodes) << t0;
  for (long k = n0; k <= passive; ++k) {
    const Period& p = r.p[static_cast<size_t>(k)];
    ASSERT_LE(std::abs(p.dac), std::ceil(p.ramp * 32768.0) + 1) << "period " << k;
  }
  for (long k = passive; k < n1; ++k) ASSERT_EQ(r.p[static_cast<size_t>(k)].dac, 0) << k;
  const long valid = r.first(n1, r.at(t_next), [](const Period& p) { return p.fe_valid; });
  ASSERT_GE(valid, 0) << t1;
  const long full = r.first(valid, r.at(t_next), [](const Period& p) { return p.ramp == 1.0; });
  ASSERT_GE(full, 0) << t1;
  const double before = r.a1_rms(t0 - 0.2, t0), after = r.a1_rms(t_next - 0.2, t_next);
  std::printf(
      "loss at %.1f s: ref_lost after %ld periods, passive after %ld more (largest DAC "
      "step %d codes, %d in steady state); return at %.1f s: valid after %.1f ms, full "
      "ramp after %.1f ms, a1 rms %.3g -> %.3g m/s^2 (%.1f dB) %.1f s later\n",
      t0, lost - n0, passive - lost, fade_step, steady_step, t1, (valid - n1) * r.Ts * 1e3,
      (full - n1) * r.Ts * 1e3, before, after, db(before, after), t_next - t1);
  // Valid after arming and two crossings through the prefilter (< 50 ms at
  // 50 Hz), then the ramp's 100 ms.
  EXPECT_LE(valid - n1, std::lround(0.05 / r.Ts)) << t1;
  EXPECT_LE(full - n1, std::lround(0.16 / r.Ts)) << t1;
  EXPECT_LE(after, 2.0 * before) << t1;  // within 6 dB of the attenuation before the loss
}

TEST(Faults, ReferenceLostFlatAndAtTheRailFadesToPassiveAndRecovers) {
  const LoopRun r = run("reference-loss");  // flat 1.0-1.5 s, at the rail 2.5-3.0 s
  expect_loss_and_recovery(r, 1.0, 1.5, 2.5);
  expect_loss_and_recovery(r, 2.5, 3.0, 4.0);
}

// White noise 20 dB below the reference plus 3rd, 5th and 7th harmonics at
// the EN 50160 limits: the measured frequency stays within 0.2 Hz of the
// true 49 Hz once valid, and the window never switches. The bound: after the
// prefilter the noise (~8 mV) over the crossing slope (~11 mV per sample)
// moves a crossing by ~0.7 samples, a period by ~1 sample of 1020 (0.05 Hz
// rms); 0.2 Hz is 4 sigma. Without the prefilter the noise makes crossings of
// its own and the estimate is garbage.
TEST(Faults, NoisyReferenceFrequencyErrorBoundedAndNoWindowChatter) {
  const atmd_hls::ScenarioLoop sc = atmd_hls::scenario_loop("noisy-reference");
  auto error = [&](int shift, int* transitions) {
    LoopSetup s = sc.setup;
    s.controller.ref_prefilter_shift = shift;
    const LoopRun r = run(s, sc.seconds);
    double e = 0;
    for (long k = r.at(0.3); k < static_cast<long>(r.p.size()); ++k)
      e = std::max(e, std::abs(r.p[static_cast<size_t>(k)].fe - 49.0));
    if (transitions) *transitions = r.window_transitions(r.at(0.3), static_cast<long>(r.p.size()));
    return e;
  };
  int transitions = -1;
  const double with = error(kCfg.ref_prefilter_shift, &transitions);
  const double without = error(0, nullptr);
  std::printf(
      "noisy reference: |fe - 49 Hz| <= %.4f Hz with the prefilter (shift %d), %.4f Hz "
      "without; window transitions after 0.3 s: %d\n",
      with, kCfg.ref_prefilter_shift, without, transitions);
  EXPECT_LE(with, 0.2);
  EXPECT_GT(without, 10.0 * with);
  EXPECT_EQ(transitions, 0);
}

// 40 dB below the passive absorber at the same frequency: the recovery
// criterion after a change of the grid frequency.
double recovery_s(const LoopRun& active, const LoopRun& passive, double t_event, double t_end) {
  const double w = 0.1;
  for (double t = t_event; t + w <= t_end; t += 0.02)
    if (db(passive.a1_rms(t, t + w), active.a1_rms(t, t + w)) >= 40.0) return t + w - t_event;
  return -1.0;
}

TEST(Faults, GridStepsAndRampsRecoverTheAttenuationWithinAStatedTime) {
  for (const char* name : {"frequency-steps", "grid-ramp"}) {
    atmd_hls::ScenarioLoop sc = atmd_hls::scenario_loop(name);
    // The perfect model on purpose (the design absorber, the plant's c2 as
    // eq. 9): the bounds are on the recovery, and with the identified absorber
    // the steady state at 47 and 53 Hz is itself only 41-47 dB, model-limited.
    const ControllerConfig design;
    sc.setup.controller.k2 = design.k2;
    sc.setup.controller.fa_hz = design.fa_hz;
    sc.setup.controller.guard_c2 = design.guard_c2;
    sc.setup.controller.beta_poly = {-7.0, -0.3};
    const LoopRun active = run(sc.setup, sc.seconds);
    LoopSetup ps = sc.setup;
    ps.control = false;
    const LoopRun passive = run(ps, sc.seconds);
    const bool steps = std::string(name) == "frequency-steps";
    // Steps at 2 and 4 s; ramps end at 2.5 and 7.5 s.
    const std::vector<std::pair<double, double> > events =
        steps ? std::vector<std::pair<double, double> >{{2.0, 4.0}, {4.0, 6.0}}
              : std::vector<std::pair<double, double> >{{2.5, 4.5}, {7.5, 9.5}};
    // Bounds: a step detunes the absorber at once and the slowest closed-loop
    // modes (the guard only asks 1/s decay) take ~1 s; a 2 Hz/s ramp keeps
    // the loop tracking, so it is back within a fraction of that.
    const double max_recovery = steps ? 1.5 : 0.5, min_end_db = steps ? 55.0 : 60.0;
    for (const auto& [t, t_end] : events) {
      const double rec = recovery_s(active, passive, t, t_end);
      const double att = db(passive.a1_rms(t_end - 0.3, t_end), active.a1_rms(t_end - 0.3, t_end));
      std::printf("%s: after %.1f s, 40 dB below passive in %.2f s; %.1f dB at the end\n", name, t,
                  rec, att);
      EXPECT_GE(rec, 0.0) << name << " " << t;
      EXPECT_LE(rec, max_recovery) << name << " " << t;
      EXPECT_GE(att, min_end_db) << name << " " << t;
    }
    // Inside the window all along: no off/on on the way.
    EXPECT_EQ(active.window_transitions(active.at(0.3), static_cast<long>(active.p.size())), 0)
        << name;
  }
}

// A sensor fault from t0 to t1: flagged in the first period with a code on a
// rail (clip) or at the frozen code's sensor_stuck_s-th repeat (stuck); the
// window closed from then on and the output fading within the ramp (bounded
// by it every period, though the feedback it fades is garbage); released
// exactly sensor_hold_s after the last faulty period; and the attenuation
// 40 dB below the passive absorber again within 1.5 s of the full ramp, as
// after a grid step (the plant was left passive meanwhile).
void expect_sensor_fault(const LoopRun& r, const LoopRun& passive, double t0, double t1,
                         double t_next, bool stuck) {
  const long n0 = r.at(t0), n1 = r.at(t1);
  const long flagged = r.first(n0, n1, [](const Period& p) { return p.fault; });
  ASSERT_GE(flagged, 0) << t0;
  if (stuck) {
    const long stuck_periods = std::lround(kCfg.sensor_stuck_s / kCfg.Ts);
    EXPECT_NEAR(static_cast<double>(flagged - n0), static_cast<double>(stuck_periods), 1.0) << t0;
    EXPECT_TRUE(r.p[static_cast<size_t>(flagged)].stuck);
  } else {
    EXPECT_TRUE(r.p[static_cast<size_t>(flagged)].clip);  // the first rail code itself
  }
  const long passive_at = r.first(flagged, n1 + 1, [](const Period& p) { return p.ramp == 0.0; });
  ASSERT_GE(passive_at, 0) << t0;
  EXPECT_LE(passive_at - flagged, kRamp + 1) << t0;
  for (long k = flagged; k <= passive_at; ++k) {
    const Period& p = r.p[static_cast<size_t>(k)];
    ASSERT_LE(std::abs(p.dac), std::ceil(p.ramp * 32768.0) + 1) << "period " << k;
  }
  long last_bad = -1;
  for (long k = n0; k < r.at(t_next); ++k) {
    const Period& p = r.p[static_cast<size_t>(k)];
    if (p.clip || p.stuck) last_bad = k;
  }
  const long released = r.first(last_bad, r.at(t_next), [](const Period& p) { return !p.fault; });
  const long hold = std::lround(kCfg.sensor_hold_s / kCfg.Ts);
  EXPECT_EQ(released - last_bad, hold) << t0;
  for (long k = flagged; k < released; ++k)
    ASSERT_FALSE(r.p[static_cast<size_t>(k)].window_on) << k;
  const long full = r.first(released, r.at(t_next), [](const Period& p) { return p.ramp == 1.0; });
  ASSERT_GE(full, 0) << t0;
  const double rec = recovery_s(r, passive, full * r.Ts, t_next);
  std::printf(
      "%s at %.1f s: flagged after %ld periods, passive %ld later; released %ld periods "
      "after the last faulty one, full ramp %.1f ms later; 40 dB below passive %.2f s "
      "after that\n",
      stuck ? "stuck channel" : "clipping", t0, flagged - n0, passive_at - flagged,
      released - last_bad, (full - released) * r.Ts * 1e3, rec);
  EXPECT_GE(rec, 0.0) << t0;
  EXPECT_LE(rec, 1.5) << t0;
}

LoopRun passive_run(const std::string& scenario) {
  atmd_hls::ScenarioLoop sc = atmd_hls::scenario_loop(scenario);
  sc.setup.control = false;
  return run(sc.setup, sc.seconds);
}

TEST(Faults, AdcClippingIsFlaggedAndRampsToPassive) {
  const LoopRun r = run("adc-clipping");  // 1.0-1.2 s: table channel x64 into the rails
  expect_sensor_fault(r, passive_run("adc-clipping"), 1.0, 1.2, 3.0, false);
}

TEST(Faults, StuckAccelerometerChannelIsFlaggedAndRampsToPassive) {
  const LoopRun r = run("stuck-sensor");  // table frozen 1.0-1.5 s, absorber at 0 3.5-4.0 s
  const LoopRun p = passive_run("stuck-sensor");
  expect_sensor_fault(r, p, 1.0, 1.5, 3.5, true);
  expect_sensor_fault(r, p, 3.5, 4.0, 5.5, true);
}

// 44 Hz (outside), exactly 45.0 and 55.0 Hz with reference noise making the
// measured frequency jitter about the edge, 56 Hz: one switch on at each
// edge entry at most and none after, off outside, and on the edges the
// attenuation as with the same frequency well inside a wider window (within
// 1 dB: the edge costs nothing). The jitter itself costs attenuation at any
// frequency (the absorber is tuned to the estimate): printed, for 0.5 Hz
// inside too.
TEST(Faults, WindowEdgesNoLimitCyclingAndEdgeAttenuationAsInside) {
  const atmd_hls::ScenarioLoop sc = atmd_hls::scenario_loop("window-edges");
  const LoopRun r = run(sc.setup, sc.seconds);
  for (long k = r.at(0.3); k < r.at(1.0); ++k) ASSERT_FALSE(r.p[static_cast<size_t>(k)].window_on);
  const int t45 = r.window_transitions(r.at(1.0), r.at(3.5));
  const int t55 = r.window_transitions(r.at(3.5), r.at(6.0));
  const int t56 = r.window_transitions(r.at(6.0), r.at(7.0));
  EXPECT_LE(t45, 1);
  EXPECT_TRUE(r.p[static_cast<size_t>(r.at(3.5) - 1)].window_on);
  EXPECT_LE(t55, 1);  // stays on from 45 Hz through 55 Hz
  EXPECT_TRUE(r.p[static_cast<size_t>(r.at(6.0) - 1)].window_on);
  EXPECT_EQ(t56, 1);  // 56 Hz is beyond the hysteresis: off once
  EXPECT_FALSE(r.p.back().window_on);
  auto attenuation = [&](double fe, bool wide) {
    LoopSetup s = sc.setup;
    s.fe_of_t = [fe](double) { return fe; };
    if (wide) {
      s.controller.window_lo_hz = 40.0;
      s.controller.window_hi_hz = 60.0;
    }
    const LoopRun a = run(s, 2.0);
    s.control = false;
    const LoopRun p = run(s, 2.0);
    return db(p.a1_rms(1.7, 2.0), a.a1_rms(1.7, 2.0));
  };
  for (const auto& [edge, inside] : {std::pair{45.0, 45.5}, std::pair{55.0, 54.5}}) {
    const double ae = attenuation(edge, false), aw = attenuation(edge, true);
    const double ai = attenuation(inside, false);
    std::printf("window edge %.1f Hz: %.1f dB (%.1f dB in a 40-60 Hz window); %.1f Hz: %.1f dB\n",
                edge, ae, aw, inside, ai);
    EXPECT_GE(ae, aw - 1.0) << edge;
  }
  std::printf("window transitions: 45 Hz %d, 55 Hz %d, 56 Hz %d\n", t45, t55, t56);
}

// Register-level writes in mid-run: invalid ones (negative stiffness, window
// inverted, prefilter shift and sensor thresholds out of range) are rejected
// whole, flagged, and leave every output bit as without them; beta beyond
// the stability guard is clamped and the loop stays stable.
TEST(Faults, InvalidConfigWritesRejectedWholeAndBetaBeyondTheGuardClamped) {
  const atmd_hls::ScenarioLoop sc = atmd_hls::scenario_loop("frequency-steps");
  const atmd_hls::CoreConfig base =
      atmd_hls::pack_config<atmd_hls::DefaultFormats>(sc.setup.controller);
  std::vector<atmd_hls::CoreConfig> bad(5, base);
  bad[0].k2_n = -bad[0].k2_n;
  std::swap(bad[1].window_lo, bad[1].window_hi);
  bad[2].ref_prefilter_shift = 13;
  bad[3].sensor_stuck_periods = 15;
  bad[4].sensor_hold_periods = 0;
  std::vector<bool> rejected;
  const double seconds = 3.0;
  const LoopRun clean = run(sc.setup, seconds);
  const LoopRun written = run(sc.setup, seconds, [&](long k, HlsControllerPort& h) {
    if (k > 0 && (k - 1) % 10000 == 0 && (k - 1) / 10000 >= 5 && (k - 1) / 10000 < 10)
      rejected.push_back(h.status().config_rejected);
    if (k % 10000 == 0 && k / 10000 >= 5 && k / 10000 < 10)
      h.write_config(bad[static_cast<size_t>(k / 10000 - 5)]);
  });
  ASSERT_EQ(rejected.size(), 5u);
  for (size_t i = 0; i < rejected.size(); ++i) EXPECT_TRUE(rejected[i]) << "write " << i;
  long differing = 0;
  for (size_t k = 0; k < clean.p.size(); ++k) differing += clean.p[k].dac != written.p[k].dac;
  EXPECT_EQ(differing, 0);

  // beta x 100 (-700 Ns/m) at 50 Hz: the guard clamps it, and the loop
  // settles to a bounded periodic state (stable, if worse tuned): the 0.5 s
  // RMS of a1 no larger 8.5 s later than 0.5 s after, and no longer changing.
  atmd_hls::CoreConfig big = base;
  for (auto& b : big.beta_poly) b = atmd_hls::DefaultFormats::slow_t(b.to_double() * 100.0);
  bool clamped = false;
  LoopSetup fixed = sc.setup;
  fixed.fe_of_t = [](double) { return 50.0; };
  const LoopRun guarded = run(fixed, 10.0, [&](long k, HlsControllerPort& h) {
    if (k == 50000) h.write_config(big);
    if (k > 50010) clamped = clamped || h.state().active.gains.clamped;
  });
  const double early = guarded.a1_rms(1.5, 2.0), late = guarded.a1_rms(9.5, 10.0);
  const double before = guarded.a1_rms(2.5, 3.0);
  std::printf(
      "beta x100 at 1 s: clamped %d; a1 rms %.3g m/s^2 at 1.5 s, %.3g at 2.5 s, %.3g at "
      "9.5 s\n",
      clamped, early, before, late);
  EXPECT_TRUE(clamped);
  EXPECT_LE(late, early);
  EXPECT_NEAR(late, guarded.a1_rms(8.5, 9.0), 0.05 * late);  // settled
}

// A reset in mid-run restarts cleanly: from the reset on the core's outputs
// equal a fresh core's on the same inputs, bit for bit, and control returns.
TEST(Faults, ResetInMidRunIsACleanRestart) {
  const atmd_hls::VectorSet set = atmd_hls::generate_vectors("reset-mid-run", 1, 0);
  long reset_at = -1;
  for (const auto& row : set.rows)
    if (row.v[atmd_hls::kReset]) reset_at = static_cast<long>(row.v[atmd_hls::kN]);
  ASSERT_GT(reset_at, 0);
  HlsControllerPort fresh(set.configs[0]);
  long differing = 0, on_again = -1;
  for (size_t k = static_cast<size_t>(reset_at); k < set.rows.size(); ++k) {
    const auto& row = set.rows[k];
    ControllerInputs in;
    in.accel_table = static_cast<std::int32_t>(row.v[atmd_hls::kAccelTable]);
    in.accel_absorber = static_cast<std::int32_t>(row.v[atmd_hls::kAccelAbsorber]);
    in.reference = static_cast<std::int32_t>(row.v[atmd_hls::kReference]);
    fresh.step(in);
    atmd_hls::VectorRow got = row;
    atmd_hls::fill_expected(got, fresh.outputs(), fresh.status(), fresh.trace());
    for (int c = atmd_hls::kDac; c < atmd_hls::kFloatDac; ++c) differing += got.v[c] != row.v[c];
    if (on_again < 0 && row.v[atmd_hls::kRamp] == (std::int64_t(1) << 31))
      on_again = static_cast<long>(k) - reset_at;
  }
  std::printf("reset at period %ld: identical to a fresh core; full ramp again %.1f ms later\n",
              reset_at, on_again * kCfg.Ts * 1e3);
  EXPECT_EQ(differing, 0);
  EXPECT_GT(on_again, 0);
  EXPECT_LE(on_again, std::lround(0.2 / kCfg.Ts));
}

}  // namespace
}  // namespace atmd
