// SPDX-License-Identifier: MIT
// pathctl benchmarks - the baseline kernel every figure is a ratio to: one
// sin, cos, atan2 and sqrt on changing data (the irreducible cost of a
// geometric control law).
#pragma once

#include <benchmark/benchmark.h>

#include <cmath>

inline void BM_BaselineKernel(benchmark::State& state) {
  double x = 0.1, y = 0.7;
  for (auto _ : state) {
    const double s = std::sin(x), c = std::cos(y);
    const double a = std::atan2(s, c + 2.0);
    const double r = std::sqrt(s * s + c * c + a * a + 1.0);
    benchmark::DoNotOptimize(r);
    x += 1e-3;
    y -= 7e-4;
    if (x > 3.0) x = 0.1;
    if (y < -3.0) y = 0.7;
  }
}
