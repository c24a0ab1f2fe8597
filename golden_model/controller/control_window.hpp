// SPDX-License-Identifier: Apache-2.0
#pragma once
// Control window with hysteresis (float reference of hls/control_window).
// Closed interval [lo, hi]: a measured frequency within edge_tol of an edge
// counts as inside, so an excitation exactly on 45.0 or 55.0 Hz whose estimate
// jitters by a few mHz switches on and stays on. Once on, control switches off
// only when the estimate leaves [lo - hysteresis, hi + hysteresis], or the
// reference is lost, or the guard finds no stable gains.
#include "controller/controller_config.hpp"

namespace atmd {

class ControlWindow {
 public:
  explicit ControlWindow(const ControllerConfig& cfg) : cfg_(&cfg) {}
  bool update(double fe_hz, bool fe_valid, bool gains_feasible);
  // A new coefficient set may replace the one in force while the output is
  // on only if its frequency is inside the stays-on window.
  [[nodiscard]] bool admits(double fe_hz) const {
    return fe_hz >= cfg_->window_lo_hz - cfg_->window_hysteresis_hz &&
           fe_hz <= cfg_->window_hi_hz + cfg_->window_hysteresis_hz;
  }
  [[nodiscard]] bool on() const { return on_; }
  void reset() { on_ = false; }

 private:
  const ControllerConfig* cfg_;
  bool on_ = false;
};

}  // namespace atmd
