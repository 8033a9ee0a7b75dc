// SPDX-License-Identifier: MIT
// Issue 14.1: Pbr projects the virtual drive's point P onto the offset path
// P'(s) = p(s) + R(theta(s)) q exactly. Checked against a brute-force
// minimisation of |P - P'(s)| that uses only the path's at(s), on seeded
// states around arcs and a lemniscate: the foot agrees to 1e-9 m and the
// commanded yaw rate of eq. 4.57 to 1e-6 rad/s. (Before: at most four
// Gauss-Newton steps on the curve's tangent, errors up to 0.15 rad/s.)
#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "pathctl/pathctl.hpp"

#include "test_support.hpp"

using namespace pathctl;

namespace {

Vec2<double> offset_point(const Polyline<double>& path, double s, const Vec2<double>& q) {
  const PathPoint<double> p = path.at(s);
  const double c = std::cos(p.theta), sn = std::sin(p.theta);
  return {p.x + c * q.x - sn * q.y, p.y + sn * q.x + c * q.y};
}

// dP'/ds on segment i at s, from the definition: the chord direction plus
// the rotation of q at the segment's heading rate.
Vec2<double> offset_tangent(const Polyline<double>& path, Index i, double s, const Vec2<double>& q) {
  const PathPoint<double> a = path.vertex(i), b = path.vertex(i + 1);
  const double len = b.s - a.s, dth = angle_diff(b.theta, a.theta) / len;
  const double th = path.at(s, i).theta;
  const Vec2<double> rq{std::cos(th) * q.x - std::sin(th) * q.y, std::sin(th) * q.x + std::cos(th) * q.y};
  return Vec2<double>{(b.x - a.x) / len - rq.y * dth, (b.y - a.y) / len + rq.x * dth};
}

// Local minimiser of |P - P'(s)| near s0: a 0.1 mm grid over s0 +- 1 m,
// then bisection on the sign change of (P - P'(s)) . dP'/ds (central
// differences inside a segment), which also finds a minimum at a vertex
// (where that product jumps through zero).
double brute_force_foot(const Polyline<double>& path, const Vec2<double>& P, const Vec2<double>& q, double s0) {
  auto dist = [&](double s) { return (P - offset_point(path, s, q)).squared_norm(); };
  auto slope = [&](double s) {  // -D'(s) / 2
    return (P - offset_point(path, s, q)).dot(offset_tangent(path, path.at(s).segment, s, q));
  };
  const double lo = std::max(0.0, s0 - 1.0), hi = std::min(path.length(), s0 + 1.0);
  double best = lo, best_d = dist(lo);
  for (double s = lo; s <= hi; s += 1e-4) {
    const double d = dist(s);
    if (d < best_d) {
      best_d = d;
      best = s;
    }
  }
  double a = std::max(lo, best - 2e-4), b = std::min(hi, best + 2e-4);
  if (!(slope(a) > 0.0 && slope(b) < 0.0)) return best;  // a path end
  for (int k = 0; k < 200 && b - a > 1e-14; ++k) {
    const double m = 0.5 * (a + b);
    if (slope(m) > 0.0) a = m; else b = m;
  }
  return 0.5 * (a + b);
}

// Two offset feet are the same bit for bit.
template <class S>
void require_same_foot(const detail::OffsetFoot<S>& f, const detail::OffsetFoot<S>& g) {
  REQUIRE(f.segment == g.segment);
  REQUIRE(f.s == g.s);
  REQUIRE(f.point.x == g.point.x);
  REQUIRE(f.point.y == g.point.y);
  REQUIRE(f.tangent.x == g.tangent.x);
  REQUIRE(f.tangent.y == g.tangent.y);
}

struct Case {
  Polyline<double> path;
  double s, lateral, heading;
};

}  // namespace

TEST_CASE("Pbr: the foot point on the offset path and w are exact (brute force)", "[pbr][issue14]") {
  const SkidSteer<double> m = pathctl_test::robot_with<SkidSteer<double>>(IcrParams<double>::grass());
  Pbr<SkidSteer<double>>::Params p;
  const Pbr<SkidSteer<double>> law(m, p);
  pathctl_test::Rng rng(1401);
  const auto arc = shapes::arc<double>(2.0, 3.0).value();
  const auto tight = shapes::arc<double>(1.2, -2.5).value();
  const auto lem = shapes::lemniscate<double>(30.0, 1).value();
  int checked = 0;
  double worst_s = 0, worst_w = 0;
  for (int k = 0; k < pathctl_test::count(300); ++k) {
    const Polyline<double>& path = k % 3 == 0 ? arc : (k % 3 == 1 ? tight : lem);
    // The reported case first: 0.77 m inside the 2 m arc.
    const double s = k == 0 ? 1.5 : rng.uniform(0.5, path.length() - 1.5);
    const double lat = k == 0 ? 0.77 : rng.uniform(-0.5, 0.5);
    const double dth = k == 0 ? 0.0 : rng.uniform(-0.6, 0.6);
    const PathPoint<double> on = path.at(s);
    Observation<double> o;
    o.pose = {on.x - std::sin(on.theta) * lat, on.y + std::cos(on.theta) * lat, wrap_angle(on.theta + dth)};
    o.dt = 0.02;
    Pbr<SkidSteer<double>>::State st;
    const auto out = law(o, path, st);
    REQUIRE(is_operational(out.status));
    const IcrParams<double> icr = law.estimate(st);
    const Vec2<double> q{icr.x_icr, (icr.y_icr_l + icr.y_icr_r) / 2.0};
    const Vec2<double> P = to_world(o.pose, q);
    const double s_ref = brute_force_foot(path, P, q, st.s_offset);
    // The law of eq. 4.57 at the brute-force foot; at a vertex (a kink of
    // the offset path) the tangent is the mean of the two unit tangents.
    const Index seg = path.at(s_ref).segment;
    Vec2<double> t = offset_tangent(path, seg, s_ref, q);
    for (Index j : {seg, seg + 1}) {
      if (j > 0 && j + 1 < path.size() && std::abs(path.vertex(j).s - s_ref) < 1e-9) {
        const Vec2<double> t0 = offset_tangent(path, j - 1, path.vertex(j).s, q);
        const Vec2<double> t1 = offset_tangent(path, j, path.vertex(j).s, q);
        t = t0 * (1.0 / t0.norm()) + t1 * (1.0 / t1.norm());
      }
    }
    const Vec2<double> r = P - offset_point(path, s_ref, q);
    const Vec2<double> tn = t * (1.0 / t.norm());
    const double d = tn.cross(r);
    const double th_e = angle_diff(o.pose.theta, std::atan2(t.y, t.x));
    const double v = out.diag.v - q.y * out.diag.omega;  // v_P from v_x = v_P + q_y w
    const double w_ref = clamp(-p.k1 * v * d * sinc(th_e) - p.k2 * std::abs(v) * th_e, -p.max_omega, p.max_omega);
    INFO("case " << k << " s " << s << " lateral " << lat << " foot " << st.s_offset << " ref " << s_ref);
    CHECK(std::abs(st.s_offset - s_ref) < 1e-9);
    CHECK(std::abs(out.diag.omega - w_ref) < 1e-6);
    worst_s = std::max(worst_s, std::abs(st.s_offset - s_ref));
    worst_w = std::max(worst_w, std::abs(out.diag.omega - w_ref));
    ++checked;
  }
  INFO("worst foot error " << worst_s << " m, worst w error " << worst_w << " rad/s over " << checked);
  CHECK(checked > 0);
}

TEMPLATE_TEST_CASE("Pbr: offset_min_on_segment's D is that of an evaluation at its tau", "[pbr][property]", float, double) {
  // The minimiser keeps its end evaluations and reports D at the tau it
  // returns; offset_foot uses that D instead of evaluating again, so it
  // must be the evaluation's value exactly, at both ends and inside.
  using S = TestType;
  pathctl_test::Rng rng(1403);
  int ends = 0, inside = 0;
  for (int k = 0; k < 20000; ++k) {
    PathPoint<S> a, b;
    a.x = rng.uniform<S>(S(-5), S(5));
    a.y = rng.uniform<S>(S(-5), S(5));
    a.theta = rng.uniform<S>(S(-3), S(3));
    const S len = rng.uniform<S>(S(0.01), S(1));
    b.x = a.x + len * std::cos(a.theta);
    b.y = a.y + len * std::sin(a.theta);
    b.theta = a.theta + rng.uniform<S>(S(-0.3), S(0.3));
    const S dth = angle_diff(b.theta, a.theta);
    const Vec2<S> q{rng.uniform<S>(S(-0.5), S(0.5)), rng.uniform<S>(S(-0.5), S(0.5))};
    const Vec2<S> P{a.x + rng.uniform<S>(S(-2), S(2)), a.y + rng.uniform<S>(S(-2), S(2))};
    int side = 0;
    S d2 = S(-1);
    const S tau = detail::offset_min_on_segment(a, b, dth, q, P, side, d2);
    REQUIRE(d2 == (P - detail::offset_eval(a, b, dth, q, P, tau).off).squared_norm());
    (side != 0 ? ends : inside) += 1;
  }
  REQUIRE(ends > 1000);
  REQUIRE(inside > 1000);
}

// offset_foot without its pruning: the walk, then every segment of the
// scan's range solved (the slow reference of the pruned scan).
template <class S>
detail::OffsetFoot<S> offset_foot_unpruned(const Polyline<S>& path, const Vec2<S>& P, const Vec2<S>& q, S s_start,
                                           Index max_segments) {
  detail::VertexOffsets<S> wv;
  detail::OffsetCandidate<S> best = detail::offset_walk(path, P, q, s_start, Polyline<S>::npos, max_segments, wv);
  const Index walk_i = best.segment, nseg = path.size() - 1;
  Index lo = 0, hi = 0;
  detail::offset_scan_range(path, best, q, max_segments, lo, hi);
  for (Index j = lo; j <= hi; ++j) {
    if (j == walk_i) continue;
    int side = 0;
    const detail::OffsetCandidate<S> c = detail::offset_solve(path, j, P, q, wv, side);
    if (c.d2 < best.d2) {
      best = c;
      best.at_vertex = side != 0 && ((side < 0 && j > 0) || (side > 0 && j + 1 < nseg));
    }
  }
  return detail::offset_foot_at(path, P, best);
}

TEMPLATE_TEST_CASE("Pbr: the offset foot's pruned scan gives the answer of solving every segment", "[pbr][property]", float, double) {
  // offset_foot skips a scanned segment only when a lower bound proves it
  // cannot win (the rotated-offset bound from the vertices and from the
  // chord, the chord bound); offset_foot_unpruned solves every segment of
  // the scan. The two must agree exactly: on a lemniscate, a tight arc,
  // arcs, zigzags with sharp corners and a hairpin, and on samples whose headings
  // are not the chords' (random, with jumps of up to pi at vertices), for
  // offsets |q| up to 0.8 m and points up to 1.5 m off the path.
  using S = TestType;
  pathctl_test::Rng rng(1404);
  std::vector<Polyline<S>> paths;
  paths.push_back(shapes::lemniscate<S>(S(22.15), 1).value());
  paths.push_back(shapes::arc<S>(S(1.2), S(-2.5)).value());
  paths.push_back(shapes::arc<S>(S(0.5), S(5.0)).value());
  {
    std::vector<Vec2<S>> zig;
    for (int k = 0; k < 40; ++k) zig.push_back({S(0.3) * S(k), (k % 2 == 0 ? S(0) : S(0.25))});
    paths.push_back(Polyline<S>::create(zig).value());
    std::vector<Vec2<S>> hairpin;
    for (int k = 0; k <= 40; ++k) hairpin.push_back({S(0.05) * S(k), S(0)});
    for (int k = 40; k >= 0; --k) hairpin.push_back({S(0.05) * S(k), S(0.04)});
    paths.push_back(Polyline<S>::create(hairpin).value());
    std::vector<PathSample<S>> odd;
    for (int k = 0; k < 120; ++k) {
      PathSample<S> ps;
      ps.x = S(0.05) * S(k);
      ps.y = S(0.3) * std::sin(S(0.2) * S(k));
      ps.theta = rng.integer(0, 3) == 0 ? rng.uniform<S>(S(-3.1), S(3.1)) : rng.uniform<S>(S(-0.4), S(0.4));
      odd.push_back(ps);
    }
    paths.push_back(Polyline<S>::create_from_samples(odd).value());
  }
  int moved = 0, checked = 0;
  for (int k = 0; k < pathctl_test::count(20000); ++k) {
    const std::size_t which = static_cast<std::size_t>(k) % paths.size();
    const Polyline<S>& path = paths[which];
    const S s = rng.uniform<S>(S(0), path.length());
    const PathPoint<S> on = path.at(s);
    // A third of the points near the centre of curvature (inside a curve,
    // where the offset path has several local minima), the rest around it.
    const S inner = on.kappa != S(0) ? S(1) / on.kappa : S(1);
    const S lat = rng.integer(0, 2) == 0 ? inner * rng.uniform<S>(S(0.6), S(1.2))
                                          : rng.uniform<S>(S(-1.5), S(1.5)) * (rng.integer(0, 2) == 0 ? S(0.1) : S(1));
    const Vec2<S> P{on.x - std::sin(on.theta) * lat + rng.uniform<S>(S(-0.05), S(0.05)), on.y + std::cos(on.theta) * lat};
    const S qs = rng.integer(0, 3) == 0 ? S(0.8) : S(0.3);
    const Vec2<S> q{rng.uniform<S>(-qs, qs), rng.uniform<S>(-qs, qs)};
    const S s_start = clamp(s + rng.uniform<S>(S(-0.3), S(0.3)), S(0), path.length());
    const auto f = detail::offset_foot(path, P, q, s_start, Polyline<S>::npos, Index(4096));
    const auto g = offset_foot_unpruned(path, P, q, s_start, Index(4096));
    INFO("case " << k << " path " << which << " s " << s << " lat " << lat << " q " << q.x << " " << q.y);
    require_same_foot(f, g);
    moved += std::abs(f.s - s_start) > S(0.05) ? 1 : 0;
    ++checked;
  }
  CHECK(moved > checked / 10);
}

