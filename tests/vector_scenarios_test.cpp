// SPDX-License-Identifier: Apache-2.0
// The CI regression's scenarios reach what they are in the list for
// (rtl_sim/rtl_regression.cpp): the window's entry and full ramp, the
// current limit, the DAC code beyond full scale, and every saturation the
// RTL has that a valid configuration reaches, in the HLS model's expected
// columns that the RTL is compared against (or, inside the coefficient
// engine, in its run for the same request). Each count must stay above
// zero: a change that stops a scenario reaching its edge fails here.
#include "host/vector_scenarios.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "atmd_core.hpp"
#include "host/hls_controller_port.hpp"
#include "host/pack_config.hpp"
#include "host/register_map.hpp"

namespace atmd_hls {
namespace {

typedef DefaultFormats F;
typedef F::slow_t S;
__extension__ typedef __int128 i128;  // exact differences of two raw values

// Raw bounds of the trace formats.
const std::int64_t kMax48 = (std::int64_t(1) << 47) - 1, kMin48 = -kMax48 - 1;
const std::int64_t kMax56 = (std::int64_t(1) << 55) - 1, kMin56 = -kMax56 - 1;

TEST(VectorScenarios, WindowEntrySwitchesOnAndRampsUp) {
  const VectorSet s = generate_vectors("window-entry", 1, 0);
  ASSERT_EQ(s.rows.size(), 150000u);
  EXPECT_EQ(s.rows.front().v[kActive], 0);
  long on = 0, full = 0;
  for (const auto& r : s.rows) {
    on += r.v[kActive] != 0;
    full += r.v[kRamp] == (std::int64_t(1) << 31);
  }
  EXPECT_GT(on, 50000) << "the window opens at 45 Hz, 1 s in";
  EXPECT_GT(full, 20000) << "and the ramp reaches 1";
}

TEST(VectorScenarios, LimitsBindAndTheDacSaturates) {
  const VectorSet s = generate_vectors("limits", 1, 0);
  long limited_before = 0, saturated_after = 0, saturated_before = 0;
  for (size_t k = 0; k < s.rows.size(); ++k) {
    const bool after = k >= 50000;  // the 1.6 A limit from 1 s on
    if (!after) limited_before += s.rows[k].v[kLimited] != 0;
    if (!after) saturated_before += s.rows[k].v[kDacSaturated] != 0;
    if (after) saturated_after += s.rows[k].v[kDacSaturated] != 0;
  }
  EXPECT_GT(limited_before, 1000);
  EXPECT_EQ(saturated_before, 0) << "within the DAC's range while the limit is 1 A";
  EXPECT_GT(saturated_after, 1000);
}

// The Fig. 20 sweep's own rate through the window's lower edge (the CI
// job that stands for the sweep: its first second, 40 Hz, never opens it).
TEST(VectorScenarios, Fig20EntryOpensTheWindowAtTheSweepRate) {
  const VectorSet s = generate_vectors("fig20-entry", 1, 0);
  ASSERT_EQ(s.rows.size(), 60000u);
  long first_on = -1, full = 0;
  for (size_t k = 0; k < 40000; ++k) {  // the CI job's periods
    if (s.rows[k].v[kActive] && first_on < 0) first_on = static_cast<long>(k);
    full += s.rows[k].v[kRamp] == (std::int64_t(1) << 31);
  }
  // 45 Hz - 0.02 Hz edge tolerance at 0.54 s, one period to measure it.
  EXPECT_GT(first_on, 25000);
  EXPECT_LT(first_on, 30000);
  EXPECT_GT(full, 5000) << "the ramp reaches 1";
}

// The fast path's saturations: the integrators (v', x' at +-512 FS, both
// signs on each channel), the relative differences, the feedback law
// (+-128 FS) and the limit both ways; the integrator gain w0 Ts beyond its
// Q1.47; the monitor's stuck counter at 0xFFFF. (The low-pass output and
// the ramped command have saturations no valid input reaches: |a_f| stays
// below 1.1 FS, |command| below the limit.)
TEST(VectorScenarios, SaturationDrivesEveryFastPathBound) {
  const VectorSet s = generate_vectors("saturation", 1, 0);
  ASSERT_EQ(s.rows.size(), 70300u);
  const CoreConfig cfg = pack_config<F>(s.configs.at(0));
  EXPECT_GE(cfg.theta0, S(1)) << "the integrator gain saturates to Q1.47";
  ASSERT_TRUE(cfg.relative && cfg.position_feedback);
  std::map<std::string, long> n;
  long same = 0, longest = 0;
  for (size_t k = 0; k < s.rows.size(); ++k) {
    const auto* v = s.rows[k].v;
    for (const auto& [c, name] : {std::pair{kV1, "v1"}, {kX1, "x1"}, {kV2, "v2"}, {kX2, "x2"}}) {
      n[std::string(name) + "+"] += v[c] == kMax56;
      n[std::string(name) + "-"] += v[c] == kMin56;
    }
    // The differences, formed exactly: beyond Q10.46 they saturate.
    const i128 dv = static_cast<i128>(v[kV2]) - v[kV1];
    const i128 dx = static_cast<i128>(v[kX2]) - v[kX1];
    n["dv+"] += dv > kMax56;
    n["dv-"] += dv < kMin56;
    n["dx+"] += dx > kMax56;
    n["dx-"] += dx < kMin56;
    n["force+"] += v[kForce] == kMax48;
    n["force-"] += v[kForce] == kMin48;
    n["limit+"] += v[kLimited] && v[kForce] > 0;
    n["limit-"] += v[kLimited] && v[kForce] < 0;
    same = k > 0 && v[kAccelAbsorber] == s.rows[k - 1].v[kAccelAbsorber] ? same + 1 : 0;
    longest = std::max(longest, same);
  }
  for (const auto& [name, count] : n) EXPECT_GT(count, 0) << name;
  EXPECT_GE(longest, 0xFFFF + 16) << "the stuck counter saturates and stays there";
  EXPECT_EQ(s.rows.back().v[kSensorStuck], 0) << "the channel lives again";
}

// fs / period beyond Q8.32's 128 Hz, with every averaging length (the
// period meter's table of 1/N) producing estimates, and mean periods over
// an octave: the meter's reciprocal of the mean (Q16.32 taken as Q20.44)
// meets each of the 64 seed intervals of its normalized mantissa.
TEST(VectorScenarios, HighReferenceSaturatesTheFrequencyForEveryAveraging) {
  const VectorSet s = generate_vectors("high-reference", 1, 0);
  std::map<int, long> saturated;  // by averaging length
  std::set<int> seeds;
  for (const auto& r : s.rows) {
    saturated[s.configs.at(static_cast<size_t>(r.v[kConfigId])).period_average] +=
        r.v[kFeValid] && r.v[kFe] == (std::int64_t(1) << 39) - 1;
    if (!r.v[kFeValid]) continue;
    // The seed index: the six bits after the leading one (rounded to 40
    // significant bits first, as hls/reciprocal.hpp).
    const std::uint64_t x = static_cast<std::uint64_t>(r.v[kPeriod]);
    const int k = 63 - __builtin_clzll(x);
    std::uint64_t m = k > 39 ? (x + (std::uint64_t(1) << (k - 40))) >> (k - 39) : x << (39 - k);
    if (m >> 40) m >>= 1;
    seeds.insert(static_cast<int>((m >> 33) & 63));
  }
  for (int n = 1; n <= 8; ++n) EXPECT_GT(saturated[n], 500) << "N = " << n;
  EXPECT_EQ(seeds.size(), 64u);
}

// The coefficient engine's saturations: its products and stores beyond
// Q20.44 both ways, a negated minimum, and the realized gains beyond +-128
// (to Q8.40) both ways, over the runs the scenario requests: at reset (for
// fa), and at each configuration write and restart (for the estimate then,
// or fa); and the program's paths no other scenario takes.
TEST(VectorScenarios, EngineExtremesSaturateTheSlowPath) {
  const VectorSet s = generate_vectors("engine-extremes", 1, 0);
  std::vector<CoreConfig> cfgs;
  for (const auto& c : s.configs) cfgs.push_back(pack_config<F>(c));
  std::set<std::pair<std::int64_t, size_t> > requests = {
      {static_cast<std::int64_t>(atmd_raw(cfgs[0].fa_hz)), 0}};
  size_t in_force = 0;
  for (const auto& r : s.rows) {
    if (r.v[kReset])
      requests.insert({static_cast<std::int64_t>(atmd_raw(cfgs[in_force].fa_hz)), in_force});
    if (r.v[kConfigWrite]) {
      in_force = static_cast<size_t>(r.v[kConfigId]);
      ASSERT_TRUE(r.v[kFeValid]) << "each write meets a valid estimate";
      requests.insert({r.v[kFe], in_force});
    }
  }
  EngineRun n{};  // the runs' saturations summed
  // The program's rarer paths, in the sets it computes: the low-pass K
  // clamped to k_min, to k_max, or k_max for u <= 0; the guard stable at its
  // bracket's lower end (beta_min = lo); the gains without the chain.
  long k_min = 0, k_max = 0, u_skip = 0, guard_lo = 0, no_chain_p = 0, no_chain_a = 0;
  for (const auto& [fe_raw, id] : requests) {
    const F::freq_t fe = atmd_from_raw<F::freq_t>(fe_raw);
    const CoreConfig& c = cfgs[id];
    EngineRun run{};
    const CoefficientSet<F> set = run_coefficient_engine<F>(fe, c, &run);
    const S w_n = S(fe) * ratio<S>(1, 50);
    const bool skip = S(S(c.lpf_lead_n * reciprocal(w_n)) - S(c.lpf_lag_n * w_n)) <= S(0);
    k_min += set.K == c.lpf_k_min;
    k_max += set.K == c.lpf_k_max && !skip;
    u_skip += set.K == c.lpf_k_max && skip;
    const S span = S(4) * S(c.c1_n + c.c2_n);
    guard_lo += set.gains.feasible && set.gains.beta_min_n == S(S(-c.c2_n) - span);
    no_chain_p += !c.chain_compensation && c.position_feedback &&
                  set.gains.g_p == F::gain_t(set.gains.gamma_n);
    no_chain_a += !c.chain_compensation && !c.position_feedback &&
                  set.gains.g_p == F::gain_t(set.gains.alpha_n);
    // The saturations, as the interpreter counts them (EngineRun).
    n.product_hi += run.product_hi;
    n.product_lo += run.product_lo;
    n.store_hi += run.store_hi;
    n.store_lo += run.store_lo;
    n.negated_min += run.negated_min;
  }
  EXPECT_GT(k_min, 0);
  EXPECT_GT(k_max, 0);
  EXPECT_GT(u_skip, 0);
  EXPECT_GT(guard_lo, 0);
  EXPECT_GT(no_chain_p, 0);
  EXPECT_GT(no_chain_a, 0);
  EXPECT_GT(n.product_hi, 0);
  EXPECT_GT(n.product_lo, 0);
  EXPECT_GT(n.store_hi, 0);
  EXPECT_GT(n.store_lo, 0);
  EXPECT_GT(n.negated_min, 0);
  long gamma_max = 0, gp_hi = 0, gp_lo = 0, gv_hi = 0, gv_lo = 0;
  for (const auto& r : s.rows) {
    gamma_max += r.v[kGamma] == std::numeric_limits<std::int64_t>::max();
    gp_hi += r.v[kGp] == kMax48;
    gp_lo += r.v[kGp] == kMin48;
    gv_hi += r.v[kGv] == kMax48;
    gv_lo += r.v[kGv] == kMin48;
  }
  EXPECT_GT(gamma_max, 0) << "k2_n (fe / fa)^2 beyond Q20.44, in the set in force";
  EXPECT_GT(gp_hi, 0);
  EXPECT_GT(gp_lo, 0);
  EXPECT_GT(gv_hi, 0);
  EXPECT_GT(gv_lo, 0);
}

// The tuner's host commands as the vectors carry them: learning, nothing
// learned while frozen, every bin 0 after the reset to design, the saved
// table back bit for bit after the last bin's load, and the gains in force
// back on the learned set 0.15 s later (the slew's way back, no update in
// between: each load restarts the lock-in).
TEST(VectorScenarios, TunerLearnsIsFrozenResetAndRestoredBinByBin) {
  const VectorSet s = generate_vectors("tuner", 1, 0);
  ASSERT_TRUE(s.configs[0].tuner_enable);
  HlsControllerPort h(s.configs[0]);
  auto& tuner = h.state().tuner;
  const int bins = tuner.bins();
  ASSERT_GT(bins, 2);
  std::vector<TunerBinT<F> > saved(static_cast<size_t>(bins)), now(saved);
  auto raw_table = [&](std::vector<TunerBinT<F> >& t) {
    EXPECT_TRUE(core_tuner_save(h.state(), t.data(), bins));
    std::vector<std::int64_t> r;
    for (const auto& b : t) {
      r.push_back(static_cast<std::int64_t>(atmd_raw(b.stiffness)));
      r.push_back(static_cast<std::int64_t>(atmd_raw(b.beta)));
    }
    return r;
  };
  std::vector<std::int64_t> before_reset;
  std::uint32_t updates_at_freeze = 0, updates_at_reset = 0;
  std::int64_t gamma_before_reset = 0;
  long freeze = -1, unfreeze = -1, reset = -1, loads = 0, restored = -1, differing = 0;
  for (const VectorRow& r : s.rows) {
    const long n = static_cast<long>(r.v[kN]);
    switch (r.v[kTunerCmd]) {
      case kTunerCmdFreeze:
        freeze = n;
        updates_at_freeze = tuner.updates();
        break;
      case kTunerCmdUnfreeze:
        unfreeze = n;
        EXPECT_TRUE(tuner.frozen());
        EXPECT_EQ(tuner.updates(), updates_at_freeze) << "an update while frozen";
        break;
      case kTunerCmdResetToDesign:
        reset = n;
        before_reset = raw_table(saved);
        updates_at_reset = tuner.updates();
        gamma_before_reset = s.rows[static_cast<size_t>(n - 1)].v[kGamma];
        break;
      case kTunerCmdLoadBin:
        EXPECT_EQ(r.v[kTunerBin], loads) << "bins in order, one a period";
        if (++loads == bins) restored = n;
        break;
      default:
        break;
    }
    apply_tuner_command(r, h.state());
    if (n == reset) {
      const std::vector<std::int64_t> cleared = raw_table(now);
      EXPECT_TRUE(std::all_of(cleared.begin(), cleared.end(), [](std::int64_t v) {
        return v == 0;
      })) << "a bin left after the reset to design";
    }
    if (n == restored) {
      EXPECT_EQ(raw_table(now), before_reset) << "the restored table";
    }
    if (restored >= 0 && n == restored + 7500) {
      EXPECT_EQ(r.v[kGamma], gamma_before_reset) << "the learned set in force again";
      EXPECT_EQ(tuner.updates(), updates_at_reset);
    }
    atmd::ControllerInputs in;
    in.accel_table = static_cast<std::int32_t>(r.v[kAccelTable]);
    in.accel_absorber = static_cast<std::int32_t>(r.v[kAccelAbsorber]);
    in.reference = static_cast<std::int32_t>(r.v[kReference]);
    h.step(in);
    VectorRow got = r;
    fill_expected(got, h.outputs(), h.status(), h.trace());
    for (int c = kDac; c < kFloatDac; ++c) differing += got.v[c] != r.v[c];
  }
  std::printf("tuner scenario: %u updates by the freeze at %ld, %ld bin loads, table of %d bins\n",
              updates_at_freeze, freeze, loads, bins);
  EXPECT_GE(updates_at_freeze, 2u);
  EXPECT_GT(unfreeze, freeze);
  EXPECT_GT(reset, unfreeze);
  EXPECT_EQ(loads, bins);
  EXPECT_LT(restored + 7500, static_cast<long>(s.rows.size()));
  EXPECT_NE(gamma_before_reset, s.rows.front().v[kGamma]) << "the tuner moved the gains";
  EXPECT_TRUE(
      std::any_of(before_reset.begin(), before_reset.end(), [](std::int64_t v) { return v != 0; }));
  EXPECT_EQ(differing, 0) << "the replay on a fresh core";
}

}  // namespace
}  // namespace atmd_hls
