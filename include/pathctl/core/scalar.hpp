// SPDX-License-Identifier: MIT
// pathctl - path-following control for wheeled mobile robots.
// Scalar helpers shared by every module: finiteness checks, clamping and the
// singularity-free forms of the expressions that appear in the control laws.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

namespace pathctl {

/// Index type used for path samples and segments.
using Index = std::size_t;

/// The constant pi in the scalar type S.
template <class S>
constexpr S pi() noexcept {
  return S(3.14159265358979323846264338327950288);
}

/// Square of x.
template <class S>
constexpr S sq(S x) noexcept {
  return x * x;
}

/// True when x is neither NaN nor infinite.
template <class S>
inline bool is_finite(S x) noexcept {
  return std::isfinite(x);
}

/// True when every argument is finite.
template <class S, class... Rest>
inline bool all_finite(S x, Rest... rest) noexcept {
  if constexpr (sizeof...(rest) == 0) {
    return std::isfinite(x);
  } else {
    return std::isfinite(x) && all_finite(rest...);
  }
}

/// Clamp x into [lo, hi]. NaN is mapped to lo so that a clamped value is
/// always finite when the bounds are.
template <class S>
constexpr S clamp(S x, S lo, S hi) noexcept {
  return x > lo ? (x < hi ? x : hi) : lo;
}

/// Sign of x: -1, 0 or +1.
template <class S>
constexpr S sign(S x) noexcept {
  return x > S(0) ? S(1) : (x < S(0) ? S(-1) : S(0));
}

/// Sign of x with sign(0) = +1 (used where a direction must be chosen).
template <class S>
constexpr S sign_nonzero(S x) noexcept {
  return x < S(0) ? S(-1) : S(1);
}

/// sin(x) / x, finite for every x. Below |x| = 1e-4 (double) the Taylor series
/// 1 - x^2/6 + x^4/120 is exact to machine precision. Used by the PBR law
/// (eq. 4.57), where the reference implementation produced NaN at theta_e = 0.
template <class S>
inline S sinc(S x) noexcept {
  const S threshold = std::is_same<S, float>::value ? S(1e-2) : S(1e-4);
  if (std::abs(x) < threshold) {
    const S x2 = x * x;
    return S(1) - x2 / S(6) + x2 * x2 / S(120);
  }
  return std::sin(x) / x;
}

/// (sin a - sin b) / (a - b), finite for every a, b. By the sum-to-product
/// identity it equals cos((a + b) / 2) * sinc((a - b) / 2), which has no 0/0 at
/// a = b. Used by the SLPINL law (eq. 4.53); the reference implementation
/// produced NaN at theta_e = delta.
template <class S>
inline S sin_difference_quotient(S a, S b) noexcept {
  return std::cos((a + b) / S(2)) * sinc((a - b) / S(2));
}

/// Ask the compiler to inline a hot function into its caller (GCC and
/// Clang; plain inline elsewhere). Used only where docs/benchmarks.md or
/// docs/firmware.md shows that it pays: the projection's certified local
/// search and its segment test.
#if defined(__GNUC__) || defined(__clang__)
#define PATHCTL_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define PATHCTL_ALWAYS_INLINE inline
#endif

/// A tiny positive number for guards in S: 1e-9 (double) or 1e-5 (float).
template <class S>
constexpr S tiny() noexcept {
  return std::is_same<S, float>::value ? S(1e-5) : S(1e-9);
}

/// Cast helper for indices and other integers to the scalar type.
template <class S, class I>
constexpr S to_scalar(I i) noexcept {
  return static_cast<S>(i);
}

}  // namespace pathctl
