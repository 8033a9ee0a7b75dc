// SPDX-License-Identifier: MIT
// Tests for control/slpinl.hpp (eqs. 4.51-4.54) and control/pbr.hpp
// (eqs. 4.55-4.58).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "test_support.hpp"

using namespace pathctl;
using pathctl_test::Rng;

using pathctl_test::offset_pose;

TEMPLATE_TEST_CASE("SLPINL converges on the nominal unicycle from random starts", "[slpinl][closed-loop]", float, double) {
  using S = TestType;
  const auto lem = shapes::lemniscate<S>(S(22.15), 2).value();
  const auto ov = shapes::oval<S>(S(10), S(3), 2).value();
  Rng rng(90);
  typename Unicycle<S>::Limits lim = pathctl_test::robot<Unicycle<S>>().limits();
  lim.max_speed = S(2.5);
  lim.max_wheel_speed = S(3.5);
  const Unicycle<S> m(pathctl_test::robot<Unicycle<S>>().params(), lim);
  for (const auto* path : {&lem, &ov}) {
    for (int i = 0; i < pathctl_test::count(10); ++i) {
      typename Slpinl<Unicycle<S>>::Params p;
      p.v_max = rng.uniform<S>(S(0.3), S(2.0));
      p.max_omega = S(3);
      const Pose2<S> x0 = offset_pose(*path, S(0.5), rng.uniform<S>(-1, 1), rng.uniform<S>(S(-0.8), S(0.8)));
      const auto r = pathctl_test::run_nominal(Slpinl<Unicycle<S>>(m, p), m, *path, m.make_state(x0), S(10));
      INFO("case " << i << " v_max " << p.v_max);
      REQUIRE_FALSE(r.failed);
      REQUIRE(r.goal);
      REQUIRE(r.max_err_settled < S(0.03));
    }
  }
}

TEMPLATE_TEST_CASE("SLPINL: V of eq. 4.52 does not increase on the nominal unicycle", "[slpinl][lyapunov]", float, double) {
  using S = TestType;
  const auto circle = shapes::arc<S>(S(4), S(6)).value();
  Rng rng(91);
  typename Unicycle<S>::Limits lim = pathctl_test::robot<Unicycle<S>>().limits();
  lim.max_omega = S(100);
  lim.max_wheel_speed = S(100);
  const Unicycle<S> m(pathctl_test::robot<Unicycle<S>>().params(), lim);
  for (int i = 0; i < pathctl_test::count(10); ++i) {
    typename Slpinl<Unicycle<S>>::Params p;
    p.max_omega = S(100);
    p.v_max = S(1.2);
    p.epsilon = S(100);  // constant speed V_m / (1 + b |c|): the proof's v
    const Slpinl<Unicycle<S>> c(m, p);
    typename Slpinl<Unicycle<S>>::State st;
    auto x = m.make_state(offset_pose(circle, S(0), rng.uniform<S>(S(-0.8), S(0.8)), rng.uniform<S>(S(-0.6), S(0.6))));
    S prev = std::numeric_limits<S>::max(), first = 0, worst = 0;
    const S dt = S(0.002);
    for (int k = 0; k < 3000; ++k) {
      Observation<S> o;
      o.pose = x.pose;
      o.dt = dt;
      const auto out = c(o, circle, st);
      if (k == 0) first = out.diag.lyapunov;
      else worst = std::max(worst, out.diag.lyapunov - prev);
      prev = out.diag.lyapunov;
      x = m.integrate(x, out.command, dt);
    }
    INFO("case " << i << " V0 " << first << " V " << prev);
    REQUIRE(worst < pathctl_test::tol<S>(2e-5, 1e-4));
    REQUIRE(prev < S(0.05) * first + S(1e-5));
  }
}

TEMPLATE_TEST_CASE("SLPINL is finite at theta_e = delta and on SkidSteer", "[slpinl][bad-input]", float, double) {
  using S = TestType;
  const auto path = shapes::line<S>(S(20)).value();
  typename Slpinl<Unicycle<S>>::Params p;
  const Slpinl<Unicycle<S>> c(pathctl_test::robot<Unicycle<S>>(), p);
  // theta_e = delta(y_e) exactly: the printed quotient is 0/0.
  for (S y : {S(0), S(0.4), S(-0.7)}) {
    const S delta = -p.theta_a * std::tanh(p.k_delta * y);
    typename Slpinl<Unicycle<S>>::State st;
    Observation<S> o;
    o.dt = S(0.02);  // [s]
    o.pose = {S(1), y, delta};
    const auto out = c(o, path, st);
    REQUIRE(out.status == Status::ok);
    REQUIRE(std::isfinite(out.command.v));
    REQUIRE(std::isfinite(out.command.omega));
  }
  // On a skid-steered robot (as in the thesis): treads within the limit.
  const SkidSteer<S> skid = pathctl_test::robot<SkidSteer<S>>();
  typename Slpinl<SkidSteer<S>>::Params ps;
  ps.v_max = S(5);
  const Slpinl<SkidSteer<S>> cs(skid, ps);
  const auto r = pathctl_test::run_nominal(cs, skid, shapes::oval<S>(S(10), S(4), 1).value(),
                                           skid.make_state({S(0), S(0.3), S(0)}), S(5));
  REQUIRE(r.goal);
  typename Slpinl<Unicycle<S>>::Params bad;
  bad.k2 = S(-1);
  typename Slpinl<Unicycle<S>>::State bst;
  REQUIRE(Slpinl<Unicycle<S>>(pathctl_test::robot<Unicycle<S>>(), bad)(Observation<S>{}, path, bst).status == Status::invalid_params);
}

TEMPLATE_TEST_CASE("PBR converges on a skid-steer it identifies online", "[pbr][closed-loop]", float, double) {
  using S = TestType;
  // The true robot has ICRs the EKF starts far from; alpha = 1 (PBR's model).
  const IcrParams<S> truth{S(0.3), S(0.4), S(-0.36), S(1), S(1)};
  const SkidSteer<S> m{truth, {S(3), S(4)}};
  const auto line = shapes::line<S>(S(40)).value();
  Rng rng(92);
  for (int i = 0; i < pathctl_test::count(8); ++i) {
    typename Pbr<SkidSteer<S>>::Params p;
    p.speed = rng.uniform<S>(S(0.5), S(1.5));
    const Pbr<SkidSteer<S>> c(m, p);
    const auto r = pathctl_test::run_nominal(c, m, line, m.make_state(offset_pose(line, S(0), rng.uniform<S>(S(-0.8), S(0.8)), rng.uniform<S>(S(-0.5), S(0.5)))), S(15));
    INFO("case " << i);
    REQUIRE(r.goal);
    REQUIRE(r.max_err_settled < S(0.05));
  }
  // On curves eq. 4.57 has no curvature feed-forward: a bounded offset.
  const auto ov = shapes::oval<S>(S(10), S(5), 1).value();
  typename Pbr<SkidSteer<S>>::Params p;
  p.speed = S(1);
  const auto r = pathctl_test::run_nominal(Pbr<SkidSteer<S>>(m, p), m, ov, m.make_state({S(0), S(0), S(0)}), S(3));
  REQUIRE(r.goal);
  REQUIRE(r.max_err_settled < S(0.5));
  p.curvature_feedforward = true;
  const auto rf = pathctl_test::run_nominal(Pbr<SkidSteer<S>>(m, p), m, ov, m.make_state({S(0), S(0), S(0)}), S(3));
  REQUIRE(rf.goal);
  REQUIRE(rf.mean_err_settled < r.mean_err_settled);
}

TEMPLATE_TEST_CASE("PBR: sin(theta_e)/theta_e is finite at theta_e = 0 and the offset follows the estimate", "[pbr][defects]", float, double) {
  using S = TestType;
  const auto line = shapes::line<S>(S(20)).value();
  const SkidSteer<S> m = pathctl_test::robot_with<SkidSteer<S>>(IcrParams<S>{S(0.2), S(0.4), S(-0.4), S(1), S(1)});
  const Pbr<SkidSteer<S>> c(m, {});
  // Exactly on the path and aligned: theta_e = 0 (NaN in the reference code).
  typename Pbr<SkidSteer<S>>::State st;
  Observation<S> o;
  o.dt = S(0.02);  // [s]
  o.pose = {S(1), S(0), S(0)};
  auto out = c(o, line, st);
  REQUIRE(out.status == Status::ok);
  REQUIRE(std::isfinite(out.command.left));
  REQUIRE(std::isfinite(out.command.right));
  // The offset path is recomputed from the current estimate every step (the
  // reference code froze it at the first estimate). With a heading error
  // th_e the virtual drive P = Q + R(theta) q and its offset path point
  // P' = p + R(theta_t) q differ laterally by about x_icr sin(th_e): with
  // x_icr = +0.5 m the drive is left of P' (steer right, w lower), with
  // -0.5 m right of it. Change the estimate between two steps of the same
  // state: the command follows.
  Observation<S> ob;
  ob.dt = S(0.02);  // [s]
  ob.pose = {S(2), S(0), S(0.3)};
  ob.wheels = {true, S(0), S(0)};
  typename Pbr<SkidSteer<S>>::State s2;
  (void)c(ob, line, s2);  // initialise the filter
  S w_of[2];
  for (int k = 0; k < 2; ++k) {
    const S x_icr = k == 0 ? S(0.5) : S(-0.5);
    s2.ekf.x(3) = S(-0.4);
    s2.ekf.x(4) = S(0.4);
    s2.ekf.x(5) = x_icr;
    s2.ekf.x(0) = ob.pose.x;
    s2.ekf.x(1) = ob.pose.y;
    s2.ekf.x(2) = ob.pose.theta;
    s2.ekf.P.setIdentity();
    s2.ekf.P *= S(1e-8);  // the update keeps the planted estimate
    const auto a = c(ob, line, s2);
    REQUIRE(c.estimate(s2).x_icr == Approx(x_icr).margin(1e-3));
    w_of[k] = a.diag.omega;
  }
  REQUIRE(w_of[0] < w_of[1] - S(0.05));
}

TEMPLATE_TEST_CASE("PBR drives reverse sub-paths and rejects bad input", "[pbr][reverse][bad-input]", float, double) {
  using S = TestType;
  shapes::ShapeOptions<S> opt;
  opt.direction = Direction::reverse;
  const auto rev = shapes::line<S>(S(15), opt).value();
  const SkidSteer<S> m = pathctl_test::robot_with<SkidSteer<S>>(IcrParams<S>{S(0.2), S(0.4), S(-0.4), S(1), S(1)});
  typename Pbr<SkidSteer<S>>::Params p;
  p.speed = S(0.8);
  const auto r = pathctl_test::run_nominal(Pbr<SkidSteer<S>>(m, p), m, rev, m.make_state({S(0), S(0.3), pi<S>()}), S(6));
  REQUIRE(r.goal);
  REQUIRE(r.max_v <= S(1e-6));
  REQUIRE(r.max_err_settled < S(0.05));
  const Pbr<SkidSteer<S>> c(m, p);
  typename Pbr<SkidSteer<S>>::State st;
  Observation<S> o;
  o.dt = -S(1);
  REQUIRE(c(o, rev, st).status == Status::invalid_input);
  typename Pbr<SkidSteer<S>>::Params bad = p;
  bad.ekf.r_xy = S(0);
  REQUIRE_FALSE(Pbr<SkidSteer<S>>(m, bad).valid());
  bad = p;
  bad.k1 = std::numeric_limits<S>::quiet_NaN();
  REQUIRE(Pbr<SkidSteer<S>>(m, bad)(Observation<S>{}, rev, st).status == Status::invalid_params);
}

TEMPLATE_TEST_CASE("SLPINL drives reverse sub-paths and is finite at v = 0", "[slpinl][reverse]", float, double) {
  using S = TestType;
  shapes::ShapeOptions<S> opt;
  opt.direction = Direction::reverse;
  const auto rev = shapes::arc<S>(S(5), S(1.2), opt).value();
  const Unicycle<S> m = pathctl_test::robot<Unicycle<S>>();
  typename Slpinl<Unicycle<S>>::Params p;
  p.v_max = S(0.8);
  const auto r = pathctl_test::run_nominal(Slpinl<Unicycle<S>>(m, p), m, rev,
                                           m.make_state(offset_pose(rev, S(0), S(0.3), pi<S>())), S(3));
  REQUIRE(r.goal);
  REQUIRE(r.max_v <= S(1e-6));
  REQUIRE(r.max_err_settled < S(0.05));
  // At the goal the speed is 0: the law stays finite there.
  typename Slpinl<Unicycle<S>>::State st;
  Observation<S> o;
  o.dt = S(0.02);  // [s]
  o.pose = {rev.back().x, rev.back().y, wrap_angle(rev.back().theta + pi<S>())};
  const auto out = Slpinl<Unicycle<S>>(m, p)(o, rev, st);
  REQUIRE(out.status == Status::goal_reached);
  REQUIRE(out.command.v == S(0));
}
