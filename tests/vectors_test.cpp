// SPDX-License-Identifier: Apache-2.0
// Test vectors: the committed sets regenerate bit for bit, replay through the
// HLS model with 0 mismatches, a flipped bit is caught at its exact period and
// signal, and malformed files are refused with file, line and field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "host/vector_format.hpp"
#include "host/vector_scenarios.hpp"
#include "io/errors.hpp"

namespace atmd_hls {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::filesystem::path kVectors = std::filesystem::path(ATMD_SOURCE_DIR) / "vectors";

class CommittedSet : public ::testing::TestWithParam<const char*> {};

TEST_P(CommittedSet, RegeneratesBitForBitAndReplaysClean) {
  const auto path = kVectors / (std::string(GetParam()) + ".csv");
  ASSERT_TRUE(std::filesystem::exists(path))
      << path << " missing: atmd vectors generate " << GetParam() << " --out vectors";
  const std::string committed = slurp(path);
  const VectorSet fresh = generate_vectors(GetParam(), 1, 0);
  EXPECT_TRUE(format_vectors(fresh) == committed)
      << "regenerated " << GetParam() << " differs from the committed file";
  const VectorSet read = parse_vectors(committed, path.string());
  EXPECT_EQ(read.rows.size(), fresh.rows.size());
  EXPECT_FALSE(replay_hls(read).has_value());
}

INSTANTIATE_TEST_SUITE_P(Vectors, CommittedSet, ::testing::Values("smoke", "smoke-events"));

TEST(Vectors, ComparisonBitesAtTheExactPeriodAndSignal) {
  VectorSet set = generate_vectors("smoke", 1, 6000);
  ASSERT_FALSE(replay_hls(set).has_value());
  for (const auto& [period, column] :
       {std::pair{4321L, kV2}, {17L, kFe}, {5999L, kDac}, {3000L, kRamp}}) {
    VectorSet bad = set;
    bad.rows[static_cast<size_t>(period)].v[column] ^= 1;  // one bit of one expected value
    const auto mm = replay_hls(bad);
    ASSERT_TRUE(mm.has_value());
    EXPECT_EQ(mm->period, period);
    EXPECT_EQ(mm->signal, vector_columns()[static_cast<size_t>(column)]);
    EXPECT_EQ(mm->expected, bad.rows[static_cast<size_t>(period)].v[column]);
  }
}

TEST(Vectors, SameSeedSameBitsOtherSeedOtherNoise) {
  const std::string a = format_vectors(generate_vectors("noisy-reference", 7, 3000));
  const std::string b = format_vectors(generate_vectors("noisy-reference", 7, 3000));
  const std::string c = format_vectors(generate_vectors("noisy-reference", 8, 3000));
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

std::string error_of(const std::string& text) {
  try {
    parse_vectors(text, "v.csv");
  } catch (const atmd::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Vectors, MalformedFilesNameFileLineAndField) {
  const std::string good = format_vectors(generate_vectors("smoke", 1, 3));
  std::vector<std::string> lines;
  {
    std::stringstream ss(good);
    for (std::string l; std::getline(ss, l);) lines.push_back(l);
  }
  auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& l : v) s += l + "\n";
    return s;
  };
  const size_t first_row = lines.size() - 3;
  EXPECT_NE(error_of("").find("v.csv:1: empty"), std::string::npos);
  EXPECT_NE(error_of("n,reset\n").find("not an atmd vector file"), std::string::npos);
  auto v = lines;
  v[0] = "# atmd-vectors 4";
  EXPECT_NE(error_of(join(v)).find("unsupported format version '4'"), std::string::npos);
  v = lines;
  v.resize(first_row);  // header only
  EXPECT_NE(error_of(join(v)).find("no data rows"), std::string::npos);
  v = lines;
  v[first_row + 1] = v[first_row + 1].substr(0, v[first_row + 1].rfind(','));  // truncated
  EXPECT_NE(error_of(join(v)).find("v.csv:" + std::to_string(first_row + 2) +
                                   ": truncated row: missing field 'float_dac'"),
            std::string::npos);
  auto with_field = [&](int column, const std::string& value) {
    std::vector<std::string> f;
    std::stringstream ss(lines[first_row]);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    f.at(static_cast<size_t>(column)) = value;
    std::vector<std::string> w = lines;
    w[first_row].clear();
    for (size_t k = 0; k < f.size(); ++k) w[first_row] += (k ? "," : "") + f[k];
    return w;
  };
  EXPECT_NE(
      error_of(join(with_field(kAccelTable, "12x"))).find("field 'accel_table': not an integer"),
      std::string::npos);
  EXPECT_NE(error_of(join(with_field(kAccelTable, "99999999")))
                .find("field 'accel_table': outside the 24-bit ADC range"),
            std::string::npos);
  v = lines;
  v[first_row] += ",5";
  EXPECT_NE(error_of(join(v)).find("extra field"), std::string::npos);
  v = lines;
  v[first_row - 1] = "n,reset,oops";
  EXPECT_NE(error_of(join(v)).find("column header differs"), std::string::npos);
  v = lines;
  v[5] = "# config 0: {\"window_lo_hz\": 60}";  // inverted window
  EXPECT_NE(error_of(join(v)).find("window"), std::string::npos);
  v = lines;
  v[5] = "# config 0: {nope";
  EXPECT_NE(error_of(join(v)).find("not valid JSON"), std::string::npos);
  EXPECT_THROW(read_vectors("/nonexistent/v.csv"), atmd::InputError);
}

}  // namespace
}  // namespace atmd_hls
