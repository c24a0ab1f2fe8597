/* SPDX-License-Identifier: Apache-2.0 */
/* The one conversion from a controller configuration in physical units to the
 * core's own units (C99, no heap, no OS). The host's packing code
 * (host/pack_config.hpp), the float controller's derived values (low-pass
 * rule, sensor-monitor periods) and this driver all call it, so a register
 * image written from a processor is the one the testbenches check.
 *
 * Units of the core (its registers hold these, quantized per field):
 *   w0 = 2 pi 50 rad/s,  A_fs = accelerometer ADC full scale [m/s^2],
 *   F_fs = force at DAC full scale [N],  Cx = A_fs / (w0^2 F_fs);
 * a stiffness k [N/m] is stored as k Cx, a mass m [kg] as m w0^2 Cx, a
 * damping c [Ns/m] as c w0 Cx (so the gains come out in DAC full scale per
 * ADC full scale of acceleration). */
#ifndef ATMD_UNITS_H
#define ATMD_UNITS_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define ATMD_W0 (2.0 * 3.14159265358979323846 * 50.0) /* normalizing frequency [rad/s] */
#define ATMD_STANDARD_GRAVITY 9.80665                 /* [m/s^2 per g] */
#define ATMD_BETA_TERMS 4                             /* eq. 9 polynomial terms the core has */
#define ATMD_TIMEOUT_MAX_PERIODS 32767                /* the reference timeout's format */

typedef enum { ATMD_FEEDBACK_POSITION = 0, ATMD_FEEDBACK_ACCELERATION = 1 } atmd_feedback;
typedef enum { ATMD_MEASUREMENT_RELATIVE = 0, ATMD_MEASUREMENT_ABSOLUTE = 1 } atmd_measurement;
typedef enum { ATMD_ACTUATOR_VCM = 0, ATMD_ACTUATOR_IDEAL_FORCE = 1 } atmd_actuator;

/* A configuration in physical units: the keys and meanings of the
 * `rig_controller` section of the project's configuration file
 * (golden_model/config/default.jsonc), the ones the core uses. */
typedef struct {
  int enable; /* 0: output ramped down and held off */
  double Ts;  /* control period [s] */
  /* FPGA boundary */
  double accel_adc_full_scale_v;    /* +-V at the accelerometer ADC's full scale */
  double accel_sensitivity_v_per_g; /* [V/g] */
  double accel_ac_corner_hz;        /* analog AC coupling of the sensors (0: DC) */
  double ref_adc_full_scale_v;
  double dac_full_scale_v;
  double output_latency_s; /* strobe to DAC output */
  /* Period measurement */
  double ref_hysteresis_v;
  int ref_prefilter_shift; /* 0..12 */
  int period_average;      /* 1..8 */
  double ref_timeout_s;
  double f_valid_min_hz, f_valid_max_hz;
  /* Absorber design */
  atmd_feedback feedback;
  atmd_measurement measurement;
  double k2;                         /* identified absorber stiffness [N/m] */
  double fa_hz;                      /* identified passive tuning sqrt(k2/m2)/2pi [Hz] */
  double beta_poly[ATMD_BETA_TERMS]; /* eq. 9: beta = sum b_i (fe - center)^i [Ns/m] */
  int beta_poly_terms;               /* 1..4 used, the rest ignored */
  double beta_poly_center_hz;
  /* Actuator chain */
  atmd_actuator actuator;
  double Kf, coil_L, coil_R, amp_Kp; /* [N/A], [H], [Ohm], [V/A] */
  double amp_gain_a_per_v;           /* current amplifier [A/V] */
  double ideal_force_n_per_v;        /* ideal force actuator [N/V] */
  double force_limit_n;              /* ideal force actuator's limit [N] */
  int chain_compensation;            /* 1: gains corrected for the chain */
  /* Filters */
  double hpf_hz;
  double lpf_lead, lpf_lag; /* low-pass rule; negative: derived from the chain */
  double lpf_fc_min_hz, lpf_fc_max_hz;
  /* Control window */
  double window_lo_hz, window_hi_hz, window_edge_tol_hz, window_hysteresis_hz;
  double ramp_time_s; /* 0: no ramp */
  /* Stability guard (the table's and the absorber's nominal values) */
  double guard_m1, guard_k1, guard_c1, guard_c2, guard_sigma;
  double i_limit_a; /* VCM current limit [A] */
  /* Sensor monitor */
  double sensor_stuck_s, sensor_hold_s;
  /* Self-tuner (off: its register fields are written 0) */
  int tuner_enable;
  double tuner_step;            /* fraction of the measured error removed per update, (0, 1] */
  double tuner_bin_hz;          /* correction table spacing over the window [Hz] */
  int tuner_periods;            /* shortest lock-in [excitation periods] */
  int tuner_max_periods;        /* longest lock-in [periods] */
  int tuner_settle_periods;     /* wait after an update or a freeze [periods] */
  double tuner_max_step_rel;    /* one update moves the correction by <= this * k2 */
  double tuner_max_rel;         /* |correction| <= this * k2 (beta: over we at window_hi) */
  double tuner_slew_rel_per_s;  /* the correction in force moves by <= this * k2 per second */
  double tuner_noise_sigmas;    /* noise gate [standard deviations] */
  double tuner_shrink_sigmas;   /* a passing step shrinks by 1 - (this sigma / |E|)^2 */
  double tuner_growth;          /* absorber power growth per block taken as instability */
  double tuner_reflex_beta_rel; /* damping a growth reflex adds [* guard_c2] */
  double tuner_reflex_holdoff_s; /* reflex armed this long after engaging [s] */
} atmd_physical_config;

/* The configuration in the core's units, before quantization: one member per
 * register field, named as the field (the register map's table, generated
 * into atmd_config_fields.h). Flags are 0 or 1, counts whole numbers. */
typedef struct {
  double enable, position_feedback, relative, vcm, chain_compensation;
  double theta0, fs_hz, theta_lat, wac_n;
  double ref_hysteresis, period_average, timeout_samples, period_min, period_max;
  double fa_hz, k2_n, m2_n, fa_inv2;
  double beta_poly0, beta_poly1, beta_poly2, beta_poly3, beta_center;
  double amp_dc, tau_n, bemf_n;
  double hpf_x, lpf_lead_n, lpf_lag_n, lpf_k_min, lpf_k_max;
  double window_lo, window_hi, window_edge_tol, window_hysteresis, ramp_step;
  double m1_n, c1_n, k1_n, c2_n, sigma_n;
  double limit;
  double ref_prefilter_shift, sensor_stuck_periods, sensor_hold_periods;
  double tuner_enable, tuner_phase_rate, tuner_quarter_bin, tuner_inv_bin;
  double tuner_bins, tuner_periods, tuner_max_periods, tuner_settle_periods, tuner_holdoff_samples;
  double tuner_step, tuner_noise_c2, tuner_max_step, tuner_max_s, tuner_max_b, tuner_reflex_beta;
  double tuner_growth, tuner_slew_step, tuner_shrink_ratio;
} atmd_core_values;

typedef struct {
  double A_fs; /* accelerometer ADC full scale [m/s^2] */
  double F_fs; /* force at DAC full scale [N] */
  double Cx;   /* A_fs / (w0^2 F_fs) */
} atmd_scales;

/* Why a conversion failed: the physical key and a sentence. */
typedef struct {
  const char* field;
  const char* message;
} atmd_units_error;

/* The low-pass rule's lead [Hz] and lag [1/Hz] (u = lead / fe - lag fe): the
 * configured value, or when negative the one derived from the chain (the
 * sensors' AC corner and the two high-passes; the output latency and the
 * current loop's time constant amp_tau_s, less half a period). */
double atmd_lowpass_lead(double lpf_lead, double accel_ac_corner_hz, double hpf_hz);
double atmd_lowpass_lag(double lpf_lag, double output_latency_s, double amp_tau_s, double Ts);
/* The current loop's time constant L / (R + Kp) for a VCM, 0 otherwise. */
double atmd_amp_tau_s(const atmd_physical_config* p);
/* A duration in whole periods, rounded to nearest. */
long atmd_periods_of(double seconds, double Ts);
/* The self-tuner's noise gate, c_m^2 for a lock-in of `periods` periods
 * (its shortest, the one most looks have): a look's error passes when
 * |mean|^2 > c_m^2 var(mean), both from the look's own periods. With the
 * variance estimated from m periods, |mean|^2 / var(mean) of noise alone is
 * F(2, 2(m - 1)) distributed, not exponential: c_m^2 = (m - 1) (exp(c^2 /
 * (m - 1)) - 1) keeps P(noise alone passes) = exp(-c^2) (c = sigmas; 9.02
 * for c = 2.5 at 10 periods, where c^2 = 6.25 would pass 0.87 %, not 0.19 %).
 * Capped at 2^19 - 1, the register field's range. */
double atmd_tuner_gate_c2(double sigmas, int periods);
/* A look that passes the gate moves the gains by a step shrunk by
 * 1 - s^2 var(mean) / |mean|^2 (s = shrink_sigmas, a plain count of sigmas:
 * the gate's c_m^2 would keep the step small long after the error stands
 * clear of its noise). As the core computes it, 1 - r c_m^2 q with q =
 * var / |mean|^2 from the gate test: r = s^2 / c_m^2, at most 1 (1 for
 * c_m = 0). */
double atmd_tuner_shrink_ratio(double shrink_sigmas, double sigmas, int periods);
/* The absorber mass the design implies, k2 / (2 pi fa)^2 [kg]. */
double atmd_absorber_mass(double k2, double fa_hz);

atmd_scales atmd_scales_of(const atmd_physical_config* p);

/* 0 and *out filled, or -1 and *err (if not NULL) naming the key: a value
 * that is not finite, a divisor that is not positive, a count out of its
 * register's range. The core's own range rules (checked at COMMIT) are not
 * repeated here; the driver reports the core's verdict. */
int atmd_core_values_from_physical(const atmd_physical_config* p, atmd_core_values* out,
                                   atmd_units_error* err);

#ifdef __cplusplus
}
#endif

#endif /* ATMD_UNITS_H */
