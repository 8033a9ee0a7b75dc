// SPDX-License-Identifier: MIT
// pathctl - angle wrapping and differences. All angles are in radians.
#pragma once

#include <cmath>

#include "pathctl/core/scalar.hpp"

namespace pathctl {

/// Wrap an angle [rad] into [-pi, pi). Non-finite input is returned unchanged
/// (callers validate their inputs; wrapping must not hide a NaN).
template <class S>
inline S wrap_angle(S a) noexcept {
  if (!std::isfinite(a)) {
    return a;
  }
  const S two_pi = S(2) * pi<S>();
  if (a >= -pi<S>() && a < pi<S>()) {
    return a;
  }
  S r = std::fmod(a + pi<S>(), two_pi);
  if (r < S(0)) {
    r += two_pi;
  }
  r -= pi<S>();
  // fmod can round to exactly +pi in float; keep the half-open interval.
  return r >= pi<S>() ? r - two_pi : r;
}

/// Smallest signed difference a - b [rad], in [-pi, pi).
template <class S>
inline S angle_diff(S a, S b) noexcept {
  return wrap_angle(a - b);
}

/// Convert degrees to radians.
template <class S>
constexpr S deg_to_rad(S deg) noexcept {
  return deg * pi<S>() / S(180);
}

/// Convert radians to degrees.
template <class S>
constexpr S rad_to_deg(S rad) noexcept {
  return rad * S(180) / pi<S>();
}

}  // namespace pathctl
