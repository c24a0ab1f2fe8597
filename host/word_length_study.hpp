// SPDX-License-Identifier: Apache-2.0
#pragma once
// Word-length study: the same core instantiated with narrower formats, run
// against the float reference on the same inputs and in closed loop, to show
// what the chosen formats buy and what narrower ones would cost.
#include <string>
#include <vector>

#include "sim/loop_setup.hpp"

namespace atmd_hls {

struct StudyRow {
  std::string name, formats;  // variant and its widths
  double dac_rms_lsb = 0;     // vs float, 45 Hz steady state + 45->55 Hz steps
  int dac_peak_lsb = 0;
  long math_errors = 0;
  double att_45_db = 0, att_50_db = 0, att_55_db = 0;  // closed loop, at fe
};

std::vector<StudyRow> word_length_study(const atmd::LoopSetup& rig, int threads);

}  // namespace atmd_hls
