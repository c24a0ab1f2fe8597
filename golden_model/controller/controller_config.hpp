// SPDX-License-Identifier: Apache-2.0
#pragma once
// Everything the controller is told: the FPGA boundary scaling, the absorber
// design, what it knows of the actuator chain, the filter rules, the control
// window and the stability guard. Plant truth is *not* here: the controller
// never sees the plant's frequency-dependent damping, only what the beta
// characterization taught it (beta_poly).
#include <string>
#include <vector>

namespace atmd {

enum class Feedback { Position, Acceleration };  // gamma (x) or alpha (a), both with beta (v)
enum class Measurement { Relative, Absolute };   // x2 - x1 or x2
enum class Actuator { VcmCurrentAmplifier, IdealForce };

struct ControllerConfig {
  double Ts = 20e-6;  // control period [s]

  // --- FPGA boundary ------------------------------------------------------
  int accel_adc_bits = 24;
  double accel_adc_full_scale_v = 7.1;     // +-7.1 V at 100 mV/g: +-71 g
  double accel_sensitivity_v_per_g = 0.1;  // as the sensors
  double accel_ac_corner_hz = 0.5;         // known analog AC coupling (0: DC coupled)
  int ref_adc_bits = 24;
  double ref_adc_full_scale_v = 10.0;
  int dac_bits = 16;
  double dac_full_scale_v = 10.0;
  double output_latency_s = 5e-6;  // strobe -> DAC output (core 2 us + DAC settling)

  // --- period measurement --------------------------------------------------
  double ref_hysteresis_v = 0.1;  // zero-crossing hysteresis band +-
  // Two one-pole low-passes y += (x - y) 2^-shift ahead of the crossing
  // detector (reference_prefilter): each has its corner near
  // fs 2^-shift / 2 pi, 62 Hz at 7 and 50 kHz, so white noise 20 dB below
  // the reference moves a crossing by about a sample instead of ten. 0: off.
  int ref_prefilter_shift = 7;
  int period_average = 1;        // periods averaged (1..8); 1 keeps a frequency step < 1 s to 40 dB
  double ref_timeout_s = 0.1;    // no crossing for this long: reference lost
  double f_valid_min_hz = 20.0;  // periods outside this range are rejected
  double f_valid_max_hz = 100.0;

  // --- absorber design ---------------------------------------------------
  Feedback feedback = Feedback::Position;
  Measurement measurement = Measurement::Relative;
  // Absorber as identified (spring identification): stiffness and its true
  // passive tuning. gamma = k2 ((fe/fa)^2 - 1) places the zero exactly only if
  // fa is the absorber's own sqrt(k2/m2)/2pi, not the nominal 50 Hz: Table 2's
  // k2 = 40714 N/m with m2 = 0.4125 kg tunes to 50.0012 Hz, and that 1.2 mHz is
  // a 1.9 N/m stiffness error, which alone caps attenuation near 60 dB.
  double k2 = 40714.0;                     // [N/m]
  double fa_hz = 50.001167;                // sqrt(40714 / 0.4125) / 2 pi
  std::vector<double> beta_poly = {-7.0};  // eq. 9: beta = sum b_i (fe - center)^i [Ns/m]
  double beta_poly_center_hz = 50.0;

  // --- actuator chain the gains are corrected for --------------------------
  Actuator actuator = Actuator::VcmCurrentAmplifier;
  double Kf = 8.0;                     // VCM force constant [N/A]
  double coil_L = 1.3e-3;              // [H]
  double coil_R = 2.7;                 // [Ohm]
  double amp_Kp = 13.6;                // current-loop gain [V/A]
  double amp_gain_a_per_v = 0.1;       // amplifier command scale [A/V]
  double ideal_force_n_per_v = 100.0;  // IdealForce actuator scale [N/V]
  double force_limit_n = 1000.0;       // IdealForce command limit [N]
  bool chain_compensation = true;      // false: literal i_ref = Fa / Kf (for comparison)

  // --- filters -----------------------------------------------------------
  double hpf_hz = 2.5;  // high-pass after each integration
  // Low-pass rule (coefficients.hpp): u = lpf_lead / fe - lpf_lag * fe, with
  // u = tan(pi fe Ts) / tan(pi fc Ts). Negative means "derive from the chain".
  double lpf_lead = -1.0;
  double lpf_lag = -1.0;
  double lpf_fc_min_hz = 100.0;
  double lpf_fc_max_hz = 5000.0;

  // --- control window ------------------------------------------------------
  double window_lo_hz = 45.0;
  double window_hi_hz = 55.0;
  double window_edge_tol_hz = 0.02;   // the edges count as inside up to this much
  double window_hysteresis_hz = 0.2;  // once on, leaves only this far outside
  double ramp_time_s = 0.1;           // smooth enable/disable, 0 -> 1 in this time

  // --- stability guard (Routh-Hurwitz on the eq. 5 denominator) ------------
  double guard_m1 = 1.96;
  double guard_k1 = 12300.0;
  double guard_c1 = 103.7;   // table damping incl. shaker back-EMF Ks^2/Rs
  double guard_c2 = 7.0;     // nominal absorber damping
  double guard_sigma = 1.0;  // required decay rate of every closed-loop pole [1/s]

  double i_limit_a = 1.0;  // current command limit [A]

  // --- sensor monitor --------------------------------------------------------
  // An accelerometer code on a rail (clipping) or unchanged for sensor_stuck_s
  // (a dead channel: a live one's noise moves it every few samples) is a
  // sensor fault: the window closes and the output ramps to passive. It is
  // held sensor_hold_s after the last faulty sample, so the integrators'
  // 2.5 Hz high-pass has let the corrupted state decay before control resumes.
  double sensor_stuck_s = 0.02;
  double sensor_hold_s = 0.2;

  // --- self-tuner (tuner.hpp) ----------------------------------------------
  bool tuner_enable = true;           // off: the fixed schedule, bit for bit as before the tuner
  double tuner_step = 0.8;            // fraction of the measured error removed per update
  double tuner_bin_hz = 0.5;          // correction table spacing over the window
  int tuner_periods = 10;             // shortest lock-in [excitation periods]
  int tuner_max_periods = 640;        // longest, doubling from tuner_periods [periods]
  int tuner_settle_periods = 5;       // wait after an update or a freeze [periods]
  double tuner_max_step_rel = 0.05;   // one update moves the correction by <= this * k2
  double tuner_max_rel = 0.4;         // |correction| <= this * k2 (beta: over we at window_hi)
  double tuner_slew_rel_per_s = 0.1;  // the correction in force moves by <= this * k2 per second
  // No step unless |E| stands this many noise sigmas out (the gate); a step
  // that passes shrinks by 1 - (tuner_shrink_sigmas sigma / |E|)^2.
  double tuner_noise_sigmas = 2.5;
  double tuner_shrink_sigmas = 1.5;     // <= tuner_noise_sigmas
  double tuner_growth = 1.1;            // absorber power growth per block that is instability
  double tuner_reflex_beta_rel = 0.1;   // damping the growth reflex adds [* guard_c2]
  double tuner_reflex_holdoff_s = 2.0;  // reflex armed this long after engaging [s]

  [[nodiscard]] double m2() const;  // k2 / (2 pi fa)^2
  void validate() const;            // throws InputError naming the field
};

ControllerConfig rig_controller_defaults();
ControllerConfig engine_controller_defaults();

const char* to_string(Feedback);
const char* to_string(Measurement);
const char* to_string(Actuator);

}  // namespace atmd
