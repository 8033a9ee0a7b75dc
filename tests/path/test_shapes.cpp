// SPDX-License-Identifier: MIT
// Tests for path/shapes.hpp, path/spline.hpp and path/subpaths.hpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "test_support.hpp"

using namespace pathctl;
using pathctl_test::Rng;
using pathctl_test::tol;

namespace {

// Re-derive curvature from positions alone (Menger curvature of the sample
// points) and compare with the shape's closed form at every interior vertex
// away from curvature discontinuities.
template <class S>
void check_curvature_against_positions(const Polyline<S>& p, double margin) {
  auto rebuilt = Polyline<S>::create(p.points());
  REQUIRE(rebuilt.ok());
  REQUIRE(rebuilt->size() == p.size());
  int checked = 0;
  for (Index i = 2; i + 2 < p.size(); ++i) {
    const S k0 = p.vertex(i - 1).kappa, k1 = p.vertex(i).kappa, k2 = p.vertex(i + 1).kappa;
    if (std::abs(k0 - k1) > S(1e-3) || std::abs(k2 - k1) > S(1e-3)) {
      // a joint between pieces, where curvature jumps: skip; smooth shapes
      // change curvature by far less than 1e-3 per sample
      if (std::abs(k0 - k2) > S(2e-2)) continue;
    }
    REQUIRE(double(rebuilt->vertex(i).kappa) == Approx(double(k1)).margin(margin));
    // The stored heading agrees with the chord-based heading.
    REQUIRE(double(angle_diff(rebuilt->vertex(i).theta, p.vertex(i).theta)) ==
            Approx(0).margin(10 * margin + 1e-4));
    ++checked;
  }
  REQUIRE(checked > 10);
}

template <class S>
void check_dkappa(const Polyline<S>& p, double margin) {
  for (Index i = 1; i + 1 < p.size(); ++i) {
    const auto a = p.vertex(i - 1), b = p.vertex(i + 1);
    // Skip where dkappa/ds itself jumps (joints of pieces, spline knots).
    if (std::abs(double(a.dkappa - b.dkappa)) > margin) continue;
    const double fd = double(b.kappa - a.kappa) / double(b.s - a.s);
    REQUIRE(double(p.vertex(i).dkappa) == Approx(fd).margin(margin));
  }
}

}  // namespace

TEMPLATE_TEST_CASE("Lemniscate: length, closed-form curvature and its derivative", "[path][shapes]", float, double) {
  using S = TestType;
  auto r = shapes::lemniscate<S>(S(22.15), 5);
  REQUIRE(r.ok());
  const auto& p = *r;
  // The polyline length is the sum of chords, shorter than the arc by
  // about h^2/24 * integral kappa^2 ds (2e-5 relative at h = 5 cm).
  REQUIRE(double(p.length()) == Approx(5 * 22.15).epsilon(5e-5));
  // The thesis's 110.77 m five-lap lemniscate.
  REQUIRE(double(p.length()) == Approx(110.77).margin(0.03));
  // max |kappa| = 3 / a at the lobe tips.
  const double a = 22.15 / 5.2441151085842396;
  REQUIRE(double(p.max_abs_curvature()) == Approx(3.0 / a).epsilon(1e-3));
  // Starts at the crossing heading -45 deg; ends there after five laps.
  REQUIRE(double(p.front().x) == Approx(0).margin(1e-6));
  REQUIRE(double(p.front().theta) == Approx(-0.7853981634).margin(1e-5));
  REQUIRE(double(p.back().y) == Approx(0).margin(1e-4));
  // |kappa| = 3 r / a^2 (r = distance from the centre).
  for (Index i = 0; i < p.size(); i += 17) {
    const auto v = p.vertex(i);
    REQUIRE(double(std::abs(v.kappa)) == Approx(3 * std::hypot(double(v.x), double(v.y)) / (a * a)).margin(tol<S>(1e-9, 1e-5)));
  }
  check_curvature_against_positions(p, tol<S>(1e-4, 2e-2));
  check_dkappa(p, tol<S>(1e-3, 0.2));
  // Uniform spacing in arc length.
  for (Index i = 1; i < p.size(); ++i) {
    REQUIRE(double(p.vertex(i).s - p.vertex(i - 1).s) == Approx(0.05).margin(tol<S>(1e-5, 1e-3)));
  }
}

TEMPLATE_TEST_CASE("Arc, line, U-curve, oval and rounded rectangle have their closed forms", "[path][shapes]", float, double) {
  using S = TestType;
  {
    auto r = shapes::line<S>(S(7));
    REQUIRE(r.ok());
    REQUIRE(r->length() == Approx(S(7)));
    REQUIRE(r->max_abs_curvature() == S(0));
  }
  {
    auto r = shapes::arc<S>(S(3), S(-2));
    REQUIRE(r.ok());
    REQUIRE(r->length() == Approx(S(6)).epsilon(1e-4));
    REQUIRE(r->vertex(5).kappa == Approx(S(-1) / S(3)));
    REQUIRE(r->back().theta == Approx(S(-2)).margin(1e-4));
    check_curvature_against_positions(*r, tol<S>(1e-6, 5e-3));
  }
  {
    auto r = shapes::u_curve<S>(S(5), S(2));
    REQUIRE(r.ok());
    REQUIRE(double(r->length()) == Approx(10 + 3.14159265 * 2).epsilon(1e-4));
    REQUIRE(double(r->back().y) == Approx(4).margin(1e-4));
    REQUIRE(double(r->back().theta) == Approx(-3.14159265).margin(1e-4));
  }
  {
    auto r = shapes::oval<S>(S(10), S(3), 3);
    REQUIRE(r.ok());
    REQUIRE(double(r->length()) == Approx(3 * (20 + 2 * 3.14159265 * 3)).epsilon(1e-4));
    check_curvature_against_positions(*r, tol<S>(1e-5, 2e-2));
  }
  {
    auto r = shapes::rounded_rectangle<S>(S(50), S(31.2), S(1.5), 1);
    REQUIRE(r.ok());
    REQUIRE(double(r->length()) == Approx(2 * (50 + 31.2) - 8 * 1.5 + 2 * 3.14159265 * 1.5).epsilon(1e-4));
    REQUIRE(double(r->max_abs_curvature()) == Approx(1 / 1.5).epsilon(1e-4));
  }
  REQUIRE_FALSE(shapes::rounded_rectangle<S>(S(2), S(2), S(1.5)).ok());
  REQUIRE_FALSE(shapes::line<S>(S(-1)).ok());
  REQUIRE_FALSE(shapes::oval<S>(S(1), S(1), 0).ok());
  shapes::ShapeOptions<S> bad;
  bad.spacing = S(0);
  REQUIRE_FALSE(shapes::lemniscate<S>(S(20), 1, bad).ok());
}

TEMPLATE_TEST_CASE("Sine path curvature is y''/(1+y'^2)^1.5", "[path][shapes]", float, double) {
  using S = TestType;
  auto r = shapes::sine<S>(S(1.5), S(12), S(30));
  REQUIRE(r.ok());
  const auto& p = *r;
  for (Index i = 0; i < p.size(); i += 7) {
    const auto v = p.vertex(i);
    const double k = 2 * 3.14159265358979 / 12.0, x = double(v.x);
    const double y1 = 1.5 * k * std::cos(k * x), y2 = -1.5 * k * k * std::sin(k * x);
    REQUIRE(double(v.y) == Approx(1.5 * std::sin(k * x)).margin(tol<S>(1e-9, 1e-5)));
    REQUIRE(double(v.kappa) == Approx(y2 / std::pow(1 + y1 * y1, 1.5)).margin(tol<S>(1e-9, 1e-5)));
  }
  check_curvature_against_positions(p, tol<S>(1e-4, 2e-2));
  check_dkappa(p, tol<S>(1e-3, 0.2));
}

TEMPLATE_TEST_CASE("Shapes are placed by their origin pose", "[path][shapes]", float, double) {
  using S = TestType;
  shapes::ShapeOptions<S> o;
  o.origin = {S(2), S(3), pi<S>() / 2};
  auto r = shapes::line<S>(S(4), o);
  REQUIRE(r.ok());
  REQUIRE(r->back().x == Approx(S(2)).margin(1e-5));
  REQUIRE(r->back().y == Approx(S(7)));
  REQUIRE(r->back().theta == Approx(pi<S>() / 2));
}

TEMPLATE_TEST_CASE("smooth_path: five waypoints give continuous heading and curvature", "[path][spline]", float, double) {
  using S = TestType;
  const std::vector<Vec2<S>> wp{{0, 0}, {4, 1}, {7, 4}, {6, 8}, {2, 9}};
  auto r = smooth_path<S>(wp, S(0.02));
  REQUIRE(r.ok());
  const auto& p = *r;
  // Passes through every waypoint.
  for (const auto& w : wp) {
    REQUIRE(double(p.project_global(w).distance) < tol<S>(1e-9, 1e-4));
  }
  // Continuity: neighbouring samples differ by O(spacing).
  for (Index i = 1; i < p.size(); ++i) {
    const auto a = p.vertex(i - 1), b = p.vertex(i);
    REQUIRE(std::abs(angle_diff(b.theta, a.theta)) < S(0.02));
    REQUIRE(std::abs(b.kappa - a.kappa) < S(0.01));
  }
  // Natural spline: zero curvature at both ends.
  REQUIRE(double(p.front().kappa) == Approx(0).margin(1e-6));
  REQUIRE(double(p.back().kappa) == Approx(0).margin(1e-5));
  check_curvature_against_positions(p, tol<S>(1e-3, 3e-2));
  check_dkappa(p, tol<S>(2e-2, 0.5));
}

TEMPLATE_TEST_CASE("smooth_path rejects degenerate input", "[path][spline]", float, double) {
  using S = TestType;
  REQUIRE(smooth_path<S>({}).status() == Status::empty_path);
  REQUIRE(smooth_path<S>({{1, 1}, {1, 1}}).status() == Status::degenerate_path);
  REQUIRE(smooth_path<S>({{0, 0}, {1, 1}}, S(-1)).status() == Status::invalid_params);
  auto two = smooth_path<S>({{0, 0}, {3, 4}});
  REQUIRE(two.ok());
  REQUIRE(two->length() == Approx(S(5)));
}

TEMPLATE_TEST_CASE("split_at_cusps makes forward and reverse sub-paths", "[path][cusps]", float, double) {
  using S = TestType;
  // Forward along +x, back along -x (a cusp at x = 5), then a 90-degree turn
  // (not a cusp) and a further reversal.
  const std::vector<Vec2<S>> wp{{0, 0}, {2, 0}, {5, 0}, {3, 0}, {1, 0}, {1, 2}, {1, 4}, {1, 1}};
  auto r = split_at_cusps<S>(wp);
  REQUIRE(r.ok());
  const auto& subs = *r;
  REQUIRE(subs.size() == 3);
  REQUIRE(subs[0].direction() == Direction::forward);
  REQUIRE(subs[1].direction() == Direction::reverse);
  REQUIRE(subs[2].direction() == Direction::forward);
  REQUIRE(subs[0].length() == Approx(S(5)));
  REQUIRE(subs[1].length() == Approx(S(4 + 4)));
  REQUIRE(subs[2].length() == Approx(S(3)));
  // Sub-paths join: each starts where the previous ends.
  REQUIRE(subs[1].front().x == Approx(subs[0].back().x));
  auto reverse_first = split_at_cusps<S>(wp, Direction::reverse);
  REQUIRE(reverse_first->front().direction() == Direction::reverse);
  REQUIRE(split_at_cusps<S>({{0, 0}}).status() == Status::degenerate_path);
}
