// SPDX-License-Identifier: MIT
// Closed-loop tests of the compositions: PlannedFollower (local planner +
// HBZ) on the chapter-5 oval, TargetFollower (A* + local planner +
// HbzFollow) behind a moving target, and their bad-input statuses.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "pathctl/sim/sim.hpp"
#include "test_support.hpp"

using namespace pathctl;

TEST_CASE("LocalPlanner + Hbz drive the chapter-5 oval without touching a box", "[planned][closed-loop]") {
  const auto sc = sim::scenarios::chapter5_oval<double>();
  LocalPlanner<SkidSteer<double>>::Params lp;
  lp.footprint = sc.footprint;
  Hbz<SkidSteer<double>>::Params hp;
  hp.v_max = 2.5;
  hp.max_omega = sc.max_omega;
  const PlannedFollower<LocalPlanner<SkidSteer<double>>, Hbz<SkidSteer<double>>> c(
      LocalPlanner<SkidSteer<double>>(lp, sc.nominal), Hbz<SkidSteer<double>>(sc.nominal, hp));
  auto plant = sc.make_plant().value();
  const auto r = sim::run(c, plant, sc.route, sc.run_config());
  REQUIRE(r.metrics.completed);
  REQUIRE(r.metrics.collisions == 0);
  REQUIRE(r.metrics.min_clearance > 0.3);
  REQUIRE(r.metrics.mean_speed > 1.7);  // the thesis: 1.95 m/s on the real robot
  // The same without the planner runs over the boxes: the test can fail.
  auto plant2 = sc.make_plant().value();
  const auto bare = sim::run(Hbz<SkidSteer<double>>(sc.nominal, hp), plant2, sc.route, sc.run_config());
  REQUIRE(bare.metrics.collisions > 0);
}

TEST_CASE("PlannedFollower bad input and a boxed-in robot give a stop with a clear status", "[planned][bad-input]") {
  using C = PlannedFollower<LocalPlanner<SkidSteer<double>>, Hbz<SkidSteer<double>>>;
  const C c(LocalPlanner<SkidSteer<double>>({}, pathctl_test::robot<SkidSteer<double>>()), Hbz<SkidSteer<double>>(pathctl_test::robot<SkidSteer<double>>()));
  const auto path = shapes::line<double>(10.0).value();
  C::State st;
  Observation<double> o;
  o.dt = 0.02;  // [s]
  o.pose = {std::numeric_limits<double>::quiet_NaN(), 0, 0};
  auto out = c(o, path, st);
  REQUIRE(out.status == Status::invalid_input);
  REQUIRE(out.command.left == 0.0);
  REQUIRE(out.command.right == 0.0);
  o.pose = {};
  REQUIRE(c(o, Polyline<double>{}, st).status == Status::empty_path);
  // A ring of points around the robot.
  ObstacleSet<double> ring;
  ring.reserve(200);
  for (int k = 0; k < 100; ++k) ring.add({0.9 * std::cos(0.0628 * k), 0.9 * std::sin(0.0628 * k)});
  ring.build();
  o.obstacles = &ring;
  st = {};
  out = c(o, path, st);
  REQUIRE(out.status == Status::blocked);
  REQUIRE(out.command.left == 0.0);
  REQUIRE(out.command.right == 0.0);
  // Invalid parameters.
  C::Params bad;
  bad.replan_period = 0;
  REQUIRE(C(LocalPlanner<SkidSteer<double>>({}, pathctl_test::robot<SkidSteer<double>>()), Hbz<SkidSteer<double>>(pathctl_test::robot<SkidSteer<double>>()), bad)(Observation<double>{}, path, st).status ==
          Status::invalid_params);
}

TEST_CASE("TargetFollower keeps the following distance behind a moving target around an obstacle",
          "[target][closed-loop]") {
  using TF = TargetFollower<SkidSteer<double>>;
  const auto sc = sim::scenarios::reference<double>();
  LocalPlanner<SkidSteer<double>>::Params lp;
  lp.footprint = sc.footprint;
  HbzFollow<SkidSteer<double>>::Params fp;
  fp.hbz.v_max = 2.5;
  fp.distance = 3.0;
  TF::Params tp;
  tp.astar.robot_radius = 0.3;
  const TF tf(LocalPlanner<SkidSteer<double>>(lp, sc.nominal), HbzFollow<SkidSteer<double>>(sc.nominal, fp), tp);
  // The target walks along y = 0 at 1.5 m/s; a box stands on its track at x = 12 (it
  // steps around it, the robot must plan around it too).
  ObstacleSet<double> set;
  set.reserve(400);
  for (int k = 0; k < 40; ++k) {
    const double u = -0.3 + 0.6 * (k % 10) / 9.0;
    set.add(k < 10 ? Vec2<double>{12 - 0.3, 0.8 + u} : k < 20 ? Vec2<double>{12 + 0.3, 0.8 + u}
                     : k < 30 ? Vec2<double>{12 + u, 0.5} : Vec2<double>{12 + u, 1.1});
  }
  set.build();
  auto target_at = [](double t) {
    const double x = 4 + 1.5 * std::max(0.0, t);
    const double y = std::abs(x - 12) < 2.5 ? -0.9 * std::cos((x - 12) / 2.5 * 1.5708) : 0.0;
    return Pose2<double>{x, y, 0};
  };
  SkidSteer<double> m = sc.nominal;
  auto x = m.make_state(Pose2<double>{0, 0.3, 0});
  TF::State st;
  TreadSpeeds<double> last{0, 0};
  double worst_late = 0, min_clear = 1e9;
  Footprint<double> f = sc.footprint;
  for (int k = 0; k < 1500; ++k) {
    const double t = 0.02 * k;
    Observation<double> o;
    o.dt = 0.02;  // [s]
    o.pose = x.pose;
    o.twist = m.body_twist(x, last);
    o.obstacles = &set;
    o.target = {true, target_at(t), 1.5};
    const auto out = tf(o, st);
    REQUIRE(is_operational(out.status));
    last = out.command;
    x = m.integrate(x, out.command, 0.02);
    min_clear = std::min(min_clear, set.clearance(f, x.pose));
    if (t > 10) worst_late = std::max(worst_late, std::abs(distance(x.pose.position(), target_at(t).position()) - 3.0));
  }
  REQUIRE(st.global_plans > 20);
  REQUIRE(min_clear > 0.1);
  REQUIRE(worst_late < 1.0);
  // Target lost: the robot drives to the end of the last global path and stops.
  for (int k = 0; k < 500; ++k) {
    Observation<double> o;
    o.dt = 0.02;  // [s]
    o.pose = x.pose;
    o.obstacles = &set;
    const auto out = tf(o, st);
    x = m.integrate(x, out.command, 0.02);
  }
  Observation<double> o;
  o.dt = 0.02;  // [s]
  o.pose = x.pose;
  const auto out = tf(o, st);
  REQUIRE(out.command.left == Approx(0).margin(1e-9));
  REQUIRE(out.command.right == Approx(0).margin(1e-9));
  o.pose.theta = std::numeric_limits<double>::infinity();
  REQUIRE(tf(o, st).status == Status::invalid_input);
}
