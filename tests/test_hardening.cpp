// SPDX-License-Identifier: MIT
// Regression tests for the findings of the adversarial battery (issues 15
// and 22): every promise of the contract holds for every input. Each case
// names the finding it reproduces; each failed on the code before its fix.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "pathctl/pathctl.hpp"
#include "test_support.hpp"

using namespace pathctl;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

template <class C, class M>
typename C::Output one_step(const C& c, const M& m, const Polyline<double>& path, Pose2<double> pose,
                            double dt = 0.02) {
  typename C::State st{};
  Observation<double> o;
  o.pose = pose;
  o.dt = dt;
  (void)m;
  return c(o, path, st);
}

}  // namespace

// ---- issue 15.1: NaN in the safe command of a steered model -------------

TEMPLATE_TEST_CASE("An invalid steered model gives a finite safe command from every car-like law",
                   "[hardening][issue15]", Bicycle<double>, BiSteer<double>) {
  using M = TestType;
  typename M::Limits lim = pathctl_test::robot<M>().limits();
  lim.max_steer = kNaN;
  const M m(typename M::Params{}, lim);
  REQUIRE_FALSE(m.valid());
  const auto path = shapes::line<double>(10.0).value();
  const Pose2<double> pose{0, 0.5, 0.1};
  auto check = [&](const auto& out) {
    CHECK(out.status == Status::invalid_params);
    CHECK(out.command.v == 0.0);
    CHECK(std::isfinite(out.command.steer));
  };
  check(one_step(PurePursuit<M>(m, {}), m, path, pose));
  check(one_step(Stanley<M>(m, {}), m, path, pose));
  check(one_step(InputScaling<M>(m, {}), m, path, pose));
  check(one_step(AckermannPid<M>(m, {}), m, path, pose));
  check(one_step(OrthExp<M>(m, {}), m, path, pose));
  check(one_step(Ofc<M>(m, {}), m, path, pose));
  check(one_step(Dwa<M>(m, {}), m, path, pose));
  check(one_step(PotentialField<M>(m, {}), m, path, pose));
  // The model's own stop with a NaN measured steering and NaN limits.
  typename M::State x = m.make_state(pose, kNaN);
  CHECK(std::isfinite(m.stop(x).steer));
  x.steer = 0.3;
  CHECK(std::isfinite(m.stop(x).steer));
}

// ---- issue 15.2 / 22.1: the accepted dt range ------------------------------

TEST_CASE("dt outside the documented range is rejected before any state changes", "[hardening][issue15][issue22]") {
  REQUIRE(dt_min<double>() == 1e-5);
  REQUIRE(dt_max<double>() == 10.0);
  const Bicycle<double> m = pathctl_test::robot<Bicycle<double>>();
  const auto path = shapes::line<double>(20.0).value();
  AckermannPid<Bicycle<double>>::Params p;
  p.cruise.speed = 1.0;
  const AckermannPid<Bicycle<double>> c(m, p);
  for (double bad : {std::numeric_limits<double>::denorm_min(), 1e-300, 1e-6, 10.5, 1e9, kNaN, 0.0, -0.02}) {
    AckermannPid<Bicycle<double>>::State st{};
    Observation<double> o;
    o.pose = {0, 0.5, 0};
    o.dt = 0.02;
    (void)c(o, path, st);
    const auto before = st.pid;
    o.dt = bad;
    const auto out = c(o, path, st);
    INFO("dt = " << bad);
    CHECK(out.status == Status::invalid_input);
    CHECK(out.command.v == 0.0);
    CHECK(st.pid.integral == before.integral);
    CHECK(st.pid.d_filtered == before.d_filtered);
  }
  for (double good : {1e-5, 0.001, 0.02, 1.0, 10.0}) {
    AckermannPid<Bicycle<double>>::State st{};
    Observation<double> o;
    o.pose = {0, 0.5, 0};
    o.dt = good;
    INFO("dt = " << good);
    CHECK(c(o, path, st).status == Status::ok);
  }
}

TEST_CASE("One denormal dt does not poison AckermannPid's filter (issue 15.2)", "[hardening][issue15]") {
  const Bicycle<double> m = pathctl_test::robot<Bicycle<double>>();
  const auto path = shapes::line<double>(40.0).value();
  AckermannPid<Bicycle<double>>::Params p;
  p.cruise.speed = 1.0;
  p.pid.tau_d = 0.05;
  p.pid.kd = 0.1;
  p.dead_time = 0;  // the ideal model has no actuation delay to predict
  const AckermannPid<Bicycle<double>> c(m, p);
  auto x = m.make_state({0, 0.3, 0});
  AckermannPid<Bicycle<double>>::State st{};
  int full_lock_ok = 0;
  for (int k = 0; k < 600; ++k) {
    Observation<double> o;
    o.pose = x.pose;
    o.steering = x.steer;
    o.dt = k == 50 ? std::numeric_limits<double>::denorm_min() : 0.02;
    const auto out = c(o, path, st);
    REQUIRE(std::isfinite(out.command.steer));
    REQUIRE(std::isfinite(st.pid.d_filtered));
    REQUIRE(std::isfinite(st.pid.integral));
    if (out.status == Status::ok && std::abs(out.command.steer) >= m.limits().max_steer * 0.999 && k > 100) {
      ++full_lock_ok;
    }
    if (out.status == Status::goal_reached) break;
    x = m.integrate(x, out.command, 0.02);
  }
  CHECK(full_lock_ok == 0);
  CHECK(std::abs(x.pose.y) < 0.05);
}

TEST_CASE("Pid: dt outside the range and invalid params leave the state; a non-finite state is reset and reported",
          "[hardening][issue15]") {
  Pid<double>::Params pp;
  pp.kp = 1;
  pp.ki = 0.5;
  pp.kd = 0.2;
  const Pid<double> pid(pp);
  Pid<double>::State st{};
  (void)pid.update(1.0, -1.0, 0.02, st);
  const auto before = st;
  REQUIRE(pid.update(1.0, -1.0, std::numeric_limits<double>::denorm_min(), st) == 0.0);
  CHECK(st.integral == before.integral);
  CHECK(st.d_filtered == before.d_filtered);
  // Invalid parameters (issue 15.9: Pid ignored Params::valid()).
  Pid<double>::Params badp = pp;
  badp.ki = -1;
  const Pid<double> bad(badp);
  REQUIRE_FALSE(bad.valid());
  Pid<double>::State st2{};
  CHECK(bad.update(1.0, -1.0, 0.02, st2) == 0.0);
  CHECK_FALSE(st2.initialized);
  // A state made non-finite from outside is reset, and the update says so.
  st.d_filtered = kNaN;
  const double u = pid.update(1.0, -1.0, 0.02, st);
  CHECK(std::isfinite(u));
  CHECK(st.fault);
  CHECK(std::isfinite(st.d_filtered));
  (void)pid.update(1.0, -1.0, 0.02, st);
  CHECK_FALSE(st.fault);
}

TEST_CASE("HbzDynamic: one huge dt does not leave a wild desired speed (issue 22.1)", "[hardening][issue22]") {
  const SkidSteer<double> m = pathctl_test::robot<SkidSteer<double>>();
  const auto path = shapes::line<double>(60.0).value();
  const HbzDynamic<SkidSteer<double>> c(m, {});
  auto progress = [&](double bad_dt) {
    auto x = m.make_state({0, 0, 0});
    HbzDynamic<SkidSteer<double>>::State st{};
    double s = 0;
    for (int k = 0; k < 400; ++k) {
      Observation<double> o;
      o.pose = x.pose;
      o.twist = m.body_twist(x, st.started ? m.from_body(st.v_cmd, st.w_cmd, x) : m.stop(x));
      o.dt = k == 20 ? bad_dt : 0.02;
      const auto out = c(o, path, st);
      if (k == 20 && bad_dt > dt_max<double>()) CHECK(out.status == Status::invalid_input);
      REQUIRE(std::isfinite(st.v_d));
      CHECK(st.v_d <= c.params().v_max + 1e-9);
      CHECK(st.v_d >= -1e-9);
      s = out.diag.s;
      x = m.integrate(x, out.command, 0.02);
    }
    return s;
  };
  const double clean = progress(0.02);
  REQUIRE(clean > 10.0);
  CHECK(progress(1e9) > 0.95 * clean);
  // The largest accepted dt integrates the filter exactly: v_d stays between
  // its old value and the target (checked inside), progress is not lost.
  CHECK(progress(10.0) > 0.9 * clean);
}

// ---- issue 15.3: paths whose geometry is not finite -------------------------

TEST_CASE("Polyline rejects waypoints whose geometry overflows, and a NaN min_spacing", "[hardening][issue15]") {
  const double big = 1e308;
  auto r = Polyline<double>::create({{-big, 0}, {big, 0}, {big, 1}});
  CHECK_FALSE(r.ok());
  CHECK(r.status() == Status::invalid_input);
  CHECK(r.message().find("overflow") != std::string::npos);
  // Segments fine, Menger curvature overflowing: tiny wiggle at huge coordinates.
  r = Polyline<double>::create({{0, 0}, {1e-150, 1e-150}, {2e-150, 0}, {1, 0}});
  if (r.ok()) {
    for (Index i = 0; i < r->size(); ++i) {
      CHECK(std::isfinite(r->vertex(i).kappa));
      CHECK(std::isfinite(r->vertex(i).dkappa));
    }
  }
  PolylineOptions<double> o;
  o.min_spacing = kNaN;
  r = Polyline<double>::create({{0, 0}, {0, 0}, {1, 0}}, o);
  CHECK_FALSE(r.ok());
  CHECK(r.status() == Status::invalid_params);
  CHECK(r.message().find("min_spacing") != std::string::npos);
}

// ---- issue 15.4: work sized from unbounded parameters -----------------------

TEST_CASE("Parameters that size work or memory have upper bounds", "[hardening][issue15]") {
  {
    LocalPlanner<SkidSteer<double>>::Params p;
    p.max_step = 1e30;
    CHECK_FALSE(p.valid());
    p = {};
    p.sample_spacing = 1e-12;
    CHECK_FALSE(p.valid());
    p = {};
    p.max_nodes = 1000000000;
    CHECK_FALSE(p.valid());
  }
  {
    Dwa<SkidSteer<double>>::Params p;
    p.horizon = 1e12;
    CHECK_FALSE(p.valid());
  }
  {
    PotentialField<SkidSteer<double>>::Params p;
    p.horizon = 1e12;
    CHECK_FALSE(p.valid());
  }
  {
    HeuristicSpeed<double> h;
    h.lookahead = 1e17;
    h.sample_spacing = 0.1;
    CHECK_FALSE(h.valid());
  }
  // Loops whose count comes from input end: a 1e17 m path sums curvature in
  // a bounded number of samples.
  const auto huge = Polyline<double>::create({{0, 0}, {1e17, 0}}).value();
  CHECK(huge.curvature_sum(0.0, 1e17, 0.1) == 0.0);
  CHECK(huge.curvature_sum(1e17 - 1.0, 1e17, 1e-3) == 0.0);
  // Shape sample counts are bounded before they are converted.
  shapes::ShapeOptions<double> so;
  so.spacing = 1e-12;
  CHECK(shapes::line<double>(1e6, so).status() == Status::invalid_params);
  CHECK(shapes::lemniscate<double>(1e6, 1, so).status() == Status::invalid_params);
  CHECK(shapes::line<double>(1e300).status() == Status::invalid_params);
  CHECK(smooth_path<double>({{0, 0}, {1e6, 0}}, 1e-12).status() == Status::invalid_params);
}

// ---- issue 15.5: huge but finite measured speeds ----------------------------

TEST_CASE("A measured twist far beyond the model's limit is a sensor fault", "[hardening][issue15]") {
  const SkidSteer<double> m = pathctl_test::robot<SkidSteer<double>>();
  const auto path = shapes::line<double>(10.0).value();
  for (double v : {1e308, 1e12, -1e6}) {
    Observation<double> o;
    o.dt = 0.02;  // [s]
    o.pose = {0, 0.2, 0};
    o.twist = {v, 0, 0};
    Hbz<SkidSteer<double>>::State st{};
    INFO("vx = " << v);
    CHECK(Hbz<SkidSteer<double>>(m, {})(o, path, st).status == Status::invalid_input);
    o.twist = {0, 0, v};
    st = {};
    CHECK(Hbz<SkidSteer<double>>(m, {})(o, path, st).status == Status::invalid_input);
  }
  // The planner with such a speed does not reach the obstacle index (no UB).
  ObstacleSet<double> obs;
  obs.reserve(16);
  obs.add({3, 0});
  obs.build();
  using PF = PlannedFollower<LocalPlanner<SkidSteer<double>>, Hbz<SkidSteer<double>>>;
  const PF pf(LocalPlanner<SkidSteer<double>>({}, m), Hbz<SkidSteer<double>>(m, {}));
  PF::State st{};
  Observation<double> o;
  o.dt = 0.02;  // [s]
  o.pose = {0, 0.2, 0};
  o.twist = {1e308, 0, 0};
  o.obstacles = &obs;
  CHECK(pf(o, path, st).status == Status::invalid_input);
  // A plausible overspeed (2x the limit, e.g. downhill) is still accepted.
  o.twist = {2.0 * m.max_speed(), 0, 0};
  CHECK(is_operational(pf(o, path, st).status));
}

// ---- issue 15.6: ObstacleSet::nearest on thin grids -------------------------

TEST_CASE("ObstacleSet::nearest on a thin grid agrees with brute force and is bounded by its range",
          "[hardening][issue15]") {
  ObstacleSet<double> obs;
  obs.reserve(2000);
  for (int i = 0; i < 2000; ++i) obs.add({0.05 * i, 0.0});
  obs.build();
  pathctl_test::Rng rng(15);
  for (int k = 0; k < 200; ++k) {
    const Vec2<double> q{rng.uniform(-5.0, 105.0), rng.uniform(-5.0, 5.0)};
    const double range = rng.uniform(0.1, 8.0);
    double d = -1;
    std::size_t visited = 0;
    const auto i = obs.nearest(q, range, &d, &visited);
    double best = std::numeric_limits<double>::max();
    std::size_t bi = ObstacleSet<double>::npos;
    for (std::size_t j = 0; j < obs.size(); ++j) {
      const double dj = (obs.point(j) - q).norm();
      if (dj < best) {
        best = dj;
        bi = j;
      }
    }
    if (best <= range) {
      REQUIRE(i != ObstacleSet<double>::npos);
      CHECK(d == Approx(best).margin(1e-12));
      (void)bi;
    } else {
      CHECK(i == ObstacleSet<double>::npos);
    }
    // The cells visited are bounded by the query's range, not by the grid.
    const double cell = obs.cell_size();
    const double side = 2.0 * std::ceil(range / cell) + 3.0;
    CHECK(static_cast<double>(visited) <= side * side);
  }
  // Squared distances that overflow: the nearest point is still found.
  ObstacleSet<double> far;
  far.reserve(4);
  far.add({1e200, 0});
  far.build();
  double d = 0;
  CHECK(far.nearest({-1e200, 0}, std::numeric_limits<double>::max(), &d) == 0);
  CHECK(d == Approx(2e200));
}

// ---- issue 15.7: first allocation after the first step ----------------------
// (checked with the counting allocator in test_allocations.cpp)

// ---- issue 15.8: stale state on a new path ----------------------------------

TEST_CASE("A State reused on another path resets itself (issue 15.8)", "[hardening][issue15]") {
  const SkidSteer<double> m = pathctl_test::robot<SkidSteer<double>>();
  const Hbz<SkidSteer<double>> c(m, {});
  const auto long_path = shapes::line<double>(30.0).value();
  Hbz<SkidSteer<double>>::State st{};
  auto x = m.make_state({0, 0, 0});
  for (int k = 0; k < 600; ++k) {  // drive 20-odd metres along the long path
    Observation<double> o;
    o.pose = x.pose;
    o.dt = 0.02;
    const auto out = c(o, long_path, st);
    x = m.integrate(x, out.command, 0.02);
  }
  REQUIRE(st.target.s > 15.0);
  // A new, shorter path that starts where the robot is and ends 2.5 m ahead
  // of it, turned by 90 degrees: a stale s would be clamped to its end.
  shapes::ShapeOptions<double> so;
  so.origin = {x.pose.x, x.pose.y, x.pose.theta + 1.5707963};
  const auto short_path = shapes::line<double>(2.5, so).value();
  Observation<double> o;
  o.pose = x.pose;
  o.dt = 0.02;
  const auto out = c(o, short_path, st);
  CHECK(out.diag.s < 0.3);
  CHECK(st.target.s < 0.3);
  // The same object assigned a new path (same address) is recognised too.
  Polyline<double> holder = long_path;
  Hbz<SkidSteer<double>>::State st2{};
  o.pose = {20, 0, 0};
  (void)c(o, holder, st2);
  REQUIRE(st2.target.s > 19.0);
  holder = short_path;
  (void)c(o, holder, st2);
  CHECK(st2.target.s < 0.3);
}

// ---- issue 15.9: minor ------------------------------------------------------

TEST_CASE("split_at_cusps rejects a NaN cusp angle", "[hardening][issue15]") {
  const auto r = split_at_cusps<double>({{0, 0}, {1, 0}, {0.5, 0.01}, {-1, 0}}, Direction::forward, kNaN);
  CHECK_FALSE(r.ok());
  CHECK(r.status() == Status::invalid_params);
  CHECK(r.message().find("cusp_angle") != std::string::npos);
}

// ---- issue 22.2: PlannedFollower's step cost with the global path length ----

namespace {
/// A Polyline that counts the projections (project() and project_point(),
/// which the planner's node scores use) which, by project()'s documented
/// rule, ran the global search: no valid hint, a re-acquisition, or a
/// windowed match farther than reacquire_distance.
struct CountingPath : Polyline<double> {
  mutable long global_searches{0};
  mutable long calls{0};
  explicit CountingPath(Polyline<double> p) : Polyline<double>(std::move(p)) {}
  Projection<double> project(const Vec2<double>& p, ProjectionHint<double>& h,
                             const ProjectionParams<double>& prm = {}) const noexcept {
    return count(h, prm, [&] { return Polyline<double>::project(p, h, prm); });
  }
  Projection<double> project_point(const Vec2<double>& p, ProjectionHint<double>& h,
                                   const ProjectionParams<double>& prm = {}) const noexcept {
    return count(h, prm, [&] { return Polyline<double>::project_point(p, h, prm); });
  }
  template <class F>
  Projection<double> count(const ProjectionHint<double>& h, const ProjectionParams<double>& prm, F f) const noexcept {
    const bool had_hint = h.valid;
    const Projection<double> r = f();
    ++calls;
    if (!had_hint || r.reacquired || r.distance > prm.reacquire_distance) ++global_searches;
    return r;
  }
};
}  // namespace

TEST_CASE("The local planner scores its nodes with projections bounded to the corridor (issue 22.2)",
          "[hardening][issue22]") {
  const SkidSteer<double> m = pathctl_test::robot<SkidSteer<double>>();
  const CountingPath path(shapes::oval<double>(10.0, 3.0, 100).value());
  LocalPlanner<SkidSteer<double>>::Params lp;
  const LocalPlanner<SkidSteer<double>> planner(lp, m);
  LocalPlanner<SkidSteer<double>>::Workspace ws;
  ws.reserve(lp);
  // The robot on the path, its hint valid; obstacles force nodes off it.
  ObstacleSet<double> obs;
  obs.reserve(64);
  for (int i = 0; i < 10; ++i) obs.add({3.0 + 0.1 * i, 0.0});
  obs.build();
  ProjectionHint<double> hint;
  (void)path.Polyline<double>::project({0.0, 0.0}, hint);
  path.calls = path.global_searches = 0;
  const Status st = planner.plan({0, 0, 0}, 1.5, path, obs, ws, &hint);
  REQUIRE(is_operational(st));
  REQUIRE(path.calls > 50);
  CHECK(path.global_searches == 0);
}

TEST_CASE("IcrEkf::predict rejects a dt outside the range and leaves the filter (issue 22.1)",
          "[hardening][issue22]") {
  const IcrEkf<double> ekf{};
  auto st = ekf.init({1, 2, 0.3});
  REQUIRE(ekf.predict(st, {1.0, 1.2}, 0.02) == Status::ok);
  const auto before = st;
  for (double bad : {1e9, 10.5, 1e-7, std::numeric_limits<double>::denorm_min(), kNaN}) {
    INFO("dt = " << bad);
    CHECK(ekf.predict(st, {1.0, 1.2}, bad) == Status::invalid_input);
    CHECK(st.x == before.x);
    CHECK(st.P == before.P);
  }
  CHECK(ekf.predict(st, {kNaN, 1.2}, 0.02) == Status::invalid_input);
  CHECK(st.P == before.P);
  // The largest accepted gap keeps the covariance finite and symmetric.
  REQUIRE(ekf.predict(st, {1.0, 1.2}, 10.0) == Status::ok);
  CHECK(st.P.allFinite());
  CHECK((st.P - st.P.transpose()).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("A speed policy with invalid parameters gives the model's safe stop (found by the battery)",
          "[hardening][issue15]") {
  const Bicycle<double> m = pathctl_test::robot<Bicycle<double>>();
  const auto path = shapes::line<double>(10.0).value();
  HeuristicSpeed<double> h;
  h.sample_spacing = -1;
  const auto c = with_speed_policy(Stanley<Bicycle<double>>(m, {}), h);
  REQUIRE_FALSE(c.valid());
  decltype(c)::State st{};
  Observation<double> o;
  o.dt = 0.02;  // [s]
  o.pose = {0, 1.0, 0.3};
  o.steering = 0.2;
  const auto out = c(o, path, st);
  CHECK(out.status == Status::invalid_params);
  CHECK(out.command.v == 0.0);
  CHECK(out.command.steer == 0.2);  // held, as Bicycle::stop does
}

// ---- issue 15.2: a state that became non-finite is reset and reported -----

namespace {
template <class C, class M, class Poison>
void poisoned_state_recovers(const C& c, const M& m, const Polyline<double>& path, Poison poison, const char* name) {
  typename C::State st{};
  auto x = m.make_state({0.0, 0.2, 0.0});
  typename M::Command last = m.stop(x);
  for (int k = 0; k < 5; ++k) {  // a few good steps first
    Observation<double> o;
    o.pose = x.pose;
    o.twist = m.body_twist(x, last);
    o.dt = 0.02;
    const auto out = c(o, path, st);
    last = out.command;
    x = m.integrate(x, out.command, 0.02);
  }
  poison(st);
  int operational_after = 0, bad_outputs = 0;
  for (int k = 0; k < 5; ++k) {
    Observation<double> o;
    o.pose = x.pose;
    o.twist = m.body_twist(x, last);
    o.dt = 0.02;
    const auto out = c(o, path, st);
    for (auto v : out.command.to_array()) bad_outputs += std::isfinite(v) ? 0 : 1;
    // Reported on the step that finds it (pathctl's clamp maps NaN to the
    // lower bound, so without the reset a poisoned value would turn silently
    // into a wrong one, e.g. a yaw-rate command of -max_omega).
    if (k == 0) {
      INFO(name);
      CHECK(out.status == Status::numerical_error);
    }
    if (k >= 1 && is_operational(out.status)) ++operational_after;
    last = out.command;
    x = m.integrate(x, out.command, 0.02);
  }
  INFO(name);
  CHECK(bad_outputs == 0);
  CHECK(operational_after == 4);  // reset, not kept: the law works again
}
}  // namespace

TEST_CASE("A controller state made non-finite is reset and the law works again (issue 15.2)",
          "[hardening][issue15]") {
  const double nan = kNaN;
  const auto path = shapes::line<double>(30.0).value();
  const SkidSteer<double> skid = pathctl_test::robot<SkidSteer<double>>();
  const Bicycle<double> car = pathctl_test::robot<Bicycle<double>>();
  const Unicycle<double> uni = pathctl_test::robot<Unicycle<double>>();
  poisoned_state_recovers(Hbz<SkidSteer<double>>(skid, {}), skid, path,
                          [&](auto& st) { st.target.s = nan; st.omega_prev = nan; }, "Hbz");
  poisoned_state_recovers(HbzDynamic<SkidSteer<double>>(skid, {}), skid, path,
                          [&](auto& st) { st.v_d = nan; st.v_cmd = nan; st.w_cmd = nan; }, "HbzDynamic");
  poisoned_state_recovers(Slpinl<SkidSteer<double>>(skid, {}), skid, path, [&](auto& st) { st.target.s = nan; },
                          "Slpinl");
  poisoned_state_recovers(Pbr<SkidSteer<double>>(skid, {}), skid, path,
                          [&](auto& st) { st.ekf.x(4) = nan; st.ekf.P(0, 0) = nan; }, "Pbr");
  poisoned_state_recovers(InputScaling<Bicycle<double>>(car, {}), car, path, [&](auto& st) { st.steer_cmd = nan; },
                          "InputScaling");
  poisoned_state_recovers(Dwa<Unicycle<double>>(uni, {}), uni, path, [&](auto& st) { st.v = nan; st.w = nan; }, "Dwa");
  poisoned_state_recovers(AckermannPid<Bicycle<double>>(car, {}), car, path,
                          [&](auto& st) { st.pid.d_filtered = nan; st.s_next = nan; }, "AckermannPid");
}
