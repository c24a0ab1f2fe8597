// SPDX-License-Identifier: Apache-2.0
#include "io/plot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>
#include <system_error>

#include "io/atomic_file.hpp"

extern char** environ;

namespace atmd {
namespace fs = std::filesystem;

namespace {

constexpr std::string_view kSpaces = " \t\r";

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(kSpaces);
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(kSpaces) - b + 1);
}

// Header of the CSV as read_csv sees it, plus how many raw lines precede the
// data, for gnuplot's `skip` (which counts comment lines too).
struct CsvHeader {
  std::vector<std::string> names;
  int skip = 0;
};

bool read_header(const fs::path& csv, CsvHeader& out, std::string& err) {
  std::ifstream in(csv, std::ios::binary);
  if (!in) {
    err = csv.string() + ": cannot open for reading";
    return false;
  }
  std::string line;
  while (std::getline(in, line)) {
    ++out.skip;
    std::string_view l = line;
    if (out.skip == 1 && l.substr(0, 3) == "\xEF\xBB\xBF") l.remove_prefix(3);
    l = trim(l);
    if (l.empty() || l.front() == '#') continue;
    std::size_t pos = 0;
    while (true) {
      const auto comma = l.find(',', pos);
      std::string_view name = trim(l.substr(pos, comma - pos));
      if (name.size() >= 2 && name.front() == '"' && name.back() == '"') {
        name = trim(name.substr(1, name.size() - 2));
      }
      out.names.emplace_back(name);
      if (comma == std::string_view::npos) break;
      pos = comma + 1;
    }
    return true;
  }
  err = csv.string() + ": no header line";
  return false;
}

// gnuplot single-quoted string: no escapes are processed except '' for '.
// Line breaks would end the command, so they become spaces.
std::string gq(std::string_view s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out += "''";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  out += '\'';
  return out;
}

bool column_ref(const CsvHeader& h, const std::string& name, const fs::path& csv, int& index,
                std::string& err) {
  for (std::size_t i = 0; i < h.names.size(); ++i) {
    if (h.names[i] == name) {
      index = static_cast<int>(i) + 1;  // gnuplot columns are 1-based
      return true;
    }
  }
  std::string avail;
  for (const auto& n : h.names) avail += (avail.empty() ? "" : ", ") + n;
  err = csv.string() + ":" + std::to_string(h.skip) + ": missing column '" + name +
        "' (available: " + avail + ")";
  return false;
}

std::string build_script(const fs::path& csv, const fs::path& tmp_png, const PlotSpec& spec,
                         const std::vector<PlotPanel>& panels, const CsvHeader& header,
                         std::string& err) {
  bool any_y2 = false;
  for (const auto& p : panels) {
    for (const auto& s : p.series) any_y2 = any_y2 || s.axis == 2;
  }
  const int n = static_cast<int>(panels.size());
  const int height =
      spec.height > 0 ? spec.height : (n == 1 ? 480 : 280 * n + (spec.title.empty() ? 0 : 40));

  std::ostringstream g;
  const std::string size = std::to_string(spec.width) + "," + std::to_string(height);
  // noenhanced: column names like freq_hz must not turn into subscripts.
  g << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
    << "  set terminal pngcairo size " << size << " noenhanced\n"
    << "} else {\n"
    << "  set terminal png size " << size << " noenhanced\n"
    << "}\n"
    << "set output " << gq(tmp_png.string()) << "\n"
    << "set datafile separator ','\n"
    << "set datafile commentschars '#'\n"
    << "set grid\n"
    << "set key top right opaque\n"
    // Fixed margins keep the x axes of stacked panels aligned.
    << "set lmargin 12\n"
    << "set rmargin " << (any_y2 ? 12 : 4) << "\n";
  if (spec.logx) g << "set logscale x\n";
  g << "set multiplot layout " << n << ",1";
  if (!spec.title.empty()) g << " title " << gq(spec.title);
  g << "\n";

  std::string every;
  if (spec.stride > 1) every = " every " + std::to_string(spec.stride);
  for (int i = 0; i < n; ++i) {
    const PlotPanel& p = panels[static_cast<std::size_t>(i)];
    bool has_y2 = false;
    for (const auto& s : p.series) has_y2 = has_y2 || s.axis == 2;
    g << (p.title.empty() ? "unset title\n" : "set title " + gq(p.title) + "\n");
    g << (p.ylabel.empty() ? "unset ylabel\n" : "set ylabel " + gq(p.ylabel) + "\n");
    g << (p.y2label.empty() ? "unset y2label\n" : "set y2label " + gq(p.y2label) + "\n");
    g << (p.logy ? "set logscale y\n" : "unset logscale y\n");
    g << (p.logy2 ? "set logscale y2\n" : "unset logscale y2\n");
    g << (has_y2 ? "set ytics nomirror\nset y2tics\n" : "set ytics mirror\nunset y2tics\n");
    g << (i == n - 1 && !spec.xlabel.empty() ? "set xlabel " + gq(spec.xlabel) + "\n"
                                             : "unset xlabel\n");
    g << "plot ";
    for (std::size_t k = 0; k < p.series.size(); ++k) {
      const PlotSeries& s = p.series[k];
      int xi = 0;  // gnuplot pseudo-column 0: the point index
      int yi = 0;
      if (!s.csv_column_x.empty() && !column_ref(header, s.csv_column_x, csv, xi, err)) return {};
      if (!column_ref(header, s.csv_column_y, csv, yi, err)) return {};
      if (k) g << ", \\\n     ";
      g << gq(csv.string()) << " skip " << header.skip << every << " using " << xi << ":" << yi
        << " axes x1y" << s.axis << " with lines title "
        << gq(s.title.empty() ? s.csv_column_y : s.title);
    }
    g << "\n";
  }
  g << "unset multiplot\nunset output\n";
  return std::move(g).str();
}

// mkstemp in the system temp directory; the file is left closed and empty.
bool make_temp(const std::string& tag, fs::path& out) {
  std::error_code ec;
  fs::path dir = fs::temp_directory_path(ec);
  if (ec) dir = "/tmp";
  std::string templ = (dir / ("atmd-" + tag + "-XXXXXX")).string();
  const int fd = ::mkstemp(templ.data());
  if (fd < 0) return false;
  ::close(fd);
  out = templ;
  return true;
}

std::string read_tail(const fs::path& p, std::size_t max_chars) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  std::string text = std::move(s).str();
  const auto b = text.find_first_not_of("\r\n");
  const auto e = text.find_last_not_of("\r\n");
  text = b == std::string::npos ? std::string() : text.substr(b, e - b + 1);
  if (text.size() > max_chars) text = "..." + text.substr(text.size() - max_chars);
  return text;
}

// Runs `gnuplot script` without a shell (no quoting issues with odd paths);
// stdout and stderr go to `log`. Returns the wait status or -1 with errno.
int run_gnuplot(const fs::path& script, const fs::path& log, int& spawn_errno) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  std::string arg0 = "gnuplot";
  std::string arg1 = script.string();
  char* argv[] = {arg0.data(), arg1.data(), nullptr};
  pid_t pid = 0;
  spawn_errno = posix_spawnp(&pid, "gnuplot", &fa, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&fa);
  if (spawn_errno != 0) return -1;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      spawn_errno = errno;
      return -1;
    }
  }
  return status;
}

// Removes the temporary files on every exit path.
struct TempFiles {
  std::vector<fs::path> paths;
  ~TempFiles() {
    for (const auto& p : paths) {
      std::error_code ec;
      fs::remove(p, ec);
    }
  }
};

}  // namespace

bool gnuplot_available() {
  const char* env = std::getenv("PATH");
  const std::string_view path = env ? env : "/bin:/usr/bin";  // posix_spawnp's default
  std::size_t pos = 0;
  while (true) {
    const auto colon = path.find(':', pos);
    const std::string_view entry = path.substr(pos, colon - pos);
    // An empty PATH entry means the current directory.
    const fs::path exe = (entry.empty() ? fs::path(".") : fs::path(entry)) / "gnuplot";
    std::error_code ec;
    if (fs::is_regular_file(exe, ec) && ::access(exe.c_str(), X_OK) == 0) return true;
    if (colon == std::string_view::npos) return false;
    pos = colon + 1;
  }
}

bool plot_png(const fs::path& csv, const fs::path& png, const PlotSpec& spec, std::string* error) {
  std::string err;
  const auto fail = [&](std::string msg) {
    if (error) *error = png.string() + ": " + std::move(msg);
    return false;
  };

  if (!spec.panels.empty() && !spec.series.empty()) {
    return fail("PlotSpec has both series and panels; use one");
  }
  std::vector<PlotPanel> panels = spec.panels;
  if (panels.empty()) {
    panels.push_back(PlotPanel{"", spec.ylabel, spec.y2label, spec.logy, false, spec.series});
  }
  for (const auto& p : panels) {
    if (p.series.empty()) return fail("plot panel '" + p.ylabel + "' has no series");
    for (const auto& s : p.series) {
      if (s.axis != 1 && s.axis != 2) return fail("series '" + s.csv_column_y + "': axis not 1/2");
    }
  }
  if (spec.stride < 1) return fail("stride must be >= 1");
  if (spec.width <= 0 || spec.height < 0) return fail("bad image size");
  for (const auto& p : {csv.string(), png.string()}) {
    if (p.find_first_of("\r\n") != std::string::npos) return fail("line break in file name");
  }

  CsvHeader header;
  if (!read_header(csv, header, err)) return fail(err);

  const fs::path dir = png.parent_path().empty() ? fs::path(".") : png.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return fail("directory '" + dir.string() + "' does not exist");
  // The script is built first so a bad column name is reported even on a
  // machine without gnuplot.
  const fs::path tmp_png = temporary_sibling(png);
  const std::string script = build_script(csv, tmp_png, spec, panels, header, err);
  if (script.empty()) return fail(err);
  if (!gnuplot_available()) {
    return fail("gnuplot not found on PATH (install gnuplot-nox); no plot written");
  }
  TempFiles temps;
  temps.paths.push_back(tmp_png);

  fs::path script_path, log_path;
  if (!make_temp("plot", script_path)) return fail("cannot create a temporary gnuplot script");
  temps.paths.push_back(script_path);
  if (!make_temp("gnuplot-log", log_path)) return fail("cannot create a temporary log file");
  temps.paths.push_back(log_path);
  {
    std::ofstream s(script_path, std::ios::binary | std::ios::trunc);
    s << script;
    s.close();
    if (!s) return fail("cannot write gnuplot script " + script_path.string());
  }

  int spawn_errno = 0;
  const int status = run_gnuplot(script_path, log_path, spawn_errno);
  if (status < 0) {
    return fail(std::string("cannot run gnuplot: ") + std::strerror(spawn_errno) +
                (spawn_errno == ENOENT ? " (install gnuplot-nox)" : ""));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string log = read_tail(log_path, 1500);
    return fail("gnuplot failed" +
                (WIFEXITED(status) ? " (exit status " + std::to_string(WEXITSTATUS(status)) + ")"
                                   : std::string(" (killed by a signal)")) +
                (log.empty() ? std::string() : ":\n" + log));
  }
  if (!fs::is_regular_file(tmp_png, ec) || fs::file_size(tmp_png, ec) == 0) {
    return fail("gnuplot produced no image: " + read_tail(log_path, 1500));
  }
  fs::rename(tmp_png, png, ec);
  if (ec) return fail("cannot replace file: " + ec.message());
  return true;
}

}  // namespace atmd
