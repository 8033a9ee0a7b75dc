// SPDX-License-Identifier: MIT
// pathctl - Dwa: the dynamic window approach (Fox, Burgard and Thrun 1997;
// thesis section 5.6, eqs. 5.7-5.14) as a path follower: it aims at a point
// ahead on the path and avoids the obstacle points of the observation.
//
// Each step:
//  * dynamic window (eq. 5.12): v in [v_c - a_v T, v_c + a_v T], w in
//    [w_c - a_w T, w_c + a_w T] around the current velocity (the previous
//    command, or the measured twist), intersected with the limits (V_s);
//  * each of n_v x n_w samples is rolled out on its circular arc (eqs.
//    5.7-5.10, exact); dist(v, w) is the free arc length of a disc of the
//    footprint's bounding radius;
//  * admissible (eq. 5.11): v <= sqrt(2 dist b_v) and |w| <= sqrt(2 dist b_w);
//  * objective (eq. 5.14) G = alpha heading + beta dist + gamma velocity over
//    the admissible set V_r (eq. 5.13), each term normalised to [0, 1] over
//    V_r (the role of sigma): heading = 1 - |bearing of the aim point from the
//    pose predicted after `heading_time`| / pi, dist = min(dist, dist_max) /
//    dist_max, velocity = v / v_max.
// Steered models only sample yaw rates they can drive: |w| <= |v| k_max.
// No admissible sample: stop, Status::blocked.
// The normalisation needs the ranges before the scores, so the samples are
// visited twice; the rollouts of the first kCachedSamples samples are kept
// in the caller's State between the passes (the default 9 x 21 grid fits),
// larger grids roll out the rest again. No allocation either way.
// The obstacle cells within reach of every rollout are collected once per
// step (in the State, up to 256 cells; more, and the rollouts read the
// grid): each rollout reads only those near its arc's circle, with the
// same free lengths as sample-by-sample queries.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

#include "pathctl/core/contract.hpp"
#include "pathctl/detail/law_base.hpp"
#include "pathctl/world/clearance.hpp"
#include "pathctl/model/bicycle.hpp"
#include "pathctl/path/interface.hpp"
#include "pathctl/path/polyline.hpp"
#include "pathctl/world/footprint.hpp"
#include "pathctl/world/obstacle_set.hpp"
#include "pathctl/speed/goal.hpp"

namespace pathctl {

namespace detail {

/// The free arc length [m] beyond which a DWA sample's terms cannot change:
/// its clearance term saturates at `dist_max` and eq. 5.11 holds once the
/// free length exceeds both braking distances v^2 / (2 b_v) and
/// w^2 / (2 b_w). The first multiple of `step` at or beyond 1.001 times
/// the largest of them (so that any free length from there on gives the
/// same admissibility and score: the 1.001 covers the rounding of eq. 5.11's
/// root), plus one step of margin, at most `horizon`: a rollout need look
/// no farther.
template <class S>
inline S dwa_deciding_length(S dist_max, S brake_v, S brake_w, S step, S horizon, S v, S w) noexcept {
  const S need = std::max({dist_max, v * v / (S(2) * brake_v), w * w / (S(2) * brake_w)}) * S(1.001);
  const S cap = (std::ceil(need / step) + S(1)) * step;
  return cap < horizon ? cap : horizon;
}

}  // namespace detail

/// Parameters, immutable once the object is built (defaults and units per field).
/// (The Params of Dwa<Model>.)
template <class Model>
struct DwaParams {
  /// Scalar type (float or double).
  using S = typename Model::Scalar;
  S v_max{S(2.5)};          ///< speed limit of V_s [m/s] (capped at the model's)
  S omega_max{S(1.5)};      ///< yaw-rate limit of V_s [rad/s]
  S accel_v{S(2.0)};        ///< a_v of the window [m/s^2]
  S accel_w{S(3.0)};        ///< a_w of the window [rad/s^2]
  S brake_v{S(2.0)};        ///< b_v of eq. 5.11 [m/s^2]
  S brake_w{S(3.0)};        ///< b_w of eq. 5.11 [rad/s^2]
  S window_time{S(0.25)};   ///< T of the window [s] (at least the control period)
  int samples_v{9};         ///< n_v
  int samples_w{21};        ///< n_w
  S horizon{S(4.0)};        ///< rollout length for dist [m]
  S rollout_step{S(0.1)};   ///< sample spacing along the arcs [m]
  S heading_time{S(1.0)};   ///< prediction time of the heading term [s]
  S dist_max{S(3.0)};       ///< dist normalisation [m]
  S alpha{S(0.3)};          ///< heading weight
  S beta{S(0.2)};           ///< clearance weight
  S gamma{S(0.3)};          ///< velocity weight
  S aim_distance{S(2.0)};   ///< aim point this far ahead on the path [m]
  Footprint<S> footprint{}; ///< robot; its bounding radius is the disc radius
  S safety_margin{S(0.05)};  ///< added to the footprint's bounding radius [m], >= 0
  bool use_measured_velocity{false};  ///< centre the window on the measured twist
  GoalApproach<S> goal{};  ///< slow down and stop at the end of the path
  ProjectionParams<S> projection{};  ///< settings of the windowed projection onto the path

  /// Field-by-field check: the first field out of its documented range
  /// (static strings: firmware-safe).
  Validation validate() const noexcept {
    return detail::Validator("Dwa::Params")
        .positive("v_max", v_max)
        .positive("omega_max", omega_max)
        .positive("accel_v", accel_v)
        .positive("accel_w", accel_w)
        .positive("brake_v", brake_v)
        .positive("brake_w", brake_w)
        .positive("window_time", window_time)
        .that(samples_v >= 2 && samples_v <= 101, "samples_v", samples_v, "in [2, 101]")
        .that(samples_w >= 3 && samples_w <= 201, "samples_w", samples_w, "in [3, 201]")
        .positive("horizon", horizon)
        .positive("rollout_step", rollout_step)
        .positive("heading_time", heading_time)
        .positive("dist_max", dist_max)
        .nonnegative("alpha", alpha)
        .nonnegative("beta", beta)
        .nonnegative("gamma", gamma)
        .that(alpha + beta + gamma > S(0), "gamma", gamma, "such that alpha + beta + gamma > 0")
        .positive("aim_distance", aim_distance)
        .sub("footprint", footprint.validate())
        .nonnegative("safety_margin", safety_margin)
        .sub("goal", goal.validate())
        // Bounded work per step: at most 10,000 samples per rollout.
        .that(horizon <= S(100), "horizon", horizon, "at most 100 s")
        .that(horizon / rollout_step <= S(10000), "rollout_step", rollout_step, "at least horizon / 10000")
        .result();
  }
  /// True when every field is finite and within its documented range (validate().ok()).
  bool valid() const noexcept { return validate().ok(); }
};

/// Dynamic window approach (thesis eqs. 5.5-5.14): samples (v, w) in the reachable window, scores heading, clearance and speed along exact arcs.
template <class Model>
class Dwa : public detail::LawBase<Model, DwaParams<Model>> {
  using Base = detail::LawBase<Model, DwaParams<Model>>;
  using Base::model_, Base::p_, Base::valid_;

 public:
  using typename Base::S, typename Base::Command, typename Base::Output;
  /// The parameters (DwaParams).
  using Params = DwaParams<Model>;
  static constexpr bool steered = std::is_same<Command, SteerCommand<S>>::value;  ///< true for car-like (steered) models

  /// Samples whose rollout is kept between the two passes of a step.
  static constexpr int kCachedSamples = 256;

  /// The terms of one sample: heading term, free arc length [m], and
  /// whether it is admissible (steerable and eq. 5.11).
  struct Rollout {
    S heading{0};  ///< heading score of the sample [0, 1]
    S dist{0};  ///< free arc length of the sample [m]
    bool ok{false};  ///< admissible (can brake before an obstacle, eq. 5.11)
  };

  /// Caller-owned state of one run; a default-constructed State starts afresh.
  struct State {
    ProjectionHint<S> hint{};  ///< windowed projection hint
    Index segment{Polyline<S>::npos};  ///< path lookup hint (segment of the last query)
    S v{0};      ///< previous command [m/s]
    S w{0};      ///< previous yaw-rate command [rad/s]
    /// dist(v, w) of the chosen sample [m] (for tests and logs), looked for
    /// up to the length that can change the choice (a step beyond dist_max
    /// and both braking distances, at most horizon): a longer free arc
    /// reports that length.
    S last_dist{0};
    std::array<Rollout, kCachedSamples> rollouts{};  ///< scratch of one step
    /// The obstacle cells the rollouts of one step can reach (scratch of one
    /// step: collected once, read by every rollout).
    detail::NearCells<S> near{};
  };

  /// A law driving `model` (required: a law without a robot does not
  /// compile) with `params` (default: the documented gains); check valid()
  /// before use.
  explicit Dwa(Model model, Params params = Params{}) noexcept
      : Base("Dwa", model, params) {}

  /// One control step: the command for `obs` on `path`, updating `st` (const, noexcept, no allocation).
  template <class Path>
  Output operator()(const Observation<S>& obs, const Path& path, State& st) const noexcept {
    const typename Model::State x = model_.make_state(obs.pose, obs.steering);
    static_assert(detail::PathInterface<Path, S>::ok, "pathctl: see the path-interface error above");
    if (const Status pre = this->checked(obs, path); pre != Status::ok) return detail::safe_output(model_, x, pre);
    // Never keep a non-finite state: reset it and report numerical_error.
    if (!(all_finite(st.v, st.w, st.last_dist))) return detail::reset_state<Output>(model_, x, st);
    const Projection<S> pr = path.project(obs.pose.position(), st.hint, p_.projection);
    Output out;
    detail::fill_errors(out.diag, pr, obs.pose, path.length(), path.direction());
    if (const Status g = detail::goal_status(model_, p_.goal, out.diag.remaining, path, obs); g != Status::ok) {
      st.v = st.w = S(0);
      return detail::end_of_path(model_, x, out, g, path, p_.goal);
    }
    const PathPoint<S> aim = aim_point(obs, path, pr.s, st);
    detail::model_capped(p_.v_max, model_.max_speed(), out.diag);
    const S v_lim = std::min({p_.v_max, model_.max_speed(), p_.goal.limit(out.diag.remaining, p_.v_max)});
    const S w_lim = p_.omega_max;
    const S vc = p_.use_measured_velocity ? obs.twist.vx : st.v;
    const S wc = p_.use_measured_velocity ? obs.twist.omega : st.w;
    const S T = std::max(p_.window_time, obs.dt);
    const S v_lo = clamp(vc - p_.accel_v * T, S(0), v_lim), v_hi = clamp(vc + p_.accel_v * T, S(0), v_lim);
    const S w_lo = clamp(wc - p_.accel_w * T, -w_lim, w_lim), w_hi = clamp(wc + p_.accel_w * T, -w_lim, w_lim);
    const S radius = p_.footprint.bounding_radius() + p_.safety_margin;
    const S k_max = max_curvature();
    // The obstacles' distance from the robot, once for every rollout.
    const S here = obs.obstacles != nullptr && !obs.obstacles->empty() ? obs.obstacles->distance(obs.pose.position())
                                                                       : std::numeric_limits<S>::max();
    // The cells within reach of every rollout (the longest deciding length
    // of the window, plus the disc), collected once: each rollout then reads
    // only the cells near its circle. None are needed when the nearest point
    // is beyond that reach (every arc is free); too many to keep, and the
    // rollouts read the grid instead. The same results either way.
    const S reach_all = deciding_length(std::max(std::abs(v_lo), std::abs(v_hi)), std::max(std::abs(w_lo), std::abs(w_hi))) +
                        radius + S(2e-3);
    const detail::NearCells<S>* near =
        here <= reach_all && st.near.collect(*obs.obstacles, obs.pose, reach_all) ? &st.near : nullptr;

    // The pose's cos and sin, once for every heading term.
    const S cos_theta = std::cos(obs.pose.theta), sin_theta = std::sin(obs.pose.theta);
    // One sample: eqs. 5.7-5.11 and the heading term.
    auto roll_out = [&](S v, S w) {
      Rollout r;
      if (steered && std::abs(w) > std::abs(v) * k_max + S(1e-9)) return r;
      r.dist = detail::free_distance_on_arc(obs.obstacles, obs.pose, here, v, w, radius, deciding_length(v, w),
                                            p_.rollout_step, near);
      // Eq. 5.11: the robot can stop before the obstacle.
      if (v > std::sqrt(S(2) * r.dist * p_.brake_v) || std::abs(w) > std::sqrt(S(2) * r.dist * p_.brake_w)) return r;
      const Pose2<S> pred = integrate_twist(obs.pose, cos_theta, sin_theta, Twist2<S>{v, S(0), w}, p_.heading_time);
      const S bearing = angle_diff(std::atan2(aim.y - pred.y, aim.x - pred.x), pred.theta);
      r.heading = S(1) - std::abs(bearing) / pi<S>();
      r.ok = true;
      return r;
    };

    const Best best = best_sample(st, v_lo, v_hi, w_lo, w_hi, v_lim, roll_out);
    // Nothing admissible, or only standing still in contact: blocked.
    if (!best.ok || (best.v < tiny<S>() && best.dist < tiny<S>())) {
      st.v = st.w = S(0);
      out.command = model_.stop(x);
      out.status = Status::blocked;
      detail::finalize(model_, x, out);
      return out;
    }
    st.v = best.v;
    st.w = best.w;
    st.last_dist = best.dist;
    out.command = command_for(best.v, best.w, x);
    out.diag.v = best.v;
    out.diag.omega = best.w;
    out.status = pr.reacquired ? Status::lost : Status::ok;
    detail::finalize(model_, x, out);
    return out;
  }

 private:
  // The selected sample: speed [m/s], yaw rate [rad/s], free distance [m].
  struct Best {
    S v, w, dist;
    bool ok;
  };

  // The point the heading term aims at: aim_distance ahead of the
  // projection's arc length s [m] along the path.
  template <class Path>
  PathPoint<S> aim_point(const Observation<S>& obs, const Path& path, S s, State& st) const noexcept {
    PathPoint<S> aim = path.at(std::min(s + p_.aim_distance, path.length()), st.segment);
    // A robot that cut a tight turn can stand beside a later part of the
    // path while its projection stays on the earlier one (the window keeps
    // it there until the robot is lost): the aim point 2 m ahead of the
    // projection is then next to the robot, and the heading term has no
    // direction to give (the robot stopped inside a 0.4 m U-turn). Aim at
    // least half the aim distance away from the robot, further along.
    for (int k = 0; k < 8 && aim.s < path.length() &&
                    std::hypot(aim.x - obs.pose.x, aim.y - obs.pose.y) < p_.aim_distance / S(2);
         ++k) {
      aim = path.at(std::min(aim.s + p_.aim_distance / S(4), path.length()), aim.segment);
    }
    st.segment = aim.segment;
    return aim;
  }

  // The best admissible sample of the window [v_lo, v_hi] x [w_lo, w_hi]
  // (eq. 5.14): a first pass for the ranges of the normalised terms over the
  // admissible samples, a second for the score. roll_out(v, w) evaluates one
  // sample; the first kCachedSamples are kept in the state between passes.
  template <class RollOut>
  Best best_sample(State& st, S v_lo, S v_hi, S w_lo, S w_hi, S v_lim, RollOut&& roll_out) const noexcept {
    S h_min = std::numeric_limits<S>::max(), h_max = -h_min, d_min = h_min, d_max = -h_min;
    S best_score = -std::numeric_limits<S>::max();
    Best best{S(0), S(0), S(0), false};
    for (int pass = 0; pass < 2; ++pass) {
      for (int i = 0; i < p_.samples_v; ++i) {
        const S v = v_lo + (v_hi - v_lo) * to_scalar<S>(i) / to_scalar<S>(p_.samples_v - 1);
        for (int j = 0; j < p_.samples_w; ++j) {
          const S w = w_lo + (w_hi - w_lo) * to_scalar<S>(j) / to_scalar<S>(p_.samples_w - 1);
          const int k = i * p_.samples_w + j;
          const bool cached = k < kCachedSamples;
          const Rollout r = pass == 1 && cached ? st.rollouts[static_cast<std::size_t>(k)] : roll_out(v, w);
          if (pass == 0 && cached) st.rollouts[static_cast<std::size_t>(k)] = r;
          if (!r.ok) continue;
          const S dnorm = std::min(r.dist, p_.dist_max) / p_.dist_max;
          if (pass == 0) {
            h_min = std::min(h_min, r.heading);
            h_max = std::max(h_max, r.heading);
            d_min = std::min(d_min, dnorm);
            d_max = std::max(d_max, dnorm);
          } else {
            const S hn = h_max > h_min ? (r.heading - h_min) / (h_max - h_min) : S(1);
            const S dn = d_max > d_min ? (dnorm - d_min) / (d_max - d_min) : S(1);
            const S vn = v / std::max(v_lim, tiny<S>());
            const S g = p_.alpha * hn + p_.beta * dn + p_.gamma * vn;  // eq. 5.14
            if (g > best_score) {
              best_score = g;
              best = {v, w, r.dist, true};
            }
          }
        }
      }
    }
    return best;
  }

  S deciding_length(S v, S w) const noexcept {
    return detail::dwa_deciding_length(p_.dist_max, p_.brake_v, p_.brake_w, p_.rollout_step, p_.horizon, v, w);
  }

  S max_curvature() const noexcept {
    if constexpr (steered) return model_.max_curvature();
    return std::numeric_limits<S>::max();
  }
  Command command_for(S v, S w, const typename Model::State& x) const noexcept {
    if constexpr (steered) {
      return v > tiny<S>() ? model_.from_curvature(v, w / v, x) : model_.stop(x);
    } else {
      return model_.from_body(v, w, x);
    }
  }

};

}  // namespace pathctl
