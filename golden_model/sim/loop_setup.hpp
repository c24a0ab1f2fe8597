// SPDX-License-Identifier: Apache-2.0
#pragma once
// Everything one closed-loop run needs: which plant, its parameters, the
// sensors and converters at the FPGA boundary, the controller and the
// excitation frequency profile.
#include <cstdint>
#include <functional>
#include <vector>

#include "controller/controller_config.hpp"
#include "plant/engine_plant.hpp"
#include "plant/rig_plant.hpp"
#include "sensors/accelerometer.hpp"
#include "sensors/adc.hpp"
#include "sensors/dac.hpp"

namespace atmd {

enum class PlantKind { Rig, Engine };

// A harmonic of the excitation on the reference signal (a grid voltage's
// distortion): relative amplitude and phase against the fundamental.
struct RefHarmonic {
  int order = 3;
  double relative = 0.05;
  double phase_rad = 0.0;
};

struct BoundarySetup {
  Accelerometer accel;
  Adc accel_adc{24, 7.1};
  Adc ref_adc{24, 10.0};
  Dac dac{16, 10.0};
  double engine_ref_amplitude_v = 5.0;  // engine: scaled grid voltage into the ref ADC
  double ref_noise_v = 0.0;             // white noise on the reference (std per sample)
  std::vector<RefHarmonic> ref_harmonics;
  std::uint64_t seed = 1;
};

struct LoopSetup {
  PlantKind kind = PlantKind::Rig;
  RigParams rig;
  EngineParams engine;
  BoundarySetup boundary;
  ControllerConfig controller;
  bool control = true;  // false: the controller runs but its output is not applied
  // Thermal drift of the rig's absorber spring: k2(t) = k2 (1 + rate t).
  double rig_k2_drift_per_s = 0.0;
  // Start the plant in its periodic steady state at fe_of_t(0) with zero
  // command (a running machine before control starts), instead of at rest:
  // no start-up transient in the slow, lightly damped modes.
  bool start_steady = false;
  // Fault injection at the FPGA boundary: called with the time and the ADC
  // codes just converted, may overwrite them (stuck, flat or clipped channels).
  std::function<void(double, std::int32_t& accel_table, std::int32_t& accel_absorber,
                     std::int32_t& reference)>
      input_fault;
  std::function<double(double)> fe_of_t = [](double) { return 50.0; };  // excitation [Hz]
};

}  // namespace atmd
