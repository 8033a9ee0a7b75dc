// SPDX-License-Identifier: MIT
// Benchmarks of the planners: a local replan (depth 10, 400 nodes) among
// 2,000 and 20,000 obstacle points (the same outlines scanned ten times
// denser), per search order; the obstacle-set rebuild; the composed 50 Hz
// step; kinematic A* on a 30 m grid and its clearance map.
#include <benchmark/benchmark.h>

#include "build_note.hpp"

#include <cmath>

#include "baseline.hpp"
#include "pathctl/pathctl.hpp"

using namespace pathctl;

BENCHMARK(BM_BaselineKernel);

namespace {

const Polyline<double>& global_path() {
  static const Polyline<double> p = shapes::sine<double>(1.5, 25.0, 80.0).value();
  return p;
}

// 24 boxes (0.6 x 0.6 m) beside the path, 1.6-4 m off it; their outlines
// are sampled so that the set holds `n` points.
void fill(ObstacleSet<double>& set, int n) {
  set.clear();
  const int boxes = 24;
  const int per_box = n / boxes;
  for (int b = 0; b < boxes; ++b) {
    const auto q = global_path().at(2.0 + 1.5 * b);
    const double side = (b % 2) ? 1.0 : -1.0;
    const double off = side * (1.6 + 2.4 * std::fmod(0.61 * b, 1.0));
    const Vec2<double> c{q.x - std::sin(q.theta) * off, q.y + std::cos(q.theta) * off};
    for (int k = 0; k < per_box; ++k) {
      const double u = 4.0 * k / per_box;  // perimeter parameter 0..4
      const int e = static_cast<int>(u);
      const double f = u - e - 0.5;
      const double x = e == 0 ? f : (e == 1 ? 0.5 : (e == 2 ? -f : -0.5));
      const double y = e == 0 ? -0.5 : (e == 1 ? f : (e == 2 ? 0.5 : -f));
      set.add({c.x + 0.6 * x, c.y + 0.6 * y});
    }
  }
  set.build();
}

const ObstacleSet<double>& obstacles(int n) {
  static ObstacleSet<double> s2k, s20k;
  static bool init = false;
  if (!init) {
    s2k.reserve(2000);
    s20k.reserve(20000);
    fill(s2k, 2000);
    fill(s20k, 20000);
    init = true;
  }
  return n <= 2000 ? s2k : s20k;
}

}  // namespace

// One replan from poses moving along the path at 2 m/s.
static void BM_LocalReplan(benchmark::State& state) {
  LocalPlanner<SkidSteer<double>>::Params p;
  p.order = static_cast<SearchOrder>(state.range(1));
  p.depth = 10;
  p.max_nodes = 400;
  const LocalPlanner<SkidSteer<double>> planner(p);
  LocalPlanner<SkidSteer<double>>::Workspace ws;
  ws.reserve(p);
  const auto& set = obstacles(static_cast<int>(state.range(0)));
  double s = 2.0;
  int ok = 0;
  for (auto _ : state) {
    const auto q = global_path().at(s);
    const Status st = planner.plan({q.x, q.y + 0.1, q.theta}, 2.0, global_path(), set, ws);
    ok += st == Status::ok || st == Status::fallback;
    benchmark::DoNotOptimize(ws.path);
    s += 0.4;
    if (s > 40) s = 2.0;
  }
  state.counters["planned"] = double(ok) / double(state.iterations());
  state.counters["nodes"] = double(ws.nodes.size());
}
// Args: points, SearchOrder (3 beam, 0 breadth-first, 1 A*).
BENCHMARK(BM_LocalReplan)->Args({2000, 3})->Args({20000, 3})->Args({2000, 0})->Args({20000, 0})->Args({2000, 1})->Args({20000, 1})->Unit(benchmark::kMicrosecond);

static void BM_ObstacleSetRebuild(benchmark::State& state) {
  ObstacleSet<double> set;
  set.reserve(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    fill(set, static_cast<int>(state.range(0)));
    benchmark::DoNotOptimize(set.size());
  }
}
BENCHMARK(BM_ObstacleSetRebuild)->Arg(2000)->Arg(20000)->Unit(benchmark::kMicrosecond);

// The composed controller at 50 Hz: a replan every 10th step, HBZ every step.
static void BM_PlannedHbzStep(benchmark::State& state) {
  using C = PlannedFollower<LocalPlanner<SkidSteer<double>>, Hbz<SkidSteer<double>>>;
  const C c(LocalPlanner<SkidSteer<double>>({}, presets::lab<SkidSteer<double>>()), Hbz<SkidSteer<double>>(presets::lab<SkidSteer<double>>()));
  C::State st;
  const SkidSteer<double> m = presets::lab<SkidSteer<double>>();
  const auto q0 = global_path().at(2.0);
  auto x = m.make_state({q0.x, q0.y, q0.theta});
  for (auto _ : state) {
    Observation<double> o;
    o.dt = 0.02;  // [s]
    o.pose = x.pose;
    o.twist = {1.5, 0, 0};
    o.obstacles = &obstacles(2000);
    const auto out = c(o, global_path(), st);
    benchmark::DoNotOptimize(out);
    x = m.integrate(x, out.command, o.dt);
    if (out.status == Status::goal_reached || out.status == Status::blocked || x.pose.x > 60) {
      st.path_changed();
      x = m.make_state({q0.x, q0.y, q0.theta});
    }
  }
}
BENCHMARK(BM_PlannedHbzStep)->Unit(benchmark::kMicrosecond);

namespace {
OccupancyGrid<double> park_grid() {
  auto g = OccupancyGrid<double>::create(150, 150, 0.2, {-15, -15}).value();
  for (int i = 0; i < 30; ++i) {
    g.mark_box({-12 + 0.83 * i, 9 * std::sin(0.7 * i)}, 0.3 + 0.1 * (i % 4), 0.3 + 0.15 * (i % 3), 0.3 * i);
  }
  return g;
}
}  // namespace

static void BM_GridClearance150(benchmark::State& state) {
  auto g = park_grid();
  for (auto _ : state) {
    g.update_clearance();
    benchmark::DoNotOptimize(g.clearance(0, 0));
  }
}
BENCHMARK(BM_GridClearance150)->Unit(benchmark::kMicrosecond);

static void BM_KinematicAStar20m(benchmark::State& state) {
  auto g = park_grid();
  g.update_clearance();
  KinematicAStar<double>::Params p;
  p.robot_radius = 0.3;
  const KinematicAStar<double> astar(p);
  int expansions = 0;
  for (auto _ : state) {
    auto r = astar.plan(g, {-13, -12, 0.5}, {12, 11, 0});
    expansions = r ? r.value().expansions : -1;
    benchmark::DoNotOptimize(r);
  }
  state.counters["expansions"] = expansions;
}
BENCHMARK(BM_KinematicAStar20m)->Unit(benchmark::kMicrosecond);

// Issue 22.2: the composed step must not grow with the global path. The
// robot drives (closed loop, 50 Hz, replan every 10th step) around the first
// lap of an oval of 1, 100 or 1,000 overlaid laps, past boxes beside the
// path that push planner nodes 1-2.5 m off it; the state restarts at the
// start after one lap. Compare the three rows in one run.
static void BM_PlannedHbzStepLaps(benchmark::State& state) {
  const int laps = static_cast<int>(state.range(0));
  const auto path = shapes::oval<double>(12.0, 4.0, laps).value();
  const double lap = path.length() / laps;
  ObstacleSet<double> set;
  set.reserve(4000);
  for (int b = 0; b < 8; ++b) {  // boxes 1.2 m beside the first lap
    const auto q = path.at(2.0 + 0.12 * lap * b);
    const double off = (b % 2 ? 1.0 : -1.0) * 1.2;
    const Vec2<double> c{q.x - std::sin(q.theta) * off, q.y + std::cos(q.theta) * off};
    for (int k = 0; k < 100; ++k) set.add({c.x + 0.5 * std::cos(0.0628 * k), c.y + 0.5 * std::sin(0.0628 * k)});
  }
  set.build();
  using C = PlannedFollower<LocalPlanner<SkidSteer<double>>, Hbz<SkidSteer<double>>>;
  C::Params cp;
  cp.replan_period = 0.2;  // every 10th step at 50 Hz
  const SkidSteer<double> m = presets::lab<SkidSteer<double>>();
  Hbz<SkidSteer<double>>::Params hp;
  hp.v_max = 1.5;
  const C c(LocalPlanner<SkidSteer<double>>({}, m), Hbz<SkidSteer<double>>(m, hp), cp);
  C::State st;
  c.reserve(st);
  const auto q0 = path.at(0.5);
  auto x = m.make_state({q0.x, q0.y, q0.theta});
  long steps = 0, replans0 = 0;
  SkidSteer<double>::Command last = m.stop(x);
  for (auto _ : state) {
    Observation<double> o;
    o.dt = 0.02;  // [s]
    o.pose = x.pose;
    o.twist = m.body_twist(x, last);
    o.obstacles = &set;
    const auto out = c(o, path, st);
    benchmark::DoNotOptimize(out);
    x = m.integrate(x, out.command, o.dt);
    last = out.command;
    ++steps;
    if (out.diag.s > lap - 1.0 || !is_operational(out.status)) {
      replans0 += st.replans;
      st = C::State{};
      c.reserve(st);
      x = m.make_state({q0.x, q0.y, q0.theta});
      last = m.stop(x);
    }
  }
  state.counters["vertices"] = double(path.size());
  state.counters["replans_per_step"] = double(replans0 + st.replans) / double(steps);
}
BENCHMARK(BM_PlannedHbzStepLaps)->Arg(1)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
