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

/// Speed of the geometric laws: a desired speed [m/s], capped by a lateral-acceleration limit on the path curvature and by the goal approach.
template <class S>
struct Cruise {
  S speed{S(1.0)};              ///< desired speed [m/s], > 0
  S max_lateral_accel{S(0)};    ///< v <= sqrt(a / |kappa|) when > 0 [m/s^2]; 0 disables
  GoalApproach<S> goal{};       ///< stop at the end of the path

  /// Field-by-field check: the first field out of its documented range.
  Validation validate() const noexcept {
    return detail::Validator("Cruise")
        .positive("speed", speed)
        .nonnegative("max_lateral_accel", max_lateral_accel)
        .sub("goal", goal.validate())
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
