// SPDX-License-Identifier: MIT
// pathctl - the HBZ longitudinal control of skid-steered vehicles, eq. 4.33.
//
// With V the Lyapunov value of the lateral law against a threshold epsilon
// and the dominant tread chosen by the turning direction:
//   omega >= 0 (left turn, right tread dominant):
//     V >= eps: v = alpha_r y_l V_m / (y_l - y_r)        (eq. 4.24: V_l = 0, V_r = V_m)
//     V <  eps: v = alpha_r V_m / (1 + |y_r c|)          (eq. 4.32, right tread)
//   omega < 0 (right turn, left tread dominant):
//     V >= eps: v = -alpha_l y_r V_m / (y_l - y_r)       (eq. 4.26: V_r = 0, V_l = V_m)
//     V <  eps: v = alpha_l V_m / (1 + |y_l c|)          (eq. 4.32, left tread)
// c is the path curvature at the virtual target. The large-error speeds are
// those at which the vehicle reaches its tightest curvature (eqs. 4.23/4.25)
// without turning on the spot; the small-error speeds keep the dominant tread
// at V_m in the steady turn (eqs. 4.29-4.31).
#pragma once

#include <cmath>

#include "pathctl/core/scalar.hpp"
#include "pathctl/model/skid_steer.hpp"

namespace pathctl {

/// Eq. 4.33: speed [m/s] for tread limit V_m [m/s], Lyapunov value V,
/// threshold eps, turning direction (sign of omega) and path curvature c [1/m].
template <class S>
inline S hbz_speed(const IcrParams<S>& p, S v_m, S lyapunov, S eps, S omega, S c) noexcept {
  const S track = p.y_icr_l - p.y_icr_r;  // > 0 for valid parameters
  if (omega >= S(0)) {
    return lyapunov >= eps ? p.alpha_r * p.y_icr_l * v_m / track : p.alpha_r * v_m / (S(1) + std::abs(p.y_icr_r * c));
  }
  return lyapunov >= eps ? -p.alpha_l * p.y_icr_r * v_m / track : p.alpha_l * v_m / (S(1) + std::abs(p.y_icr_l * c));
}

/// The ICR parameters of the same vehicle seen driving backwards (body
/// frame turned by pi): x_icr and the y coordinates change sign, left and
/// right swap. Used to run forward laws on reverse sub-paths.
template <class S>
inline IcrParams<S> flipped(const IcrParams<S>& p) noexcept {
  return {-p.x_icr, -p.y_icr_r, -p.y_icr_l, p.alpha_r, p.alpha_l};
}

}  // namespace pathctl
