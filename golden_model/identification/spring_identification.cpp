// SPDX-License-Identifier: Apache-2.0
#include "identification/spring_identification.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "io/errors.hpp"

namespace atmd {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

void validate(std::span<const double> dm, std::span<const double> f) {
  if (dm.empty() || f.empty()) throw InputError("identify_spring: no measurements given");
  if (dm.size() != f.size()) {
    std::ostringstream msg;
    msg << "identify_spring: " << dm.size() << " added masses but " << f.size() << " frequencies";
    throw InputError(msg.str());
  }
  for (size_t i = 0; i < dm.size(); ++i) {
    if (!std::isfinite(dm[i]) || dm[i] < 0.0) {
      std::ostringstream msg;
      msg << "identify_spring: added mass #" << i << " is " << dm[i]
          << " kg; it must be finite and >= 0";
      throw InputError(msg.str());
    }
    if (!std::isfinite(f[i]) || f[i] <= 0.0) {
      std::ostringstream msg;
      msg << "identify_spring: frequency #" << i << " is " << f[i]
          << " Hz; it must be finite and > 0";
      throw InputError(msg.str());
    }
  }
  const auto [lo, hi] = std::minmax_element(dm.begin(), dm.end());
  if (*lo == *hi) {
    throw InputError(
        "identify_spring: need at least 2 distinct added masses (k and m cannot be "
        "separated from one mass)");
  }
}

}  // namespace

SpringGuess spring_initial_guess(std::span<const double> added_mass_kg,
                                 std::span<const double> frequency_hz) {
  validate(added_mass_kg, frequency_hz);
  // Least-squares line y = b + a*dm with y = 1/w^2 (centered sums: stable).
  const size_t n = added_mass_kg.size();
  double mean_x = 0.0;
  double mean_y = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double w = kTwoPi * frequency_hz[i];
    mean_x += added_mass_kg[i];
    mean_y += 1.0 / (w * w);
  }
  mean_x /= static_cast<double>(n);
  mean_y /= static_cast<double>(n);
  double sxx = 0.0;
  double sxy = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double w = kTwoPi * frequency_hz[i];
    const double dx = added_mass_kg[i] - mean_x;
    sxx += dx * dx;
    sxy += dx * (1.0 / (w * w) - mean_y);
  }
  const double slope = sxy / sxx;  // 1/k
  if (!(slope > 0.0)) {
    throw InputError(
        "identify_spring: the measured frequency does not fall as mass is added; the data "
        "cannot come from a spring-mass system");
  }
  const double intercept = mean_y - slope * mean_x;  // m/k
  return SpringGuess{1.0 / slope, std::max(intercept, 0.0) / slope};
}

SpringIdentification identify_spring(std::span<const double> added_mass_kg,
                                     std::span<const double> frequency_hz,
                                     const SpringIdentificationOptions& options) {
  validate(added_mass_kg, frequency_hz);
  SpringGuess guess{};
  if (options.guess) {
    guess = *options.guess;
    if (!std::isfinite(guess.stiffness) || guess.stiffness <= 0.0 ||
        !std::isfinite(guess.dynamic_mass) || guess.dynamic_mass < 0.0) {
      throw InputError("identify_spring: the initial guess needs finite k > 0 N/m and m >= 0 kg");
    }
  } else {
    guess = spring_initial_guess(added_mass_kg, frequency_hz);
  }

  // Optimize in units of the guess so both coordinates are O(1) and the
  // simplex's 5 % steps mean the same thing for k (~1e4 N/m) and m (~0.1 kg).
  // A zero mass guess would make that unit zero; fall back to the largest added mass.
  const double k_unit = guess.stiffness;
  const double m_unit = guess.dynamic_mass > 0.0
                            ? guess.dynamic_mass
                            : *std::max_element(added_mass_kg.begin(), added_mass_kg.end());

  // Residual in angular frequency, as paper eq. 8: the measurement error is in
  // the picked peak frequency, so for equal frequency noise this is the
  // maximum-likelihood fit. (The transposed form 1/w^2 would weight the heavy,
  // low-frequency points by 1/w^3 and is only used for the start.)
  auto z = [&](const Eigen::VectorXd& p) {
    const double k = p(0) * k_unit;
    const double m = p(1) * m_unit;
    // Outside the physical region (k > 0, m >= 0) the point is rejected, not extrapolated.
    if (!(k > 0.0) || !(m >= 0.0)) return std::numeric_limits<double>::infinity();
    double sum = 0.0;
    for (size_t i = 0; i < added_mass_kg.size(); ++i) {
      const double r = kTwoPi * frequency_hz[i] - std::sqrt(k / (m + added_mass_kg[i]));
      sum += r * r;
    }
    return sum;
  };
  Eigen::Vector2d x0(1.0, guess.dynamic_mass / m_unit);
  const NelderMeadResult nm = nelder_mead(z, x0, options.nelder_mead);

  const double n = static_cast<double>(added_mass_kg.size());
  return SpringIdentification{nm.x(0) * k_unit, nm.x(1) * m_unit, std::sqrt(nm.fval / n) / kTwoPi,
                              nm.iterations,    nm.evaluations,   nm.converged};
}

double mass_to_add(double stiffness, double dynamic_mass, double target_frequency_hz) {
  if (!std::isfinite(stiffness) || stiffness <= 0.0) {
    throw InputError("mass_to_add: stiffness must be finite and > 0 N/m");
  }
  if (!std::isfinite(dynamic_mass) || dynamic_mass < 0.0) {
    throw InputError("mass_to_add: dynamic mass must be finite and >= 0 kg");
  }
  if (!std::isfinite(target_frequency_hz) || target_frequency_hz <= 0.0) {
    throw InputError("mass_to_add: target frequency must be finite and > 0 Hz");
  }
  const double wt = kTwoPi * target_frequency_hz;
  const double dm = stiffness / (wt * wt) - dynamic_mass;
  if (dm < 0.0) {
    std::ostringstream msg;
    msg << "mass_to_add: the spring is too soft for " << target_frequency_hz
        << " Hz: with no added mass it already resonates at "
        << std::sqrt(stiffness / dynamic_mass) / kTwoPi << " Hz";
    throw InputError(msg.str());
  }
  return dm;
}

}  // namespace atmd
