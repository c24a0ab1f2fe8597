// SPDX-License-Identifier: Apache-2.0
#pragma once
// Independent simulation runs spread over threads: job(j) for every j in
// [0, jobs), each exactly once, the calling thread working too and reporting
// progress(done, jobs) between its own jobs and once at the end (progress
// bars are drawn from the calling thread only).
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <thread>
#include <vector>

namespace atmd {

inline void parallel_jobs(std::size_t jobs, int threads,
                          const std::function<void(std::size_t)>& job,
                          const std::function<void(std::size_t, std::size_t)>& progress = {}) {
  std::atomic<std::size_t> next{0}, done{0};
  auto worker = [&] {
    for (std::size_t j; (j = next.fetch_add(1)) < jobs;) {
      job(j);
      done.fetch_add(1);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(worker);
  for (std::size_t j; (j = next.fetch_add(1)) < jobs;) {
    job(j);
    done.fetch_add(1);
    if (progress) progress(done.load(), jobs);
  }
  for (auto& t : pool) t.join();
  if (progress) progress(jobs, jobs);
}

}  // namespace atmd
