// SPDX-License-Identifier: Apache-2.0
#pragma once
// Damping reverse fit (paper Figs. 5 and 13): find the absorber damping c so
// that the model transmissibility of the absorber relative to its base,
//   T(jw) = (k + j*w*c) / (k - m*w^2 + j*w*c),
// matches a measured one. The paper fits by eye; we fit by least squares.
#include <complex>
#include <optional>
#include <span>

namespace atmd {

// Model transmissibility T(j*2*pi*f), exp(+jwt) convention: the phase falls
// from 0 through about -pi/2 at resonance towards -pi for light damping.
std::complex<double> absorber_transmissibility(double stiffness, double mass, double damping,
                                               double frequency_hz);

struct DampingFit {
  double damping;                 // c [Ns/m], >= 0
  double stiffness;               // k [N/m] (the given one, or the fitted one)
  double residual_rms_db;         // RMS of 20*log10|T_model| - 20*log10|T_meas| [dB]
  double residual_rms_phase_rad;  // RMS of the wrapped phase error, 0 if no phase given
  int evaluations;                // cost-function evaluations
};

// Measured data: frequency [Hz], |T| (linear ratio, not dB) and optionally
// arg T [rad] (empty span: magnitude only).
//
// Cost: sum of squared errors of 20*log10|T| (plus, with phase, the phase
// error in the same units, 20/ln(10) dB per radian, i.e. the error of the
// complex log ln T). Why log: measured magnitude errors are multiplicative
// (sensor gain, 2 % noise), which the log makes additive and uniform, and the
// resonance peak (|T| ~ 20) would otherwise outweigh the flanks (|T| ~ 1)
// that fix the shape. c is found by a log-spaced scan from 0 to 10 times
// critical damping followed by Brent's method on the best bracket, so c >= 0
// holds exactly. Throws InputError on invalid inputs.
DampingFit fit_damping(double stiffness, double mass, std::span<const double> frequency_hz,
                       std::span<const double> magnitude, std::span<const double> phase_rad = {});

// Fits c and k together when only the mass is known: for each trial k the best
// c is found as above (a profile over k), and k is found by Nelder–Mead in
// units of its initial guess. Default guess: k = m*(2*pi*f_peak)^2 with f_peak
// the measured magnitude peak refined by a parabola through its neighbours in dB.
// Needs at least 3 points. Throws InputError on invalid inputs.
DampingFit fit_damping_and_stiffness(double mass, std::span<const double> frequency_hz,
                                     std::span<const double> magnitude,
                                     std::span<const double> phase_rad = {},
                                     std::optional<double> stiffness_guess = std::nullopt);

}  // namespace atmd
