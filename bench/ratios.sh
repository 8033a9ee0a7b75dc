#!/usr/bin/env bash
# Run a pathctl benchmark binary and print every benchmark's CPU time as a
# ratio to BM_BaselineKernel measured in the same run.
#   bash bench/ratios.sh build/gcc-release/bench/pathctl_bench [benchmark flags...]
set -euo pipefail
bin="$1"
shift
"$bin" --benchmark_color=false "$@" 2>/dev/null | awk '
  function ns(v, u) { return u == "us" ? v * 1e3 : (u == "ms" ? v * 1e6 : (u == "s" ? v * 1e9 : v)) }
  $1 ~ /^BM_/ && NF >= 6 {
    name[++n] = $1; t[n] = ns($4, $5)
    if ($1 == "BM_BaselineKernel") base = t[n]
  }
  END {
    if (!base) { print "no BM_BaselineKernel in this run" > "/dev/stderr"; exit 1 }
    printf "%-58s %12s %8s\n", "benchmark", "cpu ns", "ratio"
    for (i = 1; i <= n; i++) printf "%-58s %12.1f %8.2f\n", name[i], t[i], t[i] / base
  }'
