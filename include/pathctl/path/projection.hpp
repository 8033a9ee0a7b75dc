// SPDX-License-Identifier: MIT
// pathctl - the windowed projection onto a path: its parameters, the
// caller-owned hint and the answer (Polyline::project and any path type
// with the same members), and the projection a law asks of any path type.
#pragma once

#include <cstdint>

#include "pathctl/core/scalar.hpp"
#include "pathctl/core/types.hpp"

namespace pathctl {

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
  /// Keep the place through a loss (issue 39): with true (the default), a
  /// global match beyond the window (a jump of the progress) is never taken
  /// backwards, and one farther ahead than jump_reach only as jump_distance
  /// and jump_travel say. false takes any match nearer by reacquire_margin
  /// at once, the behaviour before 0.1 (docs/concepts.md, "Projection").
  bool keep_place{true};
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
  /// while the queried point moves this far [m] after the step that made it
  /// nearer (a localisation jump is no travel), before the progress jumps
  /// to it:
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
  /// beyond the window has been nearer than the windowed match, after the
  /// step that made it nearer (see ProjectionParams::jump_travel; a tiny
  /// positive value on that step); 0 otherwise.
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

/// A warm hint at arc length `s` [m] of any path type: its hint_at(s) when
/// it has one (BasicPolyline), else a default (cold) hint. Pass 0 as the
/// last argument.
template <class Path, class S>
inline auto hint_for(const Path& path, S s, int) noexcept -> decltype(path.hint_at(s)) {
  return path.hint_at(s);
}
/// Fallback of hint_for for path types without hint_at(): a cold hint.
template <class Path, class S>
inline ProjectionHint<S> hint_for(const Path&, S, long) noexcept {
  return ProjectionHint<S>{};
}

}  // namespace detail

}  // namespace pathctl
