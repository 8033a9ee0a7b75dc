// SPDX-License-Identifier: MIT
// pathctl::detail - the projection index of a heap path (Polyline) and the
// searches that read it: the nearest segment within an arc-length window,
// the nearest in arc length among the near ones, and the certified local
// search that makes a warm projection cost the same at any vertex density.
//
// The index is a hierarchy of bounding capsules over runs of consecutive
// segments. A node of level 0 holds kIndexChunk segments (both end
// vertices included); a node of level k + 1 holds kIndexFan nodes of level
// k; the top level has at most kIndexFan nodes. A capsule hugs a smooth path
// far more tightly than an axis-aligned box (its radius is the chord's
// sagitta, kappa L^2 / 8), so a query that descends nearest-first and skips
// every node farther than the best match so far opens about one node per
// level: a windowed search costs O(log N) node tests whatever the vertex
// density, and a global search is sub-linear.
//
// Fixed storage (StaticPolyline, firmware) keeps no index: NoProjectionIndex
// below answers "not built", and every search scans the path.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "pathctl/core/scalar.hpp"
#include "pathctl/core/types.hpp"

namespace pathctl {
namespace detail {

/// Segments held by a leaf node of a path's projection index.
constexpr Index kIndexChunk = 16;
/// Fewest segments for which a heap path builds its projection index:
/// below it every search scans the path, which costs less than building the
/// index (docs/benchmarks.md, "Path construction").
constexpr Index kIndexMinSegments = 32;
/// Children of an inner node of the projection index.
constexpr Index kIndexFan = 8;
/// Arc length of a block of the turning bounds that certify the local
/// projection search [m]: at least this, and at least length / segments.
constexpr double kTurnBlock = 0.5;
/// Most blocks a certified local search reads; a longer window is searched
/// through the index.
constexpr Index kMaxTurnBlocks = 24;

/// Nodes of all levels of the projection index for n vertices: at most
/// ceil(segments / kIndexChunk) leaves, each level above at most
/// ceil(previous / kIndexFan).
constexpr Index index_nodes(Index n) noexcept {
  Index total = 0;
  Index count = n > 1 ? (n - 1 + kIndexChunk - 1) / kIndexChunk : 0;
  while (count > 0) {
    total += count;
    if (count <= kIndexFan) break;
    count = (count + kIndexFan - 1) / kIndexFan;
  }
  return total;
}

/// A stored vertex of a polyline: position [m], arc length [m], heading
/// [rad], curvature [1/m] and its derivative [1/m^2].
template <class S>
struct PathVertex {
  S x, y, s, theta, kappa, dkappa;
};

/// A stored segment of a polyline: unit direction, length [m], 1 / length [1/m].
template <class S>
struct PathSegment {
  S ux, uy, len, inv_len;
};

/// The nearest point found on a segment: squared distance [m^2], segment,
/// fraction along it.
template <class S>
struct SegmentMatch {
  S d2{std::numeric_limits<S>::max()};  ///< squared distance [m^2]; max() for none found
  Index seg{0};                         ///< segment index
  S t{0};                               ///< fraction along the segment, in [0, 1]
};

/// A read-only view of a polyline's vertices and segments (nseg >= 1), the
/// input of every search.
template <class S>
struct PathArrays {
  const PathVertex<S>* v;     ///< nseg + 1 vertices
  const PathSegment<S>* seg;  ///< nseg segments
  Index nseg;                 ///< number of segments
  S length;                   ///< total arc length [m]

  /// Closest point on segment i to p (forced inline for the firmware
  /// build's scans: docs/firmware.md, "Size, RAM, stack, instructions").
  PATHCTL_ALWAYS_INLINE SegmentMatch<S> on_segment(const Vec2<S>& p, Index i) const noexcept {
    const PathVertex<S>& a = v[i];
    const PathSegment<S>& g = seg[i];
    const S along = (p.x - a.x) * g.ux + (p.y - a.y) * g.uy;
    const S t = clamp(along * g.inv_len, S(0), S(1));
    const S qx = a.x + t * g.len * g.ux, qy = a.y + t * g.len * g.uy;
    return {sq(p.x - qx) + sq(p.y - qy), i, t};
  }

  /// Arc length of a match [m].
  S arc_length_of(const SegmentMatch<S>& c) const noexcept { return v[c.seg].s + c.t * seg[c.seg].len; }

  /// Segment index i with v[i].s <= s <= v[i+1].s: a walk of up to 16
  /// segments from `hint` (when it is a segment), else a bisection.
  Index locate(S s, Index hint) const noexcept {
    if (hint < nseg) {
      Index i = hint;
      for (int k = 0; k < 16; ++k) {
        if (s < v[i].s) {
          if (i == 0) return 0;
          --i;
        } else if (s > v[i + 1].s) {
          if (i + 1 >= nseg) return nseg - 1;
          ++i;
        } else {
          return i;
        }
      }
    }
    const PathVertex<S>* it =
        std::upper_bound(v, v + nseg + 1, s, [](S value, const PathVertex<S>& a) { return value < a.s; });
    const Index i = static_cast<Index>(it - v);
    return std::min(i == 0 ? 0 : i - 1, nseg - 1);
  }

  /// True when segment i meets the arc-length window [s_lo, s_hi]: it
  /// reaches past s_lo and its predecessor starts at or before s_hi.
  bool in_window(Index i, S s_lo, S s_hi) const noexcept {
    return v[i + 1].s > s_lo && (i == 0 || v[i - 1].s <= s_hi);
  }
};

/// Among the segments within `limit` of p, the match whose arc length is
/// closest to s_ref (ties: the fallback, then the lower segment index),
/// fed segment by segment (by a scan or the index's leaves).
template <class S>
struct NearestInArcLength {
  /// A search that starts from `fallback`.
  NearestInArcLength(const PathArrays<S>& arrays, const Vec2<S>& point, S limit, S s_ref,
                     const SegmentMatch<S>& fallback) noexcept
      : a(arrays), p(point), limit2(limit * limit), ref(s_ref), best(fallback),
        best_ds(std::abs(arrays.arc_length_of(fallback) - s_ref)) {}
  /// Consider segments [first, last].
  void consider(Index first, Index last) noexcept {
    for (Index i = first; i <= last; ++i) {
      const SegmentMatch<S> k = a.on_segment(p, i);
      if (k.d2 <= limit2) {
        const S ds = std::abs(a.arc_length_of(k) - ref);
        if (ds < best_ds || (ds == best_ds && !fallback_best && i < best.seg)) {
          best = k;
          best_ds = ds;
          fallback_best = false;
        }
      }
    }
  }
  PathArrays<S> a;         ///< the path
  Vec2<S> p;               ///< the point [m]
  S limit2;                ///< limit^2 [m^2]
  S ref;                   ///< s_ref [m]
  SegmentMatch<S> best;    ///< the best so far
  S best_ds;               ///< its arc-length distance from s_ref [m]
  bool fallback_best{true};  ///< best is still the fallback
};

/// The projection index of a heap path (see the top of this file), with
/// the turning bounds of the certified local search.
template <class S>
class ProjectionIndex {
 public:
  /// True when build() made an index (a path of kIndexMinSegments segments or more).
  bool built() const noexcept { return levels_ > 0; }

  /// Forget the index.
  void clear() noexcept {
    nodes_.clear();
    blocks_.clear();
    block_len_ = inv_block_len_ = S(0);
    levels_ = 0;
  }

  /// Make room for the index of n vertices (building then does not allocate).
  void reserve(Index n) {
    nodes_.reserve(index_nodes(n));
    blocks_.reserve(n + 1);
  }

  /// Build the index of `a` (none below kIndexMinSegments segments).
  void build(const PathArrays<S>& a) {
    clear();
    if (a.nseg < kIndexMinSegments) return;
    build_nodes(a);
    build_blocks(a);
  }

  /// The nearest point to p among the segments that meet the window
  /// [s_lo, s_hi] (PathArrays::in_window), starting from `best`; ties go
  /// to the lower segment index, as a scan in path order would give.
  SegmentMatch<S> nearest(const PathArrays<S>& a, const Vec2<S>& p, S s_lo, S s_hi,
                          SegmentMatch<S> best) const noexcept {
    auto key = [&](const Node& n, S& k) {
      if (!(n.s_last > s_lo && n.s_before <= s_hi)) return false;
      k = node_d2(p, n);
      return k <= best.d2;
    };
    auto open = [&best](S k) { return k <= best.d2; };
    descend(a.nseg, key, open, [&](Index first, Index last) {
      for (Index i = first; i <= last; ++i) {
        if (!a.in_window(i, s_lo, s_hi)) continue;
        const SegmentMatch<S> c = a.on_segment(p, i);
        if (c.d2 < best.d2 || (c.d2 == best.d2 && c.seg < best.seg)) best = c;
      }
    });
    return best;
  }

  /// The search of NearestInArcLength through the index: nodes nearest in
  /// arc length first; a node opens when it may hold a point within the
  /// limit whose arc length is no farther from s_ref than the best so far.
  void nearest_in_s(NearestInArcLength<S>& q) const noexcept {
    auto key = [&](const Node& n, S& k) {
      if (node_d2(q.p, n) > q.limit2) return false;
      k = std::max({n.s_before - q.ref, q.ref - n.s_last, S(0)});
      return k <= q.best_ds;
    };
    auto open = [&q](S k) { return k <= q.best_ds; };
    descend(q.a.nseg, key, open, [&q](Index first, Index last) { q.consider(first, last); });
  }

  /// The certified local search: the nearest point of the window [s_lo,
  /// s_hi] from a few segments around the predicted projection, with a
  /// proof that no other segment of the window is as near, so that a warm
  /// projection costs the same at any vertex density. The prediction is the
  /// hint's arc length `hint_s` moved by the motion from `hint_position`
  /// along segment `start`. Returns false when the proof does not go through
  /// (sharp corners, a robot far off a curved path, a long window); the
  /// caller then searches the whole window.
  //
  // The proof. Let f be the nearest point of the scanned segments [a, b]
  // (segment j, fraction t), d = |p - f|, and y a point of the window at
  // arc length D from f beyond [a, b]. Let u be the path's direction
  // leaving f towards y and T the total |turn| of the vertices strictly
  // between f and y. Every tangent between f and y is within T of u, so
  // for T < pi / 2 (y - f).u >= D cos T and (p - f).(y - f) <= D (e + d sin T)
  // with e = max(0, (p - f).u) (0 when f is a local minimum). Hence
  //   |p - y|^2 - d^2 >= D (D cos^2 T - 2 e - 2 d sin T) >= D h(D),
  //   h(D) = D (1 - T^2) - 2 e - 2 d T.
  // Over the window, T <= phi + K D with phi the largest turn at one vertex
  // and K the largest turn per adjacent segment length (each turn after the
  // first has its preceding, or going back its following, segment between
  // f and y), so h is concave in D: positive on [D1, D_end] when positive at
  // both ends (D1: the arc length to the first unscanned segment, D_end: to
  // the window's end; h > 0 implies T < 1). The ends are checked with e and
  // d widened by the rounding of the coordinates and D1 shortened by that
  // of the arc lengths, and the gap D1 h must exceed the rounding of two
  // computed squared distances: the result is the one a scan of the whole
  // window returns, ties included (the earliest segment).
  //
  // Forced inline into the caller's window search (docs/benchmarks.md,
  // "Projection against vertex density").
  PATHCTL_ALWAYS_INLINE bool local_search(const PathArrays<S>& a, const Vec2<S>& p, S hint_s,
                                          const Vec2<S>& hint_position, Index start, S s_lo, S s_hi,
                                          SegmentMatch<S>& out) const noexcept {
    const Index nseg = a.nseg;
    if (blocks_.empty()) return false;
    // Turning bounds over blocks [block(s_lo) - 2, block(s_hi) + 3], which
    // hold every vertex of the window's segments when no segment there is
    // longer than a block (checked); entry c covers [c - 2, c + 5].
    const Index blk_lo = block_of(s_lo), blk_hi = block_of(s_hi);
    if (blk_hi - blk_lo >= kMaxTurnBlocks) return false;
    Block w = blocks_[blk_lo];
    for (Index c = blk_lo + 8; c < blocks_.size() && c <= blk_hi + 5; c += 8) w = merged(w, blocks_[c]);
    if (!(w.lmax <= block_len_) || !(w.phi < S(1))) return false;
    // The predicted projection: the hint's arc length moved by the motion
    // along the hint's segment, scaled by 1 + kappa n to first order for a
    // point n to the left of a path curving by kappa (its projection moves
    // by m / (1 - kappa n)).
    const PathVertex<S>& vs = a.v[start];
    const PathSegment<S>& g = a.seg[start];
    const S n_lat = (hint_position.y - vs.y) * g.ux - (hint_position.x - vs.x) * g.uy;
    const S stretch = clamp(S(1) + vs.kappa * n_lat, S(0.5), S(2));
    const S s_raw = hint_s + stretch * ((p.x - hint_position.x) * g.ux + (p.y - hint_position.y) * g.uy);
    const S s_pred = clamp(clamp(s_raw, s_lo, s_hi), S(0), a.length);
    if (!is_finite(s_pred)) return false;
    // Its segment: a first guess from the hint's segment length (uniform
    // spacing), corrected by locate().
    const S jump = clamp((s_pred - vs.s) * g.inv_len, -S(start), S(nseg - 1 - start));
    const Index i = a.locate(s_pred, jump < S(0) ? start - static_cast<Index>(-jump) : start + static_cast<Index>(jump));
    if (!a.in_window(i, s_lo, s_hi)) return false;
    // Its segment and both neighbours, then down the distance while the
    // best is at an end of the scanned run (ties: the lower index).
    SegmentMatch<S> best = a.on_segment(p, i);
    Index lo = i, hi = i;
    bool down = lo > 0 && a.in_window(lo - 1, s_lo, s_hi), up = hi + 1 < nseg && a.in_window(hi + 1, s_lo, s_hi);
    // Scan one more segment below lo (above hi); `down` (`up`) says whether
    // the window has another one there.
    auto step_down = [&]() {
      const SegmentMatch<S> c = a.on_segment(p, --lo);
      if (c.d2 <= best.d2) best = c;
      down = lo > 0 && a.in_window(lo - 1, s_lo, s_hi);
    };
    auto step_up = [&]() {
      const SegmentMatch<S> c = a.on_segment(p, ++hi);
      if (c.d2 < best.d2) best = c;
      up = hi + 1 < nseg && a.in_window(hi + 1, s_lo, s_hi);
    };
    if (down) step_down();
    if (up) step_up();
    for (int steps = 0; down && best.seg == lo && steps < 64; ++steps) step_down();
    for (int steps = 0; up && best.seg == hi && steps < 64; ++steps) step_up();
    const S eps = std::numeric_limits<S>::epsilon();
    const S ds = S(8) * eps * (a.length + S(1));  // rounding of the arc lengths [m]
    for (int round = 0; round < 3; ++round) {
      if ((down && best.seg == lo) || (up && best.seg == hi)) return false;
      const Index j = best.seg;
      const PathSegment<S>& gj = a.seg[j];
      const S sf = a.v[j].s + best.t * gj.len;
      const S d = std::sqrt(best.d2);
      // Rounding of the coordinates [m] (it also bounds (p - f).u for a
      // foot inside its segment, taken as 0) and of two squared distances.
      const S tol_d = S(64) * eps * (std::abs(p.x) + std::abs(p.y) + S(2) * d + gj.len);
      const S tol2 = S(4) * d * tol_d + S(2) * tol_d * tol_d;
      const S dw2 = S(2) * (d + tol_d);
      // (p - f).u for a foot at a vertex: u is the next segment's direction
      // going up from the end of segment j, the previous one's going down
      // from its start.
      S e_up = S(0), e_down = S(0);
      if (!(best.t < S(1)) || !(best.t > S(0))) {
        const S fx = a.v[j].x + best.t * gj.len * gj.ux, fy = a.v[j].y + best.t * gj.len * gj.uy;
        const PathSegment<S>& uu = best.t < S(1) || j + 1 >= nseg ? gj : a.seg[j + 1];
        const PathSegment<S>& ud = best.t > S(0) || j == 0 ? gj : a.seg[j - 1];
        e_up = std::max(S(0), (p.x - fx) * uu.ux + (p.y - fy) * uu.uy);
        e_down = std::max(S(0), -((p.x - fx) * ud.ux + (p.y - fy) * ud.uy));
      }
      e_up = S(2) * (e_up + tol_d);
      e_down = S(2) * (e_down + tol_d);
      // h at the first unscanned arc length D1 and at the window's end on
      // each side; a side holds when D1 h > tol2 at both.
      const S d1u = a.v[hi + 1].s - sf - ds;
      const S deu = std::max(std::min(s_hi + S(2) * w.lmax, a.length) - sf + ds, d1u);
      const S d1d = sf - a.v[lo].s - ds;
      const S ded = std::max(sf - std::max(s_lo - w.lmax, S(0)) + ds, d1d);
      const S t1u = w.phi + w.k * d1u, t2u = w.phi + w.k * deu;
      const S t1d = w.phi + w.k * d1d, t2d = w.phi + w.k * ded;
      const S h1u = d1u * (S(1) - t1u * t1u) - e_up - dw2 * t1u;
      const S h2u = deu * (S(1) - t2u * t2u) - e_up - dw2 * t2u;
      const S h1d = d1d * (S(1) - t1d * t1d) - e_down - dw2 * t1d;
      const S h2d = ded * (S(1) - t2d * t2d) - e_down - dw2 * t2d;
      // The far end cannot be helped by scanning more.
      if ((up && !(h2u > S(0))) || (down && !(h2d > S(0)))) return false;
      const bool up_ok = !up || (d1u > S(0) && h1u > S(0) && d1u * std::min(h1u, h2u) > tol2);
      const bool down_ok = !down || (d1d > S(0) && h1d > S(0) && d1d * std::min(h1d, h2d) > tol2);
      if (up_ok && down_ok) {
        out = best;
        return true;
      }
      // The near end failed: scan eight more segments on that side.
      for (int k = 0; k < 8; ++k) {
        if (!up_ok && up) step_up();
        if (!down_ok && down) step_down();
      }
    }
    return false;
  }

 private:
  // A node of the index: the capsule (chord ab with radius r) that holds a
  // run of consecutive vertices, and the arc lengths just outside the run
  // (of the vertex before its first one, -inf for the first node; of its
  // last vertex) for window and arc-length tests.
  struct Node {
    S ax, ay, bx, by;  // chord from the run's first to its last vertex [m]
    S inv_len2;        // 1 / |b - a|^2, 0 for a point [1/m^2]
    S r;               // every vertex of the run lies within r of the chord [m]
    S s_before;        // arc length of the vertex before the run [m]
    S s_last;          // arc length of the run's last vertex [m]
  };
  // Turning bounds over the arc-length block [b L, (b + 1) L) of the path
  // (L = block_len_), for the certified local search: the vertices whose
  // arc length falls in the block, and the segments that overlap it.
  struct Block {
    S k{0};     // max over its vertices of |turn| / (shorter adjacent segment) [1/m]
    S phi{0};   // max |turn| at one of its vertices [rad]
    S lmax{0};  // longest segment overlapping the block [m]
  };
  // The bounds of two blocks together (the larger of each).
  static Block merged(const Block& a, const Block& b) noexcept {
    return {std::max(a.k, b.k), std::max(a.phi, b.phi), std::max(a.lmax, b.lmax)};
  }
  static constexpr Index kChunk = kIndexChunk;
  static constexpr Index kFan = kIndexFan;
  // Most levels: kChunk * kFan^19 segments, beyond any memory.
  static constexpr unsigned kMaxLevels = 20;

  // Distance from q to the chord of node n [m].
  static S chord_distance(const Node& n, S qx, S qy) noexcept {
    const S dx = n.bx - n.ax, dy = n.by - n.ay;
    const S t = clamp(((qx - n.ax) * dx + (qy - n.ay) * dy) * n.inv_len2, S(0), S(1));
    const S ex = qx - n.ax - t * dx, ey = qy - n.ay - t * dy;
    return std::sqrt(ex * ex + ey * ey);  // +inf on overflow: never prunes wrongly (see node_d2)
  }

  // A node over vertices [first, last] with its chord (radius still 0).
  static Node make_node(const PathArrays<S>& a, Index first, Index last) noexcept {
    Node n;
    n.ax = a.v[first].x;
    n.ay = a.v[first].y;
    n.bx = a.v[last].x;
    n.by = a.v[last].y;
    const S len2 = sq(n.bx - n.ax) + sq(n.by - n.ay);
    n.inv_len2 = len2 > S(0) && is_finite(S(1) / len2) ? S(1) / len2 : S(0);
    n.r = S(0);
    n.s_before = first > 0 ? a.v[first - 1].s : -std::numeric_limits<S>::infinity();
    n.s_last = a.v[last].s;
    return n;
  }

  // Widen r by a few rounding errors of the coordinates so that a rounded
  // distance never prunes a node that holds the true nearest point.
  static S padded(S r, const Node& n) noexcept {
    const S scale = std::abs(n.ax) + std::abs(n.ay) + std::abs(n.bx) + std::abs(n.by) + r;
    return r + S(64) * std::numeric_limits<S>::epsilon() * scale;
  }

  void build_nodes(const PathArrays<S>& a) {
    const Index nseg = a.nseg;
    nodes_.reserve(index_nodes(nseg + 1));
    level_begin_[0] = 0;
    for (Index c = 0; c * kChunk < nseg; ++c) {
      const Index lo = c * kChunk, hi = std::min(nseg, lo + kChunk);
      Node n = make_node(a, lo, hi);
      for (Index i = lo + 1; i < hi; ++i) n.r = std::max(n.r, chord_distance(n, a.v[i].x, a.v[i].y));
      n.r = padded(n.r, n);
      nodes_.push_back(n);
    }
    levels_ = 1;
    level_size_[0] = nodes_.size();
    while (level_size_[levels_ - 1] > kFan && levels_ < kMaxLevels) {
      const Index below = level_begin_[levels_ - 1], count = level_size_[levels_ - 1];
      const Index span = chunk_span(levels_);
      level_begin_[levels_] = nodes_.size();
      for (Index c = 0; c < count; c += kFan) {
        const Index j = c / kFan;
        Node n = make_node(a, j * span, std::min(nseg, (j + 1) * span));
        // Every point of a child lies within r_child of the child's chord,
        // and the distance to the parent chord is convex along the child's
        // chord: the children's chord ends bound the parent's radius.
        for (Index k = c; k < std::min(count, c + kFan); ++k) {
          const Node& o = nodes_[below + k];
          const S d = std::max(chord_distance(n, o.ax, o.ay), chord_distance(n, o.bx, o.by));
          n.r = std::max(n.r, d + o.r);
        }
        n.r = padded(n.r, n);
        nodes_.push_back(n);
      }
      level_size_[levels_] = nodes_.size() - level_begin_[levels_];
      ++levels_;
    }
  }

  // The turning bounds of the certified local search, block by block of arc
  // length block_len_ (at most segments + 1 blocks, O(segments + blocks)):
  // first each block's own, then in place the maximum over blocks [b - 2,
  // b + 5] stored at b, so that a window of up to three blocks reads one entry.
  void build_blocks(const PathArrays<S>& a) {
    const Index nseg = a.nseg;
    block_len_ = std::max(S(kTurnBlock), a.length / S(nseg));
    inv_block_len_ = S(1) / block_len_;
    const S count = std::floor(a.length / block_len_) + S(1);
    blocks_.assign(static_cast<Index>(std::min(count, S(nseg + 1))), Block{});
    const Index nb = blocks_.size();
    for (Index i = 0; i < nseg; ++i) {
      for (Index b = block_of(a.v[i].s), e = block_of(a.v[i + 1].s); b <= e; ++b) {
        blocks_[b].lmax = std::max(blocks_[b].lmax, a.seg[i].len);
      }
    }
    for (Index k = 1; k < nseg; ++k) {
      const PathSegment<S>& g0 = a.seg[k - 1];
      const PathSegment<S>& g1 = a.seg[k];
      // An upper bound of the turn without trigonometry: tan(phi) >= phi.
      const S dot = g0.ux * g1.ux + g0.uy * g1.uy;
      const S cross = std::abs(g0.ux * g1.uy - g0.uy * g1.ux);
      const S half_pi = S(1.5707963267948966);
      const S phi = dot > S(0) ? std::min(cross / dot, half_pi) : S(2) * half_pi;
      Block& b = blocks_[block_of(a.v[k].s)];
      b.phi = std::max(b.phi, phi);
      b.k = std::max(b.k, phi / std::min(g0.len, g1.len));
    }
    // Ascending: b takes [b, b + 7] (entries above b are still their own).
    for (Index b = 0; b < nb; ++b) {
      for (Index c = b + 1; c < std::min(nb, b + 8); ++c) blocks_[b] = merged(blocks_[b], blocks_[c]);
    }
    // Descending: b takes what b - 2 holds, [b - 2, b + 5].
    for (Index b = nb; b-- > 2;) blocks_[b] = blocks_[b - 2];
  }

  // Block holding arc length s (clamped to the path's blocks).
  Index block_of(S s) const noexcept {
    const S q = s * inv_block_len_;
    if (!(q > S(0))) return 0;
    const std::int64_t last = static_cast<std::int64_t>(blocks_.size()) - 1;
    return static_cast<Index>(q >= S(last) ? last : static_cast<std::int64_t>(q));
  }

  // Segments held by a node of `level`.
  static constexpr Index chunk_span(unsigned level) noexcept {
    Index r = kChunk;
    for (unsigned k = 0; k < level; ++k) r *= kFan;
    return r;
  }

  // Lower bound of the squared distance from p to the points of node n.
  static S node_d2(const Vec2<S>& p, const Node& n) noexcept {
    const S g = chord_distance(n, p.x, p.y) - n.r;
    // Overflowing coordinates give inf or NaN: bound 0, the node is opened.
    return g > S(0) && g < std::numeric_limits<S>::infinity() ? g * g : S(0);
  }

  // Best-first descent of the index. key(node, &k) returns false for a node
  // to skip and sets its priority k (smaller first); open(k) says whether a
  // node of priority k is still worth opening when it is popped (the bound
  // may have tightened since it was pushed); leaf(first, last) is called for
  // the segments of each level-0 node opened.
  template <class Key, class Open, class Leaf>
  void descend(Index nseg, Key&& key, Open&& open, Leaf&& leaf) const noexcept {
    struct Item {
      unsigned level;
      Index j;
      S k;
    };
    // Each opened node replaces itself with at most kFan children: the
    // stack never holds more than (kFan - 1) per level plus the top level.
    Item stack[(kFan - 1) * kMaxLevels + kFan + 1];
    int top = 0;
    // Push nodes [c0, c1) of `level`, the smallest priority on top.
    auto push = [&](unsigned level, Index c0, Index c1) {
      const int first = top;
      for (Index c = c0; c < c1; ++c) {
        S k{};
        if (!key(nodes_[level_begin_[level] + c], k)) continue;
        int at = top++;
        while (at > first && stack[at - 1].k < k) {
          stack[at] = stack[at - 1];
          --at;
        }
        stack[at] = {level, c, k};
      }
    };
    push(levels_ - 1, 0, level_size_[levels_ - 1]);
    while (top > 0) {
      const Item n = stack[--top];
      if (!open(n.k)) continue;
      if (n.level == 0) {
        leaf(n.j * kChunk, std::min(n.j * kChunk + kChunk, nseg) - 1);
        continue;
      }
      push(n.level - 1, n.j * kFan, std::min((n.j + 1) * kFan, level_size_[n.level - 1]));
    }
  }

  std::vector<Node> nodes_;
  std::vector<Block> blocks_;
  S block_len_{0};      // arc length of a block of blocks_ [m]
  S inv_block_len_{0};  // 1 / block_len_ [1/m]
  Index level_begin_[kMaxLevels]{};
  Index level_size_[kMaxLevels]{};
  unsigned levels_{0};
};

/// The index of a path with fixed storage: none (its paths are small, and
/// flash and RAM are saved); every search scans.
template <class S>
struct NoProjectionIndex {
  /// Always false: there is no index.
  bool built() const noexcept { return false; }
  /// Nothing to forget.
  void clear() noexcept {}
  /// Nothing to reserve.
  void reserve(Index) noexcept {}
  /// Nothing to build.
  void build(const PathArrays<S>&) noexcept {}
  /// Never called (built() is false): `best`.
  SegmentMatch<S> nearest(const PathArrays<S>&, const Vec2<S>&, S, S, SegmentMatch<S> best) const noexcept {
    return best;
  }
  /// Never called (built() is false).
  void nearest_in_s(NearestInArcLength<S>&) const noexcept {}
  /// Never called (built() is false): no certified answer.
  bool local_search(const PathArrays<S>&, const Vec2<S>&, S, const Vec2<S>&, Index, S, S,
                    SegmentMatch<S>&) const noexcept {
    return false;
  }
};

}  // namespace detail
}  // namespace pathctl
