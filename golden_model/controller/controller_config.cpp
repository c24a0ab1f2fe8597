// SPDX-License-Identifier: Apache-2.0
#include "controller/controller_config.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "io/errors.hpp"

namespace atmd {

double ControllerConfig::m2() const {
  const double wa = 2.0 * std::numbers::pi * fa_hz;
  return k2 / (wa * wa);
}

namespace {
void require(bool ok, const char* field, const char* what) {
  if (!ok) throw InputError(std::string("controller.") + field + " " + what);
}
bool finite_pos(double v) { return std::isfinite(v) && v > 0.0; }
bool finite_nonneg(double v) { return std::isfinite(v) && v >= 0.0; }
}  // namespace

void ControllerConfig::validate() const {
  require(finite_pos(Ts), "Ts", "must be positive");
  require(accel_adc_bits >= 8 && accel_adc_bits <= 31, "accel_adc_bits", "must be in 8..31");
  require(finite_pos(accel_adc_full_scale_v), "accel_adc_full_scale_v", "must be positive");
  require(finite_pos(accel_sensitivity_v_per_g), "accel_sensitivity_v_per_g", "must be positive");
  require(finite_nonneg(accel_ac_corner_hz), "accel_ac_corner_hz", "must be >= 0");
  require(ref_adc_bits >= 8 && ref_adc_bits <= 31, "ref_adc_bits", "must be in 8..31");
  require(finite_pos(ref_adc_full_scale_v), "ref_adc_full_scale_v", "must be positive");
  require(dac_bits >= 8 && dac_bits <= 24, "dac_bits", "must be in 8..24");
  require(finite_pos(dac_full_scale_v), "dac_full_scale_v", "must be positive");
  require(finite_nonneg(output_latency_s) && output_latency_s <= Ts, "output_latency_s",
          "must be in [0, Ts]");
  require(finite_nonneg(ref_hysteresis_v), "ref_hysteresis_v", "must be >= 0");
  require(ref_prefilter_shift >= 0 && ref_prefilter_shift <= 12, "ref_prefilter_shift",
          "must be in 0..12");
  require(period_average >= 1 && period_average <= 8, "period_average", "must be in 1..8");
  require(finite_pos(ref_timeout_s), "ref_timeout_s", "must be positive");
  require(finite_pos(f_valid_min_hz) && std::isfinite(f_valid_max_hz) &&
              f_valid_max_hz > f_valid_min_hz,
          "f_valid_max_hz", "must exceed f_valid_min_hz > 0");
  require(finite_pos(fa_hz), "fa_hz", "must be positive");
  require(finite_pos(k2), "k2", "must be positive (negative stiffness is not an absorber)");
  require(!beta_poly.empty() && beta_poly.size() <= 4, "beta_poly", "must have 1..4 coefficients");
  for (double b : beta_poly) require(std::isfinite(b), "beta_poly", "must be finite");
  require(std::isfinite(beta_poly_center_hz), "beta_poly_center_hz", "must be finite");
  require(finite_pos(Kf), "Kf", "must be positive");
  require(finite_pos(coil_L), "coil_L", "must be positive");
  require(finite_pos(coil_R), "coil_R", "must be positive");
  require(finite_nonneg(amp_Kp), "amp_Kp", "must be >= 0");
  require(finite_pos(amp_gain_a_per_v), "amp_gain_a_per_v", "must be positive");
  require(finite_pos(ideal_force_n_per_v), "ideal_force_n_per_v", "must be positive");
  require(finite_pos(force_limit_n), "force_limit_n", "must be positive");
  require(finite_pos(hpf_hz) && hpf_hz < 20.0, "hpf_hz", "must be in (0, 20) Hz");
  require(std::isfinite(lpf_lead), "lpf_lead", "must be finite (negative: derive)");
  require(std::isfinite(lpf_lag), "lpf_lag", "must be finite (negative: derive)");
  require(finite_pos(lpf_fc_min_hz) && std::isfinite(lpf_fc_max_hz) &&
              lpf_fc_max_hz > lpf_fc_min_hz && lpf_fc_max_hz < 0.25 / Ts,
          "lpf_fc_max_hz", "must exceed lpf_fc_min_hz > 0 and stay below fs/4");
  require(finite_pos(window_lo_hz) && std::isfinite(window_hi_hz) && window_hi_hz > window_lo_hz,
          "window_hi_hz", "must exceed window_lo_hz > 0 (window inverted?)");
  require(finite_nonneg(window_edge_tol_hz), "window_edge_tol_hz", "must be >= 0");
  require(finite_nonneg(window_hysteresis_hz) && window_hysteresis_hz >= window_edge_tol_hz,
          "window_hysteresis_hz", "must be >= window_edge_tol_hz");
  require(finite_nonneg(ramp_time_s), "ramp_time_s", "must be >= 0");
  require(finite_pos(guard_m1), "guard_m1", "must be positive");
  require(finite_pos(guard_k1), "guard_k1", "must be positive");
  require(finite_nonneg(guard_c1), "guard_c1", "must be >= 0");
  require(finite_nonneg(guard_c2), "guard_c2", "must be >= 0");
  require(finite_nonneg(guard_sigma), "guard_sigma", "must be >= 0");
  require(finite_pos(i_limit_a), "i_limit_a", "must be positive");
  // The core counts both in 16-bit period counters.
  require(
      std::isfinite(sensor_stuck_s) && sensor_stuck_s >= 16 * Ts && sensor_stuck_s <= 65535 * Ts,
      "sensor_stuck_s", "must be in [16 Ts, 65535 Ts]");
  require(std::isfinite(sensor_hold_s) && sensor_hold_s >= Ts && sensor_hold_s <= 65535 * Ts,
          "sensor_hold_s", "must be in [Ts, 65535 Ts]");
  require(std::isfinite(tuner_step) && tuner_step > 0.0 && tuner_step <= 1.0, "tuner_step",
          "must be in (0, 1]");
  require(finite_pos(tuner_bin_hz) && (window_hi_hz - window_lo_hz) / tuner_bin_hz <= 256.0,
          "tuner_bin_hz", "must be positive, at most 256 bins over the window");
  require(tuner_periods >= 2 && tuner_periods <= 1000, "tuner_periods", "must be in 2..1000");
  require(tuner_max_periods >= tuner_periods && tuner_max_periods <= 100000, "tuner_max_periods",
          "must be in tuner_periods..100000");
  require(tuner_settle_periods >= 0 && tuner_settle_periods <= 1000, "tuner_settle_periods",
          "must be in 0..1000");
  require(finite_pos(tuner_max_step_rel) && tuner_max_step_rel <= 1.0, "tuner_max_step_rel",
          "must be in (0, 1]");
  require(finite_pos(tuner_max_rel) && tuner_max_rel <= 1.0, "tuner_max_rel", "must be in (0, 1]");
  require(finite_pos(tuner_slew_rel_per_s) && tuner_slew_rel_per_s <= 10.0, "tuner_slew_rel_per_s",
          "must be in (0, 10]");
  require(std::isfinite(tuner_growth) && tuner_growth > 1.0 && tuner_growth <= 10.0, "tuner_growth",
          "must be in (1, 10]");
  require(finite_nonneg(tuner_reflex_beta_rel) && tuner_reflex_beta_rel <= 1.0,
          "tuner_reflex_beta_rel", "must be in [0, 1]");
  require(finite_nonneg(tuner_reflex_holdoff_s) && tuner_reflex_holdoff_s <= 60.0,
          "tuner_reflex_holdoff_s", "must be in [0, 60] s");
  require(finite_nonneg(tuner_noise_sigmas) && tuner_noise_sigmas <= 10.0, "tuner_noise_sigmas",
          "must be in [0, 10]");
  require(finite_nonneg(tuner_shrink_sigmas) && tuner_shrink_sigmas <= tuner_noise_sigmas,
          "tuner_shrink_sigmas", "must be in [0, tuner_noise_sigmas]");
}

ControllerConfig rig_controller_defaults() { return ControllerConfig{}; }

ControllerConfig engine_controller_defaults() {
  ControllerConfig c;
  c.k2 = 986960.0;
  c.fa_hz = 49.999989;  // sqrt(986960 / 10) / 2 pi
  // Not -c2: the engine mounts damp the coupled modes so little that the
  // sampled chain's phase drift between fe and the mode ~5 Hz above it (a few
  // mrad, times gamma ~ 1e5 N/m) would undamp that mode at 53 Hz if all of
  // c2 = 2.7 Ns/m were removed (closed-loop eigenvalues, analysis/frf.hpp).
  // Keeping 0.7 Ns/m costs nothing the grid code needs: |x1| stays < 0.25 um.
  c.beta_poly = {-2.0};
  // The mounts' 2 Hz mode would sit in the phase lead of a 2.5 Hz high-pass,
  // where the large negative gamma below 50 Hz turns that lead into negative
  // damping; a 0.5 Hz corner keeps the estimator phase-flat at 2 Hz.
  c.hpf_hz = 0.5;
  c.actuator = Actuator::IdealForce;
  c.window_lo_hz = 47.0;
  c.window_hi_hz = 53.0;
  c.guard_m1 = 50.0;
  c.guard_k1 = 9477.0;
  c.guard_c1 = 60.0;
  c.guard_c2 = 2.7;
  // The mounts damp the 2 Hz mode at only ~0.6 1/s and, with the absorber
  // damping removed, the 55 Hz mode decays through c1 alone: 0.05 1/s still
  // admits beta = -c2 (the bound is -3.5 Ns/m there).
  c.guard_sigma = 0.05;
  // The self-tuner stays off on the engine: its lock-in takes the coupled
  // modes' take-over transient (decaying at 0.1-0.3 1/s, ten times slower
  // than the rig's, past tuner_reflex_holdoff_s) for the residual at fe.
  // Measured at 47 Hz from the passive steady state: two updates of
  // -20 kN/m within 2 s, then the force limit binding and 40-80 um of case
  // motion instead of the fixed schedule's 0.22 um.
  c.tuner_enable = false;
  return c;
}

const char* to_string(Feedback f) { return f == Feedback::Position ? "position" : "acceleration"; }
const char* to_string(Measurement m) {
  return m == Measurement::Relative ? "relative" : "absolute";
}
const char* to_string(Actuator a) {
  return a == Actuator::VcmCurrentAmplifier ? "vcm" : "ideal_force";
}

}  // namespace atmd
