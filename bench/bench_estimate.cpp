// SPDX-License-Identifier: MIT
// Benchmarks of the offline ICR fit: a 10-minute calibration log at 50 Hz
// (30,000 samples; sim::simulated_calibration_log of the Summit XL on
// grass), fitted with the default options (2 s windows every 1 s, Huber
// IRLS, Eigen's LM), and the online IcrEkf over the same log.
#include <benchmark/benchmark.h>

#include "build_note.hpp"

#include "baseline.hpp"
#include "pathctl/pathctl.hpp"
#include "pathctl/sim/sim.hpp"

using namespace pathctl;

BENCHMARK(BM_BaselineKernel);

static const std::vector<IcrLogSample<double>>& log10min() {
  static const std::vector<IcrLogSample<double>> log =
      sim::simulated_calibration_log(sim::robots::summit_xl(IcrParams<double>::grass()), false, 10.0);
  return log;
}

static void BM_IcrFit10min50Hz(benchmark::State& state) {
  const auto& log = log10min();
  int evaluations = 0;
  for (auto _ : state) {
    auto r = fit_icr(log);
    evaluations = r ? r.value().evaluations : -1;
    benchmark::DoNotOptimize(r);
  }
  state.counters["samples"] = double(log.size());
  state.counters["evaluations"] = evaluations;
}
BENCHMARK(BM_IcrFit10min50Hz)->Unit(benchmark::kMillisecond)->Iterations(3);

// The same log through the online EKF (one predict + update per sample).
static void BM_IcrEkf10min50Hz(benchmark::State& state) {
  const auto& log = log10min();
  const IcrEkf<double> ekf;
  for (auto _ : state) {
    auto st = ekf.init(log.front().pose);
    for (std::size_t i = 1; i < log.size(); ++i) {
      ekf.predict(st, {log[i - 1].v_left, log[i - 1].v_right}, log[i].t - log[i - 1].t);
      (void)ekf.update(st, log[i].pose);
    }
    benchmark::DoNotOptimize(st);
  }
}
BENCHMARK(BM_IcrEkf10min50Hz)->Unit(benchmark::kMillisecond);
