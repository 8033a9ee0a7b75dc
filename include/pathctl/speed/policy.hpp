// SPDX-License-Identifier: MIT
// pathctl - speed policies that compose with any controller.
//
// A policy P offers
//   struct State;                                      (caller-owned, may be empty)
//   S operator()(obs, path, diag, state) const noexcept  -> factor in [0, 1]
// where diag are the lateral law's diagnostics of this step (speed v, yaw
// rate omega, arc length s, remaining length, curvature). The factor scales
// the law's speed; a factor never exceeds 1 (a policy never raises the speed
// above the law's own) and non-finite factors become 0.
//
// WithSpeedPolicy<Controller, Policy> is itself a controller with the same
// call: it runs the law, evaluates the policy and scales the command so the
// driven curvature is unchanged (steering angles are kept, speeds, wheel and
// tread speeds and yaw rates scale together). Compose<P1, P2, ...> multiplies
// the factors of several policies.
#pragma once

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "pathctl/core/contract.hpp"
#include "pathctl/core/scalar.hpp"
#include "pathctl/core/validation.hpp"
#include "pathctl/model/bicycle.hpp"
#include "pathctl/model/omni.hpp"
#include "pathctl/model/skid_steer.hpp"
#include "pathctl/model/unicycle.hpp"
#include "pathctl/speed/goal.hpp"
#include "pathctl/speed/obstacle_factor.hpp"

namespace pathctl {

namespace detail {

/// Clamp a policy factor into [0, 1]; NaN becomes 0.
template <class S>
inline S unit_factor(S f) noexcept {
  return f >= S(0) ? (f <= S(1) ? f : S(1)) : S(0);
}

// Scale a native command by f keeping its curvature.
template <class S>
inline UnicycleCommand<S> scale_command(const UnicycleCommand<S>& c, S f) noexcept {
  return {c.v * f, c.omega * f};
}
template <class S>
inline TreadSpeeds<S> scale_command(const TreadSpeeds<S>& c, S f) noexcept {
  return {c.left * f, c.right * f};
}
template <class S>
inline SteerCommand<S> scale_command(const SteerCommand<S>& c, S f) noexcept {
  return {c.v * f, c.steer};
}
template <class S>
inline OmniCommand<S> scale_command(const OmniCommand<S>& c, S f) noexcept {
  return {c.vx * f, c.vy * f, c.omega * f};
}

}  // namespace detail

/// A fixed speed limit: absolute [m/s] and as a fraction of the law's speed.
template <class S>
struct SpeedLimit {
  S max_speed{std::numeric_limits<S>::max()};  ///< absolute limit [m/s], > 0
  S fraction{S(1)};                            ///< fraction of the law's speed in [0, 1]
  /// Caller-owned state (this one holds nothing).
  struct State {};
  /// True when every field is finite and within its documented range.
  bool valid() const noexcept { return validate().ok(); }
  /// Field-by-field check: the first field out of its documented range.
  Validation validate() const noexcept {
    return detail::Validator("SpeedLimit")
        .that(max_speed > S(0) && !std::isnan(max_speed), "max_speed", max_speed, "> 0 (infinite allowed)")
        .in("fraction", fraction, S(0), S(1), "in [0, 1]")
        .result();
  }
  /// The speed factor in [0, 1] for this step.
  template <class Path>
  S operator()(const Observation<S>&, const Path&, const Diagnostics<S>& d, State&) const noexcept {
    const S v = std::abs(d.v);
    const S abs_f = v > max_speed ? max_speed / v : S(1);
    return detail::unit_factor(std::min(abs_f, fraction));
  }
};

/// Goal approach as a policy: the speed from which the robot stops within
/// the remaining length with bounded deceleration, exactly 0 at the goal.
template <class S>
struct GoalPolicy {
  GoalApproach<S> goal{};  ///< slow down and stop at the end of the path
  /// Caller-owned state (this one holds nothing).
  struct State {};
  /// True when every field is finite and within its documented range.
  bool valid() const noexcept { return validate().ok(); }
  /// Field-by-field check: the first field out of its documented range.
  Validation validate() const noexcept { return detail::Validator("GoalPolicy").sub("goal", goal.validate()).result(); }
  /// The speed factor in [0, 1] for this step.
  template <class Path>
  S operator()(const Observation<S>&, const Path&, const Diagnostics<S>& d, State&) const noexcept {
    const S v = std::abs(d.v);
    if (goal.reached(d.remaining)) return S(0);
    if (!(v > tiny<S>())) return S(1);
    return detail::unit_factor(goal.limit(d.remaining, v) / v);
  }
};

/// The obstacle factor of eq. 5.2 as a policy.
template <class S>
struct ObstaclePolicy {
  ObstacleFactor<S> factor{};  ///< the obstacle factor (eq. 5.2)
  /// Caller-owned state (this one holds nothing).
  struct State {};
  /// True when every field is finite and within its documented range.
  bool valid() const noexcept { return validate().ok(); }
  /// Field-by-field check: the first field out of its documented range.
  Validation validate() const noexcept {
    return detail::Validator("ObstaclePolicy").sub("factor", factor.validate()).result();
  }
  /// The speed factor in [0, 1] for this step.
  template <class Path>
  S operator()(const Observation<S>& o, const Path&, const Diagnostics<S>&, State&) const noexcept {
    return detail::unit_factor(factor(o.obstacle));
  }
};

/// The product of several policies.
template <class... Ps>
struct Compose {
  std::tuple<Ps...> parts;  ///< the composed policies
  /// Caller-owned state of one run; a default-constructed State starts afresh.
  struct State {
    std::tuple<typename Ps::State...> parts;  ///< one state per part
  };
  Compose() = default;
  /// The product of the given policies.
  explicit Compose(Ps... ps) : parts(std::move(ps)...) {}
  /// True when every field is finite and within its documented range.
  bool valid() const noexcept {
    return std::apply([](const auto&... p) { return (p.valid() && ...); }, parts);
  }
  /// The product of every part's factor in [0, 1].
  template <class S, class Path>
  S operator()(const Observation<S>& o, const Path& path, const Diagnostics<S>& d, State& st) const noexcept {
    return product(o, path, d, st, std::index_sequence_for<Ps...>{});
  }

 private:
  template <class S, class Path, std::size_t... I>
  S product(const Observation<S>& o, const Path& path, const Diagnostics<S>& d, State& st,
            std::index_sequence<I...>) const noexcept {
    S f = S(1);
    ((f *= detail::unit_factor(std::get<I>(parts)(o, path, d, std::get<I>(st.parts)))), ...);
    return f;
  }
};

/// A controller whose speed is shaped by a policy.
template <class Controller, class Policy>
class WithSpeedPolicy {
 public:
  /// Result of one step: command, status, diagnostics.
  using Output = typename Controller::Output;
  /// Caller-owned state of one run; a default-constructed State starts afresh.
  struct State {
    typename Controller::State law{};  ///< the law's state
    typename Policy::State policy{};  ///< the policy's state
  };

  /// Wrap law `c` with speed policy `p`.
  WithSpeedPolicy(Controller c, Policy p) : c_(std::move(c)), p_(std::move(p)) {}

  /// The wrapped law.
  const Controller& controller() const noexcept { return c_; }
  /// The speed policy.
  const Policy& policy() const noexcept { return p_; }
  /// True when every field is finite and within its documented range.
  bool valid() const noexcept { return c_.valid() && p_.valid(); }

  /// One control step: the command for `obs` on `path`, updating `st` (const, noexcept, no allocation).
  template <class S, class Path>
  Output operator()(const Observation<S>& obs, const Path& path, State& st) const noexcept {
    if (!p_.valid()) {
      // Invalid policy parameters: the law's model's safe stop, like any
      // other invalid parameter (the measured steering held, clamped).
      const auto& m = c_.model();
      return detail::safe_output_as<Output>(m, m.make_state(obs.pose, is_finite(obs.steering) ? obs.steering : S(0)),
                                           Status::invalid_params);
    }
    Output out = c_(obs, path, st.law);
    if (!is_operational(out.status) || out.diag.homing) return out;
    const S f = detail::unit_factor(p_(obs, path, out.diag, st.policy));
    out.command = detail::scale_command(out.command, f);
    out.diag.v *= f;
    out.diag.omega *= f;
    return out;
  }

 private:
  Controller c_;
  Policy p_;
};

/// Wrap a controller with a speed policy.
template <class Controller, class Policy>
WithSpeedPolicy<Controller, Policy> with_speed_policy(Controller c, Policy p) {
  return {std::move(c), std::move(p)};
}

}  // namespace pathctl
