// SPDX-License-Identifier: MIT
// pathctl - OrthExp: the orthogonal-exponential approach (Mojaev and Zell
// 2004, Li et al. 2007; thesis section 3.2 and 3.4, eqs. 3.1-3.4 and 3.11)
// for every model.
//
// The robot approaches the path along the exponential x_n = x_n0 exp(-k x_t)
// (eq. 3.1) in the frame of its orthogonal projection, i.e. in the
// direction phi_c = atan(-k x_n) (eq. 3.2) relative to the path tangent
// theta_t, with speed v (eq. 3.3 / 3.11; constant v_n in the original
// approach, eq. 3.10 when wrapped with HeuristicSpeed). In the robot frame
// the direction error is R_phi_c = phi_c + theta_t - theta (section 3.4).
//  * Omni: translate in world direction alpha = phi_c + theta_t (eq. 3.4) and
//    turn independently: w = k1 (e_theta + k2 e_theta'), e_theta = theta_d -
//    theta, towards a fixed heading, along the path, or at a look-at point.
//  * Unicycle / SkidSteer: w = Kp R_phi_c + Kd d(R_phi_c)/dt (PD, Mojaev and
//    Zell; the robot-frame angle so that the error vanishes on the path).
//  * Bicycle / BiSteer: steering = PID(R_phi_c) (Kp = 1, Ki = Kd = 0 in the
//    experiments); bi-steer is symmetric, phi_r = -phi_f, and the PID output
//    is the total steering phi = phi_f - phi_r, so phi_f = phi / 2.
// Reverse sub-paths run the law for the robot seen backwards (non-omni
// models) and negate the speed (and, for steered models, the steering); an
// omni robot translates along the path either way and turns its heading
// reference around.
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "pathctl/core/contract.hpp"
#include "pathctl/detail/law_base.hpp"
#include "pathctl/control/pid.hpp"
#include "pathctl/model/bicycle.hpp"
#include "pathctl/model/omni.hpp"
#include "pathctl/path/interface.hpp"
#include "pathctl/path/polyline.hpp"
#include "pathctl/speed/cruise.hpp"

namespace pathctl {

/// Heading reference of an omnidirectional robot.
enum class HeadingMode {
  fixed,       ///< a fixed world heading
  along_path,  ///< the path tangent
  look_at,     ///< towards a world point (the thesis's look-at point)
};

/// Parameters, immutable once the object is built (defaults and units per field).
/// (The Params of OrthExp<Model>.)
template <class Model>
struct OrthExpParams {
  /// Scalar type (float or double).
  using S = typename Model::Scalar;
  S k{S(2.0)};            ///< convergence of the exponential, eq. 3.1 [1/m]
  Cruise<S> cruise{};     ///< v_n (constant, the original approach), goal approach
  // Unicycle / skid-steer PD on the robot-frame angle.
  S kp{S(2.0)};           ///< [1/s]
  S kd{S(0.1)};           ///< [-]
  // Steered models: PID on the robot-frame angle (Kp = 1 in the thesis).
  typename Pid<S>::Params steer_pid{steer_defaults()};  ///< steering PID of the car-like variant
  // Omni heading control: w = k1 (e + k2 e').
  HeadingMode heading_mode{HeadingMode::along_path};  ///< what the omni robot's heading follows
  S heading{S(0)};        ///< fixed heading [rad]
  Vec2<S> look_at{};      ///< look-at point [m]
  S k1{S(2.0)};           ///< [1/s]
  S k2{S(0.1)};           ///< [s]
  ProjectionParams<S> projection{};  ///< settings of the windowed projection onto the path

  /// Default steering PID of the car-like variant.
  static typename Pid<S>::Params steer_defaults() noexcept {
    typename Pid<S>::Params p;
    p.kp = S(1);
    return p;
  }
  /// Field-by-field check: the first field out of its documented range
  /// (static strings: firmware-safe).
  Validation validate() const noexcept {
    return detail::Validator("OrthExp::Params")
        .positive("k", k)
        .positive("kp", kp)
        .nonnegative("kd", kd)
        .finite("heading", heading)
        .finite("look_at.x", look_at.x)
        .finite("look_at.y", look_at.y)
        .positive("k1", k1)
        .nonnegative("k2", k2)
        .sub("cruise", cruise.validate())
        .sub("steer_pid", steer_pid.validate())
        .result();
  }
  /// True when every field is finite and within its documented range (validate().ok()).
  bool valid() const noexcept { return validate().ok(); }
};

/// The orthogonal-exponential law (thesis eqs. 3.1-3.11): drives the robot onto the path along an exponential approach; every model.
template <class Model>
class OrthExp : public detail::LawBase<Model, OrthExpParams<Model>> {
  using Base = detail::LawBase<Model, OrthExpParams<Model>>;
  using Base::model_, Base::p_, Base::valid_;

 public:
  using typename Base::S, typename Base::Command, typename Base::Output;
  /// The parameters (OrthExpParams).
  using Params = OrthExpParams<Model>;
  static constexpr bool omni = std::is_same<Command, OmniCommand<S>>::value;  ///< true for the omnidirectional model
  static constexpr bool steered = std::is_same<Command, SteerCommand<S>>::value;  ///< true for car-like (steered) models

  /// Caller-owned state of one run; a default-constructed State starts afresh.
  struct State {
    ProjectionHint<S> hint{};  ///< windowed projection hint
    typename Pid<S>::State pid{};  ///< the steering PID's state
    S prev_error{0};  ///< previous heading error [rad] (for its derivative)
    bool started{false};  ///< false until the first step
    TurnCheck<S> turn{};  ///< how far the path was checked for turns tighter than the robot can (car-like models)
  };

  /// A law driving `model` (required: a law without a robot does not
  /// compile) with `params` (default: the documented gains); check valid()
  /// before use.
  explicit OrthExp(Model model, Params params = Params{}) noexcept
      : Base("OrthExp", model, params), pid_(limited(model, params.steer_pid)) {}

  /// One control step: the command for `obs` on `path`, updating `st` (const, noexcept, no allocation).
  template <class Path>
  Output operator()(const Observation<S>& obs, const Path& path, State& st) const noexcept {
    const typename Model::State x = model_.make_state(obs.pose, obs.steering);
    static_assert(detail::PathInterface<Path, S>::ok, "pathctl: see the path-interface error above");
    if (const Status pre = this->checked(obs, path); pre != Status::ok) return detail::safe_output(model_, x, pre);
    // Never keep a non-finite state: reset it and report numerical_error.
    if (!(is_finite(st.prev_error))) return detail::reset_state<Output>(model_, x, st);
    const Direction dir = path.direction();
    const bool fwd = dir == Direction::forward;
    const Projection<S> pr = path.project(obs.pose.position(), st.hint, p_.projection);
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
    const S phi_c = std::atan(-p_.k * pr.lateral);  // eq. 3.2
    detail::model_capped(p_.cruise.speed, model_.max_speed(), out.diag);
    const S v = p_.cruise(v_top, to_stop, pr.kappa);
    const S sgn = fwd ? S(1) : S(-1);
    if constexpr (omni) {
      // Eq. 3.4: move in world direction phi_c + theta_t (the path tangent is
      // the direction of travel; "reverse" only turns the heading reference
      // around), turn independently.
      const S alpha = phi_c + pr.theta;
      const S theta_d = p_.heading_mode == HeadingMode::fixed
                            ? p_.heading
                            : (p_.heading_mode == HeadingMode::along_path
                                   ? (fwd ? pr.theta : pr.theta + pi<S>())
                                   : std::atan2(p_.look_at.y - obs.pose.y, p_.look_at.x - obs.pose.x));
      const S e = angle_diff(theta_d, obs.pose.theta);
      const S e_dot = st.started ? angle_diff(e, st.prev_error) / obs.dt : S(0);
      st.prev_error = e;
      st.started = true;
      const S w = p_.k1 * (e + p_.k2 * e_dot);
      out.command = model_.from_world_direction(v, alpha, w, x);
      out.diag.v = v;
      out.diag.omega = w;
    } else {
      // Robot-frame angle R_phi_c = phi_c + theta_t - theta (driving frame).
      const Pose2<S> drive = detail::driving_pose(obs.pose, dir);
      const S e = angle_diff(phi_c + pr.theta, drive.theta);
      if constexpr (steered) {
        S phi = pid_.update(e, -e, obs.dt, st.pid);
        if (st.pid.fault) return detail::safe_output(model_, x, Status::numerical_error);  // state was reset
        if constexpr (std::is_same<Model, BiSteer<S>>::value) phi /= S(2);  // phi = phi_f - phi_r = 2 phi_f
        if (!fwd) phi = -phi;
        out.command = {sgn * v, phi};
        out.diag.v = sgn * v;
        out.diag.omega = sgn * v * model_.curvature(clamp(phi, -model_.limits().max_steer, model_.limits().max_steer));
      } else {
        const S e_dot = st.started ? angle_diff(e, st.prev_error) / obs.dt : S(0);
        st.prev_error = e;
        st.started = true;
        const S w = p_.kp * e + p_.kd * e_dot;  // PD (Mojaev and Zell)
        out.command = model_.from_body(sgn * v, w, x);
        out.diag.v = sgn * v;
        out.diag.omega = w;
      }
    }
    out.status = pr.reacquired ? Status::lost : Status::ok;
    detail::finalize(model_, x, out);
    return out;
  }

 private:
  static typename Pid<S>::Params limited(const Model& m, typename Pid<S>::Params p) noexcept {
    if constexpr (steered) {
      const S lim = std::is_same<Model, BiSteer<S>>::value ? S(2) * m.limits().max_steer : m.limits().max_steer;
      p.out_min = std::max(p.out_min, -lim);
      p.out_max = std::min(p.out_max, lim);
    } else {
      (void)m;
    }
    return p;
  }

  Pid<S> pid_;
};

}  // namespace pathctl
