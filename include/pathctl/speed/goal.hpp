// SPDX-License-Identifier: MIT
// pathctl - goal approach: a speed limit that brings the robot to rest
// exactly at the end of the path with bounded deceleration.
#pragma once

#include <algorithm>
#include <cmath>

#include "pathctl/core/scalar.hpp"
#include "pathctl/core/validation.hpp"

namespace pathctl {

/// Parameters of the goal approach.
template <class S>
struct GoalApproach {
  S max_decel{S(1.0)};       ///< deceleration used to plan the stop [m/s^2], > 0
  S min_speed{S(0.05)};      ///< creep speed until the goal tolerance is reached [m/s], >= 0
  S tolerance{S(0.05)};      ///< distance to the goal counted as reached [m], > 0

  /// Field-by-field check: the first field out of its documented range.
  Validation validate() const noexcept {
    return detail::Validator("GoalApproach")
        .positive("max_decel", max_decel)
        .nonnegative("min_speed", min_speed)
        .positive("tolerance", tolerance)
        .result();
  }
  /// True when the parameters are usable (validate().ok()).
  bool valid() const noexcept { return validate().ok(); }
  /// True when `remaining` [m] is within the tolerance.
  bool reached(S remaining) const noexcept { return remaining <= tolerance; }
  /// Largest speed [m/s] from which the robot stops within `remaining` [m]:
  /// sqrt(2 a (remaining - tolerance)), never below min_speed until the goal
  /// is reached, then 0. The result is in [0, v_max] and finite.
  S limit(S remaining, S v_max) const noexcept {
    if (!(remaining > tolerance) || !(v_max > S(0))) {
      return S(0);
    }
    const S v = std::sqrt(S(2) * max_decel * (remaining - tolerance));
    return clamp(v, std::min(min_speed, v_max), v_max);
  }
};

}  // namespace pathctl
