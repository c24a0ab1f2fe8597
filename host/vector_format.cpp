// SPDX-License-Identifier: Apache-2.0
#include "host/vector_format.hpp"

#include <charconv>
#include <fstream>
#include <sstream>

#include "config/project_config.hpp"
#include "host/pack_config.hpp"
#include "host/register_map.hpp"
#include "io/atomic_file.hpp"
#include "io/errors.hpp"

namespace atmd_hls {

const std::vector<std::string>& vector_columns() {
  static const std::vector<std::string> c = {"n",
                                             "reset",
                                             "config_write",
                                             "config_id",
                                             "tuner_cmd",
                                             "tuner_bin",
                                             "tuner_stiffness",
                                             "tuner_beta",
                                             "accel_table",
                                             "accel_absorber",
                                             "reference",
                                             "dac",
                                             "active",
                                             "limited",
                                             "dac_saturated",
                                             "adc_clip",
                                             "ref_lost",
                                             "fe_valid",
                                             "config_rejected",
                                             "math_error",
                                             "sensor_stuck",
                                             "sensor_fault",
                                             "fe",
                                             "period",
                                             "a1",
                                             "v1",
                                             "x1",
                                             "a2",
                                             "v2",
                                             "x2",
                                             "gamma",
                                             "beta",
                                             "g_p",
                                             "g_v",
                                             "force",
                                             "command",
                                             "ramp",
                                             "float_dac"};
  return c;
}

namespace {

const char* kFormats =
    "accel_*,reference=24-bit ADC code; dac,float_dac=16-bit DAC code; fe=Q8.32 Hz; "
    "period=Q16.32 samples; a1,a2=Q4.44 FS; v1,x1,v2,x2=Q10.46 FS; gamma,beta=Q20.44 "
    "(core units); g_p,g_v=Q8.40; force,command=Q8.40 DAC FS; ramp=UQ1.31; flags 0/1; "
    "tuner_cmd=TUNER_CTRL code; tuner_stiffness,tuner_beta=Q20.44 (core units)";

[[noreturn]] void fail(const std::string& src, size_t line, const std::string& what) {
  throw atmd::InputError(src + ":" + std::to_string(line) + ": " + what);
}

struct RawRange {
  int column;
  std::int64_t lo, hi;
};

// Every trace format saturates, so the extremes of a raw field are those of a
// saturated huge value; a field beyond them cannot have come from the core.
template <class T>
RawRange raw_range(int column) {
  return {column, static_cast<std::int64_t>(atmd_raw(T(-1e300))),
          static_cast<std::int64_t>(atmd_raw(T(1e300)))};
}

const std::vector<RawRange>& trace_ranges() {
  typedef DefaultFormats F;
  static const std::vector<RawRange> r = {
      raw_range<F::freq_t>(kFe),      raw_range<F::period_t>(kPeriod),
      raw_range<F::lpf_state_t>(kA1), raw_range<F::integ_t>(kV1),
      raw_range<F::integ_t>(kX1),     raw_range<F::lpf_state_t>(kA2),
      raw_range<F::integ_t>(kV2),     raw_range<F::integ_t>(kX2),
      raw_range<F::slow_t>(kGamma),   raw_range<F::slow_t>(kBeta),
      raw_range<F::gain_t>(kGp),      raw_range<F::gain_t>(kGv),
      raw_range<F::force_t>(kForce),  raw_range<F::force_t>(kCommand),
      raw_range<F::ramp_t>(kRamp)};
  return r;
}

}  // namespace

std::string format_vectors(const VectorSet& s) {
  std::ostringstream o;
  o << "# atmd-vectors " << kVectorFormatVersion << "\n"
    << "# scenario: " << s.scenario << "\n"
    << "# seed: " << s.seed << "\n"
    << "# generator: " << s.generator << "\n"
    << "# formats: " << kFormats << "\n";
  for (size_t k = 0; k < s.configs.size(); ++k)
    o << "# config " << k << ": " << atmd::controller_config_json(s.configs[k]) << "\n";
  const auto& cols = vector_columns();
  for (size_t c = 0; c < cols.size(); ++c) o << (c ? "," : "") << cols[c];
  o << "\n";
  char buf[32];
  for (const auto& r : s.rows) {
    for (int c = 0; c < kColumnCount; ++c) {
      const auto res = std::to_chars(buf, buf + sizeof buf, r.v[c]);
      if (c) o << ',';
      o.write(buf, res.ptr - buf);
    }
    o << "\n";
  }
  return o.str();
}

void write_vectors(const std::filesystem::path& path, const VectorSet& set) {
  atmd::write_file_atomically(path, format_vectors(set));
}

VectorSet parse_vectors(const std::string& text, const std::string& src) {
  VectorSet s;
  std::istringstream in(text);
  std::string line;
  size_t ln = 0;
  auto next = [&]() -> bool {
    if (!std::getline(in, line)) return false;
    ++ln;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  };
  auto header_value = [&](const std::string& key) {
    if (!next()) fail(src, ln + 1, "truncated header: expected '# " + key + ": ...'");
    const std::string p = "# " + key + ": ";
    if (line.rfind(p, 0) != 0) fail(src, ln, "expected '# " + key + ": ...'");
    // A control character (a second '\r' of "\r\r\n", say) would be written back
    // as part of the line and read differently (fuzz/fuzz_vectors round trip).
    for (const char ch : line)
      if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f)
        fail(src, ln, key + ": control character in the value");
    return line.substr(p.size());
  };
  if (!next() || line.empty()) fail(src, 1, "empty file");
  if (line.rfind("# atmd-vectors ", 0) != 0)
    fail(src, 1, "not an atmd vector file (no '# atmd-vectors' line)");
  if (line != "# atmd-vectors " + std::to_string(kVectorFormatVersion))
    fail(src, 1,
         "unsupported format version '" + line.substr(15) +
             "' (this reader: " + std::to_string(kVectorFormatVersion) + ")");
  s.scenario = header_value("scenario");
  const std::string seed = header_value("seed");
  const auto sr = std::from_chars(seed.data(), seed.data() + seed.size(), s.seed);
  if (sr.ec != std::errc() || sr.ptr != seed.data() + seed.size())
    fail(src, ln, "seed: not an unsigned integer");
  s.generator = header_value("generator");
  header_value("formats");
  while (true) {
    if (!next()) fail(src, ln + 1, "truncated: no column header");
    const std::string p = "# config " + std::to_string(s.configs.size()) + ": ";
    if (line.rfind("# config ", 0) != 0) break;
    if (line.rfind(p, 0) != 0) fail(src, ln, "config lines must be numbered 0, 1, ... in order");
    const std::string where = src + ":" + std::to_string(ln);
    s.configs.push_back(atmd::parse_controller_config_json(line.substr(p.size()), where));
    // A valid float configuration may still not fit the core's registers;
    // replay would fail on it later without naming the line.
    try {
      pack_config<DefaultFormats>(s.configs.back());
    } catch (const atmd::InputError& e) {
      throw atmd::InputError(where + ": config " + std::to_string(s.configs.size() - 1) + ": " +
                             e.what());
    }
  }
  if (s.configs.empty()) fail(src, ln, "no '# config 0: {...}' line");
  {
    std::string expect;
    const auto& cols = vector_columns();
    for (size_t c = 0; c < cols.size(); ++c) expect += (c ? "," : "") + cols[c];
    if (line != expect)
      fail(src, ln,
           "column header differs from format " + std::to_string(kVectorFormatVersion) +
               ": expected '" + expect + "'");
  }
  const auto& cols = vector_columns();
  while (next()) {
    if (line.empty()) fail(src, ln, "empty line");
    VectorRow r{};
    const char* p = line.data();
    const char* end = line.data() + line.size();
    for (int c = 0; c < kColumnCount; ++c) {
      const char* f = p;
      while (p < end && *p != ',') ++p;
      if (f == p && p == end)  // the row stops after a comma: cut off, not just one blank field
        fail(src, ln, "truncated row: missing field '" + cols[static_cast<size_t>(c)] + "'");
      if (f == p) fail(src, ln, "field '" + cols[static_cast<size_t>(c)] + "': empty");
      const auto res = std::from_chars(f, p, r.v[c]);
      if (res.ec == std::errc::result_out_of_range)
        fail(src, ln, "field '" + cols[static_cast<size_t>(c)] + "': out of range");
      if (res.ec != std::errc() || res.ptr != p)
        fail(src, ln,
             "field '" + cols[static_cast<size_t>(c)] + "': not an integer: \"" +
                 std::string(f, p) + "\"");
      if (c + 1 < kColumnCount) {
        if (p == end)
          fail(src, ln, "truncated row: missing field '" + cols[static_cast<size_t>(c + 1)] + "'");
        ++p;
      }
    }
    if (p != end) fail(src, ln, "extra field after 'float_dac'");
    if (r.v[kN] != static_cast<std::int64_t>(s.rows.size()))
      fail(src, ln, "field 'n': expected " + std::to_string(s.rows.size()));
    const std::int64_t adc_lo = -(1 << 23), adc_hi = (1 << 23) - 1;
    for (int c : {kAccelTable, kAccelAbsorber, kReference})
      if (r.v[c] < adc_lo || r.v[c] > adc_hi)
        fail(src, ln, "field '" + cols[static_cast<size_t>(c)] + "': outside the 24-bit ADC range");
    for (int c : {kDac, kFloatDac})
      if (r.v[c] < -32768 || r.v[c] > 32767)
        fail(src, ln, "field '" + cols[static_cast<size_t>(c)] + "': outside the 16-bit DAC range");
    for (int c : {kReset, kConfigWrite, kActive, kLimited, kDacSaturated, kAdcClip, kRefLost,
                  kFeValid, kConfigRejected, kMathError, kSensorStuck, kSensorFault})
      if (r.v[c] != 0 && r.v[c] != 1)
        fail(src, ln, "field '" + cols[static_cast<size_t>(c)] + "': not 0 or 1");
    if (r.v[kConfigId] < 0 || r.v[kConfigId] >= static_cast<std::int64_t>(s.configs.size()))
      fail(src, ln, "field 'config_id': no such config");
    const std::int64_t cmd = r.v[kTunerCmd];
    if (cmd != 0 && cmd != kTunerCmdFreeze && cmd != kTunerCmdUnfreeze &&
        cmd != kTunerCmdResetToDesign && cmd != kTunerCmdLoadBin)
      fail(src, ln,
           "field 'tuner_cmd': not 0 or a TUNER_CTRL command that changes the tuner (1, 2, 3, 5)");
    if (cmd == kTunerCmdLoadBin) {
      if (r.v[kTunerBin] < 0 || r.v[kTunerBin] >= kTunerMaxBins)
        fail(src, ln, "field 'tuner_bin': outside 0.." + std::to_string(kTunerMaxBins - 1));
    } else {
      for (int c : {kTunerBin, kTunerStiffness, kTunerBeta})
        if (r.v[c] != 0)
          fail(src, ln, "field '" + cols[static_cast<size_t>(c)] + "': not 0 without a bin load");
    }
    for (const RawRange& f : trace_ranges())
      if (r.v[f.column] < f.lo || r.v[f.column] > f.hi)
        fail(src, ln,
             "field '" + cols[static_cast<size_t>(f.column)] + "': outside its format (raw " +
                 std::to_string(f.lo) + ".." + std::to_string(f.hi) + ")");
    s.rows.push_back(r);
  }
  if (s.rows.empty()) fail(src, ln, "no data rows");
  return s;
}

VectorSet read_vectors(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw atmd::InputError(path.string() + ": cannot read vector file: it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw atmd::InputError(path.string() + ": cannot open vector file (missing or not readable)");
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw atmd::InputError(path.string() + ": read error");
  return parse_vectors(ss.str(), path.string());
}

}  // namespace atmd_hls
