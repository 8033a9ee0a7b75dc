// SPDX-License-Identifier: MIT
// pathctl::detail - Jet: forward-mode automatic differentiation.
//
// A Jet<S, N> carries a value and its N partial derivatives. Evaluating an
// expression on jets gives the exact derivative of that expression (not a
// finite difference). Used for the time derivatives of virtual controls
// (HbzDynamic, eq. 4.50), the EKF transition Jacobian (IcrEkf, eq. 4.56) and
// the Jacobians of the ICR fit.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

namespace pathctl {
namespace detail {

template <class S, std::size_t N>
struct Jet {
  S v{0};                 ///< value
  std::array<S, N> d{};   ///< partial derivatives

  constexpr Jet() noexcept = default;
  constexpr Jet(S value) noexcept : v(value) {}  // NOLINT: constants convert implicitly
  /// The i-th independent variable with value `value`.
  static Jet variable(S value, std::size_t i) noexcept {
    Jet j(value);
    j.d[i] = S(1);
    return j;
  }
  /// A value with a given derivative vector.
  static Jet make(S value, const std::array<S, N>& grad) noexcept {
    Jet j(value);
    j.d = grad;
    return j;
  }

  friend Jet operator+(const Jet& a, const Jet& b) noexcept {
    Jet r(a.v + b.v);
    for (std::size_t i = 0; i < N; ++i) r.d[i] = a.d[i] + b.d[i];
    return r;
  }
  friend Jet operator-(const Jet& a, const Jet& b) noexcept {
    Jet r(a.v - b.v);
    for (std::size_t i = 0; i < N; ++i) r.d[i] = a.d[i] - b.d[i];
    return r;
  }
  friend Jet operator-(const Jet& a) noexcept {
    Jet r(-a.v);
    for (std::size_t i = 0; i < N; ++i) r.d[i] = -a.d[i];
    return r;
  }
  friend Jet operator*(const Jet& a, const Jet& b) noexcept {
    Jet r(a.v * b.v);
    for (std::size_t i = 0; i < N; ++i) r.d[i] = a.d[i] * b.v + a.v * b.d[i];
    return r;
  }
  friend Jet operator/(const Jet& a, const Jet& b) noexcept {
    const S inv = S(1) / b.v;
    Jet r(a.v * inv);
    for (std::size_t i = 0; i < N; ++i) r.d[i] = (a.d[i] - r.v * b.d[i]) * inv;
    return r;
  }
  Jet& operator+=(const Jet& o) noexcept { return *this = *this + o; }
  Jet& operator-=(const Jet& o) noexcept { return *this = *this - o; }
  Jet& operator*=(const Jet& o) noexcept { return *this = *this * o; }
};

/// Apply a scalar function with value f and derivative df at a.v.
template <class S, std::size_t N>
inline Jet<S, N> chain(const Jet<S, N>& a, S f, S df) noexcept {
  Jet<S, N> r(f);
  for (std::size_t i = 0; i < N; ++i) r.d[i] = df * a.d[i];
  return r;
}

template <class S, std::size_t N>
inline Jet<S, N> sin(const Jet<S, N>& a) noexcept { return chain(a, std::sin(a.v), std::cos(a.v)); }
template <class S, std::size_t N>
inline Jet<S, N> cos(const Jet<S, N>& a) noexcept { return chain(a, std::cos(a.v), -std::sin(a.v)); }
template <class S, std::size_t N>
inline Jet<S, N> tan(const Jet<S, N>& a) noexcept {
  const S t = std::tan(a.v);
  return chain(a, t, S(1) + t * t);
}
template <class S, std::size_t N>
inline Jet<S, N> tanh(const Jet<S, N>& a) noexcept {
  const S t = std::tanh(a.v);
  return chain(a, t, S(1) - t * t);
}
template <class S, std::size_t N>
inline Jet<S, N> atan(const Jet<S, N>& a) noexcept { return chain(a, std::atan(a.v), S(1) / (S(1) + a.v * a.v)); }
template <class S, std::size_t N>
inline Jet<S, N> sqrt(const Jet<S, N>& a) noexcept {
  const S r = std::sqrt(a.v);
  return chain(a, r, r > S(0) ? S(0.5) / r : S(0));
}
template <class S, std::size_t N>
inline Jet<S, N> exp(const Jet<S, N>& a) noexcept {
  const S e = std::exp(a.v);
  return chain(a, e, e);
}
template <class S, std::size_t N>
inline Jet<S, N> atan2(const Jet<S, N>& y, const Jet<S, N>& x) noexcept {
  const S r2 = x.v * x.v + y.v * y.v;
  Jet<S, N> r(std::atan2(y.v, x.v));
  for (std::size_t i = 0; i < N; ++i) r.d[i] = r2 > S(0) ? (x.v * y.d[i] - y.v * x.d[i]) / r2 : S(0);
  return r;
}

/// Value of a plain scalar or a jet (for code written once for both).
template <class S>
inline S value_of(S x) noexcept {
  return x;
}
template <class S, std::size_t N>
inline S value_of(const Jet<S, N>& x) noexcept {
  return x.v;
}

}  // namespace detail
}  // namespace pathctl
