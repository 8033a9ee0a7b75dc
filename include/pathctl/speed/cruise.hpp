// SPDX-License-Identifier: MIT
// pathctl - Cruise: the longitudinal policy of the geometric laws (pure
// pursuit, Stanley, input scaling, Ackermann PID): a desired speed, capped by
// the model's limit, by a lateral-acceleration limit in curves, and by the
// goal approach.
#pragma once

#include <algorithm>
#include <cmath>

#include "pathctl/core/scalar.hpp"
#include "pathctl/core/validation.hpp"
#include "pathctl/speed/goal.hpp"

namespace pathctl {

/// What a car-like law (Bicycle, BiSteer) does before a stretch of path
/// that turns tighter than the robot can (detail::turn_limit;
/// docs/concepts.md, "A turn the car cannot drive").
enum class TightTurnMode {
  cut,   ///< drive the tightest arc through it, slowly, within a bounded deviation, and rejoin (the default)
  stop,  ///< stop before it with Status::infeasible_path (for a planner that replans)
};

/// How a car-like law drives through a stretch of path tighter than its
/// minimum turning radius R = 1 / max_curvature(). Ignored by robots that
/// turn in place.
template <class S>
struct TightTurn {
  TightTurnMode mode{TightTurnMode::cut};  ///< cut through the stretch, or stop before it
  /// Top speed [m/s] from R before the stretch until the robot has rejoined
  /// the path after it, > 0; the law brakes to it with goal.max_decel
  /// before the stretch (a lateral-acceleration limit, when set, still
  /// applies to the path's curvature, which is larger there).
  S speed{S(1.0)};
  /// Largest lateral error [m] while cutting; beyond it the robot stops with
  /// Status::infeasible_path. 0 (the default): 2 R, the deviation of a car
  /// driving its tightest circle through a U-turn of radius 0.
  S max_deviation{S(0)};
  /// Lateral error [m] under which the robot counts as back on the path
  /// after the stretch (with its heading error within 0.2 rad: the end of
  /// Diagnostics::cutting), > 0.
  S rejoined{S(0.1)};

  /// Field-by-field check: the first field out of its documented range.
  Validation validate() const noexcept {
    return detail::Validator("TightTurn")
        .positive("speed", speed)
        .nonnegative("max_deviation", max_deviation)
        .positive("rejoined", rejoined)
        .result();
  }
  /// True when every field is finite and within its documented range.
  bool valid() const noexcept { return validate().ok(); }
};

/// Speed of the geometric laws: a desired speed [m/s], capped by a lateral-acceleration limit on the path curvature and by the goal approach.
template <class S>
struct Cruise {
  S speed{S(1.0)};              ///< desired speed [m/s], > 0
  S max_lateral_accel{S(0)};    ///< v <= sqrt(a / |kappa|) when > 0 [m/s^2]; 0 disables
  GoalApproach<S> goal{};       ///< stop at the end of the path
  TightTurn<S> tight_turn{};    ///< car-like robots: a stretch tighter than they can turn

  /// Field-by-field check: the first field out of its documented range.
  Validation validate() const noexcept {
    return detail::Validator("Cruise")
        .positive("speed", speed)
        .nonnegative("max_lateral_accel", max_lateral_accel)
        .sub("goal", goal.validate())
        .sub("tight_turn", tight_turn.validate())
        .result();
  }
  /// True when every field is finite and within its documented range.
  bool valid() const noexcept { return validate().ok(); }
  /// Speed [m/s] in [0, min(speed, v_limit)] for the remaining length [m]
  /// and the curvature [1/m] the robot is driving.
  S operator()(S v_limit, S remaining, S kappa) const noexcept {
    const S v_max = std::min(speed, v_limit);
    return curve_limit(std::min(v_max, goal.limit(remaining, v_max)), kappa);
  }
  /// `v` [m/s] capped by the lateral-acceleration limit sqrt(a / |kappa|)
  /// for the curvature kappa [1/m] (unchanged when max_lateral_accel is 0):
  /// operator()(l, r, kappa) == curve_limit(operator()(l, r, 0), kappa) bit
  /// for bit, so a law that knows its curvature only after a first speed
  /// (pure pursuit's look-ahead) caps that speed without a second goal limit.
  S curve_limit(S v, S kappa) const noexcept {
    if (max_lateral_accel > S(0) && std::abs(kappa) > tiny<S>()) {
      v = std::min(v, std::sqrt(max_lateral_accel / std::abs(kappa)));
    }
    return v;
  }
};

}  // namespace pathctl
