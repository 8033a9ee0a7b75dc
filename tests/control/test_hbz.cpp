// SPDX-License-Identifier: MIT
// Tests for control/hbz.hpp and detail/hbz_law.hpp: the HBZ law (eq. 4.15),
// its speed scheme (eq. 4.33), Lyapunov decrease (eq. 4.16), analytic
// derivatives, finiteness at the singular points, reverse driving, and the
// accuracy targets in the reference conditions.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "pathctl/sim/sim.hpp"
#include "test_support.hpp"

using namespace pathctl;
using pathctl_test::Rng;
using pathctl_test::tol;

using pathctl_test::offset_pose;

TEMPLATE_TEST_CASE("HBZ converges on the nominal model from random starts", "[hbz][closed-loop]", float, double) {
  using S = TestType;
  const auto lem = shapes::lemniscate<S>(S(22.15), 2).value();
  const auto ov = shapes::oval<S>(S(10), S(3), 2).value();
  Rng rng(70);
  for (const IcrParams<S>& icr : {IcrParams<S>::grass(), IcrParams<S>::rmp440()}) {
    const SkidSteer<S> m{icr, {S(3), S(4)}};
    for (const auto* path : {&lem, &ov}) {
      for (int i = 0; i < pathctl_test::count(8); ++i) {
        typename Hbz<SkidSteer<S>>::Params p;
        p.v_max = rng.uniform<S>(S(0.5), S(2.5));
        p.max_omega = S(3);
        const Pose2<S> x0 = offset_pose(*path, S(0), rng.uniform<S>(-1, 1), rng.uniform<S>(S(-0.8), S(0.8)));
        const auto r = pathctl_test::run_nominal(Hbz<SkidSteer<S>>(m, p), m, *path, m.make_state(x0), S(12));
        INFO("seed " << pathctl_test::seed() << " case " << i << " x0 " << x0.x << " " << x0.y << " " << x0.theta);
        REQUIRE_FALSE(r.failed);
        REQUIRE(r.goal);
        // With the crab-angle compensation the errors vanish up to the
        // transients of curvature changes, which grow with x_icr: the RMP 440
        // (x_icr = 0.6 m) on the Summit-sized lemniscate (tip radius 1.4 m)
        // keeps about 8 cm; the curvature steps of the oval cost the Summit XL ~4 cm.
        // On the oval the curvature jumps (0 to 1/3 m^-1), so the crab angle
        // of psi jumps by atan(x_icr c): the RMP 440 then swings out by up to
        // ~16 cm before it settles again.
        const bool steps = path == &ov;
        const S bound = icr.x_icr > S(0.5) ? (steps ? S(0.2) : S(0.1)) : S(0.05);
        REQUIRE(r.max_err_settled < bound);
      }
    }
  }
}

TEMPLATE_TEST_CASE("HBZ: V does not increase (eq. 4.16) on the nominal model", "[hbz][lyapunov]", float, double) {
  using S = TestType;
  // Constant curvature (a circle), unsaturated yaw rate, small steps; the
  // speed may change (the proof only needs v bounded and non-vanishing).
  const auto circle = shapes::arc<S>(S(4), S(6)).value();
  const auto line = shapes::line<S>(S(40)).value();
  Rng rng(71);
  for (bool crab : {true, false}) {
    for (const auto* path : {&circle, &line}) {
      for (int i = 0; i < pathctl_test::count(10); ++i) {
        const SkidSteer<S> m{IcrParams<S>::grass(), {S(50), S(1e3)}};
        typename Hbz<SkidSteer<S>>::Params p;
        p.gains.crab_compensation = crab;
        p.v_max = S(2);
        p.max_omega = S(100);
        p.speed_preview = S(0);
        const Hbz<SkidSteer<S>> c(m, p);
        typename Hbz<SkidSteer<S>>::State st;
        auto x = m.make_state(offset_pose(*path, S(0), rng.uniform<S>(S(-0.8), S(0.8)),
                                          rng.uniform<S>(S(-0.6), S(0.6))));
        const S dt = S(0.002);
        S prev = std::numeric_limits<S>::max(), first = 0;
        S worst_rise = 0;
        for (int k = 0; k < 2500; ++k) {
          Observation<S> o;
          o.pose = x.pose;
          o.dt = dt;
          const auto out = c(o, *path, st);
          REQUIRE(out.diag.has_lyapunov);
          if (k == 0) first = out.diag.lyapunov;
          if (k > 0) worst_rise = std::max(worst_rise, out.diag.lyapunov - prev);
          prev = out.diag.lyapunov;
          x = m.integrate(x, out.command, dt);
        }
        INFO("crab " << crab << " case " << i << " V0 " << first << " V_end " << prev);
        // Discrete steps and the smooth sign near u = 0 allow rises of the
        // order of dt^2; V falls by orders of magnitude.
        REQUIRE(worst_rise < pathctl_test::tol<S>(2e-5, 1e-4));
        REQUIRE(prev < S(0.5) * first + S(1e-4));  // and it keeps falling (slowly near u = 0: V' ~ -u^2)
      }
    }
  }
}

TEMPLATE_TEST_CASE("HBZ: psi' is the exact time derivative of psi", "[hbz][derivatives]", float, double) {
  using S = TestType;
  // Integrate eq. 4.12 with the law's own s' on a path with curvature
  // c(s) = c0 + c1 s, and compare psi' of the law with central differences.
  Rng rng(72);
  detail::HbzGains<S> g;
  for (int i = 0; i < pathctl_test::count(50); ++i) {
    g.crab_compensation = i % 2 == 0;
    const S x_icr = rng.uniform<S>(S(-0.6), S(0.6));
    const double c0 = double(rng.uniform<S>(S(-0.5), S(0.5))), c1 = double(rng.uniform<S>(S(-0.1), S(0.1)));
    double xe = double(rng.uniform<S>(-1, 1)), ye = double(rng.uniform<S>(-1, 1));
    double th = double(rng.uniform<S>(S(-1), S(1))), s = 0;
    const double v = double(rng.uniform<S>(S(0.2), S(2))), w = double(rng.uniform<S>(S(-1), S(1)));
    auto eval = [&](double xe_, double ye_, double th_, double s_) {
      return detail::hbz_law<double, double>(
          detail::HbzGains<double>{double(g.gamma), double(g.zeta), double(g.sigma), double(g.theta_a),
                                   double(g.k_psi), g.crab_compensation, double(g.delta), double(g.u_max)},
          double(x_icr), xe_, ye_, th_, c0 + c1 * s_, c1, v, w);
    };
    const auto now = eval(xe, ye, th, s);
    // state derivative along eq. 4.12
    auto deriv = [&](double xe_, double ye_, double th_, double s_, double out[4]) {
      const auto t = eval(xe_, ye_, th_, s_);
      const double c = c0 + c1 * s_;
      out[0] = v * std::cos(th_) + double(x_icr) * w * std::sin(th_) - t.s_dot * (1 - c * ye_);
      out[1] = v * std::sin(th_) - double(x_icr) * w * std::cos(th_) - c * t.s_dot * xe_;
      out[2] = w - c * t.s_dot;
      out[3] = t.s_dot;
    };
    const double h = 1e-5;
    double d[4];
    deriv(xe, ye, th, s, d);
    const auto plus = eval(xe + h * d[0], ye + h * d[1], th + h * d[2], s + h * d[3]);
    const auto minus = eval(xe - h * d[0], ye - h * d[1], th - h * d[2], s - h * d[3]);
    const double fd = (plus.psi - minus.psi) / (2 * h);
    REQUIRE(now.psi_dot == Approx(fd).margin(1e-6));
    REQUIRE(now.y_e_dot == Approx(d[1]).margin(1e-12));
  }
}

TEMPLATE_TEST_CASE("HBZ: the per-step geometry gives every evaluation the values of the full law", "[hbz][derivatives]",
                   float, double) {
  // Hbz and HbzFollow evaluate the law's transcendental terms once per step
  // (detail::HbzGeometry, in scalars) and the law at up to seven (v, w), in
  // scalars and in jets (the implicit yaw rate). In scalars each evaluation
  // is the full law bit for bit; in jets the lifted scalar terms are the
  // full jet law's to rounding (a jet divides through a reciprocal, the
  // scalar F(u) does not): a few ulps of omega and its derivative.
  using S = TestType;
  using J = detail::Jet<S, 1>;
  Rng rng(74);
  detail::HbzGains<S> g;
  int sliding = 0, clamped = 0;
  for (int i = 0; i < 2000; ++i) {
    g.crab_compensation = i % 3 != 0;
    const S x_icr = rng.uniform<S>(S(-0.6), S(0.6));
    const S xe = rng.uniform<S>(-1, 1), ye = rng.uniform<S>(-2, 2);
    // th_e near psi half of the time (the smooth-sign band and F's clamp)
    const S th = i % 2 == 0 ? rng.uniform<S>(S(-3.1), S(3.1)) : -g.theta_a * std::tanh(g.k_psi * ye) + rng.uniform<S>(S(-0.02), S(0.02));
    const S c = rng.uniform<S>(S(-1), S(1)), dc = rng.uniform<S>(S(-0.5), S(0.5));
    const S v = rng.uniform<S>(S(0), S(3)), w = rng.uniform<S>(S(-2), S(2));
    const detail::HbzGeometry<S> geo = detail::hbz_geometry<S, S>(g, x_icr, ye, th, c);
    const auto full = detail::hbz_law<S, S>(g, x_icr, xe, ye, th, c, dc, v, w);
    const auto fast = detail::hbz_terms<S, S>(g, x_icr, geo, xe, ye, c, dc, v, w);
    INFO("case " << i);
    REQUIRE(fast.omega == full.omega);
    REQUIRE(fast.s_dot == full.s_dot);
    REQUIRE(fast.psi_dot == full.psi_dot);
    REQUIRE(fast.u == full.u);
    REQUIRE(detail::hbz_lyapunov(xe, ye, geo, g.sigma) == detail::hbz_lyapunov(xe, ye, full.u, g.sigma));
    if (std::abs(full.u) > g.u_max) ++clamped;
    const J wj = J::variable(w, 0);
    const auto full_j = detail::hbz_law<J, S>(g, x_icr, J(xe), J(ye), J(th), J(c), J(dc), J(v), wj);
    const auto fast_j = detail::hbz_terms<J, S>(g, x_icr, geo, J(xe), J(ye), J(c), J(dc), J(v), wj);
    const S ulps = S(16) * std::numeric_limits<S>::epsilon();
    const S scale = S(1) + std::abs(full_j.phi.v - full_j.psi_dot.v) + std::abs(full_j.omega.v);
    REQUIRE(std::abs(fast_j.omega.v - full_j.omega.v) <= ulps * scale * (S(1) + std::abs(full_j.factor.v)));
    REQUIRE(std::abs(fast_j.omega.d[0] - full_j.omega.d[0]) <=
            ulps * (S(1) + std::abs(full_j.omega.d[0])) * (S(1) + std::abs(full_j.factor.v)));
    REQUIRE(fast_j.s_dot.v == full_j.s_dot.v);
    REQUIRE(std::abs(fast_j.factor.v - full_j.factor.v) <= ulps * std::abs(full_j.factor.v));
    if (std::abs(full.u) < S(0.05)) ++sliding;
  }
  REQUIRE(sliding > 100);  // the band near u = 0 was exercised
  REQUIRE(clamped > 100);  // and u beyond u_max (F's clamp, V's own sine)
}

TEMPLATE_TEST_CASE("HBZ law is finite at u = 0, u = +-pi/2, theta_e = +-pi/2 and v = 0", "[hbz][bad-input]", float, double) {
  using S = TestType;
  detail::HbzGains<S> g;
  g.crab_compensation = false;
  const S y = S(0.3);
  const S psi = -g.theta_a * std::tanh(g.k_psi * y);
  const S cases[] = {psi, psi + pi<S>() / S(2), psi - pi<S>() / S(2), pi<S>() / S(2), -pi<S>() / S(2),
                     psi + S(1e-7), psi - S(1e-7), S(3.14159), S(-3.14159)};
  for (S th : cases) {
    for (S v : {S(0), S(1.5)}) {
      const auto t = detail::hbz_law<S, S>(g, S(0.28), S(0.1), y, th, S(0.5), S(0.1), v, S(0.3));
      INFO("theta_e " << th << " v " << v << " u " << t.u);
      REQUIRE(std::isfinite(t.phi));
      REQUIRE(std::isfinite(t.omega));
      REQUIRE(std::isfinite(t.factor));
      REQUIRE(std::abs(t.factor) <= S(1) / std::cos(g.u_max) + S(1e-3));
    }
  }
  // Exactly u = 0: the smooth sign is 0 there (the printed factor is NaN).
  const auto at0 = detail::hbz_law<S, S>(g, S(0.28), S(0), y, psi, S(0), S(0), S(1), S(0));
  REQUIRE(at0.u == Approx(S(0)).margin(1e-7));
  REQUIRE(std::abs(at0.factor) < S(1e-3));
  // Away from the band the factor is the printed |sin u| / (sin u cos u).
  for (S u : {S(0.2), S(-0.4), S(1.0), S(-1.2)}) {
    const auto t = detail::hbz_law<S, S>(g, S(0.28), S(0), y, psi + u, S(0), S(0), S(1), S(0));
    const S printed = std::abs(std::sin(u)) / (std::sin(u) * std::cos(u));
    REQUIRE(t.factor == Approx(printed).epsilon(1e-3));
  }
  // Whole controller at those poses: finite treads, status ok.
  const auto path = shapes::line<S>(S(20)).value();
  const SkidSteer<S> m = pathctl_test::robot<SkidSteer<S>>();
  const Hbz<SkidSteer<S>> c(m, {});
  for (S th : cases) {
    typename Hbz<SkidSteer<S>>::State st;
    Observation<S> o;
    o.dt = S(0.02);  // [s]
    o.pose = {S(1), y, th};
    const auto out = c(o, path, st);
    REQUIRE(out.status == Status::ok);
    REQUIRE(std::isfinite(out.command.left));
    REQUIRE(std::isfinite(out.command.right));
  }
}

TEMPLATE_TEST_CASE("HBZ speed scheme: eq. 4.33 values, V_m capped, treads never above V_m", "[hbz][speed]", float, double) {
  using S = TestType;
  const IcrParams<S> p = IcrParams<S>::grass();
  const S vm = S(3);
  // Large error: the speeds of eqs. 4.24 / 4.26.
  REQUIRE(hbz_speed(p, vm, S(1), S(0.5), S(0.1), S(0)) == Approx(p.alpha_r * p.y_icr_l * vm / (p.y_icr_l - p.y_icr_r)));
  REQUIRE(hbz_speed(p, vm, S(1), S(0.5), S(-0.1), S(0)) == Approx(-p.alpha_l * p.y_icr_r * vm / (p.y_icr_l - p.y_icr_r)));
  // Small error: eq. 4.32 with the dominant tread.
  REQUIRE(hbz_speed(p, vm, S(0.1), S(0.5), S(0.1), S(0.5)) == Approx(p.alpha_r * vm / (S(1) + std::abs(p.y_icr_r) * S(0.5))));
  REQUIRE(hbz_speed(p, vm, S(0.1), S(0.5), S(-0.1), S(0.5)) == Approx(p.alpha_l * vm / (S(1) + p.y_icr_l * S(0.5))));

  // Commanding 6 m/s on a 3 m/s robot behaves exactly like commanding 3 m/s.
  const auto path = shapes::lemniscate<S>(S(22.15), 1).value();
  const SkidSteer<S> m{IcrParams<S>::grass(), {S(3), S(4)}};
  typename Hbz<SkidSteer<S>>::Params p6, p3;
  p6.v_max = S(6);
  p3.v_max = S(3);
  const Hbz<SkidSteer<S>> c6(m, p6), c3(m, p3);
  typename Hbz<SkidSteer<S>>::State s6, s3;
  auto x = m.make_state({S(0.2), S(-0.1), S(-0.5)});
  for (int k = 0; k < 1500; ++k) {
    Observation<S> o;
    o.dt = S(0.02);  // [s]
    o.pose = x.pose;
    const auto a = c6(o, path, s6), b = c3(o, path, s3);
    REQUIRE(a.command.left == b.command.left);
    REQUIRE(a.command.right == b.command.right);
    REQUIRE(std::abs(a.command.left) <= S(3) + S(1e-5));
    REQUIRE(std::abs(a.command.right) <= S(3) + S(1e-5));
    if (a.status == Status::goal_reached) break;
    x = m.integrate(x, a.command, o.dt);
  }
  // With V_m below the tread limit no tread exceeds V_m either.
  typename Hbz<SkidSteer<S>>::Params p1;
  p1.v_max = S(1.2);
  const Hbz<SkidSteer<S>> c1(m, p1);
  typename Hbz<SkidSteer<S>>::State s1;
  x = m.make_state({S(0.5), S(0.5), S(1.0)});
  for (int k = 0; k < 1000; ++k) {
    Observation<S> o;
    o.dt = S(0.02);  // [s]
    o.pose = x.pose;
    const auto a = c1(o, path, s1);
    REQUIRE(std::max(std::abs(a.command.left), std::abs(a.command.right)) <= S(1.2) + S(1e-5));
    x = m.integrate(x, a.command, o.dt);
  }
}

TEMPLATE_TEST_CASE("HBZ drives reverse sub-paths without oscillation", "[hbz][reverse]", float, double) {
  using S = TestType;
  shapes::ShapeOptions<S> o;
  o.direction = Direction::reverse;
  const auto path = shapes::arc<S>(S(5), S(1.5), o).value();
  Rng rng(73);
  for (int i = 0; i < pathctl_test::count(8); ++i) {
    const SkidSteer<S> m{IcrParams<S>::grass(), {S(3), S(4)}};
    typename Hbz<SkidSteer<S>>::Params p;
    p.v_max = S(1);
    const Hbz<SkidSteer<S>> c(m, p);
    typename Hbz<SkidSteer<S>>::State st;
    // Facing against the path (it is driven backwards).
    auto x = m.make_state(offset_pose(path, S(0), rng.uniform<S>(S(-0.4), S(0.4)), pi<S>() + rng.uniform<S>(S(-0.3), S(0.3))));
    int sign_changes = 0;
    S last_e = 0, max_late = 0;
    bool goal = false;
    for (int k = 0; k < 3000; ++k) {
      Observation<S> ob;
      ob.dt = S(0.02);  // [s]
      ob.pose = x.pose;
      const auto out = c(ob, path, st);
      if (out.status == Status::goal_reached) {
        goal = true;
        break;
      }
      REQUIRE(out.status == Status::ok);
      REQUIRE(out.diag.v <= S(0));
      if (out.diag.s > S(4)) {
        if (std::abs(out.diag.y_e) > S(0.005) && std::abs(last_e) > S(0.005) && (out.diag.y_e > 0) != (last_e > 0)) ++sign_changes;
        if (std::abs(out.diag.y_e) > S(0.005)) last_e = out.diag.y_e;
        max_late = std::max(max_late, std::abs(out.diag.y_e));
      }
      x = m.integrate(x, out.command, ob.dt);
    }
    INFO("case " << i);
    REQUIRE(goal);
    REQUIRE(sign_changes <= 1);
    REQUIRE(max_late < S(0.05));
  }
}

TEMPLATE_TEST_CASE("HBZ rejects bad input with a safe command", "[hbz][bad-input]", float, double) {
  using S = TestType;
  const auto path = shapes::line<S>(S(10)).value();
  const Hbz<SkidSteer<S>> c(pathctl_test::robot<SkidSteer<S>>());
  typename Hbz<SkidSteer<S>>::State st;
  Observation<S> o;
  o.dt = S(0.02);  // [s]
  o.pose.x = std::numeric_limits<S>::quiet_NaN();
  auto out = c(o, path, st);
  REQUIRE(out.status == Status::invalid_input);
  REQUIRE(out.command.left == S(0));
  o = {};
  o.dt = S(0);
  REQUIRE(c(o, path, st).status == Status::invalid_input);
  o = {};
  o.dt = S(0.02);
  o.wheels = {true, std::numeric_limits<S>::infinity(), S(0)};
  REQUIRE(c(o, path, st).status == Status::invalid_input);
  // dt left unset (NaN by default) is invalid input, never a silent 0.02 s.
  REQUIRE(c(Observation<S>{}, path, st).status == Status::invalid_input);
  o = {};
  o.dt = S(0.02);
  REQUIRE(c(o, Polyline<S>{}, st).status == Status::empty_path);
  for (int which = 0; which < 6; ++which) {
    typename Hbz<SkidSteer<S>>::Params p;
    if (which == 0) p.gains.gamma = S(0);
    if (which == 1) p.gains.theta_a = S(2);
    if (which == 2) p.v_max = S(-1);
    if (which == 3) p.epsilon = std::numeric_limits<S>::quiet_NaN();
    if (which == 4) p.max_omega = S(0);
    if (which == 5) p.speed_preview = S(-1);
    const Hbz<SkidSteer<S>> bad(pathctl_test::robot<SkidSteer<S>>(), p);
    REQUIRE_FALSE(bad.valid());
    REQUIRE(bad(Observation<S>{}, path, st).status == Status::invalid_params);
  }
  IcrParams<S> broken = IcrParams<S>::grass();
  broken.y_icr_l = broken.y_icr_r;
  REQUIRE(Hbz<SkidSteer<S>>(pathctl_test::robot_with<SkidSteer<S>>(broken), {})(Observation<S>{}, path, st).status == Status::invalid_params);
}

TEST_CASE("HBZ meets the accuracy targets in the reference conditions", "[hbz][targets][sim]") {
  namespace sc = pathctl::sim::scenarios;
  using I = IcrParams<double>;
  struct Case {
    const char* name;
    sim::Scenario<SkidSteer<double>> scenario;
    bool crab;
    double mean, max;
  };
  std::vector<Case> cases = {
      {"lemniscate, printed psi", sc::reference<double>(), false, 0.16, 0.25},
      {"lemniscate, compensated", sc::reference<double>(), true, 0.07, 0.12},
      {"rectangle, printed psi", sc::summit_field<double>(), false, 0.04, 1e9},
      {"rectangle, compensated", sc::summit_field<double>(), true, 0.04, 1e9},
      {"grass controller on vinyl, compensated", sc::reference<double>(I::vinyl(), I::grass()), true, 0.08, 1e9},
  };
  for (const auto& c : cases) {
    for (double v : {0.5, 1.0, 1.5, 2.0, 2.5}) {
      auto plant = c.scenario.make_plant().value();
      Hbz<SkidSteer<double>>::Params p;
      p.v_max = v;
      p.max_omega = c.scenario.max_omega;
      p.gains.crab_compensation = c.crab;
      const auto r = sim::run(Hbz<SkidSteer<double>>(c.scenario.nominal, p), plant, c.scenario.route,
                              c.scenario.run_config());
      INFO(c.name << " at " << v << " m/s: mean " << r.metrics.mean_abs_error << " max "
                  << r.metrics.max_abs_error << " " << r.metrics.stop_reason);
      REQUIRE(r.metrics.completed);
      REQUIRE(r.metrics.nan_count == 0);
      if (c.scenario.lap_length > 0) REQUIRE(r.metrics.laps == Approx(5.0).margin(1e-3));
      REQUIRE(r.metrics.mean_abs_error <= c.mean);
      REQUIRE(r.metrics.max_abs_error <= c.max);
    }
  }
}

namespace {
// One Hbz step from a hand-set virtual target: robot `behind` metres behind
// the target at s0 and `left` metres left of the path, heading error dth,
// previous yaw-rate command w_prev. Returns the output; `st` keeps the state.
Hbz<SkidSteer<double>>::Output step_at(const Hbz<SkidSteer<double>>& c, const Polyline<double>& path, double s0,
                                       double behind, double left, double dth, double w_prev,
                                       Hbz<SkidSteer<double>>::State& st) {
  const auto q = path.at(s0);
  const double ct = std::cos(q.theta), sn = std::sin(q.theta);
  st = {};
  st.target.initialized = true;
  st.target.s = s0;
  st.target.on_path = path.id();
  st.omega_prev = w_prev;
  Observation<double> o;
  o.pose = {q.x - behind * ct - left * sn, q.y - behind * sn + left * ct, wrap_angle(q.theta + dth)};
  o.dt = 0.02;
  return c(o, path, st);
}

// The law (eq. 4.15 with w = th_e' + c s') evaluated at the step's own
// errors, speed and commanded w: the implicit w must be its fixed point.
double law_residual(const Hbz<SkidSteer<double>>& c, const Polyline<double>& path,
                    const Hbz<SkidSteer<double>>::Output& out, double s) {
  const auto q = path.at(s);
  const auto r = detail::hbz_law<double, double>(c.params().gains, c.model().params().x_icr, out.diag.x_e, out.diag.y_e,
                                                 out.diag.theta_e, q.kappa, q.dkappa, out.diag.v, out.diag.omega);
  return r.omega - out.diag.omega;
}
}  // namespace

TEST_CASE("HBZ implicit w is the law's fixed point when the s' >= 0 clamp switches (issue 14)",
          "[hbz][implicit][issue14]") {
  const SkidSteer<double> robot(IcrParams<double>::grass(), {3.0, 4.0});
  Hbz<SkidSteer<double>>::Params p;
  p.v_max = 1.906;
  const Hbz<SkidSteer<double>> c(robot, p);
  const auto path = shapes::arc<double>(1.0 / 0.7, -3.0).value();
  Hbz<SkidSteer<double>>::State st;
  // The reproduction of the issue: 0.15 m behind, 0.51 m left, -0.49 rad,
  // previous w -1.085 rad/s (the virtual target stalled at that w).
  const auto out = step_at(c, path, 1.0, 0.15, 0.51, -0.49, -1.085, st);
  REQUIRE(out.status == Status::ok);
  INFO("w = " << out.diag.omega);
  CHECK(std::abs(out.diag.omega) < p.max_omega);
  CHECK(std::abs(law_residual(c, path, out, 1.0)) < 1e-9);
  // (The numbers, 0.795 returned against a fixed point of 0.685,
  // come from a slightly different placement; here the old solve returned
  // 0.797 for a fixed point of 0.651.)
  CHECK(out.diag.omega == Approx(0.6515).margin(0.001));
  // Seeded states around the stall: wherever the command is inside the
  // yaw-rate limit, it is the fixed point.
  pathctl_test::Rng rng(1414);
  int checked = 0, switched = 0;
  for (int k = 0; k < pathctl_test::count(1200); ++k) {
    const double s0 = rng.uniform(0.5, 3.0);
    const auto o2 = step_at(c, path, s0, rng.uniform(-0.3, 0.3), rng.uniform(-0.8, 0.8), rng.uniform(-1.2, 1.2),
                            rng.uniform(-1.5, 1.5), st);
    if (o2.status != Status::ok || !(std::abs(o2.diag.omega) < p.max_omega - 1e-9)) continue;
    ++checked;
    const double res = law_residual(c, path, o2, s0);
    if (std::abs(res) > 1e-9) {
      ++switched;
      INFO("s0 " << s0 << " residual " << res);
      CHECK(std::abs(res) < 1e-9);
    }
  }
  CHECK(checked > 100);
  CHECK(switched == 0);
}
