#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Build and run the pathctl demo. Missing Debian packages are installed first.
# Pictures and traces are written to ${1:-demo-output}.
set -euo pipefail
cd "$(dirname "$0")/.."
bash cmake/install-deps.sh
out="${1:-demo-output}"
mkdir -p "$out"
cmake -S . -B build/demo -DCMAKE_BUILD_TYPE=Release -DPATHCTL_BUILD_TESTS=OFF \
  -DPATHCTL_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build/demo -j "$(nproc)" --target pathctl_demo
./build/demo/examples/pathctl_demo "$out"
