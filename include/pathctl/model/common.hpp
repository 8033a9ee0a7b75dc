// SPDX-License-Identifier: MIT
// pathctl - what every kinematic model offers.
//
// A model M<S> names
//   M::State    (at least `Pose2<S> pose`; car-like models add `steer`),
//   M::Command  (its native command, with `channels`, to_array, from_array),
//   M::Params, M::Limits,
// and offers, all const and noexcept:
//   M()                           -> no robot: validate() fails with field "robot"
//   M(params, limits)             -> the robot; every field must be given
//                                    (fields start unset(); presets.hpp names robots)
//   check()                       -> Error (Status::ok when valid)
//   valid()                       -> bool
//   body_twist(state, command)    -> Twist2, the body motion the command makes
//   from_body(v, omega, state)    -> Command for a forward speed and yaw rate
//   from_curvature(v, k, state)   -> Command for speed v along curvature k
//   saturate(command, state)      -> Command within the limits
//   stop(state)                   -> the safe command (stop, hold steering)
//   integrate(state, command, dt) -> State, exact for a constant command
//   rate_limits()                 -> per-channel maximum rate (for plants)
//   channel_limits()              -> per-channel maximum magnitude (for plants)
//   max_speed()                   -> the speed limit of the reference point
// Reference point: the pose's position (centre for unicycle, skid-steer,
// bi-steer and omni; rear-axle centre for the bicycle).
#pragma once

#include <array>
#include <limits>
#include <type_traits>
#include <utility>

#include "pathctl/core/scalar.hpp"
#include "pathctl/core/status.hpp"
#include "pathctl/core/types.hpp"
#include "pathctl/core/validation.hpp"

namespace pathctl {

/// The value of a robot number that was not given (NaN): models have no
/// default robot, so every Params and Limits field of a model starts unset
/// and validate() names the first one left so.
template <class S>
constexpr S unset() noexcept {
  return std::numeric_limits<S>::quiet_NaN();
}

namespace detail {

/// "No limit" for a rate channel.
template <class S>
constexpr S no_limit() noexcept {
  return std::numeric_limits<S>::max();
}

/// Check that a limit is finite and strictly positive.
template <class S>
inline bool positive_finite(S x) noexcept {
  return is_finite(x) && x > S(0);
}

/// Scale a pair so that max(|a|, |b|) <= m, keeping the ratio a : b (so the
/// commanded curvature is preserved). Non-finite values become zero.
template <class S>
inline void scale_pair_to(S& a, S& b, S m) noexcept {
  if (!all_finite(a, b)) {
    a = b = S(0);
    return;
  }
  const S big = std::max(std::abs(a), std::abs(b));
  if (big > m && big > S(0)) {
    const S k = m / big;
    a *= k;
    b *= k;
  }
}

inline Error ok_error() { return Error{Status::ok, {}}; }

template <class T, class = void>
struct has_steer : std::false_type {};
template <class T>
struct has_steer<T, std::void_t<decltype(std::declval<T>().steer)>> : std::true_type {};

}  // namespace detail

/// The steering angle of a model state [rad]: `steer` for car-like models,
/// 0 for models without steering.
template <class State>
inline auto steering_of(const State& x) noexcept -> decltype(x.pose.theta) {
  if constexpr (detail::has_steer<State>::value) {
    return x.steer;
  } else {
    return decltype(x.pose.theta)(0);
  }
}

namespace detail {

}  // namespace detail
}  // namespace pathctl
