// SPDX-License-Identifier: MIT
// pathctl - the static planner of thesis section 6.3.1 (Figure 6.2).
//
// A path given as a sequence of straight lines and circular arcs, driven one
// after the other from a start pose. A straight with a negative length is
// driven in reverse; an arc is given by its central angle (the change of the
// robot's heading, positive = counter-clockwise), its radius and its driving
// direction. Consecutive pieces of one direction form one sub-path; every
// change of direction starts a new sub-path (a cusp, where the robot stops),
// so the result feeds sim::run or a follower that drives sub-paths in turn.
//
// In a reverse sub-path the stored path heading is the direction of travel,
// i.e. the robot's heading + pi (see Direction in core/types.hpp).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "pathctl/core/angles.hpp"
#include "pathctl/core/scalar.hpp"
#include "pathctl/core/status.hpp"
#include "pathctl/core/types.hpp"
#include "pathctl/path/polyline.hpp"
#include "pathctl/path/shapes.hpp"

namespace pathctl {

namespace detail_static {
template <class S>
inline Pose2<S> travel_pose(const Pose2<S>& p, Direction d) noexcept {
  return d == Direction::forward ? p : Pose2<S>{p.x, p.y, wrap_angle(p.theta + pi<S>())};
}
}  // namespace detail_static

/// One piece of a static plan.
template <class S>
struct StaticSegment {
  /// Piece type.
  enum class Kind { straight, arc };
  Kind kind{Kind::straight};  ///< straight piece or arc
  S length{0};  ///< straight: signed length [m], negative = reverse
  S angle{0};   ///< arc: central angle = robot heading change [rad], positive = left (CCW)
  S radius{0};  ///< arc: radius [m], > 0
  Direction direction{Direction::forward};  ///< arc: driving direction

  /// A straight of signed length [m] (negative: reverse).
  static StaticSegment straight(S signed_length) noexcept {
    StaticSegment s;
    s.kind = Kind::straight;
    s.length = signed_length;
    return s;
  }
  /// An arc of central angle [rad] and radius [m], driven in `dir`.
  static StaticSegment arc(S central_angle, S radius, Direction dir = Direction::forward) noexcept {
    StaticSegment s;
    s.kind = Kind::arc;
    s.angle = central_angle;
    s.radius = radius;
    s.direction = dir;
    return s;
  }
  /// Driving direction of this piece.
  Direction drive() const noexcept {
    return kind == Kind::straight ? (length < S(0) ? Direction::reverse : Direction::forward) : direction;
  }
};

/// Build the sub-paths of `segments` driven from `start` (world frame), with
/// samples every `spacing` metres. Errors: no segments (empty_path), a
/// zero, negative or non-finite size (invalid_params, naming the piece),
/// non-finite start (invalid_input).
template <class S>
Result<std::vector<Polyline<S>>> static_plan(const Pose2<S>& start, const std::vector<StaticSegment<S>>& segments,
                                             S spacing = S(0.05)) {
  if (segments.empty()) return make_error(Status::empty_path, "static_plan: no segments");
  if (!start.is_finite()) return make_error(Status::invalid_input, "static_plan: start pose is not finite");
  if (!(is_finite(spacing) && spacing > S(0))) {
    return make_error(Status::invalid_params, "static_plan: spacing must be positive and finite");
  }
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const auto& g = segments[i];
    const bool ok = g.kind == StaticSegment<S>::Kind::straight
                        ? is_finite(g.length) && g.length != S(0)
                        : all_finite(g.angle, g.radius) && g.angle != S(0) && g.radius > S(0);
    if (!ok) {
      return make_error(Status::invalid_params,
                        "static_plan: segment " + std::to_string(i) +
                            (g.kind == StaticSegment<S>::Kind::straight ? " (straight) needs a non-zero finite length"
                                                                        : " (arc) needs a non-zero angle and a radius > 0"));
    }
  }
  std::vector<Polyline<S>> out;
  Pose2<S> robot = start;  // the robot's pose at the start of the current piece
  std::size_t i = 0;
  while (i < segments.size()) {
    const Direction dir = segments[i].drive();
    // The path frame heading is the direction of travel.
    shapes::Builder<S> b(spacing, detail_static::travel_pose(robot, dir));
    for (; i < segments.size() && segments[i].drive() == dir; ++i) {
      const auto& g = segments[i];
      if (g.kind == StaticSegment<S>::Kind::straight) {
        b.straight(std::abs(g.length));
      } else {
        b.arc(g.radius, g.angle);
      }
    }
    PolylineOptions<S> po;
    po.direction = dir;
    auto r = Polyline<S>::create_from_samples(b.samples(), po);
    if (!r) return r.error();
    out.push_back(std::move(r).value());
    robot = detail_static::travel_pose(b.pose(), dir);  // flipping twice restores the robot heading
  }
  return out;
}

}  // namespace pathctl
