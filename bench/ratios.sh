#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Run a pathctl benchmark binary and print every benchmark's CPU time as a
# ratio to BM_BaselineKernel measured in the same run.
#   bash bench/ratios.sh build/gcc-release/bench/pathctl_bench [benchmark flags...]
set -euo pipefail
bin="$1"
shift
"$bin" --benchmark_color=false "$@" 2>/dev/null | awk '
  function ns(v, u) { return u == "us" ? v * 1e3 : (u == "ms" ? v * 1e6 : (u == "s" ? v * 1e9 : v)) }
  $1 ~ /^BM_/ {
    # The name may contain spaces (template arguments); the times are the
    # first two "<number> <unit>" pairs after it: wall time, then CPU time.
    pairs = 0; name = ""; cpu = 0
    for (i = 1; i < NF; i++) {
      if ($i ~ /^[0-9.]+$/ && $(i + 1) ~ /^(ns|us|ms|s)$/) {
        pairs++
        if (pairs == 2) { cpu = ns($i, $(i + 1)); break }
        i++
      } else if (pairs == 0) {
        name = name (name == "" ? "" : " ") $i
      }
    }
    if (pairs < 2) next
    n++; names[n] = name; t[n] = cpu
    if (name == "BM_BaselineKernel") base = cpu
  }
  END {
    if (!base) { print "no BM_BaselineKernel in this run" > "/dev/stderr"; exit 1 }
    printf "%-70s %10s %8s\n", "benchmark", "cpu ns", "ratio"
    for (i = 1; i <= n; i++) printf "%-70s %10.1f %8.2f\n", names[i], t[i], t[i] / base
  }'
