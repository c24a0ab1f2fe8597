// SPDX-License-Identifier: Apache-2.0
#pragma once
// A continuous plant driven across one control period Ts by two kinds of input:
//  - held inputs (the DAC path: i_ref or the actuator force), zero-order hold,
//    updated `latency` seconds after the sample strobe (core + DAC latency),
//    so the period is split into two exact sub-steps [0, latency), [latency, Ts);
//  - ramped inputs (the shaker drive Vs or the engine force F), first-order
//    hold between their values at the period boundaries.
// Each sub-step is exact for that input shape (see discretize.hpp).
//
// The optional supply clamp models the current amplifier's voltage limit: when
// the linear step would drive it past the rails the period is redone by RK4
// sub-steps of the clamped right-hand side.
#include <Eigen/Dense>
#include <optional>
#include <vector>

#include "plant/discretize.hpp"
#include "plant/linear_plant.hpp"

namespace atmd {

struct AmplifierClamp {
  int current_state;  // index of the coil current in the state vector
  int command_input;  // index of i_ref in the input vector
  double Kp, L, Vsup;
};

class SampledPlant {
 public:
  // held / ramped: input indices of each kind; every input must be one of them.
  SampledPlant(LinearPlant plant, double Ts, double latency, std::vector<int> held,
               std::vector<int> ramped, std::optional<AmplifierClamp> clamp = std::nullopt);

  // Replaces A, B, C, D (same layout), e.g. when a quasi-static parameter moves.
  void set_plant(const LinearPlant& plant);
  [[nodiscard]] const LinearPlant& plant() const { return plant_; }

  // Advances x by one period. held_old acts on [0, latency), held_new after;
  // ramp_start / ramp_end are the ramped inputs at the period's two ends.
  void step(Eigen::VectorXd& x, const Eigen::VectorXd& held_old, const Eigen::VectorXd& held_new,
            const Eigen::VectorXd& ramp_start, const Eigen::VectorXd& ramp_end) const;

  // Outputs y = C x + D u at the sample instant, with the held inputs in force
  // then (the old ones: the update comes `latency` later).
  [[nodiscard]] Eigen::VectorXd outputs(const Eigen::VectorXd& x, const Eigen::VectorXd& held,
                                        const Eigen::VectorXd& ramp) const;
  [[nodiscard]] double Ts() const { return Ts_; }
  [[nodiscard]] double latency() const { return latency_; }
  // Number of periods so far that needed the clamped (RK4) path.
  [[nodiscard]] long clamped_periods() const { return clamped_periods_; }

 private:
  [[nodiscard]] Eigen::VectorXd assemble(const Eigen::VectorXd& held,
                                         const Eigen::VectorXd& ramp) const;
  void step_clamped(Eigen::VectorXd& x, const Eigen::VectorXd& held_old,
                    const Eigen::VectorXd& held_new, const Eigen::VectorXd& ramp_start,
                    const Eigen::VectorXd& ramp_end) const;
  [[nodiscard]] bool clamp_active(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const;

  LinearPlant plant_;
  double Ts_, latency_;
  std::vector<int> held_, ramped_;
  std::optional<AmplifierClamp> clamp_;
  AffineHoldStep seg1_, seg2_;  // [0, latency), [latency, Ts)
  mutable long clamped_periods_ = 0;
};

}  // namespace atmd
