// SPDX-License-Identifier: Apache-2.0
#include "plant/sampled_plant.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace atmd {

SampledPlant::SampledPlant(LinearPlant plant, double Ts, double latency, std::vector<int> held,
                           std::vector<int> ramped, std::optional<AmplifierClamp> clamp)
    : Ts_(Ts),
      latency_(latency),
      held_(std::move(held)),
      ramped_(std::move(ramped)),
      clamp_(clamp) {
  if (!(Ts > 0) || !(latency >= 0 && latency <= Ts))
    throw std::invalid_argument("SampledPlant: need Ts > 0 and 0 <= latency <= Ts");
  if (static_cast<int>(held_.size() + ramped_.size()) != plant.inputs())
    throw std::invalid_argument("SampledPlant: every input must be held or ramped");
  set_plant(plant);
}

void SampledPlant::set_plant(const LinearPlant& plant) {
  plant_ = plant;
  seg1_ = discretize_affine_hold(plant_.A, plant_.B, latency_);
  seg2_ = discretize_affine_hold(plant_.A, plant_.B, Ts_ - latency_);
}

Eigen::VectorXd SampledPlant::assemble(const Eigen::VectorXd& held,
                                       const Eigen::VectorXd& ramp) const {
  Eigen::VectorXd u = Eigen::VectorXd::Zero(plant_.inputs());
  for (size_t k = 0; k < held_.size(); ++k) u(held_[k]) = held(static_cast<Eigen::Index>(k));
  for (size_t k = 0; k < ramped_.size(); ++k) u(ramped_[k]) = ramp(static_cast<Eigen::Index>(k));
  return u;
}

Eigen::VectorXd SampledPlant::outputs(const Eigen::VectorXd& x, const Eigen::VectorXd& held,
                                      const Eigen::VectorXd& ramp) const {
  return plant_.C * x + plant_.D * assemble(held, ramp);
}

bool SampledPlant::clamp_active(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
  return std::abs(clamp_->Kp * (u(clamp_->command_input) - x(clamp_->current_state))) >
         clamp_->Vsup;
}

void SampledPlant::step(Eigen::VectorXd& x, const Eigen::VectorXd& held_old,
                        const Eigen::VectorXd& held_new, const Eigen::VectorXd& ramp_start,
                        const Eigen::VectorXd& ramp_end) const {
  const Eigen::VectorXd slope_r = (ramp_end - ramp_start) / Ts_;
  const Eigen::VectorXd slope = assemble(Eigen::VectorXd::Zero(held_old.size()), slope_r);
  const Eigen::VectorXd u1 = assemble(held_old, ramp_start);
  const Eigen::VectorXd u2 = assemble(held_new, ramp_start + slope_r * latency_);
  const Eigen::VectorXd x0 = x;
  Eigen::VectorXd xm = x;
  if (latency_ > 0) xm = seg1_.Phi * x + seg1_.Gamma0 * u1 + seg1_.Gamma1 * slope;
  Eigen::VectorXd x1 = xm;
  if (latency_ < Ts_) x1 = seg2_.Phi * xm + seg2_.Gamma0 * u2 + seg2_.Gamma1 * slope;
  // The clamp is checked at the sub-step ends; inside a 20 us period the coil
  // current moves far less than the margin that matters at these ends.
  if (clamp_ && (clamp_active(x0, u1) || clamp_active(xm, u1) || clamp_active(xm, u2) ||
                 clamp_active(x1, u2))) {
    x = x0;
    step_clamped(x, held_old, held_new, ramp_start, ramp_end);
    ++clamped_periods_;
    return;
  }
  x = x1;
}

void SampledPlant::step_clamped(Eigen::VectorXd& x, const Eigen::VectorXd& held_old,
                                const Eigen::VectorXd& held_new, const Eigen::VectorXd& ramp_start,
                                const Eigen::VectorXd& ramp_end) const {
  // Linear right-hand side plus the correction the clamp makes to the linear
  // amplifier term Kp (i_ref - i) in the coil-current row.
  const auto rhs = [&](const Eigen::VectorXd& s, double t) {
    const Eigen::VectorXd& held = t < latency_ ? held_old : held_new;
    const Eigen::VectorXd ramp = ramp_start + (ramp_end - ramp_start) * (t / Ts_);
    const Eigen::VectorXd u = assemble(held, ramp);
    Eigen::VectorXd d = plant_.A * s + plant_.B * u;
    const double lin = clamp_->Kp * (u(clamp_->command_input) - s(clamp_->current_state));
    d(clamp_->current_state) += (std::clamp(lin, -clamp_->Vsup, clamp_->Vsup) - lin) / clamp_->L;
    return d;
  };
  // Sub-step boundaries fall on the latency instant so the held input is
  // constant inside each RK4 step.
  const auto integrate = [&](double t0, double t1, int n) {
    const double h = (t1 - t0) / n;
    for (int k = 0; k < n; ++k) {
      const double t = t0 + k * h;
      const Eigen::VectorXd k1 = rhs(x, t + 1e-15);
      const Eigen::VectorXd k2 = rhs(x + 0.5 * h * k1, t + 0.5 * h);
      const Eigen::VectorXd k3 = rhs(x + 0.5 * h * k2, t + 0.5 * h);
      const Eigen::VectorXd k4 = rhs(x + h * k3, t + h - 1e-15);
      x += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
  };
  if (latency_ > 0) integrate(0.0, latency_, 8);
  if (latency_ < Ts_) integrate(latency_, Ts_, 32);
}

}  // namespace atmd
