// Random-stimulus differential test: the HLS core and the Verilated
// atmd_core side by side on random ADC codes (sinusoids with noise, uniform
// full-scale codes, rails), random configuration writes (perturbed valid
// ones and invalid ones: negative stiffness, inverted window, out-of-range
// timeout, ...) and random restarts, many seeds; every output and trace
// signal compared every period. Also exercises atmd_config_check against
// config_valid() on every write.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "random_stimulus.hpp"

namespace atmd_tb {
namespace {

TEST(RtlDifferential, RandomInputsConfigWritesAndRestartsManySeeds) {
  const long seeds = std::getenv("ATMD_LONG_RTL") ? 200 : 12;
  SeedStats s;
  for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(seeds); ++seed)
    if (const std::string m = run_seed(seed, 20000, s); !m.empty()) {
      ADD_FAILURE() << m;
      break;
    }
  EXPECT_GT(s.rejected, 0);
  EXPECT_GT(s.writes, s.rejected);
  std::printf(
      "differential: %ld seeds, %ld periods, %ld config writes (%ld invalid, rejected), "
      "%ld restarts, 0 mismatches\n",
      seeds, s.periods, s.writes, s.rejected, s.restarts);
}

}  // namespace
}  // namespace atmd_tb
