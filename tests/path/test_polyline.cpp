// SPDX-License-Identifier: MIT
// Tests for path/polyline.hpp: construction, geometry, queries, projection.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "test_support.hpp"

using namespace pathctl;
using pathctl_test::Rng;
using pathctl_test::tol;

namespace {

// Brute force: closest point over every segment (the oracle).
template <class S>
std::pair<double, double> brute_force(const std::vector<Vec2<S>>& pts, Vec2<S> p) {
  double best = 1e300, best_s = 0, s = 0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const double ax = double(pts[i].x), ay = double(pts[i].y);
    const double bx = double(pts[i + 1].x), by = double(pts[i + 1].y);
    const double len = std::hypot(bx - ax, by - ay);
    double t = ((double(p.x) - ax) * (bx - ax) + (double(p.y) - ay) * (by - ay)) / (len * len);
    t = std::min(1.0, std::max(0.0, t));
    const double d = std::hypot(double(p.x) - (ax + t * (bx - ax)), double(p.y) - (ay + t * (by - ay)));
    if (d < best) {
      best = d;
      best_s = s + t * len;
    }
    s += len;
  }
  return {best, best_s};
}

template <class S>
std::vector<Vec2<S>> random_walk(Rng& rng, int n) {
  std::vector<Vec2<S>> pts;
  S x = 0, y = 0, h = 0;
  for (int i = 0; i < n; ++i) {
    pts.push_back({x, y});
    h += rng.uniform<S>(S(-0.8), S(0.8));
    const S step = rng.uniform<S>(S(0.05), S(1.0));  // uneven spacing
    x += step * std::cos(h);
    y += step * std::sin(h);
  }
  return pts;
}

}  // namespace

TEMPLATE_TEST_CASE("Polyline rejects bad waypoints with a message", "[path]", float, double) {
  using S = TestType;
  auto empty = Polyline<S>::create({});
  REQUIRE_FALSE(empty.ok());
  REQUIRE(empty.status() == Status::empty_path);
  REQUIRE_FALSE(empty.message().empty());

  auto one = Polyline<S>::create({{1, 2}});
  REQUIRE(one.status() == Status::degenerate_path);

  auto dup = Polyline<S>::create({{1, 2}, {1, 2}, {1, S(2) + S(1e-9)}});
  REQUIRE(dup.status() == Status::degenerate_path);
  REQUIRE(dup.message().find("fewer than two distinct") != std::string::npos);

  auto nan = Polyline<S>::create({{0, 0}, {std::numeric_limits<S>::quiet_NaN(), 1}});
  REQUIRE(nan.status() == Status::invalid_input);
  REQUIRE(nan.message().find("waypoint 1") != std::string::npos);

  auto inf = Polyline<S>::create({{0, 0}, {1, std::numeric_limits<S>::infinity()}});
  REQUIRE(inf.status() == Status::invalid_input);
}

TEMPLATE_TEST_CASE("Polyline drops consecutive duplicates and measures arc length", "[path]", float, double) {
  using S = TestType;
  auto r = Polyline<S>::create({{0, 0}, {0, 0}, {3, 0}, {3, 0}, {3, 4}});
  REQUIRE(r.ok());
  const auto& p = *r;
  REQUIRE(p.size() == 3);
  REQUIRE(p.length() == Approx(S(7)));
  REQUIRE(p.vertex(1).s == Approx(S(3)));
  const PathPoint<S> q = p.at(S(5));
  REQUIRE(q.x == Approx(S(3)));
  REQUIRE(q.y == Approx(S(2)));
  // Clamped outside [0, L].
  REQUIRE(p.at(S(-1)).x == Approx(S(0)));
  REQUIRE(p.at(S(100)).y == Approx(S(4)));
  REQUIRE(p.at(std::numeric_limits<S>::quiet_NaN()).x == S(0));
}

TEMPLATE_TEST_CASE("Curvature and heading are exact on unevenly spaced circle points", "[path]", float, double) {
  using S = TestType;
  Rng rng(10);
  for (int c = 0; c < pathctl_test::count(20); ++c) {
    const S R = rng.uniform<S>(S(0.5), S(20));
    const S dir = c % 2 ? S(1) : S(-1);
    std::vector<Vec2<S>> pts;
    S a = 0;
    std::vector<S> angles;
    while (a < S(4)) {  // most of a circle, random angular steps
      pts.push_back({R * std::sin(a), dir * R * (S(1) - std::cos(a))});
      angles.push_back(a);
      a += rng.uniform<S>(S(0.01), S(0.3));
    }
    auto r = Polyline<S>::create(pts);
    REQUIRE(r.ok());
    const auto& p = *r;
    for (Index i = 1; i + 1 < p.size(); ++i) {
      REQUIRE(p.vertex(i).kappa == Approx(dir / R).epsilon(tol<S>(1e-9, 2e-3)));
      // Tangent heading of the circle at the vertex, up to the chord/arc
      // difference of the uneven neighbours (second order in the step).
      const S expect = wrap_angle(dir * angles[i]);
      REQUIRE(angle_diff(p.vertex(i).theta, expect) == Approx(0).margin(tol<S>(2e-3, 3e-3)));
    }
  }
}

TEMPLATE_TEST_CASE("Global projection agrees with the brute-force oracle", "[path][property]", float, double) {
  using S = TestType;
  Rng rng(11);
  for (int c = 0; c < pathctl_test::count(30); ++c) {
    const auto pts = random_walk<S>(rng, rng.integer(2, 400));
    auto r = Polyline<S>::create(pts);
    REQUIRE(r.ok());
    const auto& path = *r;
    for (int k = 0; k < 50; ++k) {
      const Vec2<S> p{rng.uniform<S>(-20, 60), rng.uniform<S>(-40, 40)};
      const Projection<S> pr = path.project_global(p);
      const auto oracle = brute_force(pts, p);
      INFO("seed " << pathctl_test::seed() << " case " << c);
      REQUIRE(double(pr.distance) == Approx(oracle.first).margin(tol<S>(1e-9, 1e-3)));
      // The reported point is on the path at the reported s, at that distance.
      const PathPoint<S> q = path.at(pr.s);
      REQUIRE(double(distance(q.position(), pr.point)) == Approx(0).margin(tol<S>(1e-9, 1e-3)));
      REQUIRE(double(distance(p, pr.point)) == Approx(oracle.first).margin(tol<S>(1e-9, 1e-3)));
      // Signed lateral error: |lateral| <= distance, sign from the segment side.
      REQUIRE(std::abs(pr.lateral) <= pr.distance + tol<S>(1e-9, 1e-3));
    }
  }
}

TEMPLATE_TEST_CASE("Lateral error is positive left of the path", "[path]", float, double) {
  using S = TestType;
  auto r = Polyline<S>::create({{0, 0}, {10, 0}});
  REQUIRE(r.ok());
  ProjectionHint<S> h;
  auto left = r->project({3, 2}, h);
  REQUIRE(left.lateral == Approx(S(2)));
  REQUIRE(left.s == Approx(S(3)));
  auto right = r->project({4, -1}, h);
  REQUIRE(right.lateral == Approx(S(-1)));
  // Beyond the end: along-track offset is positive, projection at the end.
  auto beyond = r->project({11, 0.5}, h);
  REQUIRE(beyond.s == Approx(S(10)));
  REQUIRE(beyond.along == Approx(S(1)));
  REQUIRE(beyond.lateral == Approx(S(0.5)));
}

TEMPLATE_TEST_CASE("Windowed projection never jumps across the lemniscate crossing", "[path]", float, double) {
  using S = TestType;
  auto r = shapes::lemniscate<S>(S(22.15), 2);
  REQUIRE(r.ok());
  const auto& path = *r;
  Rng rng(12);
  ProjectionHint<S> hint;
  S prev = 0;
  // A robot moving along the path with lateral noise; at the crossing the
  // other branch is exactly as close as its own.
  for (S s = 0; s < path.length(); s += S(0.05)) {
    const PathPoint<S> q = path.at(s);
    const S off = rng.uniform<S>(S(-0.15), S(0.15));
    const Vec2<S> p{q.x - std::sin(q.theta) * off, q.y + std::cos(q.theta) * off};
    const Projection<S> pr = path.project(p, hint);
    REQUIRE(std::abs(pr.s - s) < S(0.3));
    REQUIRE(pr.s >= prev - S(0.3));
    REQUIRE_FALSE(pr.reacquired);
    prev = pr.s;
  }
}

TEMPLATE_TEST_CASE("Windowed projection stays on its side of a U-turn", "[path]", float, double) {
  using S = TestType;
  // Two straights 1 m apart joined by a tight turn: the far side is closer
  // than the own side for a robot pushed 0.6 m outwards... towards it.
  auto r = shapes::u_curve<S>(S(10), S(0.5));
  REQUIRE(r.ok());
  const auto& path = *r;
  ProjectionHint<S> hint;
  ProjectionParams<S> pp;
  pp.reacquire_distance = S(2);
  (void)path.project({0, 0}, hint, pp);
  for (S x = 0; x < S(9); x += S(0.1)) {
    const Projection<S> pr = path.project({x, S(0.6)}, hint, pp);  // nearer the return leg
    REQUIRE(pr.s < S(10.0));
    REQUIRE(pr.lateral == Approx(S(0.6)).margin(S(1e-3)));
  }
  // A global projection would have chosen the return leg.
  REQUIRE(path.project_global({5, S(0.6)}).s > S(11));
}

TEMPLATE_TEST_CASE("Lost robot is re-acquired by the bounded global search", "[path]", float, double) {
  using S = TestType;
  auto r = shapes::oval<S>(S(20), S(5), 1);
  REQUIRE(r.ok());
  const auto& path = *r;
  ProjectionHint<S> hint;
  (void)path.project({0, 0}, hint);
  REQUIRE(hint.s == Approx(S(0)).margin(S(1e-3)));
  // Teleport to the far straight (a localization jump).
  const PathPoint<S> far = path.at(path.length() / 2);
  const Projection<S> pr = path.project(far.position(), hint);
  REQUIRE(pr.reacquired);
  REQUIRE(pr.distance == Approx(S(0)).margin(tol<S>(1e-6, 1e-3)));
  REQUIRE(pr.s == Approx(path.length() / 2).margin(S(1e-2)));
}

TEMPLATE_TEST_CASE("dkappa/ds matches finite differences of kappa", "[path]", float, double) {
  using S = TestType;
  // A clothoid-like spiral sampled unevenly: kappa grows linearly with s.
  std::vector<Vec2<S>> pts;
  double x = 0, y = 0, th = 0, s = 0;
  Rng rng(13);
  const double c = 0.05;  // dkappa/ds
  while (s < 12) {
    pts.push_back({S(x), S(y)});
    const double ds = double(rng.uniform<S>(S(0.02), S(0.06)));
    // exact clothoid step with many substeps
    for (int k = 0; k < 50; ++k) {
      const double h = ds / 50;
      // midpoint rule: heading at s + h/2 is theta(s) + kappa(s + h/4) h / 2
      const double thm = th + c * (s + 0.25 * h) * 0.5 * h;
      x += std::cos(thm) * h;
      y += std::sin(thm) * h;
      th += c * (s + 0.5 * h) * h;
      s += h;
    }
  }
  auto r = Polyline<S>::create(pts);
  REQUIRE(r.ok());
  for (Index i = 3; i + 4 < r->size(); ++i) {
    // float positions of about 10 m carry 1e-6 m of rounding, which the
    // curvature of 2-6 cm chords amplifies to a few 1e-3 1/m
    REQUIRE(double(r->vertex(i).kappa) == Approx(c * double(r->vertex(i).s)).margin(tol<S>(5e-5, 1e-2)));
    if (std::is_same<S, double>::value) {  // float positions are too coarse for a pointwise check
      REQUIRE(double(r->vertex(i).dkappa) == Approx(c).margin(5e-3));  // O(kappa^3 h^2 / h) limit
    }
  }
}
