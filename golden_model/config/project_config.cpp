// SPDX-License-Identifier: Apache-2.0
#include "config/project_config.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "io/errors.hpp"

namespace atmd {

namespace {

using nlohmann::json;
using ordered = nlohmann::ordered_json;

int line_of(const std::string& text, size_t pos) {
  int line = 1;
  for (size_t i = 0; i < pos && i < text.size(); ++i)
    if (text[i] == '\n') ++line;
  return line;
}

// Finds a key path in the source text: the first occurrence of each quoted
// key after its parent's; returns the position just after the last key, or
// npos. Only used to point error messages at a line; a miss falls back to
// naming the key alone.
size_t locate_key(const std::string& text, const std::string& path) {
  size_t pos = 0;
  std::stringstream ss(path);
  std::string part;
  while (std::getline(ss, part, '.')) {
    const size_t p = text.find('"' + part + '"', pos);
    if (p == std::string::npos) return std::string::npos;
    pos = p + part.size() + 2;
  }
  return pos;
}

int locate_line(const std::string& text, const std::string& path) {
  const size_t pos = locate_key(text, path);
  return pos == std::string::npos ? 0 : line_of(text, pos);
}

// nlohmann::json parsing with the errors a user can act on: the line of a
// syntax error in the "file:line:" form, the key of a number beyond double
// range, and duplicate keys (legal JSON, but nlohmann silently keeps the
// last: in a config file a key set twice is an editing mistake).
// `name_has_line`: the name already ends in ":<line>" (one line of a vector
// file), so no line within the text is added.
json parse_json_strictly(const std::string& text, const std::string& name, const char* subject,
                         bool comments, bool name_has_line) {
  const auto at_line = [&](size_t pos) {
    return name_has_line || pos == std::string::npos
               ? name
               : name + ":" + std::to_string(line_of(text, pos));
  };
  struct Duplicate {
    std::string path;
  };
  // Per open object: its current key and the keys seen so far.
  std::vector<std::pair<std::string, std::set<std::string>>> objects;
  std::string path;  // key path of the value being parsed
  const json::parser_callback_t track = [&](int, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::object_start) {
      objects.emplace_back();
    } else if (event == json::parse_event_t::object_end) {
      if (!objects.empty()) objects.pop_back();
    } else if (event == json::parse_event_t::key && !objects.empty()) {
      objects.back().first = parsed.get<std::string>();
      path.clear();
      for (const auto& o : objects) path += (path.empty() ? "" : ".") + o.first;
      if (!objects.back().second.insert(objects.back().first).second) throw Duplicate{path};
    }
    return true;
  };
  try {
    return json::parse(text, track, true, comments);
  } catch (const Duplicate& d) {
    // Point at the second occurrence: the first one is where locate_key stops.
    const size_t first = locate_key(text, d.path);
    const std::string key = d.path.substr(d.path.rfind('.') + 1);
    const size_t second = first == std::string::npos ? first : text.find('"' + key + '"', first);
    throw InputError(at_line(second) + ": key '" + d.path + "': set twice");
  } catch (const json::parse_error& e) {
    // e.byte is 1-based; the message already says "at line L, column C: ",
    // which is rewritten as the usual "file:line:" prefix.
    const size_t at = e.byte > 0 ? e.byte - 1 : 0;
    const size_t line_start = text.rfind('\n', at == 0 ? 0 : at - 1);
    const size_t column = at - (line_start == std::string::npos ? 0 : line_start + 1) + 1;
    std::string detail = e.what();
    const size_t c = detail.find("column ");
    if (c != std::string::npos && detail.find(": ", c) != std::string::npos)
      detail = detail.substr(detail.find(": ", c) + 2);
    // "last read: '...'" quotes the whole token: an unclosed comment or string quotes the file.
    if (detail.size() > 200) detail = detail.substr(0, 200) + "...";
    throw InputError(at_line(at) + ": " + subject + "not valid JSON (column " +
                     std::to_string(column) + "): " + detail);
  } catch (const json::exception& e) {  // number overflow: beyond double range
    const size_t pos = path.empty() ? std::string::npos : locate_key(text, path);
    std::string detail = e.what();  // "[json.exception.out_of_range.406] number overflow ..."
    if (detail.rfind('[', 0) == 0 && detail.find("] ") != std::string::npos)
      detail = detail.substr(detail.find("] ") + 2);
    throw InputError(at_line(pos) + (path.empty() ? std::string() : ": key '" + path + "'") + ": " +
                     subject + "not valid JSON: " + detail);
  }
}

// One list of fields serves three uses: load from JSON, save to JSON, and
// write the commented default.
class Binder {
 public:
  enum class Mode { Load, Save };
  Binder(Mode m, const std::string* src_text, const std::string* src_name)
      : mode_(m), text_(src_text), name_(src_name) {}

  void begin(const char* key, const char* doc) {
    stack_.push_back(key);
    if (mode_ == Mode::Save) docs_[path()] = doc;
    if (mode_ == Mode::Load) {
      json* parent = cur_.back();
      json* obj = nullptr;
      if (parent && parent->contains(key)) {
        obj = &(*parent)[key];
        if (!obj->is_object()) fail("must be an object");
        seen_.back().insert(key);
      }
      cur_.push_back(obj);
      seen_.emplace_back();
    } else {
      ordered& parent = *out_.back();
      parent[key] = ordered::object();
      out_.push_back(&parent[key]);
    }
  }
  void end() {
    if (mode_ == Mode::Load) {
      if (json* obj = cur_.back())
        for (auto it = obj->begin(); it != obj->end(); ++it)
          if (!seen_.back().count(it.key())) {
            stack_.push_back(it.key());
            fail("unknown key (misspelt?)");
          }
      cur_.pop_back();
      seen_.pop_back();
    } else {
      out_.pop_back();
    }
    stack_.pop_back();
  }

  void num(const char* key, double& v, const char* doc) {
    field(
        key, doc,
        [&](const json& j) {
          if (!j.is_number()) fail_key(key, "must be a number");
          v = j.get<double>();
          if (!std::isfinite(v)) fail_key(key, "must be finite");
        },
        [&] { return ordered(v); });
  }
  void integer(const char* key, int& v, const char* doc) {
    field(
        key, doc,
        [&](const json& j) {
          if (!j.is_number_integer()) fail_key(key, "must be an integer");
          // An unsigned beyond INT64_MAX would wrap through long long.
          if (j.is_number_unsigned() &&
              j.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
            fail_key(key, "out of range");
          const auto x = j.get<long long>();
          if (x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max())
            fail_key(key, "out of range");
          v = static_cast<int>(x);
        },
        [&] { return ordered(v); });
  }
  void u64(const char* key, std::uint64_t& v, const char* doc) {
    field(
        key, doc,
        [&](const json& j) {
          if (!j.is_number_unsigned()) fail_key(key, "must be a non-negative integer");
          v = j.get<std::uint64_t>();
        },
        [&] { return ordered(v); });
  }
  void boolean(const char* key, bool& v, const char* doc) {
    field(
        key, doc,
        [&](const json& j) {
          if (!j.is_boolean()) fail_key(key, "must be true or false");
          v = j.get<bool>();
        },
        [&] { return ordered(v); });
  }
  void numbers(const char* key, std::vector<double>& v, const char* doc) {
    field(
        key, doc,
        [&](const json& j) {
          if (!j.is_array()) fail_key(key, "must be an array of numbers");
          std::vector<double> out;
          for (const auto& e : j) {
            if (!e.is_number()) fail_key(key, "must be an array of numbers");
            out.push_back(e.get<double>());
          }
          v = out;
        },
        [&] { return ordered(v); });
  }
  template <typename E>
  void choice(const char* key, E& v, std::initializer_list<std::pair<const char*, E>> names,
              const char* doc) {
    field(
        key, doc,
        [&](const json& j) {
          std::string all;
          for (const auto& [n, e] : names) {
            if (j.is_string() && j.get<std::string>() == n) {
              v = e;
              return;
            }
            all += std::string(all.empty() ? "" : ", ") + '"' + n + '"';
          }
          fail_key(key, "must be one of " + all);
        },
        [&] {
          for (const auto& [n, e] : names)
            if (e == v) return ordered(n);
          return ordered(nullptr);
        });
  }

  ordered saved;
  std::map<std::string, std::string> docs_;  // key path -> comment
  void start_save() { out_.push_back(&saved); }
  void start_load(json* root) {
    cur_.push_back(root);
    seen_.emplace_back();
  }
  void finish_load() {
    if (json* obj = cur_.back())
      for (auto it = obj->begin(); it != obj->end(); ++it)
        if (!seen_.back().count(it.key())) {
          stack_.push_back(it.key());
          fail("unknown key (misspelt?)");
        }
  }

 private:
  template <typename Load, typename Save>
  void field(const char* key, const char* doc, Load load, Save save) {
    if (mode_ == Mode::Load) {
      json* obj = cur_.back();
      if (obj && obj->contains(key)) {
        seen_.back().insert(key);
        load((*obj)[key]);
      }
    } else {
      (*out_.back())[key] = save();
      docs_[path() + (stack_.empty() ? "" : ".") + key] = doc;
    }
  }
  [[noreturn]] void fail_key(const char* key, const std::string& why) {
    stack_.push_back(key);
    fail(why);
  }
  std::string path() const {
    std::string p;
    for (const auto& s : stack_) p += (p.empty() ? "" : ".") + s;
    return p;
  }
  [[noreturn]] void fail(const std::string& why) {
    const std::string path = this->path();
    const int line = text_ ? locate_line(*text_, path) : 0;
    std::string where = name_ ? *name_ : std::string("config");
    if (line > 0) where += ":" + std::to_string(line);
    throw InputError(where + ": key '" + path + "': " + why);
  }
  Mode mode_;
  const std::string* text_;
  const std::string* name_;
  std::vector<std::string> stack_;
  std::vector<json*> cur_;
  std::vector<ordered*> out_;
  std::vector<std::set<std::string>> seen_;
};

void bind(Binder& b, RigParams& p) {
  b.begin("rig", "Test rig plant truth (paper eq. 7, Table 2; doc/physics.md §2.2)");
  b.num("m1", p.m1, "table + VCM base + absorber stationary mass [kg]");
  b.num("m2", p.m2, "absorber dynamic mass + VCM coil [kg]");
  b.num("c1", p.c1, "table damping [Ns/m]");
  b.num("c2", p.c2, "VCM eddy-current damping at c2_ref_hz [Ns/m]");
  b.num("c2_slope", p.c2_slope, "dc2/dfe, quasi-static [Ns/m per Hz] (assumed)");
  b.num("c2_ref_hz", p.c2_ref_hz, "frequency where c2 applies [Hz]");
  b.num("k1", p.k1, "table suspension [N/m]");
  b.num("k2", p.k2, "absorber spring [N/m]");
  b.num("Ls", p.Ls, "shaker coil inductance [H]");
  b.num("Rs", p.Rs, "shaker coil resistance [Ohm]");
  b.num("Ks", p.Ks, "shaker force constant = back-EMF constant [N/A]");
  b.num("L", p.L, "VCM coil inductance [H]");
  b.num("R", p.R, "VCM coil resistance [Ohm]");
  b.num("Kf", p.Kf, "VCM force constant = back-EMF constant [N/A]");
  b.num("Kp", p.Kp, "current amplifier proportional gain [V/A] (assumed, ~2 kHz loop)");
  b.num("Vsup", p.Vsup, "current amplifier supply limit [V] (assumed)");
  b.num("amp_gain", p.amp_gain, "amplifier command scale [A/V]");
  b.num("amp_i_max", p.amp_i_max, "amplifier current command limit [A]");
  b.num("shaker_amplitude", p.shaker_amplitude, "shaker drive amplitude Vs [V]");
  b.boolean("coil_open", p.coil_open, "VCM terminals open (passive TMD baseline)");
  b.end();
}

void bind(Binder& b, EngineParams& p) {
  b.begin("engine", "Stirling engine plant truth (paper eq. 1; doc/physics.md §2.1)");
  b.num("m1", p.m1, "engine case [kg]");
  b.num("m2", p.m2, "absorber dynamic mass [kg]");
  b.num("k1", p.k1, "mounts [N/m]");
  b.num("c1", p.c1, "mounts [Ns/m]");
  b.num("k2", p.k2, "absorber spring [N/m]");
  b.num("c2", p.c2, "absorber damping [Ns/m]");
  b.num("force_amplitude", p.force_amplitude, "excitation force amplitude [N]");
  b.end();
}

void bind_adc(Binder& b, const char* key, Adc& a, const char* doc) {
  b.begin(key, doc);
  b.integer("bits", a.bits, "resolution [bit]");
  b.num("full_scale_v", a.full_scale_v, "input at full-scale code [V]");
  b.end();
}

void bind(Binder& b, BoundarySetup& s) {
  b.begin("boundary", "Sensors and converters at the FPGA boundary (plant side)");
  b.begin("accel", "accelerometers (both channels)");
  b.num("sensitivity_v_per_g", s.accel.sensitivity_v_per_g, "[V/g]");
  b.num("noise_ug_per_rthz", s.accel.noise_ug_per_rthz, "white noise density [ug/sqrt(Hz)]");
  b.num("ac_corner_hz", s.accel.ac_corner_hz, "AC-coupled input stage corner [Hz]");
  b.end();
  bind_adc(b, "accel_adc", s.accel_adc, "accelerometer ADC");
  bind_adc(b, "ref_adc", s.ref_adc, "excitation reference ADC");
  b.begin("dac", "output DAC into the amplifier");
  b.integer("bits", s.dac.bits, "resolution [bit]");
  b.num("full_scale_v", s.dac.full_scale_v, "output at full-scale code [V]");
  b.end();
  b.num("engine_ref_amplitude_v", s.engine_ref_amplitude_v, "engine: scaled grid voltage [V]");
  b.num("ref_noise_v", s.ref_noise_v, "white noise on the reference, std per sample [V]");
  b.u64("seed", s.seed, "noise generator seed");
  b.end();
}

void bind(Binder& b, const char* key, ControllerConfig& c, const char* doc) {
  b.begin(key, doc);
  b.num("Ts", c.Ts, "control period [s]");
  b.integer("accel_adc_bits", c.accel_adc_bits, "accelerometer ADC resolution [bit]");
  b.num("accel_adc_full_scale_v", c.accel_adc_full_scale_v, "[V]");
  b.num("accel_sensitivity_v_per_g", c.accel_sensitivity_v_per_g, "[V/g]");
  b.num("accel_ac_corner_hz", c.accel_ac_corner_hz, "known AC coupling corner, 0 = DC [Hz]");
  b.integer("ref_adc_bits", c.ref_adc_bits, "[bit]");
  b.num("ref_adc_full_scale_v", c.ref_adc_full_scale_v, "[V]");
  b.integer("dac_bits", c.dac_bits, "[bit]");
  b.num("dac_full_scale_v", c.dac_full_scale_v, "[V]");
  b.num("output_latency_s", c.output_latency_s, "strobe to DAC output [s]");
  b.num("ref_hysteresis_v", c.ref_hysteresis_v, "zero-crossing hysteresis +- [V]");
  b.integer("ref_prefilter_shift", c.ref_prefilter_shift,
            "reference low-passes y += (x - y) 2^-shift before the crossing detector, 0 = off");
  b.integer("period_average", c.period_average, "periods averaged, 1..8");
  b.num("ref_timeout_s", c.ref_timeout_s, "no crossing this long: reference lost [s]");
  b.num("f_valid_min_hz", c.f_valid_min_hz, "shortest accepted frequency [Hz]");
  b.num("f_valid_max_hz", c.f_valid_max_hz, "highest accepted frequency [Hz]");
  b.choice("feedback", c.feedback,
           {{"position", Feedback::Position}, {"acceleration", Feedback::Acceleration}},
           "\"position\" (gamma) or \"acceleration\" (alpha), both with velocity (beta)");
  b.choice("measurement", c.measurement,
           {{"relative", Measurement::Relative}, {"absolute", Measurement::Absolute}},
           "\"relative\" (x2 - x1) or \"absolute\" (x2)");
  b.num("k2", c.k2, "absorber stiffness as identified [N/m]");
  b.num("fa_hz", c.fa_hz, "absorber's own passive tuning sqrt(k2/m2)/2pi [Hz]");
  b.numbers("beta_poly", c.beta_poly, "eq. 9: beta = sum b_i (fe - center)^i [Ns/m], 1..4 terms");
  b.num("beta_poly_center_hz", c.beta_poly_center_hz, "[Hz]");
  b.choice("actuator", c.actuator,
           {{"vcm", Actuator::VcmCurrentAmplifier}, {"ideal_force", Actuator::IdealForce}},
           "\"vcm\" (current amplifier + coil) or \"ideal_force\"");
  b.num("Kf", c.Kf, "VCM force constant [N/A]");
  b.num("coil_L", c.coil_L, "VCM inductance [H]");
  b.num("coil_R", c.coil_R, "VCM resistance [Ohm]");
  b.num("amp_Kp", c.amp_Kp, "current loop gain [V/A]");
  b.num("amp_gain_a_per_v", c.amp_gain_a_per_v, "amplifier command scale [A/V]");
  b.num("ideal_force_n_per_v", c.ideal_force_n_per_v, "ideal_force actuator scale [N/V]");
  b.num("force_limit_n", c.force_limit_n, "ideal_force command limit [N]");
  b.boolean("chain_compensation", c.chain_compensation,
            "correct gains for filters, hold, latency, current loop, back-EMF");
  b.num("hpf_hz", c.hpf_hz, "high-pass after each integration [Hz]");
  b.num("lpf_lead", c.lpf_lead, "low-pass rule lead constant [Hz], negative: derive");
  b.num("lpf_lag", c.lpf_lag, "low-pass rule lag constant [1/Hz], negative: derive");
  b.num("lpf_fc_min_hz", c.lpf_fc_min_hz, "low-pass cutoff lower clamp [Hz]");
  b.num("lpf_fc_max_hz", c.lpf_fc_max_hz, "low-pass cutoff upper clamp [Hz]");
  b.num("window_lo_hz", c.window_lo_hz, "control window lower edge [Hz]");
  b.num("window_hi_hz", c.window_hi_hz, "control window upper edge [Hz]");
  b.num("window_edge_tol_hz", c.window_edge_tol_hz, "edges count as inside up to [Hz]");
  b.num("window_hysteresis_hz", c.window_hysteresis_hz, "once on, off only this far outside [Hz]");
  b.num("ramp_time_s", c.ramp_time_s, "bumpless enable/disable ramp [s]");
  b.num("guard_m1", c.guard_m1, "stability guard: primary mass [kg]");
  b.num("guard_k1", c.guard_k1, "stability guard: primary stiffness [N/m]");
  b.num("guard_c1", c.guard_c1, "stability guard: primary damping incl. shaker back-EMF [Ns/m]");
  b.num("guard_c2", c.guard_c2, "stability guard: nominal absorber damping [Ns/m]");
  b.num("guard_sigma", c.guard_sigma, "required decay rate of all closed-loop poles [1/s]");
  b.num("i_limit_a", c.i_limit_a, "current command limit [A]");
  b.num("sensor_stuck_s", c.sensor_stuck_s, "accelerometer code unchanged this long: stuck [s]");
  b.num("sensor_hold_s", c.sensor_hold_s, "sensor fault held after the last faulty sample [s]");
  b.boolean("tuner_enable", c.tuner_enable, "self-tuner on: learn the gain corrections online");
  b.num("tuner_step", c.tuner_step, "self-tuner: fraction of the error removed per update");
  b.num("tuner_bin_hz", c.tuner_bin_hz, "self-tuner: correction table spacing [Hz]");
  b.integer("tuner_periods", c.tuner_periods, "self-tuner: lock-in length [periods]");
  b.integer("tuner_max_periods", c.tuner_max_periods, "self-tuner: longest lock-in [periods]");
  b.integer("tuner_settle_periods", c.tuner_settle_periods,
            "self-tuner: wait after an update [periods]");
  b.num("tuner_max_step_rel", c.tuner_max_step_rel, "self-tuner: largest step per update / k2");
  b.num("tuner_max_rel", c.tuner_max_rel, "self-tuner: largest correction / k2");
  b.num("tuner_slew_rel_per_s", c.tuner_slew_rel_per_s, "self-tuner: correction slew / k2 [1/s]");
  b.num("tuner_growth", c.tuner_growth, "self-tuner: absorber power growth per block = unstable");
  b.num("tuner_reflex_beta_rel", c.tuner_reflex_beta_rel,
        "self-tuner: damping added on growth / guard_c2");
  b.num("tuner_reflex_holdoff_s", c.tuner_reflex_holdoff_s,
        "self-tuner: reflex armed after engaging [s]");
  b.num("tuner_noise_sigmas", c.tuner_noise_sigmas,
        "self-tuner: step only above this many noise sigmas");
  b.num("tuner_shrink_sigmas", c.tuner_shrink_sigmas,
        "self-tuner: a step shrinks by 1 - (this sigma / |E|)^2");
  b.end();
}

void bind_all(Binder& b, ProjectConfig& c) {
  bind(b, c.rig);
  bind(b, c.engine);
  bind(b, c.boundary);
  bind(b, "rig_controller", c.rig_controller, "Controller for the rig (what the FPGA is told)");
  bind(b, "engine_controller", c.engine_controller,
       "Controller for the engine (ideal force actuator behind the same chain)");
}

}  // namespace

void ProjectConfig::validate() const {
  rig.validate();
  engine.validate();
  boundary.accel.validate("boundary.accel");
  boundary.accel_adc.validate("boundary.accel_adc");
  boundary.ref_adc.validate("boundary.ref_adc");
  boundary.dac.validate("boundary.dac");
  try {
    rig_controller.validate();
  } catch (const InputError& e) {
    throw InputError(std::string("rig_") + e.what());
  }
  try {
    engine_controller.validate();
  } catch (const InputError& e) {
    throw InputError(std::string("engine_") + e.what());
  }
}

ProjectConfig parse_config(const std::string& text, const std::string& name) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(name + ":1: empty file (expected a JSON object, e.g. {})");
  json root = parse_json_strictly(text, name, "", /*comments=*/true, /*name_has_line=*/false);
  if (!root.is_object()) throw InputError(name + ": the top level must be a JSON object");
  ProjectConfig cfg;
  Binder b(Binder::Mode::Load, &text, &name);
  b.start_load(&root);
  bind_all(b, cfg);
  b.finish_load();
  try {
    cfg.validate();
  } catch (const InputError& e) {
    // Validation messages start with the key path; point at its line if the
    // file sets it (else the default it kept is what is wrong with the rest).
    const std::string msg = e.what();
    const std::string path = msg.substr(0, msg.find(' '));
    int line = locate_line(text, path);
    // A cross-field check ("hi must exceed lo") may name the key the file did
    // not set; point at a sibling the message mentions that the file does set.
    const std::string parent = path.substr(0, path.rfind('.') + 1);
    for (size_t i = 0; line == 0 && i < msg.size();) {
      const size_t w0 = msg.find_first_of("abcdefghijklmnopqrstuvwxyz", i);
      if (w0 == std::string::npos) break;
      size_t w1 = w0;
      while (w1 < msg.size() &&
             (std::islower(static_cast<unsigned char>(msg[w1])) ||
              std::isdigit(static_cast<unsigned char>(msg[w1])) || msg[w1] == '_'))
        ++w1;
      const std::string word = msg.substr(w0, w1 - w0);
      if (word.find('_') != std::string::npos) line = locate_line(text, parent + word);
      i = w1;
    }
    throw InputError(name + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": key '" +
                     path + "':" + msg.substr(path.size()));
  }
  return cfg;
}

ProjectConfig load_config(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path.string() + ": cannot read config file: it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open config file (missing or not readable)");
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path.string() + ": read error");
  return parse_config(ss.str(), path.string());
}

namespace {
void print_commented(std::ostringstream& o, const ordered& obj, const std::string& prefix,
                     const std::map<std::string, std::string>& docs, int depth) {
  const std::string ind(2 * static_cast<size_t>(depth), ' ');
  size_t k = 0;
  for (auto it = obj.begin(); it != obj.end(); ++it, ++k) {
    const std::string path = prefix.empty() ? it.key() : prefix + "." + it.key();
    const auto d = docs.find(path);
    const bool last = k + 1 == obj.size();
    if (it->is_object()) {
      if (d != docs.end()) o << ind << "// " << d->second << "\n";
      o << ind << '"' << it.key() << "\": {\n";
      print_commented(o, *it, path, docs, depth + 1);
      o << ind << "}" << (last ? "" : ",") << "\n";
    } else {
      o << ind << '"' << it.key() << "\": " << it->dump() << (last ? "" : ",");
      if (d != docs.end()) o << "  // " << d->second;
      o << "\n";
    }
  }
}
}  // namespace

std::string commented_config(const ProjectConfig& cfg) {
  ProjectConfig c = cfg;
  Binder b(Binder::Mode::Save, nullptr, nullptr);
  b.start_save();
  bind_all(b, c);
  std::ostringstream o;
  o << "// atmd configuration: JSON with comments. Every key is optional; absent keys\n"
       "// keep the defaults shown here. Units are SI unless the key says otherwise.\n{\n";
  print_commented(o, b.saved, "", b.docs_, 1);
  o << "}\n";
  return o.str();
}

std::string controller_config_json(const ControllerConfig& c) {
  ControllerConfig copy = c;
  Binder b(Binder::Mode::Save, nullptr, nullptr);
  b.start_save();
  bind(b, "controller", copy, "");
  return b.saved["controller"].dump();
}

ControllerConfig parse_controller_config_json(const std::string& text, const std::string& name) {
  const json obj = parse_json_strictly(text, name, "controller configuration is ",
                                       /*comments=*/false, /*name_has_line=*/true);
  if (!obj.is_object()) throw InputError(name + ": controller configuration must be a JSON object");
  json root = json::object();
  root["controller"] = obj;
  ControllerConfig c;
  Binder b(Binder::Mode::Load, nullptr, &name);
  b.start_load(&root);
  bind(b, "controller", c, "");
  b.finish_load();
  try {
    c.validate();
  } catch (const InputError& e) {
    throw InputError(name + ": " + e.what());
  }
  return c;
}

}  // namespace atmd
