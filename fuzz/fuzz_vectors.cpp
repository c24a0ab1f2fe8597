// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the vector-file reader (host/vector_format.hpp).
// Every input is either accepted or refused with an InputError naming the
// file; an accepted set is a fixed point of write-then-read, and replays
// through the HLS model without an exception (mismatches are expected: the
// fuzzer edits the expected values).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.hpp"
#include "host/vector_format.hpp"
#include "host/vector_scenarios.hpp"
#include "io/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  atmd_hls::VectorSet set;
  try {
    set = atmd_hls::parse_vectors(text, "fuzz.csv");
  } catch (const atmd::InputError& e) {
    FUZZ_CHECK(std::string(e.what()).rfind("fuzz.csv:", 0) == 0);
    return 0;
  }
  FUZZ_CHECK(!set.rows.empty() && !set.configs.empty());
  const std::string once = atmd_hls::format_vectors(set);
  FUZZ_CHECK(atmd_hls::format_vectors(atmd_hls::parse_vectors(once, "again.csv")) == once);
  (void)atmd_hls::replay_hls(set);  // must not throw: the reader vouched for every config
  return 0;
}
