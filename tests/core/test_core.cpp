// SPDX-License-Identifier: MIT
// Tests for core/: angles, scalar helpers, types, Result.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "test_support.hpp"

using namespace pathctl;
using pathctl_test::Rng;
using pathctl_test::tol;

TEMPLATE_TEST_CASE("wrap_angle maps into [-pi, pi) and preserves the angle", "[core]", float, double) {
  using S = TestType;
  Rng rng(1);
  for (int i = 0; i < pathctl_test::count(1000); ++i) {
    const S a = rng.uniform<S>(S(-100), S(100));
    const S w = wrap_angle(a);
    REQUIRE(w >= -pi<S>());
    REQUIRE(w < pi<S>());
    // Same direction: cos and sin agree.
    REQUIRE(std::cos(w) == Approx(std::cos(a)).margin(tol<S>(1e-9, 2e-4)));
    REQUIRE(std::sin(w) == Approx(std::sin(a)).margin(tol<S>(1e-9, 2e-4)));
  }
  REQUIRE(wrap_angle(pi<S>()) == Approx(-pi<S>()));
  REQUIRE(wrap_angle(-pi<S>()) == Approx(-pi<S>()));
  REQUIRE(wrap_angle(S(0)) == S(0));
  REQUIRE(std::isnan(wrap_angle(std::numeric_limits<S>::quiet_NaN())));
}

TEMPLATE_TEST_CASE("angle_diff is the smallest signed difference", "[core]", float, double) {
  using S = TestType;
  REQUIRE(angle_diff(S(0.1), S(-0.1)) == Approx(S(0.2)));
  REQUIRE(angle_diff(S(3.1), S(-3.1)) == Approx(S(6.2) - S(2) * pi<S>()));
  REQUIRE(angle_diff(S(-3.1), S(3.1)) == Approx(S(2) * pi<S>() - S(6.2)));
}

TEMPLATE_TEST_CASE("sinc and the SLPINL quotient are finite and exact", "[core]", float, double) {
  using S = TestType;
  REQUIRE(sinc(S(0)) == S(1));
  Rng rng(2);
  for (int i = 0; i < pathctl_test::count(1000); ++i) {
    const S x = rng.uniform<S>(S(-3), S(3));
    if (std::abs(x) > S(0.05)) {
      REQUIRE(sinc(x) == Approx(std::sin(x) / x).epsilon(tol<S>(1e-12, 1e-5)));
    }
    // Continuity across the series threshold.
    const S small = rng.uniform<S>(S(-1e-3), S(1e-3));
    REQUIRE(sinc(small) == Approx(S(1) - small * small / S(6)).epsilon(tol<S>(1e-12, 1e-6)));
    const S a = rng.uniform<S>(S(-3), S(3)), b = rng.uniform<S>(S(-3), S(3));
    if (std::abs(a - b) > S(0.05)) {
      REQUIRE(sin_difference_quotient(a, b) ==
              Approx((std::sin(a) - std::sin(b)) / (a - b)).epsilon(tol<S>(1e-10, 1e-4)));
    }
    // At a = b the quotient is the derivative cos(a).
    REQUIRE(sin_difference_quotient(a, a) == Approx(std::cos(a)).margin(tol<S>(1e-12, 1e-6)));
  }
}

TEMPLATE_TEST_CASE("integrate_twist equals fine-step integration", "[core]", float, double) {
  using S = TestType;
  Rng rng(3);
  for (int i = 0; i < pathctl_test::count(100); ++i) {
    const Pose2<S> p0{rng.uniform<S>(-5, 5), rng.uniform<S>(-5, 5), rng.uniform<S>(-3, 3)};
    Twist2<S> t{rng.uniform<S>(-2, 2), rng.uniform<S>(-1, 1), rng.uniform<S>(-3, 3)};
    if (i % 5 == 0) t.omega = S(0);
    if (i % 7 == 0) t.omega = S(1e-7);
    const S dt = rng.uniform<S>(S(0.01), S(1.0));
    const Pose2<S> exact = integrate_twist(p0, t, dt);
    // Reference: midpoint rule with 20000 steps in double.
    double x = double(p0.x), y = double(p0.y), th = double(p0.theta);
    const int n = 20000;
    const double h = double(dt) / n;
    for (int k = 0; k < n; ++k) {
      const double thm = th + 0.5 * h * double(t.omega);
      x += h * (std::cos(thm) * double(t.vx) - std::sin(thm) * double(t.vy));
      y += h * (std::sin(thm) * double(t.vx) + std::cos(thm) * double(t.vy));
      th += h * double(t.omega);
    }
    REQUIRE(double(exact.x) == Approx(x).margin(tol<S>(1e-8, 2e-5)));
    REQUIRE(double(exact.y) == Approx(y).margin(tol<S>(1e-8, 2e-5)));
    REQUIRE(double(angle_diff(exact.theta, S(th))) == Approx(0).margin(tol<S>(1e-9, 1e-5)));
  }
}

TEMPLATE_TEST_CASE("body and world frame transforms are inverse", "[core]", float, double) {
  using S = TestType;
  Rng rng(4);
  for (int i = 0; i < 100; ++i) {
    const Pose2<S> p{rng.uniform<S>(-5, 5), rng.uniform<S>(-5, 5), rng.uniform<S>(-3, 3)};
    const Vec2<S> w{rng.uniform<S>(-5, 5), rng.uniform<S>(-5, 5)};
    const Vec2<S> back = to_world(p, to_body(p, w));
    REQUIRE(back.x == Approx(w.x).margin(tol<S>(1e-12, 1e-5)));
    REQUIRE(back.y == Approx(w.y).margin(tol<S>(1e-12, 1e-5)));
  }
  // A point straight ahead of a robot heading +y is at body (d, 0).
  const Vec2<S> b = to_body(Pose2<S>{1, 1, pi<S>() / 2}, Vec2<S>{1, 3});
  REQUIRE(b.x == Approx(S(2)));
  REQUIRE(b.y == Approx(S(0)).margin(S(1e-6)));
}

TEST_CASE("Result holds a value or an error with a message", "[core]") {
  Result<int> good(5);
  REQUIRE(good.ok());
  REQUIRE(*good == 5);
  REQUIRE(good.status() == Status::ok);
  Result<int> bad(make_error(Status::invalid_params, "gain must be > 0"));
  REQUIRE_FALSE(bad.ok());
  REQUIRE(bad.status() == Status::invalid_params);
  REQUIRE(bad.message() == "gain must be > 0");
  REQUIRE(std::string(to_string(Status::goal_reached)) == "goal_reached");
  REQUIRE(is_operational(Status::ok));
  REQUIRE_FALSE(is_operational(Status::invalid_input));
}

TEST_CASE("Result: mutable and rvalue access to the value (issue 14)", "[core][result]") {
  using namespace pathctl;
  Result<std::vector<int>> r(std::vector<int>{1, 2, 3});
  (*r).push_back(4);             // non-const operator*
  r.value().push_back(5);        // non-const value()
  REQUIRE(r->size() == 5);
  std::vector<int> moved = *std::move(r);  // rvalue operator* moves out
  REQUIRE(moved.size() == 5);
}
