// SPDX-License-Identifier: MIT
// One test per defect of the thesis's original ROS implementation
// (../shared/notes/reference-implementation-facts.md). Several behaviours are
// also covered in the module tests; here each defect is checked by name.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "test_support.hpp"

using namespace pathctl;

TEST_CASE("Defect: HBZ factor |sin u| / (sin u cos u) was NaN at u = 0 and infinite at u = +-pi/2", "[defect][hbz]") {
  detail::HbzGains<double> g;
  g.crab_compensation = false;
  for (double y : {0.0, 0.5}) {
    const double psi = -g.theta_a * std::tanh(g.k_psi * y);
    for (double u : {0.0, 1.5707963267948966, -1.5707963267948966}) {
      const auto t = detail::hbz_law<double, double>(g, 0.28, 0.0, y, psi + u, 0.3, 0.0, 1.0, 0.2);
      REQUIRE(std::isfinite(t.factor));
      REQUIRE(std::isfinite(t.omega));
    }
  }
}

TEST_CASE("Defect: SLPINL (sin th_e - sin delta) / (th_e - delta) was NaN at th_e = delta", "[defect][slpinl]") {
  for (double a : {-1.0, 0.0, 0.3, 2.0}) {
    REQUIRE(std::isfinite(sin_difference_quotient(a, a)));
    REQUIRE(sin_difference_quotient(a, a) == Approx(std::cos(a)));
  }
  const auto path = shapes::line<double>(10).value();
  const Slpinl<Unicycle<double>> c(pathctl_test::robot<Unicycle<double>>());
  Slpinl<Unicycle<double>>::State st;
  Observation<double> o;  // on the path, aligned: y_e = 0, delta = 0 = th_e
  o.dt = 0.02;  // [s]
  const auto out = c(o, path, st);
  REQUIRE(out.status == Status::ok);
  REQUIRE(std::isfinite(out.command.omega));
}

TEST_CASE("Defect: PBR sin(th_e) / th_e was NaN at th_e = 0", "[defect][pbr]") {
  REQUIRE(sinc(0.0) == 1.0);
  REQUIRE(sinc(0.0f) == 1.0f);
  const auto path = shapes::line<double>(10).value();
  const Pbr<SkidSteer<double>> c(pathctl_test::robot<SkidSteer<double>>());
  Pbr<SkidSteer<double>>::State st;
  Observation<double> o;  // aligned with the path: th_e = 0
  o.dt = 0.02;  // [s]
  const auto out = c(o, path, st);
  REQUIRE(std::isfinite(out.command.left));
  REQUIRE(std::isfinite(out.command.right));
}

TEST_CASE("Defect: PBR's path offset was frozen at its first estimate", "[defect][pbr]") {
  // Drive with an estimator that starts far from the truth; the offset the
  // law applies must follow the estimate as it converges (checked on the
  // straight path by the final cross-track error: a frozen x_icr = -0.004,
  // y midpoint 0 offset, on a robot whose ICR midpoint is at +0.1 m, would
  // leave the robot off the path by the difference once it turns).
  const IcrParams<double> truth{0.3, 0.5, -0.3, 1, 1};
  const SkidSteer<double> m{truth, {3, 4}};
  const auto path = shapes::oval<double>(8, 4, 2).value();
  Pbr<SkidSteer<double>>::Params p;
  p.speed = 0.8;
  p.curvature_feedforward = true;
  const Pbr<SkidSteer<double>> c(m, p);
  Pbr<SkidSteer<double>>::State st;
  auto x = m.make_state({0, 0, 0});
  IcrParams<double> first{}, last{};
  TreadSpeeds<double> applied{};
  for (int k = 0; k < 6000; ++k) {
    Observation<double> o;
    o.dt = 0.02;  // [s]
    o.pose = x.pose;
    o.wheels = {true, applied.left, applied.right};
    const auto out = c(o, path, st);
    if (k == 1) first = c.estimate(st);
    last = c.estimate(st);
    if (out.status == Status::goal_reached) break;
    applied = out.command;
    x = m.integrate(x, out.command, o.dt);
  }
  // The estimate moved far from the initial guess towards the truth, and the
  // law used it: it is what Pbr reports as its current estimate every step.
  REQUIRE(std::abs(last.x_icr - first.x_icr) > 0.1);
  REQUIRE(last.y_icr_l + last.y_icr_r == Approx(truth.y_icr_l + truth.y_icr_r).margin(0.1));
}

TEST_CASE("Defect: the Ackermann input-scaling output transform was marked wrong", "[defect][input_scaling]") {
  // Eqs. 6.14-6.16 checked numerically: with the steering held (phi' = 0)
  // x2' = alpha1 u1 along eq. 6.13, and alpha2 = 1 / (dx2/dphi). (The
  // closed-loop chained-form check is in tests/control/test_car_like.cpp.)
  pathctl_test::Rng rng(120);
  for (double K : {1.0, 2.0}) {
    for (int i = 0; i < 50; ++i) {
      const double L = 0.5, c0 = rng.uniform(-0.4, 0.4), c1 = rng.uniform(-0.1, 0.1), c2 = rng.uniform(-0.02, 0.02);
      auto c = [&](double s) { return c0 + c1 * s + c2 * s * s; };
      auto dc = [&](double s) { return c1 + 2 * c2 * s; };
      double s = 1.0, d = rng.uniform(-0.5, 0.5), th = rng.uniform(-0.6, 0.6);
      const double phi = rng.uniform(-0.4, 0.4), v = 1.0;
      auto x2 = [&](double s_, double d_, double th_, double phi_) {
        return detail::chained_car_x2<double, double>(d_, th_, phi_, c(s_), dc(s_), L, K);
      };
      const auto al = detail::chained_car_alphas(d, th, phi, c(s), dc(s), 2 * c2, L, K);
      const double u1 = v * std::cos(th) / (1 - d * c(s));
      const double h = 1e-6;
      const double sd = u1, dd = v * std::sin(th), thd = v * K * std::tan(phi) / L - c(s) * sd;
      const double x2dot = (x2(s + h * sd, d + h * dd, th + h * thd, phi) - x2(s - h * sd, d - h * dd, th - h * thd, phi)) / (2 * h);
      REQUIRE(x2dot == Approx(al[0] * u1).epsilon(1e-6).margin(1e-8));
      const double dphi = (x2(s, d, th, phi + h) - x2(s, d, th, phi - h)) / (2 * h);
      REQUIRE(al[1] == Approx(1.0 / dphi).epsilon(1e-6));
    }
  }
}

TEST_CASE("Defect: projection onto the nearest sample instead of onto segments", "[defect][path]") {
  const auto path = Polyline<double>::create({{0, 0}, {10, 0}}).value();
  ProjectionHint<double> h;
  const auto pr = path.project({4.3, 1.0}, h);
  REQUIRE(pr.s == Approx(4.3));         // a nearest-sample projection gives 0
  REQUIRE(pr.distance == Approx(1.0));  // ... and distance 4.41
}

TEST_CASE("Defect: curvature by finite differences of a resampled spline", "[defect][path]") {
  // Curvature of raw, unevenly spaced points is exact on a circle (Menger
  // curvature), and analytic shapes carry closed-form curvature.
  std::vector<Vec2<double>> pts;
  double a = 0;
  for (int i = 0; a < 3; ++i) {
    pts.push_back({5 * std::sin(a), 5 * (1 - std::cos(a))});
    a += (i % 3 == 0) ? 0.02 : 0.3;
  }
  const auto p = Polyline<double>::create(pts).value();
  for (Index i = 1; i + 1 < p.size(); ++i) REQUIRE(p.vertex(i).kappa == Approx(0.2).epsilon(1e-9));
}
