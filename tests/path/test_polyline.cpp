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

TEMPLATE_TEST_CASE("curvature_at and curvature_rate_at are at()'s kappa and dkappa", "[path]", float, double) {
  // The laws' curvature previews read only kappa or dkappa; they must be
  // the values at() interpolates, with the same segment, at any s.
  using S = TestType;
  const auto path = shapes::lemniscate<S>(S(12), 1).value();
  Rng rng(15);
  Index hk = Polyline<S>::npos, hd = Polyline<S>::npos;
  const S L = path.length();
  for (int i = 0; i < 3000; ++i) {
    S s = rng.uniform<S>(S(-1), L + S(1));
    if (i % 500 == 7) s = std::numeric_limits<S>::quiet_NaN();
    if (i % 500 == 9) s = std::numeric_limits<S>::infinity();
    if (i % 500 == 11) s = L;
    const Index hint = i % 2 == 0 ? hk : Polyline<S>::npos;
    const PathPoint<S> q = path.at(s, hint);
    Index seg = hint;
    const S k = path.curvature_at(s, seg);
    INFO("s " << s);
    REQUIRE(k == q.kappa);
    REQUIRE(seg == q.segment);
    hk = seg;
    const S dk = path.curvature_rate_at(s, hd);
    REQUIRE(dk == path.at(s).dkappa);
  }
  // A one-vertex path and an empty one: no read out of bounds, finite.
  Polyline<S> empty;
  Index seg = 5;
  REQUIRE(empty.curvature_at(S(1), seg) == S(0));
  REQUIRE(seg == 0);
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

namespace {

// The windowed search as specified, by brute force over every segment: the
// window holds segment i when v_{i+1}.s > hint.s - back and (i <= the hint's
// segment + 1 or v_{i-1}.s <= hint.s + ahead + gain * motion); the result is
// the nearest of them (ties: the lower index). Returns the arc length.
template <class S>
double window_oracle(const Polyline<S>& path, Vec2<S> p, const ProjectionHint<S>& h, const ProjectionParams<S>& pp,
                     double* dist, double slack = 0.0) {
  // slack widens (> 0) or narrows (< 0) the window at both ends [m]
  const double moved = std::hypot(double(p.x - h.position.x), double(p.y - h.position.y));
  const double lo = double(h.s) - double(pp.window_back) - slack;
  const double hi = double(h.s) + double(pp.window_ahead) + double(pp.motion_gain) * moved + slack;
  double best = 1e300, best_s = 0;
  for (Index i = 0; i + 1 < path.size(); ++i) {
    const bool in = double(path.vertex(i + 1).s) > lo && (i <= h.segment + 1 || double(path.vertex(i - 1).s) <= hi);
    if (!in) continue;
    const auto a = path.vertex(i), b = path.vertex(i + 1);
    const double ax = double(a.x), ay = double(a.y), bx = double(b.x), by = double(b.y);
    const double len2 = (bx - ax) * (bx - ax) + (by - ay) * (by - ay);
    double t = ((double(p.x) - ax) * (bx - ax) + (double(p.y) - ay) * (by - ay)) / len2;
    t = std::min(1.0, std::max(0.0, t));
    const double d = std::hypot(double(p.x) - (ax + t * (bx - ax)), double(p.y) - (ay + t * (by - ay)));
    if (d < best) {
      best = d;
      best_s = double(a.s) + t * std::sqrt(len2);
    }
  }
  *dist = best;
  return best_s;
}

}  // namespace

TEST_CASE("Windowed and global projection agree with brute force at any vertex density", "[path]") {
  // Random walks, a dense sine (1e5 vertices over 110 m: the windows span
  // hundreds of segments, searched through the capsule index) and five
  // overlaid laps; robots that move along, jump, and start anywhere.
  Rng rng(2026);
  std::vector<Polyline<double>> paths;
  for (int k = 0; k < 3; ++k) paths.push_back(Polyline<double>::create(random_walk<double>(rng, 400 + 900 * k)).value());
  shapes::ShapeOptions<double> dense;
  dense.spacing = 110.0 / 1e5;
  paths.push_back(shapes::sine<double>(1.0, 22.0, 105.0, dense).value());
  shapes::ShapeOptions<double> fine;
  fine.spacing = 0.004;
  paths.push_back(shapes::oval<double>(6.0, 2.0, 5, fine).value());
  for (const auto& path : paths) {
    const std::vector<Vec2<double>> pts = path.points();
    ProjectionHint<double> hint;
    ProjectionParams<double> pp;
    double s = 0.0;
    for (int step = 0; step < 300; ++step) {
      // Mostly small moves along the path, sometimes a jump of metres.
      s = std::min(path.length(), std::max(0.0, s + (rng.uniform(0.0, 1.0) < 0.1 ? rng.uniform(-5.0, 5.0)
                                                                                   : rng.uniform(-0.02, 0.08))));
      const PathPoint<double> q = path.at(s);
      const double off = rng.uniform(-0.4, 0.4);
      const Vec2<double> p{q.x - std::sin(q.theta) * off + rng.uniform(-0.05, 0.05), q.y + std::cos(q.theta) * off};
      if (hint.valid) {
        double d_win = 0;
        const double s_win = window_oracle(path, p, hint, pp, &d_win);
        ProjectionHint<double> h = hint;
        const Projection<double> pr = path.project(p, h, pp);
        if (!pr.reacquired) {
          REQUIRE(pr.distance == Approx(d_win).margin(1e-12));
          REQUIRE(pr.s == Approx(s_win).margin(1e-9));
        }
      }
      const Projection<double> pr = path.project(p, hint, pp);
      REQUIRE(std::isfinite(pr.s));
      const auto bf = brute_force(pts, p);
      REQUIRE(path.project_global(p).distance == Approx(bf.first).margin(1e-12));
      REQUIRE(pr.distance >= bf.first - 1e-12);
    }
  }
}

TEST_CASE("Cold start at any density: the nearest pass, earliest in arc length among near-ties", "[path]") {
  // Five overlaid laps: every point lies on five passes; the first call
  // takes the earliest pass, as on a sparse path, at 2e4 and 2e5 vertices.
  for (const double spacing : {0.02, 0.002}) {
    shapes::ShapeOptions<double> o;
    o.spacing = spacing;
    const Polyline<double> path = shapes::oval<double>(10.0, 5.0, 5, o).value();
    const double lap = path.length() / 5.0;
    Rng rng(7);
    for (int k = 0; k < 50; ++k) {
      const double s = rng.uniform(0.0, lap);
      const PathPoint<double> q = path.at(s);
      ProjectionHint<double> hint;
      const Projection<double> pr = path.project({q.x + 0.03, q.y - 0.02}, hint);
      REQUIRE(pr.s < lap + 0.5);
      REQUIRE(pr.distance < 0.04);
    }
  }
}

TEST_CASE("Regression: on a dense path the window covers its arc length, not 2048 segments", "[path]") {
  // 0.1 mm spacing: the old window was cut at 2048 segments (0.2 m), so a
  // robot that moved 0.5 m along the path in one call (a slow loop) was
  // projected 0.2 m ahead of its old place, 0.3 m behind itself, and the
  // projection fell behind for ever (seen failing before the capsule index).
  shapes::ShapeOptions<double> o;
  o.spacing = 1e-4;
  const Polyline<double> path = shapes::line<double>(20.0, o).value();
  ProjectionHint<double> hint;
  (void)path.project({1.0, 0.1}, hint);
  const Projection<double> pr = path.project({1.5, 0.1}, hint);
  REQUIRE(pr.s == Approx(1.5).margin(1e-6));
  REQUIRE(pr.distance == Approx(0.1).margin(1e-9));
}

namespace {

// Courses for the certified local search: dense smooth curves (where the
// local search answers), and courses where its proof must fail and the
// window search take over (tight circles with the robot near the centre,
// 90-degree zig-zags, a hairpin whose return pass is 0.5 m away, noisy
// waypoints, uneven spacing from 1 mm to 5 cm).
template <class S>
std::vector<std::vector<Vec2<S>>> local_search_courses(Rng& rng) {
  std::vector<std::vector<Vec2<S>>> out;
  auto curve = [&](double length, double spacing_lo, double spacing_hi, double noise, auto heading) {
    std::vector<Vec2<S>> pts;
    double x = 0, y = 0;
    for (double s = 0; s < length;) {
      pts.push_back({S(x + rng.uniform(-noise, noise)), S(y + rng.uniform(-noise, noise))});
      const double ds = spacing_lo == spacing_hi ? spacing_lo : rng.uniform(spacing_lo, spacing_hi);
      const int sub = 8;
      for (int k = 0; k < sub; ++k) {
        const double th = heading(s + (k + 0.5) * ds / sub);
        x += std::cos(th) * ds / sub;
        y += std::sin(th) * ds / sub;
      }
      s += ds;
    }
    return pts;
  };
  constexpr double pi = 3.14159265358979;
  // A sine of amplitude 1 m and wavelength 22 m at 1.1 mm spacing.
  out.push_back(curve(40.0, 0.0011, 0.0011, 0.0, [](double s) { return 0.28 * std::sin(2 * pi * s / 22.0); }));
  // Circles of radius 1 m and 0.3 m, 1 mm spacing, three laps.
  out.push_back(curve(3 * 2 * pi * 1.0, 0.001, 0.001, 0.0, [](double s) { return s / 1.0; }));
  out.push_back(curve(3 * 2 * pi * 0.3, 0.001, 0.001, 0.0, [](double s) { return s / 0.3; }));
  // A clothoid (curvature 0 to 4 1/m) sampled unevenly, 1 mm to 5 cm.
  out.push_back(curve(12.0, 0.001, 0.05, 0.0, [](double s) { return 0.5 * (4.0 / 12.0) * s * s; }));
  // A zig-zag of 0.5 m legs with 90-degree corners, 5 mm spacing.
  out.push_back(curve(10.0, 0.005, 0.005, 0.0, [](double s) { return (int(s / 0.5) % 2 ? 1 : -1) * pi / 4; }));
  // A hairpin: 5 m out, a half circle of radius 0.25 m, 5 m back.
  out.push_back(curve(10.0 + pi * 0.25, 0.002, 0.002, 0.0, [](double s) {
    return s < 5.0 ? 0.0 : (s < 5.0 + pi * 0.25 ? (s - 5.0) / 0.25 : pi);
  }));
  // Noisy waypoints: 1 cm apart with 3 mm of noise.
  out.push_back(curve(20.0, 0.01, 0.01, 0.003, [](double s) { return 0.2 * std::sin(s / 3.0); }));
  return out;
}

}  // namespace

TEMPLATE_TEST_CASE("Warm projection equals the window's nearest point on dense, tight, cornered and noisy courses",
                   "[path]", float, double) {
  // A warm step searches a few segments around the predicted projection
  // and proves that no other segment of the window is nearer (or falls back
  // to the window search); either way the result must be the window's
  // nearest point, as the brute-force window oracle computes it.
  using S = TestType;
  Rng rng(77);
  const auto courses = local_search_courses<S>(rng);
  int checked = 0;
  for (const auto& pts : courses) {
    const Polyline<S> path = Polyline<S>::create(pts).value();
    ProjectionHint<S> hint;
    ProjectionParams<S> pp;
    double s = 0.0;
    for (int step = 0; step < 1500; ++step) {
      const double r = rng.uniform(0.0, 1.0);
      // Small moves forward, sometimes back, sometimes a jump.
      s += r < 0.05 ? rng.uniform(-2.0, 2.0) : (r < 0.15 ? rng.uniform(-0.05, 0.0) : rng.uniform(0.0, 0.05));
      s = std::min(double(path.length()), std::max(0.0, s));
      const PathPoint<S> q = path.at(S(s));
      // Offsets up to 0.8 m, and now and then near a tight circle's centre.
      const double off = rng.uniform(0.0, 1.0) < 0.1 ? rng.uniform(0.25, 1.05) : rng.uniform(-0.8, 0.8);
      const Vec2<S> p{S(double(q.x) - std::sin(double(q.theta)) * off), S(double(q.y) + std::cos(double(q.theta)) * off)};
      if (hint.valid) {
        double d_win = 0, d_wide = 0, d_narrow = 0;
        const double s_win = window_oracle(path, p, hint, pp, &d_win);
        ProjectionHint<S> h = hint;
        const Projection<S> pr = path.project(p, h, pp);
        if (!pr.reacquired) {
          ++checked;
          if (std::is_same<S, double>::value) {
            REQUIRE(double(pr.distance) == Approx(d_win).margin(1e-12));
            // equal distances at two places (a circle's centre) make s ambiguous
            if (std::abs(off) < 0.2) REQUIRE(double(pr.s) == Approx(s_win).margin(1e-9));
          } else {
            // float: the window's ends carry rounding of about 1e-5 m, so
            // the result lies between the nearest points of a window 1e-4 m
            // wider and one 1e-4 m narrower (the oracle computes in double)
            window_oracle(path, p, hint, pp, &d_wide, 1e-4);
            window_oracle(path, p, hint, pp, &d_narrow, -1e-4);
            REQUIRE(double(pr.distance) >= d_wide - 1e-5);
            REQUIRE(double(pr.distance) <= d_narrow + 1e-5);
          }
        }
      }
      path.project(p, hint, pp);
    }
  }
  REQUIRE(checked > 9000);
}

TEMPLATE_TEST_CASE("Issue 40: a hint that is not the path's is reported; hint_at gives a warm one", "[path][hint]",
                   float, double) {
  // A benchmark client built hints by hand (without the path's identity):
  // each was silently discarded, so every call was a cold acquisition that
  // took the earliest near-tie (at a crossing: the other pass).
  using S = TestType;
  const auto path = shapes::lemniscate<S>(S(22.15), 1).value();
  const S half = path.length() / 2;
  const Vec2<S> crossing = path.at(half).position();  // the lemniscate passes here at s = 0 and s = L / 2
  REQUIRE(path.at(S(0)).position().x == Approx(crossing.x).margin(S(1e-3)));
  // From the path: warm at L / 2, the second pass.
  ProjectionHint<S> warm = path.hint_at(half);
  REQUIRE(warm.valid);
  REQUIRE(warm.path == path.id());
  const Projection<S> a = path.project(crossing, warm);
  CHECK_FALSE(a.hint_discarded);
  CHECK(a.s == Approx(half).margin(S(0.01)));
  // By hand: reported, and a cold start (the first pass).
  ProjectionHint<S> by_hand;
  by_hand.s = half;
  by_hand.segment = path.at(half).segment;
  by_hand.position = crossing;
  by_hand.valid = true;
  const Projection<S> b = path.project(crossing, by_hand);
  CHECK(b.hint_discarded);
  CHECK(b.s < S(0.05));
  // The hint is now the path's: the next call is warm and quiet.
  const Projection<S> c = path.project(crossing, by_hand);
  CHECK_FALSE(c.hint_discarded);
  // Another path's hint, and a non-finite one: reported too.
  const auto other = shapes::oval<S>(S(10), S(3), 1).value();
  ProjectionHint<S> foreign = other.hint_at(S(2));
  CHECK(path.project(crossing, foreign).hint_discarded);
  ProjectionHint<S> broken = path.hint_at(S(3));
  broken.position.x = std::numeric_limits<S>::quiet_NaN();
  CHECK(path.project(crossing, broken).hint_discarded);
  // A cold hint is not a discarded one; hint_at on bad input is cold.
  ProjectionHint<S> cold;
  CHECK_FALSE(path.project(crossing, cold).hint_discarded);
  CHECK_FALSE(path.hint_at(std::numeric_limits<S>::quiet_NaN()).valid);
  CHECK_FALSE(Polyline<S>{}.hint_at(S(1)).valid);
  CHECK(path.hint_at(S(1e9)).s == path.length());
}
