// SPDX-License-Identifier: MIT
// Benchmarks of the car-like laws: one step of Stanley, InputScaling and
// AckermannPid (projection included) while driving the lemniscate on the
// nominal model.
#include <benchmark/benchmark.h>

#include "build_note.hpp"

#include "baseline.hpp"
#include "pathctl/pathctl.hpp"

using namespace pathctl;

BENCHMARK(BM_BaselineKernel);

template <class Controller, class Model>
static void BM_CarStep(benchmark::State& state) {
  static const Polyline<double> path = shapes::lemniscate<double>(40.0, 30).value();
  const Model m = presets::lab<Model>();
  const Controller c(m, {});
  typename Controller::State st;
  const auto q = path.at(2.0);
  auto x = m.make_state({q.x, q.y, q.theta});
  for (auto _ : state) {
    Observation<double> o;
    o.dt = 0.02;  // [s]
    o.pose = x.pose;
    o.steering = steering_of(x);
    const auto out = c(o, path, st);
    benchmark::DoNotOptimize(out);
    x = m.integrate(x, out.command, o.dt);
    if (out.status != Status::ok) {
      st = {};
      x = m.make_state({q.x, q.y, q.theta});
    }
  }
}
BENCHMARK_TEMPLATE(BM_CarStep, Stanley<Bicycle<double>>, Bicycle<double>);
BENCHMARK_TEMPLATE(BM_CarStep, Stanley<BiSteer<double>>, BiSteer<double>);
BENCHMARK_TEMPLATE(BM_CarStep, InputScaling<Unicycle<double>>, Unicycle<double>);
BENCHMARK_TEMPLATE(BM_CarStep, InputScaling<Bicycle<double>>, Bicycle<double>);
BENCHMARK_TEMPLATE(BM_CarStep, InputScaling<BiSteer<double>>, BiSteer<double>);
BENCHMARK_TEMPLATE(BM_CarStep, AckermannPid<Bicycle<double>>, Bicycle<double>);
BENCHMARK_TEMPLATE(BM_CarStep, PurePursuit<Bicycle<double>>, Bicycle<double>);
