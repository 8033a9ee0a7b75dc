// SPDX-License-Identifier: MIT
// pathctl::detail - the HBZ lateral law (thesis section 4.4, eqs. 4.12-4.16),
// written once for plain scalars and for jets (forward-mode derivatives), and
// shared by Hbz, HbzDynamic and HbzFollow.
//
// Model in path coordinates at the virtual target s (eq. 4.12):
//   x_e' = v cos th_e + x_icr w sin th_e - s' (1 - c y_e)
//   y_e' = v sin th_e - x_icr w cos th_e - c s' x_e
//   th_e' = w - c s'
// Law (eq. 4.15), with u = th_e - psi:
//   s'   = v cos th_e + x_icr w sin th_e + gamma x_e          (clamped >= 0)
//   th_e' = psi' + F(u) (-sigma y_e v sin th_e + sigma y_e x_icr w cos th_e - zeta u^2)
//   F(u) = |sin u| / (sin u cos u)
// and w = th_e' + c s'. The transient function psi = -theta_a tanh(k_psi y_e)
// (+ the steady-state crab angle atan(x_icr c) when compensation is on), and
// its time derivative psi' = dpsi/dy_e y_e' + dpsi/ds s' is analytic.
//
// Lyapunov function. With V = (x_e^2 + y_e^2) / 2 + |sin u| / sigma the law
// gives V' = -gamma x_e^2 - (zeta / sigma) u^2 (eq. 4.16). (The thesis prints
// (x_e^2 + y_e^2 + |sin u| / sigma) / 2 in eq. 4.13; with that factor 1/2 on
// the sine term the cross terms of eq. 4.14 do not cancel, so pathctl uses the
// form for which eq. 4.16 holds.)
//
// Finite evaluation of F(u) (the reference implementation produced NaN at
// u = 0 and infinity at u = +-pi/2):
//  * near u = 0, sign(sin u) is replaced by the smooth sign
//    w(u) = sin u / sqrt(sin^2 u + delta^2). Then
//      V' = -gamma x_e^2 - (zeta/sigma) u^2 - (1 - w) B / sigma,
//    B the bracket above: outside the band |sin u| > 3 delta, w > 0.95 and at
//    most 5 % of the cross term is left over; inside it the law no longer
//    chatters (the sign flip of the printed law makes th_e' jump by 2 B each
//    time u crosses 0). When B < 0 the band is a sliding surface u ~ 0 on
//    which th_e = psi(y_e), and y_e v sin psi <= 0 makes y_e converge.
//  * cos u is evaluated at u clamped to [-u_max, u_max] (u_max = 1.5 rad), so
//    |F| <= 1 / cos(u_max) ~ 14. Near +-pi/2 this scales the sine term of V'
//    by cos u / cos u_max < 1 (V still decreases while zeta u^2 dominates B),
//    and beyond it (|u| > pi/2, the robot facing away, where the thesis's
//    proof does not apply and |sin u| would pull u to +-pi) the law keeps
//    turning the robot back towards u = 0 at the saturated rate.
#pragma once

#include <cmath>

#include "pathctl/core/angles.hpp"
#include "pathctl/core/scalar.hpp"
#include "pathctl/core/validation.hpp"
#include "pathctl/detail/jet.hpp"

namespace pathctl {
namespace detail {

/// Gains and options of the HBZ lateral law.
template <class S>
struct HbzGains {
  S gamma{S(8)};          ///< gamma (k1): virtual target gain [1/s]
  S zeta{S(40)};          ///< zeta (k2): heading-error gain [1/s]
  S sigma{S(1)};          ///< sigma (lambda): weight of y_e against the heading term [1/m^2]
  S theta_a{pi<S>() / S(4)};  ///< theta_a: largest approach angle of psi [rad]
  S k_psi{S(1)};          ///< k_psi: slope of psi [1/m]
  bool crab_compensation{true};  ///< add the steady-state crab angle atan(x_icr c) to psi
  S delta{S(0.005)};      ///< width of the smooth sign near u = 0 [-]
  S u_max{S(1.5)};        ///< u is clamped to this for cos u in F [rad]

  /// Field-by-field check: the first gain out of its documented range.
  Validation validate() const noexcept {
    return Validator("HbzGains")
        .positive("gamma", gamma)
        .positive("zeta", zeta)
        .positive("sigma", sigma)
        .that(is_finite(theta_a) && theta_a > S(0) && theta_a < pi<S>() / S(2), "theta_a", theta_a, "in (0, pi/2)")
        .positive("k_psi", k_psi)
        .positive("delta", delta)
        .that(is_finite(u_max) && u_max > S(0) && u_max < pi<S>() / S(2), "u_max", u_max, "in (0, pi/2)")
        .result();
  }
};

/// Result of evaluating the law.
template <class T>
struct HbzTerms {
  T s_dot;      ///< virtual target speed [m/s]
  T y_e_dot;    ///< y_e' [m/s]
  T psi;        ///< transient function [rad]
  T psi_dot;    ///< its time derivative [rad/s]
  T u;          ///< th_e - psi [rad]
  T factor;     ///< F(u), finite
  T phi;        ///< desired th_e' (eq. 4.15 / virtual control eq. 4.44) [rad/s]
  T omega;      ///< phi + c s' [rad/s]
  bool s_clamped;  ///< s' was negative and clamped to 0
};

/// The terms of the HBZ law that depend on neither the speed nor the yaw
/// rate (eq. 4.15): a step evaluates the law at several (v, w) for the same
/// errors, so these (every transcendental function of the law) are computed
/// once. T is a scalar or a jet.
template <class T>
struct HbzGeometry {
  T st;         ///< sin th_e [-]
  T ct;         ///< cos th_e [-]
  T psi;        ///< transient function psi(y_e) (+ the crab angle atan(x_icr c)) [rad]
  T psi_gain;   ///< d psi / d y_e = -theta_a k_psi (1 - tanh^2(k_psi y_e)) [rad/m]
  T crab_den;   ///< 1 + (x_icr c)^2, the denominator of d atan(x_icr c) / ds [-]
  T u;          ///< th_e - psi, wrapped to [-pi, pi) [rad]
  T factor;     ///< F(u) = factor_num / factor_den, finite (see the top of this file) [-]
  T factor_num; ///< sin u_c (u clamped to +-u_max) [-]
  T factor_den; ///< sqrt(sin^2 u_c + delta^2) cos u_c [-]
  T sin_u;      ///< sin u, for the Lyapunov value (sin u_c when u is not clamped) [-]
};

/// The speed- and yaw-rate-independent terms for errors y_e [m] and
/// th_e [rad] at the virtual target and path curvature c [1/m].
template <class T, class S>
inline HbzGeometry<T> hbz_geometry(const HbzGains<S>& g, S x_icr, const T& y_e, const T& th_e,
                                   const T& c) noexcept {
  using std::atan;
  using std::cos;
  using std::sin;
  using std::sqrt;
  using std::tanh;
  HbzGeometry<T> k;
  k.st = sin(th_e);
  k.ct = cos(th_e);
  const T th = tanh(T(g.k_psi) * y_e);
  k.psi = -T(g.theta_a) * th;
  k.psi_gain = -T(g.theta_a * g.k_psi) * (T(S(1)) - th * th);
  k.crab_den = T(S(1));
  if (g.crab_compensation) {
    const T xc = T(x_icr) * c;
    k.psi = k.psi + atan(xc);
    k.crab_den = T(S(1)) + xc * xc;
  }
  T u = th_e - k.psi;
  const S uv = value_of(u);
  if (uv >= pi<S>()) u = u - T(S(2) * pi<S>());
  if (uv < -pi<S>()) u = u + T(S(2) * pi<S>());
  k.u = u;
  const S umax = g.u_max;
  T uc = u;
  if (value_of(u) > umax) uc = T(umax);
  if (value_of(u) < -umax) uc = T(-umax);
  const T su = sin(uc);
  k.factor_num = su;
  k.factor_den = sqrt(su * su + T(g.delta * g.delta)) * cos(uc);
  k.factor = k.factor_num / k.factor_den;
  k.sin_u = value_of(u) > umax || value_of(u) < -umax ? sin(u) : su;
  return k;
}

/// The HBZ law from its geometry k (hbz_geometry of the same y_e, th_e and
/// c, in T or in scalars: a scalar geometry is a constant of a jet law),
/// errors x_e, y_e [m], curvature c [1/m] and its derivative dc [1/m^2],
/// speed v [m/s] and yaw rate w [rad/s]: no transcendental call.
template <class T, class S, class G>
inline HbzTerms<T> hbz_terms(const HbzGains<S>& g, S x_icr, const HbzGeometry<G>& k, const T& x_e, const T& y_e,
                             const T& c, const T& dc, const T& v, const T& w) noexcept {
  const T st(k.st), ct(k.ct), u(k.u), factor(k.factor);
  HbzTerms<T> r;
  T s_dot = v * ct + T(x_icr) * w * st + T(g.gamma) * x_e;
  r.s_clamped = value_of(s_dot) < S(0);
  if (r.s_clamped) s_dot = T(S(0));
  r.s_dot = s_dot;
  r.y_e_dot = v * st - T(x_icr) * w * ct - c * s_dot * x_e;
  r.psi = T(k.psi);
  r.psi_dot = T(k.psi_gain) * r.y_e_dot;
  if (g.crab_compensation) r.psi_dot = r.psi_dot + T(x_icr) * dc * s_dot / T(k.crab_den);
  r.u = u;
  const T bracket = -T(g.sigma) * y_e * v * st + T(g.sigma * x_icr) * y_e * w * ct - T(g.zeta) * u * u;
  r.factor = factor;
  r.phi = r.psi_dot + factor * bracket;
  r.omega = r.phi + c * s_dot;
  return r;
}

/// The HBZ law for errors (x_e, y_e, th_e) at the virtual target, path
/// curvature c and its derivative dc at s, speed v and yaw rate w.
template <class T, class S>
inline HbzTerms<T> hbz_law(const HbzGains<S>& g, S x_icr, const T& x_e, const T& y_e, const T& th_e,
                           const T& c, const T& dc, const T& v, const T& w) noexcept {
  return hbz_terms<T, S, T>(g, x_icr, hbz_geometry<T, S>(g, x_icr, y_e, th_e, c), x_e, y_e, c, dc, v, w);
}

/// The sine term of V: |sin u| for |u| <= pi/2, 2 - |sin u| beyond (so V
/// keeps growing with |u|), from u [rad] and sin_u = sin u.
template <class S>
inline S hbz_sine_term(S u, S sin_u) noexcept {
  const S a = std::abs(sin_u);
  return std::abs(u) <= pi<S>() / S(2) ? a : S(2) - a;
}
/// The sine term of V for u [rad].
template <class S>
inline S hbz_sine_term(S u) noexcept {
  return hbz_sine_term(u, std::sin(u));
}

/// Lyapunov value V = (x_e^2 + y_e^2) / 2 + |sin u| / sigma (see above).
template <class S>
inline S hbz_lyapunov(S x_e, S y_e, S u, S sigma) noexcept {
  return (x_e * x_e + y_e * y_e) / S(2) + hbz_sine_term(u) / sigma;
}
/// V from the step's geometry k (its u and sin u: no sine evaluated).
template <class S>
inline S hbz_lyapunov(S x_e, S y_e, const HbzGeometry<S>& k, S sigma) noexcept {
  return (x_e * x_e + y_e * y_e) / S(2) + hbz_sine_term(k.u, k.sin_u) / sigma;
}

}  // namespace detail
}  // namespace pathctl
