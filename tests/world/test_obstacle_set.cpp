// SPDX-License-Identifier: MIT
// Tests for plan/obstacle_set.hpp and plan/footprint.hpp.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "test_support.hpp"

using namespace pathctl;
using pathctl_test::Rng;

TEMPLATE_TEST_CASE("ObstacleSet nearest and radius queries agree with brute force", "[obstacles][property]", float, double) {
  using S = TestType;
  Rng rng(140);
  ObstacleSet<S> set;
  set.reserve(5000, 1024, S(0.3));
  for (int c = 0; c < pathctl_test::count(20); ++c) {
    set.clear();
    const int n = rng.integer(1, 3000);
    const S spread = rng.uniform<S>(S(1), S(200));
    std::vector<Vec2<S>> pts;
    for (int i = 0; i < n; ++i) {
      const Vec2<S> p{rng.uniform<S>(-spread, spread), rng.uniform<S>(-spread, spread)};
      pts.push_back(p);
      REQUIRE(set.add(p));
    }
    set.build();
    for (int k = 0; k < 50; ++k) {
      const Vec2<S> q{rng.uniform<S>(-2 * spread, 2 * spread), rng.uniform<S>(-2 * spread, 2 * spread)};
      double best = 1e300;
      for (const auto& p : pts) best = std::min(best, double(distance(p, q)));
      REQUIRE(double(set.distance(q)) == Approx(best).margin(pathctl_test::tol<S>(1e-9, 1e-3) * (1 + best)));
      const S r = rng.uniform<S>(S(0), spread / 4);
      int brute = 0, fast = 0;
      for (const auto& p : pts) brute += distance(p, q) <= r ? 1 : 0;
      set.for_each_within(q, r, [&](std::size_t) { ++fast; });
      REQUIRE(fast == brute);
    }
  }
}

TEMPLATE_TEST_CASE("ObstacleSet rejects NaN, drops overflow, does not allocate after reserve", "[obstacles][bad-input]", float, double) {
  using S = TestType;
  ObstacleSet<S> set;
  set.reserve(3);
  REQUIRE_FALSE(set.add({std::numeric_limits<S>::quiet_NaN(), S(0)}));
  REQUIRE(set.rejected() == 1);
  REQUIRE(set.add({S(0), S(0)}));
  REQUIRE(set.add({S(1), S(0)}));
  REQUIRE(set.add({S(2), S(0)}));
  REQUIRE_FALSE(set.add({S(3), S(0)}));
  REQUIRE(set.overflow() == 1);
  set.build();
  REQUIRE(set.size() == 3);
  REQUIRE(set.nearest({S(1.2), S(0.1)}) == 1);
  REQUIRE(set.nearest({std::numeric_limits<S>::quiet_NaN(), S(0)}) == ObstacleSet<S>::npos);
  ObstacleSet<S> empty;
  empty.reserve(10);
  empty.build();
  REQUIRE(empty.distance({S(0), S(0)}) == std::numeric_limits<S>::max());
  REQUIRE_FALSE(empty.any_within({S(0), S(0)}, S(100)));
}

TEMPLATE_TEST_CASE("Footprint clearance and collisions", "[obstacles][footprint]", float, double) {
  using S = TestType;
  Footprint<S> fp;
  fp.length = S(1);
  fp.width = S(0.5);
  fp.margin = S(0.1);
  fp.front_margin_per_speed = S(0.5);
  const Pose2<S> pose{S(0), S(0), pi<S>() / S(2)};  // facing +y
  // A point 1 m ahead: 0.5 + 0.1 = 0.6 to the front face at rest.
  REQUIRE(fp.signed_distance(pose, {S(0), S(1)}) == Approx(S(0.4)));
  // At 1 m/s the front margin grows by 0.5 m.
  REQUIRE(fp.signed_distance(pose, {S(0), S(1)}, S(1)) == Approx(S(-0.1)));
  REQUIRE(fp.signed_distance(pose, {S(0), S(0)}) == Approx(S(-0.35)));  // inside: depth to the nearest side
  ObstacleSet<S> set;
  set.reserve(10);
  set.add({S(0), S(1)});
  set.build();
  REQUIRE_FALSE(set.collides(fp, pose));
  REQUIRE(set.collides(fp, pose, S(1)));
  REQUIRE(set.clearance(fp, pose) == Approx(S(0.4)));
}

TEMPLATE_TEST_CASE("ObstacleSet collides() agrees with the brute-force footprint test", "[obstacles][property]", float, double) {
  using S = TestType;
  Rng rng(141);
  ObstacleSet<S> set;
  set.reserve(6000, 2048, S(0.2));
  int hits = 0, misses = 0;
  for (int c = 0; c < pathctl_test::count(30); ++c) {
    set.clear();
    std::vector<Vec2<S>> pts;
    const int n = rng.integer(1, 5000);
    for (int i = 0; i < n; ++i) {
      // Clusters, so that some cells are dense.
      const S cx = S(rng.integer(-3, 3)), cy = S(rng.integer(-3, 3));
      const Vec2<S> p{cx + rng.normal<S>(S(0.3)), cy + rng.normal<S>(S(0.3))};
      pts.push_back(p);
      set.add(p);
    }
    set.build();
    for (int k = 0; k < 200; ++k) {
      Footprint<S> f;
      f.length = rng.uniform<S>(S(0.1), S(2));
      f.width = rng.uniform<S>(S(0.1), S(1.5));
      f.center_offset = rng.uniform<S>(S(-0.5), S(0.5));
      f.margin = rng.uniform<S>(S(0), S(0.4));
      f.front_margin_per_speed = rng.uniform<S>(S(0), S(0.3));
      const Pose2<S> pose{rng.uniform<S>(S(-5), S(5)), rng.uniform<S>(S(-5), S(5)), rng.uniform<S>(S(-4), S(4))};
      const S speed = rng.uniform<S>(S(0), S(3));
      bool brute = false;
      S closest = std::numeric_limits<S>::max();
      for (const auto& p : pts) {
        const S d = f.signed_distance(pose, p, speed);
        closest = std::min(closest, std::abs(d));
        brute = brute || d <= S(0);
      }
      // Points within rounding of the outline may go either way.
      if (closest < pathctl_test::tol<S>(1e-9, 1e-4)) continue;
      REQUIRE(set.collides(f, pose, speed) == brute);
      (brute ? hits : misses) += 1;
    }
  }
  REQUIRE(hits > 100);
  REQUIRE(misses > 100);
}

TEMPLATE_TEST_CASE("ObstacleSet queries among sparse posts skip only empty cells: the brute-force answers, exactly",
                   "[obstacles][property]", float, double) {
  // Posts (small rings of points) with wide empty space between them, the
  // scenes of Dwa and the local planner: whole rings, rows and rectangles
  // of cells are passed over through the summed-area table, and every
  // answer must still be the one a look at every point gives.
  using S = TestType;
  Rng rng(142);
  ObstacleSet<S> set;
  set.reserve(4000, 4096, S(0.25));
  int found = 0, none = 0, hits = 0, misses = 0;
  for (int c = 0; c < pathctl_test::count(25); ++c) {
    set.clear();
    std::vector<Vec2<S>> pts;
    const int posts = rng.integer(1, 40);
    const S spread = rng.uniform<S>(S(2), S(30));
    for (int k = 0; k < posts; ++k) {
      const Vec2<S> ctr{rng.uniform<S>(-spread, spread), rng.uniform<S>(-spread, spread)};
      const int m = rng.integer(1, 60);
      const S rad = rng.uniform<S>(S(0), S(0.5));
      for (int i = 0; i < m; ++i) {
        const S a = S(6.283185307179586) * S(i) / S(m);
        const Vec2<S> p{ctr.x + rad * std::cos(a), ctr.y + rad * std::sin(a)};
        pts.push_back(p);
        REQUIRE(set.add(p));
      }
    }
    set.build();
    for (int k = 0; k < 100; ++k) {
      const Vec2<S> q{rng.uniform<S>(S(-1.3) * spread, S(1.3) * spread), rng.uniform<S>(S(-1.3) * spread, S(1.3) * spread)};
      const S range = rng.uniform<S>(S(0), S(8));
      // nearest within a range: npos exactly when no point is within it,
      // otherwise a point at the smallest squared distance.
      S best2 = std::numeric_limits<S>::max();
      for (const auto& p : pts) best2 = std::min(best2, (p - q).squared_norm());
      S d = S(0);
      const std::size_t i = set.nearest(q, range, &d);
      if (best2 <= range * range) {
        REQUIRE(i != ObstacleSet<S>::npos);
        REQUIRE((set.point(i) - q).squared_norm() == best2);
        REQUIRE(d == (set.point(i) - q).norm());
        ++found;
      } else {
        REQUIRE(i == ObstacleSet<S>::npos);
        ++none;
      }
      const S r = rng.uniform<S>(S(0), S(3));
      int brute = 0;
      for (const auto& p : pts) brute += (p - q).squared_norm() <= r * r ? 1 : 0;
      int fast = 0;
      set.for_each_within(q, r, [&](std::size_t) { ++fast; });
      REQUIRE(fast == brute);
      REQUIRE(set.any_within(q, r) == (brute > 0));
      // probe(): any_within's answer, and otherwise the distance to the
      // nearest point within reach (reach when none), to rounding.
      const S reach = r + rng.uniform<S>(S(0), S(2));
      S clear_probe = S(-1);
      REQUIRE(set.probe(q, r, reach, clear_probe) == (brute > 0));
      if (brute == 0) {
        const S want = std::min(std::sqrt(best2), reach);
        REQUIRE(std::abs(clear_probe - want) <= S(4) * std::numeric_limits<S>::epsilon() * (S(1) + want));
      }
      // Footprint queries: collides() and clearance() against every point.
      Footprint<S> f;
      f.length = rng.uniform<S>(S(0.2), S(1.5));
      f.width = rng.uniform<S>(S(0.2), S(1));
      const Pose2<S> pose{q.x, q.y, rng.uniform<S>(S(-4), S(4))};
      const S horizon = rng.uniform<S>(S(0), S(3));
      bool inside = false;
      S closest = std::numeric_limits<S>::max(), clear = std::numeric_limits<S>::max();
      const auto b = f.bounds();
      const S fp_reach = std::max({std::hypot(b[0], b[2]), std::hypot(b[1], b[3]), std::hypot(b[0], b[3]),
                                   std::hypot(b[1], b[2])});
      for (const auto& p : pts) {
        const S sd = f.signed_distance(pose, p);
        closest = std::min(closest, std::abs(sd));
        inside = inside || sd <= S(0);
        if ((p - q).squared_norm() <= (fp_reach + horizon) * (fp_reach + horizon)) clear = std::min(clear, sd);
      }
      REQUIRE(set.clearance(f, pose, S(0), horizon) == clear);
      if (closest < pathctl_test::tol<S>(1e-9, 1e-4)) continue;
      REQUIRE(set.collides(f, pose) == inside);
      (inside ? hits : misses) += 1;
    }
  }
  REQUIRE(found > 200);
  REQUIRE(none > 200);
  REQUIRE(hits > 20);
  REQUIRE(misses > 200);
}

TEMPLATE_TEST_CASE("Footprint signed_distance from the pose's cos and sin, and hypot_compare, are the full computations",
                   "[obstacles][footprint][property]", float, double) {
  using S = TestType;
  Rng rng(143);
  for (int k = 0; k < 20000; ++k) {
    Footprint<S> f;
    f.length = rng.uniform<S>(S(0.1), S(2));
    f.width = rng.uniform<S>(S(0.1), S(1.5));
    f.center_offset = rng.uniform<S>(S(-0.5), S(0.5));
    f.margin = rng.uniform<S>(S(0), S(0.4));
    const Pose2<S> pose{rng.uniform<S>(S(-50), S(50)), rng.uniform<S>(S(-50), S(50)), rng.uniform<S>(S(-4), S(4))};
    // Points beside a side, beyond a corner and inside.
    const Vec2<S> p{pose.x + rng.uniform<S>(S(-3), S(3)), pose.y + rng.uniform<S>(S(-3), S(3))};
    const S speed = rng.uniform<S>(S(0), S(2));
    // The reference: the body point and std::hypot of the outside offsets.
    const auto b = f.bounds(speed);
    const Vec2<S> qb = to_body(pose, p);
    const S dx = std::abs(qb.x - (b[0] + b[1]) / S(2)) - (b[1] - b[0]) / S(2);
    const S dy = std::abs(qb.y - (b[2] + b[3]) / S(2)) - (b[3] - b[2]) / S(2);
    const S ref = std::hypot(std::max(dx, S(0)), std::max(dy, S(0))) + std::min(std::max(dx, dy), S(0));
    REQUIRE(f.signed_distance(pose, p, speed) == ref);
    REQUIRE(f.signed_distance(pose, std::cos(pose.theta), std::sin(pose.theta), p, speed) == ref);
    // hypot_compare: the sign of std::hypot(x, y) - r, also for r within
    // rounding of hypot (both sides of it) and for zero, huge and tiny values.
    const S x = rng.uniform<S>(S(-10), S(10)) * std::pow(S(10), S(rng.integer(-20, 20)));
    const S y = rng.uniform<S>(S(-10), S(10)) * std::pow(S(10), S(rng.integer(-20, 20)));
    const S h = std::hypot(x, y);
    const S rs[] = {h, std::nextafter(h, S(0)), std::nextafter(h, std::numeric_limits<S>::max()), h * S(1.0000001),
                    h * S(0.9999999), rng.uniform<S>(S(0), S(2)) * h, S(0), -h, std::numeric_limits<S>::max()};
    for (const S r : rs) {
      const int want = h < r ? -1 : (h > r ? 1 : 0);
      REQUIRE(detail::hypot_compare(x, y, r) == want);
    }
  }
  const S nan = std::numeric_limits<S>::quiet_NaN(), inf = std::numeric_limits<S>::infinity();
  REQUIRE(detail::hypot_compare(nan, S(1), S(1)) == 0);
  REQUIRE(detail::hypot_compare(inf, nan, S(1)) == 1);
  REQUIRE(detail::hypot_compare(S(1), S(1), nan) == 0);
  REQUIRE(detail::hypot_compare(S(3), S(4), inf) == -1);
}

TEMPLATE_TEST_CASE("ObstacleSet survives points spread over the whole scalar range", "[obstacles][bad-input]", float, double) {
  // Found by fuzzing: the cell count of a huge extent overflowed size_t.
  using S = TestType;
  const S big = std::numeric_limits<S>::max() / S(2);
  ObstacleSet<S> set;
  set.reserve(8, 64);
  set.add({-big, S(0)});
  set.add({big, S(1)});
  set.add({S(0), S(0)});
  set.add({S(1e30), -big});
  set.build();
  REQUIRE(set.size() == 4);
  REQUIRE(set.nearest({S(0.1), S(0)}) == 2);
  Footprint<S> f;
  REQUIRE(set.collides(f, Pose2<S>{}, S(0)));
  REQUIRE_FALSE(set.collides(f, Pose2<S>{S(5), S(5), S(0)}, S(0)));
}

TEMPLATE_TEST_CASE("free_distance_on_arc skips only samples that cannot touch: the sample-by-sample result",
                   "[obstacles][property]", float, double) {
  // The clearance along an arc skips the samples nearer to the start than
  // (distance - r) (a chord is no longer than its arc); here the same
  // computation without the skip, every sample queried, must give exactly
  // the same free distance, over random fields, poses and arcs.
  using S = TestType;
  Rng rng(141);
  ObstacleSet<S> set;
  set.reserve(2000, 1024, S(0.25));
  auto every_sample = [&](const Pose2<S>& pose, S v, S w, S radius, S horizon, S step) {
    const S here = set.distance(pose.position());
    const S speed = std::abs(v);
    if (!(speed > S(1e-6))) return clamp(here - radius, S(0), horizon);
    const S r = here < radius ? here - S(1e-3) : radius;
    if (!(r > S(0))) return S(0);
    if (here > horizon + r) return horizon;
    const S kappa = w / speed, dir = v >= S(0) ? S(1) : S(-1);
    const long n = static_cast<long>(std::floor(double(horizon) / double(step) + 1e-9));
    S travelled = 0;
    for (long k = 1; k <= n; ++k) {
      const S d = S(k) * step;
      const Pose2<S> p = integrate_twist(pose, Twist2<S>{dir, S(0), kappa}, d);
      if (set.any_within(p.position(), r)) return travelled;
      travelled = d;
    }
    return horizon;
  };
  long compared = 0, partial = 0;
  for (int c = 0; c < pathctl_test::count(30); ++c) {
    set.clear();
    const int n = rng.integer(1, 1500);
    const S spread = rng.uniform<S>(S(2), S(15));
    for (int i = 0; i < n; ++i) set.add({rng.uniform<S>(-spread, spread), rng.uniform<S>(-spread, spread)});
    set.build();
    for (int k = 0; k < 60; ++k) {
      const Pose2<S> pose{rng.uniform<S>(-spread, spread), rng.uniform<S>(-spread, spread),
                          rng.uniform<S>(-S(3.1), S(3.1))};
      const S v = rng.uniform<S>(-S(2), S(2)), w = rng.uniform<S>(-S(2), S(2));
      const S radius = rng.uniform<S>(S(0.05), S(0.8)), horizon = rng.uniform<S>(S(0.5), S(6));
      const S step = rng.uniform<S>(S(0.02), S(0.3));
      const S fast = detail::free_distance_on_arc(&set, pose, v, w, radius, horizon, step);
      const S slow = every_sample(pose, v, w, radius, horizon, step);
      INFO("case " << c << "." << k);
      REQUIRE(fast == slow);
      ++compared;
      partial += slow > S(0) && slow < horizon ? 1 : 0;
    }
  }
  CHECK(partial > compared / 10);  // the arcs do meet points: the comparison is not all-free
}
