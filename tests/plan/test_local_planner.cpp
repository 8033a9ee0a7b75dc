// SPDX-License-Identifier: MIT
// Tests for plan/local_planner.hpp: collision-freedom in randomized worlds,
// completeness against a brute-force enumeration, constant curvature of the
// restructured path, and the bad-input statuses.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "test_support.hpp"

using namespace pathctl;
using pathctl_test::Rng;

namespace {

template <class S>
Polyline<S> straight_path(S length) {
  return Polyline<S>::create({{S(-2), S(0)}, {length, S(0)}}).value();
}

// Random box-shaped obstacle clusters (perimeter points every 0.1 m) near the
// x axis, none within `keep_out` of the origin.
template <class S>
void random_world(Rng& rng, ObstacleSet<S>& set, int boxes, S keep_out, S x_max) {
  set.clear();
  for (int b = 0; b < boxes; ++b) {
    const S cx = rng.uniform<S>(S(1.5), x_max), cy = rng.uniform<S>(S(-2.5), S(2.5));
    const S hx = rng.uniform<S>(S(0.1), S(0.5)), hy = rng.uniform<S>(S(0.1), S(0.8));
    if (std::hypot(cx, cy) < keep_out + std::hypot(hx, hy)) continue;
    for (S t = -hx; t <= hx; t += S(0.1)) {
      set.add({cx + t, cy - hy});
      set.add({cx + t, cy + hy});
    }
    for (S t = -hy; t <= hy; t += S(0.1)) {
      set.add({cx - hx, cy + t});
      set.add({cx + hx, cy + t});
    }
  }
  set.build();
}

// Poses along the emitted path, interpolated every `ds` metres.
template <class S>
std::vector<Pose2<S>> dense_poses(const Polyline<S>& p, S ds) {
  std::vector<Pose2<S>> out;
  for (S s = S(0); s <= p.length(); s += ds) {
    const PathPoint<S> q = p.at(s);
    out.push_back({q.x, q.y, q.theta});
  }
  return out;
}

}  // namespace

TEMPLATE_TEST_CASE("Planned paths never intersect the inflated obstacles", "[planner][property]", float, double) {
  using S = TestType;
  Rng rng(701);
  const auto global = straight_path<S>(S(30));
  LocalPlanner<Bicycle<S>> planner({}, pathctl_test::robot<Bicycle<S>>());
  typename LocalPlanner<Bicycle<S>>::Workspace ws;
  ObstacleSet<S> set;
  set.reserve(4000);
  int planned = 0, restructured = 0, blocked = 0;
  const int cases = pathctl_test::count(150);
  for (int c = 0; c < cases; ++c) {
    random_world<S>(rng, set, rng.integer(0, 12), S(1.3), S(14));
    const Pose2<S> start{S(0), rng.uniform<S>(S(-0.8), S(0.8)), rng.uniform<S>(S(-0.5), S(0.5))};
    const S speed = rng.uniform<S>(S(0), S(3));
    const Status st = planner.plan(start, speed, global, set, ws);
    if (st == Status::blocked) {
      ++blocked;
      REQUIRE(ws.path.empty());
      continue;
    }
    REQUIRE((st == Status::ok || st == Status::fallback));
    ++planned;
    restructured += ws.restructured ? 1 : 0;
    // The planner keeps the footprint grown by 0.55 m clear of every point;
    // check densely against the footprint grown by 0.4 m (the sampling of
    // the edges at 0.1 m allows corners to sweep a few centimetres between
    // checks).
    Footprint<S> f = planner.params().footprint;
    f.margin += S(0.4);
    for (const auto& q : dense_poses(ws.path, S(0.02))) {
      INFO("case " << c << " pose " << q.x << ", " << q.y << ", " << q.theta);
      REQUIRE_FALSE(set.collides(f, q, S(0)));
    }
    // It starts at the robot and stays in the corridor.
    REQUIRE(distance(ws.path.front().position(), start.position()) < S(1e-4));
    for (const auto& q : dense_poses(ws.path, S(0.1))) REQUIRE(std::abs(q.y) <= planner.params().corridor + S(1e-3));
  }
  // The worlds are not all trivially blocked or trivially free.
  REQUIRE(planned > cases / 2);
  REQUIRE(restructured > 0);
}

TEMPLATE_TEST_CASE("Restructured paths have constant curvature", "[planner]", float, double) {
  using S = TestType;
  Rng rng(702);
  const auto global = Polyline<S>::create({{S(0), S(0)}, {S(6), S(0)}, {S(12), S(3)}, {S(20), S(3)}}).value();
  LocalPlanner<SkidSteer<S>> planner({}, pathctl_test::robot<SkidSteer<S>>());
  typename LocalPlanner<SkidSteer<S>>::Workspace ws;
  ObstacleSet<S> set;
  set.reserve(4000);
  int checked = 0;
  for (int c = 0; c < pathctl_test::count(60); ++c) {
    random_world<S>(rng, set, rng.integer(0, 4), S(1.5), S(10));
    const Pose2<S> start{rng.uniform<S>(S(0), S(5)), rng.uniform<S>(S(-1), S(1)), rng.uniform<S>(S(-0.6), S(0.6))};
    if (planner.plan(start, S(1.5), global, set, ws) != Status::ok) continue;
    REQUIRE(ws.restructured);
    ++checked;
    const S k = ws.path.front().kappa;
    REQUIRE(std::abs(k) <= std::tan(planner.params().max_steer) / planner.params().wheelbase + S(1e-3));
    // Geometry: every sample lies on the circle of curvature k tangent to the
    // start pose (or on the line for k = 0).
    for (const auto& q : dense_poses(ws.path, S(0.05))) {
      const Vec2<S> b = to_body(start, q.position());
      const S dev = std::abs(k) > S(1e-6) ? std::abs(std::hypot(b.x, b.y - S(1) / k) - std::abs(S(1) / k))
                                         : std::abs(b.y);
      REQUIRE(dev < pathctl_test::tol<S>(1e-6, 2e-3) * (S(1) + std::abs(S(1) / (std::abs(k) + S(1e-3)))) + S(2e-3));
    }
    for (Index i = 0; i < ws.path.size(); ++i) REQUIRE(ws.path.vertex(i).kappa == Approx(double(k)).margin(1e-6));
  }
  REQUIRE(checked > 10);
}

// Brute force: every sequence of `depth` successors (straight, left, right)
// with the planner's step and constraints. True when one reaches full depth.
template <class S>
bool brute_force_passable(const LocalPlanner<Bicycle<S>>& planner, const Pose2<S>& start, S speed,
                          const Polyline<S>& global, const ObstacleSet<S>& set, int depth) {
  const auto& p = planner.params();
  const S len = clamp(speed * p.update_interval, p.min_step, p.max_step);
  const S km = std::tan(p.max_steer) / p.wheelbase;
  Footprint<S> f = p.footprint;
  f.margin += p.safety;
  f.front_margin_per_speed += p.front_margin_per_speed;
  const int n = static_cast<int>(std::ceil(len / p.sample_spacing));
  int total = 1;
  for (int i = 0; i < depth; ++i) total *= 3;
  for (int code = 0; code < total; ++code) {
    Pose2<S> q = start;
    bool ok = true;
    int c = code;
    for (int d = 0; d < depth && ok; ++d) {
      const S k = (c % 3 == 0) ? S(0) : (c % 3 == 1 ? km : -km);
      c /= 3;
      for (int i = 1; i <= n && ok; ++i) {
        const Pose2<S> r = integrate_twist(q, Twist2<S>{S(1), S(0), k}, len * S(i) / S(n));
        ok = !set.collides(f, r, speed);
      }
      q = integrate_twist(q, Twist2<S>{S(1), S(0), k}, len);
      ok = ok && global.project_global(q.position()).distance <= p.corridor;
    }
    if (ok) return true;
  }
  return false;
}

TEST_CASE("The planner finds a path whenever brute force finds the corridor passable", "[planner][property]") {
  using S = double;
  Rng rng(703);
  const auto global = straight_path<S>(S(30));
  typename LocalPlanner<Bicycle<S>>::Params p;
  p.depth = 5;
  p.max_nodes = 400;
  LocalPlanner<Bicycle<S>> planner(p, pathctl_test::robot<Bicycle<S>>());
  typename LocalPlanner<Bicycle<S>>::Workspace ws;
  ObstacleSet<S> set;
  set.reserve(4000);
  int passable = 0, impassable = 0;
  for (int c = 0; c < pathctl_test::count(200); ++c) {
    random_world<S>(rng, set, rng.integer(2, 14), S(1.3), S(6));
    const Pose2<S> start{S(0), rng.uniform<S>(S(-0.5), S(0.5)), rng.uniform<S>(S(-0.4), S(0.4))};
    const S speed = rng.uniform<S>(S(0.5), S(2));
    const bool bf = brute_force_passable(planner, start, speed, global, set, p.depth);
    const Status st = planner.plan(start, speed, global, set, ws);
    INFO("case " << c);
    if (bf) {
      ++passable;
      REQUIRE((st == Status::ok || st == Status::fallback));
      // The tree reached the full depth (a tree path of depth 5 exists).
      REQUIRE(ws.depth_reached == p.depth);
    } else {
      ++impassable;
      REQUIRE(ws.depth_reached < p.depth);
    }
  }
  REQUIRE(passable > 20);
  REQUIRE(impassable > 5);
}

TEMPLATE_TEST_CASE("Local planner bad input gives a clear status", "[planner][bad-input]", float, double) {
  using S = TestType;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const auto global = straight_path<S>(S(20));
  LocalPlanner<Bicycle<S>> planner({}, pathctl_test::robot<Bicycle<S>>());
  typename LocalPlanner<Bicycle<S>>::Workspace ws;
  ObstacleSet<S> set;
  set.reserve(100);
  set.build();

  SECTION("empty global path") {
    REQUIRE(planner.plan(Pose2<S>{}, S(1), Polyline<S>{}, set, ws) == Status::empty_path);
    REQUIRE(ws.path.empty());
  }
  SECTION("non-finite pose or speed") {
    REQUIRE(planner.plan(Pose2<S>{nan, S(0), S(0)}, S(1), global, set, ws) == Status::invalid_input);
    REQUIRE(planner.plan(Pose2<S>{}, nan, global, set, ws) == Status::invalid_input);
    REQUIRE(ws.path.empty());
  }
  SECTION("invalid parameters") {
    typename LocalPlanner<Bicycle<S>>::Params p;
    p.depth = 0;
    REQUIRE(LocalPlanner<Bicycle<S>>(p, pathctl_test::robot<Bicycle<S>>()).plan(Pose2<S>{}, S(1), global, set, ws) == Status::invalid_params);
    p = {};
    p.max_step = nan;
    REQUIRE_FALSE(LocalPlanner<Bicycle<S>>(p, pathctl_test::robot<Bicycle<S>>()).valid());
  }
  SECTION("robot already in collision") {
    set.clear();
    set.add({S(0.1), S(0.05)});
    set.build();
    REQUIRE(planner.plan(Pose2<S>{}, S(1), global, set, ws) == Status::blocked);
    REQUIRE(ws.in_collision);
    REQUIRE(ws.path.empty());
  }
  SECTION("wall across the corridor") {
    set.clear();
    for (S y = S(-4); y <= S(4); y += S(0.1)) set.add({S(1.2), y});
    set.build();
    REQUIRE(planner.plan(Pose2<S>{}, S(1), global, set, ws) == Status::blocked);
    REQUIRE_FALSE(ws.in_collision);
    REQUIRE(ws.path.empty());
    // Further away: a path that stops short of it.
    set.clear();
    for (S y = S(-4); y <= S(4); y += S(0.1)) set.add({S(2.5), y});
    set.build();
    const Status st = planner.plan(Pose2<S>{}, S(1), global, set, ws);
    REQUIRE((st == Status::ok || st == Status::fallback));
    REQUIRE(ws.path.back().x < S(2.5) - S(0.35) - S(0.55));
  }
  SECTION("goal inside an obstacle") {
    const auto short_path = straight_path<S>(S(3.5));
    set.clear();
    for (S y = S(-0.3); y <= S(0.3); y += S(0.1)) set.add({S(3.5), y});
    set.build();
    REQUIRE(planner.plan(Pose2<S>{}, S(1), short_path, set, ws) == Status::not_found);
    REQUIRE(ws.goal_blocked);
    // The partial path stops short of the obstacle.
    REQUIRE_FALSE(ws.path.empty());
    Footprint<S> f = planner.params().footprint;
    for (const auto& q : dense_poses(ws.path, S(0.02))) REQUIRE_FALSE(set.collides(f, q, S(0)));
    // Far from the goal it plans normally and only flags it.
    const auto long_path = straight_path<S>(S(30));
    set.clear();
    for (S y = S(-0.3); y <= S(0.3); y += S(0.1)) set.add({S(30), y});
    set.build();
    REQUIRE(planner.plan(Pose2<S>{}, S(1), long_path, set, ws) == Status::ok);
    REQUIRE(ws.goal_blocked);
  }
  SECTION("NaN obstacle points are rejected and do not change the plan") {
    set.clear();
    set.add({S(3), S(0.2)});
    set.build();
    REQUIRE(planner.plan(Pose2<S>{}, S(1), global, set, ws) == Status::ok);
    const S k_clean = ws.path.front().kappa;
    set.clear();
    set.add({S(3), S(0.2)});
    REQUIRE_FALSE(set.add({nan, S(1)}));
    REQUIRE_FALSE(set.add({S(1), std::numeric_limits<S>::infinity()}));
    set.build();
    REQUIRE(set.rejected() == 2);
    REQUIRE(planner.plan(Pose2<S>{}, S(1), global, set, ws) == Status::ok);
    REQUIRE(ws.path.front().kappa == k_clean);
  }
}

TEMPLATE_TEST_CASE("Local path in the robot frame", "[planner]", float, double) {
  using S = TestType;
  const auto global = straight_path<S>(S(20));
  typename LocalPlanner<Bicycle<S>>::Params p;
  p.frame = PathFrame::robot;
  LocalPlanner<Bicycle<S>> planner(p, pathctl_test::robot<Bicycle<S>>());
  typename LocalPlanner<Bicycle<S>>::Workspace ws;
  ObstacleSet<S> set;
  set.reserve(10);
  set.build();
  const Pose2<S> start{S(1), S(0.5), S(0.3)};
  REQUIRE(planner.plan(start, S(1), global, set, ws) == Status::ok);
  REQUIRE(ws.path.front().x == Approx(0).margin(1e-5));
  REQUIRE(ws.path.front().y == Approx(0).margin(1e-5));
  REQUIRE(ws.path.front().theta == Approx(0).margin(1e-5));
  // Heading back towards the global path (y = 0): a right turn in the robot frame.
  REQUIRE(ws.path.back().y < S(0));
}

TEMPLATE_TEST_CASE("Search orders all find a path; A* with its goal test expands fewer nodes than breadth-first", "[planner]", float, double) {
  using S = TestType;
  Rng rng(704);
  const auto global = straight_path<S>(S(30));
  ObstacleSet<S> set;
  set.reserve(4000);
  long exp_astar = 0, exp_bfs = 0;
  for (int c = 0; c < pathctl_test::count(30); ++c) {
    random_world<S>(rng, set, rng.integer(1, 6), S(1.5), S(10));
    const Pose2<S> start{S(0), rng.uniform<S>(S(-0.5), S(0.5)), S(0)};
    Status sts[3];
    int i = 0;
    for (SearchOrder o : {SearchOrder::a_star, SearchOrder::breadth_first, SearchOrder::greedy}) {
      typename LocalPlanner<Bicycle<S>>::Params p;
      p.order = o;
      p.max_nodes = 4000;
      p.stop_at_first_leaf = true;
      typename LocalPlanner<Bicycle<S>>::Workspace ws;
      sts[i++] = LocalPlanner<Bicycle<S>>(p, pathctl_test::robot<Bicycle<S>>()).plan(start, S(1), global, set, ws);
      if (o == SearchOrder::a_star) exp_astar += ws.expanded;
      if (o == SearchOrder::breadth_first) exp_bfs += ws.expanded;
    }
    // Same reachable set: all blocked or none.
    REQUIRE((sts[0] == Status::blocked) == (sts[1] == Status::blocked));
    REQUIRE((sts[0] == Status::blocked) == (sts[2] == Status::blocked));
  }
  REQUIRE(exp_astar < exp_bfs / 2);
}
