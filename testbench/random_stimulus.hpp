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
  if (base.tuner.enable) {  // the tuner's own fields, its conditional rules
    switch (rng() % 8) {
      case 0:
        c.tuner.enable = false;
        break;
      case 1:  // above kTunerMaxBins: rejected while the tuner is on
        c.tuner.bins = static_cast<uint16_t>(atmd_hls::kTunerMaxBins + 1 + rng() % 100);
        break;
      case 2:  // below periods: rejected
        c.tuner.max_periods = static_cast<uint16_t>(c.tuner.periods - 1);
        break;
      case 3:
        c.tuner.step = atmd_hls::DefaultFormats::slow_t(0.2 + 0.8 * (rng() % 5) / 4.0);
        break;
      default:
        break;
    }
  }
  return c;
}

// A configuration whose self-tuner looks every few periods (lock-ins of 2 to
// 16 periods, 1 period of settling, the reflex armed after 0.05 s, a 0.02 s
// ramp): updates,
// slews and set requests then meet COMMITs, restarts and TUNER_CTRL commands
// at every point of a job.
inline atmd::ControllerConfig busy_tuner(atmd::ControllerConfig c) {
  c.ramp_time_s = 0.02;
  c.tuner_enable = true;
  c.tuner_periods = 2;
  c.tuner_max_periods = 16;
  c.tuner_settle_periods = 1;
  c.tuner_reflex_holdoff_s = 0.05;
  return c;
}

struct SeedStats {
  long periods = 0, writes = 0, rejected = 0, restarts = 0;
  long tuner_commands = 0, tuner_bins_compared = 0, tuner_updates = 0, tuner_looks = 0;
  long tuner_engaged_periods = 0, window_on_periods = 0;
  long in_range_periods = 0, in_range_flags = 0;  // math_error with in-range inputs
  std::string first_flag;
  double max_abs_x = 0;  // |x'| of both channels in those periods [FS]
};

// One TUNER_CTRL command between periods, on both cores: freeze, unfreeze,
// reset to design, or a save (every bin read over AXI against
// core_tuner_save) followed by a restore of what was read (bin loads).
// Returns a mismatch of the read bins, described (empty: none).
inline std::string random_tuner_command(std::mt19937_64& rng, RtlCore& rtl, atmd_hls::CoreState& st,
                                        SeedStats& s) {
  typedef atmd_hls::DefaultFormats F;
  ++s.tuner_commands;
  switch (rng() % 4) {
    case 0:
      rtl.tuner_command(atmd_hls::kTunerCmdFreeze);
      atmd_hls::core_tuner_freeze(st, true);
      return "";
    case 1:
      rtl.tuner_command(atmd_hls::kTunerCmdUnfreeze);
      atmd_hls::core_tuner_freeze(st, false);
      return "";
    case 2:
      rtl.tuner_command(atmd_hls::kTunerCmdResetToDesign);
      atmd_hls::core_tuner_reset_to_design(st);
      return "";
    default:
      break;
  }
  const int bins = st.tuner.bins();
  std::vector<atmd_hls::TunerBinT<F>> saved(static_cast<size_t>(bins));
  if (!atmd_hls::core_tuner_save(st, saved.data(), bins)) return ": core_tuner_save refused";
  for (int b = 0; b < bins; ++b) {
    std::int64_t rs = 0, rb = 0;
    rtl.tuner_read_bin(b, &rs, &rb);
    const atmd_hls::TunerBinT<F>& h = saved[static_cast<size_t>(b)];
    ++s.tuner_bins_compared;
    if (rs != atmd_raw(h.stiffness) || rb != atmd_raw(h.beta))
      return ": tuner bin " + std::to_string(b) + " reads " + std::to_string(rs) + ", " +
             std::to_string(rb) + "; the HLS core has " + std::to_string(atmd_raw(h.stiffness)) +
             ", " + std::to_string(atmd_raw(h.beta));
  }
  for (int b = 0; b < bins; ++b)
    rtl.tuner_load_bin(b, atmd_raw(saved[static_cast<size_t>(b)].stiffness),
                       atmd_raw(saved[static_cast<size_t>(b)].beta));
  if (!atmd_hls::core_tuner_load(st, saved.data(), bins)) return ": core_tuner_load refused";
  return "";
}

// Returns the first mismatch, described (empty: none). The stimulus mode
// changes every mode_periods periods.
// With an agent, random AXI4-Lite traffic (shadow writes, reads) runs on
// every clock beside the stimulus; it must change nothing the HLS core sees.
inline std::string run_seed(std::uint64_t seed, long periods, SeedStats& s,
                            long mode_periods = 2000,
                            RtlCore::Pacing pacing = RtlCore::Pacing::Fast,
                            AxilAgent<Vatmd_core>* agent = nullptr, bool tuner = false) {
  std::mt19937_64 rng(seed);
  atmd::LoopSetup rig;
  rig.controller.beta_poly = {-7.0, -0.3};
  if (tuner) rig.controller = busy_tuner(rig.controller);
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
      // With the tuner, inside the window: it learns only there.
      f = tuner ? 45.5 + 9.0 * std::uniform_real_distribution<double>(0, 1)(rng)
                : 40.0 + 20.0 * std::uniform_real_distribution<double>(0, 1)(rng);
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
      // With the tuner the table moves little beside the absorber, as in a
      // loop near its tuning (its error estimate then stays in range).
      const double table_amp = tuner ? 0.02 * amp : amp;
      in.accel_table = code(table_amp * std::sin(phase + 0.3) + (tuner ? 1e-5 : 1e-3) * noise(rng));
      in.accel_absorber = code(4 * amp * std::sin(phase + 1.1) + 1e-3 * noise(rng));
      in.reference = code(0.8 * ref + (mode == 1 ? 0.08 * noise(rng) : 0.0));
      if (mode == 4 && n % mode_periods > mode_periods / 4)  // a dead table channel
        in.accel_table = 12345;
    }
    // A restart acts before the period, a configuration write after its
    // outputs: restart first, as the vectors order them (a RESTART clears a
    // pending COMMIT).
    // Events rarer with the tuner: its lock-ins need the window on for a while.
    if (rng() % (tuner ? 40000 : 20000) == 0) {
      const CoreConfig keep = st->cfg;
      atmd_hls::core_reset(keep, *st);
      rtl.restart();
      ++s.restarts;
      clean = nominal;
    }
    if (tuner && rng() % 3000 == 0) {
      const std::string m = random_tuner_command(rng, rtl, *st, s);
      if (!m.empty()) return "seed " + std::to_string(seed) + " period " + std::to_string(n) + m;
    }
    CoreConfig write = base;
    if (rng() % (tuner ? 6000 : 1500) == 0) {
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
    const std::uint32_t updates0 = st->tuner.updates(), looks0 = st->tuner.looks();
    atmd_hls::core_step(in, write, o, status, t, *st);
    if (st->tuner.updates() > updates0) s.tuner_updates += st->tuner.updates() - updates0;
    if (st->tuner.looks() > looks0) s.tuner_looks += st->tuner.looks() - looks0;
    s.tuner_engaged_periods += t.tuner_engaged ? 1 : 0;
    s.window_on_periods += t.window_on ? 1 : 0;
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
