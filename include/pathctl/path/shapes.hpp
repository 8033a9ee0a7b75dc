// SPDX-License-Identifier: MIT
// pathctl - analytic reference paths with exact heading and curvature.
//
// Every generator samples its curve uniformly in arc length (spacing
// ShapeOptions::spacing) and stores the closed-form heading, curvature and
// curvature derivative at each sample. Paths start at the origin of their
// local frame, then are placed by ShapeOptions::origin.
#pragma once

#include <cmath>
#include <vector>

#include "pathctl/core/angles.hpp"
#include "pathctl/core/scalar.hpp"
#include "pathctl/core/status.hpp"
#include "pathctl/core/types.hpp"
#include "pathctl/path/polyline.hpp"

namespace pathctl {
namespace shapes {

/// Common options of the shape generators.
template <class S>
struct ShapeOptions {
  S spacing{S(0.05)};              ///< distance between samples [m]
  Pose2<S> origin{};               ///< pose of the shape's local frame in the world
  Direction direction{Direction::forward};  ///< driving direction stored in the path
};

namespace detail {

template <class S>
inline bool valid_spacing(S spacing) {
  return is_finite(spacing) && spacing > S(0);
}

template <class S>
inline PathSample<S> place(const PathSample<S>& p, const Pose2<S>& o) {
  const Vec2<S> w = to_world(o, Vec2<S>{p.x, p.y});
  return {w.x, w.y, wrap_angle(p.theta + o.theta), p.kappa, p.dkappa};
}

/// True when a curve of about `length` metres sampled every `spacing`
/// metres stays within kMaxGeneratedSamples.
inline bool sample_count_ok(double length, double spacing) {
  return length / spacing <= pathctl::detail::kMaxGeneratedSamples;
}

template <class S>
inline Result<Polyline<S>> finish(std::vector<PathSample<S>> samples, const ShapeOptions<S>& opt) {
  for (auto& p : samples) {
    p = place(p, opt.origin);
  }
  PolylineOptions<S> po;
  po.direction = opt.direction;
  return Polyline<S>::create_from_samples(samples, po);
}

/// Sample a smooth parametric curve uniformly in arc length. `eval(t, out,
/// speed)` fills the exact sample at parameter t and returns |dp/dt| in
/// `speed`. The arc length s(t) is integrated with Simpson's rule on a grid
/// `oversample` times finer than the output spacing and inverted by linear
/// interpolation in t, which places samples within about 1e-9 of uniform.
template <class S, class Eval>
inline std::vector<PathSample<S>> sample_parametric(Eval eval, double t0, double t1, double spacing,
                                                    double approx_length) {
  // Callers check approx_length / spacing <= kMaxGeneratedSamples first. The
  // integration grid is 16 times finer up to 1e5 samples and then keeps
  // about 1.6e6 points (at least 4 per sample) to bound memory.
  const double n_out_approx = std::ceil(approx_length / spacing);
  const int oversample = n_out_approx <= 1e5 ? 16 : std::max(4, static_cast<int>(1.6e6 / n_out_approx));
  const auto n_grid = static_cast<std::size_t>(n_out_approx) * static_cast<std::size_t>(oversample) + 2;
  std::vector<double> t(n_grid + 1), s(n_grid + 1);
  PathSample<double> tmp;
  double sp0 = 0, spm = 0, sp1 = 0;
  const double h = (t1 - t0) / static_cast<double>(n_grid);
  t[0] = t0;
  s[0] = 0.0;
  eval(t0, tmp, sp0);
  for (std::size_t i = 1; i <= n_grid; ++i) {
    t[i] = t0 + h * static_cast<double>(i);
    eval(t[i] - 0.5 * h, tmp, spm);
    eval(t[i], tmp, sp1);
    s[i] = s[i - 1] + h * (sp0 + 4.0 * spm + sp1) / 6.0;
    sp0 = sp1;
  }
  const double total = s[n_grid];
  const auto n_out = static_cast<std::size_t>(std::max(1.0, std::round(total / spacing)));
  std::vector<PathSample<S>> out;
  out.reserve(n_out + 1);
  std::size_t j = 0;
  for (std::size_t k = 0; k <= n_out; ++k) {
    const double target = total * static_cast<double>(k) / static_cast<double>(n_out);
    while (j + 1 < n_grid && s[j + 1] < target) {
      ++j;
    }
    const double f = (target - s[j]) / std::max(s[j + 1] - s[j], 1e-300);
    double tk = t[j] + std::min(1.0, std::max(0.0, f)) * h;
    // One Newton step on s(tk) = target, with s(tk) from Simpson's rule on
    // [t_j, tk] and the exact speed as the derivative.
    double sa = 0, sm = 0, sb = 0;
    eval(t[j], tmp, sa);
    eval(0.5 * (t[j] + tk), tmp, sm);
    eval(tk, tmp, sb);
    const double s_tk = s[j] + (tk - t[j]) * (sa + 4.0 * sm + sb) / 6.0;
    if (sb > 0) {
      tk -= (s_tk - target) / sb;
    }
    PathSample<double> q;
    double sp = 0;
    eval(tk, q, sp);
    out.push_back({static_cast<S>(q.x), static_cast<S>(q.y), static_cast<S>(q.theta),
                   static_cast<S>(q.kappa), static_cast<S>(q.dkappa)});
  }
  return out;
}

}  // namespace detail

/// Builds a path from straight pieces and circular arcs, like a turtle: each
/// piece starts where the previous one ended, with the same heading. Used by
/// line, arc, u_curve, oval and rounded_rectangle, and by the static planner.
template <class S>
class Builder {
 public:
  /// Start at pose `start` (local frame) with sample spacing [m].
  explicit Builder(S spacing, Pose2<S> start = {}) : spacing_(spacing), pose_(start) {}

  /// Append a straight piece of the given length [m] (> 0).
  Builder& straight(S length) {
    append(length, S(0));
    return *this;
  }
  /// Append an arc of radius [m] (> 0) through the signed angle [rad]
  /// (positive turns left).
  Builder& arc(S radius, S angle) {
    append(radius * std::abs(angle), sign(angle) / radius);
    return *this;
  }
  /// The samples so far (curvature at a joint is the mean of both pieces').
  const std::vector<PathSample<S>>& samples() const { return samples_; }
  /// Current end pose.
  const Pose2<S>& pose() const { return pose_; }
  /// False when a piece had a non-positive or non-finite size, or the
  /// samples would exceed pathctl::detail::kMaxGeneratedSamples.
  bool valid() const { return valid_ && detail::valid_spacing(spacing_); }

 private:
  void append(S length, S kappa) {
    if (!(is_finite(length) && length > S(0) && is_finite(kappa)) ||
        !detail::valid_spacing(spacing_)) {
      valid_ = false;
      return;
    }
    const double wanted = std::max(1.0, std::ceil(static_cast<double>(length) / static_cast<double>(spacing_)));
    if (!(wanted + static_cast<double>(samples_.size()) <= pathctl::detail::kMaxGeneratedSamples)) {
      valid_ = false;  // too many samples: checked before the conversion
      return;
    }
    const auto n = static_cast<std::size_t>(wanted);
    if (samples_.empty()) {
      samples_.push_back({pose_.x, pose_.y, pose_.theta, kappa, S(0)});
    } else {
      samples_.back().kappa = (samples_.back().kappa + kappa) / S(2);
    }
    const Pose2<S> p0 = pose_;
    for (std::size_t k = 1; k <= n; ++k) {
      const S ds = length * to_scalar<S>(k) / to_scalar<S>(n);
      const Pose2<S> p = integrate_twist(p0, Twist2<S>{S(1), S(0), kappa}, ds);
      samples_.push_back({p.x, p.y, p.theta, kappa, S(0)});
    }
    pose_ = integrate_twist(p0, Twist2<S>{S(1), S(0), kappa}, length);
  }

  S spacing_;
  Pose2<S> pose_;
  std::vector<PathSample<S>> samples_;
  bool valid_{true};
};

namespace detail {
template <class S>
inline Result<Polyline<S>> from_builder(const Builder<S>& b, const ShapeOptions<S>& opt,
                                        const char* what) {
  if (!b.valid()) {
    return make_error(Status::invalid_params,
                      std::string(what) + ": sizes and spacing must be positive and finite, with at most "
                                          "2e6 samples (length / spacing)");
  }
  return finish(b.samples(), opt);
}
}  // namespace detail

/// A straight line of the given length [m] along the local +x axis.
template <class S>
Result<Polyline<S>> line(S length, const ShapeOptions<S>& opt = {}) {
  Builder<S> b(opt.spacing);
  b.straight(length);
  return detail::from_builder(b, opt, "line");
}

/// A circular arc of radius [m] through the signed angle [rad] (positive
/// turns left), starting at the origin heading along +x.
template <class S>
Result<Polyline<S>> arc(S radius, S angle, const ShapeOptions<S>& opt = {}) {
  Builder<S> b(opt.spacing);
  b.arc(radius, angle);
  return detail::from_builder(b, opt, "arc");
}

/// A U-curve: a straight of length `straight` [m], a left half-circle of
/// `radius` [m], and the straight back.
template <class S>
Result<Polyline<S>> u_curve(S straight, S radius, const ShapeOptions<S>& opt = {}) {
  Builder<S> b(opt.spacing);
  b.straight(straight).arc(radius, pi<S>()).straight(straight);
  return detail::from_builder(b, opt, "u_curve");
}

/// A stadium-shaped oval driven counter-clockwise `laps` times: straights of
/// length `straight` [m] joined by half-circles of `radius` [m]. Starts in
/// the middle of the lower straight heading +x. Lap length 2 straight + 2 pi radius.
template <class S>
Result<Polyline<S>> oval(S straight, S radius, int laps = 1, const ShapeOptions<S>& opt = {}) {
  Builder<S> b(opt.spacing);
  if (laps < 1) {
    return make_error(Status::invalid_params, "oval: laps must be >= 1");
  }
  b.straight(straight / S(2));
  for (int k = 0; k < laps; ++k) {
    b.arc(radius, pi<S>()).straight(straight).arc(radius, pi<S>());
    b.straight(k + 1 < laps ? straight : straight / S(2));
  }
  return detail::from_builder(b, opt, "oval");
}

/// A rectangle of outer size width x height [m] with corners rounded to
/// `corner_radius` [m], driven counter-clockwise `laps` times from the middle
/// of the lower edge. Lap length 2 (width + height) - 8 r + 2 pi r.
template <class S>
Result<Polyline<S>> rounded_rectangle(S width, S height, S corner_radius, int laps = 1,
                                      const ShapeOptions<S>& opt = {}) {
  if (laps < 1) {
    return make_error(Status::invalid_params, "rounded_rectangle: laps must be >= 1");
  }
  if (!(width > S(2) * corner_radius && height > S(2) * corner_radius)) {
    return make_error(Status::invalid_params,
                      "rounded_rectangle: width and height must exceed twice the corner radius");
  }
  const S w = width - S(2) * corner_radius, h = height - S(2) * corner_radius;
  const S q = pi<S>() / S(2);
  Builder<S> b(opt.spacing);
  b.straight(w / S(2));
  for (int k = 0; k < laps; ++k) {
    b.arc(corner_radius, q).straight(h).arc(corner_radius, q).straight(w);
    b.arc(corner_radius, q).straight(h).arc(corner_radius, q);
    b.straight(w / S(2) * (k + 1 < laps ? S(2) : S(1)));
  }
  return detail::from_builder(b, opt, "rounded_rectangle");
}

/// Length of one lap of the lemniscate of Bernoulli with half-width a [m]:
/// a * integral_0^{2 pi} dt / sqrt(1 + sin^2 t) = 5.2441151... a.
template <class S>
S lemniscate_lap_length(S a) {
  return a * S(5.24411510858423962092967917978223883);
}

/// The lemniscate of Bernoulli (x^2 + y^2)^2 = a^2 (x^2 - y^2), sized so that
/// one lap is `lap_length` [m], driven `laps` times. It starts at the
/// crossing heading -45 deg, turns left around the right lobe and right
/// around the left lobe. Closed forms with D = 1 + sin^2 t:
///   x = a cos t / D, y = a sin t cos t / D, ds/dt = a / sqrt(D),
///   kappa = 3 cos t / (a sqrt(D)) (|kappa| = 3 r / a^2),
///   dkappa/ds = -6 sin t / (a^2 D).
template <class S>
Result<Polyline<S>> lemniscate(S lap_length, int laps = 1, const ShapeOptions<S>& opt = {}) {
  if (!(is_finite(lap_length) && lap_length > S(0)) || laps < 1 ||
      !detail::valid_spacing(opt.spacing) ||
      !detail::sample_count_ok(static_cast<double>(lap_length) * laps, static_cast<double>(opt.spacing))) {
    return make_error(Status::invalid_params,
                      "lemniscate: lap_length and spacing must be positive, laps >= 1, at most 2e6 samples");
  }
  const double a = static_cast<double>(lap_length) / 5.24411510858423962;
  auto eval = [a](double t, PathSample<double>& out, double& speed) {
    const double st = std::sin(t), ct = std::cos(t);
    const double d = 1.0 + st * st;
    out.x = a * ct / d;
    out.y = a * st * ct / d;
    const double dx = -a * st * (3.0 - st * st) / (d * d);
    const double dy = a * (std::cos(2.0 * t) * d - 0.5 * std::sin(2.0 * t) * std::sin(2.0 * t)) / (d * d);
    out.theta = std::atan2(dy, dx);
    out.kappa = 3.0 * ct / (a * std::sqrt(d));
    out.dkappa = -6.0 * st / (a * a * d);
    speed = a / std::sqrt(d);
  };
  const double half_pi = 1.5707963267948966;
  std::vector<PathSample<S>> lap = detail::sample_parametric<S>(
      eval, -half_pi, -half_pi + 2.0 * 3.14159265358979323846, static_cast<double>(opt.spacing),
      static_cast<double>(lap_length));
  std::vector<PathSample<S>> all;
  all.reserve(lap.size() * static_cast<std::size_t>(laps));
  for (int k = 0; k < laps; ++k) {
    all.insert(all.end(), k == 0 ? lap.begin() : lap.begin() + 1, lap.end());
  }
  return detail::finish(all, opt);
}

/// A sine wave y = amplitude sin(2 pi x / wavelength) for x in [0, x_length]
/// [m]. Closed forms: kappa = y'' / (1 + y'^2)^(3/2) and
/// dkappa/ds = (y''' (1 + y'^2) - 3 y' y''^2) / (1 + y'^2)^3.
template <class S>
Result<Polyline<S>> sine(S amplitude, S wavelength, S x_length, const ShapeOptions<S>& opt = {}) {
  if (!(is_finite(amplitude) && is_finite(wavelength) && wavelength > S(0) &&
        is_finite(x_length) && x_length > S(0)) ||
      !detail::valid_spacing(opt.spacing)) {
    return make_error(Status::invalid_params,
                      "sine: wavelength, length and spacing must be positive and finite");
  }
  const double A = static_cast<double>(amplitude);
  const double k = 2.0 * 3.14159265358979323846 / static_cast<double>(wavelength);
  auto eval = [A, k](double x, PathSample<double>& out, double& speed) {
    const double y1 = A * k * std::cos(k * x);
    const double y2 = -A * k * k * std::sin(k * x);
    const double y3 = -A * k * k * k * std::cos(k * x);
    const double g = 1.0 + y1 * y1;
    out.x = x;
    out.y = A * std::sin(k * x);
    out.theta = std::atan2(y1, 1.0);
    out.kappa = y2 / std::pow(g, 1.5);
    out.dkappa = (y3 * g - 3.0 * y1 * y2 * y2) / (g * g * g);
    speed = std::sqrt(g);
  };
  const double approx = static_cast<double>(x_length) * std::sqrt(1.0 + 0.5 * A * A * k * k);
  if (!detail::sample_count_ok(approx, static_cast<double>(opt.spacing))) {
    return make_error(Status::invalid_params, "sine: more than 2e6 samples (length / spacing)");
  }
  return detail::finish(detail::sample_parametric<S>(eval, 0.0, static_cast<double>(x_length),
                                                     static_cast<double>(opt.spacing), approx),
                        opt);
}

}  // namespace shapes
}  // namespace pathctl
