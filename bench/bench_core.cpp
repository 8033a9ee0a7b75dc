// SPDX-License-Identifier: MIT
// Benchmarks of the foundation: baseline kernel, projection against path
// size, one pure pursuit step per model.
#include <benchmark/benchmark.h>

#include <cmath>

#include "baseline.hpp"
#include "pathctl/pathctl.hpp"

using namespace pathctl;

BENCHMARK(BM_BaselineKernel);

namespace {

// A lemniscate sampled every 0.05 m with enough laps for `points` vertices.
Polyline<double> path_with_points(long points) {
  const double spacing = 0.05, lap = 22.15;
  const int laps = static_cast<int>(std::ceil(double(points) * spacing / lap));
  shapes::ShapeOptions<double> o;
  o.spacing = spacing;
  return shapes::lemniscate<double>(lap, laps, o).value();
}

}  // namespace

// Windowed projection while a robot moves along the path at 1.5 m/s, 50 Hz,
// with a lateral offset that varies: per-step cost must not grow with the
// number of vertices.
static void BM_ProjectionMoving(benchmark::State& state) {
  const Polyline<double> path = path_with_points(state.range(0));
  ProjectionHint<double> hint;
  double s = 0.0;
  long k = 0;
  for (auto _ : state) {
    const PathPoint<double> q = path.at(s, hint.segment);
    const double off = 0.2 * std::sin(0.01 * double(k++));
    const Vec2<double> p{q.x - std::sin(q.theta) * off, q.y + std::cos(q.theta) * off};
    const Projection<double> pr = path.project(p, hint);
    benchmark::DoNotOptimize(pr);
    s += 0.03;
    if (s > path.length()) {
      s = 0.0;
      hint = {};
    }
  }
  state.counters["vertices"] = double(path.size());
}
BENCHMARK(BM_ProjectionMoving)->Arg(1000)->Arg(10000)->Arg(100000);

// One pure pursuit step (projection included) while driving the lemniscate.
template <class Model>
static void BM_PurePursuitStep(benchmark::State& state) {
  const Polyline<double> path = path_with_points(20000);
  const Model m = presets::lab<Model>();
  const PurePursuit<Model> pp(m, {});
  typename PurePursuit<Model>::State st;
  auto x = m.make_state({0.1, -0.1, -0.7});
  for (auto _ : state) {
    Observation<double> o;
    o.dt = 0.02;  // [s]
    o.pose = x.pose;
    o.steering = steering_of(x);
    const auto out = pp(o, path, st);
    benchmark::DoNotOptimize(out);
    x = m.integrate(x, out.command, o.dt);
    if (out.status == Status::goal_reached) {
      st = {};
      x = m.make_state({0.1, -0.1, -0.7});
    }
  }
}
BENCHMARK_TEMPLATE(BM_PurePursuitStep, Unicycle<double>);
BENCHMARK_TEMPLATE(BM_PurePursuitStep, SkidSteer<double>);
BENCHMARK_TEMPLATE(BM_PurePursuitStep, Bicycle<double>);
BENCHMARK_TEMPLATE(BM_PurePursuitStep, BiSteer<double>);
BENCHMARK_TEMPLATE(BM_PurePursuitStep, Omni<double>);
