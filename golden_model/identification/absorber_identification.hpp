// SPDX-License-Identifier: Apache-2.0
#pragma once
// What the controller knows of the absorber, learned as the paper learned it
// and never copied from the plant: the absorber, as assembled for the rig
// (spring, dynamic mass with the VCM coil, eddy-current damping), sits on a
// bench shaker once per known added mass dm_i, and a stepped-sine sweep
// measures its transmissibility T = a2/a1 (absorber over base acceleration).
// Each sweep's resonance f_i is where the relative response T - 1 is in
// quadrature with the base (phase -90 deg): exactly sqrt(k2/(m2+dm_i))/2pi
// whatever the damping, where the magnitude peak would sit ~zeta^2 fn low
// (36 mHz at 50 Hz, more than the reading noise). Paper eq. 8 on the f_i
// gives (k2, m2), hence fa = sqrt(k2/m2)/2pi; the damping reverse fit
// (Fig. 13) of each sweep gives c2 at f_i, and a line through those c2(fe)
// for eq. 9. The measurements are synthesized from a true rig with stated
// noise and a fixed seed: every run sees the same "measured" data.
#include <cstdint>
#include <vector>

#include "controller/controller_config.hpp"
#include "identification/spring_identification.hpp"
#include "plant/rig_plant.hpp"

namespace atmd {

struct AddedMassExperiment {
  // 0..0.4 kg: the absorber from its own 50 Hz down to 35.6 Hz.
  std::vector<double> added_mass_kg{0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4};
  double sweep_lo_hz = 30.0, sweep_hi_hz = 56.0, sweep_step_hz = 0.1;
  // Noise of each measured T, 1 sigma, independent per step: 2 % in
  // magnitude (damping_fit.hpp: accelerometer gain and averaging) and
  // 0.02 rad in phase (the same 2 % as a complex error). At 50 Hz the phase
  // of T - 1 falls 0.74 rad/Hz through quadrature, so the interpolated
  // crossing is read to ~0.02 Hz; the lighter-damped heavy masses better.
  double magnitude_noise_rel = 0.02;
  double phase_noise_rad = 0.02;
  double fit_half_width_hz = 4.0;  // the damping fit uses the sweep within this of f_i
  std::uint64_t seed = 8;          // eq. 8
};

struct AbsorberIdentification {
  double k2 = 0, m2 = 0, fa_hz = 0;  // eq. 8
  double c2_ref = 0, c2_slope = 0;   // c2(fe) = c2_ref + c2_slope (fe - c2_ref_hz)
  double c2_ref_hz = 50.0;
  // Per added mass: the quadrature frequency read and the fitted damping.
  std::vector<double> added_mass_kg, resonance_hz, damping_ns_per_m;
  SpringIdentification spring{};
};

// Runs the experiment on `truth` (used only to synthesize the sweeps) and
// identifies from the sweeps alone. c2_ref_hz is where c2 is expanded.
// Throws InputError on an invalid experiment or a sweep without quadrature.
AbsorberIdentification identify_absorber(const RigParams& truth,
                                         const AddedMassExperiment& experiment = {},
                                         double c2_ref_hz = 50.0);

// The design configuration with the absorber replaced by the identified one:
// k2, fa_hz, beta_poly = -c2(fe) (eq. 9, two terms about id.c2_ref_hz) and
// guard_c2 = c2 there.
ControllerConfig identified_controller(ControllerConfig design, const AbsorberIdentification& id);
// Both in one: the rig controller a commissioning would start from, eq. 9
// expanded about the design's beta_poly_center_hz.
ControllerConfig identified_controller(const ControllerConfig& design, const RigParams& truth,
                                       const AddedMassExperiment& experiment = {});

}  // namespace atmd
