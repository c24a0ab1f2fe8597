// SPDX-License-Identifier: Apache-2.0
#pragma once
// What the controller knows of the chain between the masses' motion and the
// force the actuator puts on them, as complex gains at one frequency f (float
// reference; the HLS coefficient engine evaluates the same products).
//
//   displacement x --(-w^2)--> acceleration --AC coupling--> ADC samples
//     --lowpass--> a_f --integrator--> v --integrator--> x_est
//   force command u [N] --DAC hold + latency--> current loop --> force on masses
//
// Paths are per unit displacement of the measured coordinate, so an ideal
// chain has x_path = 1, v_path = j w, a_path = -w^2 and output = 1.
#include <complex>

#include "controller/controller_config.hpp"
#include "controller/lowpass.hpp"

namespace atmd {

using cplx = std::complex<double>;

struct ChainResponse {
  cplx x_path, v_path, a_path;  // measured coordinate -> estimates
  cplx output;                  // force command -> force realized on the masses
  cplx back_emf;                // force on m2 per unit x_rel from the coil's back-EMF (VCM only)
};

ChainResponse chain_response(const ControllerConfig& cfg, const LowpassCoefficients& lpf,
                             double integrator_pole, double f_hz);

}  // namespace atmd
