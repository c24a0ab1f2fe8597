/* SPDX-License-Identifier: Apache-2.0 */
#include "atmd_units.h"

#include <math.h>
#include <stddef.h>

double atmd_lowpass_lead(double lpf_lead, double accel_ac_corner_hz, double hpf_hz) {
  /* The sensors' AC coupling and the integrators' two high-passes lead the
   * phase by about (corner + 2 f_hp) / fe; the sqrt 2 is the Butterworth's. */
  return lpf_lead >= 0 ? lpf_lead : (accel_ac_corner_hz + 2.0 * hpf_hz) / 1.41421356237309504880;
}

double atmd_lowpass_lag(double lpf_lag, double output_latency_s, double amp_tau_s, double Ts) {
  /* The output latency, the current loop and the zero-order hold (half a
   * period ahead) lag by 2 pi fe t; the low-pass makes up the difference. */
  const double lag = lpf_lag >= 0 ? lpf_lag
                                  : 1.41421356237309504880 * 3.14159265358979323846 *
                                        (output_latency_s + amp_tau_s - 0.5 * Ts);
  return lag < 0.0 ? 0.0 : lag; /* as std::max(lag, 0.0), signed zero and NaN alike */
}

double atmd_amp_tau_s(const atmd_physical_config* p) {
  return p->actuator == ATMD_ACTUATOR_VCM ? p->coil_L / (p->coil_R + p->amp_Kp) : 0.0;
}

long atmd_periods_of(double seconds, double Ts) { return lround(seconds / Ts); }

double atmd_tuner_gate_c2(double sigmas, int periods) {
  const double dof = periods > 1 ? (double)(periods - 1) : 1.0;
  const double c2 = dof * expm1(sigmas * sigmas / dof);
  return c2 < 524287.0 ? c2 : 524287.0; /* also an infinite expm1 */
}

double atmd_tuner_shrink_ratio(double shrink_sigmas, double sigmas, int periods) {
  const double cm2 = atmd_tuner_gate_c2(sigmas, periods);
  const double r = cm2 > 0.0 ? shrink_sigmas * shrink_sigmas / cm2 : 1.0;
  return r < 1.0 ? r : 1.0; /* s^2 <= c^2 <= c_m^2 but for the cap */
}

double atmd_absorber_mass(double k2, double fa_hz) {
  const double wa = 2.0 * 3.14159265358979323846 * fa_hz;
  return k2 / (wa * wa);
}

atmd_scales atmd_scales_of(const atmd_physical_config* p) {
  atmd_scales s;
  s.A_fs = p->accel_adc_full_scale_v / p->accel_sensitivity_v_per_g * ATMD_STANDARD_GRAVITY;
  s.F_fs = p->actuator == ATMD_ACTUATOR_VCM ? p->Kf * p->amp_gain_a_per_v * p->dac_full_scale_v
                                            : p->ideal_force_n_per_v * p->dac_full_scale_v;
  s.Cx = s.A_fs / (ATMD_W0 * ATMD_W0 * s.F_fs);
  return s;
}

static int fail(atmd_units_error* err, const char* field, const char* message) {
  if (err) {
    err->field = field;
    err->message = message;
  }
  return -1;
}

/* The self-tuner's fields (hls/tuner.hpp's TunerConfig, in the core's
 * units): 0 while it is off, as the host packs them. Its range rules are
 * the core's (checked at COMMIT); refused here is only what does not fit a
 * register field. */
static int tuner_values(const atmd_physical_config* p, const atmd_scales* u,
                        atmd_core_values* out, atmd_units_error* err) {
  const double pi = 3.14159265358979323846;
  double bins;
  long n;
  int k;
  out->tuner_enable = p->tuner_enable ? 1.0 : 0.0;
  out->tuner_phase_rate = out->tuner_quarter_bin = out->tuner_inv_bin = 0.0;
  out->tuner_bins = out->tuner_periods = out->tuner_max_periods = 0.0;
  out->tuner_settle_periods = out->tuner_holdoff_samples = 0.0;
  out->tuner_step = out->tuner_noise_c2 = out->tuner_shrink_ratio = 0.0;
  out->tuner_max_step = out->tuner_max_s = 0.0;
  out->tuner_max_b = out->tuner_reflex_beta = out->tuner_growth = out->tuner_slew_step = 0.0;
  if (!p->tuner_enable) return 0;
  if (!(p->tuner_bin_hz > 0)) return fail(err, "tuner_bin_hz", "must be positive");
  if (!(p->window_hi_hz > 0)) return fail(err, "window_hi_hz", "must be positive");
  if (p->tuner_periods < 0 || p->tuner_periods > 65535)
    return fail(err, "tuner_periods", "0 to 65535 (the core takes 2 to 4096)");
  if (p->tuner_max_periods < 0 || p->tuner_max_periods > 65535)
    return fail(err, "tuner_max_periods", "0 to 65535 (the core takes at most 4096)");
  if (p->tuner_settle_periods < 0 || p->tuner_settle_periods > 65535)
    return fail(err, "tuner_settle_periods", "0 to 65535 (the core takes at most 1000)");
  /* The float tuner's bin count over the window (golden_model/controller/tuner.cpp). */
  bins = ceil((p->window_hi_hz - p->window_lo_hz) / p->tuner_bin_hz - 1e-9) + 1.0;
  if (bins < 2.0) bins = 2.0;
  if (!(bins <= 65535.0)) return fail(err, "tuner_bin_hz", "more bins than the field holds");
  /* The float arms the reflex once n Ts >= holdoff: the first such n. */
  if (!(p->tuner_reflex_holdoff_s >= 0) || p->tuner_reflex_holdoff_s / p->Ts > 4e9)
    return fail(err, "tuner_reflex_holdoff_s", "0 to 2^32 periods");
  n = (long)floor(p->tuner_reflex_holdoff_s / p->Ts) - 2;
  if (n < 0) n = 0;
  for (k = 0; k < 8 && (double)n * p->Ts < p->tuner_reflex_holdoff_s; ++k) ++n;
  out->tuner_phase_rate = p->Ts * 281474976710656.0; /* Ts 2^48 */
  out->tuner_quarter_bin = 0.25 * p->tuner_bin_hz;
  out->tuner_inv_bin = 1.0 / p->tuner_bin_hz;
  out->tuner_bins = bins;
  out->tuner_periods = p->tuner_periods;
  out->tuner_max_periods = p->tuner_max_periods;
  out->tuner_settle_periods = p->tuner_settle_periods;
  out->tuner_holdoff_samples = (double)n;
  out->tuner_step = p->tuner_step;
  out->tuner_noise_c2 = atmd_tuner_gate_c2(p->tuner_noise_sigmas, p->tuner_periods);
  if (!(p->tuner_shrink_sigmas >= 0 && p->tuner_shrink_sigmas <= p->tuner_noise_sigmas))
    return fail(err, "tuner_shrink_sigmas", "0 to tuner_noise_sigmas");
  out->tuner_shrink_ratio =
      atmd_tuner_shrink_ratio(p->tuner_shrink_sigmas, p->tuner_noise_sigmas, p->tuner_periods);
  out->tuner_max_step = p->tuner_max_step_rel * p->k2 * u->Cx;
  out->tuner_max_s = p->tuner_max_rel * p->k2 * u->Cx;
  out->tuner_max_b = p->tuner_max_rel * p->k2 / (2.0 * pi * p->window_hi_hz) * (ATMD_W0 * u->Cx);
  out->tuner_reflex_beta = p->tuner_reflex_beta_rel * p->guard_c2 * (ATMD_W0 * u->Cx);
  out->tuner_growth = p->tuner_growth;
  out->tuner_slew_step = p->tuner_slew_rel_per_s * p->k2 * p->Ts * u->Cx;
  return 0;
}

int atmd_core_values_from_physical(const atmd_physical_config* p, atmd_core_values* out,
                                   atmd_units_error* err) {
  /* Every double the conversion reads, so one NaN or infinity is named. */
  const struct {
    const char* name;
    double v;
  } finite[] = {{"Ts", p->Ts},
                {"accel_adc_full_scale_v", p->accel_adc_full_scale_v},
                {"accel_sensitivity_v_per_g", p->accel_sensitivity_v_per_g},
                {"accel_ac_corner_hz", p->accel_ac_corner_hz},
                {"ref_adc_full_scale_v", p->ref_adc_full_scale_v},
                {"dac_full_scale_v", p->dac_full_scale_v},
                {"output_latency_s", p->output_latency_s},
                {"ref_hysteresis_v", p->ref_hysteresis_v},
                {"ref_timeout_s", p->ref_timeout_s},
                {"f_valid_min_hz", p->f_valid_min_hz},
                {"f_valid_max_hz", p->f_valid_max_hz},
                {"k2", p->k2},
                {"fa_hz", p->fa_hz},
                {"beta_poly_center_hz", p->beta_poly_center_hz},
                {"Kf", p->Kf},
                {"coil_L", p->coil_L},
                {"coil_R", p->coil_R},
                {"amp_Kp", p->amp_Kp},
                {"amp_gain_a_per_v", p->amp_gain_a_per_v},
                {"ideal_force_n_per_v", p->ideal_force_n_per_v},
                {"force_limit_n", p->force_limit_n},
                {"hpf_hz", p->hpf_hz},
                {"lpf_lead", p->lpf_lead},
                {"lpf_lag", p->lpf_lag},
                {"lpf_fc_min_hz", p->lpf_fc_min_hz},
                {"lpf_fc_max_hz", p->lpf_fc_max_hz},
                {"window_lo_hz", p->window_lo_hz},
                {"window_hi_hz", p->window_hi_hz},
                {"window_edge_tol_hz", p->window_edge_tol_hz},
                {"window_hysteresis_hz", p->window_hysteresis_hz},
                {"ramp_time_s", p->ramp_time_s},
                {"guard_m1", p->guard_m1},
                {"guard_k1", p->guard_k1},
                {"guard_c1", p->guard_c1},
                {"guard_c2", p->guard_c2},
                {"guard_sigma", p->guard_sigma},
                {"i_limit_a", p->i_limit_a},
                {"sensor_stuck_s", p->sensor_stuck_s},
                {"sensor_hold_s", p->sensor_hold_s},
                {"tuner_step", p->tuner_step},
                {"tuner_bin_hz", p->tuner_bin_hz},
                {"tuner_max_step_rel", p->tuner_max_step_rel},
                {"tuner_max_rel", p->tuner_max_rel},
                {"tuner_slew_rel_per_s", p->tuner_slew_rel_per_s},
                {"tuner_noise_sigmas", p->tuner_noise_sigmas},
                {"tuner_shrink_sigmas", p->tuner_shrink_sigmas},
                {"tuner_growth", p->tuner_growth},
                {"tuner_reflex_beta_rel", p->tuner_reflex_beta_rel},
                {"tuner_reflex_holdoff_s", p->tuner_reflex_holdoff_s}};
  size_t k;
  int i;
  atmd_scales u;
  double RK, timeout, limit_den;
  long stuck, hold;
  if (!p || !out) return fail(err, "config", "a NULL pointer");
  for (k = 0; k < sizeof finite / sizeof finite[0]; ++k)
    if (!isfinite(finite[k].v)) return fail(err, finite[k].name, "not a finite number");
  if (p->beta_poly_terms < 1 || p->beta_poly_terms > ATMD_BETA_TERMS)
    return fail(err, "beta_poly", "1 to 4 terms");
  for (i = 0; i < p->beta_poly_terms; ++i)
    if (!isfinite(p->beta_poly[i])) return fail(err, "beta_poly", "not a finite number");
  /* The divisors: positive, or the quotients below are meaningless. */
  if (!(p->Ts > 0)) return fail(err, "Ts", "must be positive");
  if (!(p->accel_sensitivity_v_per_g > 0))
    return fail(err, "accel_sensitivity_v_per_g", "must be positive");
  if (!(p->ref_adc_full_scale_v > 0)) return fail(err, "ref_adc_full_scale_v", "must be positive");
  if (!(p->f_valid_min_hz > 0)) return fail(err, "f_valid_min_hz", "must be positive");
  if (!(p->f_valid_max_hz > 0)) return fail(err, "f_valid_max_hz", "must be positive");
  if (!(p->fa_hz > 0)) return fail(err, "fa_hz", "must be positive");
  if (!(p->ramp_time_s >= 0)) return fail(err, "ramp_time_s", "must not be negative");
  RK = p->coil_R + p->amp_Kp;
  if (!(RK > 0)) return fail(err, "coil_R", "coil_R + amp_Kp must be positive");
  u = atmd_scales_of(p);
  if (!(u.F_fs > 0) || !isfinite(u.Cx) || !(u.Cx > 0))
    return fail(err, p->actuator == ATMD_ACTUATOR_VCM ? "Kf" : "ideal_force_n_per_v",
                "the force at DAC full scale must be positive");
  limit_den = p->actuator == ATMD_ACTUATOR_VCM ? p->amp_gain_a_per_v * p->dac_full_scale_v
                                               : p->ideal_force_n_per_v * p->dac_full_scale_v;
  if (p->ref_prefilter_shift < 0 || p->ref_prefilter_shift > 15)
    return fail(err, "ref_prefilter_shift", "0 to 15 (the core takes at most 12)");
  if (p->period_average < 0 || p->period_average > 255)
    return fail(err, "period_average", "0 to 255 (the core takes 1 to 8)");
  timeout = round(p->ref_timeout_s / p->Ts);
  if (!(timeout >= 0) || timeout > ATMD_TIMEOUT_MAX_PERIODS)
    return fail(err, "ref_timeout_s", "at most 32767 periods");
  stuck = atmd_periods_of(p->sensor_stuck_s, p->Ts);
  hold = atmd_periods_of(p->sensor_hold_s, p->Ts);
  if (stuck < 0 || stuck > 65535) return fail(err, "sensor_stuck_s", "0 to 65535 periods");
  if (hold < 0 || hold > 65535) return fail(err, "sensor_hold_s", "0 to 65535 periods");

  out->enable = p->enable ? 1.0 : 0.0;
  out->position_feedback = p->feedback == ATMD_FEEDBACK_POSITION;
  out->relative = p->measurement == ATMD_MEASUREMENT_RELATIVE;
  out->vcm = p->actuator == ATMD_ACTUATOR_VCM;
  out->chain_compensation = p->chain_compensation ? 1.0 : 0.0;
  out->theta0 = ATMD_W0 * p->Ts;
  out->fs_hz = 1.0 / p->Ts;
  out->theta_lat = ATMD_W0 * p->output_latency_s;
  out->wac_n = p->accel_ac_corner_hz / 50.0;
  out->ref_hysteresis = p->ref_hysteresis_v / p->ref_adc_full_scale_v;
  out->ref_prefilter_shift = p->ref_prefilter_shift;
  out->period_average = p->period_average;
  out->timeout_samples = timeout;
  out->period_min = 1.0 / (p->f_valid_max_hz * p->Ts);
  out->period_max = fmin(1.0 / (p->f_valid_min_hz * p->Ts), 32767.0);
  out->fa_hz = p->fa_hz;
  out->k2_n = p->k2 * u.Cx;
  out->m2_n = atmd_absorber_mass(p->k2, p->fa_hz) * ATMD_W0 * ATMD_W0 * u.Cx;
  out->fa_inv2 = 1.0 / (p->fa_hz * p->fa_hz);
  {
    double* b[ATMD_BETA_TERMS];
    b[0] = &out->beta_poly0;
    b[1] = &out->beta_poly1;
    b[2] = &out->beta_poly2;
    b[3] = &out->beta_poly3;
    for (i = 0; i < ATMD_BETA_TERMS; ++i)
      *b[i] = i < p->beta_poly_terms ? p->beta_poly[i] * ATMD_W0 * u.Cx : 0.0;
  }
  out->beta_center = p->beta_poly_center_hz;
  out->amp_dc = p->amp_Kp / RK;
  out->tau_n = ATMD_W0 * p->coil_L / RK;
  out->bemf_n = ATMD_W0 * p->Kf * p->Kf / RK * u.Cx;
  out->hpf_x = 2.0 * 3.14159265358979323846 * p->hpf_hz * p->Ts;
  out->lpf_lead_n = atmd_lowpass_lead(p->lpf_lead, p->accel_ac_corner_hz, p->hpf_hz) / 50.0;
  out->lpf_lag_n =
      atmd_lowpass_lag(p->lpf_lag, p->output_latency_s, atmd_amp_tau_s(p), p->Ts) * 50.0;
  out->lpf_k_min = tan(3.14159265358979323846 * p->lpf_fc_min_hz * p->Ts);
  out->lpf_k_max = tan(3.14159265358979323846 * p->lpf_fc_max_hz * p->Ts);
  out->window_lo = p->window_lo_hz;
  out->window_hi = p->window_hi_hz;
  out->window_edge_tol = p->window_edge_tol_hz;
  out->window_hysteresis = p->window_hysteresis_hz;
  out->ramp_step = p->ramp_time_s > 0 ? p->Ts / p->ramp_time_s : 1.0;
  out->m1_n = p->guard_m1 * ATMD_W0 * ATMD_W0 * u.Cx;
  out->c1_n = p->guard_c1 * ATMD_W0 * u.Cx;
  out->k1_n = p->guard_k1 * u.Cx;
  out->c2_n = p->guard_c2 * ATMD_W0 * u.Cx;
  out->sigma_n = p->guard_sigma / ATMD_W0;
  out->limit = (p->actuator == ATMD_ACTUATOR_VCM ? p->i_limit_a : p->force_limit_n) / limit_den;
  out->sensor_stuck_periods = (double)stuck;
  out->sensor_hold_periods = (double)hold;
  return tuner_values(p, &u, out, err);
}
