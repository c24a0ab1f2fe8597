// SPDX-License-Identifier: Apache-2.0
#include "io/csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <unordered_set>
#include <utility>

#include "io/errors.hpp"

namespace atmd {
namespace {

constexpr std::string_view kSpaces = " \t";

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(kSpaces);
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(kSpaces);
  return s.substr(b, e - b + 1);
}

// Field text for messages: quoted, and cut so a binary file cannot flood the terminal.
std::string quoted(std::string_view s) {
  constexpr std::size_t kMax = 40;
  std::string out = "\"";
  out += s.substr(0, kMax);
  if (s.size() > kMax) out += "...";
  out += '"';
  return out;
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

std::string where(const std::string& source, std::size_t line) {
  return source + ":" + std::to_string(line) + ": ";
}

void check_column_name(const std::string& name) {
  if (name.empty()) throw std::invalid_argument("CsvWriter: empty column name");
  if (name.find_first_of(",\"\r\n") != std::string::npos || name.front() == '#' ||
      trim(name).size() != name.size()) {
    throw std::invalid_argument("CsvWriter: column name '" + name +
                                "' must not contain ',', '\"' or line breaks, start with '#' "
                                "or have surrounding spaces");
  }
}

}  // namespace

// ---------------------------------------------------------------- CsvWriter

CsvWriter::CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns,
                     const std::vector<std::string>& comments)
    : file_(path), columns_(std::move(columns)) {
  if (columns_.empty()) throw std::invalid_argument("CsvWriter: no columns for " + path.string());
  std::unordered_set<std::string_view> seen;
  for (const auto& c : columns_) {
    check_column_name(c);
    if (!seen.insert(c).second) {
      throw std::invalid_argument("CsvWriter: duplicate column name '" + c + "'");
    }
  }
  for (const auto& c : comments) comment(c);
}

void CsvWriter::comment(std::string_view text) {
  if (header_written_) {
    throw std::logic_error("CsvWriter: comment after the header in " + path().string());
  }
  std::ostream& out = file_.stream();
  // One "# " line per text line, so embedded newlines cannot break the format.
  while (true) {
    const auto nl = text.find('\n');
    std::string_view part = text.substr(0, nl);
    if (!part.empty() && part.back() == '\r') part.remove_suffix(1);
    out << '#';
    if (!part.empty()) out << ' ' << part;
    out << '\n';
    if (nl == std::string_view::npos) break;
    text.remove_prefix(nl + 1);
  }
}

void CsvWriter::write_header_once() {
  if (header_written_) return;
  header_written_ = true;
  std::ostream& out = file_.stream();
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i) out << ',';
    out << columns_[i];
  }
  out << '\n';
}

void CsvWriter::row(std::span<const double> values) {
  if (values.size() != columns_.size()) {
    throw std::invalid_argument("CsvWriter: " + path().string() + ": row has " +
                                std::to_string(values.size()) + " values, expected " +
                                std::to_string(columns_.size()));
  }
  write_header_once();
  line_.clear();
  char buf[32];  // shortest round-trip double needs at most 24 chars
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw std::domain_error("CsvWriter: " + path().string() + ": data row " +
                              std::to_string(rows_ + 1) + ": column '" + columns_[i] +
                              "': non-finite value");
    }
    if (i) line_ += ',';
    // Shortest form that parses back to the same bits (no locale, no precision guess).
    const auto res = std::to_chars(buf, buf + sizeof buf, values[i]);
    line_.append(buf, res.ptr);
  }
  line_ += '\n';
  file_.stream().write(line_.data(), static_cast<std::streamsize>(line_.size()));
  ++rows_;
}

void CsvWriter::commit() {
  write_header_once();
  file_.commit();
}

// ----------------------------------------------------------------- CsvTable

bool CsvTable::has_column(std::string_view name) const {
  return std::find(header.begin(), header.end(), name) != header.end();
}

std::size_t CsvTable::column_index(std::string_view name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) {
    throw InputError(where(source, header_line) + "missing column '" + std::string(name) +
                     "' (available: " + join(header) + ")");
  }
  return static_cast<std::size_t>(it - header.begin());
}

const std::vector<double>& CsvTable::column(std::string_view name) const {
  return data.at(column_index(name));
}

void CsvTable::check_column(std::string_view name, const std::function<bool(double)>& ok,
                            std::string_view requirement) const {
  const std::vector<double>& values = column(name);
  for (std::size_t r = 0; r < values.size(); ++r) {
    if (ok(values[r])) continue;
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, values[r]);
    throw InputError(where(source, r < row_lines.size() ? row_lines[r] : header_line) + "field '" +
                     std::string(name) + "': " + std::string(buf, res.ptr) + " " +
                     std::string(requirement));
  }
}

namespace {

void throw_missing(const CsvTable& t, const std::vector<std::string_view>& missing) {
  std::string list;
  for (auto m : missing) list += (list.empty() ? "'" : ", '") + std::string(m) + "'";
  throw InputError(where(t.source, t.header_line) + "missing column" +
                   (missing.size() > 1 ? "s " : " ") + list + " (available: " + join(t.header) +
                   ")");
}

}  // namespace

void CsvTable::required_columns(std::initializer_list<std::string_view> names) const {
  std::vector<std::string_view> missing;
  for (auto n : names) {
    if (!has_column(n)) missing.push_back(n);
  }
  if (!missing.empty()) throw_missing(*this, missing);
}

void CsvTable::required_columns(std::span<const std::string> names) const {
  std::vector<std::string_view> missing;
  for (const auto& n : names) {
    if (!has_column(n)) missing.push_back(n);
  }
  if (!missing.empty()) throw_missing(*this, missing);
}

// ------------------------------------------------------------------ parsing

namespace {

// Splits text into lines without copying; strips one trailing '\r' (CRLF).
class LineReader {
 public:
  explicit LineReader(std::string_view text) : rest_(text) {}
  bool next(std::string_view& line) {
    if (done_) return false;
    const auto nl = rest_.find('\n');
    if (nl == std::string_view::npos) {
      line = rest_;
      done_ = true;
      // A final newline ends the last line; it does not start an empty one.
      if (line.empty()) return false;
    } else {
      line = rest_.substr(0, nl);
      rest_.remove_prefix(nl + 1);
    }
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    ++number_;
    return true;
  }
  std::size_t number() const { return number_; }

 private:
  std::string_view rest_;
  std::size_t number_ = 0;
  bool done_ = false;
};

bool is_blank(std::string_view line) { return trim(line).empty(); }
bool is_comment(std::string_view line) {
  const auto t = trim(line);
  return !t.empty() && t.front() == '#';
}

std::string comment_text(std::string_view line) {
  std::string_view t = trim(line);
  t.remove_prefix(1);  // '#'
  if (!t.empty() && t.front() == ' ') t.remove_prefix(1);
  return std::string(t);
}

double parse_field(std::string_view raw, const std::string& source, std::size_t line,
                   const std::string& name) {
  const std::string_view f = trim(raw);
  const auto fail = [&](const std::string& what) {
    return InputError(where(source, line) + "field '" + name + "': " + what);
  };
  if (f.empty()) throw fail("empty");
  std::string_view num = f;
  // from_chars rejects '+', but spreadsheets and printf("%+g") write it.
  if (num.size() > 1 && num.front() == '+' && num[1] != '+' && num[1] != '-') {
    num.remove_prefix(1);
  }
  double value = 0.0;
  const auto res =
      std::from_chars(num.data(), num.data() + num.size(), value, std::chars_format::general);
  if (res.ec == std::errc::result_out_of_range) throw fail("out of range: " + quoted(f));
  if (res.ec != std::errc() || res.ptr != num.data() + num.size()) {
    throw fail("not a number: " + quoted(f));
  }
  if (!std::isfinite(value)) throw fail("not a finite number: " + quoted(f));
  return value;
}

}  // namespace

CsvTable parse_csv(std::string_view text, std::string source_name) {
  CsvTable t;
  t.source = std::move(source_name);
  // A UTF-8 byte-order mark (spreadsheet exports) would otherwise end up in the
  // first column name.
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);

  LineReader lines(text);
  std::string_view line;
  bool have_header = false;
  while (lines.next(line)) {
    if (is_blank(line)) continue;
    if (is_comment(line)) {
      t.comments.push_back(comment_text(line));
      continue;
    }
    have_header = true;
    break;
  }
  if (!have_header) {
    throw InputError(where(t.source, std::max<std::size_t>(lines.number(), 1)) + "no data rows (" +
                     (lines.number() == 0 ? "empty file" : "no header line") + ")");
  }
  t.header_line = lines.number();

  std::unordered_set<std::string> seen;
  std::size_t pos = 0;
  for (std::size_t col = 1;; ++col) {
    const auto comma = line.find(',', pos);
    std::string_view name = trim(line.substr(pos, comma - pos));
    if (name.size() >= 2 && name.front() == '"' && name.back() == '"') {
      name = trim(name.substr(1, name.size() - 2));
    }
    if (name.empty()) {
      throw InputError(where(t.source, t.header_line) + "field " + std::to_string(col) +
                       " of the header: empty column name");
    }
    if (!seen.emplace(name).second) {
      throw InputError(where(t.source, t.header_line) + "field " + std::to_string(col) +
                       " of the header: duplicate column name '" + std::string(name) + "'");
    }
    t.header.emplace_back(name);
    if (comma == std::string_view::npos) break;
    pos = comma + 1;
  }

  const std::size_t ncols = t.header.size();
  t.data.resize(ncols);
  // One reservation instead of log2(rows) reallocations for multi-million-row files.
  const auto approx_rows = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
  for (auto& c : t.data) c.reserve(approx_rows);
  t.row_lines.reserve(approx_rows);

  std::size_t blank_run_start = 0;  // first line of a run of blank lines, 0 if none
  while (lines.next(line)) {
    if (is_blank(line)) {
      if (blank_run_start == 0) blank_run_start = lines.number();
      continue;
    }
    if (is_comment(line)) {
      t.comments.push_back(comment_text(line));
      continue;
    }
    if (blank_run_start != 0) {
      // Blank lines are only tolerated at the end: inside the data they
      // usually mean a concatenated or damaged file.
      throw InputError(where(t.source, blank_run_start) + "empty line inside the data (expected " +
                       std::to_string(ncols) + " fields: " + join(t.header) + ")");
    }
    const std::size_t lineno = lines.number();
    std::size_t field = 0;
    pos = 0;
    while (true) {
      const auto comma = line.find(',', pos);
      if (field == ncols) {
        const auto more = static_cast<std::size_t>(std::count(line.begin() + pos, line.end(), ','));
        throw InputError(where(t.source, lineno) + "expected " + std::to_string(ncols) +
                         " fields, got " + std::to_string(ncols + 1 + more) +
                         " (extra field after '" + t.header.back() + "')");
      }
      t.data[field].push_back(
          parse_field(line.substr(pos, comma - pos), t.source, lineno, t.header[field]));
      ++field;
      if (comma == std::string_view::npos) break;
      pos = comma + 1;
    }
    if (field != ncols) {
      throw InputError(where(t.source, lineno) + "expected " + std::to_string(ncols) +
                       " fields, got " + std::to_string(field) + " (missing field '" +
                       t.header[field] + "')");
    }
    t.row_lines.push_back(lineno);
  }
  if (t.rows() == 0) {
    throw InputError(where(t.source, t.header_line) + "no data rows after the header");
  }
  return t;
}

CsvTable read_csv(const std::filesystem::path& path,
                  std::initializer_list<std::string_view> required) {
  const std::string name = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(name + ": cannot read: it is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(name + ": cannot open for reading (missing or not readable)");
  // One read of the whole file: much faster than stream extraction for
  // multi-million-row logs, and parse_csv then works on a string_view.
  std::string text;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in ? static_cast<std::streamoff>(in.tellg()) : -1;
  if (size >= 0) {
    in.seekg(0, std::ios::beg);
    text.resize(static_cast<std::size_t>(size));
    in.read(text.data(), size);
    if (!in) throw InputError(name + ": read error");
  } else {  // not seekable (pipe, /dev/stdin)
    in.clear();
    std::ostringstream buf;
    buf << in.rdbuf();
    text = std::move(buf).str();
  }
  CsvTable t = parse_csv(text, name);
  t.required_columns(required);
  return t;
}

}  // namespace atmd
