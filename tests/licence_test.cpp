// SPDX-License-Identifier: Apache-2.0
// Every source file of the project carries its licence (LICENSE, Apache-2.0)
// as an SPDX identifier in its first lines, generated files included, so a
// file copied out of the repository still says under which terms.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

bool is_source(const fs::path& p) {
  static const std::vector<std::string> exts = {".cpp", ".hpp", ".h",   ".sv",  ".svh",  ".vlt",
                                                ".sh",  ".py",  ".xdc", ".pcf", ".cmake"};
  const std::string ext = p.extension().string();
  for (const std::string& e : exts)
    if (ext == e) return true;
  return p.filename() == "CMakeLists.txt";
}

TEST(Licence, EverySourceFileHasAnSpdxIdentifier) {
  const fs::path root(ATMD_SOURCE_DIR);
  ASSERT_TRUE(fs::exists(root / "LICENSE"));
  int checked = 0;
  for (const char* dir : {"app", "golden_model", "hls", "host", "rtl", "rtl_sim", "testbench",
                          "tests", "scripts", "fuzz", "cmake"}) {
    if (!fs::exists(root / dir)) continue;
    for (const auto& e : fs::recursive_directory_iterator(root / dir)) {
      if (!e.is_regular_file() || !is_source(e.path())) continue;
      std::ifstream f(e.path());
      std::string head, line;
      for (int i = 0; i < 3 && std::getline(f, line); ++i) head += line + "\n";
      EXPECT_NE(head.find("SPDX-License-Identifier: Apache-2.0"), std::string::npos)
          << fs::relative(e.path(), root).string();
      ++checked;
    }
  }
  // The tree has well over a hundred sources; a walk that found few looked
  // in the wrong place.
  EXPECT_GT(checked, 150);
}

}  // namespace
