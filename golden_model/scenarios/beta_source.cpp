// SPDX-License-Identifier: Apache-2.0
#include "scenarios/beta_source.hpp"

#include <map>
#include <mutex>

#include "io/progress.hpp"
#include "scenarios/scenario_impl.hpp"

namespace atmd {

namespace {
// One result per distinct configuration and per plant, computed on first use.
template <class Make>
const BetaCharacterization& cached(PlantKind kind, const ScenarioContext& ctx, Make make) {
  static std::mutex mu;
  static std::map<std::pair<int, std::string>, BetaCharacterization> cache;
  const auto key = std::make_pair(static_cast<int>(kind), commented_config(ctx.cfg));
  std::lock_guard<std::mutex> lock(mu);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  return cache.emplace(key, make()).first->second;
}
}  // namespace

const BetaCharacterization& rig_beta_characterization(const ScenarioContext& ctx) {
  return cached(PlantKind::Rig, ctx, [&] {
    LoopSetup s = loop_setup(ctx.cfg, PlantKind::Rig);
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
