// SPDX-License-Identifier: Apache-2.0
#include "analysis/steady_state.hpp"

#include <cmath>

#include "analysis/parallel_jobs.hpp"
#include "analysis/sine_fit.hpp"
#include "sim/closed_loop.hpp"

namespace atmd {

ControllerFactory float_controller_factory() {
  return [](const ControllerConfig& c) { return std::make_unique<FloatControllerPort>(c); };
}

SteadyStateOptions converged_options(const ControllerConfig& c, int threads) {
  SteadyStateOptions o;
  if (c.tuner_enable) o.settle_s = kTunerConvergedSettleS;
  o.threads = threads;
  return o;
}

SteadyStateMetrics measure_steady_state(const LoopSetup& s0, double fe,
                                        const SteadyStateOptions& opt,
                                        const ControllerFactory& make) {
  LoopSetup s = s0;
  s.fe_of_t = [fe](double) { return fe; };
  s.start_steady = true;
  ClosedLoop loop(s, make(s.controller));
  const double Ts = s.controller.Ts;
  const long n_settle = std::lround(opt.settle_s / Ts), n_meas = std::lround(opt.measure_s / Ts);
  for (long k = 0; k < n_settle; ++k) loop.step();
  SineFit a1, x1, force, stroke;
  SteadyStateMetrics m;
  m.window_on = true;
  double i2 = 0, p = 0;
  for (long k = 0; k < n_meas; ++k) {
    const LoopSample& x = loop.step();
    a1.add(x.phase, x.a1);
    x1.add(x.phase, x.x1);
    force.add(x.phase, x.force);
    stroke.add(x.phase, x.x_rel);
    m.i_peak = std::max(m.i_peak, std::abs(x.current));
    m.force_peak = std::max(m.force_peak, std::abs(x.force));
    m.voltage_peak = std::max(m.voltage_peak, std::abs(x.voltage));
    i2 += x.current * x.current;
    p += x.power;
    m.window_on = m.window_on && x.out.trace.window_on;
    if (x.out.trace.out.limited) ++m.limited_periods;
    m.fe_measured = x.out.trace.fe_hz;
  }
  m.a1_amp = std::abs(a1.amplitude());
  m.a1_rms = a1.rms();
  m.x1_amp = std::abs(x1.amplitude());
  m.force_amp = std::abs(force.amplitude());
  m.stroke_amp = std::abs(stroke.amplitude());
  m.i_rms = std::sqrt(i2 / static_cast<double>(n_meas));
  m.power_mean = p / static_cast<double>(n_meas);
  return m;
}

double passive_amplitude(const LoopSetup& setup, double fe_hz) {
  LoopSetup p = setup;
  p.control = false;
  p.rig.coil_open = true;
  return measure_steady_state(p, fe_hz, SteadyStateOptions{}).a1_amp;
}

std::vector<AttenuationPoint> attenuation_table(const LoopSetup& active,
                                                const std::vector<double>& freqs,
                                                const SteadyStateOptions& opt,
                                                const std::function<void(size_t, size_t)>& progress,
                                                const ControllerFactory& make) {
  std::vector<AttenuationPoint> out(freqs.size());
  LoopSetup passive = active;
  passive.control = false;
  passive.rig.coil_open = true;
  LoopSetup zero = active;
  zero.control = false;
  const size_t jobs = 3 * freqs.size();
  auto run_job = [&](size_t j) {
    const size_t i = j / 3;
    const double fe = freqs[i];
    if (j % 3 == 0) out[i].passive = measure_steady_state(passive, fe, opt);
    if (j % 3 == 1) out[i].zero_command = measure_steady_state(zero, fe, opt);
    if (j % 3 == 2) out[i].active = measure_steady_state(active, fe, opt, make);
  };
  parallel_jobs(jobs, opt.threads, run_job, progress);
  for (size_t i = 0; i < out.size(); ++i) {
    AttenuationPoint& p = out[i];
    p.fe_hz = freqs[i];
    p.att_db = 20.0 * std::log10(p.passive.a1_amp / p.active.a1_amp);
    p.att_rms_db = 20.0 * std::log10(p.passive.a1_rms / p.active.a1_rms);
    p.att_vs_zero_cmd_db = 20.0 * std::log10(p.zero_command.a1_amp / p.active.a1_amp);
  }
  return out;
}

std::vector<double> frequency_grid(double lo, double hi, double step) {
  std::vector<double> f;
  const long n = std::lround((hi - lo) / step);
  for (long k = 0; k <= n; ++k) f.push_back(lo + static_cast<double>(k) * step);
  return f;
}

}  // namespace atmd
