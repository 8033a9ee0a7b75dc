// SPDX-License-Identifier: MIT
// pathctl - goal approach: a speed limit that brings the robot to rest
// exactly at the end of the path with bounded deceleration.
#pragma once

#include <algorithm>
#include <cmath>

#include "pathctl/core/scalar.hpp"
#include "pathctl/core/status.hpp"
#include "pathctl/core/validation.hpp"

namespace pathctl {

/// Parameters of the goal approach.
template <class S>
struct GoalApproach {
  S max_decel{S(1.0)};       ///< deceleration used to plan the stop [m/s^2], > 0
  S min_speed{S(0.05)};      ///< creep speed until the goal tolerance is reached [m/s], >= 0
  S tolerance{S(0.05)};      ///< distance to the goal counted as reached [m], > 0
  /// The end counts as reached only when the reference point is this close
  /// to the path's end point [m], > 0 (beside or beyond the end: see at_end).
  /// 0.25 m is Nav2's default xy goal tolerance; a robot that turns in place
  /// is driven back to within it (set it to `tolerance` for 5 cm).
  S lateral_tolerance{S(0.25)};
  /// Final heading tolerance [rad] for robots that turn in place (every
  /// model but Bicycle and BiSteer, which cannot): once within
  /// lateral_tolerance of the end point they turn in place until their
  /// heading is within this of the path's final heading (of its direction of
  /// travel). 0 (the default): no heading condition; >= 0 (pi or more:
  /// any heading).
  S heading_tolerance{S(0)};

  /// Field-by-field check: the first field out of its documented range.
  Validation validate() const noexcept {
    return detail::Validator("GoalApproach")
        .positive("max_decel", max_decel)
        .nonnegative("min_speed", min_speed)
        .positive("tolerance", tolerance)
        .positive("lateral_tolerance", lateral_tolerance)
        .nonnegative("heading_tolerance", heading_tolerance)
        .result();
  }
  /// True when the parameters are usable (validate().ok()).
  bool valid() const noexcept { return validate().ok(); }
  /// True when `remaining` [m] is within the tolerance.
  bool reached(S remaining) const noexcept { return remaining <= tolerance; }
  /// The one definition of the goal that every law uses (docs/concepts.md,
  /// "Goal"): with `remaining` [m] the arc length left to the end of the
  /// (last) path, `end_distance` [m] the distance of the reference point to
  /// the path's end point and `closing` [m/s] the measured speed at which it
  /// closes in on that point,
  ///  - Status::goal_reached when remaining <= tolerance and end_distance <=
  ///    lateral_tolerance;
  ///  - Status::unreachable_goal when remaining <= tolerance, the robot is
  ///    farther from the end (beside it, or beyond it) and not closing in on
  ///    it (closing <= closing_speed()): the path gives no way back onto its
  ///    end; the law stops and says so (never ok with a stop command);
  ///  - Status::ok otherwise (keep driving; a robot still closing in on the
  ///    end point gets there or stops closing in).
  Status at_end(S remaining, S end_distance, S closing = S(0)) const noexcept {
    if (!reached(remaining)) return Status::ok;
    if (end_distance <= lateral_tolerance) return Status::goal_reached;
    return closing > closing_speed() ? Status::ok : Status::unreachable_goal;
  }
  /// The closing speed [m/s] above which a robot beside or beyond the end is
  /// still on its way to the end point: half the creep speed (min_speed),
  /// at least 1 mm/s.
  S closing_speed() const noexcept { return std::max(min_speed / S(2), S(0.001)); }
  /// Largest speed [m/s] from which the robot stops within `remaining` [m]:
  /// sqrt(2 a (remaining - tolerance)), never below min_speed until the goal
  /// is reached, then 0. The result is in [0, v_max] and finite.
  S limit(S remaining, S v_max) const noexcept {
    if (!(remaining > tolerance) || !(v_max > S(0))) {
      return S(0);
    }
    const S x = S(2) * max_decel * (remaining - tolerance);
    return clamp(std::sqrt(x), std::min(min_speed, v_max), v_max);
  }
};

}  // namespace pathctl
