// SPDX-License-Identifier: Apache-2.0
#pragma once
// Fig. 20's sweep for the tuner tests: 40 -> 60 Hz in 60 s (0.33 Hz/s),
// `sweeps` times in a row (fe back to 40 Hz, outside the window, between
// them); the attenuation of every 20 ms block against the passive rig on
// the same sweep. The controller under test comes from `make_port`, so the
// float controller and the HLS core run the same sweep.
#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <memory>
#include <vector>

#include "analysis/sine_fit.hpp"
#include "sim/closed_loop.hpp"

namespace atmd {

struct SweepBlock {
  int sweep;
  double fe, db;
};

using PortFactory = std::function<std::unique_ptr<ControllerPort>(const ControllerConfig&)>;

inline std::vector<SweepBlock> sweep_blocks(LoopSetup s, int sweeps, const PortFactory& make_port) {
  constexpr double kSweepS = 60.0, kSweepBlockS = 0.02;
  s.fe_of_t = [](double t) { return 40.0 + 20.0 * std::fmod(t, kSweepS) / kSweepS; };
  s.start_steady = false;
  LoopSetup pas = s;
  pas.control = false;
  pas.rig.coil_open = true;
  ClosedLoop lc(s, make_port(s.controller));
  ClosedLoop lp(pas, std::make_unique<FloatControllerPort>(pas.controller));
  const double Ts = s.controller.Ts;
  const long block = std::lround(kSweepBlockS / Ts), per_sweep = std::lround(kSweepS / Ts);
  std::vector<SweepBlock> out;
  SineFit fc, fp;
  for (long k = 0; k < sweeps * per_sweep; ++k) {
    const LoopSample& x = lc.step();
    const LoopSample& p = lp.step();
    fc.add(x.phase, x.a1);
    fp.add(p.phase, p.a1);
    if ((k + 1) % block == 0) {
      const double t = (static_cast<double>(k) + 0.5 - 0.5 * static_cast<double>(block)) * Ts;
      out.push_back({static_cast<int>(k / per_sweep), s.fe_of_t(t),
                     20.0 * std::log10(std::abs(fp.amplitude()) / std::abs(fc.amplitude()))});
      fc.clear();
      fp.clear();
    }
  }
  return out;
}

// The float controller's port, for sweep_blocks().
inline std::unique_ptr<ControllerPort> float_port(const ControllerConfig& c) {
  return std::make_unique<FloatControllerPort>(c);
}

// The smallest block attenuation of sweep `sweep` with fe in [lo, hi] Hz.
inline double sweep_min(const std::vector<SweepBlock>& b, int sweep, double lo, double hi) {
  double m = 1e9;
  for (const SweepBlock& x : b)
    if (x.sweep == sweep && x.fe >= lo && x.fe <= hi) m = std::min(m, x.db);
  return m;
}

}  // namespace atmd
