// SPDX-License-Identifier: MIT
// Tests for the car-like and unicycle laws of thesis section 6.4:
// InputScaling (eqs. 6.1-6.17), Stanley (eq. 6.21), AckermannPid (eq. 6.22)
// and the Pid primitive.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

#include "pathctl/sim/plant.hpp"
#include "test_support.hpp"

using namespace pathctl;
using pathctl_test::Rng;

namespace {

// A path given by its curvature c(s) = c0 + c1 s + c2 s^2 whose projection
// is an oracle: the test integrates the robot in path coordinates and tells
// the path where the robot is, so the controller sees exact (s, d, theta_e,
// c, c', c'') and the chained form can be checked to rounding.
struct OraclePath {
  double c0, c1, c2, len{1e3};
  Projection<double> truth{};
  Direction dir{Direction::forward};
  bool empty() const { return false; }
  double length() const { return len; }
  Direction direction() const { return dir; }
  double kappa(double s) const { return c0 + c1 * s + c2 * s * s; }
  double dkappa(double s) const { return c1 + 2 * c2 * s; }
  double heading(double s) const { return c0 * s + c1 * s * s / 2 + c2 * s * s * s / 3; }
  PathPoint<double> at(double s, Index = 0) const {
    PathPoint<double> p;
    p.s = s;
    p.theta = heading(s);
    p.kappa = kappa(s);
    p.dkappa = dkappa(s);
    return p;
  }
  Projection<double> project(const Vec2<double>&, ProjectionHint<double>&, const ProjectionParams<double>&) const {
    return truth;
  }
};

// Path-coordinate state of a unicycle (s, d, th) or a car (s, d, th, phi).
struct PState {
  double s, d, th, phi;
};

// Eq. 6.2 / 6.13 right-hand side with speed v, yaw rate w (unicycle) or
// steering rate r (car, curvature factor K, wheelbase L).
PState rhs(const OraclePath& p, const PState& x, double v, double w_or_r, bool car, double K, double L) {
  const double c = p.kappa(x.s), g = 1 - x.d * c;
  const double sd = v * std::cos(x.th) / g;
  const double w = car ? v * K * std::tan(x.phi) / L : w_or_r;
  return {sd, v * std::sin(x.th), w - c * sd, car ? w_or_r : 0.0};
}

PState rk4(const OraclePath& p, PState x, double v, double u, bool car, double K, double L, double h) {
  auto add = [](PState a, PState b, double k) { return PState{a.s + k * b.s, a.d + k * b.d, a.th + k * b.th, a.phi + k * b.phi}; };
  const PState k1 = rhs(p, x, v, u, car, K, L);
  const PState k2 = rhs(p, add(x, k1, h / 2), v, u, car, K, L);
  const PState k3 = rhs(p, add(x, k2, h / 2), v, u, car, K, L);
  const PState k4 = rhs(p, add(x, k3, h), v, u, car, K, L);
  PState out = x;
  out.s += h / 6 * (k1.s + 2 * k2.s + 2 * k3.s + k4.s);
  out.d += h / 6 * (k1.d + 2 * k2.d + 2 * k3.d + k4.d);
  out.th += h / 6 * (k1.th + 2 * k2.th + 2 * k3.th + k4.th);
  out.phi += h / 6 * (k1.phi + 2 * k2.phi + 2 * k3.phi + k4.phi);
  return out;
}

// Chained coordinates (x1, x2, x3[, x4]).
std::array<double, 4> chained(const OraclePath& p, const PState& x, bool car, double K, double L) {
  const double c = p.kappa(x.s), g = 1 - x.d * c;
  if (!car) return {x.s, g * std::tan(x.th), x.d, 0};
  return {x.s, detail::chained_car_x2<double, double>(x.d, x.th, x.phi, c, p.dkappa(x.s), L, K), g * std::tan(x.th), x.d};
}

template <class Model>
void check_chained_form(const Model& model, bool car, double K, std::uint64_t salt) {
  Rng rng(salt);
  const double L = car ? 0.5 : 1.0;
  int checks = 0;
  for (int run = 0; run < pathctl_test::count(6); ++run) {
    OraclePath path{rng.uniform(-0.3, 0.3), rng.uniform(-0.02, 0.02), rng.uniform(-0.002, 0.002)};
    typename InputScaling<Model>::Params prm;
    prm.k = rng.uniform(1.0, 3.0);
    prm.cruise.speed = rng.uniform(0.4, 1.5);
    const InputScaling<Model> c(model, prm);
    typename InputScaling<Model>::State st;
    PState x{0, rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), car ? rng.uniform(-0.2, 0.2) : 0.0};
    for (int k = 0; k < 800; ++k) {
      path.truth.s = x.s;
      path.truth.lateral = x.d;
      path.truth.theta = path.heading(x.s);
      path.truth.kappa = path.kappa(x.s);
      path.truth.dkappa = path.dkappa(x.s);
      Observation<double> o;
      o.dt = 0.02;  // [s]
      o.pose = {0, 0, wrap_angle(path.heading(x.s) + x.th)};
      o.steering = x.phi;
      const auto out = c(o, path, st);
      REQUIRE(out.status == Status::ok);
      const double v = out.diag.v;
      const double u = car ? out.steer_rate : out.diag.omega;
      // One-sided second-order difference of the chained coordinates under
      // the command held constant from this state.
      const double h = 1e-4;
      const PState x1 = rk4(path, x, v, u, car, K, L, h), x2 = rk4(path, x1, v, u, car, K, L, h);
      const auto c0 = chained(path, x, car, K, L), c1 = chained(path, x1, car, K, L), c2 = chained(path, x2, car, K, L);
      std::array<double, 4> dx;
      for (int i = 0; i < 4; ++i) dx[std::size_t(i)] = (-3 * c0[std::size_t(i)] + 4 * c1[std::size_t(i)] - c2[std::size_t(i)]) / (2 * h);
      const double u1 = out.u1, u2 = out.u2;
      const double tol = 1e-5 * (1 + std::abs(u2));
      INFO("run " << run << " step " << k << " d " << x.d << " th " << x.th << " phi " << x.phi);
      REQUIRE(dx[0] == Approx(u1).margin(tol));                // x1' = u1
      REQUIRE(dx[1] == Approx(u2).margin(tol));                // x2' = u2
      REQUIRE(dx[2] == Approx(c0[1] * u1).margin(tol));        // x3' = x2 u1
      if (car) REQUIRE(dx[3] == Approx(c0[2] * u1).margin(tol));  // x4' = x3 u1
      ++checks;
      // Advance the closed loop by one control period with the held command.
      for (int j = 0; j < 20; ++j) x = rk4(path, x, v, u, car, K, L, o.dt / 20);
    }
    // ... and the loop converged onto the path.
    REQUIRE(std::abs(x.d) < 0.02);
  }
  REQUIRE(checks > 100);
}

// Start offset from the path at s = 2 m (away from the lemniscate's
// crossing, where an offset start lies on the other branch).
template <class Model>
Pose2<double> offset_start(const Polyline<double>& path, double lateral, double dth, double s = 2.0) {
  return pathctl_test::offset_pose(path, s, lateral, dth);
}

}  // namespace

TEST_CASE("InputScaling satisfies the chained form eq. 6.3 along closed-loop trajectories", "[input_scaling][chained]") {
  typename Unicycle<double>::Limits ul = pathctl_test::robot<Unicycle<double>>().limits();
  ul.max_speed = ul.max_omega = ul.max_wheel_speed = 100;
  SECTION("unicycle (eqs. 6.4, 6.5, 6.9)") { check_chained_form(Unicycle<double>(pathctl_test::robot<Unicycle<double>>().params(), ul), false, 1.0, 110); }
  typename Bicycle<double>::Limits bl = pathctl_test::robot<Bicycle<double>>().limits();
  bl.max_speed = 100;
  bl.max_steer = 1.5;
  bl.max_steer_rate = 1e4;
  SECTION("Ackermann (eqs. 6.13-6.17, alpha1 and alpha2 of eq. 6.16)") {
    check_chained_form(Bicycle<double>({0.5}, bl), true, 1.0, 111);
  }
  typename BiSteer<double>::Limits bsl = pathctl_test::robot<BiSteer<double>>().limits();
  bsl.max_speed = 100;
  bsl.max_steer = 1.5;
  bsl.max_steer_rate = 1e4;
  SECTION("bi-steer (2 tan(phi) / l, eq. 6.11)") { check_chained_form(BiSteer<double>({0.5}, bsl), true, 2.0, 112); }
}

namespace {

// Closed loop of an InputScaling law from `start` (measured steering
// `steer0`): the number of steps with each status and with a command that
// drives against the path's direction.
struct IsRun {
  int steps{0}, singular{0}, fallback{0}, against{0};
  bool goal{false};
};
template <class Model>
IsRun run_input_scaling(const InputScaling<Model>& law, const Model& m, const Polyline<double>& path,
                        const Pose2<double>& start, double steer0 = 0.0) {
  typename InputScaling<Model>::State st;
  auto x = m.make_state(start, steer0);
  typename Model::Command last = m.stop(x);
  IsRun r;
  const double sgn = direction_sign<double>(path.direction());
  for (int k = 0; k < 20000; ++k) {
    Observation<double> o;
    o.pose = x.pose;
    o.twist = m.body_twist(x, last);
    o.steering = steering_of(x);
    o.dt = 0.02;
    const auto out = law(o, path, st);
    ++r.steps;
    if (out.status == Status::goal_reached) {
      r.goal = true;
      break;
    }
    if (out.status == Status::singular) ++r.singular;
    if (out.status == Status::fallback) ++r.fallback;
    if (!is_operational(out.status)) break;
    if (sgn * out.diag.v < -1e-9) ++r.against;
    last = out.command;
    x = m.integrate(x, out.command, o.dt);
  }
  return r;
}

}  // namespace

// Issue 14.1: the chained form is singular only at 1 - d c = 0, cos(theta_e)
// = 0 and cos(phi) = 0. Before, InputScaling stopped with Status::singular
// for |phi| > 1.521 rad (inside a model's allowed range, max_steer < pi/2),
// |cos theta_e| < 0.1 and |1 - d c| < 0.05, and stayed stopped for good; and
// a car facing against a forward path followed it backwards.
TEST_CASE("InputScaling: a steering inside the model's range is never singular", "[input_scaling][issue14]") {
  const auto oval = shapes::oval<double>(15.0, 5.0).value();
  Bicycle<double>::Limits lim = pathctl_test::robot<Bicycle<double>>().limits();
  lim.max_steer = 1.55;  // 89 degrees (the rear-wheel course of the report: 86)
  lim.max_steer_rate = 3.0;
  const Bicycle<double> car({0.5}, lim);
  InputScaling<Bicycle<double>>::Params p;
  p.cruise.speed = 1.0;
  const InputScaling<Bicycle<double>> law(car, p);
  const PathPoint<double> s0 = oval.at(0.0);
  // The reported state: measured steering 1.53 rad, on the path.
  Observation<double> o;
  o.dt = 0.02;  // [s]
  o.pose = {s0.x, s0.y + 0.1, s0.theta};
  o.steering = 1.53;
  InputScaling<Bicycle<double>>::State st;
  const auto first = law(o, oval, st);
  CHECK(first.status != Status::singular);
  CHECK(is_operational(first.status));
  const IsRun r = run_input_scaling(law, car, oval, o.pose, 1.53);
  CHECK(r.goal);
  CHECK(r.singular == 0);
  // The true singular set: a measured steering of pi/2 (no valid model
  // reaches it) stops with Status::singular and a finite command.
  o.steering = pi<double>() / 2.0;
  InputScaling<Bicycle<double>>::State st2;
  const auto sing = law(o, oval, st2);
  CHECK(sing.status == Status::singular);
  CHECK(sing.command.v == 0.0);
  CHECK(std::isfinite(sing.command.steer));
}

TEST_CASE("InputScaling leaves the chart's edges by its manoeuvres and completes the path",
          "[input_scaling][issue14]") {
  const auto oval = shapes::oval<double>(15.0, 5.0).value();
  const auto circle = shapes::arc<double>(2.0, 3.0).value();
  const PathPoint<double> s0 = oval.at(0.0);
  const Bicycle<double> car({0.5}, pathctl_test::robot<Bicycle<double>>().limits());
  const Unicycle<double> uni = pathctl_test::robot<Unicycle<double>>();
  InputScaling<Bicycle<double>>::Params pc;
  pc.cruise.speed = 1.0;
  const InputScaling<Bicycle<double>> car_law(car, pc);
  const InputScaling<Unicycle<double>> uni_law(uni, {});
  SECTION("facing against a forward path: turn around, never drive it backwards") {
    for (double back : {2.6, 3.0, -2.8}) {
      const Pose2<double> start{s0.x, s0.y, wrap_angle(s0.theta + back)};
      const IsRun rc = run_input_scaling(car_law, car, oval, start);
      CHECK(rc.goal);
      CHECK(rc.against == 0);
      CHECK(rc.fallback > 0);
      const IsRun ru = run_input_scaling(uni_law, uni, oval, start);
      CHECK(ru.goal);
      CHECK(ru.against == 0);
    }
  }
  SECTION("perpendicular to the path (cos theta_e = 0)") {
    const Pose2<double> start{s0.x, s0.y + 0.1, wrap_angle(s0.theta + pi<double>() / 2.0)};
    CHECK(run_input_scaling(car_law, car, oval, start).goal);
    CHECK(run_input_scaling(uni_law, uni, oval, start).goal);
  }
  SECTION("at the centre of curvature (1 - d c = 0)") {
    const IsRun rc = run_input_scaling(car_law, car, circle, {0.0, 2.0, 0.0});
    CHECK(rc.goal);
    CHECK(rc.singular == 0);
    const IsRun ru = run_input_scaling(uni_law, uni, circle, {0.0, 2.0, 0.0});
    CHECK(ru.goal);
    CHECK(ru.singular == 0);
  }
  SECTION("a reverse path with the car facing against its tangent is driven backwards, no manoeuvre") {
    shapes::ShapeOptions<double> ro;
    ro.direction = Direction::reverse;
    const auto rev = shapes::oval<double>(15.0, 5.0, 1, ro).value();
    const PathPoint<double> r0 = rev.at(0.0);
    const IsRun r = run_input_scaling(car_law, car, rev, {r0.x, r0.y, wrap_angle(r0.theta + pi<double>())});
    CHECK(r.goal);
    CHECK(r.fallback == 0);
    CHECK(r.against == 0);
  }
}

TEMPLATE_TEST_CASE("InputScaling rejects invalid parameters", "[input_scaling][bad-input]", float, double) {
  using S = TestType;
  typename InputScaling<Bicycle<S>>::Params bad;
  bad.k = S(0);
  REQUIRE_FALSE(InputScaling<Bicycle<S>>(pathctl_test::robot<Bicycle<S>>(), bad).valid());
  typename InputScaling<Bicycle<S>>::Params bad_turn;
  bad_turn.turn_heading = S(1.6);
  REQUIRE(std::string(InputScaling<Bicycle<S>>(pathctl_test::robot<Bicycle<S>>(), bad_turn).validation().field) == "turn_heading");
}

TEST_CASE("Car-like laws converge from random starts, slow and fast, forward and reverse", "[car_like][closed-loop]") {
  const auto lem = shapes::lemniscate<double>(40.0, 1).value();
  shapes::ShapeOptions<double> ro;
  ro.direction = Direction::reverse;
  const auto rev = shapes::sine<double>(0.8, 10.0, 20.0, ro).value();
  typename Bicycle<double>::Limits lim = pathctl_test::robot<Bicycle<double>>().limits();
  lim.max_speed = 5;
  lim.max_steer = 0.6;
  lim.max_steer_rate = 3;
  const Bicycle<double> car({0.5}, lim);
  typename BiSteer<double>::Limits blim = pathctl_test::robot<BiSteer<double>>().limits();
  blim.max_speed = 5;
  blim.max_steer = 0.6;
  blim.max_steer_rate = 3;
  const BiSteer<double> bis({0.5}, blim);
  Rng rng(113);
  for (int i = 0; i < pathctl_test::count(6); ++i) {
    const double off = rng.uniform(-0.5, 0.5), dth = rng.uniform(-0.4, 0.4);
    for (double v : {0.5, 3.0}) {
      INFO("case " << i << " v " << v << " offset " << off);
      {
        Stanley<Bicycle<double>>::Params p;
        p.cruise.speed = v;
        const auto r = pathctl_test::run_nominal(Stanley<Bicycle<double>>(car, p), car, lem,
                                                 car.make_state(offset_start<Bicycle<double>>(lem, off, dth)), 8.0);
        REQUIRE(r.goal);
        REQUIRE(r.max_err_settled < 0.12);  // rear-axle offset of a front-axle law in curves
      }
      {
        Stanley<BiSteer<double>>::Params p;
        p.cruise.speed = v;
        const auto r = pathctl_test::run_nominal(Stanley<BiSteer<double>>(bis, p), bis, lem,
                                                 bis.make_state(offset_start<BiSteer<double>>(lem, off, dth)), 8.0);
        REQUIRE(r.goal);
        REQUIRE(r.max_err_settled < 0.06);
      }
      {
        InputScaling<Bicycle<double>>::Params p;
        p.cruise.speed = v;
        const auto r = pathctl_test::run_nominal(InputScaling<Bicycle<double>>(car, p), car, lem,
                                                 car.make_state(offset_start<Bicycle<double>>(lem, off, dth)), 8.0);
        REQUIRE(r.goal);
        REQUIRE(r.max_err_settled < 0.03);
      }
      {
        AckermannPid<Bicycle<double>>::Params p;
        p.cruise.speed = v;
        p.dead_time = 0;  // the ideal model has no actuation delay to predict
        const auto r = pathctl_test::run_nominal(AckermannPid<Bicycle<double>>(car, p), car, lem,
                                                 car.make_state(offset_start<Bicycle<double>>(lem, off, dth)), 8.0);
        REQUIRE(r.goal);
        REQUIRE(r.max_err_settled < 0.1);
      }
    }
    // Reverse (sine driven backwards) at 0.5 m/s.
    const Pose2<double> rs = offset_start<Bicycle<double>>(rev, off * 0.5, 0, 0.0);
    const Pose2<double> back{rs.x, rs.y, wrap_angle(rs.theta + 3.14159265358979 + dth * 0.5)};
    {
      Stanley<Bicycle<double>>::Params p;
      p.cruise.speed = 0.5;
      const auto r = pathctl_test::run_nominal(Stanley<Bicycle<double>>(car, p), car, rev, car.make_state(back), 5.0);
      REQUIRE(r.goal);
      REQUIRE(r.max_v <= 1e-9);
      REQUIRE(r.max_err_settled < 0.1);  // reversing, the steered wheels trail
    }
    {
      InputScaling<Bicycle<double>>::Params p;
      p.cruise.speed = 0.5;
      const auto r = pathctl_test::run_nominal(InputScaling<Bicycle<double>>(car, p), car, rev, car.make_state(back), 5.0);
      REQUIRE(r.goal);
      REQUIRE(r.max_v <= 1e-9);
      REQUIRE(r.max_err_settled < 0.03);
    }
    {
      AckermannPid<Bicycle<double>>::Params p;
      p.cruise.speed = 0.5;
      p.dead_time = 0;
      const auto r = pathctl_test::run_nominal(AckermannPid<Bicycle<double>>(car, p), car, rev, car.make_state(back), 5.0);
      REQUIRE(r.goal);
      REQUIRE(r.max_v <= 1e-9);
      REQUIRE(r.max_err_settled < 0.1);
    }
    {
      InputScaling<Unicycle<double>>::Params p;
      p.cruise.speed = 0.5;
      const Unicycle<double> uni = pathctl_test::robot<Unicycle<double>>();
      const auto r = pathctl_test::run_nominal(InputScaling<Unicycle<double>>(uni, p), uni, rev, uni.make_state(back), 5.0);
      REQUIRE(r.goal);
      REQUIRE(r.max_v <= 1e-9);
      REQUIRE(r.max_err_settled < 0.03);
    }
  }
}

TEMPLATE_TEST_CASE("Stanley stays finite at v = 0 and saturates the steering", "[stanley][bad-input]", float, double) {
  using S = TestType;
  const auto path = shapes::line<S>(S(10)).value();
  const Bicycle<S> m = pathctl_test::robot<Bicycle<S>>();
  typename Stanley<Bicycle<S>>::Params p;
  const Stanley<Bicycle<S>> c(m, p);
  typename Stanley<Bicycle<S>>::State st;
  Observation<S> o;
  o.dt = S(0.02);  // [s]
  o.pose = {S(1), S(3), S(2)};  // far left, heading away
  const auto out = c(o, path, st);
  REQUIRE(std::isfinite(out.command.steer));
  REQUIRE(std::abs(out.command.steer) <= m.limits().max_steer);
  // The softened term: with v = 0 the cross-track term is atan(k e / k_soft).
  typename Stanley<Bicycle<S>>::Params zero = p;
  zero.cruise.goal.min_speed = S(0);
  typename Stanley<Bicycle<S>>::State st2;
  Observation<S> near_goal;
  near_goal.dt = S(0.02);  // [s]
  near_goal.pose = {S(9.96), S(0.02), S(0)};
  const auto g = Stanley<Bicycle<S>>(m, zero)(near_goal, path, st2);
  REQUIRE(std::isfinite(g.command.steer));
  typename Stanley<Bicycle<S>>::Params bad = p;
  bad.k_soft = S(0);
  REQUIRE_FALSE(Stanley<Bicycle<S>>(m, bad).valid());
}

TEST_CASE("AckermannPid advances waypoints and handles the path end", "[ackermann_pid]") {
  const auto path = shapes::line<double>(3.2).value();
  const Bicycle<double> m = pathctl_test::robot<Bicycle<double>>();
  AckermannPid<Bicycle<double>>::Params p;
  p.cruise.speed = 0.5;
  const AckermannPid<Bicycle<double>> c(m, p);
  AckermannPid<Bicycle<double>>::State st;
  auto x = m.make_state({0, 0.1, 0});
  double last = -1;
  bool goal = false;
  for (int k = 0; k < 2000 && !goal; ++k) {
    Observation<double> o;
    o.dt = 0.02;  // [s]
    o.pose = x.pose;
    o.steering = x.steer;
    const auto out = c(o, path, st);
    REQUIRE(st.s_next >= last);        // never moves backwards
    REQUIRE(st.s_next <= path.length() + 1e-9);
    REQUIRE((std::fmod(st.s_next + 1e-9, 0.5) < 1e-6 || std::abs(st.s_next - path.length()) < 1e-9));
    last = st.s_next;
    goal = out.status == Status::goal_reached;
    x = m.integrate(x, out.command, o.dt);
  }
  REQUIRE(goal);
  REQUIRE(last == Approx(path.length()));
  REQUIRE(x.pose.x == Approx(3.2).margin(0.06));
}

TEST_CASE("InputScaling's alphas from the step's trigonometric values equal those of jets through cos, sin, tan",
          "[input_scaling][derivatives]") {
  // chained_car_alphas builds the jets of cos, sin and tan th_e from values
  // computed once per step; they must be, bit for bit, what the jet
  // functions compute (the derivatives of x2 by s, d and th_e included).
  using J = detail::Jet<double, 3>;
  Rng rng(77);
  for (int i = 0; i < 2000; ++i) {
    const double d = rng.uniform<double>(-1, 1), th = rng.uniform<double>(-1.4, 1.4);
    const double phi = rng.uniform<double>(-0.7, 0.7), c = rng.uniform<double>(-0.8, 0.8);
    const double dc = rng.uniform<double>(-0.5, 0.5), ddc = rng.uniform<double>(-0.5, 0.5);
    const double L = rng.uniform<double>(0.2, 3.0), K = i % 2 == 0 ? 1.0 : 2.0;
    const auto al = detail::chained_car_alphas(d, th, c, dc, ddc, L, K, detail::CarTrig<double>(th, phi));
    const J x2 = detail::chained_car_x2<J, double>(J::variable(d, 1), J::variable(th, 2), J(phi),
                                                   J::make(c, {dc, 0.0, 0.0}), J::make(dc, {ddc, 0.0, 0.0}), L, K);
    const double g = 1 - d * c, ct = std::cos(th), cp = std::cos(phi);
    const double alpha1 = x2.d[0] + x2.d[1] * g * std::tan(th) + x2.d[2] * (K * std::tan(phi) * g / (L * ct) - c);
    const double alpha2 = L * ct * ct * ct * cp * cp / (K * g * g);
    INFO("case " << i);
    REQUIRE(al[0] == alpha1);
    REQUIRE(al[1] == alpha2);
  }
}

TEST_CASE("AckermannPid's kept waypoint line gives the commands of a line made every step", "[ackermann_pid]") {
  // The line wp_{n-1} -> wp_n is kept in the state while wp_n stays; two
  // runs, one of them forced to make it again every step, must command
  // the same bits, forwards and in reverse, on both car-like models, and
  // across a path change with the same state.
  const auto lem = shapes::lemniscate<double>(14.0, 1).value();
  auto rev = shapes::u_curve<double>(3.0, 4.0).value();
  rev.set_direction(Direction::reverse);
  const Polyline<double>* paths[] = {&lem, &rev, &lem};
  auto run = [&](auto model, bool fresh_line) {
    using M = decltype(model);
    const AckermannPid<M> c(model, {});
    typename AckermannPid<M>::State st;
    std::vector<double> cmds;
    int moves = 0;
    double last = -1;
    for (const auto* path : paths) {
      const auto q = path->at(0.0);
      const double th = path->direction() == Direction::forward ? q.theta : q.theta + pi<double>();
      auto x = model.make_state({q.x, q.y + 0.2, th});
      for (int k = 0; k < 600; ++k) {
        Observation<double> o;
        o.dt = 0.02;  // [s]
        o.pose = x.pose;
        o.steering = steering_of(x);
        if (fresh_line) st.line_s = -1;
        const auto out = c(o, *path, st);
        cmds.push_back(out.command.v);
        cmds.push_back(out.command.steer);
        if (st.s_next != last) ++moves;
        last = st.s_next;
        x = model.integrate(x, out.command, o.dt);
      }
    }
    REQUIRE(moves > 20);  // wp_n moved many times: the kept line was replaced
    return cmds;
  };
  for (int model = 0; model < 2; ++model) {
    const auto kept = model == 0 ? run(pathctl_test::robot<Bicycle<double>>(), false)
                                 : run(pathctl_test::robot<BiSteer<double>>(), false);
    const auto fresh = model == 0 ? run(pathctl_test::robot<Bicycle<double>>(), true)
                                  : run(pathctl_test::robot<BiSteer<double>>(), true);
    REQUIRE(kept.size() == fresh.size());
    for (std::size_t i = 0; i < kept.size(); ++i) {
      INFO("model " << model << " value " << i);
      REQUIRE(kept[i] == fresh[i]);
    }
  }
}

TEMPLATE_TEST_CASE("Pid: gains, derivative on measurement, filter, anti-windup, limits", "[pid]", float, double) {
  using S = TestType;
  typename Pid<S>::Params p;
  p.kp = S(2);
  p.ki = S(1);
  p.kd = S(0.5);
  p.out_min = S(-1);
  p.out_max = S(1);
  const Pid<S> pid(p);
  typename Pid<S>::State st;
  // First call: no derivative kick.
  REQUIRE(pid(S(0.1), S(0), S(0.1), st) == Approx(S(2) * S(0.1) + S(0.01)));
  // Setpoint jump: derivative on measurement ignores it.
  typename Pid<S>::State st2;
  (void)pid(S(0), S(0), S(0.1), st2);
  const S jump = pid(S(0.3), S(0), S(0.1), st2);
  REQUIRE(jump == Approx(S(2) * S(0.3) + S(0.03)));
  // Measurement rising at 1/s: D = -kd * 1.
  typename Pid<S>::Params pd;
  pd.kp = S(0);
  pd.kd = S(0.5);
  const Pid<S> dpid(pd);
  typename Pid<S>::State st3;
  (void)dpid(S(0), S(0), S(0.1), st3);
  REQUIRE(dpid(S(0), S(0.1), S(0.1), st3) == Approx(S(-0.5)));
  // Filtered derivative: first-order step response, 63 % after tau_d.
  pd.tau_d = S(0.2);
  const Pid<S> fpid(pd);
  typename Pid<S>::State st4;
  (void)fpid(S(0), S(0), S(0.01), st4);
  S out = 0, m = 0;
  for (int k = 0; k < 20; ++k) {
    m += S(0.01);  // measurement ramps at 1/s
    out = fpid(S(0), m, S(0.01), st4);
  }
  REQUIRE(out == Approx(S(-0.5) * (S(1) - std::exp(S(-1)))).margin(1e-3));
  // Anti-windup: a large error saturates the output; the integral does not
  // grow while saturated, so the output leaves saturation as soon as the
  // error changes sign.
  typename Pid<S>::State st5;
  for (int k = 0; k < 500; ++k) REQUIRE(pid(S(10), S(0), S(0.01), st5) <= S(1));
  REQUIRE(st5.integral < S(0.5));
  const S after = pid(S(-0.2), S(0), S(0.01), st5);
  REQUIRE(after < S(0));
  // Non-finite input: 0, state unchanged.
  typename Pid<S>::State st6 = st5;
  REQUIRE(pid(std::numeric_limits<S>::quiet_NaN(), S(0), S(0.01), st6) == S(0));
  REQUIRE(st6.integral == st5.integral);
  typename Pid<S>::Params bad;
  bad.out_min = S(1);
  bad.out_max = S(-1);
  REQUIRE_FALSE(bad.valid());
}

TEST_CASE("Stanley and PurePursuit use the measured speed in their equations (issue 14)", "[stanley][pure-pursuit][issue14]") {
  // The PythonRobotics Stanley course and start: spline through (0,0),
  // (100,0), (100,-30), (50,-20), (60,0); car at (0, 5, 0.349), 30 km/h.
  const auto course = smooth_path<double>({{0, 0}, {100, 0}, {100, -30}, {50, -20}, {60, 0}}, 0.1).value();
  Bicycle<double>::Limits lim = pathctl_test::robot<Bicycle<double>>().limits();
  lim.max_speed = 10.0;
  lim.max_steer = 0.52;
  const Bicycle<double> car({2.9}, lim);
  Stanley<Bicycle<double>>::Params sp;
  sp.cruise.speed = 30.0 / 3.6;
  sp.k = 0.5;        // PythonRobotics' gain
  sp.k_soft = 0.01;  // it has no softening term
  auto steer_at = [&](const auto& law, double vx, Pose2<double> pose = {0, 5, 0.349}) {
    typename std::decay_t<decltype(law)>::State st{};
    Observation<double> o;
    o.pose = pose;
    o.twist = {vx, 0, 0};
    o.dt = 0.1;
    return law(o, course, st).command.steer;
  };
  const Stanley<Bicycle<double>> stanley(car, sp);
  const double at_rest = steer_at(stanley, 0.0), at_speed = steer_at(stanley, 30.0 / 3.6);
  INFO("steering at rest " << at_rest << ", at 8.33 m/s " << at_speed);
  CHECK(std::abs(at_rest - at_speed) > 0.05);       // eq. 6.21 sees the speed
  CHECK(std::abs(at_rest) > std::abs(at_speed));    // at rest the cross-track term is stronger
  auto sp_cmd = sp;
  sp_cmd.speed_source = SpeedSource::commanded;
  const Stanley<Bicycle<double>> stanley_cmd(car, sp_cmd);
  CHECK(steer_at(stanley_cmd, 0.0) == Approx(steer_at(stanley_cmd, 30.0 / 3.6)));  // the old behaviour, selectable
  // Pure pursuit: the look-ahead follows the measured speed.
  PurePursuit<Bicycle<double>>::Params pp;
  pp.cruise.speed = 30.0 / 3.6;
  const PurePursuit<Bicycle<double>> pursuit(car, pp);
  const Pose2<double> near{0, 0.5, 0.1};
  CHECK(std::abs(steer_at(pursuit, 0.0, near) - steer_at(pursuit, 30.0 / 3.6, near)) > 0.02);

  // Start-up on a plant whose speed loop is slow (tau 1 s): the measured
  // speed gives less overshoot than the commanded one.
  auto overshoot = [&](SpeedSource src) {
    const auto road = shapes::line<double>(120.0).value();
    Stanley<Bicycle<double>>::Params p;  // default gains
    p.cruise.speed = 30.0 / 3.6;
    p.speed_source = src;
    const Stanley<Bicycle<double>> law(car, p);
    Stanley<Bicycle<double>>::State st;
    sim::PlantParams<Bicycle<double>> plant_params;
    plant_params.truth = car;
    plant_params.tau = {1.0, 0.05};
    // 0.5 m left of the road, heading 0.5 rad towards it, at rest.
    auto plant = sim::Plant<Bicycle<double>>::create(plant_params, car.make_state({0, 0.5, -0.5}), 0.02).value();
    double worst = 0;
    for (int k = 0; k < 1000; ++k) {
      const auto out = law(plant.observe(), road, st);
      if (out.status == Status::goal_reached) break;
      worst = std::min(worst, plant.true_state().pose.y);  // started left of it: below 0 is overshoot
      plant.step(out.command);
    }
    return -worst;
  };
  const double with_measured = overshoot(SpeedSource::measured), with_commanded = overshoot(SpeedSource::commanded);
  std::printf("Stanley start-up overshoot (speed lag 1 s): measured speed %.3f m, commanded speed %.3f m\n",
              with_measured, with_commanded);
  CHECK(with_commanded > 0.2);  // the commanded speed overshoots by 0.29 m here
  CHECK(with_measured < 0.7 * with_commanded);
}
