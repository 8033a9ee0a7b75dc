// SPDX-License-Identifier: MIT
// pathctl - the offset path of PBR (thesis section 4.8, eq. 4.58): the
// exact foot of a point on P'(s) = p(s) + R(theta(s)) q, the path shifted
// by a vector q in its own frame.
//
// With p(s) and the heading theta(s) exactly as the path interpolates them
// (linear in each segment), D(tau) = |P - P'(tau)|^2 is minimised on each
// segment by a safeguarded Newton iteration on D'(tau) = 0 with its exact
// derivatives, and the search walks from segment to segment from a warm
// start to the local minimum of D(s), to 1e-12 in tau.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "pathctl/core/angles.hpp"
#include "pathctl/core/scalar.hpp"
#include "pathctl/core/types.hpp"
#include "pathctl/path/polyline.hpp"

namespace pathctl {
namespace detail {

/// The exact foot point of a point on the offset path of a path.
template <class S>
struct OffsetFoot {
  S s{0};              ///< arc length of the foot on the path [m]
  Index segment{0};    ///< segment holding it
  Vec2<S> point{};     ///< P'(s) [m]
  Vec2<S> tangent{};   ///< dP'/ds at the foot (not normalised)
  S theta{0};          ///< path heading at s [rad]
  S kappa{0};          ///< path curvature at s [1/m]
};

/// R q for the rotation with cosine c and sine sn [m].
template <class S>
inline Vec2<S> rotated_by(S c, S sn, const Vec2<S>& q) noexcept {
  return {c * q.x - sn * q.y, sn * q.x + c * q.y};
}

/// R(th) q: the offset vector at path heading th [rad] (q in the path's frame) [m].
template <class S>
inline Vec2<S> rotated_offset(S th, const Vec2<S>& q) noexcept {
  return rotated_by(std::cos(th), std::sin(th), q);
}

/// The path heading on a segment at fraction tau [rad]: a.theta + tau dth
/// inside and at tau = 0, b.theta at tau = 1 (the vertex's own heading, so
/// that the two segments meeting at a vertex give the same offset point
/// there bit for bit, and one R(theta) q serves both).
template <class S>
inline S offset_heading(const PathPoint<S>& a, const PathPoint<S>& b, S dth, S tau) noexcept {
  return tau == S(1) ? b.theta : a.theta + tau * dth;
}

/// On segment i (vertices a, b; heading offset_heading(a, b, dth, tau)),
/// the offset point P'(tau) = a + tau (b - a) + R(theta(tau)) q, its
/// derivative in tau and g = D'(tau) / 2, gp = D''(tau) / 2 for
/// D = |P - P'|^2.
template <class S>
struct OffsetEval {
  Vec2<S> off, der;
  S g, gp;
};
/// offset_eval with w = R(theta(tau)) q given (a vertex's, computed once
/// for both of its segments) [m].
template <class S>
inline OffsetEval<S> offset_eval_with(const PathPoint<S>& a, const PathPoint<S>& b, S dth, const Vec2<S>& w,
                                      const Vec2<S>& P, S tau) noexcept {
  const Vec2<S> jw{-w.y, w.x};  // d/dtheta of R(theta) q
  const Vec2<S> d{b.x - a.x, b.y - a.y};
  OffsetEval<S> e;
  e.off = Vec2<S>{a.x + tau * d.x + w.x, a.y + tau * d.y + w.y};
  e.der = d + jw * dth;
  const Vec2<S> r = P - e.off;
  e.g = -r.dot(e.der);
  e.gp = e.der.squared_norm() + dth * dth * r.dot(w);
  return e;
}
/// The offset point of segment (a, b) at fraction tau and D's derivatives there.
template <class S>
inline OffsetEval<S> offset_eval(const PathPoint<S>& a, const PathPoint<S>& b, S dth, const Vec2<S>& q,
                                 const Vec2<S>& P, S tau) noexcept {
  return offset_eval_with(a, b, dth, rotated_offset(offset_heading(a, b, dth, tau), q), P, tau);
}

/// Minimiser of D on [0, 1] of segment i: tau and the side it lies on
/// (-1 at tau = 0 with D increasing, +1 at tau = 1 with D decreasing, 0
/// inside). Safeguarded Newton on g = 0 within a sign bracket, to 1e-12;
/// w0, w1 are R(theta) q at the vertices (rotated_offset of a.theta and
/// b.theta) [m]. `d2` receives D at the returned tau (the value of
/// (P - offset_eval(..., tau).off).squared_norm(); every evaluation is
/// kept, so the ends and the last Newton iterate cost no evaluation more)
/// and `w` R(theta) q there [m].
template <class S>
inline S offset_min_on_segment(const PathPoint<S>& a, const PathPoint<S>& b, S dth, const Vec2<S>& q,
                               const Vec2<S>& w0, const Vec2<S>& w1, const Vec2<S>& P, int& side, S& d2,
                               Vec2<S>& w) noexcept {
  const OffsetEval<S> e0 = offset_eval_with(a, b, dth, w0, P, S(0));
  const OffsetEval<S> e1 = offset_eval_with(a, b, dth, w1, P, S(1));
  const S g0 = e0.g, g1 = e1.g;
  if (g0 >= S(0) && g1 >= S(0)) {
    side = -1;
    d2 = (P - e0.off).squared_norm();
    w = w0;
    return S(0);
  }
  if (g0 <= S(0) && g1 <= S(0)) {
    side = 1;
    d2 = (P - e1.off).squared_norm();
    w = w1;
    return S(1);
  }
  side = 0;
  if (!(g0 < S(0) && g1 > S(0))) {
    // g decreasing through zero: a maximum inside; the minimum is at an end.
    const S d0 = (P - e0.off).squared_norm();
    const S d1 = (P - e1.off).squared_norm();
    side = d0 <= d1 ? -1 : 1;
    d2 = d0 <= d1 ? d0 : d1;
    w = d0 <= d1 ? w0 : w1;
    return d0 <= d1 ? S(0) : S(1);
  }
  S lo = S(0), hi = S(1);
  S tau = g0 / (g0 - g1);
  for (int it = 0; it < 60; ++it) {
    w = rotated_offset(offset_heading(a, b, dth, tau), q);
    const OffsetEval<S> e = offset_eval_with(a, b, dth, w, P, tau);
    if (e.g < S(0)) lo = tau; else hi = tau;
    S next = e.gp > S(0) ? tau - e.g / e.gp : S(0.5) * (lo + hi);
    if (!(next > lo && next < hi)) next = S(0.5) * (lo + hi);  // keep the bracket
    // Converged: the Newton step is the error of tau to first order, and
    // is below 1e-12, so tau (evaluated) is the answer; a bracket narrower
    // than 1e-12 holds both.
    if (std::abs(next - tau) < S(1e-12) || hi - lo < S(1e-12)) {
      d2 = (P - e.off).squared_norm();
      return tau;
    }
    tau = next;
  }
  w = rotated_offset(offset_heading(a, b, dth, tau), q);
  d2 = (P - offset_eval_with(a, b, dth, w, P, tau).off).squared_norm();
  return tau;
}

/// offset_min_on_segment with the vertices' R(theta) q computed here.
template <class S>
inline S offset_min_on_segment(const PathPoint<S>& a, const PathPoint<S>& b, S dth, const Vec2<S>& q,
                               const Vec2<S>& P, int& side, S& d2) noexcept {
  Vec2<S> w;
  return offset_min_on_segment(a, b, dth, q, rotated_offset(a.theta, q), rotated_offset(b.theta, q), P, side, d2, w);
}

/// R(v.theta) q at the vertices one offset_foot reads, each computed once
/// (a small direct-mapped table by vertex index: the walk and the scan read
/// runs of neighbouring vertices, each vertex shared by two segments).
template <class S>
class VertexOffsets {
 public:
  /// R(v.theta) q for vertex k (v = path.vertex(k)) [m].
  const Vec2<S>& at(Index k, const PathPoint<S>& v, const Vec2<S>& q) noexcept {
    const std::size_t slot = static_cast<std::size_t>(k) % kSlots;
    if (key_[slot] != k) {
      key_[slot] = k;
      w_[slot] = rotated_offset(v.theta, q);
    }
    return w_[slot];
  }

 private:
  static constexpr std::size_t kSlots = 8;
  static constexpr Index kEmpty = std::numeric_limits<Index>::max();  // no vertex has this index
  Index key_[kSlots]{kEmpty, kEmpty, kEmpty, kEmpty, kEmpty, kEmpty, kEmpty, kEmpty};
  Vec2<S> w_[kSlots]{};
};

/// A candidate foot of offset_foot: segment, fraction, D there and R(theta) q there.
template <class S>
struct OffsetCandidate {
  Index segment{0};      ///< segment of the path
  S tau{0};              ///< fraction along it
  S d2{0};               ///< D = |P - P'(tau)|^2 [m^2]
  Vec2<S> w{};           ///< R(theta(tau)) q [m]
  bool at_vertex{false}; ///< the foot is the vertex between two segments (the offset path's kink)
};

/// The minimiser of D on segment j of `path` (offset_min_on_segment with
/// the vertices' R(theta) q from `wv`); `side` as there.
template <class S, class Path>
inline OffsetCandidate<S> offset_solve(const Path& path, Index j, const Vec2<S>& P, const Vec2<S>& q,
                                       VertexOffsets<S>& wv, int& side) noexcept {
  const PathPoint<S> va = path.vertex(j), vb = path.vertex(j + 1);
  OffsetCandidate<S> c;
  c.segment = j;
  c.tau = offset_min_on_segment(va, vb, angle_diff(vb.theta, va.theta), q, wv.at(j, va, q), wv.at(j + 1, vb, q), P,
                                side, c.d2, c.w);
  return c;
}

/// The first step of offset_foot: from the segment at arc length `s_start`
/// walk segment by segment (at most `max_segments`) down D to its local
/// minimum: inside a segment, at a path end, or at the vertex between two
/// walks (the walk turned back).
template <class S, class Path>
inline OffsetCandidate<S> offset_walk(const Path& path, const Vec2<S>& P, const Vec2<S>& q, S s_start, Index hint,
                                      Index max_segments, VertexOffsets<S>& wv) noexcept {
  const Index nseg = path.size() - 1;
  Index i = std::min(path.at(clamp(s_start, S(0), path.length()), hint).segment, nseg - 1);
  int last_dir = 0;
  OffsetCandidate<S> c;
  for (Index walked = 0; walked < max_segments; ++walked) {
    int side = 0;
    c = offset_solve(path, i, P, q, wv, side);
    if (side < 0 && i > 0 && last_dir <= 0) {
      --i;  // the minimum lies before this segment
      last_dir = -1;
      continue;
    }
    if (side > 0 && i + 1 < nseg && last_dir >= 0) {
      ++i;  // ... or after it
      last_dir = 1;
      continue;
    }
    c.at_vertex = (side < 0 && last_dir > 0) || (side > 0 && last_dir < 0);
    return c;
  }
  // The walk ran out of segments: the last segment's minimiser, with its
  // R(theta) q and D evaluated there.
  const PathPoint<S> a = path.vertex(i), b = path.vertex(i + 1);
  const S dth = angle_diff(b.theta, a.theta);
  c.segment = i;
  c.w = rotated_offset(offset_heading(a, b, dth, c.tau), q);
  c.d2 = (P - offset_eval_with(a, b, dth, c.w, P, c.tau).off).squared_norm();
  c.at_vertex = false;
  return c;
}

/// The segments [lo, hi] that offset_scan considers around the walk's foot:
/// those within pi (d + |q|) of arc length of it (d = sqrt(D); a closer
/// point on the same pass of the path lies within 2 (d + |q|) in space), at
/// most `max_segments` each way.
template <class S, class Path>
inline void offset_scan_range(const Path& path, const OffsetCandidate<S>& walk, const Vec2<S>& q, Index max_segments,
                              Index& lo, Index& hi) noexcept {
  const Index nseg = path.size() - 1;
  const Index i = walk.segment;
  const PathPoint<S> a = path.vertex(i), b = path.vertex(i + 1);
  const S reach = pi<S>() * (q.norm() + std::sqrt(walk.d2)) + S(1e-9);
  const S s0 = a.s + walk.tau * (b.s - a.s);
  lo = hi = i;
  while (lo > 0 && path.vertex(lo).s > s0 - reach && i - lo < max_segments) --lo;
  while (hi + 1 < nseg && path.vertex(hi + 1).s < s0 + reach && hi - i < max_segments) ++hi;
}

/// The second step of offset_foot: a polyline's offset has several local
/// minima where the point is inside a curve, so every segment of
/// offset_scan_range other than the walk's is solved too, and the nearest
/// wins (ties: the walk's, then the lower segment).
///
/// A segment is skipped only when a lower bound of its distance proves that
/// it cannot win (tests/control/test_pbr_exact.cpp checks the answer
/// against solving every segment): with w_ref = R(th_ref) q at the walk's
/// foot (heading th_ref), |P - P'(tau)| >= |(P - w_ref) - p(tau)| -
/// |R(theta(tau)) q - w_ref|, and |R(a) q - R(b) q| = 2 |q| |sin((a - b) /
/// 2)| <= |q| min(|a - b|, 2); theta(tau) - th_ref is linear in tau on a
/// segment, so its largest |.| is at an end. That bound is taken first from
/// the segment's vertices, then from its chord; last, |P - P'| >= dist(P,
/// chord) - |q|. Each must exceed sqrt(best) by the rounding of the
/// coordinates and of the solver's D.
template <class S, class Path>
inline OffsetCandidate<S> offset_scan(const Path& path, const Vec2<S>& P, const Vec2<S>& q, OffsetCandidate<S> best,
                                      Index max_segments, VertexOffsets<S>& wv) noexcept {
  const Index nseg = path.size() - 1;
  const Index walk_i = best.segment;
  Index lo = 0, hi = 0;
  offset_scan_range(path, best, q, max_segments, lo, hi);
  const PathPoint<S> a0 = path.vertex(walk_i), b0 = path.vertex(walk_i + 1);
  const S th_ref = offset_heading(a0, b0, angle_diff(b0.theta, a0.theta), best.tau);  // the walk's foot heading [rad]
  const S qn = q.norm();
  const Vec2<S> P_ref = P - best.w;
  S d_best = std::sqrt(best.d2);
  const S tol = S(64) * std::numeric_limits<S>::epsilon() *
                (std::abs(P.x) + std::abs(P.y) + S(4) * qn + S(2) * d_best + S(1));
  S bound = d_best + tol;  // a segment farther than this cannot win [m]
  // Rounding of an arc-length difference against its chord [m].
  const S tol_s = S(16) * std::numeric_limits<S>::epsilon() * (path.length() + S(1));
  // The slack's cap: a segment farther than this from P_ref is skipped
  // without its headings [m].
  const S cap = S(2) * qn;
  // Carried along the scan for vertex a of segment j: its position, arc
  // length and heading, |P_ref - a|^2 and |angle_diff(theta, th_ref)| (-1
  // until needed).
  PathPoint<S> a = path.vertex(lo);
  S ea2 = sq(P_ref.x - a.x) + sq(P_ref.y - a.y);
  S au = S(-1);
  for (Index j = lo; j <= hi; ++j) {
    const PathPoint<S> b = path.vertex(j + 1);
    const S eb2 = sq(P_ref.x - b.x) + sq(P_ref.y - b.y);
    // Every point of the chord is within |ab| / 2 <= (b.s - a.s) / 2 + tol_s of an end.
    const S half = S(0.5) * (b.s - a.s) + tol_s;
    const bool far_anyway = std::min(ea2, eb2) > sq(bound + cap + half);
    const S bu = far_anyway ? S(-1) : std::abs(angle_diff(b.theta, th_ref));
    if (!far_anyway && au < S(0)) au = std::abs(angle_diff(a.theta, th_ref));
    if (j != walk_i && !far_anyway) {
      const S du = angle_diff(b.theta, a.theta);
      // With |du| < 1 the wrapped end differences bound the unwrapped
      // ones wherever the slack is below its cap of 2.
      const S slack = qn * (std::abs(du) < S(1) ? std::min(std::max(au, bu), S(2)) : S(2));
      const S far = bound + slack;
      bool skip = std::min(ea2, eb2) > sq(far + half);
      if (!skip) {
        const Vec2<S> ab{b.x - a.x, b.y - a.y};
        const S inv_ab2 = S(1) / std::max(ab.squared_norm(), tiny<S>());
        const Vec2<S> ar{P_ref.x - a.x, P_ref.y - a.y};
        skip = (ar - ab * clamp(ar.dot(ab) * inv_ab2, S(0), S(1))).squared_norm() > sq(far);
        if (!skip) {
          const Vec2<S> ap{P.x - a.x, P.y - a.y};
          const S chord = (ap - ab * clamp(ap.dot(ab) * inv_ab2, S(0), S(1))).norm();
          skip = chord - qn > S(0) && sq(chord - qn) >= best.d2;
        }
      }
      if (!skip) {
        int side = 0;
        const OffsetCandidate<S> c = offset_solve(path, j, P, q, wv, side);
        if (c.d2 < best.d2) {
          best = c;
          // A minimum at a segment end is a vertex foot when the neighbour
          // agrees (its own minimum is at the shared vertex).
          best.at_vertex = side != 0 && ((side < 0 && j > 0) || (side > 0 && j + 1 < nseg));
          d_best = std::sqrt(best.d2);
          bound = d_best + tol;
        }
      }
    }
    a = b;
    ea2 = eb2;
    au = bu;
  }
  return best;
}

/// The foot of offset_foot from its candidate: the offset point, the
/// tangent (at a vertex foot the mean of the two one-sided unit tangents,
/// the neighbour being i - 1 when tau < 1/2, else i + 1), heading and
/// curvature.
template <class S, class Path>
inline OffsetFoot<S> offset_foot_at(const Path& path, const Vec2<S>& P, const OffsetCandidate<S>& c) noexcept {
  const Index i = c.segment;
  const PathPoint<S> a = path.vertex(i), b = path.vertex(i + 1);
  const S dth = angle_diff(b.theta, a.theta);
  OffsetEval<S> e = offset_eval_with(a, b, dth, c.w, P, c.tau);
  if (c.at_vertex) {
    // The vertex's R(theta) q is the foot's.
    const Index j = c.tau < S(0.5) ? i - 1 : i + 1;
    const PathPoint<S> v0 = path.vertex(j), v1 = path.vertex(j + 1);
    const OffsetEval<S> n =
        offset_eval_with(v0, v1, angle_diff(v1.theta, v0.theta), c.w, P, c.tau < S(0.5) ? S(1) : S(0));
    const S la = e.der.norm(), ln = n.der.norm();
    if (la > tiny<S>() && ln > tiny<S>()) e.der = e.der * (S(1) / la) + n.der * (S(1) / ln);
  }
  OffsetFoot<S> f;
  f.s = a.s + c.tau * (b.s - a.s);
  f.segment = i;
  f.point = e.off;
  f.tangent = e.der;
  f.theta = wrap_angle(offset_heading(a, b, dth, c.tau));
  f.kappa = a.kappa + c.tau * (b.kappa - a.kappa);
  return f;
}

/// The foot of P on the offset path P'(s) = p(s) + R(theta(s)) q: the
/// nearest point of the offset path on the pass of the path that holds the
/// local minimum of |P - P'(s)| reached by walking segments from arc length
/// `s_start` (at most `max_segments` segments): offset_walk, then
/// offset_scan, then offset_foot_at.
template <class S, class Path>
inline OffsetFoot<S> offset_foot(const Path& path, const Vec2<S>& P, const Vec2<S>& q, S s_start, Index hint,
                                 Index max_segments) noexcept {
  VertexOffsets<S> wv;
  const OffsetCandidate<S> walk = offset_walk(path, P, q, s_start, hint, max_segments, wv);
  return offset_foot_at(path, P, offset_scan(path, P, q, walk, max_segments, wv));
}

}  // namespace detail
}  // namespace pathctl
