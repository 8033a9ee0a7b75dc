// SPDX-License-Identifier: MIT
// Tests for control/hbz_dynamic.hpp (section 4.6, eqs. 4.44-4.50) and
// control/hbz_follow.hpp (section 5.4, eqs. 5.2-5.4).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "pathctl/sim/sim.hpp"
#include "test_support.hpp"

using namespace pathctl;
using pathctl_test::Rng;

namespace {

// A skid-steered robot whose inputs are accelerations (eq. 4.43):
// eta' = u, q' = S(q) eta (eq. 4.8).
template <class S>
struct AccelPlant {
  IcrParams<S> icr;
  Pose2<S> pose{};
  S v{0}, w{0};
  void step(S v_dot, S w_dot, S dt) {
    const int n = 10;
    for (int k = 0; k < n; ++k) {
      const S h = dt / S(n);
      pose = integrate_twist(pose, Twist2<S>{v, -icr.x_icr * w, w}, h);
      v += v_dot * h;
      w += w_dot * h;
    }
  }
  Observation<S> observe(S dt) const {
    Observation<S> o;
    o.pose = pose;
    o.twist = {v, -icr.x_icr * w, w};
    o.dt = dt;
    return o;
  }
};

}  // namespace

TEMPLATE_TEST_CASE("HbzDynamic: phi' and s'' are exact derivatives along eq. 4.12", "[hbz_dynamic][derivatives]", float, double) {
  using S = TestType;
  (void)S(0);
  // Integrate the path-coordinate model with v(t) = v0 + a t, w(t) = w0 + b t
  // on c(s) = c0 + c1 s and compare the jet derivatives with differences.
  Rng rng(100);
  detail::HbzGains<double> g;
  for (int i = 0; i < pathctl_test::count(50); ++i) {
    g.crab_compensation = i % 2 == 0;
    const double x_icr = double(rng.uniform<S>(S(-0.5), S(0.5)));
    const double c0 = double(rng.uniform<S>(S(-0.4), S(0.4))), c1 = double(rng.uniform<S>(S(-0.05), S(0.05)));
    const double a = double(rng.uniform<S>(-1, 1)), b = double(rng.uniform<S>(-1, 1));
    double xe = double(rng.uniform<S>(S(-0.5), S(0.5))), ye = double(rng.uniform<S>(S(-0.8), S(0.8)));
    double th = double(rng.uniform<S>(S(-0.7), S(0.7))) , s = 1.0;
    const double v = double(rng.uniform<S>(S(0.5), S(2))), w = double(rng.uniform<S>(S(-0.8), S(0.8)));
    auto law = [&](double xe_, double ye_, double th_, double s_, double v_, double w_) {
      return detail::hbz_law<double, double>(g, x_icr, xe_, ye_, th_, c0 + c1 * s_, c1, v_, w_);
    };
    // jets as in HbzDynamic
    const auto now = law(xe, ye, th, s, v, w);
    const double c = c0 + c1 * s;
    const double xd = v * std::cos(th) + x_icr * w * std::sin(th) - now.s_dot * (1 - c * ye);
    const double yd = v * std::sin(th) - x_icr * w * std::cos(th) - c * now.s_dot * xe;
    const double td = w - c * now.s_dot;
    using J = detail::Jet<double, 2>;
    const auto d = detail::hbz_law<J, double>(g, x_icr, J::make(xe, {xd, 0}), J::make(ye, {yd, 0}), J::make(th, {td, 0}),
                                              J::make(c, {c1 * now.s_dot, 0}), J::make(c1, {0, 0}),
                                              J::make(v, {a, 0}), J::make(w, {0, 1}));
    const double phi_dot = d.phi.d[0] + d.phi.d[1] * b;
    const double sdd = d.s_dot.d[0] + d.s_dot.d[1] * b;
    // finite differences along the trajectory
    const double h = 1e-6;
    auto at = [&](double sign) {
      return law(xe + sign * h * xd, ye + sign * h * yd, th + sign * h * td, s + sign * h * now.s_dot, v + sign * h * a,
                 w + sign * h * b);
    };
    const auto p = at(1), m = at(-1);
    if (now.s_clamped || p.s_clamped || m.s_clamped) continue;
    REQUIRE(phi_dot == Approx((p.phi - m.phi) / (2 * h)).margin(1e-4 * (1 + std::abs(phi_dot))));
    REQUIRE(sdd == Approx((p.s_dot - m.s_dot) / (2 * h)).margin(1e-6));
  }
}

TEST_CASE("HbzDynamic converges on an acceleration-input robot and V_1 does not increase", "[hbz_dynamic][lyapunov]") {
  const auto path = shapes::arc<double>(5, 4).value();
  Rng rng(101);
  for (int i = 0; i < pathctl_test::count(10); ++i) {
    AccelPlant<double> plant{IcrParams<double>::grass()};
    const double off = rng.uniform(-0.6, 0.6);
    plant.pose = pathctl_test::offset_pose(path, 0.0, off, rng.uniform(-0.4, 0.4));
    plant.v = rng.uniform(0.3, 1.0);
    HbzDynamic<SkidSteer<double>>::Params p;
    p.v_max = 1.5;
    p.max_v_dot = p.max_omega_dot = 1e6;
    p.max_omega = 1e3;
    p.gains.crab_compensation = true;
    const HbzDynamic<SkidSteer<double>> c(SkidSteer<double>{IcrParams<double>::grass(), {100, 1e4}}, p);
    HbzDynamic<SkidSteer<double>>::State st;
    const double dt = 0.002;
    double prev = 1e300, first = 0, worst = 0, last_e = 0;
    for (int k = 0; k < 5000; ++k) {
      const auto out = c(plant.observe(dt), path, st);
      REQUIRE(out.status == Status::ok);
      if (k == 0) first = out.diag.lyapunov;
      else worst = std::max(worst, out.diag.lyapunov - prev);
      prev = out.diag.lyapunov;
      last_e = out.diag.y_e;
      plant.step(out.v_dot, out.omega_dot, dt);
    }
    INFO("case " << i << " V1 " << first << " -> " << prev);
    REQUIRE(worst < 2e-4);
    REQUIRE(prev < 0.2 * first);
    REQUIRE(std::abs(last_e) < 0.03);
  }
}

TEST_CASE("HbzDynamic also drives a velocity-commanded plant", "[hbz_dynamic][sim]") {
  auto sc = sim::scenarios::reference<double>();
  auto plant = sc.make_plant().value();
  HbzDynamic<SkidSteer<double>>::Params p;
  p.v_max = 1.5;
  p.max_omega = sc.max_omega;
  const auto r = sim::run(HbzDynamic<SkidSteer<double>>(sc.nominal, p), plant, sc.route, sc.run_config());
  INFO(r.metrics.stop_reason << " mean " << r.metrics.mean_abs_error);
  REQUIRE(r.metrics.completed);
  REQUIRE(r.metrics.mean_abs_error < 0.1);
}

namespace {

// A jogger walking along the path: speeds up, runs, slows down, stops,
// starts again.
struct Jogger {
  const Polyline<double>* path;
  double s0;
  double speed(double t) const {
    if (t < 5) return 0.4 * t;                 // accelerate to 2 m/s
    if (t < 25) return 2.0;
    if (t < 30) return 2.0 - 0.3 * (t - 25);   // slow to 0.5 m/s
    if (t < 40) return 0.5;
    if (t < 42) return 0.5 - 0.25 * (t - 40);  // stop
    if (t < 52) return 0.0;
    return 1.2;
  }
  double position(double t) const {
    // integrate speed(t) exactly enough with small steps
    double s = s0;
    for (double u = 0; u < t; u += 0.01) s += 0.01 * speed(u);
    return s;
  }
};

}  // namespace

TEST_CASE("HbzFollow keeps the following distance and never overtakes", "[hbz_follow][sim]") {
  const auto path = shapes::oval<double>(30, 8, 3).value();
  auto sc = sim::scenarios::reference<double>();
  sc.route = {path};
  auto plant = sc.make_plant().value();
  HbzFollow<SkidSteer<double>>::Params p;
  p.distance = 3.0;
  p.hbz.v_max = 3.0;
  const HbzFollow<SkidSteer<double>> c(sc.nominal, p);
  HbzFollow<SkidSteer<double>>::State st;
  Jogger jog{&path, 4.0};
  double s_jog = jog.s0;
  double worst_gap = 1e9, err_run = 0, err_stop = 0;
  for (int k = 0; k < 3500; ++k) {
    const double t = plant.time();
    Observation<double> o = plant.observe();
    s_jog += 0.02 * jog.speed(t);
    const PathPoint<double> q = path.at(s_jog);
    o.target = {true, {q.x, q.y, q.theta}, jog.speed(t)};
    const auto out = c(o, path, st);
    REQUIRE(is_operational(out.status));
    // The robot's own arc length on the path.
    const double s_robot = out.diag.s + out.diag.x_e;
    worst_gap = std::min(worst_gap, s_jog - s_robot);
    if (t > 20 && t < 25) err_run = std::max(err_run, std::abs((s_jog - out.diag.s) - p.distance));
    if (t > 48 && t < 52) err_stop = std::max(err_stop, std::abs((s_jog - out.diag.s) - p.distance));
    plant.step(out.command);
  }
  INFO("closest gap " << worst_gap << " distance error running " << err_run << " stopped " << err_stop);
  REQUIRE(worst_gap > 0.5);       // never overtakes (nor comes closer than 0.5 m)
  REQUIRE(err_run < 0.15);        // converged while the jogger runs at 2 m/s
  REQUIRE(err_stop < 0.15);       // and while the jogger stands still
  // No target: stop with a clear status.
  HbzFollow<SkidSteer<double>>::State s2;
  const auto none = c(plant.observe(), path, s2);
  REQUIRE(none.status == Status::not_found);
  REQUIRE(none.command.left == 0.0);
}

TEST_CASE("HbzFollow: guarded cos(theta_e) and the obstacle factor", "[hbz_follow]") {
  const auto path = shapes::line<double>(30).value();
  HbzFollow<SkidSteer<double>>::Params p;
  const HbzFollow<SkidSteer<double>> c(pathctl_test::robot<SkidSteer<double>>(), p);
  for (double th : {1.5707963267948966, -1.5707963267948966, 1.57, 3.0}) {
    HbzFollow<SkidSteer<double>>::State st;
    Observation<double> o;
    o.dt = 0.02;  // [s]
    o.pose = {0, 0, th};
    o.target = {true, {10, 0, 0}, 2.0};
    const auto out = c(o, path, st);
    REQUIRE(std::isfinite(out.command.left));
    REQUIRE(std::isfinite(out.command.right));
    REQUIRE(std::max(std::abs(out.command.left), std::abs(out.command.right)) <= 3.0 + 1e-9);
  }
  // eq. 5.2: an obstacle ahead slows the robot, one behind does not.
  auto speed_with = [&](ObstacleObservation<double> ob) {
    HbzFollow<SkidSteer<double>>::State st;
    Observation<double> o;
    o.dt = 0.02;  // [s]
    o.target = {true, {8, 0, 0}, 1.5};
    o.obstacle = ob;
    return c(o, path, st).diag.v;
  };
  const double free = speed_with({});
  REQUIRE(free > 0.5);
  REQUIRE(speed_with({true, 0.5, 0.0}) < 0.7 * free);
  REQUIRE(speed_with({true, 0.5, 3.0}) == Approx(free));
  const ObstacleFactor<double> f;
  REQUIRE(f({true, 1.0, 0.0}) == Approx(std::exp(-0.3)));
  REQUIRE(f({true, 1.0, 1.0}) == Approx(std::exp(-0.3 * std::cos(1.0))));
  REQUIRE(f({true, 5.0, 0.0}) == 1.0);
  REQUIRE(f({false, 0.1, 0.0}) == 1.0);
  HbzFollow<SkidSteer<double>>::Params bad;
  bad.min_gap = 5.0;  // >= distance
  REQUIRE_FALSE(HbzFollow<SkidSteer<double>>(pathctl_test::robot<SkidSteer<double>>(), bad).valid());
}
