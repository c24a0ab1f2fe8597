// SPDX-License-Identifier: Apache-2.0
#pragma once
// Closed-loop simulation at the 20 us control period: plant (exactly
// discretized), sensors and ADCs, the controller under test, DAC and actuator.
// The controller is anything with ControllerOutputs step(const ControllerInputs&)
// behind the ControllerPort interface, so the float reference, the fixed-point
// HLS model and the Verilated RTL all run in the same loop.
#include <Eigen/Dense>
#include <memory>
#include <random>

#include "controller/controller.hpp"
#include "plant/sampled_plant.hpp"
#include "sim/loop_setup.hpp"

namespace atmd {

class ControllerPort {
 public:
  virtual ~ControllerPort() = default;
  virtual ControllerOutputs step(const ControllerInputs& in) = 0;
  // Configuration write in mid-run (InputError if rejected).
  virtual void reconfigure(const ControllerConfig& cfg) = 0;
  // What its self-tuner has learned, for reports (none without a tuner).
  virtual TunerCorrection learned_correction(double /*fe_hz*/) { return {}; }
  virtual long tuner_updates() { return 0; }
};

class FloatControllerPort final : public ControllerPort {
 public:
  explicit FloatControllerPort(const ControllerConfig& cfg) : c_(cfg) {}
  ControllerOutputs step(const ControllerInputs& in) override { return c_.step(in); }
  void reconfigure(const ControllerConfig& cfg) override { c_.reconfigure(cfg); }
  TunerCorrection learned_correction(double fe_hz) override {
    return c_.tuner().correction_at(fe_hz);
  }
  long tuner_updates() override { return c_.tuner().updates(); }
  Controller& controller() { return c_; }

 private:
  Controller c_;
};

// One period's signals, true plant values at the sample instant.
struct LoopSample {
  double t = 0, fe = 0, phase = 0;
  double a1 = 0, a2 = 0, x1 = 0, x2 = 0, x_rel = 0;
  double force = 0;       // actuator force on the masses [N] (Kf i, or Fa)
  double current = 0;     // VCM current [A]
  double voltage = 0;     // VCM terminal voltage [V]
  double power = 0;       // electrical power into the VCM [W]
  double excitation = 0;  // Vs [V] or F [N]
  ControllerInputs in;
  ControllerOutputs out;
};

class ClosedLoop {
 public:
  ClosedLoop(const LoopSetup& setup, std::unique_ptr<ControllerPort> controller);
  // Advances one control period and returns the signals at its start.
  const LoopSample& step();
  [[nodiscard]] double time() const { return n_ * Ts_; }
  [[nodiscard]] const LoopSetup& setup() const { return setup_; }
  [[nodiscard]] long clamped_periods() const { return plant_->clamped_periods(); }
  ControllerPort& controller() { return *controller_; }

 private:
  void update_quasi_static(double fe, double t);
  [[nodiscard]] double excitation_at(double phase) const;

  LoopSetup setup_;
  std::unique_ptr<ControllerPort> controller_;
  double Ts_;
  long n_ = 0;
  std::unique_ptr<SampledPlant> plant_;
  Eigen::VectorXd x_, held_, held_new_, ramp0_, ramp1_;
  int idx_a1_, idx_a2_, idx_a1_ac_, idx_a2_ac_, idx_x1_, idx_x2_, idx_xrel_;
  int idx_force_ = -1, idx_i_ = -1;
  long c2_key_ = 0, k2_key_ = 0;
  double phase_ = 0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
  double noise_sigma_v_;
  LoopSample s_;
};

}  // namespace atmd
