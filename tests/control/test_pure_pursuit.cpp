// SPDX-License-Identifier: MIT
// Tests for control/pure_pursuit.hpp and the controller contract.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "test_support.hpp"

using namespace pathctl;
using pathctl_test::Rng;
using pathctl_test::run_nominal;

namespace {

template <class Model>
void converges_from_random_starts(const Model& m, const Polyline<typename Model::Scalar>& path,
                                  typename Model::Scalar speed, typename Model::Scalar bound,
                                  std::uint64_t salt) {
  using S = typename Model::Scalar;
  typename PurePursuit<Model>::Params p;
  p.cruise.speed = speed;
  const PurePursuit<Model> pp(m, p);
  REQUIRE(pp.valid());
  Rng rng(salt);
  for (int i = 0; i < pathctl_test::count(10); ++i) {
    const PathPoint<S> start = path.at(S(0));
    const S off = rng.uniform<S>(S(-0.8), S(0.8));
    const S dth = rng.uniform<S>(S(-0.6), S(0.6));
    const Pose2<S> x0{start.x - std::sin(start.theta) * off, start.y + std::cos(start.theta) * off,
                      wrap_angle(start.theta + dth)};
    const auto r = run_nominal(pp, m, path, m.make_state(x0), S(15));
    INFO(Model::name << " seed " << pathctl_test::seed() << " case " << i << " offset " << off
                     << " heading " << dth);
    REQUIRE_FALSE(r.failed);
    REQUIRE(r.goal);                       // reaches the goal and stops
    REQUIRE(r.max_err_settled < bound);    // converged onto the path
    REQUIRE(distance(r.final_pose.position(), path.back().position()) < S(0.3));
  }
}

}  // namespace

TEMPLATE_TEST_CASE("Pure pursuit converges on every model (lemniscate, oval)", "[control][closed-loop]", float, double) {
  using S = TestType;
  const auto lem = shapes::lemniscate<S>(S(22.15), 2).value();
  const auto ov = shapes::oval<S>(S(10), S(3), 2).value();
  for (const auto* path : {&lem, &ov}) {
    // Bounds: the tight lemniscate tips (radius 1.4 m) at 1 m/s with a 0.8 m
    // look-ahead cut the corner by a few centimetres.
    converges_from_random_starts(pathctl_test::robot<Unicycle<S>>(), *path, S(1.0), S(0.08), 30);
    converges_from_random_starts(pathctl_test::robot<Bicycle<S>>(), *path, S(1.0), S(0.08), 31);
    converges_from_random_starts(pathctl_test::robot<BiSteer<S>>(), *path, S(1.0), S(0.08), 32);
    converges_from_random_starts(pathctl_test::robot<Omni<S>>(), *path, S(1.0), S(0.08), 33);
    // Skid-steer with x_icr = 0.28 m slides sideways in curves (v_y = -x_icr
    // omega): pure pursuit, which ignores it, keeps a bounded offset.
    converges_from_random_starts(pathctl_test::robot<SkidSteer<S>>(), *path, S(1.0), S(0.25), 34);
    converges_from_random_starts(pathctl_test::robot_with<SkidSteer<S>>(IcrParams<S>::differential(S(0.5))), *path, S(1.0),
                                 S(0.08), 35);
  }
}

TEMPLATE_TEST_CASE("Pure pursuit is accurate at high speed on a gentle path", "[control][closed-loop]", float, double) {
  using S = TestType;
  const auto path = shapes::oval<S>(S(40), S(15), 1).value();
  typename Bicycle<S>::Limits lim = pathctl_test::robot<Bicycle<S>>().limits();
  lim.max_speed = S(6);
  converges_from_random_starts(Bicycle<S>({S(2.5)}, lim), path, S(6), S(0.2), 36);
}

TEMPLATE_TEST_CASE("Pure pursuit drives reverse sub-paths backwards", "[control][reverse]", float, double) {
  using S = TestType;
  // Out along a curve and back: two sub-paths, the second driven in reverse.
  const std::vector<Vec2<S>> wp = [] {
    std::vector<Vec2<S>> w;
    for (int i = 0; i <= 60; ++i) w.push_back({S(0.1) * S(i), S(0)});
    for (int i = 1; i <= 60; ++i) {
      const S a = S(i) / S(60) * S(1.2);
      w.push_back({S(6) - S(4) * std::sin(a), S(4) * (S(1) - std::cos(a))});
    }
    return w;
  }();
  auto subs = split_at_cusps<S>(wp);
  REQUIRE(subs.ok());
  REQUIRE(subs->size() == 2);
  const auto& rev = (*subs)[1];
  REQUIRE(rev.direction() == Direction::reverse);
  for (int model = 0; model < 3; ++model) {
    Rng rng(40 + std::uint64_t(model));
    for (int i = 0; i < pathctl_test::count(10); ++i) {
      const S off = rng.uniform<S>(S(-0.3), S(0.3));
      // Robot at the cusp facing +x (it drove the first piece forwards).
      const Pose2<S> x0{S(6), off, rng.uniform<S>(S(-0.2), S(0.2))};
      typename PurePursuit<Unicycle<S>>::Params p;
      p.cruise.speed = S(0.6);
      if (model == 0) {
        const Unicycle<S> m = pathctl_test::robot<Unicycle<S>>();
        const auto r = run_nominal(PurePursuit<Unicycle<S>>(m, p), m, rev, m.make_state(x0), S(1.5));
        REQUIRE(r.goal);
        REQUIRE(r.max_v <= S(0));  // never drives forwards on a reverse path
        REQUIRE(r.max_err_settled < S(0.06));
      } else if (model == 1) {
        const Bicycle<S> m = pathctl_test::robot<Bicycle<S>>();
        typename PurePursuit<Bicycle<S>>::Params pb;
        pb.cruise.speed = S(0.6);
        const auto r = run_nominal(PurePursuit<Bicycle<S>>(m, pb), m, rev, m.make_state(x0), S(1.5));
        REQUIRE(r.goal);
        REQUIRE(r.max_v <= S(0));
        REQUIRE(r.max_err_settled < S(0.06));
      } else {
        const SkidSteer<S> m = pathctl_test::robot_with<SkidSteer<S>>(IcrParams<S>::differential(S(0.5)));
        typename PurePursuit<SkidSteer<S>>::Params ps;
        ps.cruise.speed = S(0.6);
        const auto r = run_nominal(PurePursuit<SkidSteer<S>>(m, ps), m, rev, m.make_state(x0), S(1.5));
        REQUIRE(r.goal);
        REQUIRE(r.max_v <= S(0));
        REQUIRE(r.max_err_settled < S(0.06));
      }
    }
  }
}

TEMPLATE_TEST_CASE("Pure pursuit slows down and stops at the goal", "[control]", float, double) {
  using S = TestType;
  const auto path = shapes::line<S>(S(10)).value();
  const Unicycle<S> m = pathctl_test::robot<Unicycle<S>>();
  typename PurePursuit<Unicycle<S>>::Params p;
  p.cruise.speed = S(1.5);
  const PurePursuit<Unicycle<S>> pp(m, p);
  typename PurePursuit<Unicycle<S>>::State st;
  auto x = m.make_state({0, 0, 0});
  S last_v = 0;
  bool reached = false;
  for (int k = 0; k < 3000 && !reached; ++k) {
    Observation<S> o;
    o.dt = S(0.02);  // [s]
    o.pose = x.pose;
    const auto out = pp(o, path, st);
    if (out.status == Status::goal_reached) {
      reached = true;
      REQUIRE(out.command.v == S(0));
      REQUIRE(out.command.omega == S(0));
      break;
    }
    // Deceleration bounded by the goal approach (1 m/s^2) plus the first step.
    if (k > 0) REQUIRE(last_v - out.command.v <= S(1.0) * o.dt + S(0.06));
    last_v = out.command.v;
    x = m.integrate(x, out.command, o.dt);
  }
  REQUIRE(reached);
  REQUIRE(x.pose.x == Approx(S(10)).margin(S(0.06)));
  REQUIRE(last_v <= S(0.1));
}

TEMPLATE_TEST_CASE("Pure pursuit rejects bad input with a safe command", "[control][bad-input]", float, double) {
  using S = TestType;
  const auto path = shapes::line<S>(S(10)).value();
  const Bicycle<S> m = pathctl_test::robot<Bicycle<S>>();
  const PurePursuit<Bicycle<S>> pp(m, {});
  typename PurePursuit<Bicycle<S>>::State st;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const S inf = std::numeric_limits<S>::infinity();
  Observation<S> o;
  o.dt = S(0.02);  // [s]
  o.steering = S(0.3);
  auto expect_safe = [&](const Observation<S>& obs, const Polyline<S>& pth, Status want) {
    const auto out = pp(obs, pth, st);
    REQUIRE(out.status == want);
    REQUIRE(out.command.v == S(0));
    // holds the measured steering (when it is finite)
    if (std::isfinite(obs.steering)) REQUIRE(out.command.steer == Approx(obs.steering));
    REQUIRE(std::isfinite(out.command.steer));
  };
  Observation<S> bad = o;
  bad.pose.x = nan;
  expect_safe(bad, path, Status::invalid_input);
  bad = o;
  bad.pose.theta = inf;
  expect_safe(bad, path, Status::invalid_input);
  bad = o;
  bad.dt = S(0);
  expect_safe(bad, path, Status::invalid_input);
  bad = o;
  bad.dt = S(-0.02);
  expect_safe(bad, path, Status::invalid_input);
  bad = o;
  bad.twist.vx = nan;
  expect_safe(bad, path, Status::invalid_input);
  bad = o;
  bad.steering = nan;
  expect_safe(bad, path, Status::invalid_input);
  expect_safe(o, Polyline<S>{}, Status::empty_path);

  typename PurePursuit<Bicycle<S>>::Params badp;
  badp.lookahead_min = S(-1);
  const PurePursuit<Bicycle<S>> invalid(m, badp);
  REQUIRE_FALSE(invalid.valid());
  REQUIRE(invalid(o, path, st).status == Status::invalid_params);
  typename Bicycle<S>::Params wb = pathctl_test::robot<Bicycle<S>>().params();
  wb.wheelbase = S(0);
  const PurePursuit<Bicycle<S>> invalid_model(pathctl_test::robot_with<Bicycle<S>>(wb), {});
  REQUIRE(invalid_model(o, path, st).status == Status::invalid_params);
  // A good observation still works after the bad ones.
  const auto good = pp(o, path, st);
  REQUIRE(good.status == Status::ok);
  REQUIRE(good.command.v > S(0));
}

TEMPLATE_TEST_CASE("Pure pursuit commands are finite at exotic poses", "[control][bad-input]", float, double) {
  using S = TestType;
  const auto path = shapes::lemniscate<S>(S(22.15), 1).value();
  Rng rng(50);
  const SkidSteer<S> m = pathctl_test::robot<SkidSteer<S>>();
  const PurePursuit<SkidSteer<S>> pp(m, {});
  for (int i = 0; i < pathctl_test::count(500); ++i) {
    typename PurePursuit<SkidSteer<S>>::State st;
    Observation<S> o;
    o.pose = {rng.uniform<S>(-1e3, 1e3), rng.uniform<S>(-1e3, 1e3), rng.uniform<S>(-1e3, 1e3)};
    if (i % 3 == 0) o.pose = {S(0), S(0), S(0)};  // exactly on the crossing
    o.dt = rng.uniform<S>(S(1e-6), S(10));
    const auto out = pp(o, path, st);
    REQUIRE(std::isfinite(out.command.left));
    REQUIRE(std::isfinite(out.command.right));
    REQUIRE((is_operational(out.status) || out.status == Status::goal_reached));
  }
}

// Eq. 6.18 from the look-ahead point's bearing alpha = atan2(b_y, b_x):
// kappa = 2 sin(alpha) / max(|b|, l_min / 2), a point behind the robot
// steered to as if abeam (sin alpha = +-1). The look-ahead is fixed (gain 0,
// l_min = l_max = 2 m) so that the point is known; poses near the end put
// it at the path's end less than l_min / 2 away, poses facing away behind.
TEMPLATE_TEST_CASE("Pure pursuit steers on eq. 6.18's circle: ahead, behind and near the end", "[control]", float,
                   double) {
  using S = TestType;
  const auto path = shapes::lemniscate<S>(S(22.15), 1).value();
  const Unicycle<S> m = presets::lab<Unicycle<S>>();
  typename PurePursuit<Unicycle<S>>::Params p;
  p.lookahead_gain = S(0);
  p.lookahead_min = S(2);
  p.lookahead_max = S(2);
  const PurePursuit<Unicycle<S>> pp(m, p);
  REQUIRE(pp.valid());
  const S tol = std::is_same<S, float>::value ? S(1e-4) : S(1e-12);
  Rng rng(618);
  int ahead = 0, behind = 0, near_end = 0;
  for (int i = 0; i < pathctl_test::count(3000); ++i) {
    const S s0 = i % 4 == 0 ? path.length() - rng.uniform<S>(S(0.3), S(0.95)) : rng.uniform<S>(S(0), path.length());
    const PathPoint<S> q = path.at(s0);
    const S off = rng.uniform<S>(S(-0.2), S(0.2));
    Observation<S> o;
    o.dt = S(0.02);
    o.pose = {q.x - std::sin(q.theta) * off, q.y + std::cos(q.theta) * off,
              wrap_angle(q.theta + rng.uniform<S>(S(-3.1), S(3.1)))};
    typename PurePursuit<Unicycle<S>>::State st;
    const auto out = pp(o, path, st);
    if (out.status != Status::ok || !(out.diag.v > S(0))) continue;
    ProjectionHint<S> h;
    const S s = path.project(o.pose.position(), h).s;
    const PathPoint<S> t = path.at(std::min(s + S(2), path.length()));
    const S c = std::cos(o.pose.theta), sn = std::sin(o.pose.theta);
    const S dx = t.x - o.pose.x, dy = t.y - o.pose.y;
    const S bx = c * dx + sn * dy, by = -sn * dx + c * dy;
    const S alpha = std::atan2(by, bx);
    const S r = std::sqrt(bx * bx + by * by);
    const S sin_a = std::abs(alpha) > pi<S>() / S(2) ? (by < S(0) ? S(-1) : S(1)) : std::sin(alpha);
    const S expected = S(2) * sin_a / std::max(r, S(1));
    const S kappa = out.diag.omega / out.diag.v;
    INFO("case " << i << " b = (" << bx << ", " << by << ") kappa " << kappa << " expected " << expected);
    REQUIRE(std::abs(kappa - expected) <= tol * (S(1) + std::abs(expected)));
    if (bx < S(0)) ++behind;
    else if (r < S(1)) ++near_end;
    else ++ahead;
  }
  INFO("ahead " << ahead << " behind " << behind << " near the end " << near_end);
  REQUIRE(ahead > pathctl_test::count(3000) / 4);
  REQUIRE(behind > pathctl_test::count(3000) / 10);
  REQUIRE(near_end > pathctl_test::count(3000) / 40);
}

TEMPLATE_TEST_CASE("Polyline::project_point is project() without the Frenet errors", "[path][projection]", float,
                   double) {
  using S = TestType;
  shapes::ShapeOptions<S> o;
  o.spacing = S(0.05);
  const auto path = shapes::lemniscate<S>(S(22.15), 2, o).value();
  Rng rng(1801);
  ProjectionHint<S> ha, hb;
  Vec2<S> p = path.at(S(0)).position();
  for (int k = 0; k < 3000; ++k) {
    // A walk along the path with jumps (re-acquisition) now and then.
    const S s = rng.uniform<S>(S(0), path.length());
    const auto q = path.at(s);
    p = rng.integer(0, 20) == 0 ? Vec2<S>{q.x + rng.uniform<S>(S(-3), S(3)), q.y + rng.uniform<S>(S(-3), S(3))}
                                : Vec2<S>{p.x + rng.uniform<S>(S(-0.05), S(0.05)), p.y + rng.uniform<S>(S(-0.05), S(0.05))};
    const Projection<S> a = path.project(p, ha);
    const Projection<S> b = path.project_point(p, hb);
    REQUIRE(a.s == b.s);
    REQUIRE(a.point.x == b.point.x);
    REQUIRE(a.point.y == b.point.y);
    REQUIRE(a.theta == b.theta);
    REQUIRE(a.kappa == b.kappa);
    REQUIRE(a.dkappa == b.dkappa);
    REQUIRE(a.distance == b.distance);
    REQUIRE(a.segment == b.segment);
    REQUIRE(a.reacquired == b.reacquired);
    REQUIRE(b.lateral == S(0));
    REQUIRE(b.along == S(0));
    REQUIRE(ha.s == hb.s);
    REQUIRE(ha.segment == hb.segment);
  }
}
