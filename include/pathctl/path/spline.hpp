// SPDX-License-Identifier: MIT
// pathctl - smooth paths through sparse waypoints.
//
// smooth_path() fits a natural cubic spline x(u), y(u) through the waypoints,
// with u the cumulative chord length, and samples it densely. Heading and
// curvature at each sample are the spline's exact values (eq. 3.5), so five
// waypoints already give continuous heading and curvature.
//
// Two forms run the same code: one returns a heap Polyline (its workspace
// on the heap), the other writes into any BasicPolyline (a StaticPolyline)
// with a caller-provided workspace and allocates nothing.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "pathctl/core/scalar.hpp"
#include "pathctl/core/status.hpp"
#include "pathctl/core/types.hpp"
#include "pathctl/path/polyline.hpp"

namespace pathctl {

/// Doubles of workspace that smooth_path needs for n waypoints.
constexpr Index smooth_path_workspace(Index n) noexcept { return 7 * n; }

namespace detail {

// Second derivatives m of the natural cubic spline through (u_i, f_i), i < n:
// the tridiagonal system h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1}
//   = 6 ((f_{i+1} - f_i) / h_i - (f_i - f_{i-1}) / h_{i-1}), M_0 = M_n = 0,
// solved with the Thomas algorithm; c and d are scratch arrays of n.
inline void natural_spline_moments(const double* u, const double* f, Index n, double* m, double* c,
                                   double* d) noexcept {
  for (Index i = 0; i < n; ++i) m[i] = c[i] = d[i] = 0.0;
  if (n < 3) return;
  for (Index i = 1; i + 1 < n; ++i) {
    const double h0 = u[i] - u[i - 1], h1 = u[i + 1] - u[i];
    const double a = h0, b = 2.0 * (h0 + h1), cc = h1;
    const double r = 6.0 * ((f[i + 1] - f[i]) / h1 - (f[i] - f[i - 1]) / h0);
    const double denom = b - a * c[i - 1];
    c[i] = cc / denom;
    d[i] = (r - a * d[i - 1]) / denom;
  }
  for (Index i = n - 2; i >= 1; --i) {
    m[i] = d[i] - c[i] * m[i + 1];
  }
}

/// The spline samples of smooth_path passed to sink(const PathSample<S>&)
/// (which returns false to stop). `work` holds smooth_path_workspace(n)
/// doubles. Checks the parameters and the waypoints (index of a non-finite
/// one in the result).
template <class S, class Sink>
inline BuildStatus smooth_samples(const Vec2<S>* waypoints, Index count, S spacing, S min_spacing, double* work,
                                  Sink&& sink) noexcept {
  if (!(is_finite(spacing) && spacing > S(0))) {
    return {Status::invalid_params, "smooth_path: spacing must be positive"};
  }
  if (!is_finite(min_spacing)) {
    return {Status::invalid_params, "smooth_path: PolylineOptions::min_spacing must be finite"};
  }
  double* u = work;
  double* x = work + count;
  double* y = work + 2 * count;
  Index n = 0;
  for (Index i = 0; i < count; ++i) {
    const auto& w = waypoints[i];
    if (!all_finite(w.x, w.y)) {
      return {Status::invalid_input, "smooth_path: a waypoint is not finite", i};
    }
    const double wx = static_cast<double>(w.x), wy = static_cast<double>(w.y);
    if (n > 0) {
      const double d = std::hypot(wx - x[n - 1], wy - y[n - 1]);
      if (d <= static_cast<double>(min_spacing)) {
        continue;
      }
      u[n] = u[n - 1] + d;
    } else {
      u[n] = 0.0;
    }
    x[n] = wx;
    y[n] = wy;
    ++n;
  }
  if (count == 0) {
    return {Status::empty_path, "smooth_path: no waypoints given"};
  }
  if (n < 2) {
    return {Status::degenerate_path, "smooth_path: fewer than two distinct waypoints"};
  }
  // Bound the samples before any count is converted (about u / spacing plus
  // one per piece).
  if (!(u[n - 1] / static_cast<double>(spacing) + static_cast<double>(n) <= pathctl::detail::kMaxGeneratedSamples)) {
    return {Status::invalid_params, "smooth_path: more than 2e6 samples (length / spacing)"};
  }
  double* mx = work + 3 * count;
  double* my = work + 4 * count;
  double* c = work + 5 * count;
  double* d = work + 6 * count;
  natural_spline_moments(u, x, n, mx, c, d);
  natural_spline_moments(u, y, n, my, c, d);
  const double sp = static_cast<double>(spacing);
  for (Index i = 0; i + 1 < n; ++i) {
    const double h = u[i + 1] - u[i];
    const auto pieces = static_cast<Index>(std::max(1.0, std::ceil(h / sp)));
    for (Index k = (i == 0 ? 0 : 1); k <= pieces; ++k) {
      const double a = static_cast<double>(k) / static_cast<double>(pieces) * h;  // u - u_i
      const double b = h - a;                                                     // u_{i+1} - u
      // Value and derivatives of the cubic piece in terms of the moments.
      auto val = [&](const double* f, const double* m, double& d1, double& d2, double& d3) {
        d1 = (-m[i] * b * b / 2.0 + m[i + 1] * a * a / 2.0) / h + (f[i + 1] - f[i]) / h -
             (m[i + 1] - m[i]) * h / 6.0;
        d2 = (m[i] * b + m[i + 1] * a) / h;
        d3 = (m[i + 1] - m[i]) / h;
        return (m[i] * b * b * b + m[i + 1] * a * a * a) / (6.0 * h) + (f[i] / h - m[i] * h / 6.0) * b +
               (f[i + 1] / h - m[i + 1] * h / 6.0) * a;
      };
      double x1, x2, x3, y1, y2, y3;
      const double px = val(x, mx, x1, x2, x3);
      const double py = val(y, my, y1, y2, y3);
      const double g = x1 * x1 + y1 * y1;  // |p'|^2
      const double sg = std::sqrt(g);
      const double cr = x1 * y2 - y1 * x2;
      const double kappa = cr / (g * sg);  // eq. 3.5
      // d kappa / du = ((x'y''' - y'x''') g - 3 cr (x'x'' + y'y'')) / g^(5/2)
      const double dkdu = ((x1 * y3 - y1 * x3) * g - 3.0 * cr * (x1 * x2 + y1 * y2)) / (g * g * sg);
      if (!sink(PathSample<S>{static_cast<S>(px), static_cast<S>(py), static_cast<S>(std::atan2(y1, x1)),
                              static_cast<S>(kappa), static_cast<S>(dkdu / sg)})) {
        return {};  // the path is full: generate() reports it
      }
    }
  }
  return {};
}

}  // namespace detail

/// A smooth path through `waypoints` [m]: natural cubic spline in chord
/// length, sampled about every `spacing` metres, with exact heading,
/// curvature and curvature derivative at every sample. Consecutive duplicate
/// waypoints are dropped; fewer than two distinct points is an error.
template <class S>
Result<Polyline<S>> smooth_path(const std::vector<Vec2<S>>& waypoints, S spacing = S(0.05),
                                const PolylineOptions<S>& options = {}) {
  std::vector<double> work(smooth_path_workspace(waypoints.size()));
  Polyline<S> p;
  const BuildStatus st = p.generate(
      [&](auto& sink) {
        return detail::smooth_samples(waypoints.data(), waypoints.size(), spacing, options.min_spacing,
                                      work.data(), sink);
      },
      options);
  if (!st) {
    if (st.index != Polyline<S>::npos) {
      return make_error(st.status, "smooth_path: waypoint " + std::to_string(st.index) + " is not finite");
    }
    return make_error(st.status, st.message);
  }
  return p;
}

/// smooth_path() written into `out` (a StaticPolyline: no heap). `work`
/// holds at least smooth_path_workspace(n) doubles (else
/// Status::capacity_exceeded); `n` waypoints at `waypoints`.
template <class S, class St>
BuildStatus smooth_path(BasicPolyline<S, St>& out, const Vec2<S>* waypoints, Index n, double* work,
                        Index work_size, S spacing = S(0.05), const PolylineOptions<S>& options = {}) {
  if (work_size < smooth_path_workspace(n)) {
    out.assign(waypoints, 0, options);  // leaves the path empty
    return {Status::capacity_exceeded, "smooth_path: the workspace is smaller than smooth_path_workspace(n)"};
  }
  return out.generate(
      [&](auto& sink) { return detail::smooth_samples(waypoints, n, spacing, options.min_spacing, work, sink); },
      options);
}

}  // namespace pathctl
