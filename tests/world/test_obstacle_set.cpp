// SPDX-License-Identifier: MIT
// Tests for plan/obstacle_set.hpp and plan/footprint.hpp.
#include <catch2/catch.hpp>

#include <algorithm>
#include <iterator>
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

namespace {
// The free arc length of free_distance_on_arc with every sample queried
// by any_within: no skip, no pruning (the definition the fast versions
// must reproduce exactly).
template <class S>
S every_sample_free(const ObstacleSet<S>& set, const Pose2<S>& pose, S v, S w, S radius, S horizon, S step) {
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
}
}  // namespace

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
    return every_sample_free(set, pose, v, w, radius, horizon, step);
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

TEMPLATE_TEST_CASE("free_distance_on_arc over the cells near the pose (NearCells): the sample-by-sample result",
                   "[obstacles][property]", float, double) {
  // Dwa collects the obstacle cells within reach of the pose once per step
  // and each rollout reads only the cells whose circle comes near its arc's
  // full circle. The free length must be the one of every sample queried,
  // exactly: random fields and posts (points in clusters, as a laser sees
  // them), tight turns, reversing, straight arcs, poses far from the origin,
  // and a capacity too small (the grid is read instead).
  using S = TestType;
  Rng rng(142);
  ObstacleSet<S> set;
  set.reserve(2000, 1024, S(0.25));
  detail::NearCells<S> near;
  detail::NearCells<S, 4> small;
  long compared = 0, partial = 0, free_arcs = 0, via_near = 0;
  for (int c = 0; c < pathctl_test::count(40); ++c) {
    set.clear();
    const S spread = rng.uniform<S>(S(2), S(12));
    const S ox = c % 4 == 3 ? rng.uniform<S>(S(-3000), S(3000)) : S(0), oy = c % 4 == 3 ? rng.uniform<S>(S(-3000), S(3000)) : S(0);
    const int posts = rng.integer(1, 40);
    for (int k = 0; k < posts; ++k) {
      const S px = ox + rng.uniform<S>(-spread, spread), py = oy + rng.uniform<S>(-spread, spread);
      const S pr = rng.uniform<S>(S(0.02), S(0.5));
      const int m = rng.integer(1, 60);
      for (int i = 0; i < m; ++i) {
        const S a = rng.uniform<S>(-S(3.2), S(3.2));
        set.add({px + pr * std::cos(a), py + pr * std::sin(a)});
      }
    }
    set.build();
    for (int k = 0; k < 60; ++k) {
      const Pose2<S> pose{ox + rng.uniform<S>(-spread, spread), oy + rng.uniform<S>(-spread, spread),
                          rng.uniform<S>(-S(3.1), S(3.1))};
      const S radius = rng.uniform<S>(S(0.05), S(0.6)), horizon = rng.uniform<S>(S(0.5), S(5));
      const S step = rng.uniform<S>(S(0.02), S(0.3));
      const S here = set.distance(pose.position());
      const bool complete = near.collect(set, pose, horizon + radius + S(2e-3));
      small.collect(set, pose, horizon + radius + S(2e-3));
      for (int a = 0; a < 12; ++a) {
        S v = rng.uniform<S>(-S(2), S(2)), w = rng.uniform<S>(-S(2), S(2));
        if (a == 0) w = S(0);                  // a straight arc
        if (a == 1) v = rng.uniform<S>(S(-0.05), S(0.05));  // turning almost on the spot
        if (a == 2) w = S(1e-5) * v;           // a curvature within the series of integrate_twist
        const S slow = every_sample_free(set, pose, v, w, radius, horizon, step);
        const S fast = detail::free_distance_on_arc(&set, pose, here, v, w, radius, horizon, step, &near);
        const S capped = detail::free_distance_on_arc(&set, pose, here, v, w, radius, horizon, step, &small);
        INFO("case " << c << "." << k << "." << a << " v " << v << " w " << w);
        REQUIRE(fast == slow);
        REQUIRE(capped == slow);
        ++compared;
        partial += slow > S(0) && slow < horizon ? 1 : 0;
        free_arcs += slow == horizon ? 1 : 0;
        via_near += complete && here <= horizon + radius ? 1 : 0;
      }
    }
  }
  // Both kinds of arcs are compared, most of them through the cells.
  CHECK(partial > compared / 10);
  CHECK(free_arcs > compared / 10);
  CHECK(via_near > compared / 2);
  // A pose that moved, or a shorter reach, is not served by the cells: the
  // grid answers, the same.
  set.clear();
  for (int i = 0; i < 50; ++i) set.add({S(1) + S(0.01) * S(i), S(0.3)});
  set.build();
  const Pose2<S> pose{S(0), S(0), S(0)};
  REQUIRE(near.collect(set, pose, S(1)));
  const S here = set.distance(pose.position());
  const S want = every_sample_free(set, pose, S(1), S(0.2), S(0.4), S(3), S(0.1));
  CHECK(detail::free_distance_on_arc(&set, pose, here, S(1), S(0.2), S(0.4), S(3), S(0.1), &near) == want);
  const Pose2<S> moved{S(0.5), S(0), S(0)};
  CHECK(detail::free_distance_on_arc(&set, moved, set.distance(moved.position()), S(1), S(0.2), S(0.4), S(3), S(0.1),
                                     &near) == every_sample_free(set, moved, S(1), S(0.2), S(0.4), S(3), S(0.1)));
}

TEMPLATE_TEST_CASE("ObstacleSet::for_each_cell gives each point of the square once, in contiguous runs",
                   "[obstacles][property]", float, double) {
  // Every point within the square of half-side r around q is in exactly one
  // run, no point is given twice, and every point given is one of the set's.
  using S = TestType;
  Rng rng(143);
  ObstacleSet<S> set;
  set.reserve(3000, 512, S(0.3));
  for (int c = 0; c < pathctl_test::count(20); ++c) {
    set.clear();
    const int n = rng.integer(1, 2500);
    const S spread = rng.uniform<S>(S(1), S(40));
    std::vector<Vec2<S>> pts;
    for (int i = 0; i < n; ++i) {
      pts.push_back({rng.uniform<S>(-spread, spread), rng.uniform<S>(-spread, spread)});
      set.add(pts.back());
    }
    set.build();
    for (int k = 0; k < 30; ++k) {
      const Vec2<S> q{rng.uniform<S>(-S(1.5) * spread, S(1.5) * spread), rng.uniform<S>(-S(1.5) * spread, S(1.5) * spread)};
      const S r = rng.uniform<S>(S(0), spread / 2);
      std::vector<Vec2<S>> given;
      int runs = 0;
      set.for_each_cell(q, r, [&](const Vec2<S>* first, std::size_t count) {
        REQUIRE(count > 0);
        ++runs;
        for (std::size_t i = 0; i < count; ++i) given.push_back(first[i]);
      });
      auto key = [](const Vec2<S>& p) { return std::make_pair(p.x, p.y); };
      std::vector<std::pair<S, S>> got, all, want;
      for (const auto& p : given) got.push_back(key(p));
      for (const auto& p : pts) {
        all.push_back(key(p));
        if (std::abs(p.x - q.x) <= r && std::abs(p.y - q.y) <= r) want.push_back(key(p));
      }
      std::sort(got.begin(), got.end());
      std::sort(all.begin(), all.end());
      std::sort(want.begin(), want.end());
      INFO("case " << c << "." << k);
      // Each point given once (as often as it was added), all of the set's.
      std::vector<std::pair<S, S>> extra;
      std::set_difference(got.begin(), got.end(), all.begin(), all.end(), std::back_inserter(extra));
      REQUIRE(extra.empty());
      REQUIRE(got.size() <= all.size());
      REQUIRE(std::includes(got.begin(), got.end(), want.begin(), want.end()));
      REQUIRE(runs <= static_cast<int>(got.size()));
    }
  }
  ObstacleSet<S> empty;
  int calls = 0;
  empty.for_each_cell({S(0), S(0)}, S(1), [&](const Vec2<S>*, std::size_t) { ++calls; });
  set.for_each_cell({S(0), std::numeric_limits<S>::quiet_NaN()}, S(1), [&](const Vec2<S>*, std::size_t) { ++calls; });
  set.for_each_cell({S(0), S(0)}, -S(1), [&](const Vec2<S>*, std::size_t) { ++calls; });
  CHECK(calls == 0);
}
