// SPDX-License-Identifier: MIT
// pathctl - Polyline: the reference path type.
//
// A Polyline stores vertices with their cumulative arc length s, tangent
// heading theta, curvature kappa = d theta / ds and its derivative dkappa/ds.
// Positions between vertices are linear, heading and curvature are
// interpolated, and projection is exact onto the segments.
//
// The path interface that controllers use (any path type offering the same
// members works with every controller):
//   length(), direction(), size(), at(s, hint), project(point, hint, params),
//   front(), back(), vertex(i) (which of them each law needs: docs/concepts.md,
//   "The path interface"; each law checks its own with a static_assert).
// Every query is total (issue 46): an empty path, a non-finite point or an
// index past the end gives a defined, finite answer (Projection::valid).
//
// BasicPolyline<S, Storage> holds the geometry and the queries; the storage
// decides where the arrays live:
//   Polyline<S>          growable arrays on the heap (std::vector), with
//                        create() returning a Result with a detailed message;
//   StaticPolyline<S, N> fixed arrays of capacity N vertices inside the
//                        object (no heap, no std::string, no exceptions), for
//                        firmware; built with assign() / assign_samples() /
//                        generate(), which return a BuildStatus (a status and
//                        a static message).
// Both run the same code for building and for every query.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <string>
#include <vector>

#include "pathctl/core/angles.hpp"
#include "pathctl/core/scalar.hpp"
#include "pathctl/core/status.hpp"
#include "pathctl/core/types.hpp"
#include "pathctl/path/build_status.hpp"
#include "pathctl/path/curvature.hpp"
#include "pathctl/path/projection.hpp"
#include "pathctl/detail/path_storage.hpp"
#include "pathctl/detail/polyline_geometry.hpp"
#include "pathctl/detail/projection_index.hpp"

namespace pathctl {

/// A point on a path with its differential geometry.
template <class S>
struct PathPoint {
  S s{0};        ///< arc length from the start [m]
  S x{0};        ///< position x [m]
  S y{0};        ///< position y [m]
  S theta{0};    ///< tangent heading [rad]
  S kappa{0};    ///< curvature d theta / ds [1/m], positive turning left
  S dkappa{0};   ///< d kappa / ds [1/m^2]
  Index segment{0};  ///< index of the segment that holds the point

  /// Position as a vector [m].
  constexpr Vec2<S> position() const noexcept { return {x, y}; }
};

/// A vertex given with exact geometry (used by analytic shapes and splines).
template <class S>
struct PathSample {
  S x{0};       ///< position x [m]
  S y{0};       ///< position y [m]
  S theta{0};   ///< tangent heading [rad]
  S kappa{0};   ///< curvature [1/m]
  S dkappa{0};  ///< d kappa / ds [1/m^2]
};

/// Options for building a Polyline.
template <class S>
struct PolylineOptions {
  /// Consecutive points closer than this are merged [m].
  S min_spacing{std::is_same<S, float>::value ? S(1e-4) : S(1e-7)};
  /// Driving direction along the path.
  Direction direction{Direction::forward};
};

/// A planar path made of straight segments between vertices, over the
/// arrays of `Storage` (see Polyline and StaticPolyline).
template <class S, class Storage>
class BasicPolyline {
 public:
  /// An empty path (size() == 0).
  BasicPolyline() = default;

  /// Most vertices this path can hold (0: unbounded, heap storage).
  static constexpr Index capacity = Storage::capacity;

  /// Build this path in place from waypoints [m] (as Polyline::create):
  /// near-duplicates dropped, heading and curvature computed. Allocates only
  /// with heap storage (and not when reserve() made room). On failure the
  /// path is left empty; the result names the status, a static message and
  /// the offending waypoint.
  BuildStatus assign(const Vec2<S>* waypoints, Index n,
                     const PolylineOptions<S>& options = {}) noexcept(capacity != 0) {
    clear_all();
    if (capacity != 0 && n > capacity) return fail(Status::capacity_exceeded);
    v_.reserve(n);
    for (Index i = 0; i < n; ++i) {
      const auto& w = waypoints[i];
      if (!all_finite(w.x, w.y)) {
        return fail(Status::invalid_input, "a waypoint is not finite", i);
      }
      v_.push_back({w.x, w.y, S(0), S(0), S(0), S(0)});
    }
    return fail(finalize(n, options, /*exact_geometry=*/false));
  }

  /// Build this path in place from samples with exact heading, curvature and
  /// curvature derivative (as Polyline::create_from_samples). Same failure
  /// behaviour as assign().
  BuildStatus assign_samples(const PathSample<S>* samples, Index n,
                             const PolylineOptions<S>& options = {}) noexcept(capacity != 0) {
    clear_all();
    if (capacity != 0 && n > capacity) return fail(Status::capacity_exceeded);
    v_.reserve(n);
    for (Index i = 0; i < n; ++i) {
      const auto& w = samples[i];
      if (!all_finite(w.x, w.y, w.theta, w.kappa, w.dkappa)) {
        return fail(Status::invalid_input, "a sample is not finite", i);
      }
      v_.push_back({w.x, w.y, S(0), w.theta, w.kappa, w.dkappa});
    }
    return fail(finalize(n, options, /*exact_geometry=*/true));
  }

  /// Build this path in place from a generator of exact samples, without
  /// an intermediate buffer: `gen(sink)` calls `sink(const PathSample<S>&)`
  /// once per sample (sink returns false once the capacity is exhausted;
  /// the generator should then stop) and returns a BuildStatus of its own
  /// (for its parameter checks). Used by shapes:: and smooth_path.
  template <class Generator>
  BuildStatus generate(Generator&& gen, const PolylineOptions<S>& options = {}) noexcept(capacity != 0) {
    clear_all();
    // The generator's sink: sink(sample) appends one sample (false when the
    // storage is full: stop); sink.repeat(first, n) appends again the n
    // samples emitted from index `first` on (a closed shape's next lap: the
    // values a second sampling would give, without computing them).
    struct Sink {
      BasicPolyline& path;
      Index count{0};
      bool overflow{false}, bad{false};
      Index bad_index{npos};
      bool operator()(const PathSample<S>& w) noexcept(capacity != 0) {
        if (capacity != 0 && path.v_.size() >= capacity) {
          overflow = true;
          return false;
        }
        if (!all_finite(w.x, w.y, w.theta, w.kappa, w.dkappa)) {
          if (!bad) bad_index = count;
          bad = true;
        }
        ++count;
        path.v_.push_back({w.x, w.y, S(0), w.theta, w.kappa, w.dkappa});
        return true;
      }
      bool repeat(Index first, Index n) noexcept(capacity != 0) {
        if (first > count || n > count - first) return false;  // only samples already emitted
        for (Index i = 0; i < n; ++i) {
          const Vertex a = path.v_[first + i];  // a copy: the push may move the array
          if (!(*this)(PathSample<S>{a.x, a.y, a.theta, a.kappa, a.dkappa})) return false;
        }
        return true;
      }
    } sink{*this};
    const BuildStatus g = gen(sink);
    if (!g.ok()) {
      clear_all();
      return g;
    }
    if (sink.overflow) return fail(Status::capacity_exceeded);
    if (sink.bad) return fail(Status::invalid_input, "a sample is not finite", sink.bad_index);
    return fail(finalize(sink.count, options, /*exact_geometry=*/true));
  }

  /// Rebuild this path in place from samples with exact geometry (as
  /// create_from_samples, no validation message). Does not allocate when the
  /// path already holds, or reserve() made room for, that many samples; for
  /// planners that produce a new path every cycle. On failure the path is
  /// left empty and the status says why (empty_path, degenerate_path,
  /// invalid_input for non-finite samples).
  Status rebuild(const PathSample<S>* samples, Index n, const PolylineOptions<S>& options = {}) noexcept(capacity != 0) {
    return assign_samples(samples, n, options).status;
  }

  /// Make room for n vertices so that building does not allocate (no-op for
  /// fixed storage).
  void reserve(Index n) {
    v_.reserve(n);
    seg_.reserve(n);
    index_.reserve(n);
  }

  /// Number of vertices (0 for an empty path).
  Index size() const noexcept { return v_.size(); }
  /// Number of segments.
  Index segments() const noexcept { return v_.empty() ? 0 : v_.size() - 1; }
  /// True when the path has no segment.
  bool empty() const noexcept { return v_.size() < 2; }
  /// Total arc length [m].
  S length() const noexcept { return v_.empty() ? S(0) : v_.back().s; }
  /// Driving direction along this path.
  Direction direction() const noexcept { return direction_; }
  /// Set the driving direction.
  void set_direction(Direction d) noexcept {
    direction_ = d;
    id_ = fingerprint();
  }
  /// Identity of the path's content: a 64-bit fingerprint of its vertices
  /// and direction, computed when the path is built (0 only for an empty
  /// path). Controller states remember it and reset what they hold about a
  /// path (projection hints, virtual target, waypoint memory) when they are
  /// used on a path with another identity. Copies share the identity.
  std::uint64_t id() const noexcept { return id_; }
  /// Largest |kappa| over the vertices [1/m].
  S max_abs_curvature() const noexcept { return max_abs_kappa_; }

  /// Vertex i with its geometry; an index past the end gives the last
  /// vertex, and an empty path a zero PathPoint (s, position, geometry and
  /// segment 0).
  PathPoint<S> vertex(Index i) const noexcept {
    if (v_.empty()) {
      return {};
    }
    i = std::min(i, v_.size() - 1);
    const Vertex& a = v_[i];
    return {a.s, a.x, a.y, a.theta, a.kappa, a.dkappa, i + 1 < v_.size() ? i : (i > 0 ? i - 1 : 0)};
  }
  /// First vertex (a zero PathPoint for an empty path).
  PathPoint<S> front() const noexcept { return vertex(0); }
  /// Last vertex (a zero PathPoint for an empty path).
  PathPoint<S> back() const noexcept { return vertex(v_.size() - 1); }

  /// The point at arc length s [m], clamped to [0, length()]. Position is
  /// linear between vertices; heading and curvature are interpolated. The
  /// optional segment hint (for example the previous result's segment) makes
  /// the lookup O(1) for nearby s; without it the lookup is a binary search.
  PathPoint<S> at(S s, Index hint = npos) const noexcept {
    if (v_.empty()) {
      return {};
    }
    if (v_.size() == 1 || !is_finite(s)) {
      return vertex(0);
    }
    s = clamp(s, S(0), length());
    const Index i = locate(s, hint);
    return interpolate(i, s);
  }

  /// The curvature at arc length s [1/m], the value at(s, segment).kappa
  /// returns, without the rest of the point (heading, position). `segment`
  /// is the lookup's hint on entry (npos: none) and the segment holding s
  /// on return.
  S curvature_at(S s, Index& segment) const noexcept { return lerp_at<&Vertex::kappa>(s, segment); }
  /// d kappa / ds at arc length s [1/m^2], the value at(s, segment).dkappa
  /// returns; `segment` as for curvature_at.
  S curvature_rate_at(S s, Index& segment) const noexcept { return lerp_at<&Vertex::dkappa>(s, segment); }

  /// Project point p onto the path. The search covers an arc-length window
  /// around the caller-owned hint (so it never jumps across a crossing or to
  /// the far side of a U-turn) and falls back to a global search, pruned by
  /// the hierarchy of bounding capsules, when the robot is farther than
  /// params.reacquire_distance from the windowed match or the hint is not yet
  /// valid. The hint is updated. On an empty path, for a non-finite p, or
  /// for a p so far away that its squared distance overflows, the result is
  /// flagged `valid == false` (finite fields, see Projection::valid) and the
  /// hint is left unchanged.
  Projection<S> project(const Vec2<S>& p, ProjectionHint<S>& hint,
                        const ProjectionParams<S>& params = {}) const noexcept {
    return project_impl(p, hint, params, true);
  }

  /// A hint of this path at arc length s [m] (clamped to [0, length()]), as
  /// if the point at s had just been projected: the next project() searches
  /// the window around s. The way to start a projection from a known place
  /// (a hint built field by field lacks the path's identity and is
  /// discarded). An empty path or a non-finite s gives a cold hint.
  ProjectionHint<S> hint_at(S s) const noexcept {
    ProjectionHint<S> h;
    if (empty() || !is_finite(s)) {
      return h;
    }
    const PathPoint<S> q = at(s);
    h.s = q.s;
    h.segment = q.segment;
    h.position = q.position();
    h.valid = true;
    h.path = id_;
    return h;
  }

  /// project() without the Frenet errors: `lateral` and `along` are left 0
  /// (no sincos of the path heading), for a caller that needs only the
  /// point, arc length, distance, heading and curvature; the search, the
  /// hint and every other field are project()'s.
  Projection<S> project_point(const Vec2<S>& p, ProjectionHint<S>& hint,
                              const ProjectionParams<S>& params = {}) const noexcept {
    return project_impl(p, hint, params, false);
  }

 private:
  Projection<S> project_impl(const Vec2<S>& p, ProjectionHint<S>& hint, const ProjectionParams<S>& params,
                             bool errors) const noexcept {
    if (empty() || !all_finite(p.x, p.y)) {
      return unanswered(hint);
    }
    Candidate c;
    bool reacquired = false;
    // A hint made on another path, or one that is not finite, is discarded
    // (and reported: Projection::hint_discarded).
    const bool discarded =
        hint.valid && (hint.path != id_ || !all_finite(hint.s, hint.position.x, hint.position.y));
    if (discarded) {
      hint = ProjectionHint<S>{};
    }
    S far_travel = S(0);
    if (hint.valid) {
      c = window_search(p, hint, params);
      const S d_window = std::sqrt(c.d2);
      if (d_window > params.reacquire_distance) {
        const Candidate g = global_search(p, c);
        if (std::sqrt(g.d2) + params.reacquire_margin < d_window) {
          // A nearer part beyond the window: a jump of the progress. Never
          // backwards; within jump_reach ahead at once (a cut turn); farther
          // ahead at once when the window's match is farther than
          // jump_distance, else once the far part has stayed nearer for
          // jump_travel of motion (issue 39).
          const Candidate j = refine(p, nearest_in_s(p, std::sqrt(g.d2) + params.tie_margin, hint.s, g), params);
          bool take = true;
          if (params.keep_place) {
            const S s_j = arc_length_of(j);
            if (s_j < hint.s - std::max(params.window_back, S(0))) {
              take = false;  // never backwards
            } else if (s_j > hint.s + std::max(params.jump_reach, S(0)) && !(d_window > params.jump_distance)) {
              // The motion since the far part became nearer: the step that
              // made it nearer does not count (a localisation jump is no
              // travel); a positive far_travel marks the count as started.
              const S moved = std::hypot(p.x - hint.position.x, p.y - hint.position.y);
              const bool counting = hint.far_travel > S(0) && is_finite(hint.far_travel);
              far_travel = counting ? hint.far_travel + (is_finite(moved) ? moved : S(0)) : tiny<S>();
              take = far_travel >= params.jump_travel;
            }
          }
          if (take) {
            c = j;
            reacquired = true;
            far_travel = S(0);
          }
        }
      }
    } else {
      // First acquisition: among near-equal candidates (overlaid laps, the
      // crossing of a figure eight) take the one earliest along the path.
      const Candidate g = global_search(p, Candidate{});
      c = refine(p, nearest_in_s(p, std::sqrt(g.d2) + params.tie_margin, S(0), g), params);
    }
    if (!found(c)) {
      Projection<S> none = unanswered(hint);  // every squared distance overflowed
      none.hint_discarded = discarded;
      return none;
    }
    Projection<S> best = finish(p, c, errors);
    best.reacquired = reacquired;
    best.hint_discarded = discarded;
    hint.s = best.s;
    hint.segment = best.segment;
    hint.position = p;
    hint.valid = true;
    hint.path = id_;
    hint.far_travel = far_travel;
    return best;
  }

 public:

  /// The globally closest point (no hint, no tie-breaking): a scan of every
  /// segment, pruned by the hierarchy of bounding capsules. Flagged
  /// `valid == false` as project() is (empty path, non-finite or overflowing p).
  Projection<S> project_global(const Vec2<S>& p) const noexcept {
    const ProjectionHint<S> none{};
    if (empty() || !all_finite(p.x, p.y)) {
      return unanswered(none);
    }
    const Candidate c = global_search(p, Candidate{});
    return found(c) ? finish(p, c) : unanswered(none);
  }

  /// Sum of |kappa| sampled every `spacing` metres over [s0, s0 + lookahead],
  /// the discrete curvature measure of eq. 3.6 made independent of how densely
  /// this path is sampled.
  /// At most detail::kMaxCurvatureSamples samples are evaluated (see there).
  S curvature_sum(S s0, S lookahead, S spacing, Index hint = npos) const noexcept {
    return detail::curvature_sum(*this, s0, lookahead, spacing, hint);
  }

  /// Vertex positions [m] (for drawing and export; allocates).
  std::vector<Vec2<S>> points() const {
    std::vector<Vec2<S>> out;
    out.reserve(v_.size());
    for (const auto& a : v_) {
      out.push_back({a.x, a.y});
    }
    return out;
  }

  /// Marker for "no hint".
  static constexpr Index npos = static_cast<Index>(-1);

 private:
  using Vertex = detail::PathVertex<S>;
  using Segment = detail::PathSegment<S>;
  using Candidate = detail::SegmentMatch<S>;
  // The projection index: heap storage only (see detail/projection_index.hpp).
  using IndexType = std::conditional_t<capacity == 0, detail::ProjectionIndex<S>, detail::NoProjectionIndex<S>>;

  // Longest window each way (segments) that the windowed search scans
  // linearly instead of through the index.
  static constexpr Index kLinearWindow = 24;
  // Fewest segments in the window (estimated) for the certified local
  // search: below it a scan is cheaper than the search and its proof.
  static constexpr Index kLocalMin = 12;

  // The failure result for st (the path is emptied), or success.
  BuildStatus fail(Status st, const char* message = nullptr, Index index = npos) noexcept {
    if (st == Status::ok) return {};
    clear_all();
    return {st, message ? message : detail::build_message(st), index};
  }

  // Complete a build from the `given` raw vertices in v_ (x, y and, with
  // exact geometry, theta/kappa/dkappa): drop consecutive near-duplicates in
  // place, then arc length, segments, geometry, boxes and identity.
  Status finalize(Index given, const PolylineOptions<S>& opt, bool exact_geometry) noexcept(capacity != 0) {
    direction_ = opt.direction;
    if (!is_finite(opt.min_spacing)) {
      clear_all();
      return Status::invalid_params;
    }
    if (given == 0) {
      clear_all();
      return Status::empty_path;
    }
    const S min_d2 = sq(std::max(opt.min_spacing, S(0)));
    Index kept = 0;
    for (Index k = 0; k < v_.size(); ++k) {
      if (kept > 0 && sq(v_[k].x - v_[kept - 1].x) + sq(v_[k].y - v_[kept - 1].y) <= min_d2) {
        continue;  // drop consecutive (near-)duplicates
      }
      v_[kept++] = v_[k];
    }
    v_.resize(kept);
    if (v_.size() < 2) {
      clear_all();
      return Status::degenerate_path;
    }
    const Index n = v_.size();
    seg_.resize(n - 1);
    // Cumulative arc length in double-width accumulation to keep float paths
    // accurate over hundreds of metres.
    double acc = 0.0;
    for (Index i = 0; i + 1 < n; ++i) {
      const S dx = v_[i + 1].x - v_[i].x, dy = v_[i + 1].y - v_[i].y;
      const S len = std::hypot(dx, dy);
      seg_[i] = {dx / len, dy / len, len, S(1) / len};
      v_[i].s = static_cast<S>(acc);
      acc += static_cast<double>(len);
    }
    v_[n - 1].s = static_cast<S>(acc);
    if (!exact_geometry) {
      compute_geometry();
    }
    // Finite waypoints can still overflow: a segment of 2e308 m, an arc
    // length beyond the scalar's range, a Menger curvature of inf / inf.
    bool finite_geometry = is_finite(v_[n - 1].s);
    for (Index i = 0; finite_geometry && i + 1 < n; ++i) {
      finite_geometry = all_finite(seg_[i].len, seg_[i].inv_len, seg_[i].ux, seg_[i].uy) && seg_[i].len > S(0);
    }
    for (Index i = 0; finite_geometry && i < n; ++i) {
      finite_geometry = all_finite(v_[i].theta, v_[i].kappa, v_[i].dkappa);
    }
    if (!finite_geometry) {
      clear_all();
      return Status::invalid_input;
    }
    max_abs_kappa_ = S(0);
    for (const auto& a : v_) {
      max_abs_kappa_ = std::max(max_abs_kappa_, std::abs(a.kappa));
    }
    index_.build(arrays());
    id_ = fingerprint();
    return Status::ok;
  }

  // The identity of the vertices and the direction (see id()).
  std::uint64_t fingerprint() const noexcept { return v_.empty() ? 0 : detail::path_fingerprint(&v_[0], v_.size(), direction_); }

  void clear_all() noexcept {
    v_.clear();
    seg_.clear();
    index_.clear();
    id_ = 0;
  }

  // Heading, curvature and its derivative from positions only.
  void compute_geometry() noexcept { detail::vertex_geometry(&v_[0], &seg_[0], v_.size()); }

  // The vertices and segments as the searches read them (a path with a segment).
  detail::PathArrays<S> arrays() const noexcept { return {&v_[0], &seg_[0], seg_.size(), length()}; }

  // Segment index i with v_[i].s <= s <= v_[i+1].s.
  Index locate(S s, Index hint) const noexcept { return arrays().locate(s, hint); }

  // One field of the vertices interpolated at arc length s as at() does
  // (clamped s, located from the hint `segment`, which is updated).
  template <S Vertex::*F>
  S lerp_at(S s, Index& segment) const noexcept {
    if (v_.size() < 2 || !is_finite(s)) {
      segment = 0;
      return v_.empty() ? S(0) : v_[0].*F;
    }
    s = clamp(s, S(0), length());
    const Index i = locate(s, segment);
    segment = i;
    const Vertex& a = v_[i];
    const S t = fraction(i, s);
    return a.*F + t * (v_[i + 1].*F - a.*F);
  }

  // Where arc length s lies along segment i, in [0, 1].
  S fraction(Index i, S s) const noexcept { return clamp((s - v_[i].s) / seg_[i].len, S(0), S(1)); }

  PathPoint<S> interpolate(Index i, S s) const noexcept {
    const Vertex& a = v_[i];
    const Vertex& b = v_[i + 1];
    const S t = fraction(i, s);
    PathPoint<S> q;
    q.s = s;
    q.x = a.x + t * (b.x - a.x);
    q.y = a.y + t * (b.y - a.y);
    q.theta = wrap_angle(a.theta + t * angle_diff(b.theta, a.theta));
    q.kappa = a.kappa + t * (b.kappa - a.kappa);
    q.dkappa = a.dkappa + t * (b.dkappa - a.dkappa);
    q.segment = i;
    return q;
  }

  // Closest point on segment i to p.
  Candidate on_segment(const Vec2<S>& p, Index i) const noexcept { return arrays().on_segment(p, i); }

  Candidate window_search(const Vec2<S>& p, const ProjectionHint<S>& hint,
                          const ProjectionParams<S>& params) const noexcept {
    const Index nseg = seg_.size();
    Index start = std::min(hint.segment, nseg - 1);
    // The hint's segment may be stale if the caller edited the hint; relocate.
    if (!(v_[start].s <= hint.s + tiny<S>() && hint.s <= v_[start + 1].s + tiny<S>())) {
      start = locate(clamp(hint.s, S(0), length()), npos);
    }
    const S s_lo = hint.s - std::max(params.window_back, S(0));
    // How far the point moved since the hint [m] (inf if its square
    // overflows: then no motion term).
    const S moved = std::sqrt(sq(p.x - hint.position.x) + sq(p.y - hint.position.y));
    const S s_hi = hint.s + std::max(params.window_ahead, S(0)) +
                   std::max(params.motion_gain, S(0)) * (is_finite(moved) ? moved : S(0));
    if (indexed()) {
      // A window of more than kLocalMin segments (estimated from the hint's
      // segment) is worth the certified local search; a shorter one is
      // scanned at once.
      Candidate local;
      if ((s_hi - s_lo) * seg_[start].inv_len > S(kLocalMin) &&
          index_.local_search(arrays(), p, hint.s, hint.position, start, std::min(s_lo, v_[start].s),
                              std::max(s_hi, v_[start].s), local)) {
        return local;
      }
    }
    // The window's segments: from the last one starting at or before s_lo
    // (or the first) to the first one after the hint's that starts beyond
    // s_hi (or the last); the hint's segment is always in it. A window of
    // up to kLinearWindow segments each way is scanned in path order (the
    // common case at centimetre spacing); a longer one (dense paths, large
    // motions) is searched through the index.
    // A path without an index (fixed storage, short heap paths) always
    // scans: its paths are small (and for firmware one search routine less
    // is flash saved).
    const Index cap = indexed() ? kLinearWindow : nseg;
    Index lo = start, hi = start;
    Index count = 0;
    while (lo > 0 && v_[lo].s > s_lo && count < cap) {
      --lo;
      ++count;
    }
    bool linear = !(lo > 0 && v_[lo].s > s_lo);
    for (count = 0; linear; ++count) {
      if (hi + 1 >= nseg || (v_[hi].s > s_hi && hi > start)) break;
      if (count >= cap) linear = false;
      else ++hi;
    }
    Candidate best;
    if (linear) {
      for (Index i = lo; i <= hi; ++i) {
        const Candidate c = on_segment(p, i);
        // Strict < keeps the earliest segment on ties, so the projection
        // does not skip ahead at vertices.
        if (c.d2 < best.d2) best = c;
      }
    } else if (indexed()) {
      best = index_.nearest(arrays(), p, std::min(s_lo, v_[start].s), std::max(s_hi, v_[start].s), on_segment(p, start));
    }
    return best;
  }

  // The nearest point of the whole path (ties: the lower index). Fixed
  // storage (firmware paths, at most `capacity` vertices) scans every
  // segment and keeps no index: less flash and RAM, and a bounded cost
  // that is paid on the first call and on re-acquisition only.
  Candidate global_search(const Vec2<S>& p, Candidate best) const noexcept {
    if (!indexed()) {
      for (Index i = 0; i < seg_.size(); ++i) {
        const Candidate c = on_segment(p, i);
        if (c.d2 < best.d2 || (c.d2 == best.d2 && c.seg < best.seg)) best = c;
      }
      return best;
    } else {
      const S inf = std::numeric_limits<S>::infinity();
      return index_.nearest(arrays(), p, -inf, inf, best);
    }
  }

  // Among the segments within distance `limit` of p, the candidate whose arc
  // length is closest to s_ref (ties: the lower segment index). `fallback`
  // if none.
  Candidate nearest_in_s(const Vec2<S>& p, S limit, S s_ref, const Candidate& fallback) const noexcept {
    detail::NearestInArcLength<S> q(arrays(), p, limit, s_ref, fallback);
    if (indexed()) {
      index_.nearest_in_s(q);
    } else {
      q.consider(0, seg_.size() - 1);  // no index: one scan of a small path (first call, re-acquisition)
    }
    return q.best;
  }

  // The local minimum of the distance around a tie-broken candidate: a
  // window search a few tie margins wide centred on it.
  Candidate refine(const Vec2<S>& p, const Candidate& c, const ProjectionParams<S>& params) const noexcept {
    ProjectionHint<S> h;
    h.s = v_[c.seg].s + c.t * seg_[c.seg].len;
    h.segment = c.seg;
    h.position = p;
    h.valid = true;
    ProjectionParams<S> local = params;
    local.window_back = local.window_ahead = S(2) * params.tie_margin;
    return window_search(p, h, local);
  }

  // True when the projection index (capsule hierarchy and turning blocks)
  // was built: heap storage with at least detail::kIndexMinSegments
  // segments. Constant false for fixed storage, so its searches compile to
  // the scans alone.
  bool indexed() const noexcept { return index_.built(); }

  // Arc length of a candidate [m].
  S arc_length_of(const Candidate& c) const noexcept { return arrays().arc_length_of(c); }

  // True when a search found a segment at a representable squared distance
  // (false when every one overflowed and the start value was kept).
  static bool found(const Candidate& c) noexcept { return c.d2 < std::numeric_limits<S>::max(); }

  // The answer to a query that has none (empty path, non-finite or
  // overflowing point): flagged invalid, finite, at the arc length of a hint
  // that belongs to this path (else at the start), errors and distance 0.
  Projection<S> unanswered(const ProjectionHint<S>& hint) const noexcept {
    Projection<S> r;
    if (v_.empty()) {
      return r;
    }
    const bool own = hint.valid && hint.path == id_ && is_finite(hint.s);
    const PathPoint<S> q = at(own ? hint.s : S(0), own ? hint.segment : npos);
    r.s = q.s;
    r.point = q.position();
    r.theta = q.theta;
    r.kappa = q.kappa;
    r.dkappa = q.dkappa;
    r.segment = q.segment;
    return r;
  }

  Projection<S> finish(const Vec2<S>& p, const Candidate& c, bool errors = true) const noexcept {
    const Index i = c.seg;
    const S s = v_[i].s + c.t * seg_[i].len;
    const PathPoint<S> q = interpolate(i, s);
    Projection<S> r;
    r.s = q.s;
    r.point = {v_[i].x + c.t * seg_[i].len * seg_[i].ux, v_[i].y + c.t * seg_[i].len * seg_[i].uy};
    r.theta = q.theta;
    r.kappa = q.kappa;
    r.dkappa = q.dkappa;
    r.segment = i;
    if (errors) {
      const S ex = p.x - r.point.x, ey = p.y - r.point.y;
      const S ct = std::cos(q.theta), st = std::sin(q.theta);
      r.along = ct * ex + st * ey;
      r.lateral = -st * ex + ct * ey;
    }
    r.distance = std::sqrt(c.d2);
    r.valid = true;
    return r;
  }

  static constexpr Index kVertexCap = Storage::capacity;
  typename Storage::template array<Vertex, kVertexCap> v_;
  typename Storage::template array<Segment, kVertexCap> seg_;
  IndexType index_;
  Direction direction_{Direction::forward};
  S max_abs_kappa_{0};
  std::uint64_t id_{0};
};

/// A path on the heap (std::vector storage), the type that host code, the
/// simulator and the tools use. create() and create_from_samples() return a
/// Result whose message names the offending waypoint and the numbers.
template <class S>
class Polyline : public BasicPolyline<S, detail::HeapStorage> {
 public:
  /// An empty path (size() == 0). Use create() to build a real one.
  Polyline() = default;

  /// Build a path from waypoints [m]. Consecutive near-duplicates are dropped;
  /// heading, curvature (Menger curvature, exact on circles for any spacing)
  /// and its derivative are computed. Fails with a message when fewer than two
  /// distinct finite points remain.
  static Result<Polyline> create(const std::vector<Vec2<S>>& waypoints,
                                 const PolylineOptions<S>& options = {}) {
    Polyline p;
    const BuildStatus st = p.assign(waypoints.data(), waypoints.size(), options);
    if (!st) {
      return build_error(st, waypoints.size(), options, "waypoint");
    }
    return p;
  }

  /// Build a path from samples whose heading, curvature and curvature
  /// derivative are known exactly (analytic shapes, splines). Positions are
  /// connected by straight segments; near-duplicates are dropped.
  static Result<Polyline> create_from_samples(const std::vector<PathSample<S>>& samples,
                                              const PolylineOptions<S>& options = {}) {
    Polyline p;
    const BuildStatus st = p.assign_samples(samples.data(), samples.size(), options);
    if (!st) {
      return build_error(st, samples.size(), options, "sample");
    }
    return p;
  }

 private:
  static Error build_error(const BuildStatus& st, Index given, const PolylineOptions<S>& opt, const char* noun) {
    if (st.status == Status::degenerate_path) {
      return make_error(st.status, "fewer than two distinct points (" + std::to_string(given) +
                                       " given, all within " + std::to_string(opt.min_spacing) +
                                       " m of their predecessor)");
    }
    if (st.index != Polyline::npos) {  // the input named by st.index is not finite
      return make_error(st.status, std::string(noun) + " " + std::to_string(st.index) + " is not finite");
    }
    return make_error(st.status, st.message);
  }
};

/// A path over inline storage for at most N vertices: no heap, no
/// std::string, no exceptions, for firmware. Build it with assign(),
/// assign_samples() or generate() (shapes:: and smooth_path write into it);
/// every controller accepts it wherever it accepts a Polyline. Memory:
/// about N * 11 scalars (vertices, segments, index nodes) inside the object.
template <class S, Index N>
using StaticPolyline = BasicPolyline<S, detail::FixedStorage<N>>;

}  // namespace pathctl
