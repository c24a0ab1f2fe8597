// SPDX-License-Identifier: Apache-2.0
// The configuration file: defaults, round trip, and errors that name the
// file, line and key.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "config/project_config.hpp"
#include "io/errors.hpp"

namespace atmd {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_config(text, "cfg.jsonc");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, CommittedDefaultFileIsTheBuiltInDefault) {
  std::ifstream in(std::string(ATMD_SOURCE_DIR) + "/golden_model/config/default.jsonc");
  ASSERT_TRUE(in)
      << "golden_model/config/default.jsonc missing: regenerate with `atmd config --default`";
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), commented_config(ProjectConfig{}))
      << "default.jsonc is stale: regenerate with `atmd config --default`";
}

TEST(Config, RoundTripKeepsEveryValue) {
  ProjectConfig c;
  c.rig.c2_slope = 0.25;
  c.rig_controller.beta_poly = {-7.1, -0.31, 0.002};
  c.rig_controller.measurement = Measurement::Absolute;
  c.boundary.seed = 12345678901234ull;
  const std::string text = commented_config(c);
  const ProjectConfig back = parse_config(text, "x");
  EXPECT_EQ(commented_config(back), text);
  EXPECT_EQ(back.rig_controller.beta_poly.size(), 3u);
  EXPECT_EQ(back.boundary.seed, 12345678901234ull);
}

TEST(Config, EmptyObjectMeansDefaults) {
  EXPECT_EQ(commented_config(parse_config("{}", "x")), commented_config(ProjectConfig{}));
  EXPECT_EQ(commented_config(parse_config("// only a comment\n{ }\n", "x")),
            commented_config(ProjectConfig{}));
}

TEST(Config, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(error_of("{\n  \"rig\": {\n    \"m1\": 2,\n    \"mx\": 3\n  }\n}"),
            "cfg.jsonc:4: key 'rig.mx': unknown key (misspelt?)");
  EXPECT_EQ(error_of("{\n  \"rig\": {\n    \"m1\": \"heavy\"\n  }\n}"),
            "cfg.jsonc:3: key 'rig.m1': must be a number");
  EXPECT_EQ(error_of("{\n \"rig_controller\": {\n  \"window_lo_hz\": 56\n }\n}"),
            "cfg.jsonc:3: key 'rig_controller.window_hi_hz': must exceed window_lo_hz > 0 (window "
            "inverted?)");
  EXPECT_EQ(
      error_of("{\"rig_controller\": {\"feedback\": \"velocity\"}}"),
      "cfg.jsonc:1: key 'rig_controller.feedback': must be one of \"position\", \"acceleration\"");
  EXPECT_NE(error_of("{\"rig\": {\"m1\": -1}}").find("rig.m1"), std::string::npos);
  EXPECT_NE(error_of("{\"rig_controller\": {\"k2\": -5}}").find("k2"), std::string::npos);
  EXPECT_NE(error_of("{\"rig\": {\"m1\": 1,, }}").find("not valid JSON"), std::string::npos);
  EXPECT_NE(error_of("[1, 2]").find("top level"), std::string::npos);
  EXPECT_NE(error_of("").find("cfg.jsonc:1: empty file"), std::string::npos);
  EXPECT_NE(error_of("{\"rig\": {\"m1\": 1e999}}").find("cfg.jsonc"), std::string::npos);
  EXPECT_NE(error_of("{\"boundary\": {\"seed\": -1}}").find("non-negative integer"),
            std::string::npos);
  EXPECT_NE(error_of("{\"rig_controller\": {\"beta_poly\": []}}").find("beta_poly"),
            std::string::npos);
}

TEST(Config, MissingFileIsAnInputError) {
  EXPECT_THROW(load_config("/nonexistent/atmd.jsonc"), InputError);
}

}  // namespace
}  // namespace atmd
