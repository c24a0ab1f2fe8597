// SPDX-License-Identifier: Apache-2.0
#pragma once
// Randomly perturbed core configurations for the engine's tests: slow-format
// fields scaled by a factor in [-2, 3] or replaced by random bits, random
// mode bits. They reach the program's branches: unstable plants, clamped and
// infeasible guards, saturating reciprocals.
#include <random>
#include <vector>

#include "core_config.hpp"

namespace atmd_hls {

inline CoreConfig perturb_config(CoreConfig cfg, std::mt19937_64& rng, int changes) {
  typedef DefaultFormats::slow_t S;
  std::uniform_real_distribution<double> scale(-2.0, 3.0);
  S* f[] = {&cfg.theta0,       &cfg.theta_lat,    &cfg.wac_n,        &cfg.k2_n,
            &cfg.m2_n,         &cfg.fa_inv2,      &cfg.beta_poly[0], &cfg.beta_poly[1],
            &cfg.beta_poly[2], &cfg.beta_poly[3], &cfg.beta_center,  &cfg.amp_dc,
            &cfg.tau_n,        &cfg.bemf_n,       &cfg.hpf_x,        &cfg.lpf_lead_n,
            &cfg.lpf_lag_n,    &cfg.lpf_k_min,    &cfg.lpf_k_max,    &cfg.m1_n,
            &cfg.c1_n,         &cfg.k1_n,         &cfg.c2_n,         &cfg.sigma_n};
  const int n = static_cast<int>(sizeof f / sizeof f[0]);
  for (int k = 0; k < changes; ++k) {
    S& x = *f[rng() % static_cast<unsigned>(n)];
    if (rng() % 10 == 0)
      x = atmd_from_raw<S>(static_cast<std::int64_t>(rng()));
    else
      x = S(x.to_double() * scale(rng));
  }
  cfg.position_feedback = (rng() & 1) != 0;
  cfg.relative = (rng() & 1) != 0;
  cfg.vcm = (rng() & 3) != 0;
  cfg.chain_compensation = (rng() & 7) != 0;
  return cfg;
}

}  // namespace atmd_hls
