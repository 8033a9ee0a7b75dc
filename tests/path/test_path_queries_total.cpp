// SPDX-License-Identifier: MIT
// Issue 46: every public path query is total. A non-finite (or overflowing)
// query point gives a projection flagged invalid with finite fields and
// leaves the hint as it was; front(), back(), vertex(i) and at() on an empty
// path, and vertex(i) out of range, return defined values. Checked on
// Polyline and StaticPolyline, float and double.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "test_support.hpp"

using namespace pathctl;
using pathctl_test::Rng;

namespace {

template <class S>
bool finite_point(const PathPoint<S>& q) {
  return all_finite(q.s, q.x, q.y, q.theta, q.kappa, q.dkappa);
}

template <class S>
bool finite_projection(const Projection<S>& p) {
  return all_finite(p.s, p.point.x, p.point.y, p.theta, p.kappa, p.dkappa, p.lateral, p.along, p.distance);
}

// Bit-for-bit equality of two hints (a NaN written into one must not match).
template <class S>
bool same_hint(const ProjectionHint<S>& a, const ProjectionHint<S>& b) {
  return std::memcmp(&a.s, &b.s, sizeof(S)) == 0 && a.segment == b.segment &&
         std::memcmp(&a.position.x, &b.position.x, sizeof(S)) == 0 &&
         std::memcmp(&a.position.y, &b.position.y, sizeof(S)) == 0 && a.valid == b.valid && a.path == b.path;
}

// Points that no projection can answer: NaN, infinities, and (for the
// scalar) coordinates whose squared distance overflows.
template <class S>
std::vector<Vec2<S>> bad_points() {
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const S inf = std::numeric_limits<S>::infinity();
  const S huge = std::numeric_limits<S>::max() / S(2);
  return {{nan, S(0)}, {S(0), nan}, {nan, nan}, {inf, S(1)}, {S(1), -inf}, {huge, huge}, {-huge, S(0)}};
}

template <class Path>
void check_bad_points(const Path& path) {
  using S = std::remove_cv_t<decltype(path.length())>;
  ProjectionHint<S> hint;
  // Warm the hint on the path, 3 m along it.
  const auto warm = path.project(path.at(S(3)).position(), hint);
  REQUIRE(warm.valid);
  for (const Vec2<S>& p : bad_points<S>()) {
    INFO("point " << p.x << ", " << p.y);
    const ProjectionHint<S> before = hint;
    const Projection<S> a = path.project(p, hint);
    CHECK_FALSE(a.valid);
    CHECK(finite_projection(a));
    CHECK(same_hint(before, hint));
    // Flagged invalid, it names the place the hint held (the last progress).
    CHECK(a.s == before.s);
    const Projection<S> b = path.project_point(p, hint);
    CHECK_FALSE(b.valid);
    CHECK(finite_projection(b));
    CHECK(same_hint(before, hint));
    const Projection<S> g = path.project_global(p);
    CHECK_FALSE(g.valid);
    CHECK(finite_projection(g));
    // A cold hint stays cold.
    ProjectionHint<S> cold;
    const Projection<S> c = path.project(p, cold);
    CHECK_FALSE(c.valid);
    CHECK(finite_projection(c));
    CHECK_FALSE(cold.valid);
  }
  // The hint still works after the bad queries: the next good point
  // continues from 3 m.
  const auto next = path.project(path.at(S(3.2)).position(), hint);
  REQUIRE(next.valid);
  REQUIRE(next.s == Approx(S(3.2)).margin(S(1e-3)));
}

template <class Path>
void check_empty(const Path& path) {
  using S = std::remove_cv_t<decltype(path.length())>;
  REQUIRE(path.size() == 0);
  const PathPoint<S> zero{};
  for (const PathPoint<S>& q : {path.front(), path.back(), path.vertex(0), path.vertex(7), path.at(S(1)),
                                path.at(std::numeric_limits<S>::quiet_NaN())}) {
    CHECK(finite_point(q));
    CHECK(q.s == zero.s);
    CHECK(q.x == zero.x);
    CHECK(q.y == zero.y);
    CHECK(q.segment == 0);
  }
  ProjectionHint<S> hint;
  const Projection<S> p = path.project({S(1), S(2)}, hint);
  CHECK_FALSE(p.valid);
  CHECK(finite_projection(p));
  CHECK_FALSE(hint.valid);
  CHECK_FALSE(path.project_global({S(1), S(2)}).valid);
  Index seg = 3;
  CHECK(path.curvature_at(S(0.5), seg) == S(0));
  CHECK(path.curvature_rate_at(S(0.5), seg) == S(0));
  CHECK(path.curvature_sum(S(0), S(2), S(0.1)) == S(0));
  CHECK(path.length() == S(0));
}

template <class Path>
void check_out_of_range(const Path& path) {
  using S = std::remove_cv_t<decltype(path.length())>;
  const Index n = path.size();
  REQUIRE(n >= 2);
  const PathPoint<S> last = path.back();
  for (Index i : {n, n + 1, n + 1000, static_cast<Index>(-1)}) {
    INFO("i " << i);
    const PathPoint<S> q = path.vertex(i);
    CHECK(finite_point(q));
    CHECK(q.s == last.s);
    CHECK(q.x == last.x);
    CHECK(q.y == last.y);
    CHECK(q.segment == n - 2);
  }
  // In range, unchanged: vertex i at its own arc length, the last vertex
  // held by the last segment.
  CHECK(path.vertex(0).s == S(0));
  CHECK(path.vertex(n - 1).segment == n - 2);
  CHECK(path.vertex(n - 1).s == path.length());
}

}  // namespace

TEMPLATE_TEST_CASE("Issue 46: projection of a non-finite or overflowing point is flagged, finite, hint unchanged",
                   "[path][total]", float, double) {
  using S = TestType;
  const auto path = shapes::oval<S>(S(10), S(4), 1).value();
  check_bad_points(path);
  StaticPolyline<S, 4096> fixed;
  REQUIRE(shapes::oval(fixed, S(10), S(4), 1).ok());
  check_bad_points(fixed);
}

TEMPLATE_TEST_CASE("Issue 46: a good projection is flagged valid, and a random walk of queries stays finite",
                   "[path][total]", float, double) {
  using S = TestType;
  const auto path = shapes::lemniscate<S>(S(12), 1).value();
  Rng rng(46);
  ProjectionHint<S> hint;
  const auto bad = bad_points<S>();
  for (int k = 0; k < 4000; ++k) {
    Vec2<S> p{rng.uniform<S>(S(-20), S(20)), rng.uniform<S>(S(-10), S(10))};
    const bool is_bad = k % 7 == 3;
    if (is_bad) p = bad[static_cast<std::size_t>(k / 7) % bad.size()];
    const Projection<S> r = (k % 2 == 0) ? path.project(p, hint) : path.project_point(p, hint);
    INFO("k " << k);
    REQUIRE(r.valid == !is_bad);
    REQUIRE(finite_projection(r));
    REQUIRE(all_finite(hint.s, hint.position.x, hint.position.y));
  }
}

TEMPLATE_TEST_CASE("Issue 46: front, back, vertex and at on an empty path return defined values",
                   "[path][total]", float, double) {
  using S = TestType;
  check_empty(Polyline<S>{});
  check_empty(StaticPolyline<S, 16>{});
  // A failed build leaves the path empty: the same answers.
  StaticPolyline<S, 16> failed;
  REQUIRE_FALSE(failed.assign(nullptr, 0).ok());
  check_empty(failed);
}

TEMPLATE_TEST_CASE("Issue 46: vertex(i) out of range is the last vertex", "[path][total]", float, double) {
  using S = TestType;
  const auto path = shapes::line<S>(S(5)).value();
  check_out_of_range(path);
  StaticPolyline<S, 512> fixed;
  REQUIRE(shapes::line(fixed, S(5)).ok());
  check_out_of_range(fixed);
}

TEMPLATE_TEST_CASE("Issue 46: curvature_sum is finite for any spacing and look-ahead (found by the battery)",
                   "[path][total]", float, double) {
  // The battery's path queries found curvature_sum returning inf (a sum
  // scaled by samples wanted / taken, wanted overflowing for a denormal
  // spacing or a huge look-ahead) and NaN (0 x inf on a straight stretch).
  using S = TestType;
  const auto arc = shapes::arc<S>(S(10), S(0.5)).value();
  const auto line = shapes::line<S>(S(10)).value();
  const S lim = std::numeric_limits<S>::max();
  for (const S spacing : {std::numeric_limits<S>::denorm_min(), std::numeric_limits<S>::min(), S(1e-30), S(1e-3)}) {
    for (const S look : {S(1), S(5), lim, std::numeric_limits<S>::infinity()}) {
      INFO("spacing " << spacing << " look-ahead " << look);
      const S a = arc.curvature_sum(S(0), look, spacing);
      CHECK(std::isfinite(a));
      CHECK(a >= S(0));
      CHECK(line.curvature_sum(S(0), look, spacing) == S(0));  // no curvature, however finely sampled
    }
  }
  // Where every sample is taken the sum is the plain sum: a constant
  // curvature sampled every 1 mm over 1 m, 1001 samples.
  const S kappa = std::abs(arc.at(S(2)).kappa);
  REQUIRE(kappa > S(0.05));
  CHECK(arc.curvature_sum(S(0), S(1), S(1e-3)) == Approx(S(1001) * kappa).epsilon(S(1e-3)));
  // A sum beyond the scalar's range is its largest finite value.
  CHECK(arc.curvature_sum(S(0), S(5), std::numeric_limits<S>::denorm_min()) == lim);
}
