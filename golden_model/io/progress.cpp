// SPDX-License-Identifier: Apache-2.0
#include "io/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace atmd {
namespace {

constexpr int kBarWidth = 30;
constexpr auto kRedrawPeriod = std::chrono::milliseconds(100);
// Clock reads are aimed at this interval: fine enough for a 100 ms redraw,
// rare enough to cost nothing in a tight loop.
constexpr auto kMinCheckPeriod = std::chrono::milliseconds(5);
constexpr auto kMaxCheckPeriod = std::chrono::milliseconds(50);
constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();

std::string format_duration(double s) {
  char buf[48];
  if (s < 60.0) {
    std::snprintf(buf, sizeof buf, "%d s", static_cast<int>(std::ceil(s)));
  } else if (s < 3600.0) {
    const int t = static_cast<int>(s);
    std::snprintf(buf, sizeof buf, "%d min %02d s", t / 60, t % 60);
  } else {
    const long t = static_cast<long>(std::min(s, 1e9)) / 60;
    std::snprintf(buf, sizeof buf, "%ld h %02ld min", t / 60, t % 60);
  }
  return buf;
}

}  // namespace

std::string format_progress(std::string_view label, std::uint64_t done, std::uint64_t total,
                            double elapsed_s, bool final) {
  // Doubles, not done * 100: no overflow whatever the counts.
  const double frac =
      total == 0 ? 1.0 : std::min(1.0, static_cast<double>(done) / static_cast<double>(total));
  const int filled = static_cast<int>(frac * kBarWidth);
  std::string line(label);
  if (!line.empty()) line += ' ';
  line += '[';
  line.append(static_cast<std::size_t>(filled), '#');
  line.append(static_cast<std::size_t>(kBarWidth - filled), '.');
  char pct[16];
  std::snprintf(pct, sizeof pct, "] %3d %%", static_cast<int>(frac * 100.0));
  line += pct;
  if (final) {
    if (elapsed_s < 10.0) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "  %.1f s", elapsed_s);
      line += buf;
    } else {
      line += "  " + format_duration(elapsed_s);
    }
  } else if (done == 0 || elapsed_s < 0.2 || frac >= 1.0) {
    // Too early for a meaningful rate estimate.
    line += frac >= 1.0 ? "  ETA 0 s" : "  ETA --";
  } else {
    const double remaining = elapsed_s * (1.0 - frac) / frac;
    line += "  ETA " + format_duration(remaining);
  }
  return line;
}

ProgressBar::ProgressBar(std::string label, std::uint64_t total, bool enabled, std::FILE* out)
    : label_(std::move(label)),
      total_(total),
      enabled_(enabled && out != nullptr),
      out_(out),
      start_(Clock::now()),
      last_check_(start_),
      last_draw_(start_) {
  if (!enabled_) next_check_ = kNever;
}

ProgressBar::~ProgressBar() {
  if (enabled_ && drawn_ && !finished_) {
    std::fputc('\n', out_);
    std::fflush(out_);
  }
}

bool ProgressBar::stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

void ProgressBar::slow_update(std::uint64_t done) {
  if (!enabled_ || finished_) return;
  done_ = done;
  const auto now = Clock::now();
  const auto since_check = now - last_check_;
  last_check_ = now;
  // Adapt the stride so the clock is read every 5..50 ms whatever the loop speed.
  if (since_check < kMinCheckPeriod && step_ < (kNever >> 2)) {
    step_ *= 2;
  } else if (since_check > kMaxCheckPeriod && step_ > 1) {
    step_ /= 2;
  }
  next_check_ = done > kNever - step_ ? kNever : done + step_;
  if (!drawn_ || now - last_draw_ >= kRedrawPeriod) {
    last_draw_ = now;
    draw(done, false);
  }
}

void ProgressBar::draw(std::uint64_t done, bool final) {
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  std::string line = format_progress(label_, done, total_, elapsed, final);
  const std::size_t width = line.size();
  // '\r' returns to the line start; pad to erase a longer previous frame.
  if (width < last_width_) line.append(last_width_ - width, ' ');
  line.insert(line.begin(), '\r');
  if (final) line += '\n';
  std::fwrite(line.data(), 1, line.size(), out_);
  std::fflush(out_);
  last_width_ = width;
  drawn_ = true;
}

void ProgressBar::finish() {
  if (!enabled_ || finished_) return;
  draw(std::max(done_, total_), true);
  finished_ = true;
  next_check_ = kNever;
}

}  // namespace atmd
