// SPDX-License-Identifier: Apache-2.0
// The committed generated sources equal what their one source generates:
// the engine's ROM (hls/coefficient_program.hpp) and the register map
// (host/register_map.cpp) in rtl/generated/ and driver/generated/, and the
// register table of doc/register-map.md. Run `atmd rtl-generate` after
// changing either source.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "host/fast_path_program.hpp"
#include "host/physical_config.hpp"
#include "host/register_map.hpp"
#include "host/tuner_rom.hpp"

namespace atmd_hls {
namespace {

std::string read(const std::string& rel) {
  std::ifstream f(std::string(ATMD_SOURCE_DIR) + "/" + rel, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(RtlSources, GeneratedFilesAreUpToDate) {
  EXPECT_EQ(read("rtl/generated/atmd_pkg.sv"), rtl_package_sv()) << "run atmd rtl-generate";
  EXPECT_EQ(read("rtl/generated/atmd_regmap_defines.svh"), regmap_defines_svh());
  EXPECT_EQ(read("rtl/generated/atmd_coefficient_program.svh"), coefficient_rom_sv());
  EXPECT_EQ(read("rtl/generated/atmd_config_rules.svh"), config_rules_svh());
  EXPECT_EQ(read("rtl/generated/atmd_fast_path_uop.svh"), fastpath::uop_sv());
  EXPECT_EQ(read("rtl/generated/atmd_fast_path_rom.svh"), fastpath::rom_sv());
  EXPECT_EQ(read("rtl/generated/atmd_tuner_sine_rom.svh"), tuner_sine_rom_svh());
}

TEST(RtlSources, DriverHeadersAreUpToDate) {
  EXPECT_EQ(read("driver/generated/atmd_regs.h"), regmap_c_header()) << "run atmd rtl-generate";
  EXPECT_EQ(read("driver/generated/atmd_config_fields.h"), driver_fields_header());
  EXPECT_EQ(read("driver/generated/atmd_rig_defaults.h"), driver_rig_defaults_header());
}

TEST(RtlSources, DocRegisterTableIsUpToDate) {
  const std::string readme = read("doc/register-map.md");
  const std::string begin = "<!-- regmap:begin -->\n", end = "<!-- regmap:end -->";
  const size_t b = readme.find(begin), e = readme.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  EXPECT_EQ(readme.substr(b + begin.size(), e - b - begin.size()), regmap_markdown());
}

// The map itself: fields do not overlap, addresses are word-aligned and
// inside the configuration window, every field's bits are within its words.
TEST(RtlSources, RegisterMapIsConsistent) {
  int next_word = 0;
  for (const ConfigField& f : config_fields()) {
    EXPECT_EQ(f.address % 4, 0u) << f.name;
    EXPECT_EQ(static_cast<int>((f.address - kRegConfigBase) / 4), next_word) << f.name;
    EXPECT_EQ(f.lsb, 32 * next_word) << f.name;
    EXPECT_GE(f.width, 1);
    // The format string, the stored width and the type agree (the driver
    // quantizes by the generated fraction bits).
    EXPECT_GE(f.frac, 0) << f.name << ": width or quantization differs from its type";
    const std::string fmt = f.format;
    if (fmt.find('.') != std::string::npos)
      EXPECT_EQ(std::stoi(fmt.substr(fmt.find('.') + 1)), f.frac) << f.name;
    else
      EXPECT_EQ(f.frac, 0) << f.name;
    EXPECT_LE(f.width, 64);
    next_word += (f.width + 31) / 32;
  }
  EXPECT_EQ(next_word, config_word_count());
  EXPECT_LT(kRegConfigBase + 4u * static_cast<unsigned>(config_word_count()), 0x1000u);
  for (const StatusRegister& r : status_registers()) EXPECT_LT(r.address, kRegConfigBase) << r.name;
}

}  // namespace
}  // namespace atmd_hls
