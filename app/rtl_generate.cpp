// SPDX-License-Identifier: Apache-2.0
// atmd rtl-generate: the RTL's generated sources and the README's register
// table from their one source each (hls/coefficient_program.hpp,
// host/register_map.cpp). tests/rtl_sources_test.cpp requires the
// committed files to equal what this writes.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "commands.hpp"
#include "host/fast_path_program.hpp"
#include "host/register_map.hpp"
#include "io/atomic_file.hpp"
#include "io/errors.hpp"

namespace atmd {

namespace {

std::string read_all(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw InputError(p.string() + ": cannot read");
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace

std::string readme_with_regmap(const std::string& readme, const std::string& path) {
  const std::string begin = "<!-- regmap:begin -->\n", end = "<!-- regmap:end -->";
  const size_t b = readme.find(begin), e = readme.find(end);
  if (b == std::string::npos || e == std::string::npos || e < b)
    throw InputError(path + ": no <!-- regmap:begin --> ... <!-- regmap:end --> section");
  return readme.substr(0, b + begin.size()) + atmd_hls::regmap_markdown() + readme.substr(e);
}

int run_rtl_generate(const std::string& root) {
  const std::filesystem::path r(root), gen = r / "rtl" / "generated";
  std::filesystem::create_directories(gen);
  const struct {
    const char* name;
    std::string text;
  } files[] = {{"atmd_pkg.sv", atmd_hls::rtl_package_sv()},
               {"atmd_regmap_defines.svh", atmd_hls::regmap_defines_svh()},
               {"atmd_regs.h", atmd_hls::regmap_c_header()},
               {"atmd_coefficient_program.svh", atmd_hls::coefficient_rom_sv()},
               {"atmd_config_rules.svh", atmd_hls::config_rules_svh()},
               {"atmd_fast_path_uop.svh", atmd_hls::fastpath::uop_sv()},
               {"atmd_fast_path_rom.svh", atmd_hls::fastpath::rom_sv()}};
  for (const auto& f : files) {
    write_file_atomically(gen / f.name, f.text);
    std::printf("  %s\n", (gen / f.name).string().c_str());
  }
  const std::filesystem::path readme = r / "README.md";
  write_file_atomically(readme, readme_with_regmap(read_all(readme), readme.string()));
  std::printf("  %s (register table)\n", readme.string().c_str());
  return 0;
}

}  // namespace atmd
