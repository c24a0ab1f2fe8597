// SPDX-License-Identifier: Apache-2.0
// The C driver (driver/) without the RTL: its register image equals the
// host's for the same configuration (default, and a few hundred random
// ones), its quantizer equals the core's fixed-point types bit for bit, bad
// values get an error naming the key, the register protocol (ID check,
// shadow lock, verdicts, 64-bit reads) on a modelled bus, and the Linux
// back end on a mapped file. testbench/rtl_driver_test.cpp runs it against
// the Verilated core.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "atmd_config_fields.h"
#include "atmd_driver.h"
#include "atmd_linux.h"
#include "atmd_rig_defaults.h"
#include "controller/controller_config.hpp"
#include "host/pack_config.hpp"
#include "host/physical_config.hpp"
#include "host/register_map.hpp"
#include "io/errors.hpp"

namespace atmd_hls {
namespace {

std::vector<std::uint32_t> driver_words(const atmd_physical_config& p) {
  atmd_config_image img;
  atmd_error err{};
  EXPECT_EQ(atmd_pack(&p, &img, &err), ATMD_OK)
      << (err.field ? err.field : "") << ": " << (err.message ? err.message : "");
  return std::vector<std::uint32_t>(img.w, img.w + ATMD_CONFIG_WORDS);
}

TEST(Driver, GeneratedMapMatchesTheHostMap) {
  EXPECT_EQ(ATMD_CONFIG_WORDS, static_cast<unsigned>(config_word_count()));
  int n = 0;
#define COUNT_FIELD(name, address, width, frac, is_signed, quant) ++n;
  ATMD_CONFIG_FIELDS(COUNT_FIELD)
#undef COUNT_FIELD
  EXPECT_EQ(n, static_cast<int>(config_fields().size()));
}

// The generated defaults are the rig's configuration, and the driver packs
// them into the very words of the host's packing (the RTL's reset image but
// for ENABLE).
TEST(Driver, RigDefaultsPackLikeTheHost) {
  const atmd::ControllerConfig c = atmd::rig_controller_defaults();
  EXPECT_EQ(driver_words(atmd_rig_default_config), config_words(pack_config<DefaultFormats>(c)));
  atmd_physical_config off = atmd_rig_default_config;
  off.enable = 0;
  EXPECT_EQ(driver_words(off), config_words(reset_config()));
  // The tuner on by default; off, its fields are 0 as the host packs them.
  EXPECT_TRUE(c.tuner_enable);
  EXPECT_EQ(atmd_rig_default_config.tuner_enable, 1);
  atmd::ControllerConfig t = c;
  t.tuner_enable = false;
  atmd_physical_config no_tuner = atmd_rig_default_config;
  no_tuner.tuner_enable = 0;
  const std::vector<std::uint32_t> w = config_words(pack_config<DefaultFormats>(t));
  EXPECT_EQ(driver_words(no_tuner), w);
  EXPECT_NE(w, config_words(pack_config<DefaultFormats>(c)));
}

// Every physical value moved at random (modes too); wherever the host
// accepts the configuration, the driver writes the same words.
TEST(Driver, RandomConfigurationsPackLikeTheHost) {
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> scale(0.7, 1.4), coef(-20.0, 20.0);
  double atmd::ControllerConfig::*const doubles[] = {
      &atmd::ControllerConfig::Ts,
      &atmd::ControllerConfig::accel_adc_full_scale_v,
      &atmd::ControllerConfig::accel_sensitivity_v_per_g,
      &atmd::ControllerConfig::accel_ac_corner_hz,
      &atmd::ControllerConfig::ref_adc_full_scale_v,
      &atmd::ControllerConfig::dac_full_scale_v,
      &atmd::ControllerConfig::output_latency_s,
      &atmd::ControllerConfig::ref_hysteresis_v,
      &atmd::ControllerConfig::ref_timeout_s,
      &atmd::ControllerConfig::f_valid_min_hz,
      &atmd::ControllerConfig::f_valid_max_hz,
      &atmd::ControllerConfig::k2,
      &atmd::ControllerConfig::fa_hz,
      &atmd::ControllerConfig::beta_poly_center_hz,
      &atmd::ControllerConfig::Kf,
      &atmd::ControllerConfig::coil_L,
      &atmd::ControllerConfig::coil_R,
      &atmd::ControllerConfig::amp_Kp,
      &atmd::ControllerConfig::amp_gain_a_per_v,
      &atmd::ControllerConfig::ideal_force_n_per_v,
      &atmd::ControllerConfig::force_limit_n,
      &atmd::ControllerConfig::hpf_hz,
      &atmd::ControllerConfig::lpf_fc_min_hz,
      &atmd::ControllerConfig::lpf_fc_max_hz,
      &atmd::ControllerConfig::window_lo_hz,
      &atmd::ControllerConfig::window_hi_hz,
      &atmd::ControllerConfig::window_edge_tol_hz,
      &atmd::ControllerConfig::window_hysteresis_hz,
      &atmd::ControllerConfig::ramp_time_s,
      &atmd::ControllerConfig::guard_m1,
      &atmd::ControllerConfig::guard_k1,
      &atmd::ControllerConfig::guard_c1,
      &atmd::ControllerConfig::guard_c2,
      &atmd::ControllerConfig::guard_sigma,
      &atmd::ControllerConfig::i_limit_a,
      &atmd::ControllerConfig::sensor_stuck_s,
      &atmd::ControllerConfig::sensor_hold_s};
  double atmd::ControllerConfig::*const tuner_doubles[] = {
      &atmd::ControllerConfig::tuner_step,
      &atmd::ControllerConfig::tuner_bin_hz,
      &atmd::ControllerConfig::tuner_max_step_rel,
      &atmd::ControllerConfig::tuner_max_rel,
      &atmd::ControllerConfig::tuner_slew_rel_per_s,
      &atmd::ControllerConfig::tuner_noise_sigmas,
      &atmd::ControllerConfig::tuner_shrink_sigmas,
      &atmd::ControllerConfig::tuner_growth,
      &atmd::ControllerConfig::tuner_reflex_beta_rel,
      &atmd::ControllerConfig::tuner_reflex_holdoff_s};
  int accepted = 0, tuned = 0;
  const int kRuns = 400;
  for (int run = 0; run < kRuns; ++run) {
    atmd::ControllerConfig c = atmd::rig_controller_defaults();
    for (auto m : doubles)
      if (rng() % 3 == 0) c.*m *= scale(rng);
    c.feedback = rng() & 1 ? atmd::Feedback::Position : atmd::Feedback::Acceleration;
    c.measurement = rng() & 1 ? atmd::Measurement::Relative : atmd::Measurement::Absolute;
    c.actuator = rng() & 1 ? atmd::Actuator::VcmCurrentAmplifier : atmd::Actuator::IdealForce;
    c.chain_compensation = (rng() & 3) != 0;
    c.beta_poly.assign(1 + rng() % 4, 0.0);
    for (double& b : c.beta_poly) b = coef(rng);
    if (rng() & 1) c.lpf_lead = 0.5 * scale(rng);  // else derived from the chain
    if (rng() & 1) c.lpf_lag = 1e-4 * scale(rng);
    c.ref_prefilter_shift = static_cast<int>(rng() % 13);
    c.period_average = 1 + static_cast<int>(rng() % 8);
    c.tuner_enable = (rng() & 1) != 0;  // its fields are 0 when off, on both sides
    if (c.tuner_enable) {
      for (auto m : tuner_doubles)
        if (rng() % 2 == 0) c.*m *= scale(rng);
      c.tuner_step = std::min(c.tuner_step, 1.0);
      c.tuner_periods = 2 + static_cast<int>(rng() % 40);
      c.tuner_max_periods = c.tuner_periods << (rng() % 7);
      c.tuner_settle_periods = static_cast<int>(rng() % 20);
    }
    CoreConfig host;
    try {
      host = pack_config<DefaultFormats>(c, (rng() & 1) != 0);
    } catch (const atmd::InputError&) {
      continue;  // the host refuses it; the core would too (checked elsewhere)
    }
    ++accepted;
    tuned += host.tuner.enable;
    EXPECT_EQ(driver_words(physical_config(c, host.enable)), config_words(host)) << "run " << run;
  }
  // Most draws are valid: the comparison is not vacuous.
  EXPECT_GE(accepted, kRuns * 3 / 4);
  EXPECT_GE(tuned, kRuns / 4) << "too few draws with the tuner on";
}

// The quantizer against the core's own types: values on and between the
// LSBs, exact ties, both signs, near and beyond each format's bounds. The
// reference is the type widened by two integer bits (same fraction and
// rounding): where its value fits the field, the driver writes its bits;
// where it does not (the field's type would saturate), the driver refuses.
template <class T>
void check_format(int quant, bool sgn, std::mt19937_64& rng) {
  const int w = T::width, f = T::width - T::iwidth;
  typedef ap_fixed<T::width + 2, T::iwidth + 2, T::qmode, AP_SAT> Wide;
  const double lsb = std::ldexp(1.0, -f);
  const double hi = sgn ? std::ldexp(1.0, T::iwidth - 1) : std::ldexp(1.0, T::iwidth);
  const double lo = sgn ? -hi : 0.0;
  std::vector<double> v = {
      0.0,        lsb,         -lsb,     0.5 * lsb,      -0.5 * lsb, 1.5 * lsb, -1.5 * lsb,
      0.49 * lsb, -0.51 * lsb, hi - lsb, hi - 0.5 * lsb, hi,         lo,        lo - 0.5 * lsb,
      lo - lsb,   1e-300,      -1e-300,  2 * hi,         -2 * hi,    8 * hi};
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> ex(-f - 4, T::iwidth + 1);
  for (int k = 0; k < 20000; ++k) v.push_back(std::ldexp(u(rng), ex(rng)));
  for (int k = 0; k < 2000; ++k)  // exact ties of the LSB
    v.push_back((std::floor(u(rng) * 1e6) + 0.5) * lsb);
  typedef __int128 i128;
  const i128 max_raw = sgn ? (i128(1) << (w - 1)) - 1 : (i128(1) << w) - 1;
  const i128 min_raw = sgn ? -(i128(1) << (w - 1)) : 0;
  int in_range = 0, refused = 0;
  for (double x : v) {
    std::uint64_t bits = 0;
    const int r = atmd_field_bits(x, w, f, sgn ? 1 : 0, quant, &bits);
    const i128 raw = static_cast<i128>(atmd_raw(Wide(x)));
    if (raw >= min_raw && raw <= max_raw) {
      ++in_range;
      ASSERT_EQ(r, ATMD_OK) << "x = " << x << " in a " << w << "-bit Q" << T::iwidth << "." << f;
      const std::uint64_t mask = w < 64 ? (std::uint64_t(1) << w) - 1 : ~std::uint64_t(0);
      EXPECT_EQ(bits, static_cast<std::uint64_t>(raw) & mask) << "x = " << x;
      // And the field's own type gives the same bits.
      EXPECT_EQ(bits, static_cast<std::uint64_t>(atmd_raw(T(x))) & mask) << "x = " << x;
    } else {
      ++refused;
      EXPECT_EQ(r, ATMD_E_RANGE) << "x = " << x << " beyond a " << w << "-bit Q" << T::iwidth << "."
                                 << f;
    }
  }
  EXPECT_GT(in_range, 10000);
  EXPECT_GT(refused, 100);
}

TEST(Driver, FieldBitsEqualTheCoreTypes) {
  std::mt19937_64 rng(7);
  check_format<DefaultFormats::slow_t>(ATMD_QUANT_ROUND, true, rng);
  check_format<DefaultFormats::freq_t>(ATMD_QUANT_ROUND, true, rng);
  check_format<DefaultFormats::period_t>(ATMD_QUANT_ROUND, true, rng);
  check_format<DefaultFormats::force_t>(ATMD_QUANT_ROUND, true, rng);
  check_format<DefaultFormats::ramp_t>(ATMD_QUANT_ROUND, false, rng);
  check_format<DefaultFormats::adc_t>(ATMD_QUANT_FLOOR, true, rng);
}

TEST(Driver, FieldBitsRefuseWhatDoesNotFit) {
  std::uint64_t b = 0;
  EXPECT_EQ(atmd_field_bits(std::nan(""), 64, 44, 1, ATMD_QUANT_ROUND, &b), ATMD_E_RANGE);
  EXPECT_EQ(atmd_field_bits(INFINITY, 64, 44, 1, ATMD_QUANT_ROUND, &b), ATMD_E_RANGE);
  EXPECT_EQ(atmd_field_bits(524288.0, 64, 44, 1, ATMD_QUANT_ROUND, &b), ATMD_E_RANGE);  // 2^19
  EXPECT_EQ(atmd_field_bits(-524288.0, 64, 44, 1, ATMD_QUANT_ROUND, &b), ATMD_OK);      // -2^19
  EXPECT_EQ(b, std::uint64_t(1) << 63);
  EXPECT_EQ(atmd_field_bits(1.5, 8, 0, 0, ATMD_QUANT_WHOLE, &b), ATMD_E_RANGE);  // a count
  EXPECT_EQ(atmd_field_bits(256.0, 8, 0, 0, ATMD_QUANT_WHOLE, &b), ATMD_E_RANGE);
  EXPECT_EQ(atmd_field_bits(255.0, 8, 0, 0, ATMD_QUANT_WHOLE, &b), ATMD_OK);
  EXPECT_EQ(b, 255u);
  EXPECT_EQ(atmd_field_bits(-1.0, 8, 0, 0, ATMD_QUANT_WHOLE, &b), ATMD_E_RANGE);
  EXPECT_EQ(atmd_field_bits(1.0, 0, 0, 0, ATMD_QUANT_WHOLE, &b), ATMD_E_RANGE);  // no such width
  EXPECT_EQ(atmd_field_bits(1.0, 8, 0, 0, ATMD_QUANT_WHOLE, nullptr), ATMD_E_RANGE);
}

// A bad physical value: an error naming its key, never a register image.
TEST(Driver, BadValuesAreNamed) {
  struct Case {
    const char* key;
    void (*apply)(atmd_physical_config&);
  } cases[] = {
      {"k2", [](atmd_physical_config& p) { p.k2 = std::nan(""); }},
      {"Ts", [](atmd_physical_config& p) { p.Ts = 0.0; }},
      {"fa_hz", [](atmd_physical_config& p) { p.fa_hz = -50.0; }},
      {"beta_poly", [](atmd_physical_config& p) { p.beta_poly_terms = 5; }},
      {"beta_poly", [](atmd_physical_config& p) { p.beta_poly[0] = INFINITY; }},
      {"ref_timeout_s", [](atmd_physical_config& p) { p.ref_timeout_s = 1.0; }},  // 50 000
      {"sensor_hold_s", [](atmd_physical_config& p) { p.sensor_hold_s = 2.0; }},  // 100 000
      {"ref_prefilter_shift", [](atmd_physical_config& p) { p.ref_prefilter_shift = 16; }},
      {"coil_R", [](atmd_physical_config& p) { p.coil_R = -p.amp_Kp; }},
      // The limit in DAC full scale beyond its Q8.40 field.
      {"limit", [](atmd_physical_config& p) { p.i_limit_a = 1e3; }},
      // k2 Cx beyond Q20.44.
      {"k2_n", [](atmd_physical_config& p) { p.k2 = 1e12; }},
  };
  for (const Case& c : cases) {
    atmd_physical_config p = atmd_rig_default_config;
    c.apply(p);
    atmd_config_image img;
    atmd_error err{};
    const int r = atmd_pack(&p, &img, &err);
    EXPECT_TRUE(r == ATMD_E_UNITS || r == ATMD_E_RANGE) << c.key << ": " << r;
    ASSERT_NE(err.field, nullptr) << c.key;
    EXPECT_STREQ(err.field, c.key);
    EXPECT_NE(err.message, nullptr);
  }
  atmd_config_image img;
  EXPECT_EQ(atmd_pack(nullptr, &img, nullptr), ATMD_E_ARG);
  EXPECT_EQ(atmd_pack(&atmd_rig_default_config, nullptr, nullptr), ATMD_E_ARG);
  // The host reports the same key for the timeout (its message is the C one).
  atmd::ControllerConfig c = atmd::rig_controller_defaults();
  c.ref_timeout_s = 1.0;
  try {
    (void)pack_config<DefaultFormats>(c);
    ADD_FAILURE() << "a 50 000-period timeout was packed";
  } catch (const atmd::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ref_timeout_s"), std::string::npos) << e.what();
  }
}

// A modelled register file: ID, VERSION, STATUS, PERIODS, a trace register
// and the shadow, with every access logged.
struct FakeCore {
  std::map<std::uint32_t, std::uint32_t> reg;
  std::vector<std::pair<char, std::uint32_t> > log;  // 'r' / 'w', offset
  bool refuse_writes = false;
  FakeCore() {
    reg[ATMD_REG_ID] = ATMD_ID_VALUE;
    reg[ATMD_REG_VERSION] = ATMD_REGMAP_VERSION;
  }
  static std::uint32_t read32(void* ctx, std::uint32_t off) {
    auto* f = static_cast<FakeCore*>(ctx);
    f->log.emplace_back('r', off);
    return f->reg[off];
  }
  static int write32(void* ctx, std::uint32_t off, std::uint32_t v) {
    auto* f = static_cast<FakeCore*>(ctx);
    f->log.emplace_back('w', off);
    if (f->refuse_writes) return 1;
    f->reg[off] = v;
    return 0;
  }
  atmd_bus bus() { return atmd_bus{read32, write32, this}; }
  int writes() const {
    int n = 0;
    for (const auto& e : log) n += e.first == 'w';
    return n;
  }
};

TEST(Driver, InitChecksIdAndVersion) {
  FakeCore core;
  atmd_bus bus = core.bus();
  atmd_dev dev;
  EXPECT_EQ(atmd_init(&dev, &bus), ATMD_OK);
  EXPECT_EQ(dev.version, ATMD_REGMAP_VERSION);
  core.reg[ATMD_REG_VERSION] = ATMD_REGMAP_VERSION + 1;
  EXPECT_EQ(atmd_init(&dev, &bus), ATMD_E_ID);
  core.reg[ATMD_REG_VERSION] = ATMD_REGMAP_VERSION;
  core.reg[ATMD_REG_ID] = 0xFFFFFFFFu;  // nothing at that address
  EXPECT_EQ(atmd_init(&dev, &bus), ATMD_E_ID);
  EXPECT_EQ(atmd_init(nullptr, &bus), ATMD_E_ARG);
  atmd_bus none{nullptr, nullptr, nullptr};
  EXPECT_EQ(atmd_init(&dev, &none), ATMD_E_ARG);
}

TEST(Driver, ShadowWritesWaitForAPendingCommit) {
  FakeCore core;
  atmd_bus bus = core.bus();
  atmd_dev dev;
  ASSERT_EQ(atmd_init(&dev, &bus), ATMD_OK);
  atmd_config_image img;
  ASSERT_EQ(atmd_pack(&atmd_rig_default_config, &img, nullptr), ATMD_OK);
  core.reg[ATMD_REG_STATUS] = ATMD_STATUS_COMMIT_PENDING;
  EXPECT_EQ(atmd_write_shadow(&dev, &img), ATMD_E_BUSY);
  EXPECT_EQ(core.writes(), 0);  // nothing half written
  core.reg[ATMD_REG_STATUS] = 0;
  EXPECT_EQ(atmd_write_shadow(&dev, &img), ATMD_OK);
  EXPECT_EQ(core.writes(), static_cast<int>(ATMD_CONFIG_WORDS));
  for (unsigned k = 0; k < ATMD_CONFIG_WORDS; ++k)
    EXPECT_EQ(core.reg[ATMD_CONFIG_BASE + 4 * k], img.w[k]) << k;
  core.refuse_writes = true;  // SLVERR from the bus
  EXPECT_EQ(atmd_write_shadow(&dev, &img), ATMD_E_BUS);
}

TEST(Driver, CommitVerdicts) {
  FakeCore core;
  atmd_bus bus = core.bus();
  atmd_dev dev;
  atmd_error err{};
  ASSERT_EQ(atmd_init(&dev, &bus), ATMD_OK);
  ASSERT_EQ(atmd_commit(&dev), ATMD_OK);
  EXPECT_EQ(core.reg[ATMD_REG_CTRL], ATMD_CTRL_COMMIT);
  core.reg[ATMD_REG_STATUS] = ATMD_STATUS_COMMIT_PENDING;
  EXPECT_EQ(atmd_commit_result(&dev, &err), ATMD_E_PENDING);
  EXPECT_EQ(atmd_commit_wait(&dev, 5, &err), ATMD_E_TIMEOUT);
  // Applied.
  core.reg[ATMD_REG_STATUS] = 0;
  EXPECT_EQ(atmd_commit_result(&dev, &err), ATMD_OK);
  // Rejected, with the rule.
  ASSERT_EQ(atmd_commit(&dev), ATMD_OK);
  core.reg[ATMD_REG_STATUS] = ATMD_STATUS_CONFIG_REJECTED;
  core.reg[ATMD_REG_CONFIG_REJECT_REASON] = 1;
  EXPECT_EQ(atmd_commit_wait(&dev, 5, &err), ATMD_E_REJECTED);
  EXPECT_EQ(err.reject_reason, 1u);
  EXPECT_EQ(std::string(err.message), std::string(atmd_reject_reason_text(1)));
  // Cancelled by a RESTART.
  ASSERT_EQ(atmd_commit(&dev), ATMD_OK);
  core.reg[ATMD_REG_STATUS] = ATMD_STATUS_COMMIT_CANCELLED;
  EXPECT_EQ(atmd_commit_result(&dev, &err), ATMD_E_CANCELLED);
  // RESTART | LOAD: the verdict waits for a period.
  core.reg[ATMD_REG_STATUS] = ATMD_STATUS_CONFIG_REJECTED;  // the previous verdict, stale
  core.reg[ATMD_REG_PERIODS] = 41;
  ASSERT_EQ(atmd_restart(&dev, 1), ATMD_OK);
  EXPECT_EQ(core.reg[ATMD_REG_CTRL], ATMD_CTRL_RESTART | ATMD_CTRL_LOAD);
  EXPECT_EQ(atmd_commit_result(&dev, &err), ATMD_E_PENDING);
  core.reg[ATMD_REG_PERIODS] = 42;
  core.reg[ATMD_REG_STATUS] = 0;
  EXPECT_EQ(atmd_commit_result(&dev, &err), ATMD_OK);
  ASSERT_EQ(atmd_restart(&dev, 0), ATMD_OK);
  EXPECT_EQ(core.reg[ATMD_REG_CTRL], ATMD_CTRL_RESTART);
}

TEST(Driver, RejectReasonsNameTheRules) {
  // Every rule's text is the register map's (generated from one table).
  for (int k = 0; k < cfgcheck::kRuleCount; ++k) {
    const std::string t = atmd_reject_reason_text(static_cast<std::uint32_t>(k + 1));
    EXPECT_EQ(t.rfind(cfgcheck::kFieldNames[cfgcheck::kRules[k].field], 0), 0u)
        << k + 1 << ": " << t;
  }
  EXPECT_NE(std::string(atmd_reject_reason_text(ATMD_REJECT_HALF_WRITTEN)).find("one word"),
            std::string::npos);
  EXPECT_STREQ(atmd_reject_reason_text(cfgcheck::kRuleCount + 1), "unknown reason");
  for (int code = -9; code <= 1; ++code) EXPECT_STRNE(atmd_strerror(code), "unknown error") << code;
}

TEST(Driver, TraceReadsLowWordFirstAndSignExtends) {
  FakeCore core;
  atmd_bus bus = core.bus();
  atmd_dev dev;
  ASSERT_EQ(atmd_init(&dev, &bus), ATMD_OK);
  // fe = 50.25 Hz in Q8.32 (40 bits); g_p = -1.5 in Q8.40 (48 bits, negative).
  const std::uint64_t fe = static_cast<std::uint64_t>(50.25 * 4294967296.0);
  core.reg[ATMD_REG_FE] = static_cast<std::uint32_t>(fe);
  core.reg[ATMD_REG_FE + 4] = static_cast<std::uint32_t>(fe >> 32);
  const std::uint64_t gp =
      static_cast<std::uint64_t>(static_cast<std::int64_t>(-1.5 * 1099511627776.0)) &
      0xFFFFFFFFFFFFull;
  core.reg[ATMD_REG_G_P] = static_cast<std::uint32_t>(gp);
  core.reg[ATMD_REG_G_P + 4] = static_cast<std::uint32_t>(gp >> 32);  // 16 bits, sign in bit 15
  core.reg[ATMD_REG_ENGINE_CYCLES] = 8402;
  core.log.clear();
  atmd_trace t;
  ASSERT_EQ(atmd_read_trace(&dev, &t), ATMD_OK);
  EXPECT_EQ(t.fe, 50.25);
  EXPECT_EQ(t.g_p, -1.5);
  EXPECT_EQ(t.engine_cycles, 8402u);
  // Each 64-bit value: its low word read just before its high word.
  for (std::uint32_t a :
       {ATMD_REG_FE, ATMD_REG_PERIOD, ATMD_REG_G_P, ATMD_REG_G_V, ATMD_REG_BETA}) {
    size_t k = 0;
    while (k < core.log.size() && core.log[k].second != a) ++k;
    ASSERT_LT(k + 1, core.log.size()) << a;
    EXPECT_EQ(core.log[k + 1].second, a + 4) << a;
  }
  EXPECT_EQ(atmd_set_watchdog(&dev, 4000), ATMD_OK);
  EXPECT_EQ(core.reg[ATMD_REG_WATCHDOG], 4000u);
  EXPECT_EQ(atmd_set_watchdog(&dev, 1u << 24), ATMD_E_ARG);  // the register's 24 bits
}

// The Linux back end on a regular file (what mmap does for /dev/mem or UIO,
// less the hardware): init reads the ID through the mapping, the shadow
// lands at the register offsets.
TEST(Driver, LinuxBackEndMapsTheWindow) {
  char path[] = "/tmp/atmd_driver_test_XXXXXX";
  const int fd = mkstemp(path);
  ASSERT_GE(fd, 0);
  std::vector<std::uint32_t> window(ATMD_WINDOW_BYTES / 4, 0);
  window[ATMD_REG_ID / 4] = ATMD_ID_VALUE;
  window[ATMD_REG_VERSION / 4] = ATMD_REGMAP_VERSION;
  ASSERT_EQ(write(fd, window.data(), ATMD_WINDOW_BYTES), static_cast<ssize_t>(ATMD_WINDOW_BYTES));
  close(fd);
  atmd_linux_map map;
  ASSERT_EQ(atmd_linux_open(&map, path, 0), 0) << std::strerror(errno);
  atmd_bus bus = atmd_linux_bus(&map);
  atmd_dev dev;
  ASSERT_EQ(atmd_init(&dev, &bus), ATMD_OK);
  atmd_config_image img;
  ASSERT_EQ(atmd_pack(&atmd_rig_default_config, &img, nullptr), ATMD_OK);
  ASSERT_EQ(atmd_write_shadow(&dev, &img), ATMD_OK);
  ASSERT_EQ(atmd_commit(&dev), ATMD_OK);
  EXPECT_EQ(bus.write32(bus.ctx, ATMD_WINDOW_BYTES, 0), -1);  // beyond the window: refused
  atmd_linux_close(&map);
  std::FILE* f = std::fopen(path, "rb");
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(std::fread(window.data(), 4, window.size(), f), window.size());
  std::fclose(f);
  std::remove(path);
  for (unsigned k = 0; k < ATMD_CONFIG_WORDS; ++k)
    EXPECT_EQ(window[ATMD_CONFIG_BASE / 4 + k], img.w[k]) << k;
  EXPECT_EQ(window[ATMD_REG_CTRL / 4], ATMD_CTRL_COMMIT);
  // Errors: a missing device, an offset that is not a page multiple.
  EXPECT_EQ(atmd_linux_open(&map, "/nonexistent/uio0", 0), -1);
  EXPECT_EQ(errno, ENOENT);
  EXPECT_EQ(atmd_linux_open(&map, path, 100), -1);
  EXPECT_EQ(errno, EINVAL);
}

}  // namespace
}  // namespace atmd_hls
