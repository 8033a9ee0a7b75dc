// SPDX-License-Identifier: MIT
// pathctl - smooth paths through sparse waypoints.
//
// smooth_path() fits a natural cubic spline x(u), y(u) through the waypoints,
// with u the cumulative chord length, and samples it densely. Heading and
// curvature at each sample are the spline's exact values (eq. 3.5), so five
// waypoints already give continuous heading and curvature.
#pragma once

#include <cmath>
#include <vector>

#include "pathctl/core/scalar.hpp"
#include "pathctl/core/status.hpp"
#include "pathctl/core/types.hpp"
#include "pathctl/path/polyline.hpp"

namespace pathctl {

namespace detail {

// Second derivatives of the natural cubic spline through (u_i, f_i):
// the tridiagonal system h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1}
//   = 6 ((f_{i+1} - f_i) / h_i - (f_i - f_{i-1}) / h_{i-1}), M_0 = M_n = 0,
// solved with the Thomas algorithm.
inline std::vector<double> natural_spline_moments(const std::vector<double>& u,
                                                  const std::vector<double>& f) {
  const std::size_t n = u.size();
  std::vector<double> m(n, 0.0);
  if (n < 3) {
    return m;
  }
  std::vector<double> c(n, 0.0), d(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = u[i] - u[i - 1], h1 = u[i + 1] - u[i];
    const double a = h0, b = 2.0 * (h0 + h1), cc = h1;
    const double r = 6.0 * ((f[i + 1] - f[i]) / h1 - (f[i] - f[i - 1]) / h0);
    const double denom = b - a * c[i - 1];
    c[i] = cc / denom;
    d[i] = (r - a * d[i - 1]) / denom;
  }
  for (std::size_t i = n - 2; i >= 1; --i) {
    m[i] = d[i] - c[i] * m[i + 1];
  }
  return m;
}

}  // namespace detail

/// A smooth path through `waypoints` [m]: natural cubic spline in chord
/// length, sampled about every `spacing` metres, with exact heading,
/// curvature and curvature derivative at every sample. Consecutive duplicate
/// waypoints are dropped; fewer than two distinct points is an error.
template <class S>
Result<Polyline<S>> smooth_path(const std::vector<Vec2<S>>& waypoints, S spacing = S(0.05),
                                const PolylineOptions<S>& options = {}) {
  if (!(is_finite(spacing) && spacing > S(0))) {
    return make_error(Status::invalid_params, "smooth_path: spacing must be positive");
  }
  if (!is_finite(options.min_spacing)) {
    return make_error(Status::invalid_params, "smooth_path: PolylineOptions::min_spacing must be finite");
  }
  std::vector<double> u, x, y;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const auto& w = waypoints[i];
    if (!all_finite(w.x, w.y)) {
      return make_error(Status::invalid_input,
                        "smooth_path: waypoint " + std::to_string(i) + " is not finite");
    }
    const double wx = static_cast<double>(w.x), wy = static_cast<double>(w.y);
    if (!x.empty()) {
      const double d = std::hypot(wx - x.back(), wy - y.back());
      if (d <= static_cast<double>(options.min_spacing)) {
        continue;
      }
      u.push_back(u.back() + d);
    } else {
      u.push_back(0.0);
    }
    x.push_back(wx);
    y.push_back(wy);
  }
  if (waypoints.empty()) {
    return make_error(Status::empty_path, "smooth_path: no waypoints given");
  }
  if (x.size() < 2) {
    return make_error(Status::degenerate_path, "smooth_path: fewer than two distinct waypoints");
  }
  // Bound the samples before any count is converted (about u / spacing plus
  // one per piece).
  if (!(u.back() / static_cast<double>(spacing) + static_cast<double>(x.size()) <=
        pathctl::detail::kMaxGeneratedSamples)) {
    return make_error(Status::invalid_params, "smooth_path: more than 2e6 samples (length / spacing)");
  }
  const std::vector<double> mx = detail::natural_spline_moments(u, x);
  const std::vector<double> my = detail::natural_spline_moments(u, y);
  std::vector<PathSample<S>> samples;
  const double sp = static_cast<double>(spacing);
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double h = u[i + 1] - u[i];
    const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(h / sp)));
    for (std::size_t k = (i == 0 ? 0 : 1); k <= n; ++k) {
      const double a = static_cast<double>(k) / static_cast<double>(n) * h;  // u - u_i
      const double b = h - a;                                                // u_{i+1} - u
      // Value and derivatives of the cubic piece in terms of the moments.
      auto val = [&](const std::vector<double>& f, const std::vector<double>& m, double& d1,
                     double& d2, double& d3) {
        d1 = (-m[i] * b * b / 2.0 + m[i + 1] * a * a / 2.0) / h + (f[i + 1] - f[i]) / h -
             (m[i + 1] - m[i]) * h / 6.0;
        d2 = (m[i] * b + m[i + 1] * a) / h;
        d3 = (m[i + 1] - m[i]) / h;
        return (m[i] * b * b * b + m[i + 1] * a * a * a) / (6.0 * h) +
               (f[i] / h - m[i] * h / 6.0) * b + (f[i + 1] / h - m[i + 1] * h / 6.0) * a;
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
      samples.push_back({static_cast<S>(px), static_cast<S>(py), static_cast<S>(std::atan2(y1, x1)),
                         static_cast<S>(kappa), static_cast<S>(dkdu / sg)});
    }
  }
  return Polyline<S>::create_from_samples(samples, options);
}

}  // namespace pathctl
