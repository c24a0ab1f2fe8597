// SPDX-License-Identifier: Apache-2.0
// The RTL self-tuner (rtl/atmd_tuner.sv) against the HLS one (hls/tuner.hpp,
// TunerT), step by step, bit for bit: every step's result, the counters,
// the last error and noise, the correction at the next sample's frequency,
// and the whole table at the end. Stimuli: the tuner inputs of closed-loop
// runs of the HLS core with its tuner on (rig k2 +1 % and +3 %, relative
// and absolute, and a frequency-step run 50 -> 47 -> 53 Hz), and random
// inputs with freeze, reset, table load and save and reconfiguration in
// the middle. Every step, plus the correction after it, within the control
// period's 800 clocks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include "Vatmd_tuner.h"
#include "analysis/robustness.hpp"
#include "host/hls_controller_port.hpp"
#include "host/tuner_config.hpp"
#include "sim/closed_loop.hpp"
#include "tuner.hpp"
#include "verilated.h"
#include "verilator_harness.hpp"

namespace {

using atmd_tb::bits;
using atmd_tb::sext;
typedef atmd_hls::DefaultFormats F;
typedef atmd_hls::TunerConfig Cfg;
typedef atmd_hls::TunerSampleT<F> Sample;
typedef F::slow_t S;
typedef F::freq_t Fq;

constexpr long kPeriodClocks = 800;  // 40 MHz, 20 us
// The block's worst case (doc/rtl.md): a step that refreshes the rate, ends
// a period and a block and runs the longest look (the clamped update), 132
// clocks before the look's program and 621 in it; the correction after it
// 34. With the clock from done_o back to idle: 788 < 800.
constexpr long kStepClocksMax = 753, kCorrClocksMax = 34;

// The Verilated block with its own context (the default one dangles
// across tests), and the TunerT interface on it.
class RtlTuner {
 public:
  RtlTuner()
      : ctx_(std::make_unique<VerilatedContext>()), m_(std::make_unique<Vatmd_tuner>(ctx_.get())) {
    Vatmd_tuner& m = *m_;
    m.configure_i = m.freeze_i = m.unfreeze_i = m.reset_to_design_i = 0;
    m.step_i = m.tab_we_i = m.tab_re_i = 0;
    m.corr_fe_i = 0;
    atmd_tb::pulse_reset(m);
    clock();
  }
  Vatmd_tuner& m() { return *m_; }
  void clock() {
    atmd_tb::clock(*m_);
    ++clocks_;
  }
  long clocks() const { return clocks_; }
  // Until idle; false if that takes more than `limit` clocks.
  bool wait_idle(long limit) {
    for (long k = 0; k < limit; ++k) {
      if (!m_->busy_o) return true;
      clock();
    }
    return !m_->busy_o;
  }
  void set_config(const Cfg& c) {
    Vatmd_tuner& m = *m_;
    m.cfg_enable_i = c.enable;
    m.cfg_relative_i = c.relative;
    m.cfg_phase_rate_i = bits(c.phase_rate);
    m.cfg_fs_hz_i = bits(c.fs_hz);
    m.cfg_window_lo_i = bits(c.window_lo) & kMask40;
    m.cfg_window_hi_i = bits(c.window_hi) & kMask40;
    m.cfg_window_edge_tol_i = bits(c.window_edge_tol) & kMask40;
    m.cfg_quarter_bin_i = bits(c.quarter_bin) & kMask40;
    m.cfg_inv_bin_i = bits(c.inv_bin);
    m.cfg_bins_i = c.bins;
    m.cfg_periods_i = c.periods;
    m.cfg_max_periods_i = c.max_periods;
    m.cfg_settle_periods_i = c.settle_periods;
    m.cfg_holdoff_samples_i = c.holdoff_samples;
    m.cfg_step_i = bits(c.step);
    m.cfg_noise_c2_i = bits(c.noise_c2);
    m.cfg_shrink_ratio_i = bits(c.shrink_ratio);
    m.cfg_max_step_i = bits(c.max_step);
    m.cfg_max_s_i = bits(c.max_s);
    m.cfg_max_b_i = bits(c.max_b);
    m.cfg_reflex_beta_i = bits(c.reflex_beta);
    m.cfg_growth_i = static_cast<uint32_t>(bits(c.growth));
    m.cfg_k2_n_i = bits(c.k2_n);
    m.cfg_m2_n_i = bits(c.m2_n);
    m.cfg_c2_n_i = bits(c.c2_n);
  }
  // One control strobe on an idle block.
  enum Strobe { kConfigure, kFreeze, kUnfreeze, kResetToDesign };
  void strobe(Strobe which) {
    EXPECT_TRUE(wait_idle(2000));
    sig(which) = 1;
    clock();
    sig(which) = 0;
  }
  void configure(const Cfg& c) {
    set_config(c);
    strobe(kConfigure);
  }
  // One step: its result, and the clocks from step_i to done_o.
  bool step(const Sample& s, long* clocks) {
    Vatmd_tuner& m = *m_;
    EXPECT_TRUE(wait_idle(2000));
    m.table_a_i = bits(s.table_a) & kMask48;
    m.absorber_a_i = bits(s.absorber_a) & kMask48;
    m.fe_i = bits(s.fe) & kMask40;
    m.engaged_i = s.engaged;
    m.limited_i = s.limited;
    m.beta_clamped_i = s.beta_clamped;
    m.step_i = 1;
    clock();
    m.step_i = 0;
    long n = 1;
    while (!m.done_o && n < 4 * kPeriodClocks) {
      clock();
      ++n;
    }
    EXPECT_TRUE(m.done_o);
    const bool updated = m.updated_o;
    clock();  // done_o -> idle
    *clocks = n;
    return updated;
  }
  // correction_at(fe): the clocks until valid (0 if it already was).
  atmd_hls::TunerBinT<F> correction(const Fq& fe, long* clocks) {
    Vatmd_tuner& m = *m_;
    m.corr_fe_i = bits(fe) & kMask40;
    m.eval();
    long n = 0;
    while (!m.corr_valid_o && n < 4 * kPeriodClocks) {
      clock();
      ++n;
    }
    EXPECT_TRUE(m.corr_valid_o);
    *clocks = n;
    atmd_hls::TunerBinT<F> b;
    b.stiffness = atmd_from_raw<S>(static_cast<int64_t>(m.corr_stiff_o));
    b.beta = atmd_from_raw<S>(static_cast<int64_t>(m.corr_beta_o));
    return b;
  }
  atmd_hls::TunerBinT<F> read_bin(int i) {
    Vatmd_tuner& m = *m_;
    EXPECT_TRUE(wait_idle(2000));
    m.tab_bin_i = static_cast<uint16_t>(i);
    m.tab_re_i = 1;
    clock();
    m.tab_re_i = 0;
    int n = 0;
    while (!m.tab_ack_o && n < 10) {
      clock();
      ++n;
    }
    EXPECT_TRUE(m.tab_ack_o);
    atmd_hls::TunerBinT<F> b;
    b.stiffness = atmd_from_raw<S>(static_cast<int64_t>(m.tab_stiff_o));
    b.beta = atmd_from_raw<S>(static_cast<int64_t>(m.tab_beta_o));
    return b;
  }
  void write_bin(int i, const atmd_hls::TunerBinT<F>& b) {
    Vatmd_tuner& m = *m_;
    EXPECT_TRUE(wait_idle(2000));
    m.tab_bin_i = static_cast<uint16_t>(i);
    m.tab_stiff_i = bits(b.stiffness);
    m.tab_beta_i = bits(b.beta);
    m.tab_we_i = 1;
    clock();
    m.tab_we_i = 0;
  }

 private:
  CData& sig(Strobe which) {
    switch (which) {
      case kConfigure:
        return m_->configure_i;
      case kFreeze:
        return m_->freeze_i;
      case kUnfreeze:
        return m_->unfreeze_i;
      default:
        return m_->reset_to_design_i;
    }
  }
  static constexpr uint64_t kMask40 = (uint64_t(1) << 40) - 1, kMask48 = (uint64_t(1) << 48) - 1;
  std::unique_ptr<VerilatedContext> ctx_;
  std::unique_ptr<Vatmd_tuner> m_;
  long clocks_ = 0;
};

// What a comparison saw.
struct Figures {
  long steps = 0, mismatches = 0;
  long max_step_clocks = 0, max_total_clocks = 0;  // a step; a step and its correction
  long max_corr_clocks = 0;
  long looks = 0, updates = 0, reflexes = 0;
  long step_clamps = 0;  // updates whose step was clamped to max_step
  long no_shrink = 0;    // looks whose shrink was zero (too noisy: no update)
};

// The two side by side: every output after every operation.
class Pair {
 public:
  Pair() { ht_ = std::make_unique<atmd_hls::Tuner>(); }
  atmd_hls::Tuner& hls() { return *ht_; }
  RtlTuner& rtl() { return rt_; }
  Figures& fig() { return f_; }

  void configure(const Cfg& c) {
    cfg_ = c;
    ht_->configure(c);
    rt_.configure(c);
    compare_status("configure");
  }
  void freeze(bool on) {
    ht_->set_frozen(on);
    rt_.strobe(on ? RtlTuner::kFreeze : RtlTuner::kUnfreeze);
    compare_status("freeze");
  }
  void reset_to_design() {
    ht_->reset_to_design();
    rt_.strobe(RtlTuner::kResetToDesign);
    compare_status("reset_to_design");
  }
  // A whole-table load (the RTL a bin at a time).
  void load(const std::vector<atmd_hls::TunerBinT<F> >& t) {
    ASSERT_TRUE(ht_->load_table(t.data(), static_cast<int>(t.size())));
    for (size_t i = 0; i < t.size(); ++i) rt_.write_bin(static_cast<int>(i), t[i]);
    compare_table("load");
  }
  // One step, then the correction at next_fe (what the core asks before the next step).
  void step(const Sample& s, const Fq& next_fe) {
    const uint32_t looks = ht_->looks();
    const bool uh = ht_->step(s);
    if (ht_->looks() != looks) {
      const atmd_hls::Tuner::Debug& d = ht_->debug();
      if (d.shrink == 0) ++f_.no_shrink;
      if (uh && S(S(cfg_.step * d.shrink) * d.magnitude) > cfg_.max_step) ++f_.step_clamps;
    }
    long step_clocks = 0, corr_clocks = 0;
    const bool ur = rt_.step(s, &step_clocks);
    const atmd_hls::TunerBinT<F> ch = ht_->correction_at(next_fe);
    const atmd_hls::TunerBinT<F> cr = rt_.correction(next_fe, &corr_clocks);
    ++f_.steps;
    f_.max_step_clocks = std::max(f_.max_step_clocks, step_clocks);
    f_.max_total_clocks = std::max(f_.max_total_clocks, step_clocks + corr_clocks);
    f_.max_corr_clocks = std::max(f_.max_corr_clocks, corr_clocks);
    bool bad = uh != ur || atmd_raw(ch.stiffness) != atmd_raw(cr.stiffness) ||
               atmd_raw(ch.beta) != atmd_raw(cr.beta);
    if (bad) report(bad, "step");
    compare_status("step");
  }
  void compare_status(const char* what) {
    atmd_hls::Tuner& h = *ht_;
    Vatmd_tuner& m = rt_.m();
    const bool bad =
        m.updates_o != h.updates() || m.reflexes_o != h.reflexes() || m.looks_o != h.looks() ||
        static_cast<int64_t>(m.last_error_re_o) != atmd_raw(h.last_error().re) ||
        static_cast<int64_t>(m.last_error_im_o) != atmd_raw(h.last_error().im) ||
        static_cast<int64_t>(m.last_noise_o) != atmd_raw(h.last_noise()) ||
        static_cast<bool>(m.frozen_o) != h.frozen() || static_cast<int>(m.bins_o) != h.bins();
    if (bad) report(bad, what);
    f_.looks = h.looks();
    f_.updates = h.updates();
    f_.reflexes = h.reflexes();
  }
  void compare_table(const char* what) {
    for (int i = 0; i < ht_->bins(); ++i) {
      const atmd_hls::TunerBinT<F> a = ht_->bin(i), b = rt_.read_bin(i);
      if (atmd_raw(a.stiffness) != atmd_raw(b.stiffness) || atmd_raw(a.beta) != atmd_raw(b.beta)) {
        report(true, what);
        if (f_.mismatches < 20)
          std::printf("  bin %d: hls %lld %lld, rtl %lld %lld\n", i,
                      static_cast<long long>(atmd_raw(a.stiffness)),
                      static_cast<long long>(atmd_raw(a.beta)),
                      static_cast<long long>(atmd_raw(b.stiffness)),
                      static_cast<long long>(atmd_raw(b.beta)));
      }
    }
  }

 private:
  void report(bool bad, const char* what) {
    if (!bad) return;
    ++f_.mismatches;
    if (f_.mismatches <= 10) {
      atmd_hls::Tuner& h = *ht_;
      Vatmd_tuner& m = rt_.m();
      ADD_FAILURE() << what << " mismatch at step " << f_.steps << ": updates " << m.updates_o
                    << "/" << h.updates() << " reflexes " << m.reflexes_o << "/" << h.reflexes()
                    << " looks " << m.looks_o << "/" << h.looks() << " error re "
                    << static_cast<int64_t>(m.last_error_re_o) << "/" << atmd_raw(h.last_error().re)
                    << " im " << static_cast<int64_t>(m.last_error_im_o) << "/"
                    << atmd_raw(h.last_error().im) << " noise "
                    << static_cast<int64_t>(m.last_noise_o) << "/" << atmd_raw(h.last_noise())
                    << " corr " << static_cast<int64_t>(m.corr_stiff_o) << " "
                    << static_cast<int64_t>(m.corr_beta_o);
    }
  }
  std::unique_ptr<atmd_hls::Tuner> ht_;
  Cfg cfg_{};
  RtlTuner rt_;
  Figures f_;
};

// ---------------------------------------------------------------------------
// Replays of the HLS core's closed loop
// ---------------------------------------------------------------------------

atmd::LoopSetup rig(const atmd::PlantPerturbation& p, atmd::Measurement m) {
  atmd::LoopSetup s;
  s.controller.beta_poly = {-7.0, -0.3};  // the nominal characterization (tests/tuner_test.cpp)
  s.controller.measurement = m;
  s.controller.tuner_enable = true;
  s.rig = atmd::perturbed(s.rig, p);
  s.fe_of_t = [](double) { return 50.0; };
  s.start_steady = true;
  return s;
}

struct Recording {
  Cfg cfg;
  std::vector<Sample> samples;
  uint32_t core_updates = 0;  // the core's own tuner at the end
  std::vector<atmd_hls::TunerBinT<F> > core_table;
};

// The tuner's inputs, one per step() the core's tuner made.
Recording record(const atmd::LoopSetup& s, double seconds) {
  auto port = std::make_unique<atmd_hls::HlsControllerPort>(s.controller);
  atmd_hls::HlsControllerPort* hp = port.get();
  Recording r;
  r.cfg = hp->state().cfg.tuner;
  atmd::ClosedLoop loop(s, std::move(port));
  const long n = std::lround(seconds / s.controller.Ts);
  r.samples.reserve(static_cast<size_t>(n));
  long steps = hp->state().tuner.debug().steps;
  for (long k = 0; k < n; ++k) {
    loop.step();
    const atmd_hls::Tuner& t = hp->state().tuner;
    if (t.debug().steps != steps) {
      EXPECT_EQ(t.debug().steps, steps + 1);
      steps = t.debug().steps;
      r.samples.push_back(t.debug().last_input);
    }
  }
  r.core_updates = hp->state().tuner.updates();
  r.core_table.resize(static_cast<size_t>(hp->state().tuner.bins()));
  for (int i = 0; i < hp->state().tuner.bins(); ++i)
    r.core_table[static_cast<size_t>(i)] = hp->state().tuner.bin(i);
  return r;
}

Figures replay(const Recording& r) {
  Pair p;
  p.configure(r.cfg);
  for (size_t k = 0; k < r.samples.size(); ++k)
    p.step(r.samples[k], k + 1 < r.samples.size() ? r.samples[k + 1].fe : r.samples[k].fe);
  p.compare_table("end");
  // The replayed HLS tuner is the core's (the recording is complete).
  EXPECT_EQ(p.hls().updates(), r.core_updates);
  for (size_t i = 0; i < r.core_table.size(); ++i)
    EXPECT_EQ(atmd_raw(p.hls().bin(static_cast<int>(i)).stiffness),
              atmd_raw(r.core_table[i].stiffness));
  return p.fig();
}

// Every step within the stated worst case, and with its correction within the period.
void expect_within_budget(const Figures& f) {
  EXPECT_LE(f.max_step_clocks, kStepClocksMax);
  EXPECT_LE(f.max_corr_clocks, kCorrClocksMax);
  EXPECT_LT(f.max_total_clocks + 1, kPeriodClocks);
}

void print(const char* name, const Figures& f) {
  std::printf(
      "%s: %ld steps, %ld mismatches; looks %ld, updates %ld, reflexes %ld; clocks per step "
      "<= %ld, with the correction <= %ld; %ld looks without a shrink, %ld steps clamped\n",
      name, f.steps, f.mismatches, f.looks, f.updates, f.reflexes, f.max_step_clocks,
      f.max_total_clocks, f.no_shrink, f.step_clamps);
}

struct Case {
  const char* name;
  double k2_rel;
  atmd::Measurement m;
};

class RtlTunerReplay : public ::testing::TestWithParam<Case> {};

TEST_P(RtlTunerReplay, MatchesHlsEveryStep) {
  const Case c = GetParam();
  const Recording r = record(rig({0.0, c.k2_rel, 0.0, 1.0}, c.m), 3.0);
  const Figures f = replay(r);
  print(c.name, f);
  EXPECT_EQ(f.mismatches, 0);
  EXPECT_GE(f.looks, 5);
  EXPECT_GE(f.updates, 3);
  expect_within_budget(f);
}

INSTANTIATE_TEST_SUITE_P(
    Plants, RtlTunerReplay,
    ::testing::Values(Case{"k2 +1 % relative", 0.01, atmd::Measurement::Relative},
                      Case{"k2 +3 % relative", 0.03, atmd::Measurement::Relative},
                      Case{"k2 +1 % absolute", 0.01, atmd::Measurement::Absolute},
                      Case{"k2 +3 % absolute", 0.03, atmd::Measurement::Absolute}),
    [](const ::testing::TestParamInfo<Case>& i) {
      return std::string(i.param.m == atmd::Measurement::Relative ? "Relative" : "Absolute") +
             "K2Plus" + std::to_string(static_cast<int>(std::lround(i.param.k2_rel * 100)));
    });

// 50 -> 47 -> 53 Hz, 2.5 s each, k2 +3 %: bins learned at three frequencies,
// the lock-in restarted across each step.
TEST(RtlTunerReplaySteps, FrequencySteps) {
  atmd::LoopSetup s = rig({0.0, 0.03, 0.0, 1.0}, atmd::Measurement::Relative);
  const double seq[3] = {50.0, 47.0, 53.0};
  s.fe_of_t = [seq](double t) { return seq[std::min(2, static_cast<int>(t / 2.5))]; };
  const Recording r = record(s, 7.5);
  const Figures f = replay(r);
  print("50 -> 47 -> 53 Hz", f);
  EXPECT_EQ(f.mismatches, 0);
  EXPECT_GE(f.looks, 10);
  EXPECT_GE(f.updates, 5);
  expect_within_budget(f);
}

// ---------------------------------------------------------------------------
// Random and adversarial stimuli
// ---------------------------------------------------------------------------

// A tuner configuration on a 2 kHz sample rate (40 samples a period at 50
// Hz), so that short lock-ins look, update and react within few steps; its
// phase rate Ts 2^48 is past UQ34.30 and saturates (the top bit set: the
// multiplier's unsigned correction). Or at 20 kHz (400 samples a period),
// the rate in range, still with its top bit.
Cfg fast_config(std::mt19937_64& rng, bool relative, int bins) {
  atmd::LoopSetup s = rig({0.0, 0.01, 0.0, 1.0},
                          relative ? atmd::Measurement::Relative : atmd::Measurement::Absolute);
  atmd_hls::HlsControllerPort p(s.controller);
  Cfg c = p.state().cfg.tuner;
  c.enable = true;
  const double fs = (rng() % 3 == 0) ? 20000.0 : 2000.0;
  c.fs_hz = S(fs);
  c.phase_rate = atmd_hls::TunerFormats::phase_rate_t(std::ldexp(1.0, 48) / fs);
  c.bins = static_cast<uint16_t>(bins);
  c.periods = static_cast<uint16_t>(2 + rng() % 3);
  c.max_periods = static_cast<uint16_t>(c.periods * (4 + rng() % 8));
  c.settle_periods = static_cast<uint16_t>(rng() % 3);
  c.holdoff_samples = static_cast<uint32_t>(rng() % 400);
  c.growth = atmd_hls::TunerFormats::growth_t(1.2 + 0.5 * static_cast<double>(rng() % 100) / 100.0);
  c.step = S(0.5 + 0.5 * static_cast<double>(rng() % 100) / 100.0);
  return c;
}

// a with its low 20 bits replaced so that a c = 2^19 mod 2^20: the lock-in
// product a c (Q6.67 to Q17.47, 20 bits dropped) is then exactly half an
// LSB above an acc_t value, the case a wrong rounding differs on.
int64_t with_tie(int64_t a, int64_t c) {
  if ((c & 1) == 0) return a;
  const uint64_t m = (uint64_t(1) << 20) - 1, uc = static_cast<uint64_t>(c);
  uint64_t inv = uc;  // Newton's inverse of an odd c modulo 2^20
  for (int i = 0; i < 5; ++i) inv *= 2 - uc * inv;
  const uint64_t x = ((uint64_t(1) << 19) * inv) & m;
  return static_cast<int64_t>((static_cast<uint64_t>(a) & ~m) | x);
}

TEST(RtlTunerRandom, MatchesHlsUnderAdversarialStimuli) {
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Pair p;
  int bins = 21;
  bool relative = true;
  Cfg cfg = fast_config(rng, relative, bins);
  p.configure(cfg);
  const double lo = cfg.window_lo.to_double(), hi = cfg.window_hi.to_double();
  double fe = 50.0, phase = 0.0, a1 = 0.3, a2 = 0.05, ph2 = 0.7, noise = 1e-3, growth = 1.0;
  bool engaged = true;
  long events = 0, ties = 0, frozen_until = -1;
  const long n = 250000;
  for (long k = 0; k < n; ++k) {
    // Rare events: the host API and the configuration.
    if (frozen_until == k) p.freeze(false);
    if (k % 997 == 996) {
      ++events;
      switch (rng() % 7) {
        case 0:
          p.freeze(true);
          frozen_until = k + 300;
          break;
        case 1:
          p.freeze(false);
          break;
        case 2:
          p.reset_to_design();
          break;
        case 3: {  // a load, some entries past the bounds
          std::vector<atmd_hls::TunerBinT<F> > t(static_cast<size_t>(p.hls().bins()));
          for (auto& b : t) {
            b.stiffness = S(cfg.max_s.to_double() * 1.5 * (2.0 * u01(rng) - 1.0));
            b.beta = S(cfg.max_b.to_double() * 1.5 * (2.0 * u01(rng) - 1.0));
          }
          p.load(t);
          break;
        }
        case 4:
          p.compare_table("save");
          break;
        case 5: {  // another bin count (the table cleared) or the same
          static const int kBins[] = {2, 3, 21, 64, 257};
          bins = kBins[rng() % 5];
          relative = (rng() & 1) != 0;
          cfg = fast_config(rng, relative, bins);
          p.configure(cfg);
          break;
        }
        default:
          p.freeze(false);
          break;
      }
    }
    // The signal's regime changes now and then.
    if (k % 3001 == 0) {
      switch (rng() % 8) {
        case 0:  // a frequency step across bins (or out of the window)
          fe = lo - 1.0 + (hi - lo + 2.0) * u01(rng);
          break;
        case 1:  // near full scale: saturation paths
          a1 = 7.9 * u01(rng);
          a2 = 7.9 * u01(rng);
          break;
        case 2:  // tiny, or a tiny absorber under a large table: E past slow_t
          a1 = (rng() & 1) ? 1e-9 * u01(rng) : 2.0 + u01(rng);
          a2 = 1e-8 * u01(rng);
          noise = 0.0;
          break;
        case 3:  // the absorber still
          a2 = 0.0;
          break;
        case 4:  // growing absorber motion: the reflex
          growth = 1.0 + 2e-4 * u01(rng);
          break;
        default:
          a1 = 0.5 * u01(rng);
          a2 = 0.1 * u01(rng);
          ph2 = 6.28 * u01(rng);
          noise = std::pow(10.0, -2.0 - 6.0 * u01(rng));
          growth = 1.0;
          break;
      }
    }
    if (k % 211 == 0) engaged = u01(rng) < 0.9;
    a2 = std::min(7.9, a2 * growth);
    // fe: small wobbles within a quarter bin, and jumps.
    double f = fe;
    const double r = u01(rng);
    if (r < 0.002)
      f = fe + 0.3 * (2.0 * u01(rng) - 1.0);
    else if (r < 0.01)
      f = fe + 0.01 * (2.0 * u01(rng) - 1.0);
    Sample s;
    s.fe = Fq(f);
    // The signal turns at the tuner's own rate (its phase increment at fe).
    const ap_ufixed<48, 48, AP_RND, AP_SAT> inc = s.fe * cfg.phase_rate;
    phase += 2.0 * 3.14159265358979 * std::ldexp(static_cast<double>(atmd_raw(inc)), -48);
    const double t1 = a1 * std::cos(phase) + noise * gauss(rng);
    const double t2 = a2 * std::cos(phase + ph2) + noise * gauss(rng);
    s.table_a = F::lpf_state_t(std::max(-7.99, std::min(7.99, t1)));
    s.absorber_a = F::lpf_state_t(std::max(-7.99, std::min(7.99, t2)));
    if (u01(rng) < 0.05) {
      // Rounding ties on this sample's lock-in products (the phase the HLS
      // tuner will reach, if the sample is taken).
      const uint64_t ph =
          (p.hls().phase() + static_cast<uint64_t>(atmd_raw(inc))) & ((uint64_t(1) << 48) - 1);
      const atmd_hls::SinCos sc = atmd_hls::sincos_turns(static_cast<uint32_t>(ph >> 16));
      s.table_a = atmd_from_raw<F::lpf_state_t>(with_tie(atmd_raw(s.table_a), atmd_raw(sc.c)));
      s.absorber_a =
          atmd_from_raw<F::lpf_state_t>(with_tie(atmd_raw(s.absorber_a), atmd_raw(sc.s)));
      ++ties;
    }
    s.engaged = engaged;
    s.limited = u01(rng) < 0.02;
    s.beta_clamped = u01(rng) < 0.3;
    // The next fe the core asks the correction at: mostly this one.
    const Fq next = u01(rng) < 0.9 ? s.fe : Fq(lo - 1.0 + (hi - lo + 2.0) * u01(rng));
    p.step(s, next);
  }
  p.compare_table("end");
  const Figures& fig = p.fig();
  print("random", fig);
  std::printf("random: %ld host events, %ld samples with rounding ties\n", events, ties);
  EXPECT_EQ(fig.mismatches, 0);
  EXPECT_GE(fig.looks, 20);
  EXPECT_GE(fig.updates, 7);  // 9 measured (the corrected noise gate passes fewer)
  EXPECT_GE(fig.reflexes, 1);
  EXPECT_GE(p.hls().debug().look_saturations, 1);  // E past slow_t: the restart
  EXPECT_GE(fig.no_shrink, 1);
  EXPECT_GE(fig.step_clamps, 1);
  expect_within_budget(fig);
}

}  // namespace

namespace {

// Full-scale signals over long periods (20 kHz: 400 samples at 50 Hz) and
// long lock-ins: the lock-in sums reach 2^62 and more (the normalize's
// largest right shifts), with every sign of their parts (phases all round).
TEST(RtlTunerRandom, LargeSumsOfEitherSign) {
  std::mt19937_64 rng(7);
  Pair p;
  Cfg cfg = fast_config(rng, true, 21);
  cfg.fs_hz = S(20000.0);
  cfg.phase_rate = atmd_hls::TunerFormats::phase_rate_t(std::ldexp(1.0, 48) / 20000.0);
  cfg.periods = 4;
  cfg.max_periods = 64;
  cfg.settle_periods = 0;
  cfg.growth = atmd_hls::TunerFormats::growth_t(9.0);  // no reflex
  p.configure(cfg);
  double phase = 0.0;
  const Fq fe(50.0);
  const ap_ufixed<48, 48, AP_RND, AP_SAT> inc = fe * cfg.phase_rate;
  for (int run = 0; run < 4; ++run) {
    const double ph1 = 0.785 * (2 * run + 1), ph2 = ph1 + 0.3 * run;
    const double a1 = run % 2 ? 7.9 : 3.0, a2 = run % 3 ? 7.9 : 0.5;
    for (long k = 0; k < 30000; ++k) {
      phase += 2.0 * 3.14159265358979 * std::ldexp(static_cast<double>(atmd_raw(inc)), -48);
      Sample s;
      s.fe = fe;
      s.table_a = F::lpf_state_t(a1 * std::cos(phase + ph1));
      s.absorber_a = F::lpf_state_t(a2 * std::cos(phase + ph2));
      s.engaged = true;
      s.limited = false;
      s.beta_clamped = false;
      p.step(s, fe);
    }
    p.reset_to_design();
  }
  p.compare_table("end");
  print("large sums", p.fig());
  EXPECT_EQ(p.fig().mismatches, 0);
  EXPECT_GE(p.fig().looks, 20);
  expect_within_budget(p.fig());
}

}  // namespace
