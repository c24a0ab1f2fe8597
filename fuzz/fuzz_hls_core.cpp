// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the HLS core (hls/atmd_core.hpp) fed input sequences
// built from the fuzzer's bytes: segments of sine references and
// accelerations (so the period meter locks and the control turns on),
// random and railed ADC codes, flat or stuck inputs, resets, and configuration
// writes, valid ones packed by host/pack_config.hpp from randomized
// physical values and invalid ones with one register broken. Every period:
//   - the DAC code stays within the configured current limit (and the 16-bit range),
//   - the command stays within the limit, the ramp in [0, 1] and moves by at
//     most one ramp step (bumpless), the output is 0 whenever the ramp is,
//   - an invalid write is rejected and leaves the configuration in force,
//     a valid one is applied;
// and no undefined behaviour (UBSan) or memory error (ASan) on the way.
//
// Input layout (read from the front, one segment after another; the seeds in
// fuzz/corpus/hls_core/ follow it): op byte, then the op's parameter bytes.
// Missing bytes read as 0, so any input is a valid program.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <numbers>
#include <optional>
#include <random>

#include "atmd_core.hpp"
#include "controller/controller_config.hpp"
#include "fuzz_check.hpp"
#include "host/pack_config.hpp"
#include "io/errors.hpp"

namespace {

using atmd_hls::CoreConfig;
using atmd_hls::CoreState;

class Bytes {
 public:
  Bytes(const std::uint8_t* d, std::size_t n) : d_(d), n_(n) {}
  bool empty() const { return i_ >= n_; }
  std::uint8_t u8() { return i_ < n_ ? d_[i_++] : 0; }
  std::uint16_t u16() {  // little-endian; two statements: operand order is unspecified
    const std::uint8_t lo = u8();
    return static_cast<std::uint16_t>(lo | (u8() << 8));
  }
  double unit() { return u16() / 65535.0; }                            // [0, 1]
  double in(double lo, double hi) { return lo + (hi - lo) * unit(); }  // [lo, hi]

 private:
  const std::uint8_t* d_;
  std::size_t n_, i_ = 0;
};

constexpr std::int32_t kRailHi = (1 << 23) - 1, kRailLo = -(1 << 23);
constexpr long kMaxPeriods = 60000;  // 1.2 s per input: enough to lock, ramp up and run

std::int32_t adc_code(double fs) {
  return static_cast<std::int32_t>(
      std::clamp(std::lround(fs * (1 << 23)), long{kRailLo}, long{kRailHi}));
}

// A configuration as a driver would write it: physical values drawn around
// the rig's or the engine's defaults, packed by pack_config. nullopt where
// pack_config refuses the combination (the core is never sent those).
std::optional<CoreConfig> random_config(Bytes& b) {
  atmd::ControllerConfig c =
      b.u8() & 1 ? atmd::engine_controller_defaults() : atmd::rig_controller_defaults();
  const std::uint8_t modes = b.u8();
  c.feedback = modes & 1 ? atmd::Feedback::Acceleration : atmd::Feedback::Position;
  c.measurement = modes & 2 ? atmd::Measurement::Absolute : atmd::Measurement::Relative;
  c.actuator = modes & 4 ? atmd::Actuator::IdealForce : atmd::Actuator::VcmCurrentAmplifier;
  c.chain_compensation = !(modes & 8);
  c.period_average = 1 + (b.u8() & 7);
  c.k2 *= b.in(0.5, 2.0);
  c.fa_hz *= b.in(0.8, 1.25);
  c.beta_poly.resize(1 + (b.u8() & 3));
  for (double& x : c.beta_poly) x = b.in(-20.0, 20.0) * (x == 0 ? 0.05 : 1.0);
  c.hpf_hz = b.in(0.2, 5.0);
  c.ref_hysteresis_v = b.in(0.0, 2.0);
  c.ref_timeout_s = b.in(0.01, 0.5);
  c.f_valid_min_hz = b.in(5.0, 45.0);
  c.f_valid_max_hz = b.in(55.0, 200.0);
  c.window_lo_hz = b.in(20.0, 60.0);
  c.window_hi_hz = c.window_lo_hz + b.in(0.1, 30.0);
  c.window_edge_tol_hz = b.in(0.0, 0.5);
  c.window_hysteresis_hz = c.window_edge_tol_hz + b.in(0.0, 1.0);
  c.ramp_time_s = b.in(0.0, 0.05);
  c.i_limit_a *= b.in(0.02, 5.0);
  c.force_limit_n *= b.in(0.02, 5.0);
  c.guard_sigma *= b.in(0.0, 3.0);
  c.guard_c2 *= b.in(0.0, 2.0);
  try {
    return atmd_hls::pack_config<atmd_hls::DefaultFormats>(c, (b.u8() & 15) != 0);
  } catch (const atmd::InputError&) {
    return std::nullopt;
  }
}

// The same registers with one of them out of the core's range.
CoreConfig broken(CoreConfig c, std::uint8_t which) {
  switch (which % 6) {
    case 0:
      c.k2_n = -c.k2_n;
      break;
    case 1:
      c.window_hi = c.window_lo;
      break;
    case 2:
      c.period_average = 0;
      break;
    case 3:
      c.limit = 0;
      break;
    case 4:
      c.timeout_samples = 40000;
      break;
    default:
      c.hpf_x = 1;
      break;
  }
  return c;
}

bool same_registers(const CoreConfig& a, const CoreConfig& b) {
  return a.enable == b.enable && a.k2_n == b.k2_n && a.m2_n == b.m2_n && a.limit == b.limit &&
         a.window_lo == b.window_lo && a.window_hi == b.window_hi &&
         a.period_average == b.period_average && a.timeout_samples == b.timeout_samples &&
         a.hpf_x == b.hpf_x && a.ramp_step == b.ramp_step && a.beta_poly[0] == b.beta_poly[0];
}

class Run {
 public:
  explicit Run(const CoreConfig& cfg) : st_(std::make_unique<CoreState>()) {
    atmd_hls::core_reset(cfg, *st_);
  }

  void reset() {
    atmd_hls::core_reset(st_->cfg, *st_);
    prev_ramp_ = 0;
  }

  // One period; `write` (if any) is offered on the AXI4-Lite bundle.
  atmd_hls::CoreStatus step(std::int32_t a1, std::int32_t a2, std::int32_t ref,
                            const CoreConfig* write = nullptr) {
    const CoreConfig& in_force = st_->cfg;  // a write acts from the next period on
    const std::int64_t limit = atmd_raw(in_force.limit);
    const double ramp_step = in_force.ramp_step.to_double();
    atmd_hls::CoreInputs in{a1, a2, ref, write != nullptr};
    atmd_hls::CoreOutputs out;
    atmd_hls::CoreStatus status;
    atmd_hls::CoreTrace tr;
    atmd_hls::core_step(in, write ? *write : in_force, out, status, tr, *st_);

    // |code| <= round(limit * 2^15): the limit is Q8.40, the code Q1.15, AP_RND.
    const std::int64_t bound = (limit + (std::int64_t{1} << 24)) >> 25;
    FUZZ_CHECK(out.dac >= -32768 && out.dac <= 32767);
    FUZZ_CHECK(out.dac >= -bound && out.dac <= bound);
    FUZZ_CHECK(atmd_raw(tr.command) >= -limit && atmd_raw(tr.command) <= limit);
    const double ramp = tr.ramp.to_double();
    FUZZ_CHECK(ramp >= 0.0 && ramp <= 1.0);
    FUZZ_CHECK(std::abs(ramp - prev_ramp_) <= ramp_step);
    FUZZ_CHECK(out.active == (ramp > 0.0));
    if (!out.active) FUZZ_CHECK(out.dac == 0 && atmd_raw(tr.command) == 0);
    prev_ramp_ = ramp;
    ++periods_;
    return status;
  }

  const CoreState& state() const { return *st_; }
  long periods() const { return periods_; }

 private:
  std::unique_ptr<CoreState> st_;  // large: not on the stack
  double prev_ramp_ = 0;
  long periods_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const CoreConfig kDefault =
      atmd_hls::pack_config<atmd_hls::DefaultFormats>(atmd::rig_controller_defaults());
  Bytes b(data, size);
  Run run(b.u8() & 1 ? random_config(b).value_or(kDefault) : kDefault);

  while (!b.empty() && run.periods() < kMaxPeriods) {
    const std::uint8_t op = b.u8() % 8;
    const long n = std::min<long>(1 + (b.u16() & 0x3fff), kMaxPeriods - run.periods());
    if (op <= 2) {  // sines: reference at fe, accelerations at fe with noise
      const double fe = op == 2 ? b.in(5.0, 200.0) : b.in(40.0, 60.0);
      const double ref_amp = b.in(0.0, 1.2), a1 = b.in(0.0, 1.2), a2 = b.in(0.0, 1.2);
      const double ph1 = b.in(0.0, 6.3), ph2 = b.in(0.0, 6.3), noise = b.in(0.0, 0.1);
      std::mt19937_64 rng(b.u16());
      std::normal_distribution<double> gauss(0.0, noise);
      for (long k = 0; k < n; ++k) {
        const double w = 2.0 * std::numbers::pi * fe * 20e-6 * static_cast<double>(k);
        run.step(adc_code(a1 * std::sin(w + ph1) + gauss(rng)),
                 adc_code(a2 * std::sin(w + ph2) + gauss(rng)),
                 adc_code(ref_amp * std::sin(w) + gauss(rng)));
      }
    } else if (op == 3) {  // random codes, some on the rails
      std::mt19937_64 rng(b.u16());
      std::uniform_int_distribution<std::int32_t> code(kRailLo, kRailHi);
      for (long k = 0; k < n; ++k) {
        const std::uint64_t r = rng();
        const auto pick = [&](int shift) {
          const unsigned m = (r >> shift) & 15;
          return m == 0 ? kRailHi : m == 1 ? kRailLo : code(rng);
        };
        run.step(pick(0), pick(4), pick(8));
      }
    } else if (op == 4) {  // flat or stuck inputs: reference lost
      const auto c1 = adc_code(b.in(-1.0, 1.0)), c2 = adc_code(b.in(-1.0, 1.0)),
                 cr = adc_code(b.in(-1.0, 1.0));
      for (long k = 0; k < n; ++k) run.step(c1, c2, cr);
    } else if (op == 5) {  // a valid configuration write
      if (const auto cfg = random_config(b)) {
        const atmd_hls::CoreStatus s = run.step(0, 0, 0, &*cfg);
        FUZZ_CHECK(!s.config_rejected);
        FUZZ_CHECK(same_registers(run.state().cfg, *cfg));
      }
    } else if (op == 6) {  // an invalid write: refused, the running one stays
      const CoreConfig before = run.state().cfg;
      const CoreConfig bad = broken(before, b.u8());
      FUZZ_CHECK(!atmd_hls::config_valid(bad));
      const atmd_hls::CoreStatus s = run.step(0, 0, 0, &bad);
      FUZZ_CHECK(s.config_rejected);
      FUZZ_CHECK(same_registers(run.state().cfg, before));
    } else {
      run.reset();
    }
  }
  return 0;
}
