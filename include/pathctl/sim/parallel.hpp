// SPDX-License-Identifier: MIT
// pathctl::sim - parallel_for: independent simulation jobs on the machine's
// cores (std::thread), shared by the comparison runner, the tuner and the
// Python bindings. Each job writes only its own result slot, so results do
// not depend on the thread count or the schedule.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace pathctl {
namespace sim {

/// The threads parallel_for uses for `jobs` jobs when asked for `wanted`
/// (0: the machine's cores), at least 1 and at most `jobs`.
inline unsigned thread_count(unsigned wanted, std::size_t jobs) {
  const unsigned n = wanted != 0 ? wanted : std::max(1u, std::thread::hardware_concurrency());
  return unsigned(std::max<std::size_t>(1, std::min<std::size_t>(n, jobs)));
}

/// Run job(i) for every i in [0, n) on thread_count(threads, n) threads (the
/// calling thread is one of them), each taking the next unstarted job.
template <class Job>
void parallel_for(std::size_t n, unsigned threads, Job&& job) {
  const unsigned t = thread_count(threads, n);
  if (t <= 1) {
    for (std::size_t i = 0; i < n; ++i) job(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < n;) job(i);
  };
  std::vector<std::thread> pool;
  pool.reserve(t - 1);
  for (unsigned k = 0; k + 1 < t; ++k) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
}

}  // namespace sim
}  // namespace pathctl
