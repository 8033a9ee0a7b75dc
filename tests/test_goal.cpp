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
#include <cstdio>
#include <limits>
#include <type_traits>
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
      // Never goal_reached farther from the end than the tolerance allows
      // (0.25 m: the default lateral tolerance, Nav2's xy tolerance).
      if (r.last == Status::goal_reached) CHECK(r.end_distance <= 0.25 + 1e-9);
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
          CHECK(r.end_distance <= 0.25 + 1e-9);
        }
      }
    }
  }
}

// Default Params of a car-like law with TightTurnMode::stop.
template <class Law>
typename Law::Params stopping() {
  typename Law::Params p;
  p.cruise.tight_turn.mode = TightTurnMode::stop;
  return p;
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
  o.pose = {10.1, 0.1, 0};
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
  o.pose = {10.1, 0.1, 0};
  CHECK(detail::goal_status(presets::lab<Unicycle<double>>(), g, 0.0, line, o) == Status::goal_reached);
  CHECK(g.lateral_tolerance == 0.25);  // issue 39.2: Nav2's xy goal tolerance (was 1 m)
  CHECK(g.heading_tolerance == 0.0);   // no heading condition by default
  CHECK(g.at_end(0.04, 0.2) == Status::goal_reached);
  CHECK(g.at_end(0.0, 0.25) == Status::goal_reached);
  CHECK(g.at_end(0.0, 0.3) == Status::unreachable_goal);
  CHECK(g.at_end(0.0, 2.24) == Status::unreachable_goal);
  CHECK(g.at_end(0.0, 2.24, 0.5) == Status::ok);  // still closing in on the end point: keep driving
  CHECK(g.at_end(0.0, 2.24, 0.02) == Status::unreachable_goal);  // below half the creep speed
  CHECK(g.at_end(0.0, 2.24, -0.5) == Status::unreachable_goal);  // moving away
  g.lateral_tolerance = 0;
  CHECK(std::string(g.validate().field) == "lateral_tolerance");
  g.lateral_tolerance = 0.25;
  g.heading_tolerance = -0.1;
  CHECK(std::string(g.validate().field) == "heading_tolerance");
  g.heading_tolerance = std::numeric_limits<double>::quiet_NaN();
  CHECK(std::string(g.validate().field) == "heading_tolerance");
  g.heading_tolerance = 0.1;
  CHECK(g.valid());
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

TEST_CASE("A turn tighter than a car can drive, TightTurnMode::stop: infeasible_path, stopped before it",
          "[goal][issue13][defects]") {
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
    // A turn the car can drive is driven to its end (AckermannPid, the
    // least precise, may end farther than 0.25 m beside it: unreachable_goal).
    const Run ok = drive(law, car, wide, {0, 0, 0}, 3000);
    CHECK((ok.last == Status::goal_reached || ok.last == Status::unreachable_goal));
    CHECK(ok.end_distance < 0.5);
  };
  check("PurePursuit", PurePursuit<Bicycle<double>>(car, stopping<PurePursuit<Bicycle<double>>>()));
  check("Stanley", Stanley<Bicycle<double>>(car, stopping<Stanley<Bicycle<double>>>()));
  check("InputScaling", InputScaling<Bicycle<double>>(car, stopping<InputScaling<Bicycle<double>>>()));
  check("AckermannPid", AckermannPid<Bicycle<double>>(car, stopping<AckermannPid<Bicycle<double>>>()));
  check("OrthExp", OrthExp<Bicycle<double>>(car, stopping<OrthExp<Bicycle<double>>>()));
  auto ofc = stopping<Ofc<Bicycle<double>>>();
  ofc.mode = Ofc<Bicycle<double>>::Mode::path;
  check("Ofc, path mode", Ofc<Bicycle<double>>(car, ofc));  // cut the U-turn by 0.88 m with ok before its turn check
  // Where the car stops: before the turn begins (6 m), not in it.
  PurePursuit<Bicycle<double>> pp(car, stopping<PurePursuit<Bicycle<double>>>());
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

namespace {

// The goal parameters of a law: Params::cruise.goal or Params::goal.
template <class P, class = void>
struct has_cruise : std::false_type {};
template <class P>
struct has_cruise<P, std::void_t<decltype(std::declval<P&>().cruise)>> : std::true_type {};
template <class P>
GoalApproach<double>& goal_params(P& p) {
  if constexpr (has_cruise<P>::value) {
    return p.cruise.goal;
  } else {
    return p.goal;
  }
}

struct Final {
  Status last{Status::ok};
  double end_distance{0}, heading_error{0};
  int steps{0};
};

// Drives until a non-operational status; the final position and heading errors.
template <class Law, class Model>
Final finish(const Law& law, const Model& m, const Polyline<double>& path, Pose2<double> start, int steps = 4000) {
  Final f;
  typename Law::State st;
  auto x = m.make_state(start);
  auto last = m.stop(x);
  for (int k = 0; k < steps; ++k) {
    Observation<double> o;
    o.dt = 0.02;
    o.pose = x.pose;
    o.twist = m.body_twist(x, last);
    o.steering = steering_of(x);
    const auto out = law(o, path, st);
    f.last = out.status;
    f.steps = k + 1;
    if (!is_operational(out.status)) break;
    x = m.integrate(x, out.command, 0.02);
    last = out.command;
  }
  const auto b = path.back();
  f.end_distance = std::hypot(x.pose.x - b.x, x.pose.y - b.y);
  f.heading_error = std::abs(angle_diff(x.pose.theta, detail::end_heading(path)));
  return f;
}

// Every law on a robot that turns in place, with the goal `g`: from the
// starts on, beside and beyond the end it reaches the goal within the
// lateral tolerance and, when set, the heading tolerance.
template <class Law, class Model>
void check_final(const char* name, const Model& m, const GoalApproach<double>& g, typename Law::Params p = {}) {
  goal_params(p) = g;
  const Law law(m, p);
  const auto line = Polyline<double>::create(std::vector<Vec2<double>>{{0, 0}, {10, 0}}).value();
  const auto ucurve = shapes::u_curve<double>(6.0, 2.5).value();
  for (const Polyline<double>* path : {&line, &ucurve}) {
    for (const auto& [where, q] : starts(*path)) {
      // (Facing backwards is the no-stall test's start: Hbz drives away
      // from the line there, status lost, with any goal.)
      if (std::string(where) == "facing backwards") continue;
      const Final f = finish(law, m, *path, q);
      INFO(name << " on " << Model::name << ", " << (path == &line ? "line" : "u-curve") << ", start " << where
                << ", lateral tolerance " << g.lateral_tolerance << " m, heading tolerance " << g.heading_tolerance
                << " rad: " << to_string(f.last) << " after " << f.steps << " steps, " << f.end_distance
                << " m and " << f.heading_error << " rad from the end pose");
      CHECK(f.last == Status::goal_reached);
      CHECK(f.end_distance <= g.lateral_tolerance + 1e-9);
      if (g.heading_tolerance > 0) CHECK(f.heading_error <= g.heading_tolerance + 1e-9);
    }
  }
}

template <class Model>
void check_final_all(const Model& m, const GoalApproach<double>& g) {
  constexpr bool uni = std::is_same<Model, Unicycle<double>>::value;
  constexpr bool skid = std::is_same<Model, SkidSteer<double>>::value;
  check_final<PurePursuit<Model>>("PurePursuit", m, g);
  check_final<OrthExp<Model>>("OrthExp", m, g);
  if constexpr (uni) check_final<InputScaling<Model>>("InputScaling", m, g);
  if constexpr (uni || skid) {
    check_final<Slpinl<Model>>("Slpinl", m, g);
    check_final<Dwa<Model>>("Dwa", m, g);
  }
  if constexpr (skid) {
    check_final<Hbz<Model>>("Hbz", m, g);
    check_final<HbzDynamic<Model>>("HbzDynamic", m, g);
    check_final<Pbr<Model>>("Pbr", m, g);
  } else {
    check_final<PotentialField<Model>>("PotentialField", m, g);
  }
  typename Ofc<Model>::Params ofc;
  ofc.mode = Ofc<Model>::Mode::path;
  check_final<Ofc<Model>>("Ofc, path mode", m, g, ofc);
}

}  // namespace

// Issue 39.2: a skid-steer homing from beside the end reported goal_reached
// 0.98 m from the end point (the lateral tolerance was 1 m).
TEST_CASE("Goal reached within 0.25 m by default: Hbz homing from 1 m beyond and 2 m beside the end", "[goal][issue39]") {
  const auto skid = robot<SkidSteer<double>>();
  const auto line = Polyline<double>::create(std::vector<Vec2<double>>{{0, 0}, {10, 0}}).value();
  const Final f = finish(Hbz<SkidSteer<double>>(skid, {}), skid, line, {11, 2, 0});
  INFO(to_string(f.last) << " " << f.end_distance << " m from the end");
  CHECK(f.last == Status::goal_reached);
  CHECK(f.end_distance <= 0.25);
}

TEST_CASE("Final position and heading of every law on every robot that turns in place", "[goal][issue39]") {
  GoalApproach<double> nav2;  // the default: 0.25 m, no heading condition
  GoalApproach<double> precise;
  precise.lateral_tolerance = precise.tolerance;  // 5 cm
  precise.heading_tolerance = 0.1;                // [rad]
  for (const GoalApproach<double>* g : {&nav2, &precise}) {
    check_final_all(robot<Unicycle<double>>(), *g);
    check_final_all(robot<SkidSteer<double>>(), *g);
    check_final_all(robot<Omni<double>>(), *g);
  }
}

TEST_CASE("Car-like laws end within the lateral tolerance or say unreachable_goal", "[goal][issue39]") {
  // From starts on the path and beside it (the starts beside and beyond the
  // end are the unreachable_goal cases above), every car-like law x model
  // either reaches the goal within 0.25 m or stops with unreachable_goal,
  // never goal_reached farther away.
  const auto car = robot<Bicycle<double>>();
  const auto bis = robot<BiSteer<double>>();
  const auto line = Polyline<double>::create(std::vector<Vec2<double>>{{0, 0}, {10, 0}}).value();
  auto check = [&](const char* name, const auto& law, const auto& m) {
    for (const auto& [where, q] : starts(line)) {
      const std::string w = where;
      if (w == "beside the end" || w == "beyond the end") continue;
      const Final f = finish(law, m, line, q);
      INFO(name << " on " << std::decay_t<decltype(m)>::name << ", start " << where << ": " << to_string(f.last) << ", "
                << f.end_distance << " m from the end");
      CHECK((f.last == Status::goal_reached || f.last == Status::unreachable_goal));
      if (f.last == Status::goal_reached) CHECK(f.end_distance <= 0.25 + 1e-9);
    }
  };
  check("PurePursuit", PurePursuit<Bicycle<double>>(car, {}), car);
  check("Stanley", Stanley<Bicycle<double>>(car, {}), car);
  check("InputScaling", InputScaling<Bicycle<double>>(car, {}), car);
  check("AckermannPid", AckermannPid<Bicycle<double>>(car, {}), car);
  check("OrthExp", OrthExp<Bicycle<double>>(car, {}), car);
  check("PurePursuit", PurePursuit<BiSteer<double>>(bis, {}), bis);
  check("Stanley", Stanley<BiSteer<double>>(bis, {}), bis);
  check("OrthExp", OrthExp<BiSteer<double>>(bis, {}), bis);
}

namespace {

// PythonRobotics's tracking courses for a 2.9 m car: pure pursuit's
// y = sin(x / 5) x / 2 sampled every 0.5 m for x in [0, 50) (it curves at
// up to 0.8 1/m near its end), and rear-wheel feedback's spline through
// seven points with a near-cusp at (12.5, -5) -> (10, 6.5).
Polyline<double> pursuit_course() {
  std::vector<Vec2<double>> pts;
  for (int i = 0; i < 100; ++i) pts.push_back({0.5 * i, std::sin(0.1 * i) * 0.25 * i});
  return smooth_path<double>(pts, 0.1).value();
}
Polyline<double> rear_wheel_course() {
  return smooth_path<double>({{0, 0}, {6, -3}, {12.5, -5}, {10, 6.5}, {17.5, 3}, {20, 0}, {25, 0}}, 0.1).value();
}
// The 2.9 m car: 45 degree steering (largest curvature 0.345 1/m, minimum
// radius 2.9 m), 10 rad/s steering rate.
Bicycle<double> long_car() {
  Bicycle<double>::Limits lim;
  lim.max_speed = 10.0;
  lim.max_steer = std::atan(0.345 * 2.9);
  lim.max_steer_rate = 10.0;
  lim.max_accel = 2.0;
  return Bicycle<double>({2.9}, lim);
}

struct Cut {
  Status last{Status::ok};
  double s{0}, remaining{0};
  double max_error{0};        // largest distance from the path [m]
  double max_cut_error{0};    // largest |y_e| on cutting steps [m]
  double max_cut_speed{0};    // largest |v| on cutting steps [m/s]
  int stretches{0};           // runs of cutting steps
  double longest_rejoin{0};   // longest arc length from a stretch's end to the end of its cutting [m]
  double longest_flag{0};     // longest arc length of one run of cutting steps [m]
};

template <class Law>
Cut cut_through(const Law& law, const Bicycle<double>& car, const Polyline<double>& path, double dt) {
  Cut c;
  typename Law::State st;
  const auto a = path.at(0);
  auto x = car.make_state({a.x, a.y, a.theta});
  auto last = car.stop(x);
  bool cutting = false;
  double flag_from = 0;
  for (int k = 0; k < int(400 / dt); ++k) {
    Observation<double> o;
    o.dt = dt;
    o.pose = x.pose;
    o.twist = car.body_twist(x, last);
    o.steering = steering_of(x);
    const double stretch_end = st.turn.infeasible_end;
    const auto out = law(o, path, st);
    c.last = out.status;
    c.s = out.diag.s;
    c.remaining = out.diag.remaining;
    if (out.diag.cutting) {
      if (!cutting) {
        ++c.stretches;
        flag_from = out.diag.s;
      }
      c.max_cut_error = std::max(c.max_cut_error, std::abs(out.diag.y_e));
      c.max_cut_speed = std::max(c.max_cut_speed, std::abs(out.command.v));
    } else if (cutting) {
      c.longest_flag = std::max(c.longest_flag, out.diag.s - flag_from);
      if (stretch_end < std::numeric_limits<double>::infinity()) {
        c.longest_rejoin = std::max(c.longest_rejoin, out.diag.s - stretch_end);
      }
    }
    cutting = out.diag.cutting;
    if (!is_operational(out.status)) break;
    c.max_error = std::max(c.max_error, std::abs(path.project_global(x.pose.position()).lateral));
    x = car.integrate(x, out.command, dt);
    last = out.command;
  }
  return c;
}

template <class Law>
typename Law::Params at_speed(double v) {
  typename Law::Params p;
  p.cruise.speed = v;
  return p;
}

}  // namespace

// Issue 39.3: with the stop rule (then the only one) the car-like laws
// stopped at 69.3 m of the pursuit course's 103.7 m and at 12.7 m of the
// rear-wheel course's 43.6 m. The default now cuts those turns.
TEST_CASE("Turns tighter than the car are cut within the bound and rejoined (TightTurnMode::cut, the default)",
          "[goal][issue39][tight-turn]") {
  const Bicycle<double> car = long_car();
  const double radius = 1.0 / car.max_curvature();
  CHECK(TightTurn<double>{}.mode == TightTurnMode::cut);
  const Polyline<double> courses[2] = {pursuit_course(), rear_wheel_course()};
  for (int c = 0; c < 2; ++c) {
    const Polyline<double>& path = courses[c];
    for (double dt : {0.02, 0.1}) {
      auto check = [&](const char* name, const auto& law, bool must_reach) {
        const Cut r = cut_through(law, car, path, dt);
        INFO(name << " on the " << (c == 0 ? "pursuit" : "rear-wheel") << " course at dt " << dt << ": "
                  << to_string(r.last) << " at s " << r.s << " of " << path.length() << " m, max error "
                  << r.max_error << " m, while cutting " << r.max_cut_error << " m at up to " << r.max_cut_speed
                  << " m/s, " << r.stretches << " stretches, rejoined " << r.longest_rejoin << " m after");
        CHECK(r.last != Status::infeasible_path);
        CHECK(r.remaining <= 0.05);  // driven to the end of the course
        CHECK(r.stretches >= 1);
        CHECK(r.max_cut_error <= 2 * radius);  // the default bound, 2 R
        CHECK(r.max_cut_speed <= 1.0 + 1e-9);  // TightTurn::speed
        // Rejoined before the 10 R that end a cut in any case.
        CHECK(r.longest_rejoin < 10 * radius);
        std::printf("tight turns: %-12s %-10s dt %.2f: %-16s max error %.2f m, cutting %.2f m at <= %.2f m/s, "
                    "%d stretches, rejoined <= %.1f m after\n",
                    name, c == 0 ? "pursuit" : "rear-wheel", dt, to_string(r.last), r.max_error, r.max_cut_error,
                    r.max_cut_speed, r.stretches, r.longest_rejoin);
        if (must_reach) CHECK(r.last == Status::goal_reached);
        else CHECK((r.last == Status::goal_reached || r.last == Status::unreachable_goal));
      };
      const double v = 10.0 / 3.6;  // PythonRobotics's speed
      check("PurePursuit", PurePursuit<Bicycle<double>>(car, at_speed<PurePursuit<Bicycle<double>>>(v)), true);
      check("InputScaling", InputScaling<Bicycle<double>>(car, at_speed<InputScaling<Bicycle<double>>>(v)), true);
      check("Stanley", Stanley<Bicycle<double>>(car, at_speed<Stanley<Bicycle<double>>>(v)), c == 0);
      check("OrthExp", OrthExp<Bicycle<double>>(car, at_speed<OrthExp<Bicycle<double>>>(v)), c == 0 && dt < 0.05);
      check("AckermannPid", AckermannPid<Bicycle<double>>(car, at_speed<AckermannPid<Bicycle<double>>>(v)), false);
    }
  }
}

TEST_CASE("TightTurnMode::stop stops before the first tight stretch; a deviation beyond the bound stops",
          "[goal][issue39][tight-turn]") {
  const Bicycle<double> car = long_car();
  const auto path = pursuit_course();
  auto p = at_speed<PurePursuit<Bicycle<double>>>(10.0 / 3.6);
  p.cruise.tight_turn.mode = TightTurnMode::stop;
  const Cut stop = cut_through(PurePursuit<Bicycle<double>>(car, p), car, path, 0.02);
  CHECK(stop.last == Status::infeasible_path);
  CHECK(stop.stretches == 0);
  CHECK(stop.s < 70.0);
  CHECK(stop.max_error < 0.5);
  // A bound of 0.5 m: Stanley cuts the first stretch by 1.2 m, so it stops
  // there, just past the bound.
  auto q = at_speed<Stanley<Bicycle<double>>>(10.0 / 3.6);
  q.cruise.tight_turn.max_deviation = 0.5;
  const Cut bounded = cut_through(Stanley<Bicycle<double>>(car, q), car, path, 0.02);
  INFO("stopped at s " << bounded.s << " with " << bounded.max_cut_error << " m while cutting");
  CHECK(bounded.last == Status::infeasible_path);
  CHECK(bounded.s < 80.0);
  CHECK(bounded.max_cut_error > 0.5);
  CHECK(bounded.max_cut_error < 0.55);
  auto bad = q;
  bad.cruise.tight_turn.speed = 0;
  CHECK(std::string(Stanley<Bicycle<double>>(car, bad).validation().field) == "speed");
}

TEST_CASE("Gloin cuts the 0.4 m U-turn within 2 R and completes it (TightTurnMode::cut)", "[goal][issue39][tight-turn]") {
  const Bicycle<double> car = presets::gloin<Bicycle<double>>();
  const double radius = 1.0 / car.max_curvature();
  const auto tight = shapes::u_curve<double>(6.0, 0.4).value();
  auto check = [&](const char* name, const auto& law) {
    const Cut r = cut_through(law, car, tight, 0.02);
    INFO(name << ": " << to_string(r.last) << ", cut by " << r.max_cut_error << " m (2 R = " << 2 * radius << " m)");
    CHECK((r.last == Status::goal_reached || r.last == Status::unreachable_goal));
    CHECK(r.stretches == 1);
    CHECK(r.max_cut_error <= 2 * radius);
  };
  check("PurePursuit", PurePursuit<Bicycle<double>>(car, {}));
  check("Stanley", Stanley<Bicycle<double>>(car, {}));
  check("InputScaling", InputScaling<Bicycle<double>>(car, {}));
  check("AckermannPid", AckermannPid<Bicycle<double>>(car, {}));
  check("OrthExp", OrthExp<Bicycle<double>>(car, {}));
  check("Ofc, path mode", ofc_path(car));
}
