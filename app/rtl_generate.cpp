// SPDX-License-Identifier: Apache-2.0
// atmd rtl-generate: the RTL's and the driver's generated sources and the
// register table of doc/register-map.md from their one source each
// (hls/coefficient_program.hpp, host/register_map.cpp). tests/rtl_sources_test.cpp requires the
// committed files to equal what this writes.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "commands.hpp"
#include "host/fast_path_program.hpp"
#include "host/physical_config.hpp"
#include "host/register_map.hpp"
#include "host/tuner_rom.hpp"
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

std::string with_marked_block(const std::string& text, const std::string& name,
                              const std::string& content, const std::string& path) {
  const std::string begin = "<!-- " + name + ":begin -->\n", end = "<!-- " + name + ":end -->";
  const size_t b = text.find(begin), e = text.find(end);
  if (b == std::string::npos || e == std::string::npos || e < b)
    throw InputError(path + ": no " + begin.substr(0, begin.size() - 1) + " ... " + end +
                     " section");
  return text.substr(0, b + begin.size()) + content + text.substr(e);
}

std::string doc_with_regmap(const std::string& doc, const std::string& path) {
  return with_marked_block(doc, "regmap", atmd_hls::regmap_markdown(), path);
}

std::string read_text_file(const std::filesystem::path& p) { return read_all(p); }

int run_rtl_generate(const std::string& root) {
  const std::filesystem::path r(root), gen = r / "rtl" / "generated",
                                       drv = r / "driver" / "generated";  // C99 headers
  const struct {
    std::filesystem::path dir;
    const char* name;
    std::string text;
  } files[] = {{gen, "atmd_pkg.sv", atmd_hls::rtl_package_sv()},
               {gen, "atmd_regmap_defines.svh", atmd_hls::regmap_defines_svh()},
               {gen, "atmd_coefficient_program.svh", atmd_hls::coefficient_rom_sv()},
               {gen, "atmd_config_rules.svh", atmd_hls::config_rules_svh()},
               {gen, "atmd_fast_path_uop.svh", atmd_hls::fastpath::uop_sv()},
               {gen, "atmd_fast_path_rom.svh", atmd_hls::fastpath::rom_sv()},
               {gen, "atmd_tuner_sine_rom.svh", atmd_hls::tuner_sine_rom_svh()},
               {drv, "atmd_regs.h", atmd_hls::regmap_c_header()},
               {drv, "atmd_config_fields.h", atmd_hls::driver_fields_header()},
               {drv, "atmd_rig_defaults.h", atmd_hls::driver_rig_defaults_header()}};
  for (const auto& f : files) {
    std::filesystem::create_directories(f.dir);
    write_file_atomically(f.dir / f.name, f.text);
    std::printf("  %s\n", (f.dir / f.name).string().c_str());
  }
  const std::filesystem::path readme = r / "doc" / "register-map.md";
  write_file_atomically(readme, doc_with_regmap(read_all(readme), readme.string()));
  std::printf("  %s (register table)\n", readme.string().c_str());
  return 0;
}

}  // namespace atmd
