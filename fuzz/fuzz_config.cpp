// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the config parser (JSON with comments,
// golden_model/config/project_config.hpp) and the one-line controller JSON of
// vector-file headers. Every input is either accepted or refused with an
// InputError naming the source; an accepted configuration written back out
// reads in to the same configuration.
#include <cstddef>
#include <cstdint>
#include <string>

#include "config/project_config.hpp"
#include "fuzz_check.hpp"
#include "io/errors.hpp"

namespace {

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const atmd::ProjectConfig cfg = atmd::parse_config(text, "fuzz.jsonc");
    const std::string once = atmd::commented_config(cfg);
    FUZZ_CHECK(atmd::commented_config(atmd::parse_config(once, "again.jsonc")) == once);
  } catch (const atmd::InputError& e) {
    FUZZ_CHECK(starts_with(e.what(), "fuzz.jsonc"));
  }
  try {
    const atmd::ControllerConfig c = atmd::parse_controller_config_json(text, "fuzz.csv:6");
    const std::string once = atmd::controller_config_json(c);
    FUZZ_CHECK(atmd::controller_config_json(atmd::parse_controller_config_json(once, "again")) ==
               once);
  } catch (const atmd::InputError& e) {
    FUZZ_CHECK(starts_with(e.what(), "fuzz.csv:6: "));
  }
  return 0;
}
