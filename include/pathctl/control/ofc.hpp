// SPDX-License-Identifier: MIT
// pathctl - Ofc: the object-following controller of thesis section 6.4.5
// (Olmedo et al. 2014, Leigh et al. 2015).
//
// A goal point G is fixed in the robot frame; M is the followed object in
// the robot frame (Observation::target), or, in path mode, the point
// `path_lookahead` metres ahead of the projection on the path. r = M - G.
// One PID turns the angle error into the yaw rate, one PID the distance
// error into the speed. The thesis names "the angle of r" and "the magnitude
// of r"; taken literally the angle of r flips by pi when the object is
// closer than G, and |r| cannot tell too close from too far, so pathctl uses
//   angle error    = bearing(M) - bearing(G)        (r's direction seen from O)
//   distance error = (M - G) . G / |G|              (signed, positive: too far)
// plus the object's speed as a feed-forward of the speed (optional). The
// speed is kept >= 0 (no reversing towards a person) unless allowed.
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "pathctl/core/contract.hpp"
#include "pathctl/detail/law_base.hpp"
#include "pathctl/control/pid.hpp"
#include "pathctl/model/bicycle.hpp"
#include "pathctl/path/interface.hpp"
#include "pathctl/path/polyline.hpp"
#include "pathctl/speed/cruise.hpp"

namespace pathctl {

/// Parameters, immutable once the object is built (defaults and units per field).
/// (The Params of Ofc<Model>.)
template <class Model>
struct OfcParams {
  /// Scalar type (float or double).
  using S = typename Model::Scalar;
  /// What the controller follows.
  enum class Mode { target, path };
  Mode mode{Mode::target};  ///< follow the object (target) or a point ahead on the path
  Vec2<S> goal{S(1.5), S(0)};     ///< G in the robot frame [m], |G| > 0
  typename Pid<S>::Params angle_pid{angle_defaults()};     ///< yaw rate from the angle error
  typename Pid<S>::Params distance_pid{distance_defaults()};  ///< speed from the distance error
  bool target_speed_feedforward{true};  ///< add the object's speed to the speed
  bool allow_reverse{false};  ///< may drive backwards to keep the distance
  S path_lookahead{S(1.5)};       ///< path mode: target this far ahead [m]
  Cruise<S> cruise{};             ///< path mode: speed and goal approach
  S max_speed{S(2.0)};            ///< [m/s]
  S max_omega{S(1.5)};            ///< [rad/s]
  ProjectionParams<S> projection{};  ///< settings of the windowed projection onto the path

  /// Default PID of the angle channel.
  static typename Pid<S>::Params angle_defaults() noexcept {
    typename Pid<S>::Params p;
    p.kp = S(2.0);
    p.kd = S(0.1);
    p.tau_d = S(0.05);
    return p;
  }
  /// Default PID of the distance channel.
  static typename Pid<S>::Params distance_defaults() noexcept {
    typename Pid<S>::Params p;
    p.kp = S(1.0);
    p.ki = S(0.2);
    p.i_min = S(-2);
    p.i_max = S(2);
    return p;
  }
  /// Field-by-field check: the first field out of its documented range
  /// (static strings: firmware-safe).
  Validation validate() const noexcept {
    return detail::Validator("Ofc::Params")
        .finite("goal.x", goal.x)
        .finite("goal.y", goal.y)
        .that(goal.norm() > S(1e-3), "goal.x", goal.x, "such that |goal| > 1e-3 m")
        .positive("path_lookahead", path_lookahead)
        .positive("max_speed", max_speed)
        .positive("max_omega", max_omega)
        .sub("angle_pid", angle_pid.validate())
        .sub("distance_pid", distance_pid.validate())
        .sub("cruise", cruise.validate())
        .result();
  }
  /// True when every field is finite and within its documented range (validate().ok()).
  bool valid() const noexcept { return validate().ok(); }
};

/// OFC, object-following control (thesis section 6.4.5): keeps an object (target mode) or a point ahead on the path (path mode) at a goal position in the body frame.
template <class Model>
class Ofc : public detail::LawBase<Model, OfcParams<Model>> {
  using Base = detail::LawBase<Model, OfcParams<Model>>;
  using Base::model_, Base::p_, Base::valid_;

 public:
  using typename Base::S, typename Base::Command, typename Base::Output;
  /// The parameters (OfcParams).
  using Params = OfcParams<Model>;
  static constexpr bool steered = std::is_same<Command, SteerCommand<S>>::value;  ///< true for car-like (steered) models

  /// What the controller follows.
  using Mode = typename OfcParams<Model>::Mode;

  /// Caller-owned state of one run; a default-constructed State starts afresh.
  struct State {
    typename Pid<S>::State angle{};  ///< PID state of the angle channel
    typename Pid<S>::State dist{};   ///< PID state of the distance channel
    ProjectionHint<S> hint{};  ///< windowed projection hint
    Index segment{Polyline<S>::npos};  ///< path lookup hint (segment of the last query)
    TurnCheck<S> turn{};  ///< path mode: how far the path was checked for turns tighter than the robot can (car-like models)
  };

  /// A law driving `model` (required: a law without a robot does not
  /// compile) with `params` (default: the documented gains); check valid()
  /// before use.
  explicit Ofc(Model model, Params params = Params{}) noexcept
      : Base("Ofc", model, params) {}

  /// One control step: the command for `obs` on `path`, updating `st` (const, noexcept, no allocation).
  template <class Path>
  Output operator()(const Observation<S>& obs, const Path& path, State& st) const noexcept {
    static_assert(detail::PathInterface<Path, S>::ok, "pathctl: see the path-interface error above");
    const typename Model::State x = model_.make_state(obs.pose, obs.steering);
    if (!valid_) return detail::safe_output(model_, x, Status::invalid_params);
    if (detail::check_observation(obs) != Status::ok || detail::check_magnitudes(obs, model_) != Status::ok)
      return detail::safe_output(model_, x, Status::invalid_input);
    Output out;
    Vec2<S> M{};
    S object_speed = S(0);
    if (p_.mode == Mode::target) {
      if (!obs.target.valid || !obs.target.pose.is_finite() || !is_finite(obs.target.speed)) {
        return detail::safe_output(model_, x, Status::not_found);
      }
      M = to_body(obs.pose, obs.target.pose.position());
      object_speed = obs.target.speed;
      if (!path.empty()) {
        const Projection<S> pr = path.project(obs.pose.position(), st.hint, p_.projection);
        detail::fill_errors(out.diag, pr, obs.pose, path.length(), path.direction());
      }
    } else {
      if (path.empty()) return detail::safe_output(model_, x, Status::empty_path);
      const Projection<S> pr = path.project(obs.pose.position(), st.hint, p_.projection);
      detail::fill_errors(out.diag, pr, obs.pose, path.length(), path.direction());
      if (const Status g = detail::goal_status(model_, p_.cruise.goal, out.diag.remaining, path, obs); g != Status::ok) {
        return detail::end_of_path(model_, x, out, g, path, p_.cruise.goal);
      }
      // A turn ahead tighter than a car-like robot can drive: cut it slowly, or stop before it.
      S to_stop = out.diag.remaining;
      S v_top = model_.max_speed();  // capped while cutting a tight turn
      if (const Status f = detail::turn_limit(model_, path, p_.cruise, out.diag, to_stop, v_top, st.turn);
          f != Status::ok) {
        return detail::stop_at_goal(model_, x, out, f);
      }
      const PathPoint<S> t = path.at(std::min(pr.s + p_.path_lookahead, path.length()), st.segment);
      st.segment = t.segment;
      M = to_body(obs.pose, t.position());
      object_speed = p_.cruise(v_top, to_stop, pr.kappa);
    }
    const S e_angle = angle_diff(std::atan2(M.y, M.x), std::atan2(p_.goal.y, p_.goal.x));
    const Vec2<S> gdir = p_.goal * (S(1) / p_.goal.norm());
    const S e_dist = (M - p_.goal).dot(gdir);
    const S w = clamp(pid_angle().update(e_angle, -e_angle, obs.dt, st.angle), -p_.max_omega, p_.max_omega);
    S v = (p_.target_speed_feedforward || p_.mode == Mode::path ? object_speed : S(0));
    if (p_.mode == Mode::target) v += pid_dist().update(e_dist, -e_dist, obs.dt, st.dist);
    if (st.angle.fault || st.dist.fault) return detail::safe_output(model_, x, Status::numerical_error);
    v = clamp(v, p_.allow_reverse ? -p_.max_speed : S(0), detail::model_capped(p_.max_speed, model_.max_speed(), out.diag));
    if constexpr (steered) {
      out.command = std::abs(v) > tiny<S>() ? model_.from_curvature(v, w / v, x) : model_.stop(x);
    } else {
      out.command = model_.from_body(v, w, x);
    }
    out.diag.v = v;
    out.diag.omega = w;
    out.status = Status::ok;
    detail::finalize(model_, x, out);
    return out;
  }

 private:
  Pid<S> pid_angle() const noexcept { return Pid<S>(p_.angle_pid); }
  Pid<S> pid_dist() const noexcept { return Pid<S>(p_.distance_pid); }

};

}  // namespace pathctl
