// SPDX-License-Identifier: MIT
// pathctl - the heuristic longitudinal control of thesis section 3.3
// (eqs. 3.6-3.10), a speed policy for any lateral law:
//
//   v = v_n exp(-(K_k sum |k_i| + K_w |w| + K_o / d_o + K_g / d_g))      (eq. 3.10)
//
//  * curvature (eq. 3.6): |k| summed over path samples every `sample_spacing`
//    metres from the projection to `lookahead` metres ahead, so the sum does
//    not depend on how densely the path is sampled (the thesis sums the
//    points of its discretised path);
//  * angular rate (eq. 3.9): |w| of the lateral law's command;
//  * obstacle (eq. 3.7): the nearest obstacle within `obstacle_range`, its
//    term weighted by max(0, cos bearing) so obstacles behind do not slow the
//    robot (as in the original implementation);
//  * goal (eq. 3.8): d_g the remaining length along the path; the exponent
//    is capped at `goal_cap` so the robot keeps creeping (the lateral law's
//    goal handling stops it exactly at the end).
// Each term is switched off by a zero gain. The factor is in (0, 1].
#pragma once

#include <algorithm>
#include <cmath>

#include "pathctl/core/contract.hpp"
#include "pathctl/path/polyline.hpp"
#include "pathctl/core/scalar.hpp"
#include "pathctl/core/validation.hpp"
#include "pathctl/speed/policy.hpp"

namespace pathctl {

/// The heuristic longitudinal control of thesis eq. 3.10: the law's speed scaled by curvature ahead (3.6), obstacle (3.7), goal (3.8) and yaw-rate (3.9) factors.
template <class S>
struct HeuristicSpeed {
  S k_curvature{S(0.05)};     ///< K_k [-] per sample (0.05 in the original implementation)
  S lookahead{S(0.5)};        ///< path look-ahead l_k [m]
  S sample_spacing{S(0.1)};   ///< spacing of the curvature samples [m]
  S k_omega{S(0.5)};          ///< K_w [s/rad]
  S k_obstacle{S(0.3)};       ///< K_o [m]
  S obstacle_range{S(2.0)};   ///< obstacles farther than this are ignored [m]
  S k_goal{S(0.4)};           ///< K_g [m]
  S goal_cap{S(3.0)};         ///< cap of K_g / d_g

  /// Caller-owned state (this one holds nothing).
  struct State {};

  /// True when every field is finite and within its documented range.
  bool valid() const noexcept { return validate().ok(); }
  /// Field-by-field check: the first field out of its documented range.
  Validation validate() const noexcept {
    return detail::Validator("HeuristicSpeed")
        .nonnegative("k_curvature", k_curvature)
        .in("lookahead", lookahead, S(0), S(1000), "in [0, 1000] m")
        .positive("sample_spacing", sample_spacing)
        // Bounded work per step.
        .that(lookahead / sample_spacing <= S(10000), "sample_spacing", sample_spacing, "at least lookahead / 10000")
        .nonnegative("k_omega", k_omega)
        .nonnegative("k_obstacle", k_obstacle)
        .positive("obstacle_range", obstacle_range)
        .nonnegative("k_goal", k_goal)
        .positive("goal_cap", goal_cap)
        .result();
  }

  /// Eq. 3.6: exp(-K_k sum |k_i|).
  S curvature_factor(S sum_abs_kappa) const noexcept { return std::exp(-k_curvature * std::abs(sum_abs_kappa)); }
  /// Eq. 3.9: exp(-K_w |w|).
  S omega_factor(S omega) const noexcept { return std::exp(-k_omega * std::abs(omega)); }
  /// Eq. 3.7 with the bearing weight: exp(-K_o max(0, cos b) / d), 1 when
  /// there is no obstacle within range.
  S obstacle_factor(const ObstacleObservation<S>& o) const noexcept {
    if (!o.valid || !all_finite(o.range, o.bearing) || o.range > obstacle_range) return S(1);
    const S d = std::max(o.range, S(1e-3));
    return std::exp(-k_obstacle * std::max(S(0), std::cos(o.bearing)) / d);
  }
  /// Eq. 3.8: exp(-min(K_g / d_g, cap)).
  S goal_factor(S remaining) const noexcept {
    const S d = std::max(remaining, S(0));
    const S e = d > S(0) ? std::min(k_goal / d, goal_cap) : goal_cap;
    return std::exp(-e);
  }
  /// Sum of |k| over samples from s to s + lookahead (eq. 3.6).
  template <class Path>
  S curvature_sum(const Path& path, S s) const noexcept {
    return detail::curvature_sum(path, s, lookahead, sample_spacing, Polyline<S>::npos);
  }

  /// Eq. 3.10 as a factor in (0, 1].
  template <class Path>
  S operator()(const Observation<S>& o, const Path& path, const Diagnostics<S>& d, State&) const noexcept {
    const S f = curvature_factor(k_curvature > S(0) ? curvature_sum(path, d.s) : S(0)) * omega_factor(d.omega) *
                obstacle_factor(o.obstacle) * (k_goal > S(0) ? goal_factor(d.remaining) : S(1));
    return detail::unit_factor(f);
  }
};

}  // namespace pathctl
