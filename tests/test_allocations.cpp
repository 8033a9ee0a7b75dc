// SPDX-License-Identifier: MIT
// Zero allocations per control step: a counting global operator new and
// Eigen's runtime malloc check around steps of every controller.
#define EIGEN_RUNTIME_NO_MALLOC
#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "test_support.hpp"

#include "alloc_counter.hpp"

using namespace pathctl;

namespace {

// Run `steps` control steps with allocation counting on; return the count.
template <class Controller, class Model, class Path>
long allocations_in_steps(const Controller& c, const Model& m, const Path& path, int steps,
                          const ObstacleSet<typename Model::Scalar>* points = nullptr) {
  using S = typename Model::Scalar;
  typename Controller::State st{};
  const PathPoint<S> p0 = path.at(S(0));
  auto x = m.make_state(Pose2<S>{p0.x + S(0.1), p0.y + S(0.1), p0.theta});
  Eigen::internal::set_is_malloc_allowed(false);
  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < steps; ++k) {
    Observation<S> o;
    o.dt = S(0.02);  // [s]
    o.pose = x.pose;
    o.steering = steering_of(x);
    const PathPoint<S> ahead = path.at(S(0.02) * S(k) + S(3));
    o.target = {true, {ahead.x, ahead.y, ahead.theta}, S(1)};
    o.obstacle = {true, S(1.5), S(0.3)};
    o.obstacles = points;
    const auto out = c(o, path, st);
    x = m.integrate(x, out.command, o.dt);
  }
  g_counting = false;
  Eigen::internal::set_is_malloc_allowed(true);
  return g_allocations.load();
}

}  // namespace

TEMPLATE_TEST_CASE("A control step allocates nothing", "[alloc]", float, double) {
  using S = TestType;
  const auto path = shapes::lemniscate<S>(S(22.15), 2).value();
  // The counter works: a vector allocates.
  g_allocations = 0;
  g_counting = true;
  { std::vector<int> v(10); (void)v; }
  g_counting = false;
  REQUIRE(g_allocations.load() == 1);

  REQUIRE(allocations_in_steps(PurePursuit<Unicycle<S>>(pathctl_test::robot<Unicycle<S>>()), pathctl_test::robot<Unicycle<S>>(), path, 500) == 0);
  REQUIRE(allocations_in_steps(PurePursuit<SkidSteer<S>>(pathctl_test::robot<SkidSteer<S>>()), pathctl_test::robot<SkidSteer<S>>(), path, 500) == 0);
  REQUIRE(allocations_in_steps(PurePursuit<Bicycle<S>>(pathctl_test::robot<Bicycle<S>>()), pathctl_test::robot<Bicycle<S>>(), path, 500) == 0);
  REQUIRE(allocations_in_steps(PurePursuit<BiSteer<S>>(pathctl_test::robot<BiSteer<S>>()), pathctl_test::robot<BiSteer<S>>(), path, 500) == 0);
  REQUIRE(allocations_in_steps(PurePursuit<Omni<S>>(pathctl_test::robot<Omni<S>>()), pathctl_test::robot<Omni<S>>(), path, 500) == 0);
  REQUIRE(allocations_in_steps(Hbz<SkidSteer<S>>(pathctl_test::robot<SkidSteer<S>>()), pathctl_test::robot<SkidSteer<S>>(), path, 500) == 0);
  REQUIRE(allocations_in_steps(HbzDynamic<SkidSteer<S>>(pathctl_test::robot<SkidSteer<S>>()), pathctl_test::robot<SkidSteer<S>>(), path, 500) == 0);
  REQUIRE(allocations_in_steps(HbzFollow<SkidSteer<S>>(pathctl_test::robot<SkidSteer<S>>()), pathctl_test::robot<SkidSteer<S>>(), path, 500) == 0);
  REQUIRE(allocations_in_steps(Slpinl<Unicycle<S>>(pathctl_test::robot<Unicycle<S>>()), pathctl_test::robot<Unicycle<S>>(), path, 500) == 0);
  REQUIRE(allocations_in_steps(Slpinl<SkidSteer<S>>(pathctl_test::robot<SkidSteer<S>>()), pathctl_test::robot<SkidSteer<S>>(), path, 500) == 0);
  REQUIRE(allocations_in_steps(Stanley<Bicycle<S>>(pathctl_test::robot<Bicycle<S>>()), pathctl_test::robot<Bicycle<S>>(), path, 500) == 0);
  REQUIRE(allocations_in_steps(Stanley<BiSteer<S>>(pathctl_test::robot<BiSteer<S>>()), pathctl_test::robot<BiSteer<S>>(), path, 500) == 0);
  REQUIRE(allocations_in_steps(InputScaling<Unicycle<S>>(pathctl_test::robot<Unicycle<S>>()), pathctl_test::robot<Unicycle<S>>(), path, 500) == 0);
  REQUIRE(allocations_in_steps(InputScaling<Bicycle<S>>(pathctl_test::robot<Bicycle<S>>()), pathctl_test::robot<Bicycle<S>>(), path, 500) == 0);
  REQUIRE(allocations_in_steps(InputScaling<BiSteer<S>>(pathctl_test::robot<BiSteer<S>>()), pathctl_test::robot<BiSteer<S>>(), path, 500) == 0);
  REQUIRE(allocations_in_steps(AckermannPid<Bicycle<S>>(pathctl_test::robot<Bicycle<S>>()), pathctl_test::robot<Bicycle<S>>(), path, 500) == 0);
  // PBR runs its EKF (Eigen, fixed size) every step.
  REQUIRE(allocations_in_steps(Pbr<SkidSteer<S>>(pathctl_test::robot<SkidSteer<S>>()), pathctl_test::robot<SkidSteer<S>>(), path, 500) == 0);
  // The obstacle laws among posts beside the path: Dwa collects the cells
  // near the robot into its State each step, PotentialField rolls out its
  // arcs; neither allocates.
  ObstacleSet<S> posts;
  posts.reserve(2000);
  for (int c = 0; c < 30; ++c) {
    const PathPoint<S> q = path.at(S(1.5) * S(c) + S(2));
    const S off = c % 2 == 0 ? S(1.2) : S(-1.2);
    for (int k = 0; k < 40; ++k) {
      const S a = S(0.157) * S(k);
      posts.add({q.x - std::sin(q.theta) * off + S(0.25) * std::cos(a), q.y + std::cos(q.theta) * off + S(0.25) * std::sin(a)});
    }
  }
  posts.build();
  REQUIRE(allocations_in_steps(Dwa<Unicycle<S>>(pathctl_test::robot<Unicycle<S>>()), pathctl_test::robot<Unicycle<S>>(), path, 500, &posts) == 0);
  REQUIRE(allocations_in_steps(Dwa<Bicycle<S>>(pathctl_test::robot<Bicycle<S>>()), pathctl_test::robot<Bicycle<S>>(), path, 300, &posts) == 0);
  REQUIRE(allocations_in_steps(PotentialField<Unicycle<S>>(pathctl_test::robot<Unicycle<S>>()), pathctl_test::robot<Unicycle<S>>(), path, 500, &posts) == 0);
}

TEMPLATE_TEST_CASE("A local replan after the first allocates nothing", "[alloc][planner]", float, double) {
  using S = TestType;
  const auto global = shapes::oval<S>(S(10), S(5), 1).value();
  ObstacleSet<S> set;
  set.reserve(2000);
  for (int i = 0; i < 2000; ++i) {
    const PathPoint<S> q = global.at(global.length() * S(i) / S(2000));
    const S side = (i % 2 ? S(1) : S(-1)) * (S(1.6) + S(0.001) * S(i % 97));
    set.add({q.x - side * std::sin(q.theta), q.y + side * std::cos(q.theta)});
  }
  set.build();
  LocalPlanner<SkidSteer<S>> planner({}, pathctl_test::robot<SkidSteer<S>>());
  typename LocalPlanner<SkidSteer<S>>::Workspace ws;
  const PathPoint<S> p0 = global.at(S(1));
  REQUIRE(planner.plan(Pose2<S>{p0.x, p0.y, p0.theta}, S(1), global, set, ws) != Status::invalid_params);
  g_allocations = 0;
  g_counting = true;
  int planned = 0;
  for (int k = 0; k < 50; ++k) {
    const PathPoint<S> q = global.at(S(0.5) * S(k) + S(1));
    const Status st = planner.plan(Pose2<S>{q.x, q.y + S(0.05), q.theta}, S(0.5) + S(0.04) * S(k), global, set, ws);
    planned += (st == Status::ok || st == Status::fallback) ? 1 : 0;
    // Rebuilding the obstacle set each cycle does not allocate either.
    set.build();
  }
  g_counting = false;
  REQUIRE(g_allocations.load() == 0);
  REQUIRE(planned > 40);

  // The composed controller: steps (with replans every 0.2 s) after the first.
  using Composite = PlannedFollower<LocalPlanner<SkidSteer<S>>, HbzFollow<SkidSteer<S>>>;
  Composite c(planner, HbzFollow<SkidSteer<S>>(pathctl_test::robot<SkidSteer<S>>()));
  typename Composite::State st;
  SkidSteer<S> m = pathctl_test::robot<SkidSteer<S>>();
  auto x = m.make_state(Pose2<S>{p0.x, p0.y, p0.theta});
  long allocs = 0;
  for (int k = 0; k < 300; ++k) {
    Observation<S> o;
    o.dt = S(0.02);  // [s]
    o.pose = x.pose;
    o.obstacles = &set;
    if (k == 1) {
      g_allocations = 0;
      g_counting = true;
    }
    const auto out = c(o, global, st);
    x = m.integrate(x, out.command, o.dt);
  }
  g_counting = false;
  allocs = g_allocations.load();
  REQUIRE(allocs == 0);
  REQUIRE(st.replans > 10);
}

// Issue 15.7: when the first steps fail their precheck (dt = 0 here), the
// first valid step must not be the one that allocates the planner's
// workspace. The first call reserves it whatever its outcome; reserve()
// does it explicitly.
TEMPLATE_TEST_CASE("PlannedFollower allocates nothing after its first call, even when that call is rejected",
                   "[alloc][planned][issue15]", float, double) {
  using S = TestType;
  const auto global = shapes::oval<S>(S(10), S(3)).value();
  ObstacleSet<S> set;
  set.reserve(64);
  set.add({S(4), S(0.2)});
  set.build();
  using Composite = PlannedFollower<LocalPlanner<SkidSteer<S>>, Hbz<SkidSteer<S>>>;
  const Composite c(LocalPlanner<SkidSteer<S>>({}, pathctl_test::robot<SkidSteer<S>>()), Hbz<SkidSteer<S>>(pathctl_test::robot<SkidSteer<S>>()));
  for (bool explicit_reserve : {false, true}) {
    typename Composite::State st;
    if (explicit_reserve) c.reserve(st);
    SkidSteer<S> m = pathctl_test::robot<SkidSteer<S>>();
    auto x = m.make_state(Pose2<S>{0, S(-3), 0});
    long allocs = 0;
    for (int k = 0; k < 200; ++k) {
      Observation<S> o;
      o.pose = x.pose;
      o.obstacles = &set;
      o.dt = k < 3 ? S(0) : S(0.02);  // three rejected calls first
      if (k == (explicit_reserve ? 0 : 1)) {
        g_allocations = 0;
        g_counting = true;
      }
      const auto out = c(o, global, st);
      if (k < 3) REQUIRE(out.status == Status::invalid_input);
      x = m.integrate(x, out.command, S(0.02));
    }
    g_counting = false;
    allocs = g_allocations.load();
    INFO("explicit reserve: " << explicit_reserve);
    REQUIRE(allocs == 0);
    REQUIRE(st.replans > 5);
  }
}
