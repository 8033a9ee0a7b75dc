// SPDX-License-Identifier: MIT
// pathctl - Pure pursuit (Coulter 1992; thesis section 6.4.2).
//
// The robot drives the circular arc through its reference point, tangent to
// its heading, that reaches the look-ahead point on the path. With alpha the
// bearing of that point in the body frame and l_ah its distance (eq. 6.18):
//   curvature k = 2 sin(alpha) / l_ah,
//   unicycle / skid-steer / omni: omega = v k = 2 v sin(alpha) / l_ah,
//   Ackermann (eq. 6.19): steer = atan(2 L sin(alpha) / l_ah),
//   bi-steer  (eq. 6.20): steer = atan(L sin(alpha) / l_ah).
// The look-ahead distance l = clamp(k_l |v|, l_min, l_max) is measured along
// the path from the projection and interpolated; near the end the point
// stays on the path end. Reverse sub-paths are driven backwards by running
// the law on the flipped robot (heading + pi) and negating the speed.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "pathctl/core/contract.hpp"
#include "pathctl/detail/law_base.hpp"
#include "pathctl/core/angles.hpp"
#include "pathctl/core/scalar.hpp"
#include "pathctl/core/status.hpp"
#include "pathctl/core/types.hpp"
#include "pathctl/path/interface.hpp"
#include "pathctl/path/polyline.hpp"
#include "pathctl/speed/cruise.hpp"

namespace pathctl {

/// Parameters with defaults; speeds in m/s, distances in m.
/// (The Params of PurePursuit<Model>.)
template <class Model>
struct PurePursuitParams {
  /// Scalar type (float or double).
  using S = typename Model::Scalar;
  Cruise<S> cruise{};           ///< desired speed, lateral-acceleration limit, goal approach
  S lookahead_gain{S(0.8)};     ///< k_l in l = k_l |v| [s] (0.8 in the original code)
  S lookahead_min{S(0.4)};      ///< l_min [m], > 0
  S lookahead_max{S(6.0)};      ///< l_max [m], >= l_min
  /// Speed of the look-ahead l = k_l |v| (eqs. 6.18-6.20): the vehicle's
  /// (measured) or the commanded one.
  SpeedSource speed_source{SpeedSource::measured};
  ProjectionParams<S> projection{};  ///< windowed projection settings

  /// Field-by-field check: the first field out of its documented range
  /// (static strings: firmware-safe).
  Validation validate() const noexcept {
    return detail::Validator("PurePursuit::Params")
        .sub("cruise", cruise.validate())
        .nonnegative("lookahead_gain", lookahead_gain)
        .positive("lookahead_min", lookahead_min)
        .finite("lookahead_max", lookahead_max)
        .that(lookahead_max >= lookahead_min, "lookahead_max", lookahead_max, "at least lookahead_min")
        .result();
  }
  /// True when every field is finite and within its documented range (validate().ok()).
  bool valid() const noexcept { return validate().ok(); }
};

/// Pure pursuit path follower for any model (Unicycle, SkidSteer, Bicycle,
/// BiSteer, Omni): every model maps (speed, curvature) to its command.
template <class Model>
class PurePursuit : public detail::LawBase<Model, PurePursuitParams<Model>> {
  using Base = detail::LawBase<Model, PurePursuitParams<Model>>;
  using Base::model_, Base::p_, Base::valid_;

 public:
  using typename Base::S, typename Base::Command, typename Base::Output;
  /// The parameters (PurePursuitParams).
  using Params = PurePursuitParams<Model>;
  /// Caller-owned state.
  struct State {
    ProjectionHint<S> hint{};  ///< windowed projection hint
    Index target_segment{Polyline<S>::npos};  ///< lookup hint for the look-ahead point
    TurnCheck<S> turn{};  ///< how far the path was checked for turns tighter than the robot can (car-like models)
  };

  /// A law driving `model` (required: a law without a robot does not
  /// compile) with `params` (default: the documented gains); check valid()
  /// before use.
  explicit PurePursuit(Model model, Params params = Params{}) noexcept
      : Base("PurePursuit", model, params) {}

  /// One control step.
  template <class Path>
  Output operator()(const Observation<S>& obs, const Path& path, State& st) const noexcept {
    const typename Model::State x = model_.make_state(obs.pose, obs.steering);
    static_assert(detail::PathInterface<Path, S>::ok, "pathctl: see the path-interface error above");
    if (const Status pre = this->checked(obs, path); pre != Status::ok) return detail::safe_output(model_, x, pre);

    const Direction dir = path.direction();
    // The law needs the projection's arc length only; its Frenet errors are diagnostics.
    const Projection<S> proj = path.project(obs.pose.position(), st.hint, p_.projection);
    Output out;
    detail::fill_errors(out.diag, proj, obs.pose, path.length(), dir);
    const S remaining = out.diag.remaining;
    // Goal (GoalApproach::at_end): within the tolerance of the end along the
    // path (past the end counts as remaining = 0) and near the end point;
    // beside or beyond the end: unreachable_goal, stopped.
    if (const Status g = detail::goal_status(model_, p_.cruise.goal, remaining, path, obs); g != Status::ok) {
      return detail::end_of_path(model_, x, out, g, path, p_.cruise.goal);
    }
    // A turn ahead tighter than a car-like robot can drive: cut it slowly, or stop before it.
    S to_stop = remaining;
    S v_top = model_.max_speed();  // capped while cutting a tight turn
    if (const Status f = detail::turn_limit(model_, path, p_.cruise, out.diag, to_stop, v_top, st.turn); f != Status::ok) {
      return detail::stop_at_goal(model_, x, out, f);
    }

    detail::model_capped(p_.cruise.speed, model_.max_speed(), out.diag);
    S v = p_.cruise(v_top, to_stop, S(0));
    const S l = clamp(p_.lookahead_gain * detail::law_speed(p_.speed_source, obs, v), p_.lookahead_min,
                      p_.lookahead_max);
    const PathPoint<S> target = path.at(std::min(proj.s + l, path.length()), st.target_segment);
    st.target_segment = target.segment;

    // Bearing of the look-ahead point from the (flipped when reversing) robot.
    const Pose2<S> drive = detail::driving_pose(obs.pose, dir);
    const Vec2<S> b = to_body(drive, target.position());
    // eq. 6.18: kappa = 2 sin(alpha) / l_ah with sin alpha = b.y / |b| and
    // l_ah = |b|, guarded below by l_min / 2 so that the curvature stays
    // bounded when the point is the path end and the robot is almost there.
    // A point behind the robot (|alpha| > 90 degrees, a robot facing against
    // the path) is steered to as if it were abeam: the tightest look-ahead
    // circle towards it (eq. 6.18 as written gives kappa -> 0 as alpha -> 180
    // degrees, and the robot drives away from it).
    const S b_norm = std::sqrt(b.squared_norm());  // a point on the path near the robot: no overflow
    const S l_ah = std::max(b_norm, p_.lookahead_min / S(2));
    const S sin_alpha = b.x < S(0) ? (b.y < S(0) ? S(-1) : S(1)) : (b_norm > tiny<S>() ? b.y / b_norm : S(0));
    const S kappa = S(2) * sin_alpha / l_ah;
    v = p_.cruise.curve_limit(v, kappa);
    // Reverse: the real robot moves with -v; its curvature is -kappa.
    const S sgn = direction_sign<S>(dir);
    out.command = model_.from_curvature(sgn * v, sgn * kappa, x);
    out.diag.v = sgn * v;
    out.diag.omega = v * kappa;
    out.status = proj.reacquired ? Status::lost : Status::ok;
    detail::finalize(model_, x, out);
    return out;
  }

};

}  // namespace pathctl
