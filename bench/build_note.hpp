// SPDX-License-Identifier: MIT
// The benchmarks' context line when they were built with the test command's
// flag (PATHCTL_TOOLS_OPTIMIZE, e.g. -O1: compiled to check that they build,
// not for figures). Included once by every benchmark program.
#pragma once

#include <benchmark/benchmark.h>

#ifdef PATHCTL_TOOLS_OPTIMIZE_FLAG
[[maybe_unused]] static const int pathctl_build_note = (benchmark::AddCustomContext(
    "pathctl_optimize", PATHCTL_TOOLS_OPTIMIZE_FLAG " (PATHCTL_TOOLS_OPTIMIZE, the test command's build: not for figures; "
                        "reconfigure with -DPATHCTL_TOOLS_OPTIMIZE= and rebuild)"), 0);
#endif
