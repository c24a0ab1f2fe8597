// SPDX-License-Identifier: Apache-2.0
#pragma once
// Frequency responses computed exactly, not by simulation.
//
// Passive: G(jw) = C (jw I - A)^-1 B + D of the continuous plant.
//
// Controlled: the loop is sampled-data, so its steady state at a frequency f is
// computed on the exact discrete closed loop. Over one period the plant obeys
//   x[n+1] = Phi2 Phi1 x[n] + Phi2 G1 u[n-1] + G2 u[n] + E(w) e^{j w n Ts}
// (held command u[n-1] until the output latency, u[n] after; see
// sampled_plant.hpp), where a sinusoidal excitation e^{jwt} enters exactly as
//   E(w) = (jw I - A)^-1 (e^{jw Ts} I - e^{A Ts}) B_e.
// The controller with its coefficients frozen at the design frequency is a
// linear discrete system (DF1 low-pass, leaky integrators, feedback law,
// 1/Kf), so the loop state's phasor is (e^{jw Ts} I - A_cl)^-1 B_cl and every
// sampled output follows. This neglects only the DAC's quantization and the
// aliases of the hold at k fs +- f, which the mechanics attenuate by >100 dB.
#include <Eigen/Dense>
#include <complex>
#include <string>

#include "controller/tuner.hpp"
#include "plant/linear_plant.hpp"
#include "sim/loop_setup.hpp"

namespace atmd {

std::complex<double> frequency_response(const LinearPlant& plant, int input, int output,
                                        double f_hz);

// The loop's physical plant (without AC coupling), evaluated for excitation
// frequency f (the rig's damping depends on it quasi-statically).
LinearPlant loop_plant(const LoopSetup& setup, double f_hz);

class SampledLoopModel {
 public:
  // Controller coefficients frozen at fe_design_hz (what the slow path computes
  // for that measured frequency, with the self-tuner's correction), window on,
  // ramp at 1, no current limit.
  SampledLoopModel(const LoopSetup& setup, double fe_design_hz,
                   const TunerCorrection& correction = {});

  // Steady-state phasor of a named plant output ("x1", "a1", "x_rel", "F_act", ...)
  // per unit excitation amplitude (Vs [V] for the rig, F [N] for the engine),
  // at the sample instants, for excitation at f (plant damping taken at f).
  [[nodiscard]] std::complex<double> response(const std::string& output, double f_hz) const;
  // Steady-state phasor of the held actuator input (i_ref [A] or Fa [N]).
  [[nodiscard]] std::complex<double> held_input_response(double f_hz) const;
  // Eigenvalues of the discrete closed loop with the plant at frequency f.
  [[nodiscard]] Eigen::VectorXcd eigenvalues(double f_hz) const;
  [[nodiscard]] double spectral_radius(double f_hz) const;

 private:
  struct Loop {
    Eigen::MatrixXd A;          // closed-loop state matrix
    Eigen::MatrixXd Ap;         // plant continuous A (for the excitation integral)
    Eigen::MatrixXd Bp_e, Phi;  // excitation input column, e^{A Ts}
    Eigen::MatrixXd C;          // sampled outputs of the loop state
    Eigen::MatrixXd Dexc;       // outputs' direct feed from the excitation
    LinearPlant plant;
    int n_plant = 0;
  };
  [[nodiscard]] Loop build(double f_hz) const;
  [[nodiscard]] std::complex<double> solve(double f_hz, const std::string& output) const;

  LoopSetup setup_;
  double fe_design_;
  TunerCorrection correction_;
};

}  // namespace atmd
