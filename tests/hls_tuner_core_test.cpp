// SPDX-License-Identifier: Apache-2.0
// The self-tuner in the HLS core (hls/atmd_core.hpp with hls/tuner.hpp), in
// the closed loop with the rig plant through the exact ADC/DAC boundary,
// against the float controller with its tuner on the same detuned plants
// (rig k2 +1 % and +3 %, relative and absolute measurement): the attenuation
// at fe after convergence and the times to 40 and 60 dB. Also the host API
// on the core: freeze, reset to design, save and restore (and the table
// kept over a core reset), and a tuner-off configuration leaving the
// coefficient sets the design's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <numbers>
#include <vector>

#include "analysis/robustness.hpp"
#include "analysis/sine_fit.hpp"
#include "analysis/steady_state.hpp"
#include "fig20_sweep.hpp"
#include "host/hls_controller_port.hpp"
#include "host/register_map.hpp"
#include "host/tuner_config.hpp"
#include "host/vector_format.hpp"
#include "host/vector_scenarios.hpp"
#include "io/errors.hpp"
#include "sim/closed_loop.hpp"

namespace atmd {
namespace {

typedef atmd_hls::DefaultFormats F;
constexpr double kBlockS = 0.2;  // attenuation measured in 10-period blocks at 50 Hz

LoopSetup rig(double fe, const PlantPerturbation& p, Measurement m, bool tuner = true) {
  LoopSetup s;
  // The perfect model on purpose: the plant error is the test's own perturbation.
  s.controller.beta_poly = {-7.0, -0.3};  // the nominal characterization (tests/tuner_test.cpp)
  s.controller.measurement = m;
  s.controller.tuner_enable = tuner;
  s.rig = perturbed(s.rig, p);
  s.fe_of_t = [fe](double) { return fe; };
  s.start_steady = true;
  return s;
}

struct LoopRun {
  std::vector<double> att_db;  // per block
  long updates = 0;            // the tuner's, at the end
  TunerCorrection learned;     // its correction at the final fe [N/m], [Ns/m]
};

// Either controller after a period: the HLS port (hp) or the float one (fc).
typedef std::function<void(atmd_hls::HlsControllerPort* hp, Controller* fc, const LoopSample&)>
    Each;

// The loop for `seconds` with the HLS core (hls) or the float controller.
LoopRun run_loop(const LoopSetup& s, bool hls, double passive, double seconds,
                 const Each& each = {}) {
  atmd_hls::HlsControllerPort* hp = nullptr;
  Controller* fc = nullptr;
  std::unique_ptr<ControllerPort> port;
  if (hls) {
    auto p = std::make_unique<atmd_hls::HlsControllerPort>(s.controller);
    hp = p.get();
    port = std::move(p);
  } else {
    auto p = std::make_unique<FloatControllerPort>(s.controller);
    fc = &p->controller();
    port = std::move(p);
  }
  ClosedLoop loop(s, std::move(port));
  LoopRun r;
  const long per_block = std::lround(kBlockS / s.controller.Ts);
  const long blocks = std::lround(seconds / kBlockS);
  for (long b = 0; b < blocks; ++b) {
    SineFit f;
    for (long k = 0; k < per_block; ++k) {
      const LoopSample& x = loop.step();
      f.add(x.phase, x.a1);
      if (each) each(hp, fc, x);
    }
    r.att_db.push_back(20.0 * std::log10(passive / std::abs(f.amplitude())));
  }
  const double fe = s.fe_of_t(seconds);
  if (hls) {
    r.updates = static_cast<long>(hp->state().tuner.updates());
    const atmd_hls::TunerUnits u = atmd_hls::tuner_units(s.controller);
    const atmd_hls::TunerBinT<F> b = hp->state().tuner.correction_at(F::freq_t(fe));
    r.learned = {b.stiffness.to_double() / u.stiffness, b.beta.to_double() / u.beta};
  } else {
    r.updates = fc->tuner().updates();
    r.learned = fc->tuner().correction_at(fe);
  }
  return r;
}

double first_time_at(const std::vector<double>& att, double db) {
  for (size_t i = 0; i < att.size(); ++i)
    if (att[i] >= db) return kBlockS * static_cast<double>(i + 1);
  return 1e9;
}

// Mean amplitude over the last n blocks, as attenuation.
double settled_db(const std::vector<double>& att, size_t n) {
  double sum = 0.0;
  for (size_t i = att.size() - n; i < att.size(); ++i) sum += std::pow(10.0, -att[i] / 20.0);
  return -20.0 * std::log10(sum / static_cast<double>(n));
}

struct Case {
  const char* name;
  double k2_rel;
  Measurement m;
};

class HlsTunerCore : public ::testing::TestWithParam<Case> {};

// 16 s from the design set on a detuned plant, both controllers: the HLS
// core's attenuation over the last 4 s within 0.1 dB of the float's, its
// times to 40 and 60 dB within one 0.2 s block of the float's, the same
// number of table updates to within one, and the learned correction at fe
// within 1e-6 k2 of the float's (Ds and we Dbeta). Measured (k2 +1 %, +3 %;
// relative, absolute): the same blocks and update counts, the attenuation
// within 0.02 dB, the corrections within 2.0e-8 k2. The two chains differ
// by the fixed point's quantization only, which moves E far less than its
// noise: the looks and updates fall on the same periods.
TEST_P(HlsTunerCore, ConvergesLikeTheFloatController) {
  const Case c = GetParam();
  const LoopSetup s = rig(50.0, {0.0, c.k2_rel, 0.0, 1.0}, c.m);
  const double passive = passive_amplitude(s, 50.0);
  const LoopRun h = run_loop(s, true, passive, 16.0);
  const LoopRun f = run_loop(s, false, passive, 16.0);
  const double h40 = first_time_at(h.att_db, 40.0), f40 = first_time_at(f.att_db, 40.0);
  const double h60 = first_time_at(h.att_db, 60.0), f60 = first_time_at(f.att_db, 60.0);
  const double hfin = settled_db(h.att_db, 20), ffin = settled_db(f.att_db, 20);
  const double off = settled_db(
      run_loop(rig(50.0, {0.0, c.k2_rel, 0.0, 1.0}, c.m, false), true, passive, 2.0).att_db, 5);
  const double k2 = s.controller.k2, we = 2.0 * std::numbers::pi * 50.0;
  const double ds = (h.learned.stiffness - f.learned.stiffness) / k2;
  const double db = we * (h.learned.beta - f.learned.beta) / k2;
  std::printf(
      "%s: tuner off %.2f dB; HLS 40 dB %.1f s, 60 dB %.1f s, last 4 s %.2f dB (%ld updates); "
      "float 40 dB %.1f s, 60 dB %.1f s, last 4 s %.2f dB (%ld updates); learned at fe: HLS "
      "%.3f N/m %.5f Ns/m, float %.3f N/m %.5f Ns/m (difference %.1e, %.1e k2); attenuation "
      "difference %.4f dB\n",
      c.name, off, h40, h60, hfin, h.updates, f40, f60, ffin, f.updates, h.learned.stiffness,
      h.learned.beta, f.learned.stiffness, f.learned.beta, ds, db, hfin - ffin);
  EXPECT_LT(off, 25.0);  // the tuner has work to do
  EXPECT_NEAR(hfin, ffin, 0.1);
  // Measured 65.2-72.5 dB (60.4-63.9 with the gate's c_m^2 in the shrink
  // as well, tuner_shrink_sigmas). HLS and float give the same figure.
  EXPECT_GE(hfin, 63.0);
  EXPECT_NEAR(h40, f40, kBlockS + 1e-9);
  EXPECT_NEAR(h60, f60, kBlockS + 1e-9);
  EXPECT_GT(h.updates, 0);
  EXPECT_NEAR(static_cast<double>(h.updates), static_cast<double>(f.updates), 1.0);
  EXPECT_LT(std::abs(ds), 1e-6);
  EXPECT_LT(std::abs(db), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(
    Plants, HlsTunerCore,
    ::testing::Values(Case{"k2 +1 % relative", 0.01, Measurement::Relative},
                      Case{"k2 +3 % relative", 0.03, Measurement::Relative},
                      Case{"k2 +1 % absolute", 0.01, Measurement::Absolute},
                      Case{"k2 +3 % absolute", 0.03, Measurement::Absolute}),
    [](const ::testing::TestParamInfo<Case>& i) {
      return std::string(i.param.m == Measurement::Relative ? "Relative" : "Absolute") + "K2Plus" +
             std::to_string(static_cast<int>(std::lround(i.param.k2_rel * 100)));
    });

// Frequency steps with a learned table (the float's
// Tuner.LearnedTableMakesFrequencyStepsQuick): k2 +3 %, 50 -> 47 -> 53 Hz
// twice, 10 s each; the first pass learns each frequency (bins, the
// interpolation, the slew across an fe step), the second starts from the
// table (47 and 53 Hz on the first pass from the fill, the 50 Hz bin). Per
// segment the HLS core's time to 40 dB within one block of the float's and
// its residual over the last 2 s within 1.2e-5 of the passive amplitude of
// the float's (0.1 dB at 60 dB: deeper, where a look near the noise gate
// may pass in one model and not the other, a fixed dB margin would ask
// ever less of the residual). Measured: the same blocks, 0.8-1.8 s first
// pass and 0.8-1.0 s second, 65.4-82.4 dB, residuals within 6.4e-6 (0.62 dB
// at 82 dB).
TEST(HlsTunerCoreSteps, LearnedTableMakesFrequencyStepsQuickAsInTheFloat) {
  const double seq[6] = {50.0, 47.0, 53.0, 50.0, 47.0, 53.0};
  LoopSetup s = rig(50.0, {0.0, 0.03, 0.0, 1.0}, Measurement::Relative);
  s.fe_of_t = [&](double t) { return seq[std::min(5, static_cast<int>(t / 10.0))]; };
  double passive[3];
  for (int i = 0; i < 3; ++i) passive[i] = passive_amplitude(s, seq[i]);
  double t40[2][6], fin[2][6];
  for (int hls = 0; hls < 2; ++hls) {
    std::unique_ptr<ControllerPort> port;
    if (hls)
      port = std::make_unique<atmd_hls::HlsControllerPort>(s.controller);
    else
      port = std::make_unique<FloatControllerPort>(s.controller);
    ClosedLoop loop(s, std::move(port));
    const long per_block = std::lround(kBlockS / s.controller.Ts);
    for (int seg = 0; seg < 6; ++seg) {
      std::vector<double> att;
      for (int b = 0; b < 50; ++b) {
        SineFit f;
        for (long k = 0; k < per_block; ++k) {
          const LoopSample& x = loop.step();
          f.add(x.phase, x.a1);
        }
        att.push_back(20.0 * std::log10(passive[seg % 3] / std::abs(f.amplitude())));
      }
      t40[hls][seg] = first_time_at(att, 40.0);
      fin[hls][seg] = settled_db(att, 10);
    }
  }
  for (int seg = 0; seg < 6; ++seg) {
    std::printf(
        "%s pass, %.0f Hz: 40 dB after HLS %.1f s, float %.1f s; last 2 s HLS %.2f dB, "
        "float %.2f dB\n",
        seg < 3 ? "first" : "second", seq[seg], t40[1][seg], t40[0][seg], fin[1][seg], fin[0][seg]);
    EXPECT_NEAR(t40[1][seg], t40[0][seg], kBlockS + 1e-9) << seg;
    EXPECT_NEAR(std::pow(10.0, -fin[1][seg] / 20.0), std::pow(10.0, -fin[0][seg] / 20.0), 1.2e-5)
        << seg;
    EXPECT_GE(fin[1][seg], 57.0) << seg;
    if (seg >= 3) {
      EXPECT_LE(t40[1][seg], 1.2) << seg;
    }
  }
}

// The Fig. 20 sweep on a k2 +3 % rig (the float's Tuner.LearnsAheadOfAFig20Sweep),
// twice, with the HLS core against the float controller: the cold and the
// learned sweep's minimum, and per sweep and 0.5 Hz band over 45.5-54.5 Hz
// the smallest attenuation within 0.3 dB of the float's (the fixed point's
// budget). Measured: the same minima as the float to 0.1 dB (cold 53.5 /
// 59.1 dB relative / absolute, learned 50.0 / 55.2 dB), the bands within
// 0.03 / 0.13 dB.
TEST(HlsTunerCoreSweep, LearnsAheadOfAFig20SweepAsTheFloat) {
  const PortFactory hls_port = [](const ControllerConfig& c) -> std::unique_ptr<ControllerPort> {
    return std::make_unique<atmd_hls::HlsControllerPort>(c);
  };
  for (Measurement m : {Measurement::Relative, Measurement::Absolute}) {
    const LoopSetup s = rig(50.0, {0.0, 0.03, 0.0, 1.0}, m);
    const std::vector<SweepBlock> h = sweep_blocks(s, 2, hls_port),
                                  f = sweep_blocks(s, 2, float_port);
    ASSERT_EQ(h.size(), f.size());
    // Per sweep and 0.5 Hz band, the smallest block attenuation of either.
    double worst = 0.0, at_fe = 0.0;
    int at_sweep = 0;
    for (int sw = 0; sw < 2; ++sw)
      for (double lo = 45.5; lo < 54.5 - 1e-9; lo += 0.5) {
        const double d = std::abs(sweep_min(h, sw, lo, lo + 0.5) - sweep_min(f, sw, lo, lo + 0.5));
        if (d > worst) {
          worst = d;
          at_fe = lo;
          at_sweep = sw;
        }
      }
    const double cold = sweep_min(h, 0, 46.5, 54.5), learned = sweep_min(h, 1, 45.5, 54.5);
    std::printf(
        "Fig. 20 sweep, k2 +3 %%, %s: HLS core cold %.1f dB over 46.5-54.5 Hz (float %.1f), "
        "learned %.1f dB over 45.5-54.5 (float %.1f); 0.5 Hz band minima at most %.2f dB from "
        "the float's (sweep %d, %.1f Hz)\n",
        m == Measurement::Relative ? "relative" : "absolute", cold, sweep_min(f, 0, 46.5, 54.5),
        learned, sweep_min(f, 1, 45.5, 54.5), worst, at_sweep, at_fe);
    EXPECT_LE(worst, 0.3);
    EXPECT_GE(cold, m == Measurement::Relative ? 50.0 : 55.0);
    EXPECT_GE(learned, m == Measurement::Relative ? 47.0 : 52.0);
  }
}

std::vector<atmd_hls::TunerBinT<F> > save(const atmd_hls::HlsControllerPort& p) {
  std::vector<atmd_hls::TunerBinT<F> > t(static_cast<size_t>(p.state().tuner.bins()));
  EXPECT_TRUE(atmd_hls::core_tuner_save(p.state(), t.data(), static_cast<int>(t.size())));
  return t;
}

// Freeze from the start: no update and the detuned attenuation; released,
// the approach the float controller makes under the same freeze and
// release (to within a block). Then the table saved, reset to design (all
// zero), a wrong-sized load refused, and restored: 60 dB from the restored
// table far sooner than learning took, no update needed, and the table kept
// over a core reset (RESTART).
TEST(HlsTunerCoreApi, FreezeResetToDesignAndSaveRestore) {
  const LoopSetup s = rig(50.0, {0.0, 0.01, 0.0, 1.0}, Measurement::Relative);
  const double passive = passive_amplitude(s, 50.0);
  long frozen_updates[2] = {-1, -1};
  bool released[2] = {false, false};
  std::vector<atmd_hls::TunerBinT<F> > saved;
  LoopRun r[2];
  for (int hls = 0; hls < 2; ++hls)
    r[hls] = run_loop(s, hls != 0, passive, 12.0,
                      [&](atmd_hls::HlsControllerPort* hp, Controller* fc, const LoopSample& x) {
                        if (x.t == 0.0) {
                          if (hp) atmd_hls::core_tuner_freeze(hp->state(), true);
                          if (fc) fc->tuner().set_frozen(true);
                        }
                        if (!released[hls] && x.t >= 3.0) {
                          if (hp) {
                            frozen_updates[hls] = static_cast<long>(hp->state().tuner.updates());
                            EXPECT_TRUE(hp->state().tuner.frozen());
                            atmd_hls::core_tuner_freeze(hp->state(), false);
                          } else {
                            frozen_updates[hls] = fc->tuner().updates();
                            fc->tuner().set_frozen(false);
                          }
                          released[hls] = true;
                        }
                        if (hp) saved = save(*hp);
                      });
  double t40[2], t60[2];
  for (int hls = 0; hls < 2; ++hls) {
    EXPECT_EQ(frozen_updates[hls], 0);
    for (size_t i = 5; i < 15; ++i) EXPECT_LT(r[hls].att_db[i], 20.0) << "block " << i;
    const std::vector<double> tail(r[hls].att_db.begin() + 15, r[hls].att_db.end());
    t40[hls] = first_time_at(tail, 40.0);
    t60[hls] = first_time_at(tail, 60.0);
  }
  std::printf(
      "frozen 3 s, then released: HLS 40 dB %.1f s, 60 dB %.1f s, last 2 s %.2f dB; float %.1f "
      "s, %.1f s, %.2f dB\n",
      t40[1], t60[1], settled_db(r[1].att_db, 10), t40[0], t60[0], settled_db(r[0].att_db, 10));
  EXPECT_NEAR(t40[1], t40[0], kBlockS + 1e-9);
  EXPECT_NEAR(t60[1], t60[0], kBlockS + 1e-9);
  EXPECT_LE(t40[1], 2.2);
  EXPECT_GE(settled_db(r[1].att_db, 10), 60.0);
  const double t_learn = t60[1];
  // k2 +1 % learned: about -0.01 k2 near 50 Hz, in gamma_n units.
  atmd_hls::HlsControllerPort probe(s.controller);
  const double k2_n = probe.state().cfg.k2_n.to_double();
  double learned = 0.0;
  for (const auto& b : saved) learned = std::min(learned, b.stiffness.to_double());
  std::printf("learned %.5f gamma_n (k2_n %.4f: %.3f %% of k2)\n", learned, k2_n,
              100.0 * learned / k2_n);
  EXPECT_NEAR(learned / k2_n, -0.01, 0.001);

  // Reset to design: the table zero, the next set the design's.
  atmd_hls::core_tuner_load(probe.state(), saved.data(), static_cast<int>(saved.size()));
  EXPECT_NE(atmd_raw(probe.state().tuner.correction_at(F::freq_t(50.0)).stiffness), 0);
  atmd_hls::core_tuner_reset_to_design(probe.state());
  for (const auto& b : save(probe)) {
    EXPECT_EQ(atmd_raw(b.stiffness), 0);
    EXPECT_EQ(atmd_raw(b.beta), 0);
  }
  // A wrong size is refused and changes nothing.
  EXPECT_FALSE(
      atmd_hls::core_tuner_load(probe.state(), saved.data(), static_cast<int>(saved.size()) - 1));
  EXPECT_EQ(atmd_raw(probe.state().tuner.correction_at(F::freq_t(50.0)).stiffness), 0);

  // Restored: the loop's own transient only, no learning needed.
  long updates_after_restart = -1;
  const LoopRun restored = run_loop(
      s, true, passive, 6.0, [&](atmd_hls::HlsControllerPort* p, Controller*, const LoopSample& x) {
        if (x.t == 0.0) {
          EXPECT_TRUE(
              atmd_hls::core_tuner_load(p->state(), saved.data(), static_cast<int>(saved.size())));
        }
        if (std::abs(x.t - 2.0) < 1e-9) {
          p->reset();  // RESTART: the table survives
          const auto now = save(*p);
          ASSERT_EQ(now.size(), saved.size());
          for (size_t i = 0; i < now.size(); ++i) {
            EXPECT_EQ(atmd_raw(now[i].stiffness), atmd_raw(saved[i].stiffness)) << i;
            EXPECT_EQ(atmd_raw(now[i].beta), atmd_raw(saved[i].beta)) << i;
          }
          updates_after_restart = static_cast<long>(p->state().tuner.updates());
        }
      });
  const double t_restored = first_time_at(restored.att_db, 60.0);
  std::printf("60 dB after %.1f s learning (after release), %.1f s from the restored table\n",
              t_learn, t_restored);
  // Measured 1.4 s, the loop's own engaging transient (the float's test:
  // 1.6 s; learning from the design there: 3.8 s). The learning it is
  // compared with here starts from an engaged loop after the release, so
  // needs no engaging: 2.0 s.
  EXPECT_LE(t_restored, 1.8);
  EXPECT_LT(t_restored, t_learn - kBlockS);
  EXPECT_EQ(updates_after_restart, 0);
  EXPECT_GE(settled_db(restored.att_db, 10), 60.0);
}

// Tuner off: the slewed correction is zero and every set the design's; with
// the tuner on but nothing learned, the first sets are the design's too.
TEST(HlsTunerCoreApi, TunerOffLeavesTheDesignSets) {
  LoopSetup s;
  s.controller.tuner_enable = false;
  atmd_hls::HlsControllerPort off(s.controller);
  s.controller.tuner_enable = true;
  atmd_hls::HlsControllerPort on(s.controller);
  const auto& a = off.state().pending;
  const auto& b = on.state().pending;
  EXPECT_EQ(atmd_raw(a.gains.g_p), atmd_raw(b.gains.g_p));
  EXPECT_EQ(atmd_raw(a.gains.g_v), atmd_raw(b.gains.g_v));
  EXPECT_EQ(atmd_raw(a.gains.beta_n), atmd_raw(b.gains.beta_n));
  EXPECT_FALSE(off.state().cfg.tuner.enable);
  EXPECT_TRUE(on.state().cfg.tuner.enable);
  EXPECT_EQ(atmd_raw(off.state().applied.stiffness), 0);
  EXPECT_EQ(atmd_raw(off.state().applied.beta), 0);
}

// The RTL core has the tuner: a tuner-on vector file is taken and reads
// back the configuration it was written with (tuner_enable kept).
TEST(HlsTunerCoreApi, RtlVectorsTakeATunerOnConfiguration) {
  atmd_hls::VectorSet v = atmd_hls::generate_vectors("smoke", 1, 200);
  v.configs[0].tuner_enable = true;
  const atmd_hls::VectorSet back = atmd_hls::parse_vectors(atmd_hls::format_vectors(v), "on");
  ASSERT_EQ(back.configs.size(), v.configs.size());
  EXPECT_TRUE(back.configs[0].tuner_enable);
  LoopSetup s;
  s.controller.tuner_enable = true;
  EXPECT_NO_THROW(atmd_hls::rtl_config_words(atmd_hls::pack_config<F>(s.controller)));
}

}  // namespace
}  // namespace atmd
