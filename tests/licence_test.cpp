// SPDX-License-Identifier: Apache-2.0
// Every source file of the project carries its licence (LICENSE, Apache-2.0)
// as an SPDX identifier in its first lines, generated files included, so a
// file copied out of the repository still says under which terms.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

bool is_source(const fs::path& p) {
  static const std::vector<std::string> exts = {".cpp", ".hpp", ".c",   ".h",   ".sv",    ".svh",
                                                ".vlt", ".sh",  ".py",  ".xdc", ".pcf", ".cmake"};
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
                          "tests", "scripts", "fuzz", "cmake", "driver"}) {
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

// A clone is all a user has: no file may point at the material the project
// was written from (a sibling folder of the repository).
TEST(Licence, NoFileReferencesOutsideTheRepository) {
  const fs::path root(ATMD_SOURCE_DIR);
  const std::string parent = std::string("..") + "/shared", folder = std::string("shared") + "/docs",
                    paper = std::string("shared") + "/paper";
  int checked = 0;
  for (const char* dir : {"app", "golden_model", "hls", "host", "rtl", "rtl_sim", "testbench",
                          "tests", "scripts", "fuzz", "cmake", "driver", "doc", "vectors"}) {
    if (!fs::exists(root / dir)) continue;
    for (const auto& e : fs::recursive_directory_iterator(root / dir)) {
      const std::string ext = e.path().extension().string();
      if (!e.is_regular_file() || (!is_source(e.path()) && ext != ".md" && ext != ".jsonc")) continue;
      std::ifstream f(e.path());
      std::stringstream text;
      text << f.rdbuf();
      const std::string t = text.str();
      for (const std::string& needle : {parent, folder, paper})
        EXPECT_EQ(t.find(needle), std::string::npos)
            << fs::relative(e.path(), root).string() << " refers to " << needle;
      ++checked;
    }
  }
  for (const char* top : {"README.md", "CMakeLists.txt", "CMakePresets.json"}) {
    std::ifstream f(root / top);
    std::stringstream text;
    text << f.rdbuf();
    EXPECT_EQ(text.str().find(parent), std::string::npos) << top;
    ++checked;
  }
  EXPECT_GT(checked, 160);
}

}  // namespace
