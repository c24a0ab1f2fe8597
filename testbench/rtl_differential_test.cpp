// SPDX-License-Identifier: Apache-2.0
// Random-stimulus differential test: the HLS core and the Verilated
// atmd_core side by side on random ADC codes (sinusoids with noise, uniform
// full-scale codes, rails), random configuration writes (perturbed valid
// ones and invalid ones: negative stiffness, inverted window, out-of-range
// timeout, ...) and random restarts, many seeds; every output and trace
// signal compared every period. Also exercises atmd_config_store against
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
  AxilStats bus;
  for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(seeds); ++seed) {
    // Random bus traffic on every clock beside the stimulus (axil_agent.hpp):
    // shadow writes at any byte offset, reads, stalls; never a command.
    AxilAgent<Vatmd_core> agent(seed * 7919);
    agent.set_long_stalls(false);  // the harness drains the bus before its own transfers
    agent.set_commits_may_lock(true);
    const std::string m = run_seed(seed, 20000, s, 2000, RtlCore::Pacing::Fast, &agent);
    bus.writes += agent.stats.writes;
    bus.reads += agent.stats.reads;
    bus.data_checked += agent.stats.data_checked;
    bus.aw_first += agent.stats.aw_first;
    bus.w_first += agent.stats.w_first;
    bus.violations += agent.stats.violations;
    bus.locked += agent.stats.locked;
    if (agent.stats.violations > 0)
      ADD_FAILURE() << "seed " << seed << ": " << agent.stats.violations
                    << " AXI protocol violations, the first: " << agent.stats.first_violation;
    if (!m.empty()) {
      ADD_FAILURE() << m;
      break;
    }
  }
  EXPECT_EQ(bus.violations, 0);
  EXPECT_GE(bus.writes + bus.reads, 1000000);
  EXPECT_GT(bus.aw_first, 1000);
  EXPECT_GT(bus.w_first, 1000);
  EXPECT_GT(bus.data_checked, 100000);
  EXPECT_GT(bus.locked, 0);  // shadow writes met pending COMMITs, and were refused
  EXPECT_GT(s.rejected, 0);
  EXPECT_GT(s.writes, s.rejected);
  std::printf(
      "differential: %ld seeds, %ld periods, %ld config writes (%ld invalid, rejected), "
      "%ld restarts, 0 mismatches; beside them %ld AXI writes and %ld reads (%ld read values "
      "checked, %ld AW before W, %ld W before AW, %ld refused in a pending COMMIT), %ld protocol "
      "violations\n",
      seeds, s.periods, s.writes, s.rejected, s.restarts, bus.writes, bus.reads, bus.data_checked,
      bus.aw_first, bus.w_first, bus.locked, bus.violations);
}

TEST(RtlDifferential, TunerJobsMeetCommitsRestartsAndCommands) {
  // The self-tuner on, looking every 2 to 32 periods (busy_tuner): its jobs
  // (slews, settled tests, steps, its own set requests) queue behind each
  // other and meet random COMMITs (some turning the tuner off, some with its
  // fields out of range), restarts and TUNER_CTRL commands (freeze,
  // unfreeze, reset to design, save and restore of every bin) wherever the
  // random stream puts them; every output and trace signal compared every
  // period, and every bin read against the HLS core's table.
  const long seeds = std::getenv("ATMD_LONG_RTL") ? 20 : 2;
  SeedStats s;
  for (std::uint64_t seed = 101; seed < 101 + static_cast<std::uint64_t>(seeds); ++seed) {
    const std::string m = run_seed(seed, 60000, s, 20000, RtlCore::Pacing::Fast, nullptr, true);
    if (!m.empty()) {
      ADD_FAILURE() << m;
      break;
    }
  }
  // Measured (2 seeds): 33 % of the periods engaged, yet only a few looks
  // complete: the events and commands keep restarting the lock-ins (why so
  // few is open). The bits are compared every period regardless.
  EXPECT_GT(s.tuner_engaged_periods, s.periods / 5);
  EXPECT_GE(s.tuner_looks, 1);
  EXPECT_GE(s.tuner_updates, 1);
  EXPECT_GT(s.tuner_commands, 20);
  EXPECT_GT(s.tuner_bins_compared, 100);
  EXPECT_GT(s.writes, 10);
  EXPECT_GT(s.rejected, 0);
  std::printf(
      "differential, tuner on: %ld seeds, %ld periods, %ld config writes (%ld rejected), %ld "
      "restarts, %ld looks and %ld updates of the tuner, %ld tuner commands (%ld bins read and "
      "compared), 0 mismatches; %ld periods engaged, %ld with the window on\n",
      seeds, s.periods, s.writes, s.rejected, s.restarts, s.tuner_looks, s.tuner_updates,
      s.tuner_commands, s.tuner_bins_compared, s.tuner_engaged_periods, s.window_on_periods);
}

}  // namespace
}  // namespace atmd_tb
