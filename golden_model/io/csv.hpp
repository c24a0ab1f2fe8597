// SPDX-License-Identifier: Apache-2.0
#pragma once
// Numeric CSV files: the exchange format between the golden models, the CLI,
// the HLS/RTL testbenches and gnuplot. Format: optional '#' comment lines
// (metadata such as units or seed), one header line of column names, then
// rows of comma-separated finite doubles. The writer prints the shortest text
// that round-trips, so a file written and read back is bit-identical; the
// reader is strict so that a damaged or hand-edited file fails loudly with
// "file:line: field 'name': ..." instead of silently producing wrong data.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "io/atomic_file.hpp"

namespace atmd {

class CsvWriter {
 public:
  // Column names must be non-empty and unique, without ',', '"', line breaks,
  // a leading '#' or surrounding spaces, so that read_csv gives them back
  // unchanged (std::invalid_argument otherwise). Each comment becomes
  // a "# <text>" line before the header (multi-line text gives several lines).
  // Throws InputError if the file cannot be created (see AtomicFile).
  CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns,
            const std::vector<std::string>& comments = {});

  // Adds a comment line; only allowed before the first row (std::logic_error).
  void comment(std::string_view text);

  // One row; values.size() must equal the number of columns
  // (std::invalid_argument). Non-finite values throw std::domain_error: the
  // reader rejects them, so writing one would produce an unreadable file.
  void row(std::span<const double> values);

  template <typename... Ts>
  requires(sizeof...(Ts) > 0 && (std::is_arithmetic_v<Ts> && ...)) void row(Ts... values) {
    const double v[] = {static_cast<double>(values)...};
    row(std::span<const double>(v, sizeof...(Ts)));
  }

  // Writes the header if no row was written, then commits the AtomicFile:
  // until this succeeds the target path is untouched.
  void commit();

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows_written() const { return rows_; }
  const std::filesystem::path& path() const { return file_.target(); }

 private:
  void write_header_once();

  AtomicFile file_;
  std::vector<std::string> columns_;
  std::string line_;  // reused row buffer: no allocation per row
  std::size_t rows_ = 0;
  bool header_written_ = false;
};

// A parsed CSV file, stored column by column.
struct CsvTable {
  std::string source;                     // file name used in error messages
  std::vector<std::string> comments;      // '#' lines, without "#" and one space
  std::vector<std::string> header;        // column names, in file order
  std::size_t header_line = 0;            // 1-based line number of the header
  std::vector<std::vector<double>> data;  // data[column][row]
  std::vector<std::size_t> row_lines;     // 1-based file line of each data row

  std::size_t rows() const { return data.empty() ? 0 : data.front().size(); }
  bool has_column(std::string_view name) const;
  // InputError "<source>:<header_line>: missing column 'x' (available: a, b)".
  std::size_t column_index(std::string_view name) const;
  const std::vector<double>& column(std::string_view name) const;
  // Checks all names at once so the message lists every missing column.
  void required_columns(std::initializer_list<std::string_view> names) const;
  void required_columns(std::span<const std::string> names) const;
  // Domain checks belong to the caller (a frequency must be > 0), but the
  // message must still point into the file: InputError
  // "<source>:<line>: field 'name': <value> <requirement>" for the first row
  // where ok(value) is false, e.g. requirement "must be > 0 Hz".
  void check_column(std::string_view name, const std::function<bool(double)>& ok,
                    std::string_view requirement) const;
};

// Reads and parses a file (see parse_csv); `required` is checked with
// required_columns(). InputError if the file cannot be read or is malformed.
CsvTable read_csv(const std::filesystem::path& path,
                  std::initializer_list<std::string_view> required = {});

// Parses CSV text; `source_name` prefixes every error message. Strict rules:
// every row has exactly as many fields as the header; every field (spaces and
// tabs around it allowed) is a finite double parsed fully by std::from_chars
// (an optional leading '+' is accepted); at least one data row. Accepted
// leniencies: CRLF line endings, a UTF-8 BOM, blank lines before the header
// or at the end, '#' comment lines anywhere, a header name in double quotes.
CsvTable parse_csv(std::string_view text, std::string source_name);

}  // namespace atmd
