// SPDX-License-Identifier: Apache-2.0
#include "identification/absorber_identification.hpp"

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <sstream>

#include "identification/damping_fit.hpp"
#include "identification/polyfit.hpp"
#include "io/errors.hpp"

namespace atmd {
namespace {

constexpr double kPi = std::numbers::pi;

struct Sweep {
  std::vector<double> f, mag, phase;  // T = a2/a1 as measured
};

// The bench sweep of the absorber with `dm` added: the true T with the
// plant's frequency-dependent damping, times the measurement's noise.
Sweep measure_sweep(const RigParams& truth, double dm, const AddedMassExperiment& e,
                    std::mt19937_64& rng) {
  std::normal_distribution<double> mag_noise(0.0, e.magnitude_noise_rel);
  std::normal_distribution<double> phase_noise(0.0, e.phase_noise_rad);
  Sweep s;
  const long n = std::lround((e.sweep_hi_hz - e.sweep_lo_hz) / e.sweep_step_hz);
  for (long i = 0; i <= n; ++i) {
    const double f = e.sweep_lo_hz + static_cast<double>(i) * e.sweep_step_hz;
    const std::complex<double> t =
        absorber_transmissibility(truth.k2, truth.m2 + dm, truth.c2_at(f), f) *
        (1.0 + mag_noise(rng)) * std::polar(1.0, phase_noise(rng));
    s.f.push_back(f);
    s.mag.push_back(std::abs(t));
    s.phase.push_back(std::arg(t));
  }
  return s;
}

// Phase of the relative response T - 1, continuous from ~0 below resonance
// to ~-pi above (a noisy point near -pi must not wrap to +pi).
double relative_phase(const Sweep& s, size_t i) {
  const double p = std::arg(std::polar(s.mag[i], s.phase[i]) - 1.0);
  return p > kPi / 2 ? p - 2.0 * kPi : p;
}

// Where the relative phase crosses -pi/2: a least-squares line through the
// four steps around the first crossing (symmetric about it, so the arctan's
// curvature, odd about the resonance, adds almost no bias).
double quadrature_hz(const Sweep& s, double dm) {
  for (size_t i = 1; i + 2 < s.f.size(); ++i) {
    if (relative_phase(s, i) > -kPi / 2 && relative_phase(s, i + 1) <= -kPi / 2) {
      double mf = 0, mp = 0;
      for (size_t j = i - 1; j <= i + 2; ++j) mf += s.f[j] / 4, mp += relative_phase(s, j) / 4;
      double sff = 0, sfp = 0;
      for (size_t j = i - 1; j <= i + 2; ++j) {
        sff += (s.f[j] - mf) * (s.f[j] - mf);
        sfp += (s.f[j] - mf) * (relative_phase(s, j) - mp);
      }
      return mf + (-kPi / 2 - mp) * sff / sfp;
    }
  }
  std::ostringstream msg;
  msg << "identify_absorber: the sweep with " << dm << " kg added never passes through "
      << "quadrature (resonance outside the sweep?)";
  throw InputError(msg.str());
}

void validate(const AddedMassExperiment& e) {
  if (!(e.sweep_lo_hz > 0.0) || !(e.sweep_hi_hz > e.sweep_lo_hz) || !(e.sweep_step_hz > 0.0) ||
      (e.sweep_hi_hz - e.sweep_lo_hz) / e.sweep_step_hz < 4.0)
    throw InputError("identify_absorber: the sweep needs 0 < lo < hi and at least 4 steps");
  if (!(e.magnitude_noise_rel >= 0.0) || !(e.phase_noise_rad >= 0.0) ||
      !(e.fit_half_width_hz > 0.0))
    throw InputError("identify_absorber: noise levels must be >= 0 and the fit width > 0");
}

}  // namespace

AbsorberIdentification identify_absorber(const RigParams& truth, const AddedMassExperiment& e,
                                         double c2_ref_hz) {
  validate(e);
  std::mt19937_64 rng(e.seed);
  AbsorberIdentification id;
  id.c2_ref_hz = c2_ref_hz;
  id.added_mass_kg = e.added_mass_kg;
  std::vector<Sweep> sweeps;
  for (double dm : e.added_mass_kg) {
    sweeps.push_back(measure_sweep(truth, dm, e, rng));
    id.resonance_hz.push_back(quadrature_hz(sweeps.back(), dm));
  }
  id.spring = identify_spring(id.added_mass_kg, id.resonance_hz);
  id.k2 = id.spring.stiffness;
  id.m2 = id.spring.dynamic_mass;
  id.fa_hz = std::sqrt(id.k2 / id.m2) / (2.0 * kPi);

  // Fig. 13 on each sweep near its resonance, with the identified k2 and
  // mass: c2 at f_i. The eddy-current damping grows with frequency, so a
  // line through the nine points (35.6..50 Hz) gives eq. 9's two terms.
  for (size_t i = 0; i < sweeps.size(); ++i) {
    Sweep near;
    for (size_t j = 0; j < sweeps[i].f.size(); ++j) {
      if (std::abs(sweeps[i].f[j] - id.resonance_hz[i]) > e.fit_half_width_hz) continue;
      near.f.push_back(sweeps[i].f[j]);
      near.mag.push_back(sweeps[i].mag[j]);
      near.phase.push_back(sweeps[i].phase[j]);
    }
    id.damping_ns_per_m.push_back(
        fit_damping(id.k2, id.m2 + id.added_mass_kg[i], near.f, near.mag, near.phase).damping);
  }
  const PolyFit line = polyfit(id.resonance_hz, id.damping_ns_per_m, 1, c2_ref_hz);
  id.c2_ref = line.coefficients(0);
  id.c2_slope = line.coefficients(1);
  return id;
}

ControllerConfig identified_controller(ControllerConfig design, const AbsorberIdentification& id) {
  design.k2 = id.k2;
  design.fa_hz = id.fa_hz;
  design.beta_poly = {-id.c2_ref, -id.c2_slope};
  design.beta_poly_center_hz = id.c2_ref_hz;
  design.guard_c2 = id.c2_ref;
  return design;
}

ControllerConfig identified_controller(const ControllerConfig& design, const RigParams& truth,
                                       const AddedMassExperiment& experiment) {
  return identified_controller(design,
                               identify_absorber(truth, experiment, design.beta_poly_center_hz));
}

}  // namespace atmd
