// SPDX-License-Identifier: MIT
// Tests for model/: conversions, saturation, exact integration, validation.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "test_support.hpp"

using namespace pathctl;
using pathctl_test::Rng;
using pathctl_test::tol;

namespace {

// Fine-step reference integration of the body twist a command produces.
template <class Model>
typename Model::State fine_integrate(const Model& m, typename Model::State x,
                                     const typename Model::Command& c, double dt) {
  using S = typename Model::Scalar;
  const Twist2<S> t = m.body_twist(x, c);
  double px = double(x.pose.x), py = double(x.pose.y), th = double(x.pose.theta);
  const int n = 20000;
  const double h = dt / n;
  for (int k = 0; k < n; ++k) {
    const double thm = th + 0.5 * h * double(t.omega);
    px += h * (std::cos(thm) * double(t.vx) - std::sin(thm) * double(t.vy));
    py += h * (std::sin(thm) * double(t.vx) + std::cos(thm) * double(t.vy));
    th += h * double(t.omega);
  }
  typename Model::State out = x;
  out.pose = {S(px), S(py), wrap_angle(S(th))};
  return out;
}

template <class Model>
void check_integration(const Model& m, Rng& rng) {
  using S = typename Model::Scalar;
  for (int i = 0; i < pathctl_test::count(50); ++i) {
    auto x = m.make_state(Pose2<S>{rng.uniform<S>(-3, 3), rng.uniform<S>(-3, 3), rng.uniform<S>(-3, 3)});
    std::array<S, Model::Command::channels> a{};
    for (auto& v : a) v = rng.uniform<S>(S(-0.45), S(0.45));
    const auto c = Model::Command::from_array(a);
    const S dt = rng.uniform<S>(S(0.01), S(0.5));
    const auto exact = m.integrate(x, c, dt);
    const auto ref = fine_integrate(m, x, c, double(dt));
    REQUIRE(double(exact.pose.x) == Approx(double(ref.pose.x)).margin(tol<S>(1e-8, 2e-5)));
    REQUIRE(double(exact.pose.y) == Approx(double(ref.pose.y)).margin(tol<S>(1e-8, 2e-5)));
    REQUIRE(double(angle_diff(exact.pose.theta, ref.pose.theta)) == Approx(0).margin(tol<S>(1e-8, 2e-5)));
  }
}

}  // namespace

TEMPLATE_TEST_CASE("Every model integrates exactly over dt", "[model]", float, double) {
  using S = TestType;
  Rng rng(20);
  check_integration(pathctl_test::robot<Unicycle<S>>(), rng);
  check_integration(pathctl_test::robot_with<SkidSteer<S>>(IcrParams<S>::grass()), rng);
  check_integration(pathctl_test::robot_with<SkidSteer<S>>(IcrParams<S>::rmp440()), rng);
  check_integration(pathctl_test::robot<Bicycle<S>>(), rng);
  check_integration(pathctl_test::robot<BiSteer<S>>(), rng);
  check_integration(pathctl_test::robot<Omni<S>>(), rng);
}

TEMPLATE_TEST_CASE("Native to body to native round trips", "[model][property]", float, double) {
  using S = TestType;
  Rng rng(21);
  const S eps = tol<S>(1e-10, 1e-4);
  for (int i = 0; i < pathctl_test::count(200); ++i) {
    {  // skid-steer on every terrain preset: treads -> twist (eq. 4.3) -> treads (eq. 4.2)
      const IcrParams<S> presets[] = {IcrParams<S>::grass(), IcrParams<S>::vinyl(),
                                      IcrParams<S>::macadam(), IcrParams<S>::rmp440()};
      const SkidSteer<S> m = pathctl_test::robot_with<SkidSteer<S>>(presets[i % 4]);
      const TreadSpeeds<S> c{rng.uniform<S>(-3, 3), rng.uniform<S>(-3, 3)};
      const Twist2<S> t = m.body_twist({}, c);
      // eq. 4.1: v_y = -x_icr omega
      REQUIRE(t.vy == Approx(-m.params().x_icr * t.omega).margin(eps));
      const TreadSpeeds<S> back = m.from_body(t.vx, t.omega);
      REQUIRE(back.left == Approx(c.left).margin(eps));
      REQUIRE(back.right == Approx(c.right).margin(eps));
    }
    {  // unicycle and its wheels
      const Unicycle<S> m = pathctl_test::robot<Unicycle<S>>();
      const UnicycleCommand<S> c{rng.uniform<S>(-1, 1), rng.uniform<S>(-2, 2)};
      const auto w = m.to_wheels(c);
      const auto back = m.from_wheels(w);
      REQUIRE(back.v == Approx(c.v).margin(eps));
      REQUIRE(back.omega == Approx(c.omega).margin(eps));
      const Twist2<S> t = m.body_twist({}, c);
      const auto b2 = m.from_body(t.vx, t.omega, {});
      REQUIRE(b2.omega == Approx(c.omega).margin(eps));
    }
    {  // bicycle and bi-steer: (v, steer) -> twist -> (v, steer)
      const Bicycle<S> a = pathctl_test::robot<Bicycle<S>>();
      const BiSteer<S> b = pathctl_test::robot<BiSteer<S>>();
      const SteerCommand<S> c{rng.uniform<S>(S(0.1), S(1.5)) * (i % 2 ? S(1) : S(-1)),
                              rng.uniform<S>(S(-0.5), S(0.5))};
      const auto ta = a.body_twist({}, c);
      const auto tb = b.body_twist({}, c);
      REQUIRE(ta.omega == Approx(c.v * std::tan(c.steer) / a.wheelbase()).margin(eps));       // eq. 6.10
      REQUIRE(tb.omega == Approx(S(2) * c.v * std::tan(c.steer) / b.wheelbase()).margin(eps));  // eq. 6.11
      const auto ba = a.from_body(ta.vx, ta.omega, {});
      const auto bb = b.from_body(tb.vx, tb.omega, {});
      REQUIRE(ba.steer == Approx(c.steer).margin(eps));
      REQUIRE(bb.steer == Approx(c.steer).margin(eps));
    }
    {  // omni
      const Omni<S> m = pathctl_test::robot<Omni<S>>();
      const OmniCommand<S> c{rng.uniform<S>(-1, 1), rng.uniform<S>(-1, 1), rng.uniform<S>(-2, 2)};
      const auto t = m.body_twist({}, c);
      REQUIRE(t.vy == c.vy);
      const auto st = m.make_state({S(1), S(2), S(0.7)});
      const auto d = m.from_world_direction(S(1), S(0.7) + S(0.3), S(0), st);
      REQUIRE(std::atan2(d.vy, d.vx) == Approx(S(0.3)));
    }
  }
}

TEMPLATE_TEST_CASE("SkidSteer reduces to a differential drive", "[model]", float, double) {
  using S = TestType;
  Rng rng(22);
  const S track = S(0.6);
  const SkidSteer<S> skid = pathctl_test::robot_with<SkidSteer<S>>(IcrParams<S>::differential(track));
  const Unicycle<S> uni = pathctl_test::robot_with<Unicycle<S>>(typename Unicycle<S>::Params{track});
  for (int i = 0; i < pathctl_test::count(100); ++i) {
    const WheelSpeeds<S> w{rng.uniform<S>(-2, 2), rng.uniform<S>(-2, 2)};
    const Twist2<S> ts = skid.body_twist({}, TreadSpeeds<S>{w.left, w.right});
    const auto cu = uni.from_wheels(w);
    REQUIRE(ts.vx == Approx(cu.v).margin(1e-5));
    REQUIRE(ts.vy == Approx(S(0)).margin(1e-6));
    REQUIRE(ts.omega == Approx(cu.omega).margin(1e-5));
  }
}

TEMPLATE_TEST_CASE("SkidSteer curvature bounds follow eqs. 4.23 and 4.25", "[model]", float, double) {
  using S = TestType;
  for (const auto& p : {IcrParams<S>::grass(), IcrParams<S>::vinyl(), IcrParams<S>::rmp440()}) {
    const SkidSteer<S> m = pathctl_test::robot_with<SkidSteer<S>>(p);
    const S vm = m.limits().max_tread_speed;
    // V_l = 0, V_r = V_m: the tightest left turn (eq. 4.23) at speed eq. 4.24.
    const Twist2<S> left = m.body_twist({}, TreadSpeeds<S>{S(0), vm});
    REQUIRE(left.omega / std::hypot(left.vx, left.vy) == Approx(m.max_curvature()));
    REQUIRE(m.max_curvature() == Approx(S(1) / std::sqrt(sq(p.y_icr_l) + sq(p.x_icr))));
    REQUIRE(left.vx == Approx(p.alpha_r * p.y_icr_l * vm / (p.y_icr_l - p.y_icr_r)));
    // V_r = 0, V_l = V_m: the tightest right turn (eq. 4.25) at speed eq. 4.26.
    const Twist2<S> right = m.body_twist({}, TreadSpeeds<S>{vm, S(0)});
    REQUIRE(right.omega / std::hypot(right.vx, right.vy) == Approx(m.min_curvature()));
    REQUIRE(right.vx == Approx(-p.alpha_l * p.y_icr_r * vm / (p.y_icr_l - p.y_icr_r)));
  }
  // Presets are the thesis's values (eqs. 4.59-4.62).
  REQUIRE(IcrParams<S>::grass().x_icr == S(0.28));
  REQUIRE(IcrParams<S>::vinyl().y_icr_r == S(-0.35));
  REQUIRE(IcrParams<S>::macadam().alpha_r == S(0.9));
  REQUIRE(IcrParams<S>::rmp440().y_icr_l == S(0.74));
}

TEMPLATE_TEST_CASE("Saturation respects limits and preserves curvature", "[model]", float, double) {
  using S = TestType;
  Rng rng(23);
  const SkidSteer<S> skid = pathctl_test::robot<SkidSteer<S>>();
  const Unicycle<S> uni = pathctl_test::robot<Unicycle<S>>();
  const Bicycle<S> bike = pathctl_test::robot<Bicycle<S>>();
  const Omni<S> omni = pathctl_test::robot<Omni<S>>();
  for (int i = 0; i < pathctl_test::count(200); ++i) {
    const TreadSpeeds<S> c{rng.uniform<S>(-9, 9), rng.uniform<S>(-9, 9)};
    const TreadSpeeds<S> s = skid.saturate(c);
    REQUIRE(std::abs(s.left) <= skid.limits().max_tread_speed * (S(1) + S(1e-6)));
    REQUIRE(std::abs(s.right) <= skid.limits().max_tread_speed * (S(1) + S(1e-6)));
    const Twist2<S> a = skid.body_twist({}, c), b = skid.body_twist({}, s);
    if (std::abs(a.vx) > S(0.1)) {
      REQUIRE(b.omega / b.vx == Approx(a.omega / a.vx).epsilon(1e-4));
    }
    const UnicycleCommand<S> u = uni.saturate({rng.uniform<S>(-5, 5), rng.uniform<S>(-9, 9)});
    REQUIRE(std::abs(u.v) <= uni.limits().max_speed * S(1.0001));
    REQUIRE(std::abs(u.omega) <= uni.limits().max_omega * S(1.0001));
    const auto w = uni.to_wheels(u);
    REQUIRE(std::abs(w.left) <= uni.limits().max_wheel_speed * S(1.0001));
    const SteerCommand<S> k = bike.saturate({rng.uniform<S>(-5, 5), rng.uniform<S>(-2, 2)});
    REQUIRE(std::abs(k.steer) <= bike.limits().max_steer);
    const OmniCommand<S> o = omni.saturate({rng.uniform<S>(-5, 5), rng.uniform<S>(-5, 5), S(9)});
    REQUIRE(std::hypot(o.vx, o.vy) <= omni.limits().max_speed * S(1.0001));
  }
  // Non-finite commands saturate to the safe command.
  const S nan = std::numeric_limits<S>::quiet_NaN();
  REQUIRE(skid.saturate({nan, S(1)}).left == S(0));
  REQUIRE(uni.saturate({nan, S(1)}).v == S(0));
  const auto held = bike.saturate({nan, S(0)}, bike.make_state({}, S(0.2)));
  REQUIRE(held.v == S(0));
  REQUIRE(held.steer == S(0.2));
}

TEMPLATE_TEST_CASE("Invalid model parameters are rejected with a message", "[model][bad-input]", float, double) {
  using S = TestType;
  IcrParams<S> same = IcrParams<S>::grass();
  same.y_icr_r = same.y_icr_l;
  const SkidSteer<S> s1 = pathctl_test::robot_with<SkidSteer<S>>(same);
  REQUIRE_FALSE(s1.valid());
  REQUIRE(s1.check().code == Status::invalid_params);
  REQUIRE(s1.check().message.find("y_icr_l") != std::string::npos);
  IcrParams<S> nan = IcrParams<S>::grass();
  nan.x_icr = std::numeric_limits<S>::quiet_NaN();
  REQUIRE_FALSE(pathctl_test::robot_with<SkidSteer<S>>(nan).valid());
  IcrParams<S> zero_alpha = IcrParams<S>::grass();
  zero_alpha.alpha_l = S(0);
  REQUIRE_FALSE(pathctl_test::robot_with<SkidSteer<S>>(zero_alpha).valid());
  typename SkidSteer<S>::Limits neg = pathctl_test::robot<SkidSteer<S>>().limits();
  neg.max_tread_speed = S(-1);
  REQUIRE(SkidSteer<S>(IcrParams<S>::grass(), neg).check().message.find("max_tread_speed") != std::string::npos);

  typename Bicycle<S>::Params wb = pathctl_test::robot<Bicycle<S>>().params();
  wb.wheelbase = S(0);
  const Bicycle<S> b0 = pathctl_test::robot_with<Bicycle<S>>(wb);
  REQUIRE_FALSE(b0.valid());
  REQUIRE(b0.check().message.find("wheelbase") != std::string::npos);
  typename Bicycle<S>::Limits steer = pathctl_test::robot<Bicycle<S>>().limits();
  steer.max_steer = S(2);  // > pi/2
  REQUIRE_FALSE(Bicycle<S>(pathctl_test::robot<Bicycle<S>>().params(), steer).valid());
  typename Unicycle<S>::Limits ul = pathctl_test::robot<Unicycle<S>>().limits();
  ul.max_speed = S(-1);
  REQUIRE_FALSE(Unicycle<S>(pathctl_test::robot<Unicycle<S>>().params(), ul).valid());
  typename Unicycle<S>::Params up = pathctl_test::robot<Unicycle<S>>().params();
  up.track_width = S(0);
  REQUIRE(pathctl_test::robot_with<Unicycle<S>>(up).check().message.find("track_width") != std::string::npos);
  typename Omni<S>::Limits ol = pathctl_test::robot<Omni<S>>().limits();
  ol.max_omega = S(0);
  REQUIRE_FALSE(Omni<S>({}, ol).valid());
  REQUIRE(pathctl_test::robot<SkidSteer<S>>().valid());
  REQUIRE(pathctl_test::robot<Bicycle<S>>().valid());
  REQUIRE(pathctl_test::robot<BiSteer<S>>().valid());
}
