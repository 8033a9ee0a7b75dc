// SPDX-License-Identifier: MIT
// Tests for speed/: the heuristic longitudinal control (eqs. 3.6-3.10), the
// obstacle factor (eq. 5.2), goal approach, speed limit, composition, and the
// WithSpeedPolicy wrapper.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "test_support.hpp"

using namespace pathctl;
using pathctl_test::Rng;

TEMPLATE_TEST_CASE("Heuristic speed terms: exact values, monotone, bounded in (0, 1]", "[speed][heuristic]", float, double) {
  using S = TestType;
  const HeuristicSpeed<S> h;
  // Exact values (eqs. 3.6-3.9).
  REQUIRE(h.curvature_factor(S(2)) == Approx(std::exp(S(-0.1))));
  REQUIRE(h.omega_factor(S(-1)) == Approx(std::exp(S(-0.5))));
  REQUIRE(h.obstacle_factor({true, S(1), S(0)}) == Approx(std::exp(S(-0.3))));
  REQUIRE(h.obstacle_factor({true, S(1), pi<S>() / S(3)}) == Approx(std::exp(S(-0.15))));
  REQUIRE(h.obstacle_factor({true, S(1), pi<S>()}) == S(1));       // behind: no slowdown
  REQUIRE(h.obstacle_factor({true, S(2.5), S(0)}) == S(1));        // out of range
  REQUIRE(h.obstacle_factor({false, S(0.1), S(0)}) == S(1));
  REQUIRE(h.goal_factor(S(2)) == Approx(std::exp(S(-0.2))));
  REQUIRE(h.goal_factor(S(0.01)) == Approx(std::exp(S(-3))));       // capped
  Rng rng(130);
  for (int i = 0; i < pathctl_test::count(500); ++i) {
    const S a = rng.uniform<S>(S(0), S(10)), b = a + rng.uniform<S>(S(0.001), S(5));
    // More curvature, more yaw rate: slower. Farther obstacle / goal: faster.
    REQUIRE(h.curvature_factor(b) <= h.curvature_factor(a));
    REQUIRE(h.omega_factor(b) <= h.omega_factor(a));
    const S da = rng.uniform<S>(S(0.05), S(1.9)), db = std::min(da + rng.uniform<S>(S(0.01), S(1)), S(1.99));
    REQUIRE(h.obstacle_factor({true, db, S(0.2)}) >= h.obstacle_factor({true, da, S(0.2)}));
    REQUIRE(h.goal_factor(b) >= h.goal_factor(a));
    for (S f : {h.curvature_factor(a), h.omega_factor(a), h.obstacle_factor({true, da, S(0.3)}), h.goal_factor(a)}) {
      REQUIRE(f > S(0));
      REQUIRE(f <= S(1));
    }
  }
  REQUIRE_FALSE(HeuristicSpeed<S>{S(-1)}.valid());
}

TEMPLATE_TEST_CASE("Eq. 3.10 on a path: curvature sum independent of the path's sampling", "[speed][heuristic]", float, double) {
  using S = TestType;
  shapes::ShapeOptions<S> coarse, fine;
  coarse.spacing = S(0.2);
  fine.spacing = S(0.01);
  const auto a = shapes::arc<S>(S(2), S(3), coarse).value();
  const auto b = shapes::arc<S>(S(2), S(3), fine).value();
  const HeuristicSpeed<S> h;
  // six samples at 0.1 m over 0.5 m, each |k| = 0.5
  REQUIRE(h.curvature_sum(a, S(1)) == Approx(S(3)).epsilon(1e-3));
  REQUIRE(h.curvature_sum(b, S(1)) == Approx(S(3)).epsilon(1e-3));
  Diagnostics<S> d;
  d.s = S(1);
  d.remaining = a.length() - S(1);
  d.omega = S(0.5);
  Observation<S> o;
  o.dt = S(0.02);  // [s]
  typename HeuristicSpeed<S>::State st;
  const S f = h(o, a, d, st);
  REQUIRE(f == Approx(std::exp(-(S(0.05) * S(3) + S(0.5) * S(0.5) + S(0.4) / d.remaining))).epsilon(1e-3));
}

TEMPLATE_TEST_CASE("Goal approach, speed limit, obstacle policy and composition", "[speed][policy]", float, double) {
  using S = TestType;
  const auto path = shapes::line<S>(S(10)).value();
  Observation<S> o;
  o.dt = S(0.02);  // [s]
  Diagnostics<S> d;
  d.v = S(2);
  d.remaining = S(5);
  GoalPolicy<S> g;
  typename GoalPolicy<S>::State gs;
  REQUIRE(g(o, path, d, gs) == S(1));  // sqrt(2 * 1 * 4.95) > 2
  d.remaining = S(0.5);
  REQUIRE(g(o, path, d, gs) * S(2) == Approx(std::sqrt(S(2) * S(0.45))));
  d.remaining = S(0.01);
  REQUIRE(g(o, path, d, gs) == S(0));  // stops exactly at the end
  SpeedLimit<S> lim;
  lim.max_speed = S(1.5);
  lim.fraction = S(0.9);
  typename SpeedLimit<S>::State ls;
  d.v = S(2);
  REQUIRE(lim(o, path, d, ls) == Approx(S(0.75)));
  d.v = S(1);
  REQUIRE(lim(o, path, d, ls) == Approx(S(0.9)));
  const Compose<SpeedLimit<S>, GoalPolicy<S>, ObstaclePolicy<S>> all(lim, g, ObstaclePolicy<S>{});
  typename decltype(all)::State cs;
  Rng rng(131);
  for (int i = 0; i < pathctl_test::count(300); ++i) {
    d.v = rng.uniform<S>(S(-3), S(3));
    d.remaining = rng.uniform<S>(S(0), S(10));
    o.obstacle = {i % 2 == 0, rng.uniform<S>(S(0), S(3)), rng.uniform<S>(-3, 3)};
    const S f = all(o, path, d, cs);
    REQUIRE(f >= S(0));
    REQUIRE(f <= S(1));
    REQUIRE(std::isfinite(f));
  }
  // A NaN factor becomes 0, never raises speed.
  REQUIRE(detail::unit_factor(std::numeric_limits<S>::quiet_NaN()) == S(0));
  REQUIRE(detail::unit_factor(S(7)) == S(1));
}

TEMPLATE_TEST_CASE("WithSpeedPolicy scales every model's command and keeps its curvature", "[speed][policy]", float, double) {
  using S = TestType;
  const auto path = shapes::arc<S>(S(3), S(2)).value();
  SpeedLimit<S> half;
  half.fraction = S(0.5);
  auto check = [&](auto law, const auto& model) {
    using Law = decltype(law);
    auto wrapped = with_speed_policy(law, half);
    typename Law::State s1;
    typename decltype(wrapped)::State s2;
    Observation<S> o;
    o.dt = S(0.02);  // [s]
    o.pose = {S(0.1), S(0.1), S(0.1)};
    const auto a = law(o, path, s1);
    const auto b = wrapped(o, path, s2);
    REQUIRE(b.status == a.status);
    const Twist2<S> ta = model.body_twist(model.make_state(o.pose), a.command);
    const Twist2<S> tb = model.body_twist(model.make_state(o.pose), b.command);
    REQUIRE(tb.vx == Approx(ta.vx * S(0.5)).margin(1e-5));
    if (std::abs(ta.vx) > S(0.01)) REQUIRE(tb.omega / tb.vx == Approx(ta.omega / ta.vx).epsilon(1e-4));
  };
  check(PurePursuit<Unicycle<S>>(pathctl_test::robot<Unicycle<S>>()), pathctl_test::robot<Unicycle<S>>());
  check(Hbz<SkidSteer<S>>(pathctl_test::robot<SkidSteer<S>>()), pathctl_test::robot<SkidSteer<S>>());
  check(Stanley<Bicycle<S>>(pathctl_test::robot<Bicycle<S>>()), pathctl_test::robot<Bicycle<S>>());
  check(OrthExp<Omni<S>>(pathctl_test::robot<Omni<S>>()), pathctl_test::robot<Omni<S>>());
  // The wrapped controller keeps the contract on bad input.
  auto w = with_speed_policy(PurePursuit<Bicycle<S>>(pathctl_test::robot<Bicycle<S>>()), HeuristicSpeed<S>{});
  typename decltype(w)::State st;
  Observation<S> bad;
  bad.dt = S(0);
  REQUIRE(w(bad, path, st).status == Status::invalid_input);
  auto broken = with_speed_policy(PurePursuit<Bicycle<S>>(pathctl_test::robot<Bicycle<S>>()), HeuristicSpeed<S>{S(-1)});
  typename decltype(broken)::State st2;
  const auto r = broken(Observation<S>{}, path, st2);
  REQUIRE(r.status == Status::invalid_params);
  REQUIRE(r.command.v == S(0));
}

// GoalApproach::limit returns v_max without its sqrt when 2 a (r - tol) >=
// v_max^2, and Cruise caps a first speed by the curve limit without a second
// goal limit (pure pursuit): both must give the formulas' values bit for bit,
// at random magnitudes (v_max down to where v_max^2 is subnormal) and at the
// shortcut's threshold and its neighbours.
TEMPLATE_TEST_CASE("Goal limit and cruise: the shortcuts give the formulas' speeds bit for bit", "[speed][policy]",
                   float, double) {
  using S = TestType;
  Rng rng(1218);
  auto formula = [](const GoalApproach<S>& g, S remaining, S v_max) {
    if (!(remaining > g.tolerance) || !(v_max > S(0))) return S(0);
    return clamp(std::sqrt(S(2) * g.max_decel * (remaining - g.tolerance)), std::min(g.min_speed, v_max), v_max);
  };
  // Exponents of v_max down to below the square root of the smallest normal.
  const int lowest = std::numeric_limits<S>::min_exponent / 2 - 8;
  int shortcut = 0, sqrt_taken = 0;
  for (int i = 0; i < 20000; ++i) {
    GoalApproach<S> g;
    g.max_decel = std::exp2(rng.uniform<S>(S(-6), S(4)));
    g.min_speed = i % 5 == 0 ? S(0) : std::exp2(rng.uniform<S>(S(-12), S(1)));
    g.tolerance = std::exp2(rng.uniform<S>(S(-10), S(0)));
    const S v_max = i % 7 == 0 ? std::ldexp(rng.uniform<S>(S(1), S(2)), rng.integer(lowest, -20))
                               : std::exp2(rng.uniform<S>(S(-4), S(3)));
    // Around the threshold remaining = tol + v_max^2 / (2 a), or anywhere.
    S remaining = i % 2 == 0 ? g.tolerance + v_max * v_max / (S(2) * g.max_decel)
                             : g.tolerance + std::exp2(rng.uniform<S>(S(-20), S(8)));
    for (int k = rng.integer(-3, 3); k != 0; k += k > 0 ? -1 : 1) {
      remaining = std::nextafter(remaining, k > 0 ? std::numeric_limits<S>::infinity() : S(0));
    }
    if (i % 13 == 0) {
      // v_max^2 subnormal and 2 a (r - tol) at it: sqrt(fl(v_max^2)) may be
      // below v_max there, so the shortcut must not be taken.
      const int e = rng.integer(std::numeric_limits<S>::min_exponent - std::numeric_limits<S>::digits,
                                std::numeric_limits<S>::min_exponent - 2);
      const S v = std::ldexp(rng.uniform<S>(S(1), S(2)), e / 2);
      const S d = g.tolerance * S(0x1p-20);
      g.min_speed = S(0);
      g.max_decel = v * v / (S(2) * d);
      if (!(g.max_decel > S(0))) continue;
      remaining = g.tolerance + d;
      const S want = formula(g, remaining, v);
      INFO("subnormal case " << i << " v_max " << v << " a " << g.max_decel);
      REQUIRE(g.limit(remaining, v) == want);
      continue;
    }
    const S want = formula(g, remaining, v_max);
    const S got = g.limit(remaining, v_max);
    INFO("case " << i << " v_max " << v_max << " remaining " << remaining << " a " << g.max_decel << " tol "
                 << g.tolerance);
    REQUIRE(got == want);
    const S x = S(2) * g.max_decel * (remaining - g.tolerance);
    (x >= v_max * v_max ? shortcut : sqrt_taken) += 1;

    Cruise<S> c;
    c.goal = g;
    c.speed = std::exp2(rng.uniform<S>(S(-3), S(3)));
    c.max_lateral_accel = i % 3 == 0 ? S(0) : std::exp2(rng.uniform<S>(S(-3), S(3)));
    const S kappa = i % 11 == 0 ? S(0) : rng.uniform<S>(S(-5), S(5));
    const S first = c(v_max, remaining, S(0));
    REQUIRE(c.curve_limit(first, kappa) == c(v_max, remaining, kappa));
    REQUIRE(std::min(first, c(v_max, remaining, kappa)) == c(v_max, remaining, kappa));
  }
  REQUIRE(shortcut > 2000);
  REQUIRE(sqrt_taken > 2000);
}
