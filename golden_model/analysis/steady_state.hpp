// SPDX-License-Identifier: Apache-2.0
#pragma once
// Steady-state figures of one closed-loop run at a constant excitation
// frequency, and the attenuation table built from them (doc/physics.md §6):
// amplitude at fe by least-squares sine fit over the measurement window after
// the transients have decayed, against the passive TMD (VCM coil open) and
// against the amplifier enabled at zero command.
#include <functional>
#include <vector>

#include "sim/closed_loop.hpp"
#include "sim/loop_setup.hpp"

namespace atmd {

// Makes the controller under test (float by default; the HLS core or the
// Verilated RTL in their testbenches).
using ControllerFactory = std::function<std::unique_ptr<ControllerPort>(const ControllerConfig&)>;
ControllerFactory float_controller_factory();

struct SteadyStateOptions {
  double settle_s = 3.0;   // > 9 time constants of the slowest loop pole (0.5 Hz AC coupling)
  double measure_s = 1.0;  // whole number of periods at every 0.5 Hz step
  int threads = 2;
};

// An attenuation figure "after convergence": with the self-tuner on, the
// settle is its convergence budget from the design values (60 dB within
// 10 s at the slowest plant it must handle: doc/controller.md), not the
// loop's 3 s; without it the default.
constexpr double kTunerConvergedSettleS = 10.0;
SteadyStateOptions converged_options(const ControllerConfig& c, int threads);

struct SteadyStateMetrics {
  double a1_amp = 0;             // table acceleration at fe [m/s^2]
  double a1_rms = 0;             // table acceleration, total RMS (noise, sidebands) [m/s^2]
  double x1_amp = 0;             // primary displacement at fe [m]
  double i_peak = 0, i_rms = 0;  // VCM current [A]
  double force_amp = 0;          // actuator force at fe [N]
  double force_peak = 0;
  double stroke_amp = 0;    // relative displacement x2 - x1 at fe [m]
  double voltage_peak = 0;  // VCM terminal voltage [V]
  double power_mean = 0;    // electrical power into the VCM [W]
  double fe_measured = 0;   // controller's estimate at the end
  bool window_on = false;   // control window on over the whole measurement
  long limited_periods = 0;
};

SteadyStateMetrics measure_steady_state(const LoopSetup& setup, double fe_hz,
                                        const SteadyStateOptions& opt,
                                        const ControllerFactory& make = float_controller_factory());

// The table's steady amplitude at fe with the passive absorber (control
// off, VCM coil open): the reference every attenuation figure divides by.
double passive_amplitude(const LoopSetup& setup, double fe_hz);

struct AttenuationPoint {
  double fe_hz = 0;
  SteadyStateMetrics passive, zero_command, active;
  double att_db = 0;      // passive (coil open) / active, at fe
  double att_rms_db = 0;  // same, total RMS
  double att_vs_zero_cmd_db = 0;
};

// Runs the three cases at every frequency, in parallel over frequencies.
// progress(done, total) is called from the calling thread.
std::vector<AttenuationPoint> attenuation_table(
    const LoopSetup& active_setup, const std::vector<double>& freqs, const SteadyStateOptions& opt,
    const std::function<void(size_t, size_t)>& progress = {},
    const ControllerFactory& make = float_controller_factory());

std::vector<double> frequency_grid(double lo, double hi, double step);

}  // namespace atmd
