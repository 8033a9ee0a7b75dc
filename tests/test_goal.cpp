// SPDX-License-Identifier: MIT
// One goal definition and no silent stall (issue 13.3). Every controller on
// every model it supports, from starts on the path, beside it, facing
// backwards, beside the end and beyond the end: no run of more than 50
// steps (1 s at 50 Hz) answers Status::ok with a command that does not move
// the robot; a robot beside or beyond the end is driven back onto it when it
// can turn in place, and a car is told unreachable_goal (never ok with a
// stop, never goal_reached far from the end).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "pathctl/pathctl.hpp"
#include "test_support.hpp"

using namespace pathctl;

namespace {

using pathctl_test::robot;

struct Run {
  int longest_ok_stall{0};  // longest run of ok steps whose command does not move the robot
  Status last{Status::ok};
  int steps{0};
  double end_distance{0};
};

template <class Law, class Model>
Run drive(const Law& law, const Model& m, const Polyline<double>& path, Pose2<double> start, int steps = 1500) {
  Run r;
  typename Law::State st;
  auto x = m.make_state(start);
  auto last = m.stop(x);
  int stall = 0;
  for (int k = 0; k < steps; ++k) {
    Observation<double> o;
    o.dt = 0.02;  // [s]
    o.pose = x.pose;
    o.twist = m.body_twist(x, last);  // measured = the motion of the last command
    o.steering = steering_of(x);
    const auto out = law(o, path, st);
    r.last = out.status;
    r.steps = k + 1;
    const auto tw = m.body_twist(x, out.command);
    const bool moves = std::abs(tw.vx) + std::abs(tw.vy) + std::abs(tw.omega) > 1e-6;
    stall = (out.status == Status::ok && !moves) ? stall + 1 : 0;
    r.longest_ok_stall = std::max(r.longest_ok_stall, stall);
    if (!is_operational(out.status)) break;  // goal_reached, unreachable_goal, ...: the run ends
    x = m.integrate(x, out.command, 0.02);
    last = out.command;
  }
  const auto b = path.back();
  r.end_distance = std::hypot(x.pose.x - b.x, x.pose.y - b.y);
  return r;
}

// Every start of the test on `path`: on it, 0.6 m beside, facing against it,
// beside the end (2 m), beyond the end (3 m past, 2 m aside).
std::vector<std::pair<const char*, Pose2<double>>> starts(const Polyline<double>& path) {
  const auto a = path.at(0.5), e = path.back();
  const double c = std::cos(e.theta), s = std::sin(e.theta);
  return {
      {"on the path", {a.x, a.y, a.theta}},
      {"0.6 m beside", {a.x - 0.6 * std::sin(a.theta), a.y + 0.6 * std::cos(a.theta), a.theta}},
      {"facing backwards", {a.x, a.y, a.theta + 3.0}},
      {"beside the end", {e.x - 2.0 * s, e.y + 2.0 * c, e.theta}},
      {"beyond the end", {e.x + 3.0 * c - 2.0 * s, e.y + 3.0 * s + 2.0 * c, e.theta}},
  };
}

template <class Law, class Model>
void check_law(const char* name, const Law& law, const Model& m) {
  const auto line = Polyline<double>::create(std::vector<Vec2<double>>{{0, 0}, {10, 0}}).value();
  const auto ucurve = shapes::u_curve<double>(6.0, 2.5).value();  // open: its end is not its start
  for (const Polyline<double>* path : {&line, &ucurve}) {
    for (const auto& [where, q] : starts(*path)) {
      const Run r = drive(law, m, *path, q);
      INFO(name << " on " << Model::name << ", " << (path == &line ? "line" : "u-curve") << ", start " << where
                << ": last status " << to_string(r.last) << " after " << r.steps << " steps, end distance "
                << r.end_distance << " m");
      CHECK(r.longest_ok_stall <= 50);
      // Never goal_reached farther from the end than the tolerance allows.
      if (r.last == Status::goal_reached) CHECK(r.end_distance <= 1.0 + 1e-9);
      const std::string w = where;
      if (w == "beside the end" || w == "beyond the end") {
        if (detail::has_turning_limit<Model>::value) {
          // A car cannot drive back without a manoeuvre: it says so at once.
          CHECK(r.last == Status::unreachable_goal);
          CHECK(r.steps <= 5);  // within 0.1 s (the projection may first sit a few cm before the end)
        } else {
          // A robot that turns in place drives back onto the end (status
          // fallback on the way) and reaches it.
          CHECK(r.last == Status::goal_reached);
          CHECK(r.end_distance <= 1.0 + 1e-9);
        }
      }
    }
  }
}

// Ofc (sec. 6.4.5) in path mode: the object is a point ahead on the path.
template <class Model>
Ofc<Model> ofc_path(const Model& m) {
  typename Ofc<Model>::Params p;
  p.mode = Ofc<Model>::Mode::path;
  return Ofc<Model>(m, p);
}

}  // namespace

TEST_CASE("GoalApproach::at_end is the one goal definition", "[goal][issue13]") {
  GoalApproach<double> g;
  CHECK(g.at_end(1.0, 0.0) == Status::ok);
  const auto line = Polyline<double>::create(std::vector<Vec2<double>>{{0, 0}, {10, 0}}).value();
  Observation<double> o;
  o.pose = {10.5, 0.2, 0};
  CHECK(detail::goal_status(presets::lab<Bicycle<double>>(), g, 0.0, line, o) == Status::goal_reached);
  o.pose = {11, 2, 0};
  CHECK(detail::goal_status(presets::lab<Bicycle<double>>(), g, 0.0, line, o) == Status::unreachable_goal);
  o.pose = {11, 2, -2.0};  // heading roughly towards (10, 0) ...
  o.twist.vx = 0.5;        // ... and driving: closing in
  CHECK(detail::goal_status(presets::lab<Bicycle<double>>(), g, 0.0, line, o) == Status::ok);
  o.twist.vx = -0.5;  // reversing away from it
  CHECK(detail::goal_status(presets::lab<Bicycle<double>>(), g, 0.0, line, o) == Status::unreachable_goal);
  o.pose = {7, 2, 0};
  CHECK(detail::goal_status(presets::lab<Bicycle<double>>(), g, 3.0, line, o) == Status::ok);
  // A robot that turns in place is sent back to the end point instead.
  o.pose = {11, 2, 0};
  CHECK(detail::goal_status(presets::lab<Unicycle<double>>(), g, 0.0, line, o) == Status::fallback);
  o.pose = {10.5, 0.2, 0};
  CHECK(detail::goal_status(presets::lab<Unicycle<double>>(), g, 0.0, line, o) == Status::goal_reached);
  CHECK(g.at_end(0.04, 0.3) == Status::goal_reached);
  CHECK(g.at_end(0.0, 1.0) == Status::goal_reached);
  CHECK(g.at_end(0.0, 1.01) == Status::unreachable_goal);
  CHECK(g.at_end(0.0, 2.24) == Status::unreachable_goal);
  CHECK(g.at_end(0.0, 2.24, 0.5) == Status::ok);  // still closing in on the end point: keep driving
  CHECK(g.at_end(0.0, 2.24, 0.02) == Status::unreachable_goal);  // below half the creep speed
  CHECK(g.at_end(0.0, 2.24, -0.5) == Status::unreachable_goal);  // moving away
  g.lateral_tolerance = 0;
  CHECK(std::string(g.validate().field) == "lateral_tolerance");
  CHECK(std::string(to_string(Status::unreachable_goal)) == "unreachable_goal");
  CHECK_FALSE(is_operational(Status::unreachable_goal));
}

// The reproduction: path (0,0)-(10,0), car at (11, 2, 0).
TEST_CASE("Beside the end: unreachable_goal, not ok with a stop for ever, not goal_reached 2.2 m away",
          "[goal][issue13][defects]") {
  const auto path = Polyline<double>::create(std::vector<Vec2<double>>{{0, 0}, {10, 0}}).value();
  const auto car = robot<Bicycle<double>>();
  const Pose2<double> q{11, 2, 0};
  CHECK(drive(Stanley<Bicycle<double>>(car, {}), car, path, q).last == Status::unreachable_goal);
  CHECK(drive(InputScaling<Bicycle<double>>(car, {}), car, path, q).last == Status::unreachable_goal);
  CHECK(drive(AckermannPid<Bicycle<double>>(car, {}), car, path, q).last == Status::unreachable_goal);
  CHECK(drive(OrthExp<Bicycle<double>>(car, {}), car, path, q).last == Status::unreachable_goal);
  CHECK(drive(PurePursuit<Bicycle<double>>(car, {}), car, path, q).last == Status::unreachable_goal);
}

TEST_CASE("No controller stalls with ok for more than 1 s (every controller x model, five starts)",
          "[goal][issue13]") {
  const auto uni = robot<Unicycle<double>>();
  const auto skid = robot<SkidSteer<double>>();
  const auto car = robot<Bicycle<double>>();
  const auto bis = robot<BiSteer<double>>();
  const auto omni = robot<Omni<double>>();
  check_law("PurePursuit", PurePursuit<Unicycle<double>>(uni, {}), uni);
  check_law("PurePursuit", PurePursuit<SkidSteer<double>>(skid, {}), skid);
  check_law("PurePursuit", PurePursuit<Bicycle<double>>(car, {}), car);
  check_law("PurePursuit", PurePursuit<BiSteer<double>>(bis, {}), bis);
  check_law("PurePursuit", PurePursuit<Omni<double>>(omni, {}), omni);
  check_law("Stanley", Stanley<Bicycle<double>>(car, {}), car);
  check_law("Stanley", Stanley<BiSteer<double>>(bis, {}), bis);
  check_law("InputScaling", InputScaling<Unicycle<double>>(uni, {}), uni);
  check_law("InputScaling", InputScaling<Bicycle<double>>(car, {}), car);
  check_law("InputScaling", InputScaling<BiSteer<double>>(bis, {}), bis);
  check_law("AckermannPid", AckermannPid<Bicycle<double>>(car, {}), car);
  check_law("OrthExp", OrthExp<Omni<double>>(omni, {}), omni);
  check_law("OrthExp", OrthExp<Unicycle<double>>(uni, {}), uni);
  check_law("OrthExp", OrthExp<SkidSteer<double>>(skid, {}), skid);
  check_law("OrthExp", OrthExp<Bicycle<double>>(car, {}), car);
  check_law("OrthExp", OrthExp<BiSteer<double>>(bis, {}), bis);
  check_law("Hbz", Hbz<SkidSteer<double>>(skid, {}), skid);
  check_law("HbzDynamic", HbzDynamic<SkidSteer<double>>(skid, {}), skid);
  check_law("Slpinl", Slpinl<Unicycle<double>>(uni, {}), uni);
  check_law("Slpinl", Slpinl<SkidSteer<double>>(skid, {}), skid);
  check_law("Pbr", Pbr<SkidSteer<double>>(skid, {}), skid);
  check_law("Dwa", Dwa<Unicycle<double>>(uni, {}), uni);
  check_law("Dwa", Dwa<SkidSteer<double>>(skid, {}), skid);
  check_law("PotentialField", PotentialField<Unicycle<double>>(uni, {}), uni);
  check_law("PotentialField", PotentialField<Omni<double>>(omni, {}), omni);
  check_law("Ofc, path mode", ofc_path(uni), uni);
  check_law("Ofc, path mode", ofc_path(skid), skid);
  check_law("Ofc, path mode", ofc_path(car), car);
  check_law("Ofc, path mode", ofc_path(bis), bis);
  check_law("Ofc, path mode", ofc_path(omni), omni);
}

TEST_CASE("A turn tighter than a car can drive: infeasible_path, stopped before it", "[goal][issue13][defects]") {
  // Gloin-like Ackermann car: minimum radius 0.36 m / tan(0.42) = 0.81 m.
  // A U-turn of radius 0.4 m after 6 m of straight: the car used to drive
  // into it and leave the path by 0.8-0.9 m with Status::ok (seen failing
  // before the turn check). Now it stops before the turn and says why.
  const Bicycle<double> car = presets::gloin<Bicycle<double>>();
  const auto tight = shapes::u_curve<double>(6.0, 0.4).value();
  const auto wide = shapes::u_curve<double>(6.0, 1.2).value();
  auto check = [&](const char* name, auto law) {
    INFO(name);
    const Run r = drive(law, car, tight, {0, 0, 0}, 2000);
    CHECK(r.last == Status::infeasible_path);
    CHECK(r.longest_ok_stall <= 50);
    const Run ok = drive(law, car, wide, {0, 0, 0}, 3000);
    CHECK(ok.last == Status::goal_reached);  // a turn the car can drive is driven
  };
  check("PurePursuit", PurePursuit<Bicycle<double>>(car, {}));
  check("Stanley", Stanley<Bicycle<double>>(car, {}));
  check("InputScaling", InputScaling<Bicycle<double>>(car, {}));
  check("AckermannPid", AckermannPid<Bicycle<double>>(car, {}));
  check("OrthExp", OrthExp<Bicycle<double>>(car, {}));
  check("Ofc, path mode", ofc_path(car));  // cut the U-turn by 0.88 m with ok before its turn check
  // Where the car stops: before the turn begins (6 m), not in it.
  PurePursuit<Bicycle<double>> pp(car, {});
  PurePursuit<Bicycle<double>>::State st;
  auto x = car.make_state({0, 0, 0});
  Status last = Status::ok;
  for (int k = 0; k < 2000 && is_operational(last); ++k) {
    Observation<double> o;
    o.dt = 0.02;
    o.pose = x.pose;
    o.steering = steering_of(x);
    const auto out = pp(o, tight, st);
    last = out.status;
    x = car.integrate(x, out.command, 0.02);
  }
  CHECK(last == Status::infeasible_path);
  CHECK(x.pose.x <= 6.0 + 0.06);
  CHECK(std::abs(x.pose.y) < 0.05);
  CHECK(std::string(to_string(Status::infeasible_path)) == "infeasible_path");
  CHECK_FALSE(is_operational(Status::infeasible_path));
  // The bi-steered Gloin turns twice as tight (0.40 m): the same U-turn is
  // just feasible and is driven.
  const BiSteer<double> bis = presets::gloin<BiSteer<double>>();
  CHECK(drive(PurePursuit<BiSteer<double>>(bis, {}), bis, tight, {0, 0, 0}, 3000).last == Status::goal_reached);
}
