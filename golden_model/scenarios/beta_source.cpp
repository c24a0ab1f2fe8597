// SPDX-License-Identifier: Apache-2.0
#include "scenarios/beta_source.hpp"

#include <map>
#include <mutex>

#include "identification/absorber_identification.hpp"
#include "io/progress.hpp"
#include "scenarios/scenario_impl.hpp"

namespace atmd {

namespace {
// One result per distinct configuration and per plant, computed on first use.
template <class Make>
const BetaCharacterization& cached(PlantKind kind, const ScenarioContext& ctx, Make make) {
  static std::mutex mu;
  static std::map<std::pair<int, std::string>, BetaCharacterization> cache;
  const auto key = std::make_pair(static_cast<int>(kind) + (ctx.configured_absorber ? 2 : 0),
                                  commented_config(ctx.cfg));
  std::lock_guard<std::mutex> lock(mu);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  return cache.emplace(key, make()).first->second;
}
}  // namespace

ControllerConfig rig_identified_controller(const ScenarioContext& ctx) {
  if (ctx.configured_absorber) return ctx.cfg.rig_controller;
  return identified_controller(ctx.cfg.rig_controller, ctx.cfg.rig);
}

const BetaCharacterization& rig_beta_characterization(const ScenarioContext& ctx) {
  return cached(PlantKind::Rig, ctx, [&] {
    LoopSetup s = loop_setup(ctx.cfg, PlantKind::Rig);
    s.controller = rig_identified_controller(ctx);
    BetaCharacterizationOptions opt;
    opt.threads = ctx.threads;
    ProgressBar bar("beta characterization", 21, ctx.progress);
    auto res = characterize_beta(s, opt, [&](size_t d, size_t n) {
      (void)n;
      bar.update(d);
    });
    bar.finish();
    return res;
  });
}

namespace {
std::vector<double> to_vector(const Eigen::VectorXd& c) {
  return std::vector<double>(c.data(), c.data() + c.size());
}
}  // namespace

std::vector<double> characterized_beta_poly(const ScenarioContext& ctx) {
  return to_vector(rig_beta_characterization(ctx).fit.coefficients);
}

ControllerConfig rig_commissioned_controller(const ScenarioContext& ctx) {
  ControllerConfig c = rig_identified_controller(ctx);
  c.beta_poly = characterized_beta_poly(ctx);
  return c;
}

const BetaCharacterization& engine_beta_characterization(const ScenarioContext& ctx) {
  return cached(PlantKind::Engine, ctx, [&] {
    BetaCharacterizationOptions opt;
    opt.f_lo_hz = ctx.cfg.engine_controller.window_lo_hz;
    opt.f_hi_hz = ctx.cfg.engine_controller.window_hi_hz;
    return characterize_beta_model(loop_setup(ctx.cfg, PlantKind::Engine), opt);
  });
}

std::vector<double> characterized_engine_beta_poly(const ScenarioContext& ctx) {
  return to_vector(engine_beta_characterization(ctx).fit.coefficients);
}

}  // namespace atmd
