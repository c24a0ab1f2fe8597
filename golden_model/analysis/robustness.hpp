// SPDX-License-Identifier: Apache-2.0
#pragma once
// Robustness of the attenuation to a plant that differs from the
// controller's model: the rig with its absorber mass, stiffness, VCM force
// constant and damping perturbed (the controller keeps its own values), run
// with the self-tuner off and on, each against the same plant's passive TMD.
#include <functional>
#include <string>
#include <vector>

#include "analysis/steady_state.hpp"
#include "sim/loop_setup.hpp"

namespace atmd {

struct PlantPerturbation {
  double m2_rel = 0.0, k2_rel = 0.0, kf_rel = 0.0;  // true = model * (1 + rel)
  double c2_scale = 1.0;                            // true c2 (and its slope) = model * scale
  [[nodiscard]] std::string label() const;
};

// m2, k2, Kf each -10/0/+10 % and c2 x0.7/1/1.3: 81 plants.
std::vector<PlantPerturbation> robustness_grid();
RigParams perturbed(const RigParams& rig, const PlantPerturbation& p);

// VCM current amplitude that the perfectly tuned steady state needs at fe
// (table still, x1 = 0): the absorber then carries the whole shaker force,
// x2 = -F / (m2 we^2), and the VCM adds (k2 + j we c2 - m2 we^2) x2 to it.
// Exact for the linear rig; it uses the plant's truth, so it is a figure for
// the report, never an input of the controller.
double perfectly_tuned_current_a(const RigParams& rig, double fe_hz);

struct RobustnessOptions {
  double settle_passive_s = 3.0;  // the passive reference: the attenuation table's settling
  double settle_s = 12.0;         // tuner off and on: convergence from the design values
  double measure_s = 1.0;
  double block_s = 0.2;  // the convergence times' attenuation blocks
  double feasible_current_a = 0.95;  // points needing more are reported, not judged
  int threads = 2;
};

struct RobustnessPoint {
  PlantPerturbation plant;
  double fe_hz = 0.0;
  Measurement measurement = Measurement::Relative;
  double current_needed_a = 0.0;
  bool feasible = false;
  double att_off_db = 0.0, att_on_db = 0.0;  // at fe, against the plant's passive TMD
  double i_peak_off_a = 0.0, i_peak_on_a = 0.0;
  // Tuner on: the exact sampled-data loop of the true plant with the learned
  // set is stable (spectral radius < 1).
  bool stable = false;
  long tuner_updates = 0;
  // Tuner on, from the design values: the end of the first 0.2 s block
  // (10 periods at 50 Hz, as tests/tuner_test.cpp) whose attenuation at fe
  // reaches 40 and 60 dB, and the time of the first update; infinity when
  // not within the run (settle_s + measure_s).
  double t40_s = 0.0, t60_s = 0.0, first_update_s = 0.0;
};

// `make` builds the controller under test for the tuner-off and -on runs
// (the float one by default; the HLS core from host/, its tuner included).
std::vector<RobustnessPoint> robustness_runs(
    const LoopSetup& base, const std::vector<PlantPerturbation>& plants,
    const std::vector<double>& freqs, const std::vector<Measurement>& measurements,
    const RobustnessOptions& opt, const std::function<void(size_t, size_t)>& progress = {},
    const ControllerFactory& make = float_controller_factory());

}  // namespace atmd
