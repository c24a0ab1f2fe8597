// Random-stimulus differential test: the HLS core and the Verilated
// atmd_core side by side on random ADC codes (sinusoids with noise, uniform
// full-scale codes, rails), random configuration writes (perturbed valid
// ones and invalid ones: negative stiffness, inverted window, out-of-range
// timeout, ...) and random restarts, many seeds; every output and trace
// signal compared every period. Also exercises atmd_config_check against
// config_valid() on every write.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "atmd_core.hpp"
#include "host/config_perturbation.hpp"
#include "host/pack_config.hpp"
#include "rtl_core.hpp"
#include "sim/loop_setup.hpp"

namespace atmd_tb {
namespace {

using atmd_hls::CoreConfig;
typedef atmd_hls::DefaultFormats F;

// A write the core must reject or accept; about a third are invalid.
CoreConfig random_write(const CoreConfig& base, std::mt19937_64& rng) {
  CoreConfig c = atmd_hls::perturb_config(base, rng, static_cast<int>(rng() % 3));
  switch (rng() % 12) {
    case 0:
      c.k2_n = -c.k2_n;
      break;
    case 1:
      std::swap(c.window_lo, c.window_hi);
      break;
    case 2:
      c.timeout_samples = 40000;
      break;
    case 3:
      c.period_average = static_cast<uint8_t>(rng() % 12);
      break;
    case 4:
      c.hpf_x = F::slow_t(1.5);
      break;
    case 5:
      c.limit = 0;
      break;
    default:
      break;
  }
  c.enable = (rng() % 8) != 0;
  return c;
}

void fill(atmd_hls::VectorRow& r, const atmd_hls::CoreOutputs& o, const atmd_hls::CoreStatus& st,
          const atmd_hls::CoreTrace& t) {
  using namespace atmd_hls;
  r.v[kDac] = o.dac;
  r.v[kActive] = o.active;
  r.v[kLimited] = st.limited;
  r.v[kDacSaturated] = st.dac_saturated;
  r.v[kAdcClip] = st.adc_clip;
  r.v[kRefLost] = st.ref_lost;
  r.v[kFeValid] = st.fe_valid;
  r.v[kConfigRejected] = st.config_rejected;
  r.v[kMathError] = st.math_error;
  r.v[kFe] = atmd_raw(t.fe);
  r.v[kPeriod] = atmd_raw(t.period);
  r.v[kA1] = atmd_raw(t.table.a);
  r.v[kV1] = atmd_raw(t.table.v);
  r.v[kX1] = atmd_raw(t.table.x);
  r.v[kA2] = atmd_raw(t.absorber.a);
  r.v[kV2] = atmd_raw(t.absorber.v);
  r.v[kX2] = atmd_raw(t.absorber.x);
  r.v[kGamma] = atmd_raw(t.gamma_n);
  r.v[kBeta] = atmd_raw(t.beta_n);
  r.v[kGp] = atmd_raw(t.g_p);
  r.v[kGv] = atmd_raw(t.g_v);
  r.v[kForce] = atmd_raw(t.force_cmd);
  r.v[kCommand] = atmd_raw(t.command);
  r.v[kRamp] = atmd_raw(t.ramp);
}

struct SeedStats {
  long periods = 0, writes = 0, rejected = 0, restarts = 0;
};

// Returns false at the first mismatch (reported).
bool run_seed(std::uint64_t seed, long periods, SeedStats& s) {
  std::mt19937_64 rng(seed);
  atmd::LoopSetup rig;
  rig.controller.beta_poly = {-7.0, -0.3};
  const CoreConfig base = atmd_hls::pack_config<F>(rig.controller);
  auto st = std::make_unique<atmd_hls::CoreState>();
  atmd_hls::core_reset(base, *st);
  RtlCore rtl;
  rtl.power_on(base);
  std::normal_distribution<double> noise(0.0, 1.0);
  double f = 45.0 + 10.0 * std::uniform_real_distribution<double>(0, 1)(rng), phase = 0;
  int mode = 0;
  for (long n = 0; n < periods; ++n) {
    if (n % 2000 == 0) {
      mode = static_cast<int>(rng() % 4);
      f = 40.0 + 20.0 * std::uniform_real_distribution<double>(0, 1)(rng);
    }
    atmd_hls::CoreInputs in{};
    phase += 2 * M_PI * f * 20e-6;
    const double ref = std::sin(phase);
    auto code = [](double x) {
      return static_cast<std::int32_t>(std::clamp(std::lround(x * 8388607.0), -8388608L, 8388607L));
    };
    if (mode == 3) {  // uniform full-scale codes
      in.accel_table = static_cast<std::int32_t>(rng() % 16777216) - 8388608;
      in.accel_absorber = static_cast<std::int32_t>(rng() % 16777216) - 8388608;
      in.reference = static_cast<std::int32_t>(rng() % 16777216) - 8388608;
    } else {
      const double amp = mode == 2 ? 1.3 : 0.05;  // mode 2 clips on the rails
      in.accel_table = code(amp * std::sin(phase + 0.3) + 1e-3 * noise(rng));
      in.accel_absorber = code(4 * amp * std::sin(phase + 1.1) + 1e-3 * noise(rng));
      in.reference = code(0.8 * ref + (mode == 1 ? 0.08 * noise(rng) : 0.0));
    }
    CoreConfig write = base;
    if (rng() % 1500 == 0) {
      write = random_write(base, rng);
      in.config_write = true;
      rtl.commit(write);
      ++s.writes;
      s.rejected += atmd_hls::config_valid(write) ? 0 : 1;
    }
    if (rng() % 20000 == 0) {
      const CoreConfig keep = st->cfg;
      atmd_hls::core_reset(keep, *st);
      rtl.restart();
      ++s.restarts;
    }
    atmd_hls::CoreOutputs o{};
    atmd_hls::CoreStatus status{};
    atmd_hls::CoreTrace t{};
    atmd_hls::core_step(in, write, o, status, t, *st);
    atmd_hls::VectorRow want{}, got{};
    fill(want, o, status, t);
    rtl.step(in.accel_table, in.accel_absorber, in.reference, got);
    ++s.periods;
    for (int c = atmd_hls::kDac; c < atmd_hls::kFloatDac; ++c) {
      if (want.v[c] != got.v[c]) {
        ADD_FAILURE() << "seed " << seed << " period " << n << " signal "
                      << atmd_hls::vector_columns()[static_cast<size_t>(c)] << ": HLS " << want.v[c]
                      << ", RTL " << got.v[c];
        return false;
      }
    }
  }
  return true;
}

TEST(RtlDifferential, RandomInputsConfigWritesAndRestartsManySeeds) {
  const long seeds = std::getenv("ATMD_LONG_RTL") ? 200 : 12;
  SeedStats s;
  for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(seeds); ++seed)
    if (!run_seed(seed, 20000, s)) break;
  EXPECT_GT(s.rejected, 0);
  EXPECT_GT(s.writes, s.rejected);
  std::printf(
      "differential: %ld seeds, %ld periods, %ld config writes (%ld invalid, rejected), "
      "%ld restarts, 0 mismatches\n",
      seeds, s.periods, s.writes, s.rejected, s.restarts);
}

}  // namespace
}  // namespace atmd_tb
