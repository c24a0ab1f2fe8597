// SPDX-License-Identifier: Apache-2.0
#pragma once
// A one-line progress bar for long simulations:
//   label [############..................]  42 %  ETA 3 s
// drawn on stderr (so stdout stays clean for data and --json), redrawn at most
// ~10 times a second. update() is cheap enough to call every sample: it only
// compares a counter until enough progress has been made to look at the clock.
// Not thread-safe: call it from the thread that runs the loop.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace atmd {

class ProgressBar {
 public:
  // `enabled` false makes every call a no-op (the CLI passes
  // stderr_is_terminal() && !json). `out` is for tests.
  ProgressBar(std::string label, std::uint64_t total, bool enabled, std::FILE* out = stderr);
  // Ends the line if something was drawn and finish() was not called, so an
  // error message after an aborted run starts on a fresh line.
  ~ProgressBar();

  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // `done` out of `total` units; expected to be non-decreasing.
  void update(std::uint64_t done) {
    if (done < next_check_) return;  // the fast path: one compare
    slow_update(done);
  }
  // Draws the final state with the elapsed time and ends the line. Idempotent.
  void finish();

  bool enabled() const { return enabled_; }

  // True if stderr is a terminal (isatty).
  static bool stderr_is_terminal();

 private:
  using Clock = std::chrono::steady_clock;
  void slow_update(std::uint64_t done);
  void draw(std::uint64_t done, bool final);

  std::string label_;
  std::uint64_t total_;
  bool enabled_;
  std::FILE* out_;
  Clock::time_point start_;
  Clock::time_point last_check_;
  Clock::time_point last_draw_;
  std::uint64_t next_check_ = 0;
  std::uint64_t step_ = 1;  // progress between clock reads, adapted to the loop speed
  std::uint64_t done_ = 0;
  std::size_t last_width_ = 0;  // to blank out a longer previous line
  bool drawn_ = false;
  bool finished_ = false;
};

// The text of one bar (no '\r' or newline), exposed for tests.
// `final` shows the elapsed time instead of the ETA.
std::string format_progress(std::string_view label, std::uint64_t done, std::uint64_t total,
                            double elapsed_s, bool final = false);

}  // namespace atmd
