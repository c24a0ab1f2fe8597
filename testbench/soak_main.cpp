// SPDX-License-Identifier: Apache-2.0
// atmd-soak: the long soak of the RTL against the HLS model, outside CI.
//   atmd-soak [periods=100000000] [threads=2]
// Random stimulus (testbench/random_stimulus.hpp) in seeds of 1.5 million
// periods (30 s of operation), the mode changing every 150 000 periods
// (3 s), config writes and restarts at random; every output and trace signal
// compared every period. The bench skips the clocks in which the core is
// idle (busy_o low), as the regression does.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <thread>
#include <vector>

#include "random_stimulus.hpp"

int main(int argc, char** argv) {
  const long total = argc > 1 ? std::atol(argv[1]) : 100000000L;
  const int threads = argc > 2 ? std::atoi(argv[2]) : 2;
  const long per_seed = 1500000;
  const long seeds = (total + per_seed - 1) / per_seed;
  std::atomic<long> next{1};
  std::mutex mu;
  atmd_tb::SeedStats all;
  std::string failure;
  const auto t0 = std::chrono::steady_clock::now();
  auto worker = [&] {
    for (;;) {
      const long seed = next++;
      if (seed > seeds) return;
      {
        std::lock_guard<std::mutex> lock(mu);
        if (!failure.empty()) return;
      }
      atmd_tb::SeedStats s;
      const std::string m =
          atmd_tb::run_seed(static_cast<std::uint64_t>(seed), per_seed, s, 150000);
      std::lock_guard<std::mutex> lock(mu);
      all.periods += s.periods;
      all.writes += s.writes;
      all.rejected += s.rejected;
      all.restarts += s.restarts;
      all.in_range_periods += s.in_range_periods;
      all.in_range_flags += s.in_range_flags;
      all.max_abs_x = std::max(all.max_abs_x, s.max_abs_x);
      if (all.first_flag.empty()) all.first_flag = s.first_flag;
      if (!m.empty()) failure = m;
      const double dt =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("seed %ld done: %ld periods so far, %.0f periods/s%s\n", seed, all.periods,
                  all.periods / dt, m.empty() ? "" : (", MISMATCH: " + m).c_str());
      std::fflush(stdout);
    }
  };
  std::vector<std::thread> pool;
  for (int k = 0; k < threads; ++k) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "soak: %ld periods (%.1f min of operation) in %.0f s, %s; %ld config writes (%ld invalid, "
      "rejected), %ld restarts; in-range periods (nominal configuration and in-range inputs since "
      "the last restart) %ld with %ld math-error "
      "flags; "
      "max |x'| %.3f FS (Q10.46 limit 512)\n",
      all.periods, all.periods * 20e-6 / 60, dt, failure.empty() ? "0 mismatches" : failure.c_str(),
      all.writes, all.rejected, all.restarts, all.in_range_periods, all.in_range_flags,
      all.max_abs_x);
  if (!all.first_flag.empty()) std::printf("first in-range flag: %s\n", all.first_flag.c_str());
  return failure.empty() && all.in_range_flags == 0 ? 0 : 1;
}
