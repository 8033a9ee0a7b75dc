#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Build everything and run every test of pathctl:
#  1. g++, Release, -Werror: unit and property tests, header self-containment
#     and -fno-exceptions/-fno-rtti checks, the installed-package consumer,
#     the demo smoke test; benchmarks and examples are built; the Python
#     bindings are built and their pytest suite runs (python_bindings).
#  2. clang, Debug (-O0; -O1 for the tests whose runs are long, see
#     tests/CMakeLists.txt), AddressSanitizer + UndefinedBehaviorSanitizer
#     (instantiate.cpp compiles every template under clang; the per-header
#     check runs in pass 1 only, the standard library being the same): the unit,
#     property and closed-loop tests (examples and benchmarks are not rebuilt
#     there; the library code they run is covered by the tests), the
#     adversarial battery at 1e5 steps, and the libFuzzer target over every
#     controller: its corpus replayed, then 60 s of fuzzing.
# Missing Debian packages are installed first. Build trees go to
# ${PATHCTL_BUILD_ROOT:-build}. Seed and size of the randomized tests:
# PATHCTL_TEST_SEED, PATHCTL_TEST_COUNT.
set -euo pipefail
cd "$(dirname "$0")/.."
PATHCTL_WITH_CLANG=1 bash cmake/install-deps.sh

root="${PATHCTL_BUILD_ROOT:-build}"
jobs="$(nproc)"

# Ninja (Debian ninja-build): the same build as Make's in about 80 % of its
# wall time here (one scheduler across every target). A build tree made by
# another generator cannot be reconfigured with Ninja: it is started afresh.
for tree in "$root/gcc-release" "$root/clang-asan"; do
  if [[ -f "$tree/CMakeCache.txt" ]] && ! grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja$' "$tree/CMakeCache.txt"; then
    echo "pathctl: $tree was made by another CMake generator; removing it for Ninja"
    rm -rf "$tree"
  fi
done

echo "== g++ Release =="
# The Python module, the benchmarks and the tools that no test runs at -O1:
# half their -O3 compile time (python/CMakeLists.txt, CMakeLists.txt; the
# benchmarks and tools say so when run: rebuild them for figures).
cmake -G Ninja -S . -B "$root/gcc-release" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=g++ -DPATHCTL_PYTHON_OPTIMIZE=-O1 \
  -DPATHCTL_TOOLS_OPTIMIZE=-O1
cmake --build "$root/gcc-release" -j "$jobs"
ctest --test-dir "$root/gcc-release" --output-on-failure -j "$jobs"

echo "== clang Debug, ASan + UBSan =="
cmake -G Ninja -S . -B "$root/clang-asan" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_COMPILER=clang++ \
  -DPATHCTL_SANITIZE=address,undefined -DPATHCTL_BUILD_BENCHMARKS=OFF -DPATHCTL_BUILD_EXAMPLES=OFF \
  -DPATHCTL_BUILD_PYTHON=OFF -DPATHCTL_HEADER_CHECK_EACH=OFF \
  -DPATHCTL_BUILD_FUZZERS=ON \
  -DCMAKE_CXX_FLAGS_DEBUG="-O0 -g"
cmake --build "$root/clang-asan" -j "$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$root/clang-asan" --output-on-failure -j "$jobs" -E package_consumer

echo "pathctl: all tests passed"
