// SPDX-License-Identifier: Apache-2.0
#include "host/register_map.hpp"

#include <cctype>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "atmd_core.hpp"
#include "coefficient_engine.hpp"
#include "controller/controller_config.hpp"
#include "host/pack_config.hpp"

namespace atmd_hls {
namespace {

std::uint64_t low_bits(std::int64_t v, int w) {
  const std::uint64_t u = static_cast<std::uint64_t>(v);
  return w >= 64 ? u : (u & ((std::uint64_t(1) << w) - 1));
}

// A fixed-point field's format and quantization, from its type in CoreConfig:
// the driver's generated table (atmd_config_fields.h) quantizes a double as
// the type's assignment does.
template <class T>
struct FieldFormat;
template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>
struct FieldFormat<ap_fixed<W, I, Q, O, N> > {
  static constexpr int width = W, frac = W - I;
  static constexpr int quant = Q == AP_RND ? kQuantRound : Q == AP_TRN ? kQuantFloor : -1;
};
template <int W, int I, ap_q_mode Q, ap_o_mode O, int N>
struct FieldFormat<ap_ufixed<W, I, Q, O, N> > {
  static constexpr int width = W, frac = W - I;
  static constexpr int quant = Q == AP_RND ? kQuantRound : Q == AP_TRN ? kQuantFloor : -1;
};
template <class T>
constexpr int checked_frac(int w) {
  return FieldFormat<T>::width == w && FieldFormat<T>::quant >= 0 ? FieldFormat<T>::frac : -1;
}
#define ATMD_FMT(member) std::remove_cv_t<std::remove_reference_t<decltype(member)> >

#define ATMD_FIELD(name, w, s, fmt, doc)                                                         \
  ConfigField {                                                                                  \
#name, w, s, fmt, doc,                                                                       \
        [](const CoreConfig&                                                                     \
               c) { return low_bits(static_cast<std::int64_t>(atmd_raw(c.name)), w); },          \
        checked_frac<ATMD_FMT(CoreConfig{}.name)>(w), FieldFormat<ATMD_FMT(CoreConfig{}.name)>::quant \
  }
#define ATMD_FLAG(name, doc)                                                                       \
  ConfigField {                                                                                    \
#name, 1, false, "bit", doc, [](const CoreConfig& c) { return std::uint64_t(c.name ? 1 : 0); }, \
        0, kQuantWhole                                                                             \
  }
#define ATMD_UINT(name, w, doc)                                                             \
  ConfigField {                                                                             \
#name, w, false, "uint", doc, [](const CoreConfig& c) { return std::uint64_t(c.name); }, 0, \
        kQuantWhole                                                                         \
  }
// A field of the self-tuner's configuration (CoreConfig::tuner), named tuner_<member>.
#define ATMD_TUNER_FIELD(member, w, s, fmt, doc)                                             \
  ConfigField {                                                                              \
    "tuner_" #member, w, s, fmt, doc,                                                        \
        [](const CoreConfig& c) {                                                            \
          return low_bits(static_cast<std::int64_t>(atmd_raw(c.tuner.member)), w);           \
        },                                                                                   \
        checked_frac<ATMD_FMT(CoreConfig{}.tuner.member)>(w),                                \
        FieldFormat<ATMD_FMT(CoreConfig{}.tuner.member)>::quant                              \
  }
#define ATMD_TUNER_UINT(member, w, doc)                                                          \
  ConfigField {                                                                                  \
    "tuner_" #member, w, false, "uint", doc,                                                     \
        [](const CoreConfig& c) { return std::uint64_t(c.tuner.member); }, 0, kQuantWhole        \
  }
#define ATMD_BETA(i)                                                                       \
  ConfigField {                                                                            \
    "beta_poly" #i, 64, true, "Q20.44", "eq. 9 coefficient b" #i " w0 Cx [per Hz^" #i "]", \
        [](const CoreConfig& c) {                                                          \
          return low_bits(static_cast<std::int64_t>(atmd_raw(c.beta_poly[i])), 64);        \
        },                                                                                 \
        checked_frac<CoreConfig::slow_t>(64), FieldFormat<CoreConfig::slow_t>::quant       \
  }

std::vector<ConfigField> layout() {
  std::vector<ConfigField> f = {
      ATMD_FLAG(enable, "master enable; 0 ramps the output down"),
      ATMD_FLAG(position_feedback, "1: gamma (position) feedback, 0: alpha (acceleration)"),
      ATMD_FLAG(relative, "1: relative x2 - x1, 0: absolute x2"),
      ATMD_FLAG(vcm, "1: current amplifier and coil, 0: ideal force actuator"),
      ATMD_FLAG(chain_compensation, "1: gains corrected for the chain, 0: the literal law"),
      ATMD_FIELD(theta0, 64, true, "Q20.44", "w0 Ts [rad]"),
      ATMD_FIELD(fs_hz, 64, true, "Q20.44", "sample rate 1/Ts [Hz]"),
      ATMD_FIELD(theta_lat, 64, true, "Q20.44", "w0 t_latency [rad]"),
      ATMD_FIELD(wac_n, 64, true, "Q20.44", "accelerometer AC corner / 50 Hz"),
      ATMD_FIELD(ref_hysteresis, 24, true, "Q1.23", "reference hysteresis [ref FS]"),
      ATMD_UINT(period_average, 8, "periods averaged, 1..8"),
      ATMD_UINT(timeout_samples, 32, "no crossing this long: reference lost [samples], < 32768"),
      ATMD_FIELD(period_min, 48, true, "Q16.32", "shortest accepted period [samples]"),
      ATMD_FIELD(period_max, 48, true, "Q16.32", "longest accepted period [samples]"),
      ATMD_FIELD(fa_hz, 40, true, "Q8.32", "passive tuning fa [Hz]"),
      ATMD_FIELD(k2_n, 64, true, "Q20.44", "k2 Cx"),
      ATMD_FIELD(m2_n, 64, true, "Q20.44", "m2 w0^2 Cx"),
      ATMD_FIELD(fa_inv2, 64, true, "Q20.44", "1 / fa^2 [1/Hz^2]"),
      ATMD_BETA(0),
      ATMD_BETA(1),
      ATMD_BETA(2),
      ATMD_BETA(3),
      ATMD_FIELD(beta_center, 64, true, "Q20.44", "eq. 9 centre frequency [Hz]"),
      ATMD_FIELD(amp_dc, 64, true, "Q20.44", "Kp / (R + Kp)"),
      ATMD_FIELD(tau_n, 64, true, "Q20.44", "w0 L / (R + Kp)"),
      ATMD_FIELD(bemf_n, 64, true, "Q20.44", "w0 Kf^2 / (R + Kp) Cx"),
      ATMD_FIELD(hpf_x, 64, true, "Q20.44", "2 pi f_hp Ts, in (0, 1)"),
      ATMD_FIELD(lpf_lead_n, 64, true, "Q20.44", "low-pass rule lead / 50 Hz"),
      ATMD_FIELD(lpf_lag_n, 64, true, "Q20.44", "low-pass rule lag 50 Hz"),
      ATMD_FIELD(lpf_k_min, 64, true, "Q20.44", "tan(pi fc_min Ts)"),
      ATMD_FIELD(lpf_k_max, 64, true, "Q20.44", "tan(pi fc_max Ts)"),
      ATMD_FIELD(window_lo, 40, true, "Q8.32", "control window low edge [Hz]"),
      ATMD_FIELD(window_hi, 40, true, "Q8.32", "control window high edge [Hz]"),
      ATMD_FIELD(window_edge_tol, 40, true, "Q8.32", "edge tolerance [Hz]"),
      ATMD_FIELD(window_hysteresis, 40, true, "Q8.32", "window hysteresis [Hz], >= edge tolerance"),
      ATMD_FIELD(ramp_step, 32, false, "UQ1.31", "Ts / ramp_time"),
      ATMD_FIELD(m1_n, 64, true, "Q20.44", "guard m1 w0^2 Cx"),
      ATMD_FIELD(c1_n, 64, true, "Q20.44", "guard c1 w0 Cx"),
      ATMD_FIELD(k1_n, 64, true, "Q20.44", "guard k1 Cx"),
      ATMD_FIELD(c2_n, 64, true, "Q20.44", "guard c2 w0 Cx"),
      ATMD_FIELD(sigma_n, 64, true, "Q20.44", "guard decay margin sigma / w0"),
      ATMD_FIELD(limit, 48, true, "Q8.40", "command limit [DAC FS]"),
      // Map version 2: appended, so the earlier fields keep their addresses.
      ATMD_UINT(ref_prefilter_shift, 4, "reference low-pass gain 2^-shift, 0..12 (0: off)"),
      ATMD_UINT(sensor_stuck_periods, 16, "accelerometer code unchanged this long: stuck, >= 16"),
      ATMD_UINT(sensor_hold_periods, 16, "sensor fault held after the last faulty period, >= 1"),
      // Map version 4: the self-tuner (hls/tuner.hpp, host/tuner_config.hpp),
      // appended. Its relative, fs_hz, window and absorber values are the
      // core's fields above. Its rules hold only with tuner_enable set.
      ConfigField{"tuner_enable", 1, false, "bit", "1: the self-tuner learns and corrects",
                  [](const CoreConfig& c) { return std::uint64_t(c.tuner.enable ? 1 : 0); }, 0,
                  kQuantWhole},
      ATMD_TUNER_FIELD(phase_rate, 64, false, "UQ34.30", "Ts 2^48 [2^-48 turns per Hz]"),
      ATMD_TUNER_FIELD(quarter_bin, 40, true, "Q8.32", "a quarter of the bin width [Hz]"),
      ATMD_TUNER_FIELD(inv_bin, 64, true, "Q20.44", "1 / bin width [1/Hz]"),
      ATMD_TUNER_UINT(bins, 16, "bins over the window, 2..257"),
      ATMD_TUNER_UINT(periods, 16, "shortest lock-in [excitation periods], >= 2"),
      ATMD_TUNER_UINT(max_periods, 16, "longest lock-in [periods], tuner_periods..4096"),
      ATMD_TUNER_UINT(settle_periods, 16, "periods skipped after a restart of the lock-in, <= 1000"),
      ATMD_TUNER_UINT(holdoff_samples, 32, "engaged samples before the growth reflex is armed"),
      ATMD_TUNER_FIELD(step, 64, true, "Q20.44", "Newton step, (0, 1]"),
      ATMD_TUNER_FIELD(noise_c2, 64, true, "Q20.44", "noise gate c_m^2 (atmd_tuner_gate_c2), >= 0"),
      ATMD_TUNER_FIELD(max_step, 64, true, "Q20.44", "largest update |d| [gamma_n units], > 0"),
      ATMD_TUNER_FIELD(max_s, 64, true, "Q20.44", "stiffness correction bound [gamma_n units], > 0"),
      ATMD_TUNER_FIELD(max_b, 64, true, "Q20.44", "beta correction bound [beta_n units], > 0"),
      ATMD_TUNER_FIELD(reflex_beta, 64, true, "Q20.44", "damping a growth reflex adds [beta_n units]"),
      ATMD_TUNER_FIELD(growth, 32, false, "UQ4.28", "block power ratio that fires the reflex"),
      ATMD_TUNER_FIELD(slew_step, 64, true, "Q20.44",
                       "correction slew per period [gamma_n units], > 0"),
      // Map version 5: appended.
      ATMD_TUNER_FIELD(shrink_ratio, 64, true, "Q20.44",
                       "s^2 / c_m^2 (atmd_tuner_shrink_ratio): a step shrinks by 1 - this noise_c2 q, [0, 1]"),
  };
  int word = 0;
  for (ConfigField& x : f) {
    x.address = kRegConfigBase + 4u * static_cast<std::uint32_t>(word);
    x.lsb = 32 * word;
    word += (x.width + 31) / 32;
  }
  return f;
}

#undef ATMD_FIELD
#undef ATMD_FLAG
#undef ATMD_UINT
#undef ATMD_BETA
#undef ATMD_TUNER_FIELD
#undef ATMD_TUNER_UINT
#undef ATMD_FMT

// snake_case -> CamelCase, the RTL's parameter style.
std::string camel(const std::string& s) {
  std::string r;
  bool up = true;
  for (char ch : s) {
    if (ch == '_') {
      up = true;
      continue;
    }
    r += up ? static_cast<char>(std::toupper(static_cast<unsigned char>(ch))) : ch;
    up = false;
  }
  return r;
}

std::string upper(const std::string& s) {
  std::string r;
  for (char ch : s) r += static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return r;
}

std::string lower(const std::string& s) {
  std::string r;
  for (char ch : s) r += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return r;
}

std::string hex(std::uint64_t v, int digits) {
  char b[32];
  std::snprintf(b, sizeof b, "%0*llx", digits, static_cast<unsigned long long>(v));
  return b;
}

// A flat vector constant, written as 32-bit words from the top.
std::string words_literal(const std::vector<std::uint32_t>& w) {
  std::ostringstream o;
  o << "{\n";
  for (int k = static_cast<int>(w.size()) - 1; k >= 0; --k)
    o << "    32'h" << hex(w[static_cast<size_t>(k)], 8) << (k > 0 ? "," : "") << "  // word " << k
      << "\n";
  o << "  }";
  return o.str();
}

const char* kGeneratedNote = "Generated by `atmd rtl-generate` from host/register_map.cpp";

// CTRL's bits and TUNER_CTRL's commands, named once for the C header and the
// package (UPPER_CASE for C; the package camel-cases them).
struct NamedValue {
  const char* name;
  std::uint32_t value;
};
const std::vector<NamedValue>& ctrl_bits() {
  static const std::vector<NamedValue> v = {
      {"COMMIT", kCtrlCommit}, {"RESTART", kCtrlRestart}, {"LOAD", kCtrlLoad}};
  return v;
}
const std::vector<NamedValue>& tuner_commands() {
  static const std::vector<NamedValue> v = {{"FREEZE", kTunerCmdFreeze},
                                            {"UNFREEZE", kTunerCmdUnfreeze},
                                            {"RESET_TO_DESIGN", kTunerCmdResetToDesign},
                                            {"READ_BIN", kTunerCmdReadBin},
                                            {"LOAD_BIN", kTunerCmdLoadBin}};
  return v;
}
int bit_index(std::uint32_t one_bit) {
  int i = 0;
  while (one_bit > 1u) {
    one_bit >>= 1;
    ++i;
  }
  return i;
}

}  // namespace

const std::vector<ConfigField>& config_fields() {
  static const std::vector<ConfigField> f = layout();
  return f;
}

int config_word_count() {
  const ConfigField& last = config_fields().back();
  return last.lsb / 32 + (last.width + 31) / 32;
}

std::vector<std::uint32_t> rtl_config_words(const CoreConfig& c) {
  return config_words(c);
}

std::vector<std::uint32_t> config_words(const CoreConfig& c) {
  std::vector<std::uint32_t> w(static_cast<size_t>(config_word_count()), 0);
  for (const ConfigField& f : config_fields()) {
    const std::uint64_t v = f.get(c);
    const size_t k = static_cast<size_t>(f.lsb / 32);
    w[k] = static_cast<std::uint32_t>(v);
    if (f.width > 32) w[k + 1] = static_cast<std::uint32_t>(v >> 32);
  }
  return w;
}

const CoreConfig& reset_config() {
  static const CoreConfig c = [] {
    CoreConfig r = pack_config<DefaultFormats>(atmd::rig_controller_defaults());
    r.enable = false;  // the safe state: no output until software enables it
    return r;
  }();
  return c;
}

const std::vector<StatusRegister>& status_registers() {
  static const std::vector<StatusRegister> r = {
      {"id", kRegId, 32, "uint", "0x41544D44 ('ATMD')"},
      {"version", kRegVersion, 32, "uint", "register map version"},
      {"ctrl", kRegCtrl, 3, "bits",
       "write 1 COMMIT, 2 RESTART, 6 RESTART|LOAD (0: nothing; others SLVERR); reads 0"},
      {"status", kRegStatus, 18, "bits", "flags, see below"},
      {"fe", 0x010, 40, "Q8.32", "measured frequency [Hz] (low word, then high word at +4)"},
      {"period", 0x018, 48, "Q16.32", "averaged period [samples]"},
      {"g_p", 0x020, 48, "Q8.40", "realized primary gain in force"},
      {"g_v", 0x028, 48, "Q8.40", "realized velocity gain in force"},
      {"beta", 0x030, 64, "Q20.44", "beta after the guard, in force"},
      {"engine_cycles", 0x038, 16, "uint", "clocks the coefficient engine took last"},
      {"periods", 0x03C, 32, "uint", "control periods since reset (wraps)"},
      {"strobe_overruns", 0x040, 16, "uint",
       "strobe edges while a sample was in flight (not taken; saturating)"},
      {"config_reject_reason", 0x044, 6, "uint",
       "why the last COMMIT or LOAD was rejected: 0 none, 1..N the first failing range rule "
       "(table below), 63 a two-word field with only one word written since the last COMMIT"},
      {"watchdog", 0x048, 24, "uint",
       "read/write: strobe watchdog timeout [clocks], 4000 after reset, 0 off; not part of the "
       "configuration"},
      // The self-tuner's host commands and status (hls/atmd_core.hpp core_tuner_*).
      {"tuner_ctrl", kRegTunerCtrl, 3, "bits",
       "write 1 freeze, 2 unfreeze, 3 reset to design, 4 read bin tuner_bin into tuner_stiffness "
       "and tuner_beta, 5 load them into it (other values SLVERR); taken between the tuner's "
       "steps, in order with them; reads 1 while a command waits"},
      {"tuner_bin", kRegTunerBin, 9, "uint", "read/write: the table bin of commands 4 and 5"},
      {"tuner_stiffness", kRegTunerStiffness, 64, "Q20.44",
       "read/write: a bin's stiffness correction [gamma_n units] (command 4 reads it, 5 loads it)"},
      {"tuner_beta", kRegTunerBeta, 64, "Q20.44",
       "read/write: a bin's beta correction [beta_n units]"},
      {"tuner_updates", kRegTunerUpdates, 32, "uint", "the tuner's table updates (saturating)"},
      {"tuner_reflexes", 0x06C, 32, "uint", "growth reflexes that changed the table (saturating)"},
      {"tuner_looks", 0x070, 32, "uint", "completed looks (saturating)"},
      {"tuner_status", 0x074, 11, "bits", "bins [8:0] of the table, 9 frozen, 10 a command waits"},
      {"tuner_error_re", 0x078, 64, "Q20.44", "the last look's error E, real part"},
      {"tuner_error_im", 0x080, 64, "Q20.44", "the last look's error E, imaginary part"},
      {"tuner_noise", 0x088, 64, "Q20.44", "the last look's noise ratio q"},
  };
  return r;
}

const std::vector<std::pair<const char*, const char*> >& status_bits() {
  static const std::vector<std::pair<const char*, const char*> > b = {
      {"active", "output ramp > 0"},
      {"limited", "the current limit clipped the command"},
      {"dac_saturated", "the DAC code saturated"},
      {"adc_clip", "an accelerometer code on a rail"},
      {"ref_lost", "no reference crossing within the timeout"},
      {"fe_valid", "the frequency estimate is valid"},
      {"config_rejected", "the last COMMIT or LOAD was invalid and not applied"},
      {"math_error", "the slow path saturated or divided by a non-positive value"},
      {"window_on", "the control window is on"},
      {"engine_busy", "the coefficient engine is running"},
      {"commit_pending",
       "a COMMIT waits for the next period; shadow writes are refused (SLVERR) meanwhile"},
      {"swap_pending", "a computed set waits for its period boundary"},
      {"beta_clamped", "the stability guard clamped beta in the set in force"},
      {"sensor_stuck", "an accelerometer code unchanged for sensor_stuck_periods"},
      {"sensor_fault", "clip or stuck, or held after one: the window is closed"},
      {"strobe_overrun", "a strobe came while a sample was in flight (until RESTART)"},
      {"commit_cancelled", "a RESTART dropped a pending COMMIT (until the next COMMIT)"},
      {"strobe_watchdog",
       "no sample for WATCHDOG clocks: the DAC was stepped to 0 (until a CTRL RESTART)"},
  };
  return b;
}

namespace {

const char* op_name(int op) {
  static const char* n[] = {"mul",       "recip",      "recip_signed", "quant", "branch_gt",
                            "branch_le", "branch_cfg", "jump",         "halt"};
  return op >= 0 && op <= 8 ? n[op] : "?";
}

// The config field behind each engine input, for the generated operand mux.
struct EngineInputField {
  int index;
  const char* field;
};
const EngineInputField kEngineInputs[] = {{engine::kTheta0, "theta0"},
                                          {engine::kThetaLat, "theta_lat"},
                                          {engine::kWac, "wac_n"},
                                          {engine::kK2, "k2_n"},
                                          {engine::kM2, "m2_n"},
                                          {engine::kFaInv2, "fa_inv2"},
                                          {engine::kBeta0, "beta_poly0"},
                                          {engine::kBeta1, "beta_poly1"},
                                          {engine::kBeta2, "beta_poly2"},
                                          {engine::kBeta3, "beta_poly3"},
                                          {engine::kBetaCenter, "beta_center"},
                                          {engine::kAmpDc, "amp_dc"},
                                          {engine::kTau, "tau_n"},
                                          {engine::kBemf, "bemf_n"},
                                          {engine::kHpfX, "hpf_x"},
                                          {engine::kLead, "lpf_lead_n"},
                                          {engine::kLag, "lpf_lag_n"},
                                          {engine::kKMin, "lpf_k_min"},
                                          {engine::kKMax, "lpf_k_max"},
                                          {engine::kM1, "m1_n"},
                                          {engine::kC1, "c1_n"},
                                          {engine::kK1, "k1_n"},
                                          {engine::kC2, "c2_n"},
                                          {engine::kSigma, "sigma_n"}};
// The RTL tells the port operands (fe, the tuner's correction) apart by
// their low four bits (atmd_coefficient_engine's operand mux).
static_assert((engine::kCorrStiff & 15) != (engine::kFe & 15) &&
                  (engine::kCorrBeta & 15) != (engine::kFe & 15) &&
                  (engine::kCorrStiff & 15) != (engine::kCorrBeta & 15),
              "engine port operands: distinct low bits");
const char* kCfgBitFields[] = {"position_feedback", "relative", "vcm", "chain_compensation"};

// The fields the RTL keeps in flops, in the configuration vector in force:
// every field but the engine's inputs, which live in its input banks
// (atmd_coefficient_engine), and theta0 besides, which the engine's gain
// output is.
bool core_reads_field(const std::string& name) {
  if (name == "theta0") return true;
  // The self-tuner's absorber values (with_shared_tuner_fields): in flops too.
  if (name == "k2_n" || name == "m2_n" || name == "c2_n") return true;
  for (const EngineInputField& e : kEngineInputs)
    if (name == e.field) return false;
  return true;
}

}  // namespace

std::string rtl_package_sv() {
  std::ostringstream o;
  o << "// SPDX-License-Identifier: Apache-2.0\n";
  o << "// " << kGeneratedNote << ", hls/coefficient_program.hpp,\n"
    << "// hls/coefficient_engine.hpp and hls/atmd_core.hpp; do not edit.\n"
    << "// Every constant the RTL shares with the HLS model. Yosys 0.23 takes no\n"
    << "// import, so the RTL names them atmd_pkg::Name; port widths use the macro\n"
    << "// of atmd_regmap_defines.svh (no package names in port lists either).\n"
    << "// The configuration is one flat vector of 32-bit words (word k at address\n"
    << "// 0x" << hex(kRegConfigBase, 3)
    << " + 4 k); each field starts a word, at bit Cfg<Name>Lsb.\n"
    << "package atmd_pkg;\n\n"
    << "  // A module uses only some of the package's names.\n"
    << "  /* verilator lint_off UNUSEDPARAM */\n\n";
  o << "  // Register map\n";
  o << "  localparam int RegmapVersion = " << kRegmapVersion << ";\n";
  o << "  localparam logic [31:0] RegIdValue = 32'h" << hex(kIdValue, 8) << ";\n";
  for (const StatusRegister& r : status_registers())
    o << "  localparam logic [11:0] Reg" << camel(r.name) << "Addr = 12'h" << hex(r.address, 3)
      << ";\n";
  o << "  localparam logic [11:0] RegConfigBase = 12'h" << hex(kRegConfigBase, 3) << ";\n";
  o << "  localparam logic [23:0] WatchdogDefault = 24'd" << kWatchdogDefaultClocks << ";\n";
  for (const NamedValue& c : ctrl_bits())
    o << "  localparam logic [2:0] Ctrl" << camel(lower(c.name)) << " = 3'h" << hex(c.value, 1)
      << ";\n  localparam int Ctrl" << camel(lower(c.name)) << "Bit = " << bit_index(c.value)
      << ";\n";
  for (const NamedValue& c : tuner_commands())
    o << "  localparam logic [2:0] TunerCmd" << camel(lower(c.name)) << " = 3'd" << c.value
      << ";\n";
  o << "  localparam logic [2:0] TunerCmdLast = 3'd" << kTunerCmdLast << ";\n";
  o << "  localparam int CfgWords = " << config_word_count() << ";\n";
  o << "  localparam int CfgBits = 32 * CfgWords;\n\n";
  for (const ConfigField& f : config_fields())
    o << "  localparam int Cfg" << camel(f.name) << "Lsb = " << f.lsb << ";  // " << f.width
      << " b " << f.format << ": " << f.doc << "\n";
  // Writable bits per word (the rest read as 0) and the reset values.
  std::vector<std::uint32_t> mask(static_cast<size_t>(config_word_count()), 0);
  for (const ConfigField& f : config_fields()) {
    const size_t k = static_cast<size_t>(f.lsb / 32);
    mask[k] = f.width >= 32 ? 0xffffffffu : ((1u << f.width) - 1);
    if (f.width > 32) mask[k + 1] = f.width >= 64 ? 0xffffffffu : ((1u << (f.width - 32)) - 1);
  }
  o << "\n  // Bits that exist, per word.\n  localparam logic [CfgBits-1:0] CfgMask = "
    << words_literal(mask) << ";\n";
  std::vector<std::uint32_t> core(mask.size(), 0);
  for (const ConfigField& f : config_fields()) {
    if (!core_reads_field(f.name)) continue;
    const size_t k = static_cast<size_t>(f.lsb / 32);
    core[k] = mask[k];
    if (f.width > 32) core[k + 1] = mask[k + 1];
  }
  o << "\n  // Bits kept in flops in the configuration in force (atmd_config_store):\n"
    << "  // all but the engine's inputs, which its input banks hold (k2_n, m2_n\n"
    << "  // and c2_n are in both: the tuner reads them).\n"
    << "  localparam logic [CfgBits-1:0] CfgCoreMask = " << words_literal(core) << ";\n";
  // The low words of fields wider than 32 bits (their high word follows):
  // a COMMIT with only one of the two written since the last is refused.
  std::string split(static_cast<size_t>(config_word_count()), '0');
  for (const ConfigField& f : config_fields())
    if (f.width > 32) split[static_cast<size_t>(config_word_count() - 1 - f.lsb / 32)] = '1';
  o << "\n  // Low words of the fields that span two words.\n"
    << "  localparam logic [CfgWords-1:0] CfgSplitLow = " << config_word_count() << "'b" << split
    << ";\n";
  o << "\n  // Reset: the packed default rig configuration (atmd config --default).\n"
    << "  localparam logic [CfgBits-1:0] CfgReset = " << words_literal(config_words(reset_config()))
    << ";\n\n";
  o << "  // STATUS bits\n";
  int bit = 0;
  for (const auto& b : status_bits())
    o << "  localparam int Status" << camel(b.first) << " = " << bit++ << ";  // " << b.second
      << "\n";
  o << "  localparam int StatusBits = " << bit << ";\n\n";
  o << "  // Coefficient engine (hls/coefficient_engine.hpp, hls/coefficient_program.hpp)\n"
    << "  localparam int EngineMaxCycles = " << kEngineMaxCycles << ";\n"
    << "  localparam int EngineRecipClocks = " << kEngineRecipClocks << ";\n"
    << "  localparam int EngineMulClocks = " << kEngineMulClocks << ";\n"
    << "  // The constant one: a product by it is exact and skips the multiplier\n"
    << "  localparam logic [6:0] EngineConstOne = 7'd" << engine::kOne << ";\n"
    << "  // Operand space: constants, then inputs, then scratch\n"
    << "  localparam int EngineFirstInput = " << engine::kFe << ";\n"
    << "  localparam int EngineFirstScratch = " << engine::kOutK << ";\n"
    << "  // The tuner's correction inputs (ports, not banks); their low four bits\n"
    << "  // tell them from the frequency's in the port source's mux\n"
    << "  localparam int EngineCorrStiff = " << engine::kCorrStiff << ";\n"
    << "  localparam int EngineCorrBeta = " << engine::kCorrBeta << ";\n"
    << "  localparam int EngineScratch = " << engine::kRegisters - engine::kOutK << ";\n";
  const struct {
    const char* name;
    int v;
  } ops[] = {{"Mul", engine::kOpMul},
             {"Recip", engine::kOpRecip},
             {"RecipSigned", engine::kOpRecipSigned},
             {"Quant", engine::kOpQuantCoef},
             {"BranchGt", engine::kOpBranchGt},
             {"BranchLe", engine::kOpBranchLe},
             {"BranchCfg", engine::kOpBranchCfg},
             {"Jump", engine::kOpJump},
             {"Halt", engine::kOpHalt}},
    modes[] = {{"Write", engine::kWrite},      {"Load", engine::kLoad},
               {"LoadNeg", engine::kLoadNeg},  {"Add", engine::kAdd},
               {"Sub", engine::kSub},          {"StoreAdd", engine::kStoreAdd},
               {"StoreSub", engine::kStoreSub}},
    outs[] = {{"B0", engine::kOutB0},
              {"A1", engine::kOutA1},
              {"A2", engine::kOutA2},
              {"Pole", engine::kOutPole},
              {"Gamma", engine::kOutGamma},
              {"Alpha", engine::kOutAlpha},
              {"Beta", engine::kOutBeta},
              {"Clamped", engine::kOutClamped},
              {"Feasible", engine::kOutFeasible},
              {"Gp", engine::kOutGp},
              {"Gv", engine::kOutGv}};
  for (const auto& x : ops)
    o << "  localparam logic [3:0] EngineOp" << x.name << " = 4'd" << x.v << ";\n";
  for (const auto& x : modes)
    o << "  localparam logic [2:0] EngineMode" << x.name << " = 3'd" << x.v << ";\n";
  o << "  // Results: scratch words (index from EngineFirstScratch)\n";
  for (const auto& x : outs)
    o << "  localparam int EngineOut" << x.name << " = " << x.v - engine::kOutK << ";\n";
  o << "\n  // Periods from a request to its coefficient set (hls/atmd_core.hpp)\n"
    << "  localparam logic [3:0] CoefficientLatency = 4'd" << kCoefficientLatency << ";\n\n"
    << "  /* verilator lint_on UNUSEDPARAM */\n\n"
    << "endpackage\n";
  return o.str();
}

std::string regmap_defines_svh() {
  std::ostringstream o;
  o << "// SPDX-License-Identifier: Apache-2.0\n";
  o << "// " << kGeneratedNote << "; do not edit.\n"
    << "// The configuration vector's width, for port declarations (a macro: Yosys\n"
    << "// 0.23 takes no package names in port lists; atmd_pkg::CfgBits elsewhere).\n"
    << "`ifndef ATMD_REGMAP_DEFINES_SVH\n`define ATMD_REGMAP_DEFINES_SVH\n"
    << "`define ATMD_CFG_BITS " << 32 * config_word_count() << "\n`endif\n";
  return o.str();
}

std::string regmap_c_header() {
  std::ostringstream o;
  o << "/* SPDX-License-Identifier: Apache-2.0 */\n";
  o << "/* " << kGeneratedNote << "; do not edit. */\n"
    << "/* AXI4-Lite register map of the ATMD controller core: byte addresses. */\n"
    << "#ifndef ATMD_REGS_H\n#define ATMD_REGS_H\n\n";
  o << "#define ATMD_REGMAP_VERSION " << kRegmapVersion << "u\n";
  o << "#define ATMD_ID_VALUE 0x" << hex(kIdValue, 8) << "u\n\n";
  for (const StatusRegister& r : status_registers())
    o << "#define ATMD_REG_" << upper(r.name) << " 0x" << hex(r.address, 3) << "u /* " << r.doc
      << " */\n";
  o << "\n";
  for (const NamedValue& c : ctrl_bits())
    o << "#define ATMD_CTRL_" << c.name << " 0x" << hex(c.value, 1) << "u\n";
  o << "\n";
  for (const NamedValue& c : tuner_commands())
    o << "#define ATMD_TUNER_" << c.name << " 0x" << hex(c.value, 1) << "u\n";
  o << "\n";
  int bit = 0;
  for (const auto& b : status_bits())
    o << "#define ATMD_STATUS_" << upper(b.first) << " (1u << " << bit++ << ") /* " << b.second
      << " */\n";
  o << "\n#define ATMD_CONFIG_BASE 0x" << hex(kRegConfigBase, 3) << "u\n";
  o << "#define ATMD_CONFIG_WORDS " << config_word_count() << "u\n";
  o << "/* Configuration fields: address, stored bits, format. Fields wider than 32 bits\n"
    << "   take the low word at the address and the high word at address + 4. */\n";
  for (const ConfigField& f : config_fields())
    o << "#define ATMD_CFG_" << upper(f.name) << " 0x" << hex(f.address, 3) << "u /* " << f.width
      << " b " << f.format << ": " << f.doc << " */\n";
  o << "\n#endif /* ATMD_REGS_H */\n";
  return o.str();
}

namespace {

// "Q8.32" -> 32, "UQ1.31" -> 31; 0 for "uint" and "bits".
int format_frac(const std::string& fmt) {
  const size_t dot = fmt.find('.');
  return dot == std::string::npos ? 0 : std::stoi(fmt.substr(dot + 1));
}

std::string rule_text(int k) {
  static const char* const op_text[] = {" > ", " >= ", " < ", " <= "};
  const cfgcheck::Rule& r = cfgcheck::kRules[k];
  return std::string(cfgcheck::kFieldNames[r.field]) + op_text[r.op] +
         (r.other >= 0 ? std::string(cfgcheck::kFieldNames[r.other]) : std::to_string(r.bound)) +
         (r.when >= 0 ? std::string(" (with ") + cfgcheck::kFieldNames[r.when] + ")" : "");
}

}  // namespace

std::string driver_fields_header() {
  std::ostringstream o;
  o << "/* SPDX-License-Identifier: Apache-2.0 */\n";
  o << "/* " << kGeneratedNote << "; do not edit. */\n"
    << "/* The register map as tables for the driver (X-macros, C99): each\n"
    << "   configuration field's address, stored bits, fraction bits, signedness and\n"
    << "   quantization (those of its type in hls/core_config.hpp), the range rules\n"
    << "   behind CONFIG_REJECT_REASON, and the formats of the trace registers. */\n"
    << "#ifndef ATMD_CONFIG_FIELDS_H\n#define ATMD_CONFIG_FIELDS_H\n\n"
    << "#define ATMD_QUANT_WHOLE " << kQuantWhole << " /* flags and counts: a whole number */\n"
    << "#define ATMD_QUANT_ROUND " << kQuantRound << " /* round half up (AP_RND) */\n"
    << "#define ATMD_QUANT_FLOOR " << kQuantFloor << " /* floor (AP_TRN) */\n\n"
    << "/* X(name, address, stored bits, fraction bits, signed, quantization) */\n"
    << "#define ATMD_CONFIG_FIELDS(X) \\\n";
  const std::vector<ConfigField>& fields = config_fields();
  for (size_t k = 0; k < fields.size(); ++k) {
    const ConfigField& f = fields[k];
    if (f.frac < 0 || f.quant < 0)
      throw std::logic_error(std::string("register field ") + f.name +
                             ": its width or quantization does not match its type");
    static const char* const q[] = {"ATMD_QUANT_WHOLE", "ATMD_QUANT_ROUND", "ATMD_QUANT_FLOOR"};
    o << "  X(" << f.name << ", 0x" << hex(f.address, 3) << "u, " << f.width << ", " << f.frac
      << ", " << (f.is_signed ? 1 : 0) << ", " << q[f.quant] << ")"
      << (k + 1 < fields.size() ? " \\" : "") << "\n";
  }
  o << "\n/* CONFIG_REJECT_REASON: X(code, the range rule that failed first) */\n"
    << "#define ATMD_REJECT_RULES(X) \\\n";
  for (int k = 0; k < cfgcheck::kRuleCount; ++k)
    o << "  X(" << k + 1 << "u, \"" << rule_text(k) << "\")"
      << (k + 1 < cfgcheck::kRuleCount ? " \\" : "") << "\n";
  o << "#define ATMD_REJECT_HALF_WRITTEN 63u /* a two-word field with one word written */\n\n"
    << "/* Trace registers: X(name, address, stored bits, fraction bits, signed) */\n"
    << "#define ATMD_TRACE_REGISTERS(X) \\\n";
  std::vector<const StatusRegister*> trace;
  for (const StatusRegister& r : status_registers())
    if ((r.format[0] == 'Q' || r.format[0] == 'U') && std::string(r.name).rfind("tuner_", 0) != 0)
      trace.push_back(&r);  // the tuner's registers are not the trace
  for (size_t k = 0; k < trace.size(); ++k)
    o << "  X(" << trace[k]->name << ", 0x" << hex(trace[k]->address, 3) << "u, " << trace[k]->width
      << ", " << format_frac(trace[k]->format) << ", " << (trace[k]->format[0] == 'Q' ? 1 : 0)
      << ")" << (k + 1 < trace.size() ? " \\" : "") << "\n";
  o << "\n#endif /* ATMD_CONFIG_FIELDS_H */\n";
  return o.str();
}

std::string regmap_markdown() {
  std::ostringstream o;
  o << "| address | name | bits | format | meaning |\n|---|---|---|---|---|\n";
  for (const StatusRegister& r : status_registers())
    o << "| 0x" << hex(r.address, 3) << " | `" << r.name << "` | " << r.width << " | " << r.format
      << " | " << r.doc << " |\n";
  for (const ConfigField& f : config_fields())
    o << "| 0x" << hex(f.address, 3) << " | `" << f.name << "` | " << f.width << " | " << f.format
      << " | " << f.doc << " |\n";
  o << "\nCONFIG_REJECT_REASON codes (the range rules, `hls/config_rules.hpp`): ";
  for (int k = 0; k < cfgcheck::kRuleCount; ++k)
    o << (k ? ", " : "") << k + 1 << " `" << rule_text(k) << "`";
  o << "; 63 a two-word field half written.\n";
  o << "\nSTATUS bits: ";
  int bit = 0;
  for (const auto& b : status_bits()) {
    o << (bit ? ", " : "") << bit << " `" << b.first << "`";
    ++bit;
  }
  o << ".\n";
  return o.str();
}

std::string config_rules_svh() {
  std::ostringstream o;
  o << "// SPDX-License-Identifier: Apache-2.0\n";
  o << "// Generated by `atmd rtl-generate` from hls/config_rules.hpp; do not edit.\n"
    << "// Included by atmd_config_store.sv: the check pass reads the shadow one word\n"
    << "// per clock; at a field's last word it has the field's stored bits (widened\n"
    << "// to 65-bit signed: signed formats sign-extended, unsigned zero-extended)\n"
    << "// and compares them with the field's lower rule (a constant, or the field\n"
    << "// just before it in the map) and its upper rule (a constant). The reason is\n"
    << "// 1 + the lowest failing rule index, as config_first_failure(). A field's\n"
    << "// rules may hold only while a flag (tuner_enable) earlier in the map is 1.\n";
  // Each field: at most one lower rule (> or >=, a constant or the previous
  // field) and one upper rule (< or <=, a constant); the table is checked
  // against that here, so a new rule the pass cannot evaluate fails the
  // generator rather than the RTL.
  const std::vector<ConfigField>& fields = config_fields();
  auto field_index = [&](int f) {
    const std::string name = cfgcheck::kFieldNames[f];
    for (size_t k = 0; k < fields.size(); ++k)
      if (name == fields[k].name) return static_cast<int>(k);
    throw std::logic_error("config rule on an unknown field " + name);
  };
  struct Bound {
    bool en = false, inclusive = false, prev = false;
    int rule = 0;
    std::int64_t bound = 0;
  };
  std::vector<Bound> lo(fields.size()), hi(fields.size());
  // The one condition flag the pass latches, and each field's: -1 (always),
  // or that flag for every rule on the field.
  int cond_field = -1;
  std::vector<int> cond(fields.size(), -2);
  for (int k = 0; k < cfgcheck::kRuleCount; ++k) {
    const cfgcheck::Rule& r = cfgcheck::kRules[k];
    const int fi = field_index(r.field);
    if (r.when >= 0) {
      const int ci = field_index(r.when);
      if (cond_field >= 0 && cond_field != ci)
        throw std::logic_error("config rules under two different flags");
      if (fields[static_cast<size_t>(ci)].width != 1 || ci >= fi)
        throw std::logic_error(std::string("rule ") + cfgcheck::kFieldNames[r.field] +
                               ": its condition must be a flag earlier in the map");
      cond_field = ci;
    }
    int& c = cond[static_cast<size_t>(fi)];
    const int want = r.when >= 0 ? 1 : 0;
    if (c != -2 && c != want)
      throw std::logic_error(std::string("rules on ") + cfgcheck::kFieldNames[r.field] +
                             ": some conditional, some not");
    c = want;
    const bool lower = r.op == cfgcheck::kGt || r.op == cfgcheck::kGe;
    Bound& b = lower ? lo[static_cast<size_t>(fi)] : hi[static_cast<size_t>(fi)];
    if (b.en)
      throw std::logic_error(std::string("two ") + (lower ? "lower" : "upper") +
                             " rules on one field: " + cfgcheck::kFieldNames[r.field]);
    if (r.other >= 0 && (!lower || field_index(r.other) != fi - 1))
      throw std::logic_error(std::string("rule ") + cfgcheck::kFieldNames[r.field] +
                             ": a field compares only with the one just before it, from below");
    b.en = true;
    b.inclusive = r.op == cfgcheck::kGe || r.op == cfgcheck::kLe;
    b.prev = r.other >= 0;
    b.rule = k;
    b.bound = r.other >= 0 ? 0 : r.bound;
  }
  // The reason is 6 bits, 63 meaning a half-written field.
  if (cfgcheck::kRuleCount > 62) throw std::logic_error("more rules than the 6-bit reason codes");
  o << "// cfg_word_check(w), from bit 0: last (w ends a field), wide (its field has\n"
    << "// two words), sgn, width - 1 (6 b); lower: en, inclusive (>=), prev, rule\n"
    << "// (6 b), bound (64 b); upper: en, inclusive (<=), rule (6 b), bound (64 b);\n"
    << "// cond (both rules hold only while the flag in word ChkCondWord is 1).\n"
    << "localparam int ChkLast = 0, ChkWide = 1, ChkSigned = 2, ChkWidthLsb = 3;\n"
    << "localparam int ChkLoEn = 9, ChkLoIncl = 10, ChkLoPrev = 11, ChkLoRuleLsb = 12,"
       " ChkLoBoundLsb = 18;\n"
    << "localparam int ChkHiEn = 82, ChkHiIncl = 83, ChkHiRuleLsb = 84, ChkHiBoundLsb = 90;\n"
    << "localparam int ChkCond = 154, ChkBits = 155;\n"
    << "localparam logic [6:0] ChkCondWord = 7'd"
    << (cond_field >= 0 ? fields[static_cast<size_t>(cond_field)].lsb / 32 : 127) << ";  // "
    << (cond_field >= 0 ? fields[static_cast<size_t>(cond_field)].name : "none") << "\n"
    << "function automatic logic [ChkBits-1:0] cfg_word_check(input logic [6:0] w);\n"
    << "  case (w)\n";
  static const char* const ops[] = {" > ", " >= ", " < ", " <= "};
  for (size_t k = 0; k < fields.size(); ++k) {
    const ConfigField& f = fields[k];
    const int last = f.lsb / 32 + (f.width > 32 ? 1 : 0);
    const Bound& l = lo[k];
    const Bound& h = hi[k];
    o << "    7'd" << last << ": cfg_word_check = {1'b" << (cond[k] == 1) << ", 64'h"
      << hex(static_cast<std::uint64_t>(h.bound), 16) << ", 6'd" << h.rule << ", 1'b" << h.inclusive
      << ", 1'b" << h.en << ", 64'h" << hex(static_cast<std::uint64_t>(l.bound), 16) << ", 6'd"
      << l.rule << ", 1'b" << l.prev << ", 1'b" << l.inclusive << ", 1'b" << l.en << ", 6'd"
      << f.width - 1 << ", 1'b" << f.is_signed << ", 1'b" << (f.width > 32) << ", 1'b1};  // "
      << f.name;
    for (int r = 0; r < cfgcheck::kRuleCount; ++r) {
      const cfgcheck::Rule& x = cfgcheck::kRules[r];
      if (field_index(x.field) != static_cast<int>(k)) continue;
      o << ", " << r << ":" << ops[x.op]
        << (x.other >= 0 ? cfgcheck::kFieldNames[x.other] : std::to_string(x.bound).c_str());
    }
    if (cond[k] == 1) o << " (with " << fields[static_cast<size_t>(cond_field)].name << ")";
    o << "\n";
  }
  o << "    default: cfg_word_check = '0;\n  endcase\nendfunction\n";
  return o.str();
}

std::string coefficient_rom_sv() {
  typedef DefaultFormats::slow_t S;
  std::ostringstream o;
  o << "// SPDX-License-Identifier: Apache-2.0\n";
  o << "// Generated by `atmd rtl-generate` from hls/coefficient_program.hpp; do not edit.\n"
    << "// Included by atmd_coefficient_engine.sv: the program ROM, the constants and\n"
    << "// the input operands. Word: target[37:29] b[28:22] a[21:15] dst[14:8] neg[7]\n"
    << "// mode[6:4] op[3:0], held as {b, a} and {target, dst, neg, mode, op}.\n\n";
  o << "/* verilator lint_off UNUSEDPARAM */  // for the benches\n"
    << "localparam int EngineProgramSize = " << engine::kProgram.size << ";\n"
    << "/* verilator lint_on UNUSEDPARAM */\n\n";
  // The ROM in two parts: the operand fields, read combinationally at the
  // next pc (they address the operand RAMs a clock ahead), as a case table
  // (logic); the rest, read through a register, as an initialized array that
  // the tools map to block RAM.
  auto comment = [&](const engine::Instr& i) {
    std::ostringstream c;
    c << op_name(i.op);
    if (i.op == engine::kOpMul || i.op == engine::kOpQuantCoef)
      c << " mode " << int(i.mode) << (i.neg ? " neg" : "") << " d" << int(i.dst) << " a"
        << int(i.a) << " b" << int(i.b);
    else if (i.op == engine::kOpRecip || i.op == engine::kOpRecipSigned)
      c << " d" << int(i.dst) << " a" << int(i.a);
    else if (i.op != engine::kOpHalt)
      c << " a" << int(i.a) << " b" << int(i.b) << (i.neg ? " neg" : "") << " -> " << i.target;
    return c.str();
  };
  o << "// The operands {b, a} of the instruction at pc.\n"
    << "function automatic logic [13:0] engine_rom_operands(input logic [8:0] pc);\n  case (pc)\n";
  for (int k = 0; k < engine::kProgram.size; ++k) {
    const engine::Instr& i = engine::kProgram.code[k];
    const std::uint64_t w = std::uint64_t(i.a) | (std::uint64_t(i.b) << 7);
    o << "    9'd" << k << ": engine_rom_operands = 14'h" << hex(w, 4) << ";\n";
  }
  o << "    default: engine_rom_operands = 14'h0;\n  endcase\nendfunction\n\n";
  o << "// The rest {target, dst, neg, mode, op} of every word (past the program: halt).\n"
    << "logic [23:0] engine_rom_control [512];\ninitial begin\n";
  for (int k = 0; k < 512; ++k) {
    const bool in = k < engine::kProgram.size;
    const engine::Instr& i = engine::kProgram.code[in ? k : 0];
    const std::uint64_t w =
        in ? static_cast<std::uint64_t>(i.op) | (std::uint64_t(i.mode) << 4) |
                 (std::uint64_t(i.neg) << 7) | (std::uint64_t(i.dst) << 8) |
                 (std::uint64_t(i.target) << 15)
           : static_cast<std::uint64_t>(engine::kOpHalt);
    o << "  engine_rom_control[" << k << "] = 24'h" << hex(w, 6) << ";";
    if (in) o << "  // " << comment(i);
    o << "\n";
  }
  o << "end\n\n";
  o << "// Constants 0.." << engine::kConstCount - 1 << " in Q20.44.\n"
    << "function automatic logic [63:0] engine_constant(input logic [3:0] k);\n  case (k)\n";
  for (int k = 0; k < engine::kConstCount; ++k)
    o << "    4'd" << k << ": engine_constant = 64'h"
      << hex(static_cast<std::uint64_t>(atmd_raw(engine_constant<S>(k))), 16) << ";\n";
  o << "    default: engine_constant = 64'h0;\n  endcase\nendfunction\n\n";
  o << "// Inputs " << engine::kFe << ".." << engine::kInputEnd - 1 << ": the frequency ("
    << engine::kFe << ", Q8.32 widened exactly), the\n"
    << "// configuration fields (" << engine::kFe + 1 << ".." << engine::kCfgInputEnd - 1
    << "), in the engine's input banks at slot = index - " << engine::kFe + 1 << ",\n"
    << "// and the tuner's correction (" << engine::kCorrStiff << ", " << engine::kCorrBeta
    << ": ports, Q20.44).\n"
    << "// engine_word_slot(w): where configuration word w goes, {in a bank, high\n"
    << "// half, slot[4:0]}; 0 for words the engine does not read.\n"
    << "function automatic logic [6:0] engine_word_slot(input logic [6:0] w);\n  case (w)\n";
  int slot = 0;
  for (const EngineInputField& e : kEngineInputs) {
    if (e.index != engine::kFe + 1 + slot)
      throw std::logic_error("engine inputs: not in index order from kFe + 1");
    const ConfigField* cf = nullptr;
    for (const ConfigField& x : config_fields())
      if (std::string(x.name) == e.field) cf = &x;
    if (!cf || cf->width != 64)
      throw std::logic_error(std::string("engine input ") + e.field + ": not a 64-bit field");
    for (int half = 0; half < 2; ++half)
      o << "    7'd" << cf->lsb / 32 + half << ": engine_word_slot = {1'b1, 1'b" << half << ", 5'd"
        << slot << "};  // " << e.field << (half ? " high" : " low") << "\n";
    ++slot;
  }
  if (slot != engine::kCfgInputEnd - engine::kFe - 1)
    throw std::logic_error("engine inputs: a configuration input without its field");
  o << "    default: engine_word_slot = 7'd0;\n  endcase\nendfunction\n\n";
  o << "function automatic logic engine_cfg_bit(input logic [1:0] k,\n"
    << "                                       input logic [atmd_pkg::CfgBits-1:0] cfg);\n"
    << "  case (k)\n";
  for (int k = 0; k < 4; ++k)
    o << "    2'd" << k << ": engine_cfg_bit = cfg[atmd_pkg::Cfg" << camel(kCfgBitFields[k])
      << "Lsb];\n";
  o << "    default: engine_cfg_bit = 1'b0;\n  endcase\nendfunction\n";
  return o.str();
}

}  // namespace atmd_hls
