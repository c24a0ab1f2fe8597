// SPDX-License-Identifier: Apache-2.0
// Tests for golden_model/io: CSV round trip and strict parsing, atomic
// output files, gnuplot PNGs and the progress bar.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/csv.hpp"
#include "io/errors.hpp"
#include "io/plot.hpp"
#include "io/progress.hpp"

namespace atmd {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return std::move(s).str();
}

void spit(const fs::path& p, std::string_view text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

// Each test gets its own empty directory, removed afterwards.
class IoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("atmd_io_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path dir_;
};

// Message of the InputError thrown by parse_csv, or "" if none was thrown.
std::string parse_error(std::string_view text, const std::string& name = "measured.csv") {
  try {
    parse_csv(text, name);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// ------------------------------------------------------------ round trip

using IoCsvRoundTrip = IoTest;

TEST_F(IoCsvRoundTrip, ValuesAreBitIdentical) {
  const std::vector<double> values = {0.0,
                                      -0.0,
                                      0.1,
                                      1.0 / 3.0,
                                      -2.0 / 3.0,
                                      std::numbers::pi,
                                      1e-300,
                                      std::numeric_limits<double>::denorm_min(),
                                      std::numeric_limits<double>::min(),
                                      std::numeric_limits<double>::max(),
                                      -std::numeric_limits<double>::max(),
                                      std::numeric_limits<double>::epsilon(),
                                      123456789012345678.0,
                                      1e22,
                                      5e-324,
                                      0.30000000000000004,
                                      9007199254740993.0,
                                      -1.5e-7};
  const fs::path path = dir_ / "rt.csv";
  {
    CsvWriter w(path, {"index", "value", "neg"}, {"units: s, m/s^2", "seed = 42"});
    w.comment("multi\nline");
    for (std::size_t i = 0; i < values.size(); ++i) {
      w.row(static_cast<int>(i), values[i], -values[i]);
    }
    EXPECT_EQ(w.rows_written(), values.size());
    w.commit();
  }
  const CsvTable t = read_csv(path, {"index", "value", "neg"});
  ASSERT_EQ(t.rows(), values.size());
  EXPECT_EQ(t.header, (std::vector<std::string>{"index", "value", "neg"}));
  EXPECT_EQ(t.comments,
            (std::vector<std::string>{"units: s, m/s^2", "seed = 42", "multi", "line"}));
  EXPECT_EQ(t.header_line, 5u);
  const auto& v = t.column("value");
  const auto& n = t.column("neg");
  for (std::size_t i = 0; i < values.size(); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(v[i]), std::bit_cast<std::uint64_t>(values[i])) << i;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(n[i]), std::bit_cast<std::uint64_t>(-values[i])) << i;
    EXPECT_EQ(t.column("index")[i], static_cast<double>(i));
  }
}

TEST_F(IoCsvRoundTrip, SpanRowsAndShortestText) {
  const fs::path path = dir_ / "span.csv";
  CsvWriter w(path, {"a", "b"});
  const std::array<double, 2> r{0.1, 2.0};
  w.row(r);
  w.row(std::vector<double>{1e21, -0.0});
  w.commit();
  EXPECT_EQ(slurp(path), "a,b\n0.1,2\n1e+21,-0\n");
}

TEST_F(IoCsvRoundTrip, WriterRejectsWrongArityAndNonFinite) {
  CsvWriter w(dir_ / "bad.csv", {"a", "b"});
  EXPECT_THROW(w.row(1.0), std::invalid_argument);
  EXPECT_THROW(w.row(1.0, 2.0, 3.0), std::invalid_argument);
  EXPECT_THROW(w.row(1.0, std::nan("")), std::domain_error);
  EXPECT_THROW(w.row(std::numeric_limits<double>::infinity(), 1.0), std::domain_error);
  w.row(1.0, 2.0);
  EXPECT_THROW(w.comment("too late"), std::logic_error);
}

TEST_F(IoCsvRoundTrip, WriterRejectsBadColumnNames) {
  EXPECT_THROW(CsvWriter(dir_ / "x.csv", {}), std::invalid_argument);
  EXPECT_THROW(CsvWriter(dir_ / "x.csv", {"a", "a"}), std::invalid_argument);
  EXPECT_THROW(CsvWriter(dir_ / "x.csv", {"a,b"}), std::invalid_argument);
  EXPECT_THROW(CsvWriter(dir_ / "x.csv", {"#a"}), std::invalid_argument);
  EXPECT_THROW(CsvWriter(dir_ / "x.csv", {" a"}), std::invalid_argument);
  EXPECT_THROW(CsvWriter(dir_ / "x.csv", {""}), std::invalid_argument);
  EXPECT_THROW(CsvWriter(dir_ / "x.csv", {"\"q\""}), std::invalid_argument);
  EXPECT_TRUE(entries().empty());  // failed writers leave nothing behind
}

TEST_F(IoCsvRoundTrip, HeaderOnlyWriterFileIsRejectedByReader) {
  const fs::path path = dir_ / "empty.csv";
  CsvWriter w(path, {"t", "x"});
  w.commit();
  EXPECT_EQ(slurp(path), "t,x\n");
  try {
    read_csv(path);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ":1: no data rows"), std::string::npos)
        << e.what();
  }
}

TEST_F(IoCsvRoundTrip, UncommittedWriterLeavesNothing) {
  {
    CsvWriter w(dir_ / "out.csv", {"t"});
    w.row(1.0);
  }
  EXPECT_TRUE(entries().empty());
}

// ---------------------------------------------------------------- parsing

TEST(IoCsvParse, AcceptsCrlfSpacesTrailingNewlineAndComments) {
  const std::string text =
      "\xEF\xBB\xBF# units: s\r\n"
      "\r\n"
      " t , \"accel\" ,force\r\n"
      "0, 1.5 ,\t-2\r\n"
      "# mid-data comment\r\n"
      "1e-3,+2,3E2\r\n"
      "\r\n";
  const CsvTable t = parse_csv(text, "mem");
  EXPECT_EQ(t.source, "mem");
  EXPECT_EQ(t.header, (std::vector<std::string>{"t", "accel", "force"}));
  EXPECT_EQ(t.header_line, 3u);
  EXPECT_EQ(t.comments, (std::vector<std::string>{"units: s", "mid-data comment"}));
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.column("t"), (std::vector<double>{0.0, 1e-3}));
  EXPECT_EQ(t.column("accel"), (std::vector<double>{1.5, 2.0}));
  EXPECT_EQ(t.column("force"), (std::vector<double>{-2.0, 300.0}));
  EXPECT_EQ(t.column_index("force"), 2u);
  EXPECT_TRUE(t.has_column("accel"));
  EXPECT_FALSE(t.has_column("Accel"));
}

TEST(IoCsvParse, NoTrailingNewlineAndSingleColumn) {
  const CsvTable t = parse_csv("x\n1\n2", "mem");
  EXPECT_EQ(t.column("x"), (std::vector<double>{1.0, 2.0}));
}

struct BadCase {
  const char* name;
  const char* text;
  const char* expected;  // substring of the message
};

// Readable test names in ctest output instead of a byte dump.
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class IoCsvMalformed : public ::testing::TestWithParam<BadCase> {};

TEST_P(IoCsvMalformed, InputErrorNamesFileLineAndField) {
  const BadCase& c = GetParam();
  const std::string msg = parse_error(c.text);
  ASSERT_FALSE(msg.empty()) << "no InputError for " << c.name;
  EXPECT_NE(msg.find(c.expected), std::string::npos) << "message: " << msg;
  EXPECT_EQ(msg.rfind("measured.csv:", 0), 0u) << "message: " << msg;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, IoCsvMalformed,
    ::testing::Values(
        BadCase{"truncated", "t,x,y\n0,1,2\n1,2\n",
                "measured.csv:3: expected 3 fields, got 2 (missing field 'y')"},
        BadCase{"extra", "t,x,y\n0,1,2,3,4\n",
                "measured.csv:2: expected 3 fields, got 5 (extra field after 'y')"},
        BadCase{"trailing_comma", "t,x\n0,1,\n", "measured.csv:2: expected 2 fields, got 3"},
        BadCase{"non_numeric", "# c\nt,freq_hz\n0,4x5\n",
                "measured.csv:3: field 'freq_hz': not a number: \"4x5\""},
        BadCase{"text", "t,x\nabc,1\n", "measured.csv:2: field 't': not a number: \"abc\""},
        BadCase{"nan", "t,x\n0,1\n1,nan\n", "measured.csv:3: field 'x': not a finite number"},
        BadCase{"NaN", "t,x\n0,NaN\n", "measured.csv:2: field 'x': not a finite number"},
        BadCase{"inf", "t,x\n0,inf\n", "measured.csv:2: field 'x': not a finite number"},
        BadCase{"minus_infinity", "t,x\n-Infinity,1\n",
                "measured.csv:2: field 't': not a finite number"},
        BadCase{"overflow", "t,x\n1e999,1\n", "measured.csv:2: field 't': out of range"},
        BadCase{"empty_field", "t,x,y\n0,,2\n", "measured.csv:2: field 'x': empty"},
        BadCase{"blank_field", "t,x\n0,  \r\n", "measured.csv:2: field 'x': empty"},
        BadCase{"double_sign", "t,x\n0,+-1\n", "measured.csv:2: field 'x': not a number"},
        BadCase{"hex", "t,x\n0,0x10\n", "measured.csv:2: field 'x': not a number"},
        BadCase{"two_numbers", "t,x\n0,1 2\n", "measured.csv:2: field 'x': not a number"},
        BadCase{"empty_file", "", "measured.csv:1: no data rows"},
        BadCase{"only_comments", "# a\n# b\n", "measured.csv:2: no data rows"},
        BadCase{"header_only", "t,x\n", "measured.csv:1: no data rows"},
        BadCase{"header_only_crlf", "# c\r\nt,x\r\n\r\n", "measured.csv:2: no data rows"},
        BadCase{"blank_line_inside", "t,x\n0,1\n\n1,2\n", "measured.csv:3: empty line"},
        BadCase{"empty_header_name", "t,,x\n0,1,2\n", "measured.csv:1: field 2 of the header"},
        BadCase{"duplicate_header", "t,x,x\n0,1,2\n",
                "measured.csv:1: field 3 of the header: duplicate column name 'x'"}),
    [](const ::testing::TestParamInfo<BadCase>& param) { return std::string(param.param.name); });

TEST(IoCsvParse, MissingColumnListsAvailable) {
  const CsvTable t = parse_csv("# meta\ntime,accel\n0,1\n", "measured.csv");
  try {
    (void)t.column("freq_hz");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "measured.csv:2: missing column 'freq_hz' (available: time, accel)");
  }
  try {
    t.required_columns({"time", "force", "stroke"});
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "measured.csv:2: missing columns 'force', 'stroke' (available: time, accel)");
  }
  const std::vector<std::string> names = {"accel", "volts"};
  EXPECT_THROW(t.required_columns(names), InputError);
  EXPECT_NO_THROW(t.required_columns({"accel", "time"}));
}

TEST_F(IoTest, ReadCsvErrorsNameThePath) {
  const fs::path path = dir_ / "measured.csv";
  spit(path, "t,freq_hz\n0,1\n1,4x5\n");
  try {
    read_csv(path);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ":3: field 'freq_hz': not a number: \"4x5\"");
  }
  spit(path, "t,x\n0,1\n");
  try {
    read_csv(path, {"t", "y"});
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ":1: missing column 'y' (available: t, x)");
  }
  try {
    read_csv(dir_ / "nope.csv");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nope.csv"), std::string::npos);
  }
  EXPECT_THROW(read_csv(dir_), InputError);
}

TEST_F(IoTest, ReadCsvEmptyFile) {
  const fs::path path = dir_ / "empty.csv";
  spit(path, "");
  try {
    read_csv(path);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ":1: no data rows"), std::string::npos)
        << e.what();
  }
}

// ------------------------------------------------------------ AtomicFile

using IoAtomicFile = IoTest;

TEST_F(IoAtomicFile, NotCommittedLeavesNoTargetAndNoTemp) {
  const fs::path target = dir_ / "out.txt";
  {
    AtomicFile f(target);
    EXPECT_EQ(f.temp_path(), fs::path(target.string() + ".tmp." + std::to_string(::getpid())));
    f.stream() << "half-written";
    f.stream().flush();
    EXPECT_TRUE(fs::exists(f.temp_path()));
    EXPECT_FALSE(fs::exists(target));
  }
  EXPECT_TRUE(entries().empty());
}

TEST_F(IoAtomicFile, ExceptionDuringWriteKeepsOldTarget) {
  const fs::path target = dir_ / "out.txt";
  spit(target, "old");
  try {
    AtomicFile f(target);
    f.stream() << "new but incomplete";
    throw std::runtime_error("simulated failure");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(slurp(target), "old");
  EXPECT_EQ(entries(), (std::vector<std::string>{"out.txt"}));
}

TEST_F(IoAtomicFile, CommitReplacesTarget) {
  const fs::path target = dir_ / "out.txt";
  spit(target, "old");
  AtomicFile f(target);
  f.stream() << "new";
  f.stream().flush();
  EXPECT_EQ(slurp(target), "old");  // untouched until commit
  f.commit();
  EXPECT_TRUE(f.committed());
  EXPECT_EQ(slurp(target), "new");
  EXPECT_EQ(entries(), (std::vector<std::string>{"out.txt"}));
  EXPECT_THROW(f.commit(), std::logic_error);
}

TEST_F(IoAtomicFile, MovedFileIsCleanedUpOnce) {
  const fs::path target = dir_ / "out.txt";
  {
    AtomicFile a(target);
    a.stream() << "x";
    AtomicFile b(std::move(a));
    b.stream() << "y";
    b.commit();
  }
  EXPECT_EQ(slurp(target), "xy");
  EXPECT_EQ(entries(), (std::vector<std::string>{"out.txt"}));
}

TEST_F(IoAtomicFile, WriteFileAtomically) {
  const fs::path target = dir_ / "w.txt";
  write_file_atomically(target, std::string_view("a\0b", 3));
  EXPECT_EQ(slurp(target), std::string("a\0b", 3));
  write_file_atomically(target, "second");
  EXPECT_EQ(slurp(target), "second");
  EXPECT_EQ(entries(), (std::vector<std::string>{"w.txt"}));
}

TEST_F(IoAtomicFile, MissingDirectoryIsAnInputError) {
  const fs::path target = dir_ / "no_such_dir" / "out.csv";
  try {
    AtomicFile f(target);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(target.string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;
  }
  spit(dir_ / "file", "");
  EXPECT_THROW(AtomicFile(dir_ / "file" / "out.csv"), InputError);
  EXPECT_THROW(AtomicFile{dir_}, InputError);  // target is a directory
  EXPECT_THROW(CsvWriter(target, {"t"}), InputError);
}

TEST_F(IoAtomicFile, ReadOnlyDirectoryIsAnInputError) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions";
  const fs::path ro = dir_ / "ro";
  fs::create_directory(ro);
  fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
  try {
    AtomicFile f(ro / "out.csv");
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not writable"), std::string::npos) << e.what();
  }
  fs::permissions(ro, fs::perms::owner_all);
}

// ------------------------------------------------------------------ plots

using IoPlot = IoTest;

bool is_png(const fs::path& p) {
  const std::string head = slurp(p).substr(0, 8);
  return head == std::string("\x89PNG\r\n\x1a\n", 8);
}

void write_scenario_csv(const fs::path& path, int rows) {
  CsvWriter w(path, {"t_s", "accel_m_s2", "force_n", "stroke_m", "voltage_v", "freq_hz"},
              {"units: s, m/s^2, N, m, V, Hz"});
  for (int i = 0; i < rows; ++i) {
    const double t = i * 1e-3;
    w.row(t, std::sin(60 * t), 0.5 * std::cos(60 * t), 1e-3 * std::sin(3 * t), 24.0 + t, 1.0 + i);
  }
  w.commit();
}

TEST_F(IoPlot, StackedPanelsPng) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not on PATH";
  const fs::path csv = dir_ / "scenario's data.csv";  // quote in the name on purpose
  const fs::path png = dir_ / "scenario.png";
  write_scenario_csv(csv, 2000);
  PlotSpec spec;
  spec.title = "Scenario: step_1 'quoted'";
  spec.xlabel = "time [s]";
  spec.stride = 3;
  spec.panels = {
      {"", "accel [m/s^2]", "", false, false, {{"t_s", "accel_m_s2", "accel", 1}}},
      {"force/stroke",
       "force [N]",
       "stroke [m]",
       false,
       false,
       {{"t_s", "force_n", "", 1}, {"t_s", "stroke_m", "stroke", 2}}},
      {"", "voltage [V]", "", true, false, {{"t_s", "voltage_v", "", 1}}},
  };
  std::string err;
  ASSERT_TRUE(plot_png(csv, png, spec, &err)) << err;
  EXPECT_TRUE(is_png(png));
  EXPECT_EQ(entries(), (std::vector<std::string>{"scenario's data.csv", "scenario.png"}));
}

TEST_F(IoPlot, SinglePanelLogLog) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not on PATH";
  const fs::path csv = dir_ / "fr.csv";
  const fs::path png = dir_ / "fr.png";
  write_scenario_csv(csv, 300);
  PlotSpec spec;
  spec.title = "frequency response";
  spec.xlabel = "f [Hz]";
  spec.ylabel = "|a|";
  spec.logx = true;
  spec.logy = true;
  spec.series = {{"freq_hz", "freq_hz", "", 1}, {"", "voltage_v", "index x", 1}};
  std::string err;
  ASSERT_TRUE(plot_png(csv, png, spec, &err)) << err;
  EXPECT_TRUE(is_png(png));
}

TEST_F(IoPlot, ErrorsAreReportedNotThrown) {
  const fs::path csv = dir_ / "d.csv";
  write_scenario_csv(csv, 10);
  PlotSpec spec;
  spec.series = {{"t_s", "no_such_column", "", 1}};
  std::string err;
  EXPECT_FALSE(plot_png(csv, dir_ / "d.png", spec, &err));
  EXPECT_NE(err.find("missing column 'no_such_column'"), std::string::npos) << err;
  EXPECT_FALSE(plot_png(dir_ / "missing.csv", dir_ / "d.png", spec, &err));
  EXPECT_NE(err.find("missing.csv"), std::string::npos) << err;
  PlotSpec both;
  both.series = {{"t_s", "force_n", "", 1}};
  both.panels = {{"", "", "", false, false, both.series}};
  EXPECT_FALSE(plot_png(csv, dir_ / "d.png", both, &err));
  EXPECT_FALSE(plot_png(csv, dir_ / "d.png", PlotSpec{}, nullptr));  // no series
  EXPECT_EQ(entries(), (std::vector<std::string>{"d.csv"}));
}

TEST_F(IoPlot, GnuplotMissingFromPath) {
  const fs::path csv = dir_ / "d.csv";
  write_scenario_csv(csv, 10);
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", (dir_ / "empty_bin").c_str(), 1);
  PlotSpec spec;
  spec.series = {{"t_s", "force_n", "", 1}};
  std::string err;
  const bool ok = plot_png(csv, dir_ / "d.png", spec, &err);
  const bool available = gnuplot_available();
  if (old) {
    ::setenv("PATH", saved.c_str(), 1);
  } else {
    ::unsetenv("PATH");
  }
  EXPECT_FALSE(available);
  EXPECT_FALSE(ok);
  EXPECT_NE(err.find("gnuplot not found"), std::string::npos) << err;
  EXPECT_EQ(entries(), (std::vector<std::string>{"d.csv"}));
}

// --------------------------------------------------------------- progress

TEST(IoProgress, FormatLine) {
  EXPECT_EQ(format_progress("sim", 42, 100, 2.0),
            "sim [############..................]  42 %  ETA 3 s");
  EXPECT_EQ(format_progress("sim", 0, 100, 5.0),
            "sim [..............................]   0 %  ETA --");
  EXPECT_EQ(format_progress("", 1, 4, 60.0),
            "[#######.......................]  25 %  ETA 3 min 00 s");
  EXPECT_EQ(format_progress("x", 100, 100, 3.24, true),
            "x [##############################] 100 %  3.2 s");
  EXPECT_EQ(format_progress("x", 5, 0, 1.0), "x [##############################] 100 %  ETA 0 s");
  // Huge counts must not overflow.
  const std::uint64_t big = std::numeric_limits<std::uint64_t>::max();
  EXPECT_EQ(format_progress("b", big / 2, big, 7200.0),
            "b [###############...............]  50 %  ETA 2 h 00 min");
}

std::string run_bar(bool enabled, std::uint64_t total, std::uint64_t steps, bool finish) {
  std::FILE* f = std::tmpfile();
  {
    ProgressBar bar("run", total, enabled, f);
    for (std::uint64_t i = 0; i <= steps; ++i) bar.update(i);
    if (finish) bar.finish();
    if (finish) bar.finish();  // idempotent
  }
  std::rewind(f);
  std::string out;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) out.append(buf, n);
  std::fclose(f);
  return out;
}

TEST(IoProgress, DisabledWritesNothing) { EXPECT_EQ(run_bar(false, 1000, 1000, true), ""); }

TEST(IoProgress, EnabledDrawsAndFinishes) {
  const std::string out = run_bar(true, 5'000'000, 5'000'000, true);
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out.front(), '\r');
  EXPECT_EQ(out.back(), '\n');
  EXPECT_NE(out.find("run [##############################] 100 %"), std::string::npos);
  // A tight loop of 5 M updates must not redraw millions of times.
  EXPECT_LT(out.size(), 200u * 100u);
}

TEST(IoProgress, AbortedBarEndsTheLine) {
  const std::string out = run_bar(true, 100, 10, false);
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out.back(), '\n');
  EXPECT_EQ(out.find("100 %"), std::string::npos);
}

}  // namespace
}  // namespace atmd
