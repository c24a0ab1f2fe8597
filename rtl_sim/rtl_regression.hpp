// SPDX-License-Identifier: Apache-2.0
#pragma once
// The bit-accuracy regression: a vector set's inputs and events drive the
// Verilated core period by period, every output and trace column is
// compared with the expected value every period, and the first mismatch
// stops the run with its context.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "host/vector_format.hpp"
#include "rtl_core.hpp"

namespace atmd_tb {

struct RegressionMismatch {
  std::string scenario;
  long period = 0;
  std::string signal;
  std::int64_t expected = 0, actual = 0;
  std::string context;  // the preceding periods, printable
};

struct RegressionResult {
  long periods = 0;  // compared
  std::uint64_t clocks = 0;
  int max_latency = 0;  // clocks from strobe to valid_o
  std::optional<RegressionMismatch> mismatch;
};

struct RegressionOptions {
  RtlCore::Pacing pacing = RtlCore::Pacing::Fast;
  std::string fst_path;  // non-empty: FST of a window around the first mismatch
  long fst_window = 20;  // periods before it
};

RegressionResult run_regression(const atmd_hls::VectorSet& set, const RegressionOptions& o = {});

std::string format_mismatch(const RegressionMismatch& m);

// The CI subset (`atmd rtl regress --scenarios ci`, rtl_core_vectors_test):
// scenario and periods (0: its full length), 1 236 800 periods in all: the
// Fig. 20 sweep through the window's lower edge at its own rate
// (fig20-entry), the window's entry and ramp (window-entry), the current
// limit and the DAC beyond full scale (limits), steps, events, every fault
// through its detection and fade, random inputs, and every saturation a
// valid configuration reaches: the fast path's (saturation), the
// frequency's (high-reference), the coefficient engine's (engine-extremes);
// tests/vector_scenarios_test.cpp checks that each scenario gets there.
struct RegressionJob {
  const char* scenario;
  long periods;
};
const std::vector<RegressionJob>& ci_regression_jobs();

}  // namespace atmd_tb
