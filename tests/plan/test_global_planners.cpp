// SPDX-License-Identifier: MIT
// Tests for plan/grid_planner.hpp (occupancy grid, clearance map, kinematic
// A*) and plan/static_planner.hpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "test_support.hpp"

using namespace pathctl;
using pathctl_test::Rng;

namespace {

// Exact distance from p to the square of cell (ix, iy).
double distance_to_cell(const OccupancyGrid<double>& g, const Vec2<double>& p, int ix, int iy) {
  const Vec2<double> c = g.center(ix, iy);
  const double h = g.resolution() / 2;
  const double dx = std::max(0.0, std::abs(p.x - c.x) - h), dy = std::max(0.0, std::abs(p.y - c.y) - h);
  return std::hypot(dx, dy);
}

OccupancyGrid<double> random_grid(Rng& rng, int boxes) {
  auto g = OccupancyGrid<double>::create(160, 160, 0.1, {0, 0}).value();
  for (int b = 0; b < boxes; ++b) {
    g.mark_box({rng.uniform(2.0, 14.0), rng.uniform(2.0, 14.0)}, rng.uniform(0.2, 1.2), rng.uniform(0.2, 1.2),
               rng.uniform(-1.5, 1.5));
  }
  g.update_clearance();
  return g;
}

}  // namespace

TEST_CASE("Clearance map equals the brute-force distance to the nearest occupied cell", "[grid][property]") {
  Rng rng(801);
  for (int c = 0; c < pathctl_test::count(20); ++c) {
    const int w = rng.integer(1, 40), h = rng.integer(1, 40);
    auto g = OccupancyGrid<double>::create(w, h, 0.2, {-1, 2}).value();
    std::vector<std::pair<int, int>> occ;
    const int n = rng.integer(0, 30);
    for (int i = 0; i < n; ++i) {
      const int ix = rng.integer(0, w - 1), iy = rng.integer(0, h - 1);
      g.set(ix, iy, true);
      occ.push_back({ix, iy});
    }
    g.update_clearance();
    for (int iy = 0; iy < h; ++iy) {
      for (int ix = 0; ix < w; ++ix) {
        double best = std::numeric_limits<double>::max();
        for (const auto& o : occ) best = std::min(best, 0.2 * std::hypot(ix - o.first, iy - o.second));
        if (occ.empty()) {
          REQUIRE(g.clearance(ix, iy) == std::numeric_limits<double>::max());
        } else {
          REQUIRE(g.clearance(ix, iy) == Approx(best).margin(1e-9));
        }
      }
    }
  }
}

TEST_CASE("Kinematic A* paths are collision-free and respect the turning radius", "[astar][property]") {
  Rng rng(802);
  KinematicAStar<double>::Params p;
  p.robot_radius = 0.35;
  p.min_turn_radius = 1.2;
  const KinematicAStar<double> astar(p);
  int found = 0, not_found = 0;
  const int cases = pathctl_test::count(40);
  for (int c = 0; c < cases; ++c) {
    auto g = random_grid(rng, rng.integer(0, 14));
    Pose2<double> start{rng.uniform(1.0, 3.0), rng.uniform(1.0, 15.0), rng.uniform(-3.0, 3.0)};
    Pose2<double> goal{rng.uniform(12.0, 15.0), rng.uniform(1.0, 15.0), 0};
    if (!astar.free(g, start.position()) || !astar.free(g, goal.position())) continue;
    auto r = astar.plan(g, start, goal);
    if (!r) {
      REQUIRE(r.error().code == Status::not_found);
      ++not_found;
      continue;
    }
    ++found;
    const auto& plan = r.value();
    REQUIRE(plan.paths.size() == 1);
    const auto& path = plan.paths.front();
    INFO("case " << c);
    // Starts at the start pose, ends within the goal tolerance.
    REQUIRE(distance(path.front().position(), start.position()) < 1e-9);
    REQUIRE(std::abs(wrap_angle(path.front().theta - start.theta)) < 1e-9);
    REQUIRE(distance(path.back().position(), goal.position()) <= p.goal_tolerance + 1e-9);
    // No shorter than the straight line (the heuristic is a lower bound).
    REQUIRE(plan.length >= distance(start.position(), goal.position()) - p.goal_tolerance - 1e-6);
    // Collision-free: densely along the path, the disc of robot_radius
    // touches no occupied cell (brute force over all cells).
    std::vector<std::pair<int, int>> occ;
    for (int iy = 0; iy < g.height(); ++iy)
      for (int ix = 0; ix < g.width(); ++ix)
        if (g.occupied(ix, iy)) occ.push_back({ix, iy});
    for (double s = 0; s <= path.length(); s += 0.05) {
      const auto q = path.at(s).position();
      double nearest = std::numeric_limits<double>::max();
      for (const auto& o : occ) nearest = std::min(nearest, distance_to_cell(g, q, o.first, o.second));
      REQUIRE(nearest > p.robot_radius);
    }
    // Turning radius: stored curvature and the heading change between
    // samples (finite difference) stay within 1 / min_turn_radius.
    REQUIRE(path.max_abs_curvature() <= 1 / p.min_turn_radius + 1e-9);
    for (Index i = 1; i < path.size(); ++i) {
      const auto a = path.vertex(i - 1), b = path.vertex(i);
      const double ds = distance(a.position(), b.position());
      REQUIRE(std::abs(wrap_angle(b.theta - a.theta)) <= 2 * std::asin(std::min(1.0, ds / (2 * p.min_turn_radius))) + 1e-9);
    }
  }
  REQUIRE(found > cases / 2);
}

TEST_CASE("Kinematic A* turns around with its heading-aware closed set and can reverse", "[astar]") {
  auto g = OccupancyGrid<double>::create(100, 60, 0.1, {0, 0}).value();
  g.update_clearance();
  KinematicAStar<double>::Params p;
  p.goal_heading_tolerance = 0.2;
  // Goal at the start position, facing the other way: the forward search must
  // drive a loop, passing its own cells again with other headings.
  {
    const KinematicAStar<double> astar(p);
    auto r = astar.plan(g, {5, 3, 0}, {5, 3, pi<double>()});
    REQUIRE(r);
    REQUIRE(r.value().paths.size() == 1);
    REQUIRE(std::abs(wrap_angle(r.value().paths.front().back().theta - pi<double>())) <= 0.2 + 1e-9);
    // At least the half circle of the turning radius.
    REQUIRE(r.value().length >= pi<double>() * p.min_turn_radius - 1e-6);
  }
  // Straight back 3 m, facing the same way: with reverse allowed the plan is
  // one reverse sub-path whose travel heading is opposite to the robot's.
  {
    p.allow_reverse = true;
    const KinematicAStar<double> astar(p);
    auto r = astar.plan(g, {6, 3, 0}, {3, 3, 0});
    REQUIRE(r);
    const auto& paths = r.value().paths;
    REQUIRE(paths.size() == 1);
    REQUIRE(paths.front().direction() == Direction::reverse);
    REQUIRE(std::abs(wrap_angle(paths.front().front().theta - pi<double>())) < 1e-9);
    REQUIRE(r.value().length == Approx(3.0).margin(p.goal_tolerance));
  }
}

TEST_CASE("Kinematic A* bad input: clear status and message", "[astar][bad-input]") {
  auto g = OccupancyGrid<double>::create(50, 50, 0.1, {0, 0}).value();
  g.mark_box({2.5, 2.5}, 0.5, 0.5);
  const KinematicAStar<double> astar;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto goal_in = astar.plan(g, {0.8, 0.8, 0}, {2.5, 2.5, 0});
  REQUIRE_FALSE(goal_in);
  REQUIRE(goal_in.error().code == Status::blocked);
  REQUIRE(goal_in.error().message.find("goal") != std::string::npos);
  auto start_in = astar.plan(g, {2.5, 2.5, 0}, {0.8, 0.8, 0});
  REQUIRE_FALSE(start_in);
  REQUIRE(start_in.error().code == Status::blocked);
  REQUIRE(start_in.error().message.find("start") != std::string::npos);
  REQUIRE(astar.plan(g, {nan, 1, 0}, {4, 4, 0}).error().code == Status::invalid_input);
  REQUIRE(astar.plan(g, {1, 1, 0}, {40, 4, 0}).error().code == Status::invalid_input);
  // A wall that closes the map.
  for (int iy = 0; iy < 50; ++iy) g.set(30, iy, true);
  auto closed = astar.plan(g, {0.8, 0.8, 0}, {4.2, 4.2, 0});
  REQUIRE_FALSE(closed);
  REQUIRE(closed.error().code == Status::not_found);
  KinematicAStar<double>::Params bad;
  bad.min_turn_radius = 0;
  REQUIRE(KinematicAStar<double>(bad).plan(g, {1, 1, 0}, {2, 1, 0}).error().code == Status::invalid_params);
  REQUIRE_FALSE(OccupancyGrid<double>::create(0, 10, 0.1));
  REQUIRE_FALSE(OccupancyGrid<double>::create(10, 10, nan));
  OccupancyGrid<double> empty;
  REQUIRE(astar.plan(empty, {1, 1, 0}, {2, 1, 0}).error().code == Status::invalid_params);
}

TEMPLATE_TEST_CASE("Static planner: Figure 6.2 and its sub-paths", "[static]", float, double) {
  using S = TestType;
  using Seg = StaticSegment<S>;
  // Half circle left (r 4 m), 4 m straight, half circle right, 4 m in reverse.
  const std::vector<Seg> segs{Seg::arc(pi<S>(), S(4)), Seg::straight(S(4)), Seg::arc(-pi<S>(), S(4)),
                              Seg::straight(S(-4))};
  auto r = static_plan<S>(Pose2<S>{S(1), S(2), S(0)}, segs, S(0.05));
  REQUIRE(r);
  const auto& paths = r.value();
  REQUIRE(paths.size() == 2);
  REQUIRE(paths[0].direction() == Direction::forward);
  REQUIRE(paths[1].direction() == Direction::reverse);
  REQUIRE(paths[0].length() == Approx(double(2 * pi<S>() * 4 + 4)).epsilon(1e-3));
  REQUIRE(paths[1].length() == Approx(4).epsilon(1e-4));
  // Closed form: after +pi at r 4 from (1, 2, 0): (1, 10, pi); 4 m straight:
  // (-3, 10, pi); -pi at r 4: (-3, 18, 0). Reverse 4 m: (-7, 18), robot
  // heading 0, travel heading pi.
  const S t = pathctl_test::tol<S>(1e-6, 1e-3);
  REQUIRE(paths[0].back().x == Approx(-3).margin(t * 10));
  REQUIRE(paths[0].back().y == Approx(18).margin(t * 10));
  REQUIRE(std::abs(wrap_angle(paths[0].back().theta)) < t * 10);
  REQUIRE(paths[1].front().x == Approx(-3).margin(t * 10));
  REQUIRE(std::abs(wrap_angle(paths[1].front().theta - pi<S>())) < t * 10);
  REQUIRE(paths[1].back().x == Approx(-7).margin(t * 10));
  REQUIRE(paths[1].back().y == Approx(18).margin(t * 10));
  // Curvature: +1/4 on the first arc, -1/4 on the second.
  REQUIRE(paths[0].at(S(3)).kappa == Approx(0.25).margin(1e-4));
  REQUIRE(paths[0].at(S(2) * pi<S>() * S(2) + S(4) + S(3)).kappa == Approx(-0.25).margin(1e-4));

  // A reverse arc: robot heading change +pi/2 driven backwards; the robot
  // ends at heading pi/2 and the travel frame turns the same way.
  auto ra = static_plan<S>(Pose2<S>{}, {Seg::arc(pi<S>() / S(2), S(2), Direction::reverse)});
  REQUIRE(ra);
  const auto end = ra.value().front().back();
  REQUIRE(std::abs(wrap_angle(end.theta + pi<S>() - pi<S>() / S(2))) < t * 10);
  REQUIRE(end.x == Approx(-2).margin(t * 10));
  REQUIRE(end.y == Approx(-2).margin(t * 10));

  // Bad input.
  REQUIRE(static_plan<S>(Pose2<S>{}, {}).error().code == Status::empty_path);
  REQUIRE(static_plan<S>(Pose2<S>{}, {Seg::straight(S(0))}).error().code == Status::invalid_params);
  REQUIRE(static_plan<S>(Pose2<S>{}, {Seg::arc(S(1), S(-2))}).error().code == Status::invalid_params);
  REQUIRE(static_plan<S>(Pose2<S>{std::numeric_limits<S>::quiet_NaN(), S(0), S(0)}, {Seg::straight(S(1))})
              .error()
              .code == Status::invalid_input);
}
