// SPDX-License-Identifier: MIT
// Benchmarks of the generic laws: OrthExp per model (alone and with the
// heuristic speed of eq. 3.10), Ofc, PotentialField and Dwa (9 x 21 window
// samples, 4 m rollouts every 0.1 m) among 2000 obstacle points.
#include <benchmark/benchmark.h>

#include "build_note.hpp"

#include <cmath>

#include "baseline.hpp"
#include "pathctl/pathctl.hpp"

using namespace pathctl;

BENCHMARK(BM_BaselineKernel);

namespace {
const Polyline<double>& path30() {
  static const Polyline<double> p = shapes::lemniscate<double>(30.0, 40).value();
  return p;
}
// A post: 50 points on a circle of radius 0.3 m around ctr.
void add_post(ObstacleSet<double>& s, const Vec2<double>& ctr) {
  for (int k = 0; k < 50; ++k) {
    const double a = 6.283185307179586 * k / 50;
    s.add({ctr.x + 0.3 * std::cos(a), ctr.y + 0.3 * std::sin(a)});
  }
}
// 2000 points on 40 circles scattered 2-6 m off the lemniscate.
const ObstacleSet<double>& obstacles() {
  static const ObstacleSet<double> set = [] {
    ObstacleSet<double> s;
    s.reserve(4000);
    for (int c = 0; c < 40; ++c) {
      const auto q = path30().at(0.7 * c);
      const double off = 2.0 + 4.0 * std::fmod(0.37 * c, 1.0);
      add_post(s, {q.x - std::sin(q.theta) * off, q.y + std::cos(q.theta) * off});
    }
    s.build();
    return s;
  }();
  return set;
}
}  // namespace

template <class Controller, class Model>
static void run(benchmark::State& state, const Controller& c, bool with_obstacles, bool use_path = true) {
  static const Polyline<double> none;
  const Model m = presets::lab<Model>();
  typename Controller::State st;
  const auto q0 = path30().at(2.0);
  auto x = m.make_state({q0.x, q0.y, q0.theta});
  double t = 0;
  for (auto _ : state) {
    Observation<double> o;
    o.dt = 0.02;  // [s]
    o.pose = x.pose;
    o.steering = steering_of(x);
    o.target = {true, {x.pose.x + 2 * std::cos(t), x.pose.y + 2 * std::sin(t), 0}, 0.5};
    if (with_obstacles) o.obstacles = &obstacles();
    const auto out = c(o, use_path ? path30() : none, st);
    benchmark::DoNotOptimize(out);
    x = m.integrate(x, out.command, o.dt);
    t += 0.01;
    if (out.status == Status::goal_reached) {
      st = {};
      x = m.make_state({q0.x, q0.y, q0.theta});
    }
  }
}

template <class Model>
static void BM_OrthExpStep(benchmark::State& s) { run<OrthExp<Model>, Model>(s, OrthExp<Model>(presets::lab<Model>()), false); }
BENCHMARK_TEMPLATE(BM_OrthExpStep, Omni<double>);
BENCHMARK_TEMPLATE(BM_OrthExpStep, Unicycle<double>);
BENCHMARK_TEMPLATE(BM_OrthExpStep, Bicycle<double>);
BENCHMARK_TEMPLATE(BM_OrthExpStep, BiSteer<double>);

static void BM_OrthExpWithHeuristicSpeed(benchmark::State& s) {
  const auto c = with_speed_policy(OrthExp<Omni<double>>(presets::lab<Omni<double>>()), HeuristicSpeed<double>{});
  run<std::decay_t<decltype(c)>, Omni<double>>(s, c, false);
}
BENCHMARK(BM_OrthExpWithHeuristicSpeed);

// Object following of a target circling the robot (no path: target mode).
static void BM_OfcStep(benchmark::State& s) {
  run<Ofc<Unicycle<double>>, Unicycle<double>>(s, Ofc<Unicycle<double>>(presets::lab<Unicycle<double>>()), false, false);
}
BENCHMARK(BM_OfcStep);

static void BM_PotentialFieldStep(benchmark::State& s) {
  run<PotentialField<Unicycle<double>>, Unicycle<double>>(s, PotentialField<Unicycle<double>>(presets::lab<Unicycle<double>>()), true);
}
BENCHMARK(BM_PotentialFieldStep);

// DWA: 9 x 21 = 189 samples, each rolled out up to 4 m every 0.1 m (two
// passes), among 2000 obstacle points.
static void BM_DwaStep_9x21(benchmark::State& s) { run<Dwa<Unicycle<double>>, Unicycle<double>>(s, Dwa<Unicycle<double>>(presets::lab<Unicycle<double>>()), true); }
BENCHMARK(BM_DwaStep_9x21);

namespace {
// A field the robot drives through: a 120 m sine (amplitude 1.5 m,
// wavelength 20 m) with 40 posts of 50 points (radius 0.3 m) placed every
// 3 m along it, alternately 1.3 m left and right of the path: passed, not
// blocking (2000 points in all).
const Polyline<double>& field_path() {
  static const Polyline<double> p = shapes::sine<double>(1.5, 20.0, 120.0).value();
  return p;
}
const ObstacleSet<double>& field_posts() {
  static const ObstacleSet<double> set = [] {
    ObstacleSet<double> s;
    s.reserve(2000);
    for (int c = 0; c < 40; ++c) {
      const auto q = field_path().at(3.0 + 3.0 * c);
      const double off = c % 2 == 0 ? 1.3 : -1.3;
      add_post(s, {q.x - std::sin(q.theta) * off, q.y + std::cos(q.theta) * off});
    }
    s.build();
    return s;
  }();
  return set;
}
}  // namespace

// A law driving the field at up to 1.5 m/s (the lab robot's limit), the
// posts passed one after the other; restarted at the end. Counters: the
// mean commanded speed and the share of blocked steps, so that a blocked
// robot (every rollout stopping at its first sample) cannot pass for a
// fast one.
template <class Controller>
static void drive_field(benchmark::State& state, const Controller& law) {
  const Unicycle<double> m = presets::lab<Unicycle<double>>();
  typename Controller::State st;
  const auto q0 = field_path().front();
  auto x = m.make_state({q0.x, q0.y, q0.theta});
  double v_sum = 0;
  long steps = 0, blocked = 0;
  for (auto _ : state) {
    Observation<double> o;
    o.dt = 0.02;  // [s]
    o.pose = x.pose;
    o.obstacles = &field_posts();
    const auto out = law(o, field_path(), st);
    benchmark::DoNotOptimize(out);
    x = m.integrate(x, out.command, o.dt);
    v_sum += out.diag.v;
    ++steps;
    blocked += out.status == Status::blocked ? 1 : 0;
    if (out.status == Status::goal_reached || steps % 20000 == 0) {
      st = {};
      x = m.make_state({q0.x, q0.y, q0.theta});
    }
  }
  state.counters["mean_v"] = v_sum / double(std::max<long>(steps, 1));
  state.counters["blocked"] = double(blocked) / double(std::max<long>(steps, 1));
}

// DWA (defaults: 9 x 21 samples, 4 m horizon every 0.1 m) driving the field.
static void BM_DwaDriving_9x21(benchmark::State& state) {
  drive_field(state, Dwa<Unicycle<double>>(presets::lab<Unicycle<double>>()));
}
BENCHMARK(BM_DwaDriving_9x21);

// PotentialField (defaults) driving the same field (issue 18: <= 2 us with
// 2000 points while the posts are passed).
static void BM_PotentialFieldDriving(benchmark::State& state) {
  drive_field(state, PotentialField<Unicycle<double>>(presets::lab<Unicycle<double>>()));
}
BENCHMARK(BM_PotentialFieldDriving);

static void BM_ObstacleSetRebuild2000(benchmark::State& state) {
  ObstacleSet<double> s;
  s.reserve(4000);
  const auto& src = obstacles();
  for (auto _ : state) {
    s.clear();
    for (std::size_t i = 0; i < src.size(); ++i) s.add(src.point(i));
    s.build();
    benchmark::DoNotOptimize(s.size());
  }
}
BENCHMARK(BM_ObstacleSetRebuild2000);
