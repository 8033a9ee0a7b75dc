// SPDX-License-Identifier: MIT
// Tests for the generic laws: OrthExp (eqs. 3.1-3.4, 3.11), Ofc (section
// 6.4.5), Dwa (eqs. 5.7-5.14) and PotentialField (eqs. 5.5-5.6).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "test_support.hpp"

using namespace pathctl;
using pathctl_test::Rng;

namespace {
template <class Model>
void orth_exp_converges(const Model& m, std::uint64_t salt, double bound) {
  const auto lem = shapes::lemniscate<double>(30.0, 1).value();
  Rng rng(salt);
  for (int i = 0; i < pathctl_test::count(8); ++i) {
    typename OrthExp<Model>::Params p;
    p.cruise.speed = rng.uniform(0.3, 1.0);
    const double off = rng.uniform(-0.6, 0.6);
    const Pose2<double> x0 = pathctl_test::offset_pose(lem, 2.0, off, rng.uniform(-0.5, 0.5));
    const auto r = pathctl_test::run_nominal(OrthExp<Model>(m, p), m, lem, m.make_state(x0), 8.0);
    INFO(Model::name << " case " << i);
    REQUIRE(r.goal);
    REQUIRE(r.max_err_settled < bound);
  }
}
}  // namespace

TEST_CASE("OrthExp converges on every model", "[orth_exp][closed-loop]") {
  orth_exp_converges(pathctl_test::robot<Omni<double>>(), 150, 0.03);
  orth_exp_converges(pathctl_test::robot<Unicycle<double>>(), 151, 0.12);
  orth_exp_converges(pathctl_test::robot_with<SkidSteer<double>>(IcrParams<double>::differential(0.5)), 152, 0.12);
  // Steered models: P on the robot-frame angle leaves an offset in curves
  // (no curvature feed-forward in the law): about L / (k R).
  orth_exp_converges(pathctl_test::robot<Bicycle<double>>(), 153, 0.15);
  orth_exp_converges(pathctl_test::robot<BiSteer<double>>(), 154, 0.15);
}

TEST_CASE("OrthExp omni heading modes", "[orth_exp]") {
  const auto line = shapes::line<double>(10).value();
  for (HeadingMode mode : {HeadingMode::fixed, HeadingMode::along_path, HeadingMode::look_at}) {
    OrthExp<Omni<double>>::Params p;
    p.heading_mode = mode;
    p.heading = 1.0;
    p.look_at = {5, 5};
    const Omni<double> m = pathctl_test::robot<Omni<double>>();
    const OrthExp<Omni<double>> c(m, p);
    OrthExp<Omni<double>>::State st;
    auto x = m.make_state({0, 0.5, -0.5});
    for (int k = 0; k < 300; ++k) {
      Observation<double> o;
      o.dt = 0.02;  // [s]
      o.pose = x.pose;
      x = m.integrate(x, c(o, line, st).command, o.dt);
    }
    const double want = mode == HeadingMode::fixed ? 1.0
                        : mode == HeadingMode::along_path ? 0.0
                                                          : std::atan2(5 - x.pose.y, 5 - x.pose.x);
    // The look-at bearing turns as the robot drives; the PD trails it.
    REQUIRE(angle_diff(x.pose.theta, want) == Approx(0).margin(mode == HeadingMode::look_at ? 0.15 : 0.02));
    REQUIRE(std::abs(x.pose.y) < 0.05);  // translation converged independently of the heading
  }
}

TEST_CASE("Ofc keeps its goal offset to a target moving on a circle", "[ofc][closed-loop]") {
  for (int model = 0; model < 2; ++model) {
    Ofc<Unicycle<double>>::Params p;
    p.goal = {1.5, 0.0};
    const Unicycle<double> m = pathctl_test::robot<Unicycle<double>>();
    const Ofc<Unicycle<double>> c(m, p);
    Ofc<Unicycle<double>>::State st;
    auto x = m.make_state({3.0, -1.5, 1.6});
    const double R = 4.0, w = 0.15 * (model == 0 ? 1 : -1);  // target speed 0.6 m/s
    double worst = 0;
    for (int k = 0; k < 3000; ++k) {
      const double t = 0.02 * k;
      const double a = w * t;
      Observation<double> o;
      o.dt = 0.02;  // [s]
      o.pose = x.pose;
      o.target = {true, {R * std::cos(a), R * std::sin(a), a + (w > 0 ? 1.5708 : -1.5708)}, R * std::abs(w)};
      const Polyline<double> none;
      const auto out = c(o, none, st);
      REQUIRE(out.status == Status::ok);
      if (t > 30) {
        const Vec2<double> M = to_body(x.pose, o.target.pose.position());
        worst = std::max(worst, distance(M, p.goal));
      }
      x = m.integrate(x, out.command, 0.02);
    }
    INFO("worst offset error " << worst);
    REQUIRE(worst < 0.15);
  }
  // No target: a safe stop with a clear status.
  const Ofc<Unicycle<double>> c(pathctl_test::robot<Unicycle<double>>());
  Ofc<Unicycle<double>>::State st;
  Observation<double> none;
  none.dt = 0.02;
  const auto out = c(none, Polyline<double>{}, st);
  REQUIRE(out.status == Status::not_found);
  REQUIRE(out.command.v == 0.0);
}

TEST_CASE("Ofc follows a path by placing the target ahead on it", "[ofc][closed-loop]") {
  Ofc<Unicycle<double>>::Params p;
  p.mode = Ofc<Unicycle<double>>::Mode::path;
  p.cruise.speed = 0.8;
  const Unicycle<double> m = pathctl_test::robot<Unicycle<double>>();
  const auto path = shapes::oval<double>(6, 3, 1).value();
  const auto r = pathctl_test::run_nominal(Ofc<Unicycle<double>>(m, p), m, path, m.make_state({0, 0.3, 0.2}), 4.0);
  REQUIRE(r.goal);
  REQUIRE(r.max_err_settled < 0.2);  // pure-pursuit-like corner cutting with a 1.5 m look-ahead
}

namespace {
// A random world of circular obstacles scanned into a point set.
void random_world(Rng& rng, ObstacleSet<double>& set, int n) {
  set.clear();
  for (int i = 0; i < n; ++i) {
    const Vec2<double> c{rng.uniform(1.0, 15.0), rng.uniform(-3.0, 3.0)};
    const double r = rng.uniform(0.1, 0.6);
    for (int k = 0; k < 24; ++k) {
      const double a = 6.283185307179586 * k / 24;
      set.add({c.x + r * std::cos(a), c.y + r * std::sin(a)});
    }
  }
  set.build();
}
}  // namespace

TEST_CASE("Dwa and PotentialField never exceed the braking-distance speed", "[dwa][potential_field][property]") {
  const auto path = shapes::line<double>(20).value();
  Rng rng(160);
  ObstacleSet<double> set;
  set.reserve(4000);
  Dwa<Unicycle<double>>::Params dp;
  dp.footprint.length = dp.footprint.width = 0.4;
  PotentialField<Unicycle<double>>::Params pp;
  pp.footprint = dp.footprint;
  typename Unicycle<double>::Limits lim = pathctl_test::robot<Unicycle<double>>().limits();
  lim.max_speed = 2.5;
  lim.max_wheel_speed = 3.5;
  const Unicycle<double> m(pathctl_test::robot<Unicycle<double>>().params(), lim);
  const Dwa<Unicycle<double>> dwa(m, dp);
  const PotentialField<Unicycle<double>> pf(m, pp);
  int dwa_blocked = 0, steps = 0;
  for (int world = 0; world < pathctl_test::count(10); ++world) {
    random_world(rng, set, rng.integer(3, 25));
    Dwa<Unicycle<double>>::State ds;
    PotentialField<Unicycle<double>>::State ps;
    auto xd = m.make_state({0, rng.uniform(-0.3, 0.3), 0});
    auto xp = xd;
    for (int k = 0; k < 600; ++k) {
      Observation<double> o;
      o.dt = 0.02;  // [s]
      o.obstacles = &set;
      o.pose = xd.pose;
      const auto a = dwa(o, path, ds);
      if (a.status == Status::blocked) ++dwa_blocked;
      ++steps;
      // eq. 5.11 for the command actually sent
      const double dist = detail::free_distance_on_arc(&set, xd.pose, a.command.v, a.command.omega,
                                                       dp.footprint.bounding_radius(), dp.horizon, dp.rollout_step);
      REQUIRE(a.command.v <= std::sqrt(2 * dist * dp.brake_v) + 1e-9);
      xd = m.integrate(xd, a.command, o.dt);
      o.pose = xp.pose;
      const auto b = pf(o, path, ps);
      const double distp = detail::free_distance_on_arc(&set, xp.pose, b.command.v, b.command.omega,
                                                        pp.footprint.bounding_radius(), pp.horizon, 0.1);
      REQUIRE(b.command.v <= std::sqrt(2 * distp * pp.brake) + 1e-9);
      xp = m.integrate(xp, b.command, o.dt);
      // Neither drives into an obstacle point.
      REQUIRE_FALSE(set.any_within(xd.pose.position(), 0.1));
      REQUIRE_FALSE(set.any_within(xp.pose.position(), 0.1));
    }
  }
  INFO("DWA blocked steps " << dwa_blocked << " of " << steps);
  REQUIRE(dwa_blocked < steps);
}

TEST_CASE("Dwa chooses the best admissible sample of eq. 5.14 (brute force), grids inside and beyond its rollout cache",
          "[dwa][property]") {
  const auto path = shapes::line<double>(20).value();
  Rng rng(161);
  ObstacleSet<double> set;
  set.reserve(1000);
  using D = Dwa<Unicycle<double>>;
  const Unicycle<double> m = pathctl_test::robot<Unicycle<double>>();
  int checked = 0;
  for (const auto& grid : {std::pair<int, int>{9, 21}, std::pair<int, int>{17, 31}}) {
    D::Params dp;
    dp.footprint.length = dp.footprint.width = 0.4;
    dp.samples_v = grid.first;
    dp.samples_w = grid.second;
    const D dwa(m, dp);
    for (int c = 0; c < pathctl_test::count(30); ++c) {
      random_world(rng, set, rng.integer(3, 25));
      D::State st;
      st.v = rng.uniform(0.0, 2.0);
      st.w = rng.uniform(-1.0, 1.0);
      const D::State before = st;
      Observation<double> o;
      o.dt = 0.02;  // [s]
      o.obstacles = &set;
      o.pose = {rng.uniform(0.0, 6.0), rng.uniform(-0.5, 0.5), rng.uniform(-0.4, 0.4)};
      const auto out = dwa(o, path, st);
      // The oracle: every sample evaluated and scored from scratch.
      ProjectionHint<double> hint;
      const auto pr = path.project(o.pose.position(), hint);
      const auto aim = path.at(std::min(pr.s + dp.aim_distance, path.length()));
      const double v_lim = std::min({dp.v_max, m.max_speed(), dp.goal.limit(path.length() - pr.s, dp.v_max)});
      const double T = std::max(dp.window_time, o.dt);
      const double v_lo = clamp(before.v - dp.accel_v * T, 0.0, v_lim), v_hi = clamp(before.v + dp.accel_v * T, 0.0, v_lim);
      const double w_lo = clamp(before.w - dp.accel_w * T, -dp.omega_max, dp.omega_max);
      const double w_hi = clamp(before.w + dp.accel_w * T, -dp.omega_max, dp.omega_max);
      const double radius = dp.footprint.bounding_radius() + dp.safety_margin;
      struct Term {
        double v, w, heading, dnorm;
      };
      std::vector<Term> terms;
      for (int i = 0; i < dp.samples_v; ++i) {
        for (int j = 0; j < dp.samples_w; ++j) {
          const double v = v_lo + (v_hi - v_lo) * i / (dp.samples_v - 1);
          const double w = w_lo + (w_hi - w_lo) * j / (dp.samples_w - 1);
          const double dist = detail::free_distance_on_arc(&set, o.pose, v, w, radius, dp.horizon, dp.rollout_step);
          if (v > std::sqrt(2 * dist * dp.brake_v) || std::abs(w) > std::sqrt(2 * dist * dp.brake_w)) continue;
          const auto pred = integrate_twist(o.pose, Twist2<double>{v, 0.0, w}, dp.heading_time);
          const double bearing = angle_diff(std::atan2(aim.y - pred.y, aim.x - pred.x), pred.theta);
          terms.push_back({v, w, 1 - std::abs(bearing) / pi<double>(), std::min(dist, dp.dist_max) / dp.dist_max});
        }
      }
      if (terms.empty()) {
        REQUIRE(out.status == Status::blocked);
        continue;
      }
      double h_min = 1e300, h_max = -1e300, d_min = 1e300, d_max = -1e300;
      for (const Term& q : terms) {
        h_min = std::min(h_min, q.heading);
        h_max = std::max(h_max, q.heading);
        d_min = std::min(d_min, q.dnorm);
        d_max = std::max(d_max, q.dnorm);
      }
      auto score = [&](const Term& q) {
        const double hn = h_max > h_min ? (q.heading - h_min) / (h_max - h_min) : 1.0;
        const double dn = d_max > d_min ? (q.dnorm - d_min) / (d_max - d_min) : 1.0;
        return dp.alpha * hn + dp.beta * dn + dp.gamma * q.v / v_lim;
      };
      double best = -1e300, chosen = -1e300;
      for (const Term& q : terms) {
        best = std::max(best, score(q));
        if (std::abs(q.v - st.v) < 1e-12 && std::abs(q.w - st.w) < 1e-12) chosen = score(q);
      }
      INFO("grid " << dp.samples_v << " x " << dp.samples_w << " case " << c);
      if (out.status == Status::blocked) {
        // Only standing still in contact was admissible.
        REQUIRE(st.v == 0.0);
        continue;
      }
      REQUIRE(chosen > -1e300);  // the command is one of the admissible samples
      REQUIRE(chosen >= best - 1e-9);
      REQUIRE(out.command.v == Approx(st.v).margin(1e-12));
      ++checked;
    }
  }
  REQUIRE(checked > pathctl_test::count(30));
}

TEST_CASE("Dwa's rollouts end at the deciding length: the admissibility and clearance term of the full horizon",
          "[dwa][property]") {
  // A rollout stops at detail::dwa_deciding_length (a step beyond dist_max
  // and both braking distances): every sample must get the same
  // admissibility (eq. 5.11) and the same clearance term as with a rollout
  // over the whole horizon, over random fields, poses, arcs and parameters.
  Rng rng(162);
  ObstacleSet<double> set;
  set.reserve(1000);
  int capped = 0, touched_late = 0;
  for (int c = 0; c < pathctl_test::count(200); ++c) {
    random_world(rng, set, rng.integer(3, 25));
    const double step = rng.uniform(0.02, 0.3), horizon = rng.uniform(0.5, 8.0), dist_max = rng.uniform(0.2, 5.0);
    const double bv = rng.uniform(0.3, 4.0), bw = rng.uniform(0.3, 6.0), radius = rng.uniform(0.05, 0.6);
    const Pose2<double> pose{rng.uniform(0.0, 6.0), rng.uniform(-1.0, 1.0), rng.uniform(-3.0, 3.0)};
    for (int k = 0; k < 20; ++k) {
      const double v = rng.uniform(0.0, 3.0), w = rng.uniform(-2.0, 2.0);
      const double cap = detail::dwa_deciding_length(dist_max, bv, bw, step, horizon, v, w);
      const double full = detail::free_distance_on_arc(&set, pose, v, w, radius, horizon, step);
      const double part = detail::free_distance_on_arc(&set, pose, v, w, radius, cap, step);
      auto admissible = [&](double d) { return !(v > std::sqrt(2 * d * bv) || std::abs(w) > std::sqrt(2 * d * bw)); };
      INFO("case " << c << " v " << v << " w " << w << " cap " << cap << " full " << full << " part " << part);
      REQUIRE(admissible(part) == admissible(full));
      REQUIRE(std::min(part, dist_max) == std::min(full, dist_max));
      REQUIRE(part <= full);
      if (cap < horizon) ++capped;
      if (part < full && full < horizon) ++touched_late;
    }
  }
  REQUIRE(capped > 500);
  REQUIRE(touched_late > 50);
}

TEST_CASE("Dwa and PotentialField follow a free path and pass an obstacle", "[dwa][potential_field][closed-loop]") {
  const auto path = shapes::line<double>(15).value();
  ObstacleSet<double> set;
  set.reserve(100);
  for (int k = 0; k < 24; ++k) {
    const double a = 6.283185307179586 * k / 24;
    set.add({7 + 0.3 * std::cos(a), 0.1 + 0.3 * std::sin(a)});
  }
  set.build();
  const Unicycle<double> m = pathctl_test::robot<Unicycle<double>>();
  Dwa<Unicycle<double>>::Params dp;
  dp.footprint.length = dp.footprint.width = 0.4;
  PotentialField<Unicycle<double>>::Params pp;
  pp.footprint = dp.footprint;
  for (int which = 0; which < 2; ++which) {
    auto x = m.make_state({0, 0, 0});
    Dwa<Unicycle<double>>::State ds;
    PotentialField<Unicycle<double>>::State ps;
    bool goal = false;
    double closest = 1e9;
    for (int k = 0; k < 4000 && !goal; ++k) {
      Observation<double> o;
      o.dt = 0.02;  // [s]
      o.pose = x.pose;
      o.obstacles = &set;
      const auto out = which == 0 ? Dwa<Unicycle<double>>(m, dp)(o, path, ds) : PotentialField<Unicycle<double>>(m, pp)(o, path, ps);
      goal = out.status == Status::goal_reached;
      closest = std::min(closest, set.distance(x.pose.position()));
      x = m.integrate(x, out.command, o.dt);
    }
    INFO((which == 0 ? "DWA" : "PF") << " closest " << closest);
    REQUIRE(goal);
    REQUIRE(closest > 0.2);  // the disc radius is 0.28: no contact with the centre inside 0.2
  }
}

TEST_CASE("Generic laws reject bad input", "[generic][bad-input]") {
  const auto path = shapes::line<double>(5).value();
  Observation<double> bad;
  bad.dt = 0.02;  // [s]
  bad.pose.y = std::numeric_limits<double>::infinity();
  OrthExp<Bicycle<double>>::State s1;
  REQUIRE(OrthExp<Bicycle<double>>(pathctl_test::robot<Bicycle<double>>())(bad, path, s1).status == Status::invalid_input);
  Dwa<SkidSteer<double>>::State s2;
  REQUIRE(Dwa<SkidSteer<double>>(pathctl_test::robot<SkidSteer<double>>())(bad, path, s2).status == Status::invalid_input);
  PotentialField<Omni<double>>::State s3;
  REQUIRE(PotentialField<Omni<double>>(pathctl_test::robot<Omni<double>>())(bad, path, s3).status == Status::invalid_input);
  Ofc<Bicycle<double>>::State s4;
  REQUIRE(Ofc<Bicycle<double>>(pathctl_test::robot<Bicycle<double>>())(bad, path, s4).status == Status::invalid_input);
  Dwa<Unicycle<double>>::Params dp;
  dp.samples_w = 1;
  REQUIRE_FALSE(Dwa<Unicycle<double>>(pathctl_test::robot<Unicycle<double>>(), dp).valid());
  PotentialField<Unicycle<double>>::Params pp;
  pp.rho0 = -1;
  REQUIRE_FALSE(PotentialField<Unicycle<double>>(pathctl_test::robot<Unicycle<double>>(), pp).valid());
  OrthExp<Omni<double>>::Params op;
  op.k = 0;
  REQUIRE_FALSE(OrthExp<Omni<double>>(pathctl_test::robot<Omni<double>>(), op).valid());
  // Dwa boxed in: every sample collides, so it stops with Status::blocked.
  ObstacleSet<double> wall;
  wall.reserve(1000);
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j)
      if (std::max(std::abs(i), std::abs(j)) == 20) wall.add({0.02 * i, 0.02 * j});
  wall.build();
  Observation<double> boxed;
  boxed.dt = 0.02;  // [s]
  boxed.obstacles = &wall;
  Dwa<Unicycle<double>>::State s5;
  const auto out = Dwa<Unicycle<double>>(pathctl_test::robot<Unicycle<double>>())(boxed, path, s5);
  REQUIRE(out.status == Status::blocked);
  REQUIRE(out.command.v == 0.0);
}
