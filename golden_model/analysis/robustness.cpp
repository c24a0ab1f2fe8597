// SPDX-License-Identifier: Apache-2.0
#include "analysis/robustness.hpp"

#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <numbers>

#include "analysis/frf.hpp"
#include "analysis/parallel_jobs.hpp"
#include "analysis/sine_fit.hpp"

namespace atmd {

std::string PlantPerturbation::label() const {
  char b[96];
  std::snprintf(b, sizeof b, "m2%+.0f%% k2%+.0f%% Kf%+.0f%% c2x%.1f", 100.0 * m2_rel,
                100.0 * k2_rel, 100.0 * kf_rel, c2_scale);
  return b;
}

std::vector<PlantPerturbation> robustness_grid() {
  std::vector<PlantPerturbation> g;
  for (double m : {-0.1, 0.0, 0.1})
    for (double k : {-0.1, 0.0, 0.1})
      for (double f : {-0.1, 0.0, 0.1})
        for (double c : {0.7, 1.0, 1.3}) g.push_back({m, k, f, c});
  return g;
}

RigParams perturbed(const RigParams& rig, const PlantPerturbation& p) {
  RigParams r = rig;
  r.m2 *= 1.0 + p.m2_rel;
  r.k2 *= 1.0 + p.k2_rel;
  r.Kf *= 1.0 + p.kf_rel;
  r.c2 *= p.c2_scale;
  r.c2_slope *= p.c2_scale;
  return r;
}

double perfectly_tuned_current_a(const RigParams& rig, double fe) {
  using cplx = std::complex<double>;
  const double we = 2.0 * std::numbers::pi * fe;
  const cplx jw(0.0, we);
  // Table still: no shaker back-EMF, the shaker coil's current is Vs / Zs.
  const cplx force = rig.Ks * rig.shaker_amplitude / (rig.Rs + jw * rig.Ls);
  const cplx x2 = -force / (rig.m2 * we * we);
  const cplx f_vcm = (rig.k2 + jw * rig.c2_at(fe) - rig.m2 * we * we) * x2;
  return std::abs(f_vcm) / rig.Kf;
}

namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

struct TunedRun {
  double a1_amp = 0.0, i_peak = 0.0;
  bool stable = false;
  long updates = 0;
  double t40 = kNever, t60 = kNever, first_update = kNever;
};

// The same run with the tuner off or on: the same noise, the same window,
// so that with no update both give the very same figure.
TunedRun run_tuned(const LoopSetup& s0, double fe, const RobustnessOptions& opt, bool tuner,
                   const ControllerFactory& make, double a_passive) {
  LoopSetup s = s0;
  s.fe_of_t = [fe](double) { return fe; };
  s.start_steady = true;
  s.controller.tuner_enable = tuner;
  std::unique_ptr<ControllerPort> port = make(s.controller);
  ControllerPort* fc = port.get();
  ClosedLoop loop(s, std::move(port));
  const double Ts = s.controller.Ts;
  const long n_settle = std::lround(opt.settle_s / Ts);
  const long n_meas = std::lround(opt.measure_s / Ts);
  const long per_block = std::max(1L, std::lround(opt.block_s / Ts));
  SineFit after, block;
  TunedRun r;
  long in_block = 0;
  for (long k = 0; k < n_settle + n_meas; ++k) {
    const LoopSample& x = loop.step();
    // Convergence: the attenuation of each block against the passive TMD.
    block.add(x.phase, x.a1);
    if (++in_block == per_block) {
      const double t = static_cast<double>(k + 1) * Ts;
      const double att = 20.0 * std::log10(a_passive / std::abs(block.amplitude()));
      if (att >= 40.0 && r.t40 == kNever) r.t40 = t;
      if (att >= 60.0 && r.t60 == kNever) r.t60 = t;
      block = SineFit();
      in_block = 0;
    }
    if (r.first_update == kNever && fc->tuner_updates() > 0)
      r.first_update = static_cast<double>(k + 1) * Ts;
    if (k < n_settle) continue;
    after.add(x.phase, x.a1);
    r.i_peak = std::max(r.i_peak, std::abs(x.current));
  }
  r.a1_amp = std::abs(after.amplitude());
  // Stable: the exact sampled-data loop of the true plant with the learned
  // set has every eigenvalue inside the unit circle (the simulated response
  // alone cannot tell a slowly growing mode from a converging tuner).
  const TunerCorrection learned = fc->learned_correction(fe);
  r.stable =
      std::isfinite(after.rms()) && SampledLoopModel(s, fe, learned).spectral_radius(fe) < 1.0;
  r.updates = fc->tuner_updates();
  return r;
}

}  // namespace

std::vector<RobustnessPoint> robustness_runs(const LoopSetup& base,
                                             const std::vector<PlantPerturbation>& plants,
                                             const std::vector<double>& freqs,
                                             const std::vector<Measurement>& measurements,
                                             const RobustnessOptions& opt,
                                             const std::function<void(size_t, size_t)>& progress,
                                             const ControllerFactory& make) {
  const size_t per_plant_fe = measurements.size();
  std::vector<RobustnessPoint> out(plants.size() * freqs.size() * per_plant_fe);
  const size_t jobs = plants.size() * freqs.size();
  SteadyStateOptions passive_opt;
  passive_opt.settle_s = opt.settle_passive_s;
  passive_opt.measure_s = opt.measure_s;
  auto run_job = [&](size_t j) {
    const PlantPerturbation& p = plants[j / freqs.size()];
    const double fe = freqs[j % freqs.size()];
    LoopSetup s = base;
    s.rig = perturbed(base.rig, p);
    LoopSetup passive = s;
    passive.control = false;
    passive.rig.coil_open = true;
    const double a_passive = measure_steady_state(passive, fe, passive_opt).a1_amp;
    const double needed = perfectly_tuned_current_a(s.rig, fe);
    for (size_t m = 0; m < per_plant_fe; ++m) {
      RobustnessPoint& r = out[j * per_plant_fe + m];
      r.plant = p;
      r.fe_hz = fe;
      r.measurement = measurements[m];
      r.current_needed_a = needed;
      r.feasible = needed <= opt.feasible_current_a;
      LoopSetup a = s;
      a.controller.measurement = measurements[m];
      const TunedRun off = run_tuned(a, fe, opt, false, make, a_passive);
      r.att_off_db = 20.0 * std::log10(a_passive / off.a1_amp);
      r.i_peak_off_a = off.i_peak;
      const TunedRun on = run_tuned(a, fe, opt, true, make, a_passive);
      r.att_on_db = 20.0 * std::log10(a_passive / on.a1_amp);
      r.i_peak_on_a = on.i_peak;
      r.stable = on.stable;
      r.tuner_updates = on.updates;
      r.t40_s = on.t40;
      r.t60_s = on.t60;
      r.first_update_s = on.first_update;
    }
  };
  parallel_jobs(jobs, opt.threads, run_job, progress);
  return out;
}

}  // namespace atmd
