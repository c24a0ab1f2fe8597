// SPDX-License-Identifier: Apache-2.0
// Bad input to the tools (issue 5), case by case for the three file kinds a
// user hands to atmd: measurement CSVs, configs and vector files. Each case
// must be refused with an InputError that starts with "<file>:<line>:" and
// names the field; the CLI cases run the real atmd binary and check exit code
// 2, the message on stderr and that no output file appears.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>

#include "config/project_config.hpp"
#include "host/vector_format.hpp"
#include "host/vector_scenarios.hpp"
#include "io/csv.hpp"
#include "io/errors.hpp"

namespace atmd {
namespace {

namespace fs = std::filesystem;

void spit(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The InputError message of f(), "" if it returned; any other exception
// fails the test (bad input must never look like an internal error).
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not an InputError: " << e.what();
    return "<other exception>";
  }
  return "";
}

class BadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    // Parameterized names contain '/': one flat directory, removed whole in TearDown.
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name)
      if (c == '/') c = '_';
    dir_ =
        fs::temp_directory_path() / ("atmd_bad_input_" + std::to_string(::getpid()) + "_" + name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path file(const std::string& name, const std::string& text) const {
    spit(dir_ / name, text);
    return dir_ / name;
  }
  fs::path dir_;
};

// A case: the file text and the expected start of the message after the
// file name (so the line number is checked exactly).
struct Case {
  const char* name;
  std::string text;
  std::string expected;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }
std::string case_name(const ::testing::TestParamInfo<Case>& p) { return p.param.name; }

// ------------------------------------------------------- measurement CSVs

class BadCsv : public BadInput, public ::testing::WithParamInterface<Case> {};

// As `atmd identify spring` reads it: the two columns, then the domain checks.
void read_spring_csv(const fs::path& p) {
  const CsvTable t = read_csv(p, {"added_mass_kg", "frequency_hz"});
  t.check_column(
      "added_mass_kg", [](double v) { return v >= 0; }, "must be >= 0 kg");
  t.check_column(
      "frequency_hz", [](double v) { return v > 0; }, "must be > 0 Hz");
}

TEST_P(BadCsv, NamesFileLineAndField) {
  const fs::path p = file("m.csv", GetParam().text);
  const std::string msg = error_of([&] { read_spring_csv(p); });
  EXPECT_EQ(msg.rfind(p.string() + ":" + GetParam().expected, 0), 0u) << "message: " << msg;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadCsv,
    ::testing::Values(
        Case{"empty_file", "", "1: no data rows (empty file)"},
        Case{"header_only", "added_mass_kg,frequency_hz\n", "1: no data rows after the header"},
        Case{"truncated_row", "added_mass_kg,frequency_hz\n0,50.1\n0.1",
             "3: expected 2 fields, got 1 (missing field 'frequency_hz')"},
        Case{"wrong_header", "# rig\nmass,freq\n0,50\n",
             "2: missing columns 'added_mass_kg', 'frequency_hz' (available: mass, freq)"},
        Case{"non_numeric", "added_mass_kg,frequency_hz\n0,50\n0.1,fifty\n",
             "3: field 'frequency_hz': not a number: \"fifty\""},
        Case{"nan", "added_mass_kg,frequency_hz\nnan,50\n",
             "2: field 'added_mass_kg': not a finite number"},
        Case{"inf", "added_mass_kg,frequency_hz\n0,-inf\n",
             "2: field 'frequency_hz': not a finite number"},
        Case{"beyond_double", "added_mass_kg,frequency_hz\n0,1e999\n",
             "2: field 'frequency_hz': out of range"},
        // Comments and CRLF before the bad row: the line is the file's, not the row's index.
        Case{"negative_frequency",
             "# added masses\r\nadded_mass_kg,frequency_hz\r\n0,50\r\n# second\r\n0.1,-45\r\n",
             "5: field 'frequency_hz': -45 must be > 0 Hz"},
        Case{"negative_mass", "added_mass_kg,frequency_hz\n0,50\n-0.1,48\n",
             "3: field 'added_mass_kg': -0.1 must be >= 0 kg"}),
    case_name);

TEST_F(BadInput, CsvMissingFileAndDirectory) {
  EXPECT_EQ(error_of([&] { read_csv(dir_ / "nope.csv"); }),
            (dir_ / "nope.csv").string() + ": cannot open for reading (missing or not readable)");
  EXPECT_EQ(error_of([&] { read_csv(dir_); }), dir_.string() + ": cannot read: it is a directory");
}

TEST_F(BadInput, CsvGoodFileHasTheLineOfEveryRow) {
  const CsvTable t =
      read_csv(file("m.csv", "# c\nadded_mass_kg,frequency_hz\n0,50\n# x\n0.1,48\n"));
  EXPECT_EQ(t.row_lines, (std::vector<std::size_t>{3, 5}));
  EXPECT_NO_THROW(t.check_column(
      "frequency_hz", [](double v) { return v > 0; }, "> 0"));
}

// ---------------------------------------------------------------- configs

class BadConfig : public BadInput, public ::testing::WithParamInterface<Case> {};

TEST_P(BadConfig, NamesFileLineAndKey) {
  const fs::path p = file("c.jsonc", GetParam().text);
  const std::string msg = error_of([&] { load_config(p); });
  EXPECT_EQ(msg.rfind(p.string() + ":" + GetParam().expected, 0), 0u) << "message: " << msg;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadConfig,
    ::testing::Values(
        Case{"empty_file", "", "1: empty file"}, Case{"only_whitespace", "\n  \n", "1: empty file"},
        Case{"truncated", "{\n  \"rig\": {\n    \"m1\": 2,",
             "3: not valid JSON (column 13): syntax error"},
        Case{"syntax_error", "{\n  \"rig\": {\n    \"m1\": 2,,\n  }\n}\n",
             "3: not valid JSON (column 13): syntax error"},
        Case{"comment_unterminated", "{ /* rig\n \"rig\": {}\n}\n",
             "4: not valid JSON (column 1): syntax error while parsing object key - invalid "
             "comment"},
        Case{"top_level_array", "[1, 2]", " the top level must be a JSON object"},
        Case{"unknown_key", "{\n  \"rig\": {\n    \"m1\": 2,\n    \"mx\": 3\n  }\n}\n",
             "4: key 'rig.mx': unknown key (misspelt?)"},
        Case{"non_numeric", "{\"rig\": {\n \"k2\": \"stiff\"}}",
             "2: key 'rig.k2': must be a number"},
        Case{"nan_literal", "{\"rig\": {\n \"k2\": NaN}}", "2: not valid JSON (column 8)"},
        Case{"beyond_double", "{\"rig\": {\n \"k2\": -1e999}}",
             "2: key 'rig.k2': not valid JSON: number overflow"},
        Case{"negative_stiffness", "{\"rig_controller\": {\n \"k2\": -40714}}",
             "2: key 'rig_controller.k2': must be positive"},
        Case{"integer_wraps", "{\"rig_controller\": {\n \"period_average\": 18446744073709551615}}",
             "2: key 'rig_controller.period_average': out of range"},
        Case{"bits_out_of_range", "{\"boundary\": {\"accel_adc\": {\n \"bits\": 64}}}",
             "2: key 'boundary.accel_adc.bits': must be in 2..31"},
        Case{"wrong_type_object", "{\n \"rig\": 5}", "2: key 'rig': must be an object"},
        Case{"window_inverted", "{\"rig_controller\": {\n \"window_lo_hz\": 56}}",
             "2: key 'rig_controller.window_hi_hz': must exceed window_lo_hz"},
        Case{"prefilter_shift_too_large", "{\"rig_controller\": {\n \"ref_prefilter_shift\": 13}}",
             "2: key 'rig_controller.ref_prefilter_shift': must be in 0..12"},
        Case{"stuck_time_too_short", "{\"rig_controller\": {\n \"sensor_stuck_s\": 1e-5}}",
             "2: key 'rig_controller.sensor_stuck_s': must be in [16 Ts, 65535 Ts]"},
        Case{"hold_beyond_counter", "{\"rig_controller\": {\n \"sensor_hold_s\": 2.0}}",
             "2: key 'rig_controller.sensor_hold_s': must be in [Ts, 65535 Ts]"},
        Case{"tuner_step_above_one", "{\"rig_controller\": {\n \"tuner_step\": 1.5}}",
             "2: key 'rig_controller.tuner_step': must be in (0, 1]"},
        Case{"tuner_lock_in_too_short",
             "{\"rig_controller\": {\n \"tuner_periods\": 20, \"tuner_max_periods\": 10}}",
             "2: key 'rig_controller.tuner_max_periods': must be in tuner_periods..100000"},
        // nlohmann would keep the second value silently.
        Case{"duplicate_key", "{\n \"rig\": {\n  \"m1\": 2,\n  \"m1\": 3\n }\n}\n",
             "4: key 'rig.m1': set twice"}),
    case_name);

TEST_F(BadInput, ConfigMissingFileAndDirectory) {
  EXPECT_EQ(error_of([&] { load_config(dir_ / "nope.jsonc"); }),
            (dir_ / "nope.jsonc").string() + ": cannot open config file (missing or not readable)");
  EXPECT_EQ(error_of([&] { load_config(dir_); }),
            dir_.string() + ": cannot read config file: it is a directory");
}

// ------------------------------------------------------------ vector files

// A good three-period file, line by line; line k (1-based) is lines[k - 1].
class BadVectors : public BadInput {
 protected:
  static void SetUpTestSuite() {
    std::stringstream ss(atmd_hls::format_vectors(atmd_hls::generate_vectors("smoke", 1, 3)));
    for (std::string l; std::getline(ss, l);) good_.push_back(l);
  }
  // Message for the file with line `line` replaced (empty text: removed) and
  // the file cut after `keep` lines (0: all).
  std::string error_with(size_t line, const std::string& text, size_t keep = 0) const {
    std::vector<std::string> v = good_;
    if (line > 0) v[line - 1] = text;
    if (keep > 0) v.resize(keep);
    std::string s;
    for (const auto& l : v) s += l + "\n";
    const fs::path p = file("v.csv", s);
    return error_of([&] { atmd_hls::read_vectors(p); });
  }
  // A data row with one field replaced.
  std::string row_with(size_t row, int column, const std::string& value) const {
    return row_with(row, {{column, value}});
  }
  std::string row_with(size_t row,
                       std::initializer_list<std::pair<int, std::string> > fields) const {
    std::vector<std::string> f;
    std::stringstream ss(good_[kFirstRow - 1 + row]);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    for (const auto& [column, value] : fields) f[static_cast<size_t>(column)] = value;
    std::string s;
    for (size_t k = 0; k < f.size(); ++k) s += (k ? "," : "") + f[k];
    return s;
  }
  std::string at(size_t line) const {
    return (dir_ / "v.csv").string() + ":" + std::to_string(line);
  }

  static constexpr size_t kConfigLine = 6, kHeaderLine = 7, kFirstRow = 8;
  static std::vector<std::string> good_;
};
std::vector<std::string> BadVectors::good_;

#define EXPECT_STARTS_WITH(msg, prefix)                      \
  do {                                                       \
    const std::string m_ = (msg);                            \
    EXPECT_EQ(m_.rfind(prefix, 0), 0u) << "message: " << m_; \
  } while (0)

TEST_F(BadVectors, TheGoodFileReads) {
  ASSERT_EQ(good_.size(), kFirstRow + 2);
  ASSERT_EQ(good_[kConfigLine - 1].rfind("# config 0: {", 0), 0u);
  ASSERT_EQ(good_[kHeaderLine - 1].rfind("n,reset,", 0), 0u);
  EXPECT_EQ(error_with(0, ""), "");
}

TEST_F(BadVectors, EmptyMissingOrDirectory) {
  EXPECT_EQ(error_of([&] { atmd_hls::read_vectors(file("v.csv", "")); }), at(1) + ": empty file");
  EXPECT_EQ(error_of([&] { atmd_hls::read_vectors(dir_ / "nope.csv"); }),
            (dir_ / "nope.csv").string() + ": cannot open vector file (missing or not readable)");
  EXPECT_EQ(error_of([&] { atmd_hls::read_vectors(dir_); }),
            dir_.string() + ": cannot read vector file: it is a directory");
}

TEST_F(BadVectors, WrongMagicOrVersion) {
  EXPECT_STARTS_WITH(error_with(1, "n,reset,config_write"), at(1) + ": not an atmd vector file");
  EXPECT_STARTS_WITH(error_with(1, "# atmd-vectors 4"),
                     at(1) + ": unsupported format version '4' (this reader: 3)");
  EXPECT_STARTS_WITH(error_with(1, "# atmd-vectors 2"),  // before the tuner's commands
                     at(1) + ": unsupported format version '2' (this reader: 3)");
  EXPECT_STARTS_WITH(error_with(1, "# atmd-vectors 1"),  // before sensor_stuck/sensor_fault
                     at(1) + ": unsupported format version '1' (this reader: 3)");
  EXPECT_STARTS_WITH(error_with(1, "# atmd-vectors 1.0"), at(1) + ": unsupported format version");
}

TEST_F(BadVectors, TruncatedHeaderOrBody) {
  EXPECT_STARTS_WITH(error_with(0, "", 3),
                     at(4) + ": truncated header: expected '# generator: ...'");
  EXPECT_STARTS_WITH(error_with(0, "", kConfigLine), at(kHeaderLine) + ": truncated");
  EXPECT_STARTS_WITH(error_with(0, "", kHeaderLine), at(kHeaderLine) + ": no data rows");
  // Cut in the middle of the last row, as a full disk or an interrupted copy leaves it.
  const std::string last = good_.back();
  EXPECT_STARTS_WITH(error_with(kFirstRow + 2, last.substr(0, last.size() / 2)),
                     at(kFirstRow + 2) + ": truncated row: missing field");
  EXPECT_STARTS_WITH(error_with(kFirstRow + 1, ""), at(kFirstRow + 1) + ": empty line");
}

TEST_F(BadVectors, WrongHeaderLines) {
  EXPECT_STARTS_WITH(error_with(2, "# scenery: smoke"), at(2) + ": expected '# scenario: ...'");
  EXPECT_STARTS_WITH(error_with(3, "# seed: -1"), at(3) + ": seed: not an unsigned integer");
  // "\r\r\n": the reader drops one '\r', the other would be written back (fuzz_vectors).
  EXPECT_STARTS_WITH(error_with(2, "# scenario: smoke\r\r"),
                     at(2) + ": scenario: control character in the value");
  EXPECT_STARTS_WITH(error_with(4, "# generator: atmd\t0.1"),
                     at(4) + ": generator: control character in the value");
  EXPECT_STARTS_WITH(error_with(kConfigLine, "# config 1: {}"),
                     at(kConfigLine) + ": config lines must be numbered 0, 1, ... in order");
  EXPECT_STARTS_WITH(error_with(kHeaderLine, "n,reset,config_write,config_id,oops"),
                     at(kHeaderLine) + ": column header differs from format 3");
}

TEST_F(BadVectors, BadConfigLines) {
  EXPECT_STARTS_WITH(error_with(kConfigLine, "# config 0: {\"Ts\": 2e-5,"),
                     at(kConfigLine) + ": controller configuration is not valid JSON (column 13)");
  EXPECT_STARTS_WITH(error_with(kConfigLine, "# config 0: {\"window_lo_hz\": 60}"),
                     at(kConfigLine) + ": controller.window_hi_hz must exceed window_lo_hz");
  EXPECT_STARTS_WITH(error_with(kConfigLine, "# config 0: {\"k2\": 1, \"k2\": 2}"),
                     at(kConfigLine) + ": key 'k2': set twice");
  EXPECT_STARTS_WITH(error_with(kConfigLine, "# config 0: {\"k2\": \"stiff\"}"),
                     at(kConfigLine) + ": key 'controller.k2': must be a number");
  // Valid for the float controller, but not for the core the vectors are for.
  EXPECT_STARTS_WITH(error_with(kConfigLine, "# config 0: {\"accel_adc_bits\": 16}"),
                     at(kConfigLine) + ": config 0: controller: the HLS core is built for 24-bit");
}

TEST_F(BadVectors, BadFields) {
  using namespace atmd_hls;
  const size_t line = kFirstRow + 1;  // the second row
  const auto bad = [&](int column, const std::string& value) {
    return error_with(line, row_with(1, column, value));
  };
  EXPECT_STARTS_WITH(bad(kAccelTable, "12x"), at(line) + ": field 'accel_table': not an integer");
  EXPECT_STARTS_WITH(bad(kDac, "nan"), at(line) + ": field 'dac': not an integer: \"nan\"");
  EXPECT_STARTS_WITH(bad(kFe, "inf"), at(line) + ": field 'fe': not an integer");
  EXPECT_STARTS_WITH(bad(kFe, "1.5"), at(line) + ": field 'fe': not an integer");
  EXPECT_STARTS_WITH(bad(kReference, ""), at(line) + ": field 'reference': empty");
  EXPECT_STARTS_WITH(bad(kV1, "99999999999999999999"), at(line) + ": field 'v1': out of range");
  EXPECT_STARTS_WITH(bad(kReference, "8388608"),
                     at(line) + ": field 'reference': outside the 24-bit ADC range");
  EXPECT_STARTS_WITH(bad(kDac, "-32769"), at(line) + ": field 'dac': outside the 16-bit DAC range");
  EXPECT_STARTS_WITH(bad(kActive, "2"), at(line) + ": field 'active': not 0 or 1");
  EXPECT_STARTS_WITH(bad(kConfigId, "1"), at(line) + ": field 'config_id': no such config");
  EXPECT_STARTS_WITH(bad(kN, "5"), at(line) + ": field 'n': expected 1");
  // Raw values the core's formats cannot hold: fe is Q8.32 (40 bits), ramp UQ1.31.
  EXPECT_STARTS_WITH(bad(kFe, std::to_string(1LL << 39)),
                     at(line) + ": field 'fe': outside its format");
  EXPECT_STARTS_WITH(bad(kRamp, "-1"), at(line) + ": field 'ramp': outside its format");
  EXPECT_STARTS_WITH(bad(kRamp, std::to_string(1LL << 32)), at(line) + ": field 'ramp': outside");
  EXPECT_EQ(bad(kFe, std::to_string((1LL << 39) - 1)), "");  // the largest Q8.32 value is fine
  EXPECT_STARTS_WITH(error_with(line, good_[line - 1] + ",7"),
                     at(line) + ": extra field after 'float_dac'");
  // The tuner's command: one that changes the tuner (a bin read does not),
  // its bin and values only with a load, the bin within the table's limit.
  EXPECT_STARTS_WITH(bad(kTunerCmd, "4"), at(line) + ": field 'tuner_cmd': not 0 or a TUNER_CTRL");
  EXPECT_STARTS_WITH(bad(kTunerCmd, "-1"), at(line) + ": field 'tuner_cmd': not 0 or a TUNER_CTRL");
  EXPECT_STARTS_WITH(bad(kTunerBin, "3"),
                     at(line) + ": field 'tuner_bin': not 0 without a bin load");
  EXPECT_STARTS_WITH(bad(kTunerBeta, "-5"),
                     at(line) + ": field 'tuner_beta': not 0 without a bin load");
  const auto load = [&](const std::string& bin) {  // any raw Q20.44 value: the core clamps it
    return error_with(line, row_with(1, {{kTunerCmd, "5"},
                                         {kTunerBin, bin},
                                         {kTunerStiffness, "-9223372036854775808"}}));
  };
  EXPECT_EQ(load("256"), "");  // the last bin of the largest table
  EXPECT_STARTS_WITH(load("257"), at(line) + ": field 'tuner_bin': outside 0..256");
  EXPECT_STARTS_WITH(load("-1"), at(line) + ": field 'tuner_bin': outside 0..256");
}

// ------------------------------------------------------------- the CLI

#ifdef ATMD_BINARY
struct CliRun {
  int exit_code;
  std::string out, err;
};

class BadInputCli : public BadInput {
 protected:
  CliRun atmd(const std::string& args) const {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string cmd = std::string("'") + ATMD_BINARY + "' " + args + " > '" + out.string() +
                            "' 2> '" + err.string() + "'";
    const int status = std::system(cmd.c_str());
    EXPECT_TRUE(WIFEXITED(status)) << cmd << ": did not exit normally (" << status << ")";
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  }
  std::string q(const fs::path& p) const { return "'" + p.string() + "'"; }
};

TEST_F(BadInputCli, GoodRunWritesTheFile) {
  // The control for the cases below: the same command with good input works.
  const fs::path cfg = file("good.jsonc", "{\"boundary\": {\"seed\": 3}}");
  const CliRun r =
      atmd("vectors generate smoke --periods 20 --config " + q(cfg) + " --out " + q(dir_ / "o"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "o" / "smoke.csv"));
}

TEST_F(BadInputCli, BadConfigExits2AndWritesNothing) {
  const fs::path cfg = file("bad.jsonc", "{\n \"rig\": {\n  \"m1\": 2,\n  \"m1\": 3\n }\n}\n");
  const CliRun r =
      atmd("vectors generate smoke --periods 20 --config " + q(cfg) + " --out " + q(dir_ / "o"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "atmd: error: " + cfg.string() + ":4: key 'rig.m1': set twice\n");
  EXPECT_FALSE(fs::exists(dir_ / "o" / "smoke.csv"));
}

TEST_F(BadInputCli, UnknownScenarioAfterAGoodOneWritesNothing) {
  const CliRun r = atmd("vectors generate smoke smokey --periods 20 --out " + q(dir_ / "o"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown scenario 'smokey'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "o" / "smoke.csv"));
}

TEST_F(BadInputCli, BadMeasurementCsvExits2) {
  const fs::path csv = file("masses.csv", "added_mass_kg,frequency_hz\n0,50\n0.1,NaN\n");
  const CliRun r = atmd("identify spring " + q(csv) + " --json --out " + q(dir_ / "o"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "atmd: error: " + csv.string() +
                       ":3: field 'frequency_hz': not a finite number: \"NaN\"\n");
  EXPECT_EQ(r.out, "");  // no half JSON document either
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}

TEST_F(BadInputCli, MissingFilesExit2AndNameTheFile) {
  for (const std::string& cmd :
       {"identify spring " + q(dir_ / "nope.csv"), "config --check " + q(dir_ / "nope.csv"),
        "vectors check " + q(dir_ / "nope.csv")}) {
    const CliRun r = atmd(cmd);
    EXPECT_EQ(r.exit_code, 2) << cmd;
    EXPECT_NE(r.err.find((dir_ / "nope.csv").string()), std::string::npos) << cmd << ": " << r.err;
  }
}

TEST_F(BadInputCli, DemoDocWithoutItsMarkersFailsBeforeTheRun) {
  const fs::path doc = file("results.md", "# Results\n\nno markers here\n");
  const CliRun r = atmd("demo --update-doc " + q(doc) + " --out " + q(dir_ / "o"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(doc.string() + ": no <!-- demo:begin -->"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(doc), "# Results\n\nno markers here\n");
  EXPECT_FALSE(fs::exists(dir_ / "o" / "report.txt"));  // nothing ran
}

TEST_F(BadInputCli, TruncatedVectorFileExits2) {
  const std::string good = atmd_hls::format_vectors(atmd_hls::generate_vectors("smoke", 1, 3));
  const fs::path v = file("v.csv", good.substr(0, good.size() - 20));
  const CliRun r = atmd("vectors check " + q(v));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("atmd: error: " + v.string() + ":10: truncated row: missing field", 0), 0u)
      << r.err;
}
#endif

}  // namespace
}  // namespace atmd
