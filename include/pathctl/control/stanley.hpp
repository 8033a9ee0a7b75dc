// SPDX-License-Identifier: MIT
// pathctl - Stanley (Thrun et al. 2006, Hoffmann et al. 2007; thesis
// section 6.4.3, eq. 6.21) for Bicycle (Ackermann) and BiSteer.
//
// Eq. 6.21, phi = theta_e + atan(k e / v), in pathctl's signs (theta_e =
// theta - theta_path and e positive left of the path, so both terms steer
// against the error):
//   phi = -theta_e - atan(k e_f / (k_soft + |v|)),
// e_f the cross-track error of the front-axle centre (as in the original
// Stanley work; for BiSteer the front axle is L/2 ahead of the centre, and
// the rear wheels steer by -phi), k_soft a softening speed so the term stays
// finite at v = 0. The steering is saturated by the model.
// Reverse sub-paths: the error is taken at the rear axle, the law runs on
// the robot seen backwards (heading + pi), and the steering angle is negated
// (the front wheels trail when reversing; the curvature of the flipped robot
// is minus the real one).
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "pathctl/core/contract.hpp"
#include "pathctl/detail/law_base.hpp"
#include "pathctl/model/bicycle.hpp"
#include "pathctl/path/interface.hpp"
#include "pathctl/path/polyline.hpp"
#include "pathctl/speed/cruise.hpp"

namespace pathctl {

/// Parameters, immutable once the object is built (defaults and units per field).
/// (The Params of Stanley<Model>.)
template <class Model>
struct StanleyParams {
  /// Scalar type (float or double).
  using S = typename Model::Scalar;
  S k{S(2.0)};          ///< cross-track gain k [1/s] (1-3 in the original implementation)
  S k_soft{S(0.5)};     ///< softening speed [m/s], > 0
  S k_heading{S(1.0)};  ///< weight of the heading term [-] (1 in eq. 6.21)
  Cruise<S> cruise{};   ///< speed, lateral-acceleration limit, goal
  /// Speed in the denominator of eq. 6.21: the vehicle's (measured, as the
  /// equation means) or the commanded one.
  SpeedSource speed_source{SpeedSource::measured};
  ProjectionParams<S> projection{};  ///< settings of the windowed projection onto the path

  /// Field-by-field check: the first field out of its documented range
  /// (static strings: firmware-safe).
  Validation validate() const noexcept {
    return detail::Validator("Stanley::Params")
        .positive("k", k)
        .positive("k_soft", k_soft)
        .positive("k_heading", k_heading)
        .sub("cruise", cruise.validate())
        .result();
  }
  /// True when every field is finite and within its documented range (validate().ok()).
  bool valid() const noexcept { return validate().ok(); }
};

/// Stanley steering (thesis eq. 6.21): heading error plus atan of the front-axle cross-track error over speed; Bicycle and BiSteer.
template <class Model>
class Stanley : public detail::LawBase<Model, StanleyParams<Model>> {
  using Base = detail::LawBase<Model, StanleyParams<Model>>;
  using Base::model_, Base::p_, Base::valid_;

 public:
  using typename Base::S, typename Base::Command, typename Base::Output;
  /// The parameters (StanleyParams).
  using Params = StanleyParams<Model>;
  static_assert(std::is_same<Command, SteerCommand<S>>::value, "pathctl: Stanley drives Bicycle<S> and BiSteer<S> models only (eq. 6.21 steers a front axle)");

  /// Caller-owned state of one run; a default-constructed State starts afresh.
  struct State {
    ProjectionHint<S> axle{};   ///< projection of the steering axle
    ProjectionHint<S> robot{};  ///< projection of the reference point (progress)
    TurnCheck<S> turn{};  ///< how far the path was checked for turns tighter than the robot can (car-like models)
  };

  /// A law driving `model` (required: a law without a robot does not
  /// compile) with `params` (default: the documented gains); check valid()
  /// before use.
  explicit Stanley(Model model, Params params = Params{}) noexcept
      : Base("Stanley", model, params) {}

  /// One control step: the command for `obs` on `path`, updating `st` (const, noexcept, no allocation).
  template <class Path>
  Output operator()(const Observation<S>& obs, const Path& path, State& st) const noexcept {
    const typename Model::State x = model_.make_state(obs.pose, obs.steering);
    static_assert(detail::PathInterface<Path, S>::ok, "pathctl: see the path-interface error above");
    if (const Status pre = this->checked(obs, path); pre != Status::ok) return detail::safe_output(model_, x, pre);
    const Direction dir = path.direction();
    const bool fwd = dir == Direction::forward;
    // The axle that leads in the direction of travel.
    const Vec2<S> axle = fwd ? front_axle(x) : rear_axle(x);
    const Projection<S> pa = path.project(axle, st.axle, p_.projection);
    // The reference point's projection gives progress (goal, turn limit);
    // its Frenet errors are diagnostics.
    const Projection<S> pr = path.project(obs.pose.position(), st.robot, p_.projection);
    Output out;
    detail::fill_errors(out.diag, pr, obs.pose, path.length(), dir);
    if (const Status g = detail::goal_status(model_, p_.cruise.goal, out.diag.remaining, path, obs); g != Status::ok) {
      return detail::end_of_path(model_, x, out, g, path, p_.cruise.goal);
    }
    // A turn ahead tighter than a car-like robot can drive: cut it slowly, or stop before it.
    S to_stop = out.diag.remaining;
    S v_top = model_.max_speed();  // capped while cutting a tight turn
    if (const Status f = detail::turn_limit(model_, path, p_.cruise, out.diag, to_stop, v_top, st.turn); f != Status::ok) {
      return detail::stop_at_goal(model_, x, out, f);
    }
    const Pose2<S> drive = detail::driving_pose(obs.pose, dir);
    const S theta_e = angle_diff(drive.theta, pa.theta);
    detail::model_capped(p_.cruise.speed, model_.max_speed(), out.diag);
    S v = p_.cruise(v_top, to_stop, pa.kappa);
    const S v_law = detail::law_speed(p_.speed_source, obs, v);
    const S phi_drive = -p_.k_heading * theta_e - std::atan(p_.k * pa.lateral / (p_.k_soft + v_law));  // eq. 6.21
    const S phi = fwd ? phi_drive : -phi_drive;
    out.command = {fwd ? v : -v, phi};
    out.diag.v = out.command.v;
    out.diag.omega = out.command.v * model_.curvature(clamp(phi, -model_.limits().max_steer, model_.limits().max_steer));
    out.status = (pa.reacquired || pr.reacquired) ? Status::lost : Status::ok;
    detail::finalize(model_, x, out);
    return out;
  }

 private:
  // Front-axle centre: L ahead of the rear-axle reference (Bicycle), L/2
  // ahead of the centre (BiSteer); rear axle: the reference itself or L/2
  // behind.
  Vec2<S> front_axle(const typename Model::State& x) const noexcept { return model_.front_axle(x); }
  Vec2<S> rear_axle(const typename Model::State& x) const noexcept {
    if constexpr (std::is_same<Model, BiSteer<S>>::value) {
      return model_.rear_axle(x);
    } else {
      return x.pose.position();
    }
  }

};

}  // namespace pathctl
