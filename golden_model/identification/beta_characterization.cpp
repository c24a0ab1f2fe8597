// SPDX-License-Identifier: Apache-2.0
#include "identification/beta_characterization.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "analysis/frf.hpp"
#include "analysis/sine_fit.hpp"
#include "analysis/steady_state.hpp"
#include "controller/scheduler.hpp"
#include "controller/stability_guard.hpp"
#include "identification/brent_minimize.hpp"
#include "sim/closed_loop.hpp"

namespace atmd {

double stability_limited_beta(const LoopSetup& setup, double fe, double min_decay, double lo,
                              double hi) {
  auto decays = [&](double b) {
    LoopSetup s = setup;
    s.controller.feedback = Feedback::Position;
    s.controller.beta_poly = {b};
    const double rho = SampledLoopModel(s, fe).spectral_radius(fe);
    return (1.0 - rho) / s.controller.Ts >= min_decay;
  };
  // The decay rate is not monotone in beta (modes trade places), so walk down
  // from the well-damped end and bisect only inside the first failing step:
  // the answer is the edge of the stable range that contains beta_hi.
  if (!decays(hi)) return hi;  // nothing stable enough in range: the largest
  constexpr double kStep = 0.05;
  double good = hi;
  while (good - kStep > lo && decays(good - kStep)) good -= kStep;
  if (good - kStep <= lo && decays(lo)) return lo;
  double bad = std::max(lo, good - kStep);
  for (int it = 0; it < 20; ++it) {
    const double mid = 0.5 * (good + bad);
    (decays(mid) ? good : bad) = mid;
  }
  return good;
}

namespace {

// A least-squares polynomial may dip below a point's stability bound between
// or at the points where the bound was active; lift it by the worst dip.
void respect_bounds(BetaCharacterization& res) {
  double lift = 0.0;
  for (const auto& p : res.points)
    lift = std::max(lift, std::max(p.beta_min, p.beta_stable) - polyval(res.fit, p.fe_hz));
  if (lift > 0.0) res.fit.coefficients(0) += lift;
  res.fit_lift = lift;
}

BetaPoint characterize_at(const LoopSetup& base, double fe,
                          const BetaCharacterizationOptions& opt) {
  LoopSetup s = base;
  s.fe_of_t = [fe](double) { return fe; };
  s.control = true;
  ControllerConfig cfg = s.controller;
  cfg.feedback = Feedback::Position;
  // The design's beta is measured with the self-tuner off: a tuner on would
  // move the gains under the search (and learn corrections to each trial
  // beta), so the fit would describe neither the design nor the plant. With
  // tuner_enable in the configuration it found beta up to 2.2 Ns/m off -c2
  // and a flat eq. 9 (-7.57 + 0.047 (fe - 50)), and the tuner-on table then
  // dipped to 29.7 dB at 50.5 Hz after 3 s.
  cfg.tuner_enable = false;
  const double r = fe / cfg.fa_hz;
  const GuardResult guard = stability_beta_min(cfg, 0.0, cfg.k2 * (r * r - 1.0));
  BetaPoint pt;
  pt.fe_hz = fe;
  pt.beta_min = guard.beta_min;
  pt.beta_stable = stability_limited_beta(s, fe, opt.min_decay_per_s, guard.beta_min, cfg.guard_c2);
  const double lo = std::max(guard.beta_min, pt.beta_stable) + opt.margin;
  double beta = std::max(-cfg.guard_c2, lo);
  cfg.beta_poly = {beta};
  s.controller = cfg;
  ClosedLoop loop(s, std::make_unique<FloatControllerPort>(cfg));
  const double Ts = cfg.Ts;
  auto run = [&](double seconds) {
    for (long k = 0, n = std::lround(seconds / Ts); k < n; ++k) loop.step();
  };
  auto measure = [&] {
    SineFit fit;
    for (long k = 0, n = std::lround(opt.measure_s / Ts); k < n; ++k) {
      const LoopSample& x = loop.step();
      fit.add(x.phase, x.a1);
    }
    return fit.amplitude();
  };
  auto set_beta = [&](double b) {
    cfg.beta_poly = {b};
    loop.controller().reconfigure(cfg);
    run(opt.resettle_s);
  };
  run(opt.settle_s);
  std::complex<double> a_prev = measure();
  double b_prev = beta;
  beta = std::max(beta - 0.5, lo);
  if (beta == b_prev) beta = b_prev + 0.5;
  set_beta(beta);
  std::complex<double> a = measure();
  int it = 1;
  for (; it < opt.max_iterations; ++it) {
    const std::complex<double> v = (a - a_prev) / (beta - b_prev);
    if (std::norm(v) == 0.0) break;
    double next = beta - std::real(std::conj(v) * a) / std::norm(v);
    next = std::clamp(next, lo, beta + 5.0);
    pt.at_guard = next <= lo;
    if (std::abs(next - beta) < opt.tolerance) break;
    b_prev = beta;
    a_prev = a;
    beta = next;
    set_beta(beta);
    a = measure();
  }
  pt.beta = beta;
  pt.a1_amp = std::abs(a);
  pt.iterations = it;
  return pt;
}

}  // namespace

BetaCharacterization characterize_beta_model(const LoopSetup& setup,
                                             const BetaCharacterizationOptions& opt) {
  BetaCharacterization res;
  std::vector<double> f, b;
  for (double fe : frequency_grid(opt.f_lo_hz, opt.f_hi_hz, opt.step_hz)) {
    LoopSetup s = setup;
    s.controller.feedback = Feedback::Position;
    const double r = fe / s.controller.fa_hz;
    const GuardResult guard =
        stability_beta_min(s.controller, 0.0, s.controller.k2 * (r * r - 1.0));
    BetaPoint pt;
    pt.fe_hz = fe;
    pt.beta_min = guard.beta_min;
    pt.beta_stable =
        stability_limited_beta(s, fe, opt.min_decay_per_s, guard.beta_min, s.controller.guard_c2);
    const double lo = std::max(guard.beta_min, pt.beta_stable) + opt.margin;
    auto a1 = [&](double beta) {
      LoopSetup t = s;
      t.controller.beta_poly = {beta};
      return std::abs(SampledLoopModel(t, fe).response("a1", fe));
    };
    BrentOptions bo;
    bo.tol_x = opt.tolerance;
    const BrentResult m = brent_minimize(a1, lo, lo + 2.0 * s.controller.guard_c2 + 5.0, bo);
    pt.beta = m.x - lo < 2.0 * opt.tolerance ? lo : m.x;
    pt.at_guard = pt.beta == lo;
    pt.a1_amp = a1(pt.beta);
    pt.iterations = m.evaluations;
    res.points.push_back(pt);
    f.push_back(fe);
    b.push_back(pt.beta);
  }
  res.fit = polyfit(f, b, opt.degree, setup.controller.beta_poly_center_hz);
  respect_bounds(res);
  return res;
}

BetaCharacterization characterize_beta(const LoopSetup& setup,
                                       const BetaCharacterizationOptions& opt,
                                       const std::function<void(size_t, size_t)>& progress) {
  const std::vector<double> freqs = frequency_grid(opt.f_lo_hz, opt.f_hi_hz, opt.step_hz);
  BetaCharacterization res;
  res.points.resize(freqs.size());
  std::atomic<size_t> next{0}, done{0};
  auto work = [&](bool report) {
    for (size_t i; (i = next.fetch_add(1)) < freqs.size();) {
      res.points[i] = characterize_at(setup, freqs[i], opt);
      done.fetch_add(1);
      if (report && progress) progress(done.load(), freqs.size());
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, opt.threads); ++t) pool.emplace_back(work, false);
  work(true);
  for (auto& t : pool) t.join();
  if (progress) progress(freqs.size(), freqs.size());
  std::vector<double> f, b;
  for (const auto& p : res.points) {
    f.push_back(p.fe_hz);
    b.push_back(p.beta);
  }
  res.fit = polyfit(f, b, opt.degree, setup.controller.beta_poly_center_hz);
  respect_bounds(res);
  return res;
}

}  // namespace atmd
