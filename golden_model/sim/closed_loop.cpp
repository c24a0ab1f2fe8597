// SPDX-License-Identifier: Apache-2.0
#include "sim/closed_loop.hpp"

#include <cmath>
#include <complex>
#include <numbers>

namespace atmd {

namespace {
// The rig's damping follows fe quasi-statically; re-discretize when it moves
// by more than this (1 mHz of fe at the default slope: 3e-4 Ns/m).
constexpr double kQuasiStaticStepHz = 1e-3;
// A drifting k2 is re-discretized in steps of this fraction (0.4 N/m).
constexpr double kK2DriftStep = 1e-5;

LinearPlant build_plant(const LoopSetup& s, double fe, long k2_key = 0) {
  RigParams rig = s.rig;
  rig.k2 *= 1.0 + static_cast<double>(k2_key) * kK2DriftStep;
  LinearPlant base = s.kind == PlantKind::Rig ? rig_plant(rig, fe) : engine_plant(s.engine);
  return with_ac_coupling(base, {"a1", "a2"}, s.boundary.accel.ac_corner_hz);
}
}  // namespace

ClosedLoop::ClosedLoop(const LoopSetup& setup, std::unique_ptr<ControllerPort> controller)
    : setup_(setup),
      controller_(std::move(controller)),
      Ts_(setup.controller.Ts),
      rng_(setup.boundary.seed) {
  if (setup_.kind == PlantKind::Rig)
    setup_.rig.validate();
  else
    setup_.engine.validate();
  const double fe0 = setup_.fe_of_t(0.0);
  const LinearPlant p = build_plant(setup_, fe0);
  std::optional<AmplifierClamp> clamp;
  if (setup_.kind == PlantKind::Rig && !setup_.rig.coil_open)
    clamp = AmplifierClamp{p.state_index("i"), p.input_index("i_ref"), setup_.rig.Kp, setup_.rig.L,
                           setup_.rig.Vsup};
  // Input 0 is the excitation (ramped), input 1 the DAC path (held).
  plant_ = std::make_unique<SampledPlant>(p, Ts_, setup_.controller.output_latency_s,
                                          std::vector<int>{1}, std::vector<int>{0}, clamp);
  c2_key_ = std::lround(fe0 / kQuasiStaticStepHz);
  x_ = Eigen::VectorXd::Zero(p.states());
  if (setup_.start_steady) {
    // Excitation amp * sin(w t) = Im(amp e^{jwt}): state phasor X, x(0) = Im(X).
    using cd = std::complex<double>;
    const double w = 2.0 * std::numbers::pi * fe0;
    const Eigen::MatrixXcd M =
        cd(0, w) * Eigen::MatrixXcd::Identity(p.states(), p.states()) - p.A.cast<cd>();
    const Eigen::VectorXcd X =
        M.partialPivLu().solve(p.B.col(0).cast<cd>() * excitation_at(0.5 * std::numbers::pi));
    x_ = X.imag();
  }
  held_ = held_new_ = ramp0_ = ramp1_ = Eigen::VectorXd::Zero(1);
  idx_a1_ = p.output_index("a1");
  idx_a2_ = p.output_index("a2");
  idx_a1_ac_ = p.output_index("a1_ac");
  idx_a2_ac_ = p.output_index("a2_ac");
  idx_x1_ = p.output_index("x1");
  idx_x2_ = p.output_index("x2");
  idx_xrel_ = p.output_index("x_rel");
  if (setup_.kind == PlantKind::Rig) {
    idx_force_ = p.output_index("F_act");
    idx_i_ = p.output_index("i");
  }
  noise_sigma_v_ = setup_.boundary.accel.noise_sigma_v(1.0 / Ts_);
}

void ClosedLoop::update_quasi_static(double fe, double t) {
  if (setup_.kind != PlantKind::Rig) return;
  const bool c2_moves = setup_.rig.c2_slope != 0.0;
  const bool k2_moves = setup_.rig_k2_drift_per_s != 0.0;
  if (!c2_moves && !k2_moves) return;
  const long key = c2_moves ? std::lround(fe / kQuasiStaticStepHz) : c2_key_;
  const long k2_key = k2_moves ? std::lround(setup_.rig_k2_drift_per_s * t / kK2DriftStep) : 0;
  if (key == c2_key_ && k2_key == k2_key_) return;
  c2_key_ = key;
  k2_key_ = k2_key;
  plant_->set_plant(build_plant(setup_, static_cast<double>(key) * kQuasiStaticStepHz, k2_key));
}

double ClosedLoop::excitation_at(double phase) const {
  const double amp =
      setup_.kind == PlantKind::Rig ? setup_.rig.shaker_amplitude : setup_.engine.force_amplitude;
  return amp * std::sin(phase);
}

const LoopSample& ClosedLoop::step() {
  const double t = n_ * Ts_;
  const double fe = setup_.fe_of_t(t);
  const double fe_next = setup_.fe_of_t(t + Ts_);
  update_quasi_static(fe, t);
  ramp0_(0) = excitation_at(phase_);
  const double phase_next = phase_ + std::numbers::pi * (fe + fe_next) * Ts_;
  ramp1_(0) = excitation_at(phase_next);

  // Sample instant: true signals and what the ADCs see.
  const Eigen::VectorXd y = plant_->outputs(x_, held_, ramp0_);
  s_.t = t;
  s_.fe = fe;
  s_.phase = phase_;
  s_.a1 = y(idx_a1_);
  s_.a2 = y(idx_a2_);
  s_.x1 = y(idx_x1_);
  s_.x2 = y(idx_x2_);
  s_.x_rel = y(idx_xrel_);
  s_.excitation = ramp0_(0);
  const BoundarySetup& b = setup_.boundary;
  const double n1 = noise_sigma_v_ > 0 ? noise_sigma_v_ * gauss_(rng_) : 0.0;
  const double n2 = noise_sigma_v_ > 0 ? noise_sigma_v_ * gauss_(rng_) : 0.0;
  s_.in.accel_table = b.accel_adc.convert(b.accel.volts(y(idx_a1_ac_)) + n1).code;
  s_.in.accel_absorber = b.accel_adc.convert(b.accel.volts(y(idx_a2_ac_)) + n2).code;
  const double ref_amp =
      setup_.kind == PlantKind::Rig ? setup_.rig.shaker_amplitude : b.engine_ref_amplitude_v;
  double ref_v =
      setup_.kind == PlantKind::Rig ? ramp0_(0) : b.engine_ref_amplitude_v * std::sin(phase_);
  for (const RefHarmonic& h : b.ref_harmonics)
    ref_v += h.relative * ref_amp * std::sin(h.order * phase_ + h.phase_rad);
  if (b.ref_noise_v > 0) ref_v += b.ref_noise_v * gauss_(rng_);
  s_.in.reference = b.ref_adc.convert(ref_v).code;
  if (setup_.input_fault)
    setup_.input_fault(t, s_.in.accel_table, s_.in.accel_absorber, s_.in.reference);

  s_.out = controller_->step(s_.in);
  const int code = setup_.control ? s_.out.dac_code : 0;
  const double volts = b.dac.volts(code);
  if (setup_.kind == PlantKind::Rig) {
    const RigParams& r = setup_.rig;
    const double i_ref = std::clamp(volts * r.amp_gain, -r.amp_i_max, r.amp_i_max);
    held_new_(0) = i_ref;
    s_.current = y(idx_i_);
    s_.force = y(idx_force_);
    s_.voltage = rig_amplifier_voltage(r, x_.head(6), held_(0));
    s_.power = s_.voltage * s_.current;
  } else {
    held_new_(0) = volts * setup_.controller.ideal_force_n_per_v;
    s_.force = held_(0);
    s_.current = s_.voltage = s_.power = 0.0;
  }
  plant_->step(x_, held_, held_new_, ramp0_, ramp1_);
  held_ = held_new_;
  phase_ = std::fmod(phase_next, 2.0 * std::numbers::pi);
  ++n_;
  return s_;
}

}  // namespace atmd
