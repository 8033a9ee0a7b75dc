// SPDX-License-Identifier: MIT
// Benchmarks of the foundation: baseline kernel, projection against path
// size, one pure pursuit step per model.
#include <benchmark/benchmark.h>

#include "build_note.hpp"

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

namespace {

// The adversarial scenarios' 110 m sine (amplitude 1 m, wavelength 22 m)
// sampled so that it has about `vertices` vertices.
Polyline<double> sine_110m(long vertices) {
  shapes::ShapeOptions<double> o;
  o.spacing = 110.0 / double(vertices);
  return shapes::sine<double>(1.0, 22.0, 105.0, o).value();
}

// Points near `path`, spread along it (0.3 m either side), for cold starts.
std::vector<Vec2<double>> probes(const Polyline<double>& path, int count) {
  std::vector<Vec2<double>> out;
  for (int k = 0; k < count; ++k) {
    const PathPoint<double> q = path.at(path.length() * (k + 0.5) / count);
    const double off = 0.3 * std::sin(1.7 * k);
    out.push_back({q.x - std::sin(q.theta) * off, q.y + std::cos(q.theta) * off});
  }
  return out;
}

}  // namespace

// Warm projection on the same 110 m path at 1e3 ... 1e6 vertices (issue 13):
// a robot driving at 1 m/s with a 50 Hz loop (2 cm per call) and a lateral
// offset that varies. The cost must not depend on the vertex density.
static void BM_ProjectionDensity(benchmark::State& state) {
  const Polyline<double> path = sine_110m(state.range(0));
  // The robot's positions over one lap, computed before timing so that the
  // loop measures the projection alone.
  std::vector<Vec2<double>> lap;
  for (double s = 0.0; s < path.length(); s += 0.02) {
    const PathPoint<double> q = path.at(s);
    const double off = 0.2 * std::sin(0.5 * double(lap.size()) / 50.0);
    lap.push_back({q.x - std::sin(q.theta) * off, q.y + std::cos(q.theta) * off});
  }
  ProjectionHint<double> hint;
  std::size_t k = 0;
  for (auto _ : state) {
    const Projection<double> pr = path.project(lap[k], hint);
    benchmark::DoNotOptimize(pr);
    if (++k == lap.size()) {
      k = 0;
      hint = {};
    }
  }
  state.counters["vertices"] = double(path.size());
}
BENCHMARK(BM_ProjectionDensity)->Arg(1000)->Arg(10000)->Arg(100000)->Arg(1000000);

// Cold start (empty hint) from points spread along two kinds of path with
// 1e5 and 1e6 vertices: five overlaid laps of an oval (every point lies on
// five passes) and a long sine at 5 cm spacing that never comes back.
static void BM_ProjectionColdStart(benchmark::State& state) {
  const long n = state.range(1);
  Polyline<double> path;
  shapes::ShapeOptions<double> o;
  if (state.range(0) == 0) {
    o.spacing = 5.0 * (20.0 + 2.0 * 3.14159265358979 * 5.0) / double(n);
    path = shapes::oval<double>(10.0, 5.0, 5, o).value();
  } else {
    o.spacing = 0.05;
    path = shapes::sine<double>(1.0, 22.0, 0.05 * double(n), o).value();
  }
  const std::vector<Vec2<double>> pts = probes(path, 64);
  std::size_t k = 0;
  for (auto _ : state) {
    ProjectionHint<double> hint;
    const Projection<double> pr = path.project(pts[k++ % pts.size()], hint);
    benchmark::DoNotOptimize(pr);
  }
  state.SetLabel(state.range(0) == 0 ? "overlaid oval x5" : "long sine");
  state.counters["vertices"] = double(path.size());
}
BENCHMARK(BM_ProjectionColdStart)->Args({0, 100000})->Args({0, 1000000})->Args({1, 100000})->Args({1, 1000000});

// Building a path (geometry and the projection index) from waypoints.
static void BM_PolylineBuild(benchmark::State& state) {
  const Polyline<double> src = sine_110m(state.range(0));
  const std::vector<Vec2<double>> pts = src.points();
  for (auto _ : state) {
    auto r = Polyline<double>::create(pts);
    benchmark::DoNotOptimize(r);
  }
  state.counters["vertices"] = double(src.size());
}
BENCHMARK(BM_PolylineBuild)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond);

// Building a shape (issue 40): shapes::lemniscate(22.15, 5), the demo's
// and the tests' reference path, 2,216 vertices.
static void BM_ShapeLemniscateBuild(benchmark::State& state) {
  for (auto _ : state) {
    auto r = shapes::lemniscate<double>(22.15, 5);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_ShapeLemniscateBuild)->Unit(benchmark::kMicrosecond);

// A short local path as a planner makes it 5-10 times a second (issue 40):
// `range(0)` samples 5 cm apart with exact geometry (create_from_samples),
// then `range(1)` = 10 projections driving along it (the follower's steps
// until the next plan), one cold. Below detail::kIndexMinSegments segments
// no projection index is built.
static void BM_LocalPathBuildAndFollow(benchmark::State& state) {
  const int n = int(state.range(0));
  std::vector<PathSample<double>> samples;
  for (int i = 0; i < n; ++i) {
    const double s = 0.05 * i;
    samples.push_back({s * std::cos(0.1 * s), s * std::sin(0.1 * s), 0.2 * s, 0.2, 0.0});
  }
  for (auto _ : state) {
    auto r = Polyline<double>::create_from_samples(samples);
    const Polyline<double>& path = r.value();
    ProjectionHint<double> hint;
    double acc = 0;
    for (int k = 0; k < int(state.range(1)); ++k) {
      const PathPoint<double> q = path.at(path.length() * k / double(state.range(1) + 1));
      acc += path.project({q.x + 0.05, q.y - 0.05}, hint).s;
    }
    benchmark::DoNotOptimize(acc);
  }
  state.counters["vertices"] = double(n);
}
BENCHMARK(BM_LocalPathBuildAndFollow)->Args({16, 0})->Args({32, 0})->Args({64, 0})->Args({128, 0})
    ->Args({16, 10})->Args({32, 10})->Args({64, 10})->Args({128, 10});
