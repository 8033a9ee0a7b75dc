// SPDX-License-Identifier: MIT
// The property test of issue 15: seeded random cases of the adversarial
// battery (tests/support/controller_battery.hpp) over every controller x
// model, with parameters at and around their bounds, degenerate paths and
// bad observations, for at least 1e6 steps in total (PATHCTL_TEST_COUNT
// scales it). Counts non-finite outputs, limit violations, invalid inputs
// answered as if valid, allocations and slow steps; all must be 0. The
// counts are printed.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "alloc_counter.hpp"
#include "controller_battery.hpp"
#include "test_support.hpp"

TEST_CASE("Adversarial battery: every controller x model, 1e6 steps, no contract violation",
          "[battery][issue15]") {
  pathctl_test::Rng rng(1515);
  const long target_steps = 10000L * pathctl_test::count(100);  // 1e6 at the default size
  pathctl_test::BatteryCounts total;
  std::vector<std::uint8_t> bytes;
  long cases = 0;
  std::vector<long> per_pair(pathctl_test::kBatteryPairs, 0);
  std::vector<double> seconds(pathctl_test::kBatteryPairs, 0.0);
  g_counting = true;
  auto allocs = [] { return g_allocations.load(); };
  while (total.steps < target_steps) {
    bytes.resize(static_cast<std::size_t>(200 + rng.integer(0, 1800)));
    for (auto& b : bytes) b = static_cast<std::uint8_t>(rng.integer(0, 255));
    const int pair = bytes[0] % pathctl_test::kBatteryPairs;
    g_counting = true;
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = pathctl_test::run_battery_case(bytes.data(), bytes.size(), allocs, 2.0, 72);
    seconds[static_cast<std::size_t>(pair)] += pathctl_test::battery_detail::seconds_since(t0);
    g_counting = false;
    per_pair[static_cast<std::size_t>(pair)] += r.steps;
    if (!r.ok()) {
      std::printf("battery: case %ld (pair %d) failed: non_finite %ld, limits %ld, unflagged %ld, allocs %ld, slow %ld, "
                  "path query faults %ld\n",
                  cases, pair, r.non_finite, r.limit_violations, r.unflagged_invalid, r.allocations, r.slow_steps,
                  r.path_faults);
      std::printf("bytes:");
      for (std::size_t i = 0; i < std::min<std::size_t>(bytes.size(), 64); ++i) std::printf(" %d", bytes[i]);
      std::printf(" ...\n");
    }
    total.add(r);
    ++cases;
    if (cases > 20 * target_steps) break;  // cannot happen: every case runs >= 8 steps
  }
  std::printf("battery: %ld cases, %ld steps (%ld with invalid input, %ld operational); non-finite %ld, limit violations %ld, "
              "unflagged invalid %ld, allocations %ld, slow steps %ld, slowest step %.3f ms; path queries %ld, faults %ld\n",
              cases, total.steps, total.invalid_inputs, total.operational, total.non_finite, total.limit_violations,
              total.unflagged_invalid, total.allocations, total.slow_steps, 1e3 * total.max_step_seconds,
              total.path_queries, total.path_faults);
  if (std::getenv("PATHCTL_BATTERY_DEBUG")) {
    for (int i = 0; i < pathctl_test::kBatteryPairs; ++i) {
      std::printf("pair %2d: %8ld steps %8.3f s\n", i, per_pair[static_cast<std::size_t>(i)], seconds[static_cast<std::size_t>(i)]);
    }
  }
  long covered = 0;
  for (long n : per_pair) covered += n > 0 ? 1 : 0;
  CHECK(covered == pathctl_test::kBatteryPairs);
  CHECK(total.steps >= target_steps);
  CHECK(total.invalid_inputs > total.steps / 20);  // the battery does reach bad inputs
  // ... and the laws do run: a battery of robots that every law refuses
  // (e.g. models with unset numbers) would pass every check above.
  CHECK(total.operational > total.steps / 4);
  CHECK(total.non_finite == 0);
  CHECK(total.limit_violations == 0);
  CHECK(total.unflagged_invalid == 0);
  CHECK(total.allocations == 0);
  CHECK(total.slow_steps == 0);
  CHECK(total.path_queries > total.steps / 4);  // the path queries are asked (issue 46) ...
  CHECK(total.path_faults == 0);                // ... and every answer is defined
}
