// SPDX-License-Identifier: Apache-2.0
#include "identification/damping_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <vector>

#include "identification/brent_minimize.hpp"
#include "identification/nelder_mead.hpp"
#include "io/errors.hpp"

namespace atmd {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
const double kDbPerNeper = 20.0 / std::log(10.0);

void require_positive(const char* where, const char* what, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    std::ostringstream msg;
    msg << where << ": " << what << " is " << value << "; it must be finite and > 0";
    throw InputError(msg.str());
  }
}

void validate_data(const char* where, std::span<const double> f, std::span<const double> mag,
                   std::span<const double> phase, size_t min_points) {
  if (f.size() < min_points) {
    std::ostringstream msg;
    msg << where << ": " << f.size() << " measurement points given, at least " << min_points
        << " needed";
    throw InputError(msg.str());
  }
  if (mag.size() != f.size() || (!phase.empty() && phase.size() != f.size())) {
    std::ostringstream msg;
    msg << where << ": " << f.size() << " frequencies but " << mag.size() << " magnitudes and "
        << phase.size() << " phases (phases may also be omitted)";
    throw InputError(msg.str());
  }
  for (size_t i = 0; i < f.size(); ++i) {
    if (!std::isfinite(f[i]) || f[i] <= 0.0) {
      std::ostringstream msg;
      msg << where << ": frequency #" << i << " is " << f[i] << " Hz; it must be finite and > 0";
      throw InputError(msg.str());
    }
    // Zero magnitude has no log; it is not a measurable transmissibility anyway.
    if (!std::isfinite(mag[i]) || mag[i] <= 0.0) {
      std::ostringstream msg;
      msg << where << ": magnitude #" << i << " is " << mag[i]
          << "; it must be a finite linear ratio > 0 (not dB)";
      throw InputError(msg.str());
    }
    if (!phase.empty() && !std::isfinite(phase[i])) {
      std::ostringstream msg;
      msg << where << ": phase #" << i << " is not finite";
      throw InputError(msg.str());
    }
  }
}

// Least-squares cost in dB^2 and the evaluation count, shared by both fits.
class Cost {
 public:
  Cost(double mass, std::span<const double> f, std::span<const double> mag,
       std::span<const double> phase)
      : mass_(mass), f_(f), phase_(phase), log_mag_(f.size()) {
    for (size_t i = 0; i < f.size(); ++i) log_mag_[i] = std::log(mag[i]);
  }

  double operator()(double k, double c) {
    ++evaluations_;
    double sum = 0.0;
    for (size_t i = 0; i < f_.size(); ++i) {
      const std::complex<double> t = absorber_transmissibility(k, mass_, c, f_[i]);
      const double r_mag = kDbPerNeper * (std::log(std::abs(t)) - log_mag_[i]);
      sum += r_mag * r_mag;
      if (!phase_.empty()) {
        // Wrap to (-pi, pi]: a measured phase may be reported modulo 2*pi.
        const double r_ph = kDbPerNeper * std::remainder(std::arg(t) - phase_[i], kTwoPi);
        sum += r_ph * r_ph;
      }
    }
    return sum;
  }

  DampingFit report(double k, double c) const {
    double s_mag = 0.0;
    double s_ph = 0.0;
    for (size_t i = 0; i < f_.size(); ++i) {
      const std::complex<double> t = absorber_transmissibility(k, mass_, c, f_[i]);
      const double r_mag = kDbPerNeper * (std::log(std::abs(t)) - log_mag_[i]);
      s_mag += r_mag * r_mag;
      if (!phase_.empty()) {
        const double r_ph = std::remainder(std::arg(t) - phase_[i], kTwoPi);
        s_ph += r_ph * r_ph;
      }
    }
    const double n = static_cast<double>(f_.size());
    return DampingFit{c, k, std::sqrt(s_mag / n), phase_.empty() ? 0.0 : std::sqrt(s_ph / n),
                      evaluations_};
  }

 private:
  double mass_;
  std::span<const double> f_;
  std::span<const double> phase_;
  std::vector<double> log_mag_;
  int evaluations_ = 0;
};

// Best c >= 0 for a fixed k. The cost can be far from convex in c over decades,
// so a coarse log scan (0 and 1e-6..10 times critical damping, 4 per decade)
// brackets the minimum before Brent refines it.
double best_damping(Cost& cost, double k, double mass, double* best_value) {
  const double c_crit = 2.0 * std::sqrt(k * mass);
  std::vector<double> grid{0.0};
  for (int e = -24; e <= 4; ++e) grid.push_back(c_crit * std::pow(10.0, e / 4.0));
  std::vector<double> values(grid.size());
  size_t best = 0;
  for (size_t i = 0; i < grid.size(); ++i) {
    values[i] = cost(k, grid[i]);
    if (std::isnan(values[i])) values[i] = std::numeric_limits<double>::infinity();
    if (values[i] < values[best]) best = i;
  }
  const double lo = grid[best == 0 ? 0 : best - 1];
  const double hi = grid[std::min(best + 1, grid.size() - 1)];
  double c = grid[best];
  double value = values[best];
  if (lo < hi) {
    const BrentResult r = brent_minimize([&](double cc) { return cost(k, cc); }, lo, hi,
                                         BrentOptions{1e-10 * c_crit, 500});
    if (r.fval < value) {
      c = r.x;
      value = r.fval;
    }
  }
  if (best_value != nullptr) *best_value = value;
  return c;
}

// Peak of the measured magnitude, refined by a parabola in dB through the
// largest sample and its neighbours (frequency-sorted order is not assumed).
double peak_frequency(std::span<const double> f, std::span<const double> mag) {
  std::vector<size_t> order(f.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return f[a] < f[b]; });
  size_t j = 0;
  for (size_t i = 1; i < order.size(); ++i) {
    if (mag[order[i]] > mag[order[j]]) j = i;
  }
  if (j == 0 || j + 1 == order.size()) return f[order[j]];
  const double x0 = f[order[j - 1]], x1 = f[order[j]], x2 = f[order[j + 1]];
  const double y0 = std::log(mag[order[j - 1]]), y1 = std::log(mag[order[j]]),
               y2 = std::log(mag[order[j + 1]]);
  // Vertex of the parabola through three points (unequal spacing allowed).
  const double d0 = (y1 - y0) / (x1 - x0);
  const double d1 = (y2 - y1) / (x2 - x1);
  const double curvature = (d1 - d0) / (x2 - x0);
  if (!(curvature < 0.0)) return x1;
  const double vertex = 0.5 * (x0 + x1) - d0 / (2.0 * curvature);
  return std::clamp(vertex, x0, x2);
}

}  // namespace

std::complex<double> absorber_transmissibility(double stiffness, double mass, double damping,
                                               double frequency_hz) {
  const double w = kTwoPi * frequency_hz;
  const std::complex<double> num(stiffness, w * damping);
  const std::complex<double> den(stiffness - mass * w * w, w * damping);
  return num / den;
}

DampingFit fit_damping(double stiffness, double mass, std::span<const double> frequency_hz,
                       std::span<const double> magnitude, std::span<const double> phase_rad) {
  require_positive("fit_damping", "stiffness", stiffness);
  require_positive("fit_damping", "mass", mass);
  validate_data("fit_damping", frequency_hz, magnitude, phase_rad, 1);
  Cost cost(mass, frequency_hz, magnitude, phase_rad);
  const double c = best_damping(cost, stiffness, mass, nullptr);
  return cost.report(stiffness, c);
}

DampingFit fit_damping_and_stiffness(double mass, std::span<const double> frequency_hz,
                                     std::span<const double> magnitude,
                                     std::span<const double> phase_rad,
                                     std::optional<double> stiffness_guess) {
  require_positive("fit_damping_and_stiffness", "mass", mass);
  // Two parameters from the shape of a peak: fewer than 3 points cannot show one.
  validate_data("fit_damping_and_stiffness", frequency_hz, magnitude, phase_rad, 3);
  double k0 = 0.0;
  if (stiffness_guess) {
    require_positive("fit_damping_and_stiffness", "stiffness guess", *stiffness_guess);
    k0 = *stiffness_guess;
  } else {
    const double wp = kTwoPi * peak_frequency(frequency_hz, magnitude);
    k0 = mass * wp * wp;
  }
  Cost cost(mass, frequency_hz, magnitude, phase_rad);
  auto profile = [&](const Eigen::VectorXd& p) {
    const double k = p(0) * k0;
    if (!(k > 0.0)) return std::numeric_limits<double>::infinity();
    double value = 0.0;
    best_damping(cost, k, mass, &value);
    return value;
  };
  // Unit of the guess: a relative tolerance of 1e-10 on k; the profile is in dB^2.
  const NelderMeadResult nm = nelder_mead(profile, Eigen::VectorXd::Constant(1, 1.0),
                                          NelderMeadOptions{1e-12, 1e-10, 2000, 4000});
  const double k = nm.x(0) * k0;
  const double c = best_damping(cost, k, mass, nullptr);
  return cost.report(k, c);
}

}  // namespace atmd
