// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the strict CSV reader (golden_model/io/csv.hpp) that
// `atmd identify` reads measurements with. Every input either gives a
// consistent table or an InputError naming the file; any other exception, a
// crash or undefined behaviour is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.hpp"
#include "io/csv.hpp"
#include "io/errors.hpp"

namespace {

bool starts_with(const std::string& s, std::string_view prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  atmd::CsvTable t;
  try {
    t = atmd::parse_csv(text, "fuzz.csv");
  } catch (const atmd::InputError& e) {
    FUZZ_CHECK(starts_with(e.what(), "fuzz.csv:"));
    return 0;
  }
  FUZZ_CHECK(!t.header.empty() && t.data.size() == t.header.size() && t.rows() > 0);
  FUZZ_CHECK(t.row_lines.size() == t.rows());
  for (const auto& column : t.data) {
    FUZZ_CHECK(column.size() == t.rows());
    for (double v : column) FUZZ_CHECK(std::isfinite(v));
  }
  std::size_t previous = t.header_line;
  for (std::size_t line : t.row_lines) {
    FUZZ_CHECK(line > previous);
    previous = line;
  }
  // A domain check points at a line of the file.
  try {
    t.check_column(
        t.header.front(), [](double v) { return v > 0; }, "must be > 0");
  } catch (const atmd::InputError& e) {
    FUZZ_CHECK(starts_with(e.what(), "fuzz.csv:"));
  }
  return 0;
}
