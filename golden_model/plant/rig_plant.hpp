// SPDX-License-Identifier: Apache-2.0
#pragma once
// Electromechanical test rig (paper eq. 7, Table 2, doc/physics.md §2.2).
//   m1 a1 = Ks is - k1 x1 - c1 v1 + k2 x_rel + c2 v_rel - Kf i
//   m2 a2 =                      - k2 x_rel - c2 v_rel + Kf i
//   Ls dis/dt = Vs - Rs is - Ks v1                 shaker coil
//   L  di/dt  = u_amp - R i - Kf v_rel             VCM coil
//   u_amp = clamp(Kp (i_ref - i), -Vsup, +Vsup)    proportional current amplifier
// States [x1, x2, v1, v2, is, i]; inputs [Vs, i_ref]. The linear model is the
// amplifier inside its supply limits; RigPlant::derivative() is the full
// nonlinear right-hand side used when the supply clamps.
#include <Eigen/Dense>

#include "plant/linear_plant.hpp"

namespace atmd {

struct RigParams {
  double m1 = 1.96;       // table + VCM base + absorber stationary mass [kg]
  double m2 = 0.4125;     // absorber dynamic mass + VCM coil [kg]
  double c1 = 1.0;        // [Ns/m]
  double c2 = 7.0;        // VCM eddy-current damping at 50 Hz [Ns/m] (fitted)
  double c2_slope = 0.3;  // dc2/dfe [Ns/m/Hz], quasi-static (assumed, doc/physics.md §2.2)
  double c2_ref_hz = 50.0;
  double k1 = 12300.0;                      // [N/m]
  double k2 = 40714.0;                      // [N/m], 50.0 Hz with m2
  double Ls = 1.8e-3, Rs = 1.2, Ks = 11.1;  // shaker coil [H, Ohm, N/A = Vs/m]
  double L = 1.3e-3, R = 2.7, Kf = 8.0;     // VCM coil [H, Ohm, N/A = Vs/m]
  double Kp = 13.6;                         // amplifier gain [V/A] (~2 kHz current loop, assumed)
  double Vsup = 24.0;                       // amplifier supply [V] (assumed)
  double amp_gain = 0.1;                    // amplifier command [A/V]: +-10 V <-> +-1 A
  double amp_i_max = 1.0;                   // amplifier current command limit [A] (2 A p-p)
  double shaker_amplitude = 3.0;            // Vs amplitude [V] (Table 2)
  bool coil_open = false;                   // VCM terminals open: no current, no back-EMF force

  void validate() const;  // throws InputError on non-physical values
  // VCM damping at excitation frequency fe (never negative).
  [[nodiscard]] double c2_at(double fe_hz) const;
};

// Linear model with the amplifier in its linear range, damping c2 evaluated at
// fe (the paper's frequency-dependent VCM damping applied quasi-statically).
LinearPlant rig_plant(const RigParams& p, double fe_hz);

// Full nonlinear right-hand side (amplifier supply clamp) for the RK4 reference
// and for periods where the clamp is active.
Eigen::VectorXd rig_derivative(const RigParams& p, double c2, const Eigen::VectorXd& x, double vs,
                               double i_ref);

// Amplifier output voltage for a state and command.
double rig_amplifier_voltage(const RigParams& p, const Eigen::VectorXd& x, double i_ref);

}  // namespace atmd
