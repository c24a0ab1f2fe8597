// SPDX-License-Identifier: Apache-2.0
#pragma once
// Vector scenarios: the golden model's plant in closed loop with the float
// controller produces realistic ADC codes; the HLS core sees the same codes
// every period and its outputs and trace are the expected values. Mid-run
// events (reset, configuration writes, the tuner's host commands) go to both. Reproducible bit for
// bit from the seed (same toolchain: the noise is std::mt19937_64 through libm).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "atmd_core.hpp"
#include "host/vector_format.hpp"
#include "sim/loop_setup.hpp"

namespace atmd_hls {

struct VectorScenario {
  std::string name, description;
  long default_periods;
};

const std::vector<VectorScenario>& vector_scenarios();

// The closed-loop plant run behind a scenario, for running it with another
// controller (the HLS or RTL core in the loop); a scenario's resets and
// configuration writes are not part of it.
struct ScenarioLoop {
  atmd::LoopSetup setup;
  double seconds = 1.0;
};
ScenarioLoop scenario_loop(const std::string& name);

// A period's outputs and trace of the core into a row's expected columns
// (dac .. ramp), as raw bits.
void fill_expected(VectorRow& r, const CoreOutputs& o, const CoreStatus& st, const CoreTrace& t);

// A row's tuner command (tuner_cmd ..) on the HLS core's state, as the RTL
// takes it from TUNER_CTRL before the period's samples.
void apply_tuner_command(const VectorRow& r, CoreState& st);

// periods <= 0: the scenario's default length. Throws atmd::InputError for an
// unknown name.
VectorSet generate_vectors(const std::string& scenario, std::uint64_t seed, long periods,
                           const std::function<void(long, long)>& progress = {});

// The HLS model replayed over a set's inputs, every output and trace column
// compared every period. The first mismatch, with the rows before it.
struct VectorMismatch {
  long period = 0;
  std::string signal;
  std::int64_t expected = 0, actual = 0;
};
std::optional<VectorMismatch> replay_hls(const VectorSet& set);

}  // namespace atmd_hls
