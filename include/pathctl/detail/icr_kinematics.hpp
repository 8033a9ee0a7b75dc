// SPDX-License-Identifier: MIT
// pathctl - detail: one exact step of the ICR kinematics (eqs. 4.3 and 4.8)
// on any scalar type, so that automatic differentiation (detail::Jet) gives
// the derivatives with respect to pose and ICR parameters. Shared by the
// online IcrEkf and the offline fit.
#pragma once

#include <array>
#include <cmath>

#include "pathctl/detail/jet.hpp"

namespace pathctl {
namespace detail {

/// Pose (X, Y, theta) after `dt` [s] with constant tread speeds v_l, v_r
/// [m/s] and ICR parameters (x_icr, y_l, y_r, alpha_l, alpha_r): the body
/// twist of eq. 4.3 integrated exactly over the interval (constant twist,
/// SE(2) exponential), with series expansions for small rotations.
template <class T, class S>
inline std::array<T, 3> icr_step(const T& X, const T& Y, const T& th, const T& x_icr, const T& y_l, const T& y_r,
                                 const T& a_l, const T& a_r, S v_l, S v_r, S dt) noexcept {
  using std::cos;
  using std::sin;
  const T d = y_r - y_l;
  const T l = a_l * T(v_l), r = a_r * T(v_r);
  const T vx = (l * y_r - r * y_l) / d;
  const T vy = x_icr * (r - l) / d;
  const T w = (l - r) / d;
  const T a = w * T(dt);
  T sa, ca;  // sin(a) / a and (1 - cos a) / a
  const S av = value_of(a);
  if (std::abs(av) < (sizeof(S) == 4 ? S(1e-2) : S(1e-4))) {
    const T a2 = a * a;
    sa = T(S(1)) - a2 / T(S(6)) + a2 * a2 / T(S(120));
    ca = a * (T(S(0.5)) - a2 / T(S(24)) + a2 * a2 / T(S(720)));
  } else {
    sa = sin(a) / a;
    ca = (T(S(1)) - cos(a)) / a;
  }
  const T bx = T(dt) * (vx * sa - vy * ca);
  const T by = T(dt) * (vx * ca + vy * sa);
  const T c = cos(th), s = sin(th);
  return {X + c * bx - s * by, Y + s * bx + c * by, th + a};
}

}  // namespace detail
}  // namespace pathctl
