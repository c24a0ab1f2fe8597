// SPDX-License-Identifier: Apache-2.0
#pragma once
// Every signal's fixed-point format in the HLS core, in one place (C++14).
//
// Units: accelerations and the reference in ADC full-scale units (FS, the
// 24-bit code / 2^23); integrator outputs v' = v w0, x' = x w0^2 in the same
// FS units (w0 = 2 pi 50 rad/s keeps them ~1 around 50 Hz); the command in DAC
// full-scale units (code / 2^15). The host folds every physical constant into
// these units when it writes the registers (host/pack_config.cpp).
//
// Rounding: AP_RND (round half up: add half an LSB, truncate) wherever a wider
// exact result is narrowed; overflow: AP_SAT everywhere a value can overflow,
// never wrap. Arithmetic between types is exact; each assignment is the one
// rounding point.
#include "fixed/ap_types.hpp"

namespace atmd_hls {

// A traits struct of typedefs (hls4ml style): the core is a template on it,
// so the word-length study instantiates narrower variants of the same code.
struct DefaultFormats {
  // ADC codes as FS values, Q1.23, exactly the 24-bit code. No rounding.
  typedef ap_fixed<24, 1> adc_t;
  // Low-pass coefficients b0..a2, Q2.38, range (-2, 2): a1 ~ -1.9, a2 ~ 0.9,
  // b0 ~ 1e-3 keeps 29 significant bits (2e-9 relative).
  typedef ap_fixed<40, 2, AP_RND, AP_SAT> lpf_coef_t;
  // Low-pass output a_f, Q4.44, +-8 FS: a Butterworth overshoots a full-scale
  // step by 4 %, so 4 integer bits is 3 bits of margin; 44 fraction bits keep
  // the DF1 rounding noise (gain ~150 at the poles) 1e-11 FS below the input.
  typedef ap_fixed<48, 4, AP_RND, AP_SAT> lpf_state_t;
  // Integrator pole p = exp(-2 pi f_hp Ts) ~ 0.99969 and gain w0 Ts ~ 0.0063,
  // Q1.47: p's error 7e-15 moves the 2.5 Hz corner by 2e-8 Hz.
  typedef ap_fixed<48, 1, AP_RND, AP_SAT> pole_t;
  // Integrator states v', x', Q10.46, +-512 FS: each leaky stage has DC gain
  // w0 Ts / (1 - p) = 20, so two stages take a full-scale 2.5 Hz input to
  // ~200 FS; 46 fraction bits make the rounding noise (gain 1 / (1 - p^2)
  // ~ 1600) negligible (~1e-12 FS): the result is not limited by rounding.
  typedef ap_fixed<56, 10, AP_RND, AP_SAT> integ_t;
  // Realized gains G_x, G_v, G_a, Q8.40, +-128: the rig needs ~8 (45 Hz),
  // the engine ~1; 40 fraction bits is 1e-12 absolute.
  typedef ap_fixed<48, 8, AP_RND, AP_SAT> gain_t;
  // Command in DAC FS, Q8.40, +-128 before the limit: the feedback sum.
  typedef ap_fixed<48, 8, AP_RND, AP_SAT> force_t;
  // Window ramp 0..1, UQ1.31 (steps of Ts / ramp_time ~ 2e-4).
  typedef ap_ufixed<32, 1, AP_RND, AP_SAT> ramp_t;
  // Period in samples, Q16.32: up to 32767 samples (0.65 s, below 1.5 Hz),
  // 2.3e-10 samples resolution for the interpolated crossings.
  typedef ap_fixed<48, 16, AP_RND, AP_SAT> period_t;
  // Frequency in Hz, Q8.32, +-128 Hz, 2.3e-10 Hz resolution.
  typedef ap_fixed<40, 8, AP_RND, AP_SAT> freq_t;
  // The coefficient engine's one format, Q20.44: +-524288 covers reciprocals
  // of squared magnitudes down to 2e-6 (the low-pass denominator at fe);
  // 44 fraction bits resolve 6e-14. One format keeps the RTL engine a single
  // multiplier and adder over one register file.
  typedef ap_fixed<64, 20, AP_RND, AP_SAT> slow_t;
};

}  // namespace atmd_hls
