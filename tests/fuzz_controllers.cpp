// SPDX-License-Identifier: MIT
// libFuzzer target over every controller and model (issue 15): the bytes
// are decoded by the adversarial battery (tests/support/controller_battery.hpp)
// into a model, a controller with its parameters, a path and an observation
// sequence; any contract violation (non-finite output, a channel beyond the
// model's limits, an invalid input answered as valid, an allocation inside
// a step, a step slower than 1 s) aborts. The corpus is in
// tests/fuzz_corpus/controllers/; the test command runs this target for a
// bounded time under ASan + UBSan and replays the corpus (tests/CMakeLists.txt).
#include <cstdio>
#include <cstdlib>

#include "alloc_counter.hpp"
#include "controller_battery.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto allocs = [] { return g_allocations.load(); };
  g_counting = true;
  const auto r = pathctl_test::run_battery_case(data, size, allocs, 1.0, 64);
  g_counting = false;
  if (!r.ok()) {
    std::fprintf(stderr, "fuzz_controllers: non_finite %ld, limits %ld, unflagged %ld, allocs %ld, slow %ld, "
                 "path query faults %ld\n",
                 r.non_finite, r.limit_violations, r.unflagged_invalid, r.allocations, r.slow_steps, r.path_faults);
    std::abort();
  }
  return 0;
}
