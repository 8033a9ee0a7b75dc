// SPDX-License-Identifier: MIT
// pathctl - the controller contract (core: below every law, policy,
// planner and composition; it needs only the core types).
//
// A controller C<Model> is a function object:
//
//   C::Output out = controller(observation, path, state);  // const, noexcept
//
// It holds only its immutable Params and the Model. Everything that evolves
// (projection hint, virtual target, integrators, filters, estimators) lives
// in C::State, owned by the caller. A step never allocates, throws or prints,
// and never returns a non-finite number: bad input gives a Status other than
// ok and the model's safe command (stop, hold steering).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include "pathctl/core/angles.hpp"
#include "pathctl/core/scalar.hpp"
#include "pathctl/core/status.hpp"
#include "pathctl/core/types.hpp"
#include "pathctl/core/validation.hpp"

namespace pathctl {

template <class S>
class ObstacleSet;  // world/obstacle_set.hpp

/// The nearest obstacle as seen from the robot.
template <class S>
struct ObstacleObservation {
  bool valid{false};  ///< false when no obstacle is known
  S range{0};         ///< distance from the robot's reference point [m]
  S bearing{0};       ///< direction in the body frame, CCW from +x [rad]
};

/// A followed target (person, robot).
template <class S>
struct TargetObservation {
  bool valid{false};  ///< false when no target is tracked
  Pose2<S> pose{};    ///< target pose in the world frame [m, m, rad]
  S speed{0};         ///< target speed along its heading [m/s]
};

/// Measured wheel or tread ground speeds (differential and skid-steer drives).
template <class S>
struct WheelObservation {
  bool valid{false};  ///< false when the robot does not report them
  S left{0};          ///< left wheel/tread speed [m/s]
  S right{0};         ///< right wheel/tread speed [m/s]
};

/// What a controller sees each cycle.
template <class S>
struct Observation {
  Pose2<S> pose{};    ///< measured pose of the model's reference point [m, m, rad]
  Twist2<S> twist{};  ///< measured body twist [m/s, m/s, rad/s]
  S steering{0};      ///< measured front steering angle, car-like models [rad]
  /// Time since the previous call [s], in [dt_min(), dt_max()]. No usable
  /// default: left unset (NaN) every step returns Status::invalid_input, so
  /// a loop that forgets it cannot run on a silent 0.02 s.
  S dt{std::numeric_limits<S>::quiet_NaN()};
  ObstacleObservation<S> obstacle{};  ///< nearest obstacle, if any
  TargetObservation<S> target{};      ///< followed target, if any
  WheelObservation<S> wheels{};       ///< measured wheel/tread speeds, if any
  /// Obstacle points in the world frame (built index), for laws that need
  /// more than the nearest obstacle (Dwa, the local planner); may be null.
  const ObstacleSet<S>* obstacles{nullptr};
};

/// Which speed enters a law's equations where they use the vehicle's speed
/// (the Stanley denominator k_soft + v of eq. 6.21, the pure-pursuit
/// look-ahead l = k v of eqs. 6.18-6.20). The equations mean the measured
/// speed; the commanded one differs by the whole gap while the speed loop is
/// still accelerating (start-up, after a stop).
enum class SpeedSource {
  measured,   ///< |measured body velocity| from Observation::twist (the default)
  commanded,  ///< the speed the law commands this step
};

/// Diagnostics of one control step. All values are finite.
template <class S>
struct Diagnostics {
  S s{0};          ///< arc length of the reference point on the path [m]
  S x_e{0};        ///< along-track error in the path frame [m]
  S y_e{0};        ///< lateral error, positive left of the path [m]
  S theta_e{0};    ///< heading error wrap(theta - theta_path) [rad]
  S kappa{0};      ///< path curvature at s [1/m]
  S remaining{0};  ///< path length left after s [m]
  S lyapunov{0};   ///< Lyapunov value where the law has one, else 0
  bool has_lyapunov{false};  ///< true when `lyapunov` is meaningful
  S v{0};          ///< commanded forward speed of the reference point [m/s]
  S omega{0};      ///< commanded yaw rate [rad/s]
  bool reacquired{false};  ///< the projection fell back to a global search
  /// A model limit reduced this step's command: the law's desired speed is
  /// above the model's speed limit, or saturate() changed the command (a
  /// speed, steering, yaw-rate or tread limit). The status stays what it
  /// is (ok): this flag is how the caller sees that the robot is asked for
  /// less than the parameters say (for example a cruise speed of 8 m/s on a
  /// model limited to 1.5 m/s).
  bool limited{false};
  /// The robot finished the path beside or beyond its end and this step's
  /// command drives it back to the end point (Status::fallback; see
  /// detail::end_of_path). Speed policies leave such a command unscaled.
  bool homing{false};
  /// A car-like robot is cutting a stretch of path tighter than it can turn
  /// (TightTurnMode::cut): from its minimum turning radius before the
  /// stretch until it has rejoined the path after it. Its speed is capped
  /// by TightTurn::speed and its lateral error bounded by
  /// TightTurn::max_deviation on those steps.
  bool cutting{false};
};

/// Result of a control step: the model's native command, a Status and
/// diagnostics.
template <class Command, class S>
struct Output {
  Command command{};        ///< native command, already saturated by the model
  Status status{Status::ok};  ///< ok, goal_reached, or why the command is a safe stop
  Diagnostics<S> diag{};    ///< errors and internal values of this step
};

/// Smallest accepted Observation::dt [s]. A shorter step (a denormal, a
/// repeated timestamp) would turn a difference quotient into a huge or
/// non-finite number; it is rejected with Status::invalid_input.
template <class S>
constexpr S dt_min() noexcept {
  return S(1e-5);
}

/// Largest accepted Observation::dt [s]. A longer gap means the loop stalled
/// and every integrated state is stale; the step is rejected with
/// Status::invalid_input (safe stop, state untouched) and the next regular
/// step resumes.
template <class S>
constexpr S dt_max() noexcept {
  return S(10);
}

/// A measured speed this many times the model's limit (or a yaw rate this
/// many times max(1 rad/s, the model's limit)) is a sensor fault, not motion:
/// Status::invalid_input.
template <class S>
constexpr S sensor_fault_factor() noexcept {
  return S(1000);
}

namespace detail {

/// The validation of a law: its model's (within "model"), then its
/// parameters' (within "params"), reported for the law named `law`.
template <class Model, class Params>
inline Validation law_validation(const char* law, const Model& model, const Params& params) noexcept {
  return Validator(law).sub("model", model.validate()).sub("params", params.validate()).result();
}


/// Validate an observation: finite pose, twist, steering and wheel speeds,
/// |steering| <= pi, dt in [dt_min, dt_max].
template <class S>
inline Status check_observation(const Observation<S>& o) noexcept {
  if (!o.pose.is_finite() || !o.twist.is_finite() || !is_finite(o.steering) ||
      (o.wheels.valid && !all_finite(o.wheels.left, o.wheels.right))) {
    return Status::invalid_input;
  }
  if (!(std::abs(o.steering) <= pi<S>())) return Status::invalid_input;
  if (!(o.dt >= dt_min<S>() && o.dt <= dt_max<S>())) {
    return Status::invalid_input;
  }
  return Status::ok;
}

/// Validate the magnitudes of an observation against a model's limits
/// (sensor_fault_factor): a speed of 1e308 m/s is finite but not a
/// measurement, and it would overflow whatever is sized from it.
template <class S, class Model>
inline Status check_magnitudes(const Observation<S>& o, const Model& model) noexcept {
  const S k = sensor_fault_factor<S>();
  const S v_lim = k * model.max_speed();
  const S w_lim = k * std::max(S(1), model.max_omega());
  if (!(std::abs(o.twist.vx) <= v_lim && std::abs(o.twist.vy) <= v_lim && std::abs(o.twist.omega) <= w_lim)) {
    return Status::invalid_input;
  }
  if (o.wheels.valid && !(std::abs(o.wheels.left) <= v_lim && std::abs(o.wheels.right) <= v_lim)) {
    return Status::invalid_input;
  }
  return Status::ok;
}

/// The speed [m/s] a law's equation uses (SpeedSource): the magnitude of the
/// measured body velocity, or the commanded speed (its magnitude).
template <class S>
inline S law_speed(SpeedSource source, const Observation<S>& obs, S commanded) noexcept {
  // The twist is bounded by check_magnitudes: its squares cannot overflow.
  return source == SpeedSource::measured ? std::sqrt(sq(obs.twist.vx) + sq(obs.twist.vy)) : std::abs(commanded);
}

/// The safe output: the model's stop command and the given status.
template <class Model, class S = typename Model::Scalar>
inline Output<typename Model::Command, S> safe_output(const Model& model,
                                                       const typename Model::State& x,
                                                       Status status) noexcept {
  Output<typename Model::Command, S> out;
  out.command = model.stop(x);
  out.status = status;
  return out;
}

/// The safe output in an output type derived from Output (a law that adds
/// fields, e.g. accelerations): the added fields keep their defaults.
template <class Out, class Model>
inline Out safe_output_as(const Model& model, const typename Model::State& x, Status status) noexcept {
  Out out;
  static_cast<Output<typename Model::Command, typename Model::Scalar>&>(out) = safe_output(model, x, status);
  return out;
}

template <class S>
inline bool diagnostics_finite(const Diagnostics<S>& d) noexcept {
  return all_finite(d.s, d.x_e, d.y_e, d.theta_e, d.kappa, d.remaining, d.lyapunov, d.v, d.omega);
}

template <class Command>
inline bool command_finite(const Command& c) noexcept {
  for (auto v : c.to_array()) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

/// Saturate the command with the model and enforce the no-non-finite rule:
/// if anything is not finite, replace the output by the safe output with
/// Status::numerical_error (keeping finite diagnostics where possible).
template <class Model, class S = typename Model::Scalar>
inline void finalize(const Model& model, const typename Model::State& x,
                     Output<typename Model::Command, S>& out) noexcept {
  const typename Model::Command wanted = out.command;
  out.command = model.saturate(out.command, x);
  {
    const auto a = wanted.to_array();
    const auto b = out.command.to_array();
    for (std::size_t k = 0; k < a.size(); ++k) {
      if (std::abs(a[k] - b[k]) > S(1e-6) * (S(1) + std::abs(a[k]))) out.diag.limited = true;
    }
  }
  if (!command_finite(out.command) || !diagnostics_finite(out.diag)) {
    out = safe_output(model, x, Status::numerical_error);
  }
}

/// `want` capped at the model's `limit`, with d.limited set when the limit
/// is the smaller (the law's parameters ask for more than the model allows).
template <class S>
inline S model_capped(S want, S limit, Diagnostics<S>& d) noexcept {
  if (want > limit) {
    d.limited = true;
    return limit;
  }
  return want;
}

/// The checks every law makes before it computes anything, in this order:
/// its own parameters and model (`valid`), the observation (finite, dt in
/// [dt_min, dt_max], magnitudes within sensor_fault_factor of the model's
/// limits) and a non-empty path. Returns Status::ok or the status to report
/// together with the safe output.
template <class S, class Path, class Model>
inline Status precheck(bool valid, const Observation<S>& obs, const Path& path, const Model& model) noexcept {
  if (!valid) return Status::invalid_params;
  if (check_observation(obs) != Status::ok) return Status::invalid_input;
  if (check_magnitudes(obs, model) != Status::ok) return Status::invalid_input;
  if (path.empty()) return Status::empty_path;
  return Status::ok;
}

/// A controller state whose values are no longer finite (overflowed, or set
/// from outside) is never kept: `st` is reset to a fresh State and the step
/// reports Status::numerical_error with the safe output; the next step
/// starts afresh. Returns that output.
template <class Out, class Model, class State>
inline Out reset_state(const Model& model, const typename Model::State& x, State& st) noexcept {
  st = State{};
  return safe_output_as<Out>(model, x, Status::numerical_error);
}

/// True for models that steer a wheel and cannot turn in place (Bicycle,
/// BiSteer: their curvature is bounded, they have steer_for_curvature()).
template <class Model, class = void>
struct has_turning_limit : std::false_type {};
template <class Model>
struct has_turning_limit<Model, std::void_t<decltype(std::declval<const Model&>().steer_for_curvature(
                                    std::declval<typename Model::Scalar>()))>> : std::true_type {};

/// Turning beyond a robot's reach that makes a stretch of path infeasible:
/// the integral of (|kappa| - kappa_max) over a run where |kappa| exceeds
/// the robot's largest curvature [rad]. 0.35 rad (20 degrees): a sharp raw
/// corner the robot cuts by centimetres passes; a U-turn of half the
/// robot's minimum radius (pi / 2 rad) does not.
template <class S>
constexpr S kInfeasibleTurn = S(0.35);
/// Heading error [rad] under which a car that has cut a tight turn counts
/// as back on the path (with its lateral error within TightTurn::rejoined).
template <class S>
constexpr S kRejoinHeading = S(0.2);
/// Spacing at which the turn check samples the path's curvature [m].
template <class S>
constexpr S kTurnCheckSpacing = S(0.05);

}  // namespace detail

/// Caller-owned memory of the turn-feasibility check of the car-like laws
/// (detail::infeasible_ahead): how far the path was examined and where the
/// first stretch tighter than the robot can turn begins. Each stretch of
/// path is examined once, so the check costs O(1) per step on average.
template <class S>
struct TurnCheck {
  S checked{S(0)};        ///< arc length up to which the path was examined [m]
  S run_start{S(-1)};     ///< start of the current run with |kappa| > kappa_max (-1: none) [m]
  S run_excess{S(0)};     ///< turning beyond the robot's reach over that run [rad]
  S infeasible_at{std::numeric_limits<S>::infinity()};  ///< start of the first infeasible run (inf: none) [m]
  S infeasible_end{std::numeric_limits<S>::infinity()};  ///< end of that run (inf: not yet examined) [m]
  Index hint{static_cast<Index>(-1)};  ///< segment hint of the last sample
  std::uint64_t path{0};  ///< identity of the examined path (0: none yet)
};

namespace detail {

/// Distance [m] from arc length s to the first stretch of `path` within
/// `lookahead` metres ahead that turns tighter than `model` can (see
/// kInfeasibleTurn), +inf when there is none; `tc` remembers what was
/// examined (reset on another path). Models that can turn in place: +inf.
template <class Model, class Path, class S>
inline S infeasible_ahead(const Model& model, const Path& path, S s, S lookahead, TurnCheck<S>& tc) noexcept {
  if constexpr (!has_turning_limit<Model>::value) {
    (void)model, (void)path, (void)s, (void)lookahead, (void)tc;
    return std::numeric_limits<S>::infinity();
  } else {
    if (path_changed(tc.path, path) || tc.path == 0) {
      tc = TurnCheck<S>{};
      tc.path = path_id(path);
      if (tc.path == 0) tc.path = 1;  // path types without an identity: remembered as "seen"
    }
    const S kmax = model.max_curvature();
    const S end = std::min(path.length(), s + std::max(lookahead, S(0)));
    const S h = kTurnCheckSpacing<S>;
    // At most a bounded number of samples per step (a long look-ahead on a
    // first call is spread over the following steps).
    const S inf = std::numeric_limits<S>::infinity();
    // The first infeasible run ahead, then its end (which may lie beyond the
    // look-ahead: found on later steps).
    for (int n = 0; n < 256 && tc.infeasible_end == inf && (tc.checked < end || tc.infeasible_at < inf); ++n) {
      const S a = tc.checked, b = std::min(a + h, path.length());
      const auto q = path.at(b, tc.hint);
      tc.hint = q.segment;
      const S excess = std::abs(q.kappa) - kmax;
      if (excess > S(0)) {
        if (tc.run_start < S(0)) tc.run_start = a;
        tc.run_excess += excess * (b - a);
        if (tc.infeasible_at == inf && tc.run_excess > kInfeasibleTurn<S>) tc.infeasible_at = tc.run_start;
      } else {
        if (tc.infeasible_at < inf) tc.infeasible_end = a;
        tc.run_start = S(-1);
        tc.run_excess = S(0);
      }
      tc.checked = b > a ? b : path.length();
      if (tc.infeasible_at < inf && !(b < path.length())) tc.infeasible_end = path.length();
    }
    return tc.infeasible_at - s;
  }
}

/// The turn check of a car-like law's step, with `cruise` the law's Cruise
/// (its goal approach and TightTurn) and `d` the step's diagnostics so far
/// (d.s its progress [m], d.y_e its lateral error [m]). The look-ahead
/// covers the stopping distance from the top speed plus 1 m.
///  - TightTurnMode::stop: Status::infeasible_path once the robot is within
///    the goal tolerance of a stretch it cannot turn (stop there); otherwise
///    ok, with `remaining` [m] cut to the distance to that stretch so that
///    the law's speed plans the stop before it.
///  - TightTurnMode::cut: ok, with `v_max` [m/s] capped so that the robot
///    brakes (goal.max_decel) to TightTurn::speed at its minimum turning
///    radius R before the stretch and keeps it (d.cutting set) until it is
///    past the stretch and back on the path (within TightTurn::rejoined and
///    kRejoinHeading), or 10 R past it; the law's own steering, saturated by the model, drives
///    the tightest arc. Status::infeasible_path when the lateral error
///    exceeds TightTurn::max_deviation (0: 2 R) on those steps.
template <class Model, class Path, class CruiseT, class S>
inline Status turn_limit(const Model& model, const Path& path, const CruiseT& cruise, Diagnostics<S>& d, S& remaining,
                         S& v_max, TurnCheck<S>& tc) noexcept {
  if constexpr (!has_turning_limit<Model>::value) {
    (void)model, (void)path, (void)cruise, (void)d, (void)remaining, (void)v_max, (void)tc;
    return Status::ok;
  } else {
    const auto& goal = cruise.goal;
    const auto& tt = cruise.tight_turn;
    const bool cut = tt.mode == decltype(tt.mode)::cut;
    const S vmax = model.max_speed();
    const S radius = S(1) / model.max_curvature();
    const S inf = std::numeric_limits<S>::infinity();
    if (cut && tc.infeasible_end < inf && d.s > tc.infeasible_end &&
        ((std::abs(d.y_e) <= tt.rejoined && std::abs(d.theta_e) <= kRejoinHeading<S>) ||
         d.s > tc.infeasible_end + S(10) * radius)) {
      // Past the stretch and rejoined: look for the next one.
      tc.infeasible_at = tc.infeasible_end = inf;
      tc.run_start = S(-1);
      tc.run_excess = S(0);
    }
    const S lookahead = vmax * vmax / (S(2) * goal.max_decel) + S(1);
    const S ahead = infeasible_ahead(model, path, d.s, lookahead, tc);
    if (!cut) {
      if (ahead <= goal.tolerance) return Status::infeasible_path;
      remaining = std::min(remaining, ahead);
      return Status::ok;
    }
    if (ahead > radius) {  // braking to tight_turn.speed at R before the stretch
      v_max = std::min(v_max, std::sqrt(tt.speed * tt.speed + S(2) * goal.max_decel * (ahead - radius)));
      return Status::ok;
    }
    d.cutting = true;
    v_max = std::min(v_max, tt.speed);
    const S bound = tt.max_deviation > S(0) ? tt.max_deviation : S(2) * radius;
    return std::abs(d.y_e) > bound ? Status::infeasible_path : Status::ok;
  }
}

/// The command that drives a robot able to turn in place back to the end
/// point `end` [m] of a path it has finished beside or beyond, and, with a
/// heading tolerance, to the final heading `end_heading` [rad]. The
/// reference point P moves sideways by l = body_twist(from_body(0, 1)).vy
/// [m] per rad/s of yaw rate (a skid-steer's ICR offset -x_icr; 0 for a
/// differential drive): the point C = P - l (cos theta, sin theta) l behind
/// it is the one that turns in place, and a point Q = C + a (cos theta,
/// sin theta) with a != 0 moves with body velocity (v, a omega), any
/// velocity. Q is driven straight at a target T (v and omega = v_y / a,
/// capped at max_omega) at the goal approach's speed for the distance, at
/// most 2 |QT| per second:
///  - no heading condition: T is the end point, a = l (Q is P) or, when
///    |l| is below half the lateral tolerance, a = min(half of it, 0.1 m)
///    (Q is within it of P);
///  - with GoalApproach::heading_tolerance: C must reach C_t = end - l (cos,
///    sin)(end_heading), from where turning in place to end_heading puts P
///    on the end point. While C is farther than half the lateral tolerance
///    from C_t, a = min(a quarter of it, 0.05 m) and T = C_t + a (cos,
///    sin)(end_heading) (C then ends within 2 a of C_t); then the robot
///    turns in place.
template <class Model, class Goal, class S = typename Model::Scalar>
inline typename Model::Command home_to_end(const Model& model, const typename Model::State& x, const Vec2<S>& end,
                                           S end_heading, const Goal& goal) noexcept {
  const S c = std::cos(x.pose.theta), s = std::sin(x.pose.theta);
  const S l = model.body_twist(x, model.from_body(S(0), S(1), x)).vy;
  const Vec2<S> pivot{x.pose.x - l * c, x.pose.y - l * s};
  // The offset of Q [m]: at most half the tolerance (Q within it of the
  // point it stands for), at most 0.1 m (a far offset swings the robot).
  S a = std::min(goal.lateral_tolerance / S(2), S(0.1));
  Vec2<S> target = end;
  if (goal.heading_tolerance > S(0)) {
    const S ce = std::cos(end_heading), se = std::sin(end_heading);
    const Vec2<S> c_t{end.x - l * ce, end.y - l * se};
    if (std::hypot(c_t.x - pivot.x, c_t.y - pivot.y) <= goal.lateral_tolerance / S(2)) {
      const S w = clamp(S(2) * angle_diff(end_heading, x.pose.theta), -model.max_omega(), model.max_omega());
      return model.saturate(model.from_body(S(0), w, x), x);
    }
    a /= S(2);
    target = {c_t.x + a * ce, c_t.y + a * se};
  } else if (std::abs(l) >= goal.lateral_tolerance / S(2)) {
    a = l;
  }
  const S dx = target.x - (pivot.x + a * c), dy = target.y - (pivot.y + a * s);
  const S d = std::hypot(dx, dy);
  S v = S(0), w = S(0);
  if (d > tiny<S>()) {
    const S speed = std::min(std::max(goal.limit(d, model.max_speed()), goal.min_speed), S(2) * d);
    const S bx = (c * dx + s * dy) / d * speed, by = (-s * dx + c * dy) / d * speed;
    const S k = std::min(S(1), model.max_omega() * std::abs(a) / std::max(std::abs(by), tiny<S>()));
    v = k * bx;
    w = k * by / a;
  }
  return model.saturate(model.from_body(v, w, x), x);
}

/// The heading [rad] a robot should have at the end of `path`: the path's
/// final heading, turned by pi when its last sub-path is driven in reverse.
template <class Path>
inline auto end_heading(const Path& path) noexcept {
  const auto b = path.at(path.length());
  return path.direction() == Direction::forward ? b.theta : wrap_angle(b.theta + pi<decltype(b.theta)>());
}

/// The goal output: the model's stop command with `status` (goal_reached,
/// unreachable_goal or infeasible_path) and the diagnostics already in
/// `out`, finalized. Returns `out`.
template <class Model, class S = typename Model::Scalar>
inline Output<typename Model::Command, S>& stop_at_goal(const Model& model, const typename Model::State& x,
                                                         Output<typename Model::Command, S>& out,
                                                         Status status = Status::goal_reached) noexcept {
  out.command = model.stop(x);
  out.status = status;
  finalize(model, x, out);
  return out;
}

/// The output of a step that goal_status() did not answer with ok: for
/// Status::fallback (a robot that can turn in place, beside or beyond the
/// end) the command that drives it back to the end point (home_to_end),
/// status fallback; otherwise the stop of stop_at_goal(). Returns `out`.
template <class Model, class Path, class Goal, class S = typename Model::Scalar>
inline Output<typename Model::Command, S>& end_of_path(const Model& model, const typename Model::State& x,
                                                        Output<typename Model::Command, S>& out, Status status,
                                                        const Path& path, const Goal& goal) noexcept {
  if (status != Status::fallback) return stop_at_goal(model, x, out, status);
  const auto b = path.at(path.length());
  out.command = home_to_end(model, x, Vec2<S>{b.x, b.y}, end_heading(path), goal);
  const Twist2<S> tw = model.body_twist(x, out.command);
  out.diag.v = tw.vx;
  out.diag.omega = tw.omega;
  out.diag.homing = true;
  out.status = Status::fallback;
  finalize(model, x, out);
  return out;
}

/// The goal status of a step (GoalApproach::at_end, the one goal
/// definition): `remaining` [m] left on `path`, the robot's pose and
/// measured twist in `obs`. The distance to the end point and the speed at
/// which the robot closes in on it are only computed when the remaining
/// length is within the tolerance, so a step costs nothing extra before the
/// end.
///
/// A robot that can turn in place (every model but the car-like ones) is
/// driven back onto the end instead: beside or beyond it (or, with a
/// heading tolerance, facing away from the final heading), the answer is
/// Status::fallback, and end_of_path() gives the command that drives it
/// back (no ok with a stop, no unreachable_goal while it can get there).
template <class Model, class Goal, class Path, class S>
inline Status goal_status(const Model& model, const Goal& goal, S remaining, const Path& path,
                          const Observation<S>& obs) noexcept {
  (void)model;
  if (!goal.reached(remaining)) return Status::ok;
  const auto b = path.at(path.length());
  const S dx = b.x - obs.pose.x, dy = b.y - obs.pose.y;
  const S d = std::hypot(dx, dy);
  if (!has_turning_limit<Model>::value) {
    if (d > goal.lateral_tolerance) return Status::fallback;
    const bool facing = !(goal.heading_tolerance > S(0)) ||
                        std::abs(angle_diff(obs.pose.theta, end_heading(path))) <= goal.heading_tolerance;
    return facing ? Status::goal_reached : Status::fallback;
  }
  // Closing speed: the measured world velocity along the direction to the end point.
  const S c = std::cos(obs.pose.theta), s = std::sin(obs.pose.theta);
  const S vx = c * obs.twist.vx - s * obs.twist.vy, vy = s * obs.twist.vx + c * obs.twist.vy;
  const S closing = d > tiny<S>() ? (vx * dx + vy * dy) / d : S(0);
  return goal.at_end(remaining, d, closing);
}

/// Frenet errors of a pose against a projection (heading error against the
/// direction of travel: the path heading, or its opposite when reversing).
/// `Proj` is the path's projection type (Projection<S> for Polyline).
template <class S, class Proj>
inline void fill_errors(Diagnostics<S>& d, const Proj& p, const Pose2<S>& pose,
                        S path_length, Direction dir) noexcept {
  d.s = p.s;
  d.x_e = p.along;
  d.y_e = p.lateral;
  const S ref = dir == Direction::forward ? p.theta : p.theta + pi<S>();
  d.theta_e = angle_diff(pose.theta, ref);
  d.kappa = p.kappa;
  d.remaining = std::max(path_length - p.s, S(0));
  d.reacquired = p.reacquired;
}

/// The pose as the law sees it: unchanged when driving forward; when
/// reversing, the heading is turned by pi so that a forward law drives the
/// flipped robot, whose speed is then negated (see docs/concepts.md).
template <class S>
inline Pose2<S> driving_pose(const Pose2<S>& pose, Direction dir) noexcept {
  return dir == Direction::forward ? pose : Pose2<S>{pose.x, pose.y, wrap_angle(pose.theta + pi<S>())};
}

}  // namespace detail
}  // namespace pathctl
