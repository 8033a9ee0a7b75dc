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
#include <cstring>
#include <limits>
#include <type_traits>
#include <string>
#include <vector>

#include "pathctl/core/angles.hpp"
#include "pathctl/core/scalar.hpp"
#include "pathctl/core/status.hpp"
#include "pathctl/core/types.hpp"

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

/// Parameters of the windowed projection.
template <class S>
struct ProjectionParams {
  /// Arc length behind the hint that the windowed search may go back [m].
  S window_back{S(0.3)};
  /// Arc length ahead of the hint that the windowed search always covers [m].
  /// The window grows by `motion_gain` times the distance the queried point
  /// moved since the previous call, so fast robots and slow loops are covered
  /// (the projection moves at most m / (1 - d kappa) for a motion m).
  S window_ahead{S(0.6)};
  /// Growth of the forward window per metre of motion since the last call [-].
  /// The window is searched through the path's hierarchy of bounding
  /// capsules, so its cost does not grow with the vertices it spans.
  S motion_gain{S(3)};
  /// When the windowed match is farther than this from the robot, a global
  /// search runs [m].
  S reacquire_distance{S(1.0)};
  /// The global match replaces the windowed one only when it is closer by at
  /// least this margin [m] (hysteresis against flicker near crossings).
  S reacquire_margin{S(0.5)};
  /// Keep the place through a loss (issue 39): with true, a global match
  /// beyond the window (a jump of the progress) is never taken backwards,
  /// and one farther ahead than jump_reach only as jump_distance and
  /// jump_travel say. false (the default for now) takes any match nearer by
  /// reacquire_margin at once, as before: turning it on changes the scores
  /// of oscillating and lost runs in the comparison tables
  /// (docs/concepts.md, "Projection").
  bool keep_place{false};
  /// With keep_place: a global match at most this far ahead of the hint in
  /// arc length [m] is reachable from the last progress (the robot cut a
  /// turn) and taken at once. A match farther ahead skips path the robot has
  /// not driven.
  S jump_reach{S(20.0)};
  /// With keep_place: a match beyond jump_reach is taken at once only when
  /// the windowed match is farther than this [m]: the robot has really left
  /// its part of the path (a localisation jump).
  S jump_distance{S(3.0)};
  /// With keep_place: otherwise the far part must stay nearer (by
  /// reacquire_margin, with the windowed match beyond reacquire_distance)
  /// while the queried point moves this far [m], the step aside included,
  /// before the progress jumps to it:
  /// a robot pushed towards another pass of its path (the end of a
  /// near-closed loop beside its start, the next turn of a spiral) steers
  /// back to its own progress instead of skipping the path between.
  S jump_travel{S(3.0)};
  /// Global searches treat matches within this distance of the best one as
  /// ties and take the one nearest in arc length to the hint (to s = 0 on the
  /// first call), so overlaid laps and crossings resolve to progress [m].
  S tie_margin{S(0.25)};
};

/// Caller-owned state of the windowed projection: the last projection.
template <class S>
struct ProjectionHint {
  S s{0};              ///< arc length of the last projection [m]
  Index segment{0};    ///< segment of the last projection
  Vec2<S> position{};  ///< the point projected last time [m]
  bool valid{false};   ///< false until the first projection
  /// Identity (Polyline::id()) of the path the hint was made on; a hint
  /// used on another path is discarded, the projection starts afresh and
  /// says so (Projection::hint_discarded). A hint for a chosen arc length
  /// comes from the path: Polyline::hint_at(s).
  std::uint64_t path{0};
  /// How far the queried point has moved [m] while a part of the path
  /// beyond the window has been nearer than the windowed match (see
  /// ProjectionParams::jump_travel); 0 otherwise.
  S far_travel{0};
};

/// Result of projecting a point onto a path.
template <class S>
struct Projection {
  S s{0};            ///< arc length of the closest point [m]
  Vec2<S> point{};   ///< closest point on the path [m]
  S theta{0};        ///< path heading at the closest point [rad]
  S kappa{0};        ///< path curvature at the closest point [1/m]
  S dkappa{0};       ///< d kappa / ds at the closest point [1/m^2]
  S lateral{0};      ///< signed lateral error, positive left of the path [m]
  S along{0};        ///< along-track offset in the path frame (non-zero beyond the ends) [m]
  S distance{0};     ///< Euclidean distance to the closest point [m]
  Index segment{0};  ///< segment holding the closest point
  bool reacquired{false};  ///< true when the global search supplied the result
  /// True when the call was given a hint marked valid that does not belong
  /// to this path (made on another path, or by hand without the path's
  /// identity: use Polyline::hint_at) or that is not finite: the hint was
  /// dropped and this answer is a cold acquisition (global search, earliest
  /// near-tie along the path).
  bool hint_discarded{false};
  /// True when the fields describe the closest point of a non-empty path to
  /// the queried point. False for an empty path, a non-finite query point, or
  /// one so far away that its squared distance overflows: every field is then
  /// still finite (the point, heading and curvature of the hint's arc length,
  /// or of the path's start; lateral, along and distance 0) and the hint is
  /// left as it was.
  bool valid{false};
};

namespace detail {

/// Most samples a curvature sum evaluates. Beyond it the samples are spread
/// evenly over the look-ahead and the sum is scaled by (samples wanted /
/// samples taken), so the cost is bounded whatever the look-ahead and the
/// spacing (a 1e17 m path, a 1e-9 m spacing); a scaled sum beyond the
/// scalar's range is its largest finite value.
constexpr Index kMaxCurvatureSamples = 4096;

/// Most samples a generated path (shapes::, smooth_path) may have; a larger
/// request (length / spacing) fails with Status::invalid_params before any
/// count is converted to an integer or any memory is sized from it.
constexpr double kMaxGeneratedSamples = 2e6;

/// Which interpolated field path_curvature reads.
enum class CurvatureField { kappa, dkappa };

/// The curvature kappa [1/m] or its derivative dkappa [1/m^2] (F) at arc
/// length s of any path type: through its curvature_at / curvature_rate_at
/// (s, segment) when it has them (BasicPolyline: the value at() returns,
/// without the heading and position), else through at(s, segment).
/// `segment` is the lookup's hint and is updated to the segment found;
/// pass 0 as the last argument (it selects this overload when it exists).
template <CurvatureField F, class Path, class S>
inline auto path_curvature(const Path& path, S s, Index& segment, int) noexcept
    -> decltype(path.curvature_at(s, segment) + path.curvature_rate_at(s, segment)) {
  return F == CurvatureField::kappa ? path.curvature_at(s, segment) : path.curvature_rate_at(s, segment);
}
/// Fallback of path_curvature for path types with at() only.
template <CurvatureField F, class Path, class S>
inline S path_curvature(const Path& path, S s, Index& segment, long) noexcept {
  const auto q = path.at(s, segment);
  segment = q.segment;
  return F == CurvatureField::kappa ? q.kappa : q.dkappa;
}

/// Sum of |kappa| sampled every `spacing` metres over [s0, s0 + lookahead]
/// (clipped to the path), the discrete curvature measure of eq. 3.6. The
/// sample count is computed in integers before the loop starts. Works on any
/// path type with length() and at(s, hint).
template <class Path, class S>
inline S curvature_sum(const Path& path, S s0, S lookahead, S spacing, Index hint) noexcept {
  if (path.empty() || !all_finite(s0, lookahead, spacing) || !(spacing > S(0)) || !(lookahead > S(0))) {
    return S(0);
  }
  const S a = clamp(s0, S(0), path.length());
  const S b = std::min(a + lookahead, path.length());
  const double span = static_cast<double>(b - a) / static_cast<double>(spacing);
  // Samples at a, a + spacing, ... up to b, with a rounding allowance of the
  // scalar's precision (0.5 / 0.1 is 4.99999992 in float).
  const double eps = 64.0 * static_cast<double>(std::numeric_limits<S>::epsilon());
  const double wanted = std::floor(span + eps * (span + 1.0)) + 1.0;
  // Every sample wanted, or kMaxCurvatureSamples spread evenly (wanted may
  // be inf for a denormal spacing: never converted to an integer then).
  const bool all_samples = wanted <= static_cast<double>(kMaxCurvatureSamples);
  const Index n = all_samples ? static_cast<Index>(wanted) : kMaxCurvatureSamples;
  const S step = all_samples ? spacing : (b - a) / S(n - 1);
  S sum = S(0);
  Index h = hint;
  for (Index k = 0; k < n; ++k) {
    sum += std::abs(path_curvature<CurvatureField::kappa>(path, a + S(k) * step, h, 0));
  }
  if (all_samples || sum == S(0)) {
    return sum;
  }
  // Scaled to the samples wanted; a count beyond any scalar (a denormal
  // spacing) gives the largest finite sum, never inf or 0 x inf.
  const double scaled = static_cast<double>(sum) * (wanted / static_cast<double>(n));
  return static_cast<S>(std::min(scaled, static_cast<double>(std::numeric_limits<S>::max())));
}

}  // namespace detail

/// Outcome of building a path in place: a status, a static message and the
/// index of the offending input. Allocates nothing (firmware-safe).
struct BuildStatus {
  Status status{Status::ok};  ///< Status::ok or why the build failed
  const char* message{""};    ///< static text saying what was wrong ("" when ok)
  Index index{static_cast<Index>(-1)};  ///< offending waypoint/sample, or Index(-1) when none
  /// True when the build succeeded.
  constexpr bool ok() const noexcept { return status == Status::ok; }
  /// True when the build succeeded.
  constexpr explicit operator bool() const noexcept { return ok(); }
};

namespace detail {

/// Segments held by a leaf node of a path's projection index.
constexpr Index kIndexChunk = 16;
/// Fewest segments for which a heap path builds its projection index
/// (build_index): below it every search scans the path, which costs less
/// than building the index (docs/benchmarks.md, "Path construction").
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

/// A vector-like array of fixed capacity Cap stored inline (no heap). Only
/// the members that BasicPolyline uses; callers check capacity() first.
template <class T, Index Cap>
class FixedArray {
 public:
  /// Number of elements.
  Index size() const noexcept { return n_; }
  /// Fixed capacity.
  static constexpr Index capacity() noexcept { return Cap; }
  /// True when there is no element.
  bool empty() const noexcept { return n_ == 0; }
  /// Remove every element.
  void clear() noexcept { n_ = 0; }
  /// No-op: the capacity is fixed.
  void reserve(Index) noexcept {}
  /// Set the size to n (<= Cap; larger values are cut to Cap).
  void resize(Index n) noexcept { n_ = n < Cap ? n : Cap; }
  /// Append; ignored when full (callers check the capacity first).
  void push_back(const T& v) noexcept {
    if (n_ < Cap) data_[n_++] = v;
  }
  /// Element i.
  T& operator[](Index i) noexcept { return data_[i]; }
  /// Element i.
  const T& operator[](Index i) const noexcept { return data_[i]; }
  /// Last element. Requires !empty().
  T& back() noexcept { return data_[n_ - 1]; }
  /// Last element. Requires !empty().
  const T& back() const noexcept { return data_[n_ - 1]; }
  /// First element.
  const T* begin() const noexcept { return data_; }
  /// One past the last element.
  const T* end() const noexcept { return data_ + n_; }

 private:
  T data_[Cap > 0 ? Cap : 1]{};
  Index n_{0};
};

/// Storage of Polyline: growable std::vector arrays (unbounded capacity).
struct HeapStorage {
  /// Array type for elements T; the capacity hint is unused.
  template <class T, Index Cap>
  using array = std::vector<T>;
  /// 0: no fixed capacity.
  static constexpr Index capacity = 0;
};

/// Storage of StaticPolyline: inline arrays for at most N vertices.
template <Index N>
struct FixedStorage {
  static_assert(N >= 2, "pathctl: a StaticPolyline needs room for at least two vertices");
  /// Array type for elements T with capacity Cap.
  template <class T, Index Cap>
  using array = FixedArray<T, Cap>;
  /// Most vertices a path can hold.
  static constexpr Index capacity = N;
};

/// The static message for a failed path build.
inline const char* build_message(Status st) noexcept {
  switch (st) {
    case Status::ok: return "";
    case Status::empty_path: return "no waypoints given";
    case Status::invalid_params: return "PolylineOptions::min_spacing must be finite";
    case Status::capacity_exceeded: return "more points than the path's fixed capacity";
    case Status::degenerate_path: return "fewer than two distinct points (all within min_spacing of their predecessor)";
    case Status::invalid_input:
      return "the waypoints' geometry overflows: a segment length, the arc length or a curvature is not finite "
             "(coordinates too large or too close together)";
    default: return "the path could not be built";
  }
}

}  // namespace detail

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
    nodes_.reserve(detail::index_nodes(n));
    blocks_.reserve(n + 1);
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
              const S moved = std::hypot(p.x - hint.position.x, p.y - hint.position.y);
              far_travel = (is_finite(hint.far_travel) ? hint.far_travel : S(0)) + (is_finite(moved) ? moved : S(0));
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
  struct Vertex {
    S x, y, s, theta, kappa, dkappa;
  };
  struct Segment {
    S ux, uy;  // unit direction
    S len;     // length [m]
    S inv_len; // 1 / length [1/m]
  };
  // A node of the projection index: the capsule (chord ab with radius r)
  // that holds a run of consecutive vertices, and the arc lengths just
  // outside the run (of the vertex before its first one, -inf for the
  // first node; of its last vertex) for window and arc-length tests.
  struct Node {
    S ax, ay, bx, by;  // chord from the run's first to its last vertex [m]
    S inv_len2;        // 1 / |b - a|^2, 0 for a point [1/m^2]
    S r;               // every vertex of the run lies within r of the chord [m]
    S s_before;        // arc length of the vertex before the run [m]
    S s_last;          // arc length of the run's last vertex [m]
  };
  struct Candidate {
    S d2{std::numeric_limits<S>::max()};
    Index seg{0};
    S t{0};  // fraction along the segment
  };
  // Turning bounds over the arc-length block [b L, (b + 1) L) of the path
  // (L = block_len_), for the certified local search (see local_search):
  // the vertices whose arc length falls in the block, and the segments
  // that overlap it.
  struct Block {
    S k{0};     // max over its vertices of |turn| / (shorter adjacent segment) [1/m]
    S phi{0};   // max |turn| at one of its vertices [rad]
    S lmax{0};  // longest segment overlapping the block [m]
  };
  // The bounds of two blocks together (the larger of each).
  static Block merged(const Block& a, const Block& b) noexcept {
    return {std::max(a.k, b.k), std::max(a.phi, b.phi), std::max(a.lmax, b.lmax)};
  }
  // The projection index: a hierarchy of bounding capsules over runs of
  // consecutive segments. A node of level 0 holds kChunk segments (both
  // end vertices included); a node of level k + 1 holds kFan nodes of level
  // k; the top level has at most kFan nodes. Level k lives in nodes_ from
  // level_begin_[k]. A capsule hugs a smooth path far more tightly than an
  // axis-aligned box (its radius is the chord's sagitta, kappa L^2 / 8), so
  // a query that descends nearest-first and skips every node farther than
  // the best match so far opens about one node per level: a windowed search
  // costs O(log N) node tests whatever the vertex density, and a global
  // search is sub-linear.
  static constexpr Index kChunk = detail::kIndexChunk;
  static constexpr Index kFan = detail::kIndexFan;
  // Most levels of the index (heap storage only): kChunk * kFan^19
  // segments, beyond any memory.
  static constexpr unsigned kMaxLevels = 20;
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
    build_index();
    id_ = fingerprint();
    return Status::ok;
  }

  // FNV-1a style mix of the vertices' bit patterns and the direction.
  std::uint64_t fingerprint() const noexcept {
    if (v_.empty()) return 0;
    std::uint64_t h = 1469598103934665603ULL ^ static_cast<std::uint64_t>(v_.size());
    auto mix = [&h](S value) {
      std::uint64_t bits = 0;
      std::memcpy(&bits, &value, sizeof(S));
      h = (h ^ bits) * 1099511628211ULL;
      h ^= h >> 29;
    };
    for (const auto& a : v_) {
      mix(a.x);
      mix(a.y);
    }
    h = (h ^ static_cast<std::uint64_t>(direction_ == Direction::forward ? 1 : 2)) * 1099511628211ULL;
    return h == 0 ? 1 : h;
  }

  void clear_all() noexcept {
    v_.clear();
    seg_.clear();
    nodes_.clear();
    blocks_.clear();
    block_len_ = inv_block_len_ = S(0);
    levels_ = 0;
    id_ = 0;
  }

  // Heading, curvature and its derivative from positions only.
  void compute_geometry() noexcept {
    const Index n = v_.size();
    auto seg_heading = [&](Index i) { return std::atan2(seg_[i].uy, seg_[i].ux); };
    v_[0].theta = seg_heading(0);
    v_[n - 1].theta = seg_heading(n - 2);
    for (Index i = 1; i + 1 < n; ++i) {
      const S h0 = seg_[i - 1].len, h1 = seg_[i].len;
      const S t0 = seg_heading(i - 1);
      const S turn = angle_diff(seg_heading(i), t0);
      // On a circle the chord direction is the tangent at the arc midpoint,
      // so the vertex tangent splits the turn in proportion to the chords.
      v_[i].theta = wrap_angle(t0 + turn * h0 / (h0 + h1));
      // Menger curvature: 2 * cross(b - a, c - b) / (|ab| |bc| |ca|).
      const S ax = v_[i - 1].x, ay = v_[i - 1].y, bx = v_[i].x, by = v_[i].y;
      const S cx = v_[i + 1].x, cy = v_[i + 1].y;
      const S cr = (bx - ax) * (cy - by) - (by - ay) * (cx - bx);
      const S ac = std::hypot(cx - ax, cy - ay);
      const S denom = h0 * h1 * ac;
      v_[i].kappa = denom > S(0) ? S(2) * cr / denom : S(0);
    }
    // The Menger circle through vertices at s_i - h0, s_i, s_i + h1 has the
    // curvature of the curve at s_i + (h1 - h0) / 3 (to second order), which
    // matters when the spacing is uneven and the curvature varies. Re-locate
    // each estimate there and interpolate back to the vertices.
    if (n > 4) {
      // located(i) for interior i; the interpolation at vertex i reads the
      // original estimates k[a], k[a + 1] with a in {i - 1, i}, so the
      // estimate of i - 1 is kept before it is overwritten (no scratch array).
      auto located = [&](Index i) { return v_[i].s + (seg_[i].len - seg_[i - 1].len) / S(3); };
      S k_prev = v_[0].kappa;  // original estimate of vertex i - 1
      for (Index i = 1; i + 1 < n; ++i) {
        const S k_i = v_[i].kappa;  // original estimate of vertex i
        Index a = v_[i].s >= located(i) ? i : i - 1;
        if (a < 1) a = 1;
        if (a + 2 > n - 1) a = n - 3;
        const S span = located(a + 1) - located(a);
        if (span > S(0)) {
          const S ka = a == i ? k_i : k_prev;
          const S kb = a == i ? v_[i + 1].kappa : k_i;
          const S t = (v_[i].s - located(a)) / span;
          v_[i].kappa = ka + t * (kb - ka);
        }
        k_prev = k_i;
      }
    }
    if (n > 2) {
      v_[0].kappa = v_[1].kappa;
      v_[n - 1].kappa = v_[n - 2].kappa;
    } else {
      v_[0].kappa = v_[1].kappa = S(0);
    }
    // dkappa/ds: derivative of the quadratic through three neighbours (exact
    // for quadratic kappa(s), valid for uneven spacing); one-sided at ends.
    for (Index i = 0; i < n; ++i) {
      if (i == 0) {
        v_[i].dkappa = (v_[1].kappa - v_[0].kappa) / seg_[0].len;
      } else if (i + 1 == n) {
        v_[i].dkappa = (v_[i].kappa - v_[i - 1].kappa) / seg_[i - 1].len;
      } else {
        const S h0 = seg_[i - 1].len, h1 = seg_[i].len;
        const S d0 = (v_[i].kappa - v_[i - 1].kappa) / h0;
        const S d1 = (v_[i + 1].kappa - v_[i].kappa) / h1;
        v_[i].dkappa = (d0 * h1 + d1 * h0) / (h0 + h1);
      }
    }
  }

  // Distance from q to the chord of node n [m].
  static S chord_distance(const Node& n, S qx, S qy) noexcept {
    const S dx = n.bx - n.ax, dy = n.by - n.ay;
    const S t = clamp(((qx - n.ax) * dx + (qy - n.ay) * dy) * n.inv_len2, S(0), S(1));
    const S ex = qx - n.ax - t * dx, ey = qy - n.ay - t * dy;
    return std::sqrt(ex * ex + ey * ey);  // +inf on overflow: never prunes wrongly (see node_d2)
  }

  // A node over vertices [first, last] with its chord (radius still 0).
  Node make_node(Index first, Index last) const noexcept {
    Node n;
    n.ax = v_[first].x;
    n.ay = v_[first].y;
    n.bx = v_[last].x;
    n.by = v_[last].y;
    const S len2 = sq(n.bx - n.ax) + sq(n.by - n.ay);
    n.inv_len2 = len2 > S(0) && is_finite(S(1) / len2) ? S(1) / len2 : S(0);
    n.r = S(0);
    n.s_before = first > 0 ? v_[first - 1].s : -std::numeric_limits<S>::infinity();
    n.s_last = v_[last].s;
    return n;
  }

  // Widen r by a few rounding errors of the coordinates so that a rounded
  // distance never prunes a node that holds the true nearest point.
  static S padded(S r, const Node& n) noexcept {
    const S scale = std::abs(n.ax) + std::abs(n.ay) + std::abs(n.bx) + std::abs(n.by) + r;
    return r + S(64) * std::numeric_limits<S>::epsilon() * scale;
  }

  void build_index() noexcept {
    const Index nseg = seg_.size();
    nodes_.clear();
    levels_ = 0;
    blocks_.clear();
    block_len_ = inv_block_len_ = S(0);
    // Fixed storage has no index (its paths are small, and flash is saved);
    // a heap path below kIndexMinSegments segments neither: scanning all of
    // it costs less than building the index (docs/benchmarks.md, "Path
    // construction"), so the planners' short local paths stay cheap.
    if constexpr (capacity != 0) return;
    if (nseg < detail::kIndexMinSegments) return;
    nodes_.reserve(detail::index_nodes(v_.size()));
    level_begin_[0] = 0;
    for (Index c = 0; c * kChunk < nseg; ++c) {
      const Index lo = c * kChunk, hi = std::min(nseg, lo + kChunk);
      Node n = make_node(lo, hi);
      for (Index i = lo + 1; i < hi; ++i) {
        n.r = std::max(n.r, chord_distance(n, v_[i].x, v_[i].y));
      }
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
        Node n = make_node(j * span, std::min(nseg, (j + 1) * span));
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
    build_blocks();
  }

  // The turning bounds of the certified local search (see local_search),
  // block by block of arc length block_len_ (at most segments + 1 blocks,
  // O(segments + blocks)): first each block's own, then in place the
  // maximum over blocks [b - 2, b + 5] stored at b, so that a window of up
  // to three blocks reads one entry.
  void build_blocks() noexcept(capacity != 0) {
    const Index nseg = seg_.size();
    const S len = length();
    block_len_ = std::max(S(detail::kTurnBlock), len / S(nseg));
    inv_block_len_ = S(1) / block_len_;
    const S count = std::floor(len / block_len_) + S(1);
    blocks_.resize(static_cast<Index>(std::min(count, S(nseg + 1))));
    const Index nb = blocks_.size();
    for (Index b = 0; b < nb; ++b) blocks_[b] = Block{};
    for (Index i = 0; i < nseg; ++i) {
      for (Index b = block_of(v_[i].s), e = block_of(v_[i + 1].s); b <= e; ++b) {
        blocks_[b].lmax = std::max(blocks_[b].lmax, seg_[i].len);
      }
    }
    for (Index k = 1; k < nseg; ++k) {
      const Segment& g0 = seg_[k - 1];
      const Segment& g1 = seg_[k];
      // An upper bound of the turn without trigonometry: tan(phi) >= phi.
      const S dot = g0.ux * g1.ux + g0.uy * g1.uy;
      const S cross = std::abs(g0.ux * g1.uy - g0.uy * g1.ux);
      const S half_pi = S(1.5707963267948966);
      const S phi = dot > S(0) ? std::min(cross / dot, half_pi) : S(2) * half_pi;
      Block& b = blocks_[block_of(v_[k].s)];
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
  void descend(Key&& key, Open&& open, Leaf&& leaf) const noexcept {
    struct Item {
      unsigned level;
      Index j;
      S k;
    };
    // Each opened node replaces itself with at most kFan children: the
    // stack never holds more than (kFan - 1) per level plus the top level.
    Item stack[(kFan - 1) * kMaxLevels + kFan + 1];
    int top = 0;
    const Index nseg = seg_.size();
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

  // The nearest point to p among the segments whose arc-length range meets
  // the window: segment i when v_{i+1}.s > s_lo and v_{i-1}.s <= s_hi.
  // Starts from `best`; ties go to the lower segment index, as a scan in
  // path order would give.
  Candidate nearest(const Vec2<S>& p, S s_lo, S s_hi, Candidate best) const noexcept {
    auto key = [&](const Node& n, S& k) {
      if (!(n.s_last > s_lo && n.s_before <= s_hi)) return false;
      k = node_d2(p, n);
      return k <= best.d2;
    };
    auto open = [&best](S k) { return k <= best.d2; };
    descend(key, open, [&](Index a, Index b) {
      for (Index i = a; i <= b; ++i) {
        // Segment i spans [v_i.s, v_{i+1}.s]; it is in the window when it
        // reaches past s_lo and its predecessor starts at or before s_hi.
        if (!(v_[i + 1].s > s_lo && (i == 0 || v_[i - 1].s <= s_hi))) continue;
        const Candidate c = on_segment(p, i);
        if (c.d2 < best.d2 || (c.d2 == best.d2 && c.seg < best.seg)) {
          best = c;
        }
      }
    });
    return best;
  }

  // Segment index i with v_[i].s <= s <= v_[i+1].s.
  Index locate(S s, Index hint) const noexcept {
    const Index nseg = seg_.size();
    if (hint < nseg) {
      Index i = hint;
      // Walk a few segments from the hint; fall back to bisection when far.
      for (int k = 0; k < 16; ++k) {
        if (s < v_[i].s) {
          if (i == 0) return 0;
          --i;
        } else if (s > v_[i + 1].s) {
          if (i + 1 >= nseg) return nseg - 1;
          ++i;
        } else {
          return i;
        }
      }
    }
    auto it = std::upper_bound(v_.begin(), v_.end(), s,
                               [](S value, const Vertex& a) { return value < a.s; });
    Index i = static_cast<Index>(it - v_.begin());
    i = i == 0 ? 0 : i - 1;
    return std::min(i, nseg - 1);
  }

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
  PATHCTL_ALWAYS_INLINE Candidate on_segment(const Vec2<S>& p, Index i) const noexcept {
    const Vertex& a = v_[i];
    const Segment& g = seg_[i];
    const S dx = p.x - a.x, dy = p.y - a.y;
    const S along = dx * g.ux + dy * g.uy;
    const S t = clamp(along * g.inv_len, S(0), S(1));
    const S qx = a.x + t * g.len * g.ux, qy = a.y + t * g.len * g.uy;
    Candidate c;
    c.d2 = sq(p.x - qx) + sq(p.y - qy);
    c.seg = i;
    c.t = t;
    return c;
  }

  // The certified local search (heap storage): the nearest point of the
  // window [s_lo, s_hi] (segment i when v_{i+1}.s > s_lo and v_{i-1}.s <=
  // s_hi) from a few segments around the predicted projection, with a
  // proof that no other segment of the window is as near, so that a warm
  // step costs the same at any vertex density. Returns false when the proof
  // does not go through (sharp corners, a robot far off a curved path, a
  // long window); the caller then searches the whole window.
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
  // Inlined into window_search: as a call it cost a warm step about 15 ns
  // more (bench BM_ProjectionDensity at 1e4 vertices).
  PATHCTL_ALWAYS_INLINE bool local_search(const Vec2<S>& p, const ProjectionHint<S>& hint, Index start,
                                          S s_lo, S s_hi, Candidate& out) const noexcept {
    const Index nseg = seg_.size();
    if (blocks_.empty()) return false;
    // Turning bounds over blocks [block(s_lo) - 2, block(s_hi) + 3], which
    // hold every vertex of the window's segments when no segment there is
    // longer than a block (checked); entry c covers [c - 2, c + 5].
    const Index blk_lo = block_of(s_lo), blk_hi = block_of(s_hi);
    if (blk_hi - blk_lo >= detail::kMaxTurnBlocks) return false;
    Block w = blocks_[blk_lo];
    for (Index c = blk_lo + 8; c < blocks_.size() && c <= blk_hi + 5; c += 8) w = merged(w, blocks_[c]);
    if (!(w.lmax <= block_len_) || !(w.phi < S(1))) return false;
    auto in_window = [&](Index k) PATHCTL_LAMBDA_INLINE { return v_[k + 1].s > s_lo && (k == 0 || v_[k - 1].s <= s_hi); };
    // The predicted projection: the hint's arc length moved by the motion
    // along the hint's segment, scaled by 1 + kappa n to first order for a
    // point n to the left of a path curving by kappa (its projection moves
    // by m / (1 - kappa n)), located from an estimate of uniform spacing.
    const Segment& g = seg_[start];
    const S n_lat = (hint.position.y - v_[start].y) * g.ux - (hint.position.x - v_[start].x) * g.uy;
    const S stretch = clamp(S(1) + v_[start].kappa * n_lat, S(0.5), S(2));
    const S s_raw = hint.s + stretch * ((p.x - hint.position.x) * g.ux + (p.y - hint.position.y) * g.uy);
    const S s_pred = clamp(clamp(s_raw, s_lo, s_hi), S(0), length());
    if (!is_finite(s_pred)) return false;
    // The first guess of its segment comes from the unclamped prediction
    // (four clamps fewer between the hint and the first segment read: the
    // chain from one call's result to the next call's first load is what a
    // warm step costs); the clamped one corrects it below. In signed
    // integers (cheaper conversions than the unsigned Index); a jump of a
    // path's length or more, or not a number, takes the clamped prediction,
    // clamped again so that it always fits.
    const S n = S(static_cast<std::int64_t>(nseg));
    const S jump_raw = (s_raw - v_[start].s) * g.inv_len;
    Index i = start;
    {
      const S jump = std::abs(jump_raw) < n ? jump_raw : clamp((s_pred - v_[start].s) * g.inv_len, -n, n);
      const std::int64_t to = static_cast<std::int64_t>(i) + static_cast<std::int64_t>(jump);
      i = static_cast<Index>(std::min<std::int64_t>(std::max<std::int64_t>(to, 0), static_cast<std::int64_t>(nseg) - 1));
      for (int k = 0; k < 8 && !(v_[i].s <= s_pred && s_pred <= v_[i + 1].s); ++k) {
        if (s_pred < v_[i].s) {
          if (i == 0) break;
          --i;
        } else {
          if (i + 1 >= nseg) break;
          ++i;
        }
      }
      if (!(v_[i].s <= s_pred && s_pred <= v_[i + 1].s)) i = locate(s_pred, npos);
    }
    if (!in_window(i)) return false;
    // Its segment and both neighbours, then down the distance while the
    // best is at an end of the scanned run (ties: the lower index).
    Candidate best = on_segment(p, i);
    Index a = i, b = i;
    bool down = a > 0 && in_window(a - 1), up = b + 1 < nseg && in_window(b + 1);
    // Scan one more segment below a (above b); `down` (`up`) says whether
    // the window has another one there.
    auto step_down = [&]() PATHCTL_LAMBDA_INLINE {
      const Candidate c = on_segment(p, --a);
      if (c.d2 <= best.d2) best = c;
      down = a > 0 && in_window(a - 1);
    };
    auto step_up = [&]() PATHCTL_LAMBDA_INLINE {
      const Candidate c = on_segment(p, ++b);
      if (c.d2 < best.d2) best = c;
      up = b + 1 < nseg && in_window(b + 1);
    };
    if (down) step_down();
    if (up) step_up();
    for (int steps = 0; down && best.seg == a && steps < 64; ++steps) step_down();
    for (int steps = 0; up && best.seg == b && steps < 64; ++steps) step_up();
    const S eps = std::numeric_limits<S>::epsilon();
    const S ds = S(8) * eps * (length() + S(1));  // rounding of the arc lengths [m]
    for (int round = 0; round < 3; ++round) {
      if ((down && best.seg == a) || (up && best.seg == b)) return false;
      const Index j = best.seg;
      const Segment& gj = seg_[j];
      const S sf = v_[j].s + best.t * gj.len;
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
        const S fx = v_[j].x + best.t * gj.len * gj.ux, fy = v_[j].y + best.t * gj.len * gj.uy;
        const Segment& uu = best.t < S(1) || j + 1 >= nseg ? gj : seg_[j + 1];
        const Segment& ud = best.t > S(0) || j == 0 ? gj : seg_[j - 1];
        e_up = std::max(S(0), (p.x - fx) * uu.ux + (p.y - fy) * uu.uy);
        e_down = std::max(S(0), -((p.x - fx) * ud.ux + (p.y - fy) * ud.uy));
      }
      e_up = S(2) * (e_up + tol_d);
      e_down = S(2) * (e_down + tol_d);
      // h at the first unscanned arc length D1 and at the window's end on
      // each side; a side holds when D1 h > tol2 at both.
      const S d1u = v_[b + 1].s - sf - ds;
      const S deu = std::max(std::min(s_hi + S(2) * w.lmax, length()) - sf + ds, d1u);
      const S d1d = sf - v_[a].s - ds;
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
        // The next step will likely read the segments as far ahead again.
        const Index ahead = std::min(j + (j > start ? j - start : 0), nseg - 2);
        const Index before = ahead > 0 ? ahead - 1 : 0;
        prefetch(&v_[before]);
        prefetch(&v_[ahead + 2]);
        prefetch(&seg_[before]);
        prefetch(&seg_[ahead + 1]);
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

  Candidate window_search(const Vec2<S>& p, const ProjectionHint<S>& hint,
                          const ProjectionParams<S>& params) const noexcept {
    const Index nseg = seg_.size();
    Index start = std::min(hint.segment, nseg - 1);
    // The hint's segment may be stale if the caller edited the hint; relocate.
    if (!(v_[start].s <= hint.s + tiny<S>() && hint.s <= v_[start + 1].s + tiny<S>())) {
      start = locate(clamp(hint.s, S(0), length()), npos);
    }
    const S s_lo = hint.s - std::max(params.window_back, S(0));
    // sqrt of the squares (hypot only when they overflow): the window's
    // end moves by an ulp at most, and a call saves a hypot.
    const S mx = p.x - hint.position.x, my = p.y - hint.position.y;
    const S m2 = mx * mx + my * my;
    const S moved = m2 < std::numeric_limits<S>::max() ? std::sqrt(m2) : std::hypot(mx, my);
    const S s_hi = hint.s + std::max(params.window_ahead, S(0)) +
                   std::max(params.motion_gain, S(0)) * (is_finite(moved) ? moved : S(0));
    if (indexed()) {
      // A window of more than kLocalMin segments (estimated from the hint's
      // segment) is worth the certified local search; a shorter one is
      // scanned at once.
      Candidate local;
      if ((s_hi - s_lo) * seg_[start].inv_len > S(kLocalMin) &&
          local_search(p, hint, start, std::min(s_lo, v_[start].s), std::max(s_hi, v_[start].s), local)) {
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
      best = nearest(p, std::min(s_lo, v_[start].s), std::max(s_hi, v_[start].s), on_segment(p, start));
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
      return nearest(p, -inf, inf, best);
    }
  }

  // Among the segments within distance `limit` of p, the candidate whose arc
  // length is closest to s_ref (ties: the lower segment index). `fallback`
  // if none.
  Candidate nearest_in_s(const Vec2<S>& p, S limit, S s_ref, const Candidate& fallback) const noexcept {
    const S limit2 = limit * limit;
    Candidate best = fallback;
    S best_ds = std::abs(v_[fallback.seg].s + fallback.t * seg_[fallback.seg].len - s_ref);
    bool fallback_best = true;
    // Nodes nearest in arc length first; a node opens when it may hold a
    // point within `limit` whose arc length is no farther from s_ref than
    // the best so far.
    auto key = [&](const Node& n, S& k) {
      if (node_d2(p, n) > limit2) return false;
      k = std::max({n.s_before - s_ref, s_ref - n.s_last, S(0)});
      return k <= best_ds;
    };
    auto open = [&best_ds](S k) { return k <= best_ds; };
    auto leaf = [&](Index a, Index b) {
      for (Index i = a; i <= b; ++i) {
        const Candidate k = on_segment(p, i);
        if (k.d2 <= limit2) {
          const S ds = std::abs(v_[i].s + k.t * seg_[i].len - s_ref);
          // The fallback keeps ties; among the others the lower index wins.
          if (ds < best_ds || (ds == best_ds && !fallback_best && i < best.seg)) {
            best = k;
            best_ds = ds;
            fallback_best = false;
          }
        }
      }
    };
    if (!indexed()) {
      leaf(0, seg_.size() - 1);  // no index: one scan of a small path (first call, re-acquisition)
    } else {
      descend(key, open, leaf);
    }
    return best;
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
  bool indexed() const noexcept {
    if constexpr (capacity != 0) {
      return false;
    } else {
      return levels_ > 0;
    }
  }

  // Arc length of a candidate [m].
  S arc_length_of(const Candidate& c) const noexcept { return v_[c.seg].s + c.t * seg_[c.seg].len; }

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
  static constexpr Index kNodeCap = 1;  // fixed storage keeps no index (see global_search)
  typename Storage::template array<Vertex, kVertexCap> v_;
  typename Storage::template array<Segment, kVertexCap> seg_;
  typename Storage::template array<Node, kNodeCap> nodes_;
  typename Storage::template array<Block, kNodeCap> blocks_;
  S block_len_{0};      // arc length of a block of blocks_ [m]
  S inv_block_len_{0};  // 1 / block_len_ [1/m]
  Index level_begin_[kMaxLevels]{};
  Index level_size_[kMaxLevels]{};
  unsigned levels_{0};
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

namespace detail {

/// The projection without Frenet errors of any path type: its
/// project_point() when it has one (BasicPolyline), else its project().
/// Pass 0 as the last argument (it selects this overload when it exists).
template <class Path, class S, class Hint, class Params>
inline auto project_point(const Path& path, const Vec2<S>& p, Hint& hint, const Params& params, int) noexcept
    -> decltype(path.project_point(p, hint, params)) {
  return path.project_point(p, hint, params);
}
/// Fallback of project_point for path types with project() only.
template <class Path, class S, class Hint, class Params>
inline auto project_point(const Path& path, const Vec2<S>& p, Hint& hint, const Params& params, long) noexcept
    -> decltype(path.project(p, hint, params)) {
  return path.project(p, hint, params);
}

/// A law's projection: path.project() when its diagnostics want the Frenet
/// errors (`errors`), else project_point().
template <class Path, class S, class Hint, class Params>
inline auto project_for(const Path& path, const Vec2<S>& p, Hint& hint, const Params& params, bool errors) noexcept
    -> decltype(path.project(p, hint, params)) {
  return errors ? path.project(p, hint, params) : project_point(path, p, hint, params, 0);
}

}  // namespace detail

}  // namespace pathctl
