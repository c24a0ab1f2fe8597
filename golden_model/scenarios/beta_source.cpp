#include "scenarios/beta_source.hpp"

#include <map>
#include <mutex>

#include "io/progress.hpp"
#include "scenarios/scenario_impl.hpp"

namespace atmd {

const BetaCharacterization& rig_beta_characterization(const ScenarioContext& ctx) {
  static std::mutex mu;
  static std::map<std::string, BetaCharacterization> cache;
  const std::string key = commented_config(ctx.cfg);
  std::lock_guard<std::mutex> lock(mu);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  LoopSetup s = rig_setup(ctx.cfg);
  BetaCharacterizationOptions opt;
  opt.threads = ctx.threads;
  ProgressBar bar("beta characterization", 21, ctx.progress);
  auto res = characterize_beta(s, opt, [&](size_t d, size_t n) {
    (void)n;
    bar.update(d);
  });
  bar.finish();
  return cache.emplace(key, std::move(res)).first->second;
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
  static std::mutex mu;
  static std::map<std::string, BetaCharacterization> cache;
  const std::string key = commented_config(ctx.cfg);
  std::lock_guard<std::mutex> lock(mu);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  BetaCharacterizationOptions opt;
  opt.f_lo_hz = ctx.cfg.engine_controller.window_lo_hz;
  opt.f_hi_hz = ctx.cfg.engine_controller.window_hi_hz;
  return cache.emplace(key, characterize_beta_model(engine_loop_setup(ctx.cfg), opt)).first->second;
}

std::vector<double> characterized_engine_beta_poly(const ScenarioContext& ctx) {
  return to_vector(engine_beta_characterization(ctx).fit.coefficients);
}

}  // namespace atmd
