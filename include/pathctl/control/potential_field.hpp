// SPDX-License-Identifier: MIT
// pathctl - PotentialField: the potential field method (Koren and Borenstein
// 1991, Siegwart et al. 2004; thesis section 5.5, eqs. 5.5-5.6) as a path
// follower: the goal is a point ahead on the path.
//
//   F_att = -k_att (q - q_goal)                                       (eq. 5.5)
//   F_rep = k_rep (1/rho - 1/rho_0) (q - q_obst) / rho^3, rho <= rho_0 (eq. 5.6)
// with q the reference point, q_obst the nearest obstacle point (from the
// observation's point set, else its nearest obstacle) and rho its distance
// minus the footprint's bounding radius (kept >= 1 cm). The angle of
// F = F_att + F_rep is the desired heading; w = k_heading * heading error
// (omni robots translate along F instead). Speed: v_ref, times
// max(0, cos heading error), limited by the braking rule
// v <= sqrt(2 b dist) with dist the free length of the commanded arc.
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "pathctl/core/contract.hpp"
#include "pathctl/detail/law_base.hpp"
#include "pathctl/world/clearance.hpp"
#include "pathctl/model/bicycle.hpp"
#include "pathctl/model/omni.hpp"
#include "pathctl/path/interface.hpp"
#include "pathctl/path/polyline.hpp"
#include "pathctl/world/footprint.hpp"
#include "pathctl/world/obstacle_set.hpp"
#include "pathctl/speed/goal.hpp"

namespace pathctl {

/// Parameters, immutable once the object is built (defaults and units per field).
/// (The Params of PotentialField<Model>.)
template <class Model>
struct PotentialFieldParams {
  /// Scalar type (float or double).
  using S = typename Model::Scalar;
  S k_att{S(1.0)};          ///< attractive gain [1/s]
  S k_rep{S(0.5)};          ///< repulsive gain [m^3/s]
  S rho0{S(1.5)};           ///< influence distance rho_0 [m]
  S goal_distance{S(1.5)};  ///< goal point this far ahead on the path [m]
  S speed{S(1.0)};          ///< v_ref [m/s]
  S k_heading{S(2.0)};      ///< heading gain [1/s]
  S max_omega{S(1.5)};      ///< [rad/s]
  S brake{S(2.0)};          ///< b of the braking rule [m/s^2]
  S horizon{S(4.0)};        ///< rollout length of the braking rule [m]
  Footprint<S> footprint{};  ///< robot footprint; its bounding radius is the disc radius
  S safety_margin{S(0.05)};  ///< added to the footprint's bounding radius [m], >= 0
  GoalApproach<S> goal{};  ///< slow down and stop at the end of the path
  ProjectionParams<S> projection{};  ///< settings of the windowed projection onto the path

  /// Field-by-field check: the first field out of its documented range
  /// (static strings: firmware-safe).
  Validation validate() const noexcept {
    return detail::Validator("PotentialField::Params")
        .positive("k_att", k_att)
        .nonnegative("k_rep", k_rep)
        .positive("rho0", rho0)
        .positive("goal_distance", goal_distance)
        .positive("speed", speed)
        .positive("k_heading", k_heading)
        .positive("max_omega", max_omega)
        .positive("brake", brake)
        // Bounded rollout: at most 1,000 samples of 0.1 m.
        .that(is_finite(horizon) && horizon > S(0) && horizon <= S(100), "horizon", horizon, "in (0, 100] m")
        .sub("footprint", footprint.validate())
        .nonnegative("safety_margin", safety_margin)
        .sub("goal", goal.validate())
        .result();
  }
  /// True when every field is finite and within its documented range (validate().ok()).
  bool valid() const noexcept { return validate().ok(); }
};

/// Potential-field navigation along the path: attraction to a point ahead, repulsion from obstacle points, braking by the free arc length.
template <class Model>
class PotentialField : public detail::LawBase<Model, PotentialFieldParams<Model>> {
  using Base = detail::LawBase<Model, PotentialFieldParams<Model>>;
  using Base::model_, Base::p_, Base::valid_;

 public:
  using typename Base::S, typename Base::Command, typename Base::Output;
  /// The parameters (PotentialFieldParams).
  using Params = PotentialFieldParams<Model>;
  static constexpr bool steered = std::is_same<Command, SteerCommand<S>>::value;  ///< true for car-like (steered) models
  static constexpr bool omni = std::is_same<Command, OmniCommand<S>>::value;  ///< true for the omnidirectional model

  /// Caller-owned state of one run; a default-constructed State starts afresh.
  struct State {
    ProjectionHint<S> hint{};  ///< windowed projection hint
    Index segment{Polyline<S>::npos};  ///< path lookup hint (segment of the last query)
    S last_dist{0};  ///< free arc length of the command [m]
  };

  /// A law driving `model` (required: a law without a robot does not
  /// compile) with `params` (default: the documented gains); check valid()
  /// before use.
  explicit PotentialField(Model model, Params params = Params{}) noexcept
      : Base("PotentialField", model, params) {}

  /// One control step: the command for `obs` on `path`, updating `st` (const, noexcept, no allocation).
  template <class Path>
  Output operator()(const Observation<S>& obs, const Path& path, State& st) const noexcept {
    const typename Model::State x = model_.make_state(obs.pose, obs.steering);
    static_assert(detail::PathInterface<Path, S>::ok, "pathctl: see the path-interface error above");
    if (const Status pre = this->checked(obs, path); pre != Status::ok) return detail::safe_output(model_, x, pre);
    const Projection<S> pr = path.project(obs.pose.position(), st.hint, p_.projection);
    Output out;
    detail::fill_errors(out.diag, pr, obs.pose, path.length(), path.direction());
    if (const Status g = detail::goal_status(model_, p_.goal, out.diag.remaining, path, obs); g != Status::ok) {
      return detail::end_of_path(model_, x, out, g, path, p_.goal);
    }
    const Vec2<S> q = obs.pose.position();
    const PathPoint<S> g = path.at(std::min(pr.s + p_.goal_distance, path.length()), st.segment);
    st.segment = g.segment;
    Vec2<S> F = (q - g.position()) * (-p_.k_att);  // eq. 5.5
    // Nearest obstacle point.
    const S radius = p_.footprint.bounding_radius() + p_.safety_margin;
    bool have = false;
    Vec2<S> qo{};
    if (obs.obstacles != nullptr && !obs.obstacles->empty()) {
      const std::size_t i = obs.obstacles->nearest(q, p_.rho0 + radius);
      if (i != ObstacleSet<S>::npos) {
        qo = obs.obstacles->point(i);
        have = true;
      }
    } else if (obs.obstacle.valid && all_finite(obs.obstacle.range, obs.obstacle.bearing)) {
      qo = to_world(obs.pose, Vec2<S>{obs.obstacle.range * std::cos(obs.obstacle.bearing),
                                      obs.obstacle.range * std::sin(obs.obstacle.bearing)});
      have = true;
    }
    if (have) {
      const S raw = distance(q, qo);
      const S rho = std::max(raw - radius, S(0.01));
      if (rho <= p_.rho0 && raw > S(0)) {
        const Vec2<S> away = (q - qo) * (S(1) / raw);  // unit vector from the obstacle
        F += away * (p_.k_rep * (S(1) / rho - S(1) / p_.rho0) / (rho * rho));  // eq. 5.6
      }
    }
    const S heading_d = std::atan2(F.y, F.x);
    const S err = angle_diff(heading_d, obs.pose.theta);
    detail::model_capped(p_.speed, model_.max_speed(), out.diag);
    S v = std::min({p_.speed, model_.max_speed(), p_.goal.limit(out.diag.remaining, p_.speed)});
    if constexpr (omni) {
      // Translate along F; keep the heading along the path.
      const S w = clamp(p_.k_heading * angle_diff(pr.theta, obs.pose.theta), -p_.max_omega, p_.max_omega);
      const S dist = detail::free_distance_on_arc(obs.obstacles, Pose2<S>{q.x, q.y, heading_d}, v, S(0), radius,
                                                  p_.horizon, S(0.1));
      v = std::min(v, std::sqrt(S(2) * p_.brake * dist));
      st.last_dist = dist;
      out.command = model_.from_world_direction(v, heading_d, w, x);
      out.diag.v = v;
      out.diag.omega = w;
    } else {
      const S w = clamp(p_.k_heading * err, -p_.max_omega, p_.max_omega);
      v *= std::max(S(0), std::cos(err));
      // Braking rule on the commanded arc (the arc's curvature w / v is kept).
      const S dist = detail::free_distance_on_arc(obs.obstacles, obs.pose, v, w, radius, p_.horizon, S(0.1));
      const S v_safe = std::sqrt(S(2) * p_.brake * dist);
      const S f = v > v_safe && v > S(0) ? v_safe / v : S(1);
      v *= f;
      st.last_dist = dist;
      if constexpr (steered) {
        out.command = v > tiny<S>() ? model_.from_curvature(v, w / std::max(v, S(0.05)), x) : model_.stop(x);
      } else {
        out.command = model_.from_body(v, w * f, x);
      }
      out.diag.v = v;
      out.diag.omega = w * f;
    }
    out.status = pr.reacquired ? Status::lost : Status::ok;
    detail::finalize(model_, x, out);
    return out;
  }

};

}  // namespace pathctl
