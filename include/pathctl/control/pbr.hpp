// SPDX-License-Identifier: MIT
// pathctl - Pbr: path following of skid-steered vehicles by Pentzer,
// Brennan and Reichard (2014) (thesis section 4.8, eqs. 4.55-4.58): a
// unicycle law (de Wit et al. 1993) applied to a virtual differential drive
// whose wheels are the ICRs estimated online by an EKF (IcrEkf, eq. 4.56).
//
// Virtual differential drive. A body point with x = x_icr has no lateral
// velocity (v_y = -x_icr w, eq. 4.1), so the point
//   P = Q + R(theta) q,  q = (x_icr, (y_icr_l + y_icr_r) / 2)
// between the two tread ICRs moves like a unicycle with forward speed
// v_P = v_x - q_y w. Eq. 4.58 prints q_y = (y_icr_l - y_icr_r) / 2, half the
// track; with symmetric ICRs (y_l = -y_r) the virtual drive is centred and
// that value would shift the path by half the track, so pathctl uses the
// midpoint, which is what the geometry of Figure 4.6 gives.
// The path is offset by the same vector in its own frame,
//   P'(s) = p(s) + q_x t(s) + q_y n(s),
// with p(s) and the heading of t(s) exactly as the path interpolates them
// (linear in each segment), and P is projected onto P' exactly: on each
// segment D(tau) = |P - P'(tau)|^2 is minimised by a safeguarded Newton
// iteration on D'(tau) = 0 with its exact derivatives, and the search walks
// from segment to segment from a warm start (the last foot point, or the
// robot's projection shifted by q_x) to the local minimum of D(s), to 1e-12
// in tau (detail::offset_foot). The offset is recomputed from
// the current estimate every step (the reference implementation appended the
// offset path each cycle but indexed it from the start, freezing q at its
// first estimate).
// Law (eq. 4.57): v_P = u(t) (the desired speed), and
//   w = -k1 v_P d sin(th_e) / th_e - k2 |v_P| th_e,
// with d the signed distance of P to P', th_e its heading error, and
// sin(th_e) / th_e evaluated by sinc (NaN at th_e = 0 in the reference code).
// Treads from the estimated ICR model without alphas (eq. 4.55).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "pathctl/core/contract.hpp"
#include "pathctl/estimate/icr_ekf.hpp"
#include "pathctl/model/skid_steer.hpp"
#include "pathctl/path/interface.hpp"
#include "pathctl/path/polyline.hpp"
#include "pathctl/speed/goal.hpp"
#include "pathctl/speed/hbz_speed.hpp"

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

/// The skip test of offset_foot's scan, `chord - qn > 0 && (chord - qn)^2
/// >= best` with chord = |v| (hypot), decided from the squares whenever
/// |v|^2 is clear of (qn + sqrt(best))^2 by a relative 32 eps (the
/// rounding of the squares, the root and the differences is below 20 eps),
/// so that std::hypot is only called within that band: the same answer.
template <class S>
inline bool chord_beyond(const Vec2<S>& v, S qn, S best, S R) noexcept {
  constexpr S eps = std::numeric_limits<S>::epsilon();
  const S R2 = R * R;
  if (R > S(0) && R2 >= std::numeric_limits<S>::min() / eps && R2 <= std::numeric_limits<S>::max() / S(4)) {
    const S c2 = v.squared_norm();
    if (c2 > R2 * (S(1) + S(32) * eps)) return true;
    if (c2 < R2 * (S(1) - S(32) * eps)) return false;
  }
  const S chord = v.norm();
  return chord - qn > S(0) && sq(chord - qn) >= best;
}
/// chord_beyond with R = qn + sqrt(best) computed here.
template <class S>
inline bool chord_beyond(const Vec2<S>& v, S qn, S best) noexcept {
  return chord_beyond(v, qn, best, qn + std::sqrt(best));
}

/// cos and sin of the vertex headings an offset_foot rotated by, kept
/// across steps (Pbr::State): the scan moves by less than a vertex a step,
/// so most of its headings are the previous step's. An entry serves only
/// the same heading bit for bit (value and sign), so its values are exactly
/// std::cos and std::sin of the heading whatever path it came from, and a
/// non-finite entry (a state set from outside) is recomputed. A direct-mapped
/// table by vertex index; a default entry holds heading 0 (cos 1, sin 0).
template <class S>
struct HeadingCache {
  /// One heading [rad] and its cosine and sine.
  struct Entry {
    S theta{0};  ///< heading [rad]
    S c{1};      ///< cos(theta)
    S s{0};      ///< sin(theta)
  };
  static constexpr std::size_t kSlots = 16;  ///< entries (vertex index mod kSlots)
  Entry entry[kSlots]{};                     ///< the entries

  /// cos and sin of `theta` [rad], the heading of vertex k: from the
  /// table when its entry holds this heading, else computed and stored.
  const Entry& of(Index k, S theta) noexcept {
    Entry& e = entry[static_cast<std::size_t>(k) % kSlots];
    if (!(e.theta == theta && std::signbit(e.theta) == std::signbit(theta) && std::isfinite(e.c) &&
          std::isfinite(e.s))) {
      e.theta = theta;
      e.c = std::cos(theta);
      e.s = std::sin(theta);
    }
    return e;
  }
};

/// R(theta) q at the vertices an offset_foot reads, each computed once (a
/// small direct-mapped table by vertex index: the walk and the scan read
/// runs of neighbouring vertices, each vertex shared by two segments); the
/// vertices' cos and sin from `headings` when given (kept across steps).
template <class S>
class VertexOffsets {
 public:
  /// A table for one offset_foot call, with the headings' cache (or none).
  explicit VertexOffsets(HeadingCache<S>* headings = nullptr) noexcept : headings_(headings) {}
  /// R(v.theta) q for vertex k (v = path.vertex(k)) [m].
  const Vec2<S>& at(Index k, const PathPoint<S>& v, const Vec2<S>& q) noexcept {
    const std::size_t slot = static_cast<std::size_t>(k) % kSlots;
    if (key_[slot] != k) {
      key_[slot] = k;
      if (headings_ != nullptr) {
        const typename HeadingCache<S>::Entry& e = headings_->of(k, v.theta);
        w_[slot] = rotated_by(e.c, e.s, q);
      } else {
        w_[slot] = rotated_offset(v.theta, q);
      }
    }
    return w_[slot];
  }

 private:
  HeadingCache<S>* headings_;
  static constexpr std::size_t kSlots = 8;
  static constexpr Index kEmpty = std::numeric_limits<Index>::max();  // no vertex has this index
  Index key_[kSlots]{kEmpty, kEmpty, kEmpty, kEmpty, kEmpty, kEmpty, kEmpty, kEmpty};
  Vec2<S> w_[kSlots]{};
};

/// The foot of P on the offset path P'(s) = p(s) + R(theta(s)) q: the
/// nearest point of the offset path on the pass of the path that holds the
/// local minimum of |P - P'(s)| reached by walking segments from arc length
/// `s_start` (at most `max_segments` segments). Every segment within
/// pi (d + |q|) of arc length of that minimum (d its distance; a closer
/// point on the same pass lies within 2 (d + |q|) in space) is then solved
/// exactly too, and the nearest wins: a polyline's offset has several
/// local minima where the point is inside a curve.
///
/// The scan skips a segment only when a lower bound of its distance proves
/// that it cannot win: the distance of P - R(th_f) q from its chord (th_f
/// the walk's foot heading) less |q| times the segment's largest heading
/// difference from th_f, first from its vertices, then from the chord
/// itself; or the distance of P from the chord less |q|. `prune` (default
/// true) false solves every segment of the scan, for tests: the same
/// answer. R(theta) q is computed once per vertex (VertexOffsets), from
/// the cos and sin in `headings` when given (the same answer bit for bit).
template <class S, class Path>
inline OffsetFoot<S> offset_foot(const Path& path, const Vec2<S>& P, const Vec2<S>& q, S s_start, Index hint,
                                 Index max_segments, bool prune = true,
                                 HeadingCache<S>* headings = nullptr) noexcept {
  const Index nseg = path.size() - 1;
  Index i = path.at(clamp(s_start, S(0), path.length()), hint).segment;
  if (i >= nseg) i = nseg - 1;
  VertexOffsets<S> wv(headings);  // R(theta) q at each vertex read, once
  // The minimiser on segment j (vertices va, vb): tau, its side, D and
  // R(theta) q there.
  auto solve = [&](Index j, const PathPoint<S>& va, const PathPoint<S>& vb, int& side, S& d2, Vec2<S>& w) {
    const Vec2<S> w0 = wv.at(j, va, q);
    const Vec2<S> w1 = wv.at(j + 1, vb, q);
    return offset_min_on_segment(va, vb, angle_diff(vb.theta, va.theta), q, w0, w1, P, side, d2, w);
  };
  int last_dir = 0;
  bool at_vertex = false;  // the walk turned back: the foot is the vertex between two segments
  S tau = S(0);
  S walk_d2 = S(0);
  Vec2<S> w_foot{};  // R(theta) q at the foot
  bool walk_d2_of_i = false;  // walk_d2 and w_foot are those of tau on segment i (the walk ended on it)
  for (Index walked = 0; walked < max_segments; ++walked) {
    const PathPoint<S> a = path.vertex(i), b = path.vertex(i + 1);
    int side = 0;
    tau = solve(i, a, b, side, walk_d2, w_foot);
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
    at_vertex = (side < 0 && last_dir > 0) || (side > 0 && last_dir < 0);
    walk_d2_of_i = true;
    break;  // inside this segment, at a path end, or at the vertex between two walks
  }
  {
    // The other local minima near this one.
    const PathPoint<S> a0 = path.vertex(i), b0 = path.vertex(i + 1);
    const S dth0 = angle_diff(b0.theta, a0.theta);
    const S th_ref = offset_heading(a0, b0, dth0, tau);  // the walk's foot heading [rad]
    if (!walk_d2_of_i) {
      // The walk ran out of segments: the last segment's minimiser.
      w_foot = rotated_offset(th_ref, q);
      walk_d2 = (P - offset_eval_with(a0, b0, dth0, w_foot, P, tau).off).squared_norm();
    }
    S best = walk_d2;
    S d_best = std::sqrt(best);
    const S qn = q.norm();
    S R = qn + d_best;  // chord_beyond's bound for the current best [m]
    const S reach = pi<S>() * R + S(1e-9);
    // The rotated-offset bound: with w_ref = R(th_ref) q at the walk's
    // foot, |P - P'(tau)| >= |(P - w_ref) - p(tau)| - |R(theta(tau)) q -
    // w_ref|, and |R(a) q - R(b) q| = 2 |q| |sin((a - b) / 2)| <= |q|
    // min(|a - b|, 2); theta(tau) - th_ref is linear in tau on a segment,
    // so its largest |.| is at an end. A segment is skipped when that bound
    // exceeds sqrt(best) by tol (the rounding of the coordinates and of
    // the solver's D), so no skipped segment could have won.
    const Vec2<S> P_ref = P - w_foot;
    const S tol = S(64) * std::numeric_limits<S>::epsilon() *
                  (std::abs(P.x) + std::abs(P.y) + S(4) * qn + S(2) * d_best + S(1));
    S bound = d_best + tol;  // a segment farther than this cannot win [m]
    const S s0 = a0.s + tau * (b0.s - a0.s);
    Index lo = i, hi = i;
    while (lo > 0 && path.vertex(lo).s > s0 - reach && i - lo < max_segments) --lo;
    while (hi + 1 < nseg && path.vertex(hi + 1).s < s0 + reach && hi - i < max_segments) ++hi;
    // Per vertex, carried along the scan: its position, arc length and
    // heading, |P_ref - v|^2 and |angle_diff(theta, th_ref)| (-1 until
    // needed).
    const Index walk_i = i;
    // Rounding of an arc-length difference against its chord [m].
    const S tol_s = S(16) * std::numeric_limits<S>::epsilon() * (path.length() + S(1));
    S ax, ay, as, ath, ea2, au;
    {
      const PathPoint<S> v = path.vertex(lo);
      ax = v.x;
      ay = v.y;
      as = v.s;
      ath = v.theta;
      ea2 = sq(P_ref.x - ax) + sq(P_ref.y - ay);
      au = S(-1);  // not yet computed
    }
    // The slack's cap: a segment farther than this from P_ref is skipped
    // without its headings [m].
    const S cap = S(2) * qn;
    for (Index j = lo; j <= hi; ++j) {
      const PathPoint<S> b = path.vertex(j + 1);
      const S eb2 = sq(P_ref.x - b.x) + sq(P_ref.y - b.y);
      const S half = S(0.5) * (b.s - as) + tol_s;
      const bool far_anyway = prune && std::min(ea2, eb2) > sq(bound + cap + half);
      // |angle_diff(theta, th_ref)| at b, and at a when the last segment
      // did not compute it.
      const S bu = far_anyway ? S(-1) : std::abs(angle_diff(b.theta, th_ref));
      if (!far_anyway && au < S(0)) au = std::abs(angle_diff(ath, th_ref));
      if (j != walk_i && !far_anyway) {
        const S du = angle_diff(b.theta, ath);
        // With |du| < 1 the wrapped end differences bound the unwrapped
        // ones wherever the slack is below its cap of 2.
        const S slack = qn * (std::abs(du) < S(1) ? std::min(std::max(au, bu), S(2)) : S(2));
        const S far = bound + slack;
        bool skip = false;
        if (prune) {
          // Every point of the chord is within |ab| / 2 <= (b.s - a.s) / 2 +
          // tol_s of an end.
          skip = std::min(ea2, eb2) > sq(far + half);
          if (!skip) {
            const Vec2<S> ab{b.x - ax, b.y - ay};
            const S inv_ab2 = S(1) / std::max(ab.squared_norm(), tiny<S>());
            const Vec2<S> ar{P_ref.x - ax, P_ref.y - ay};
            const S tr = clamp(ar.dot(ab) * inv_ab2, S(0), S(1));
            // Then from the chord itself.
            skip = (ar - ab * tr).squared_norm() > sq(far);
            if (!skip) {
              // Last, |P - P'| >= |P - p| - |q| >= dist(P, chord) - |q|.
              const Vec2<S> ap{P.x - ax, P.y - ay};
              const S t = clamp(ap.dot(ab) * inv_ab2, S(0), S(1));
              skip = chord_beyond(ap - ab * t, qn, best, R);
            }
          }
        }
        if (!skip) {
          int side = 0;
          S dj = S(0);
          Vec2<S> wj;
          const S tj = solve(j, path.vertex(j), b, side, dj, wj);
          if (dj < best) {
            best = dj;
            d_best = std::sqrt(best);
            R = qn + d_best;
            bound = d_best + tol;
            i = j;
            tau = tj;
            w_foot = wj;
            // A minimum at a segment end is a vertex foot when the neighbour
            // agrees (its own minimum is at the shared vertex).
            at_vertex = side != 0 && ((side < 0 && j > 0) || (side > 0 && j + 1 < nseg));
          }
        }
      }
      ax = b.x;
      ay = b.y;
      as = b.s;
      ath = b.theta;
      ea2 = eb2;
      au = bu;
    }
  }
  const PathPoint<S> a = path.vertex(i), b = path.vertex(i + 1);
  const S dth = angle_diff(b.theta, a.theta);
  OffsetEval<S> e = offset_eval_with(a, b, dth, w_foot, P, tau);
  if (at_vertex) {
    // At the vertex the offset path has a kink: its tangent is the mean of
    // the two one-sided unit tangents (the neighbour is i - 1 when the walk
    // came back from it, i + 1 otherwise). The vertex's R(theta) q is the
    // foot's.
    const Index j = tau < S(0.5) ? i - 1 : i + 1;
    const PathPoint<S> c = path.vertex(j), d = path.vertex(j + 1);
    const OffsetEval<S> n = offset_eval_with(c, d, angle_diff(d.theta, c.theta), w_foot, P, tau < S(0.5) ? S(1) : S(0));
    const S la = e.der.norm(), ln = n.der.norm();
    if (la > tiny<S>() && ln > tiny<S>()) e.der = e.der * (S(1) / la) + n.der * (S(1) / ln);
  }
  OffsetFoot<S> f;
  f.s = a.s + tau * (b.s - a.s);
  f.segment = i;
  f.point = e.off;
  f.tangent = e.der;
  f.theta = wrap_angle(offset_heading(a, b, dth, tau));
  f.kappa = a.kappa + tau * (b.kappa - a.kappa);
  return f;
}

}  // namespace detail

/// Path following with the ICR offset path (PBR, thesis eqs. 4.55-4.58) and its IcrEkf; SkidSteer.
template <class Model>
class Pbr {
 public:
  /// Scalar type (float or double).
  using S = typename Model::Scalar;
  /// The model's native command.
  using Command = typename Model::Command;
  /// Result of one step: command, status, diagnostics.
  using Output = pathctl::Output<Command, S>;
  static_assert(std::is_same<Command, TreadSpeeds<S>>::value, "pathctl: Pbr drives SkidSteer<S> models only (the law needs the ICR model, eqs. 4.55-4.58)");

  /// Parameters. The thesis gives no gains; the defaults are the "tuned
  /// across the speed range" set of docs/skid-steer.md.
  struct Params {
    S k1{S(2.0)};          ///< lateral gain [1/m^2]
    S k2{S(2.0)};          ///< heading gain [1/m]
    S speed{S(1.0)};       ///< desired speed u of the virtual drive [m/s]
    S max_omega{S(1.5)};   ///< yaw-rate limit [rad/s]
    bool curvature_feedforward{false};  ///< add v_P c to w (not in eq. 4.57)
    typename IcrEkf<S>::Params ekf{};   ///< the estimator
    GoalApproach<S> goal{};  ///< slow down and stop at the end of the path
    ProjectionParams<S> projection{};  ///< settings of the windowed projection onto the path

    /// True when every field is finite and within its documented range.
    /// Field-by-field check: the first field out of its documented range
    /// (static strings: firmware-safe).
    Validation validate() const noexcept {
      return detail::Validator("Pbr::Params")
          .positive("k1", k1)
          .positive("k2", k2)
          .positive("speed", speed)
          .positive("max_omega", max_omega)
          .sub("ekf", ekf.validate())
          .sub("goal", goal.validate())
          .result();
    }
    /// True when every field is finite and within its documented range (validate().ok()).
    bool valid() const noexcept { return validate().ok(); }
  };

  /// Caller-owned state of one run; a default-constructed State starts afresh.
  struct State {
    typename IcrEkf<S>::State ekf{};  ///< ICR estimate and pose filter
    ProjectionHint<S> hint{};         ///< projection of the robot on the path
    Index segment{Polyline<S>::npos};  ///< path lookup hint (segment of the last query)
    TreadSpeeds<S> last{};            ///< previous command (EKF input without encoders)
    S s_offset{0};                    ///< arc length of the foot point on the offset path [m]
    bool foot_valid{false};           ///< s_offset holds a foot point (warm start)
    std::uint64_t foot_path{0};       ///< identity of the path s_offset belongs to
    bool started{false};  ///< false until the first step
    detail::HeadingCache<S> headings{};  ///< cos, sin of the vertex headings the offset foot read (kept across steps)
  };

  /// A law driving `model` (required: a law without a robot does not
  /// compile) with `params` (default: the documented gains); check valid()
  /// before use.
  explicit Pbr(Model model, Params params = Params{}) noexcept
      : model_(model), p_(params), ekf_(params.ekf), valid_(model.valid() && params.valid()) {}

  /// The parameters.
  const Params& params() const noexcept { return p_; }
  /// The model the law was built with.
  const Model& model() const noexcept { return model_; }
  /// True when the model and the parameters passed validation; when false every step returns Status::invalid_params and the safe command.
  bool valid() const noexcept { return valid_; }
  /// Why valid() is false: the first failing field of the model or of the
  /// parameters, as static strings (firmware-safe); ok when valid.
  Validation validation() const noexcept { return detail::law_validation("Pbr", model_, p_); }

  /// One control step: the command for `obs` on `path`, updating `st` (const, noexcept, no allocation).
  template <class Path>
  Output operator()(const Observation<S>& obs, const Path& path, State& st) const noexcept {
    const typename Model::State x = model_.make_state(obs.pose, obs.steering);
    static_assert(detail::PathInterface<Path, S, true>::ok, "pathctl: see the path-interface error above");
    const Status pre = detail::precheck(valid_, obs, path, model_);
    if (pre != Status::ok) return detail::safe_output(model_, x, pre);
    // Never keep a non-finite state: reset it and report numerical_error.
    if (!(st.ekf.x.allFinite() && st.ekf.P.allFinite() && all_finite(st.last.left, st.last.right, st.s_offset))) return detail::reset_state<Output>(model_, x, st);

    // EKF: predict with the treads of the last period, correct with the pose.
    if (!st.ekf.initialized) {
      st.ekf = ekf_.init(obs.pose);
    } else {
      const TreadSpeeds<S> applied = obs.wheels.valid ? TreadSpeeds<S>{obs.wheels.left, obs.wheels.right} : st.last;
      ekf_.predict(st.ekf, applied, obs.dt);
      if (ekf_.update(st.ekf, obs.pose) != Status::ok) {
        st.ekf = ekf_.init(obs.pose);  // a singular filter restarts
      }
    }
    const Direction dir = path.direction();
    const S sgn = direction_sign<S>(dir);
    const IcrParams<S> est = ekf_.icr(st.ekf);
    const IcrParams<S> icr = dir == Direction::forward ? est : flipped(est);
    const Pose2<S> drive = detail::driving_pose(obs.pose, dir);
    const Vec2<S> q{icr.x_icr, (icr.y_icr_l + icr.y_icr_r) / S(2)};
    const Vec2<S> P = to_world(drive, q);

    // Exact projection of P onto the offset path: warm-started from the
    // last foot point while the robot stays on the same pass of the path,
    // else from the robot's projection shifted by q_x along the path.
    const Projection<S> pr = path.project(obs.pose.position(), st.hint, p_.projection);
    const bool warm = st.foot_valid && !detail::path_changed(st.foot_path, path) && !pr.reacquired &&
                      std::abs(st.s_offset - pr.s) < S(2) * (std::abs(q.x) + std::abs(q.y)) + S(1);
    const S s_start = warm ? st.s_offset : pr.s + q.x;
    const detail::OffsetFoot<S> foot = detail::offset_foot(path, P, q, s_start, st.segment, Index(4096), true, &st.headings);
    st.segment = foot.segment;
    st.s_offset = foot.s;
    st.foot_valid = true;
    st.foot_path = detail::path_id(path);
    const Vec2<S> tan = foot.tangent;
    const S th_t = tan.squared_norm() > tiny<S>() ? std::atan2(tan.y, tan.x) : foot.theta;
    const Vec2<S> r = P - foot.point;
    const S tan_len = tan.norm();
    const Vec2<S> tn = tan_len > tiny<S>() ? tan * (S(1) / tan_len) : Vec2<S>{std::cos(foot.theta), std::sin(foot.theta)};
    const S d = tn.cross(r);  // signed, positive left
    const S th_e = angle_diff(drive.theta, th_t);

    Output out;
    detail::fill_errors(out.diag, pr, obs.pose, path.length(), dir);
    out.diag.lyapunov = S(0);
    const S remaining = out.diag.remaining;
    if (const Status g = detail::goal_status(model_, p_.goal, remaining, path, obs); g != Status::ok) {
      detail::end_of_path(model_, x, out, g, path, p_.goal);
      st.last = out.command;
      return out;
    }
    const S v_lim = model_.max_speed();
    detail::model_capped(p_.speed, v_lim, out.diag);
    S v = std::min(std::min(p_.speed, v_lim), p_.goal.limit(remaining, v_lim));
    S w = -p_.k1 * v * d * sinc(th_e) - p_.k2 * std::abs(v) * th_e;  // eq. 4.57
    if (p_.curvature_feedforward) w += v * foot.kappa;
    w = clamp(w, -p_.max_omega, p_.max_omega);
    // Body speed of Q from the virtual drive's speed: v_x = v_P + q_y w.
    const S vx = v + q.y * w;
    // Treads from the estimated model (eq. 4.55, no alphas), driving frame.
    TreadSpeeds<S> drive_cmd{vx - icr.y_icr_l * w, vx - icr.y_icr_r * w};
    // Back to the real robot: reversing swaps and negates the treads.
    Command cmd = dir == Direction::forward ? drive_cmd : Command{-drive_cmd.right, -drive_cmd.left};
    out.command = cmd;
    out.diag.v = sgn * vx;
    out.diag.omega = w;
    out.status = pr.reacquired ? Status::lost : Status::ok;
    detail::finalize(model_, x, out);
    st.last = out.command;
    return out;
  }

  /// The current ICR estimate of a state.
  IcrParams<S> estimate(const State& st) const noexcept { return ekf_.icr(st.ekf); }

 private:
  Model model_;
  Params p_;
  IcrEkf<S> ekf_;
  bool valid_;
};

}  // namespace pathctl
