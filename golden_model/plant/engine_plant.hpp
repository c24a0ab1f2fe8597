// SPDX-License-Identifier: Apache-2.0
#pragma once
// Stirling engine 2-DOF model (paper eq. 1, doc/physics.md §2.1).
//   m1 a1 = F - k1 x1 - c1 v1 + k2 x_rel + c2 v_rel - Fa
//   m2 a2 =            - k2 x_rel - c2 v_rel + Fa
// States [x1, x2, v1, v2]; inputs [F, Fa] (excitation on the case, actuator
// force between the masses, +Fa on the absorber).
#include "plant/linear_plant.hpp"

namespace atmd {

struct EngineParams {
  double m1 = 50.0;                 // engine case [kg] (assumed scale, doc/physics.md §2.1)
  double m2 = 10.0;                 // absorber dynamic mass [kg], m2/m1 = 0.2 as the rig
  double k1 = 9477.0;               // mounts [N/m]: low peak at 2.0 Hz
  double c1 = 60.0;                 // mounts [Ns/m] (assumed)
  double k2 = 986960.0;             // absorber spring [N/m]: m2 (2 pi 50)^2
  double c2 = 2.7;                  // absorber damping [Ns/m] (paper, fitted)
  double force_amplitude = 1000.0;  // excitation [N] (paper)

  void validate() const;  // throws InputError on non-physical values
};

LinearPlant engine_plant(const EngineParams& p);

}  // namespace atmd
