// SPDX-License-Identifier: Apache-2.0
#pragma once
// Random stimulus for the HLS-vs-RTL differential runs (the differential
// test and the soak): ADC codes in modes (sinusoids with noise, noisy
// reference, clipping on the rails, uniform full-scale codes), random valid
// and invalid configuration writes and restarts, both cores side by side,
// every output and trace signal compared every period.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>

#include "atmd_core.hpp"
#include "host/config_perturbation.hpp"
#include "host/pack_config.hpp"
#include "host/register_map.hpp"
#include "host/vector_scenarios.hpp"
#include "rtl_core.hpp"
#include "sim/loop_setup.hpp"

namespace atmd_tb {

using atmd_hls::CoreConfig;

// A write the core must reject or accept; about a third are invalid.
inline CoreConfig random_write(const CoreConfig& base, std::mt19937_64& rng) {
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
      c.hpf_x = atmd_hls::DefaultFormats::slow_t(1.5);
      break;
    case 5:
      c.limit = 0;
      break;
    case 6:  // 13..15 invalid
      c.ref_prefilter_shift = static_cast<uint8_t>(rng() % 16);
      break;
    case 7:  // below 16 invalid
      c.sensor_stuck_periods = static_cast<uint16_t>(rng() % 40);
      break;
    case 8:  // 0 invalid
      c.sensor_hold_periods = static_cast<uint16_t>(rng() % 3 == 0 ? 0 : rng() % 8000);
      break;
    default:
      break;
  }
  c.enable = (rng() % 8) != 0;
  return c;
}

struct SeedStats {
  long periods = 0, writes = 0, rejected = 0, restarts = 0;
  long in_range_periods = 0, in_range_flags = 0;  // math_error with in-range inputs
  std::string first_flag;
  double max_abs_x = 0;  // |x'| of both channels in those periods [FS]
};

// Returns the first mismatch, described (empty: none). The stimulus mode
// changes every mode_periods periods.
// With an agent, random AXI4-Lite traffic (shadow writes, reads) runs on
// every clock beside the stimulus; it must change nothing the HLS core sees.
inline std::string run_seed(std::uint64_t seed, long periods, SeedStats& s,
                            long mode_periods = 2000,
                            RtlCore::Pacing pacing = RtlCore::Pacing::Fast,
                            AxilAgent<Vatmd_core>* agent = nullptr) {
  std::mt19937_64 rng(seed);
  atmd::LoopSetup rig;
  rig.controller.beta_poly = {-7.0, -0.3};
  const CoreConfig base = atmd_hls::pack_config<atmd_hls::DefaultFormats>(rig.controller);
  auto st = std::make_unique<atmd_hls::CoreState>();
  atmd_hls::core_reset(base, *st);
  RtlCore rtl(pacing);
  rtl.attach_agent(agent);
  rtl.power_on(base);
  std::normal_distribution<double> noise(0.0, 1.0);
  double f = 45.0 + 10.0 * std::uniform_real_distribution<double>(0, 1)(rng), phase = 0;
  int mode = 0;
  bool nominal = true;  // the configuration in force is the base one
  bool clean = true;    // since the last restart: nominal and in-range only (flags are sticky)
  for (long n = 0; n < periods; ++n) {
    if (n % mode_periods == 0) {
      mode = static_cast<int>(rng() % 5);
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
      if (mode == 4 && n % mode_periods > mode_periods / 4)  // a dead table channel
        in.accel_table = 12345;
    }
    // A restart acts before the period, a configuration write after its
    // outputs: restart first, as the vectors order them (a RESTART clears a
    // pending COMMIT).
    if (rng() % 20000 == 0) {
      const CoreConfig keep = st->cfg;
      atmd_hls::core_reset(keep, *st);
      rtl.restart();
      ++s.restarts;
      clean = nominal;
    }
    CoreConfig write = base;
    if (rng() % 1500 == 0) {
      // Half the writes put the nominal configuration back.
      if (rng() % 2 == 0) write = random_write(base, rng);
      if (atmd_hls::config_valid(write))
        nominal = atmd_hls::config_words(write) == atmd_hls::config_words(base);
      in.config_write = true;
      rtl.commit(write);
      ++s.writes;
      s.rejected += atmd_hls::config_valid(write) ? 0 : 1;
    }
    atmd_hls::CoreOutputs o{};
    atmd_hls::CoreStatus status{};
    atmd_hls::CoreTrace t{};
    atmd_hls::core_step(in, write, o, status, t, *st);
    atmd_hls::VectorRow want{}, got{};
    atmd_hls::fill_expected(want, o, status, t);
    rtl.step(in.accel_table, in.accel_absorber, in.reference, got);
    ++s.periods;
    for (int c = atmd_hls::kDac; c < atmd_hls::kFloatDac; ++c) {
      if (want.v[c] != got.v[c])
        return "seed " + std::to_string(seed) + " period " + std::to_string(n) + " signal " +
               atmd_hls::vector_columns()[static_cast<size_t>(c)] + ": HLS " +
               std::to_string(want.v[c]) + ", RTL " + std::to_string(got.v[c]);
    }
    if (mode > 1 || !nominal) clean = false;
    if (clean) {  // in-range inputs, nominal configuration since the restart: no overflow
      ++s.in_range_periods;
      if (status.math_error && s.in_range_flags++ == 0)
        s.first_flag = "seed " + std::to_string(seed) + " period " + std::to_string(n) + " mode " +
                       std::to_string(mode) + " fe " + std::to_string(t.fe.to_double()) +
                       " valid " + std::to_string(t.fe_valid);
      s.max_abs_x = std::max(
          {s.max_abs_x, std::abs(t.table.x.to_double()), std::abs(t.absorber.x.to_double())});
    }
  }
  return "";
}

}  // namespace atmd_tb
