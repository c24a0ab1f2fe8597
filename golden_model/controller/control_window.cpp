// SPDX-License-Identifier: Apache-2.0
#include "controller/control_window.hpp"

namespace atmd {

bool ControlWindow::update(double fe, bool valid, bool feasible) {
  const ControllerConfig& c = *cfg_;
  if (!valid || !feasible) {
    on_ = false;
  } else if (on_) {
    on_ = fe >= c.window_lo_hz - c.window_hysteresis_hz &&
          fe <= c.window_hi_hz + c.window_hysteresis_hz;
  } else {
    on_ =
        fe >= c.window_lo_hz - c.window_edge_tol_hz && fe <= c.window_hi_hz + c.window_edge_tol_hz;
  }
  return on_;
}

}  // namespace atmd
