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

/// Options of the path a shape builds (its driving direction).
template <class S>
inline PolylineOptions<S> path_options(const ShapeOptions<S>& opt) {
  PolylineOptions<S> po;
  po.direction = opt.direction;
  return po;
}

/// Run a shape generator (gen(sink) -> BuildStatus) into a heap path, with
/// the generator's message on failure.
template <class S, class Gen>
inline Result<Polyline<S>> to_polyline(Gen&& gen, const ShapeOptions<S>& opt) {
  Polyline<S> p;
  const BuildStatus st = p.generate(gen, path_options(opt));
  if (!st) return make_error(st.status, st.message);
  return p;
}

/// The type in which the curve generators (lemniscate, sine) evaluate their
/// closed forms for paths of scalar S: double, or S itself when
/// PATHCTL_FLOAT_SHAPE_MATH is defined (firmware: float paths then need no
/// double-precision trigonometry, which a single-precision FPU emulates in
/// software). The arc length is accumulated in double either way.
#if defined(PATHCTL_FLOAT_SHAPE_MATH)
template <class S>
using shape_math_t = S;
#else
template <class S>
using shape_math_t = double;
#endif

/// Sample a smooth parametric curve uniformly in arc length and pass each
/// sample to `emit(const PathSample<S>&)` (which returns false to stop; then
/// this returns false). `eval(t, out)` returns |dp/dt| at parameter t (type
/// T) and, when `out` is not null, fills the exact sample there: the arc
/// length integration asks for the speed alone, without the heading's and
/// curvature's trigonometry (docs/benchmarks.md, "Path construction"). The
/// arc length s(t) is integrated with Simpson's rule on a grid `oversample` times finer than
/// the output spacing and inverted by linear interpolation in t plus one
/// Newton step, which places samples within about 1e-9 of uniform (in
/// double). Two passes over the grid (the total length, then the samples)
/// and no array: it allocates nothing.
template <class S, class T, class Eval, class Emit>
inline bool sample_parametric(Eval eval, T t0, T t1, double spacing, double approx_length, Emit&& emit) {
  // Callers check approx_length / spacing <= kMaxGeneratedSamples first. The
  // integration grid is 16 times finer up to 1e5 samples and then keeps
  // about 1.6e6 points (at least 4 per sample).
  const double n_out_approx = std::ceil(approx_length / spacing);
  const int oversample = n_out_approx <= 1e5 ? 16 : std::max(4, static_cast<int>(1.6e6 / n_out_approx));
  const auto n_grid = static_cast<std::size_t>(n_out_approx) * static_cast<std::size_t>(oversample) + 2;
  const T h = (t1 - t0) / static_cast<T>(n_grid);
  // The grid s_i = s(t0 + i h), advanced one cell at a time (Simpson's rule).
  struct Cursor {
    std::size_t j{0};   // cell [t_j, t_j+1]
    double s_j{0}, s_j1{0};
    T sp_j1{0};         // speed at t_j+1
  };
  auto cell = [&](std::size_t i, double s_prev, T sp_prev, T& sp_i) {
    const T t_i = t0 + h * static_cast<T>(i);
    const T spm = eval(t_i - T(0.5) * h, nullptr);
    sp_i = eval(t_i, nullptr);
    return s_prev + static_cast<double>(h * (sp_prev + T(4) * spm + sp_i) / T(6));
  };
  auto start = [&]() {
    Cursor c;
    const T sp0 = eval(t0, nullptr);
    c.s_j1 = cell(1, 0.0, sp0, c.sp_j1);
    return c;
  };
  auto advance = [&](Cursor& c) {
    ++c.j;
    c.s_j = c.s_j1;
    T sp = 0;
    c.s_j1 = cell(c.j + 1, c.s_j, c.sp_j1, sp);
    c.sp_j1 = sp;
  };
  // Pass 1: the total arc length.
  Cursor c = start();
  while (c.j + 1 < n_grid) advance(c);
  const double total = c.s_j1;
  const auto n_out = static_cast<std::size_t>(std::max(1.0, std::round(total / spacing)));
  // Pass 2: the samples.
  c = start();
  for (std::size_t k = 0; k <= n_out; ++k) {
    const double target = total * static_cast<double>(k) / static_cast<double>(n_out);
    while (c.j + 1 < n_grid && c.s_j1 < target) advance(c);
    const T t_j = t0 + h * static_cast<T>(c.j);
    const double f = (target - c.s_j) / std::max(c.s_j1 - c.s_j, 1e-300);
    T tk = t_j + static_cast<T>(std::min(1.0, std::max(0.0, f))) * h;
    // One Newton step on s(tk) = target, with s(tk) from Simpson's rule on
    // [t_j, tk] and the exact speed as the derivative.
    const T sa = eval(t_j, nullptr);
    const T sm = eval(T(0.5) * (t_j + tk), nullptr);
    const T sb = eval(tk, nullptr);
    const double s_tk = c.s_j + static_cast<double>((tk - t_j) * (sa + T(4) * sm + sb) / T(6));
    if (sb > 0) {
      tk -= static_cast<T>(s_tk - target) / sb;
    }
    PathSample<T> q;
    (void)eval(tk, &q);
    if (!emit(PathSample<S>{static_cast<S>(q.x), static_cast<S>(q.y), static_cast<S>(q.theta),
                            static_cast<S>(q.kappa), static_cast<S>(q.dkappa)})) {
      return false;
    }
  }
  return true;
}

/// The samples of one straight (kappa 0) or circular piece of `length` [m]
/// from pose p0, every `spacing` metres (at least one), without the sample
/// at p0: emit(sample) for k = 1..n; returns false when emit stops it. The
/// end pose goes to `end`. Shared by Builder and PieceEmitter.
template <class S, class Emit>
inline bool sample_piece(const Pose2<S>& p0, S length, S kappa, std::size_t n, Pose2<S>& end, Emit&& emit) {
  for (std::size_t k = 1; k <= n; ++k) {
    const S ds = length * to_scalar<S>(k) / to_scalar<S>(n);
    const Pose2<S> p = integrate_twist(p0, Twist2<S>{S(1), S(0), kappa}, ds);
    if (!emit(PathSample<S>{p.x, p.y, p.theta, kappa, S(0)})) return false;
  }
  end = integrate_twist(p0, Twist2<S>{S(1), S(0), kappa}, length);
  return true;
}

/// Number of samples of a piece, or 0 when the piece is invalid or would
/// take the total beyond kMaxGeneratedSamples (checked before conversion).
template <class S>
inline std::size_t piece_samples(S length, S kappa, S spacing, std::size_t so_far) {
  if (!(is_finite(length) && length > S(0) && is_finite(kappa)) || !valid_spacing(spacing)) return 0;
  const double wanted = std::max(1.0, std::ceil(static_cast<double>(length) / static_cast<double>(spacing)));
  if (!(wanted + static_cast<double>(so_far) <= pathctl::detail::kMaxGeneratedSamples)) return 0;
  return static_cast<std::size_t>(wanted);
}

/// Streams straight and circular pieces into a sink without storing them
/// (the heap-free counterpart of Builder, with identical samples): the last
/// sample of a piece is held back so that the curvature at a joint can be
/// the mean of both pieces'. Samples are placed by `origin`.
template <class S, class Sink>
class PieceEmitter {
 public:
  /// Start at the local origin with sample spacing [m].
  PieceEmitter(S spacing, const Pose2<S>& origin, Sink& sink) : spacing_(spacing), origin_(origin), sink_(sink) {}
  /// Append a straight piece of `length` [m].
  PieceEmitter& straight(S length) {
    append(length, S(0));
    return *this;
  }
  /// Append an arc of `radius` [m] through the signed `angle` [rad].
  PieceEmitter& arc(S radius, S angle) {
    append(radius * std::abs(angle), sign(angle) / radius);
    return *this;
  }
  /// Flush the held sample; the status for the shape named `what`.
  BuildStatus finish(const char* invalid_message) {
    if (!valid_ || count_ == 0) return {Status::invalid_params, invalid_message};
    if (!stopped_) sink_(place(pending_, origin_));
    return {};
  }

 private:
  void append(S length, S kappa) {
    if (!valid_) return;
    // Pieces are still validated after the sink is full, so that invalid
    // parameters are reported before a too-small capacity.
    const std::size_t n = piece_samples(length, kappa, spacing_, count_);
    if (n == 0) {
      valid_ = false;
      return;
    }
    if (stopped_) return;
    if (count_ == 0) {
      pending_ = {pose_.x, pose_.y, pose_.theta, kappa, S(0)};
      count_ = 1;
    } else {
      pending_.kappa = (pending_.kappa + kappa) / S(2);
    }
    auto emit = [this](const PathSample<S>& q) {
      if (!sink_(place(pending_, origin_))) {
        stopped_ = true;
        return false;
      }
      pending_ = q;
      ++count_;
      return true;
    };
    sample_piece(pose_, length, kappa, n, pose_, emit);
  }

  S spacing_;
  Pose2<S> origin_;
  Sink& sink_;
  Pose2<S> pose_{};
  PathSample<S> pending_{};
  std::size_t count_{0};
  bool valid_{true}, stopped_{false};
};

/// A generator (for BasicPolyline::generate) of the pieces that
/// `pieces(PieceEmitter&)` appends; fails with `invalid_message`.
template <class S, class Pieces>
inline auto piece_generator(Pieces pieces, const ShapeOptions<S>& opt, const char* invalid_message) {
  return [pieces, opt, invalid_message](auto& sink) {
    PieceEmitter<S, std::remove_reference_t<decltype(sink)>> e(opt.spacing, opt.origin, sink);
    pieces(e);
    return e.finish(invalid_message);
  };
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
    const std::size_t n = detail::piece_samples(length, kappa, spacing_, samples_.size());
    if (n == 0) {
      valid_ = false;  // invalid piece, or too many samples (checked before the conversion)
      return;
    }
    if (samples_.empty()) {
      samples_.push_back({pose_.x, pose_.y, pose_.theta, kappa, S(0)});
    } else {
      samples_.back().kappa = (samples_.back().kappa + kappa) / S(2);
    }
    samples_.reserve(samples_.size() + n);
    detail::sample_piece(pose_, length, kappa, n, pose_, [this](const PathSample<S>& q) {
      samples_.push_back(q);
      return true;
    });
  }

  S spacing_;
  Pose2<S> pose_;
  std::vector<PathSample<S>> samples_;
  bool valid_{true};
};

// Every shape has two forms with the same samples: one returning a heap
// Polyline in a Result, and one building any BasicPolyline in place (a
// StaticPolyline: no heap) and returning a BuildStatus.

namespace detail {
template <class S>
inline auto line_gen(S length, const ShapeOptions<S>& opt) {
  return piece_generator<S>([=](auto& e) { e.straight(length); }, opt, "line: sizes and spacing must be positive and finite, with at most 2e6 samples (length / spacing)");
}
template <class S>
inline auto arc_gen(S radius, S angle, const ShapeOptions<S>& opt) {
  return piece_generator<S>([=](auto& e) { e.arc(radius, angle); }, opt, "arc: sizes and spacing must be positive and finite, with at most 2e6 samples (length / spacing)");
}
template <class S>
inline auto u_curve_gen(S straight, S radius, const ShapeOptions<S>& opt) {
  return piece_generator<S>([=](auto& e) { e.straight(straight).arc(radius, pi<S>()).straight(straight); }, opt,
                            "u_curve: sizes and spacing must be positive and finite, with at most 2e6 samples (length / spacing)");
}
template <class S>
inline auto oval_gen(S straight, S radius, int laps, const ShapeOptions<S>& opt) {
  auto pieces = [=](auto& e) {
    e.straight(straight / S(2));
    for (int k = 0; k < laps; ++k) {
      e.arc(radius, pi<S>()).straight(straight).arc(radius, pi<S>());
      e.straight(k + 1 < laps ? straight : straight / S(2));
    }
  };
  auto gen = piece_generator<S>(pieces, opt, "oval: sizes and spacing must be positive and finite, with at most 2e6 samples (length / spacing)");
  return [=](auto& sink) {
    if (laps < 1) return BuildStatus{Status::invalid_params, "oval: laps must be >= 1"};
    return gen(sink);
  };
}
template <class S>
inline auto rounded_rectangle_gen(S width, S height, S corner_radius, int laps, const ShapeOptions<S>& opt) {
  auto pieces = [=](auto& e) {
    const S w = width - S(2) * corner_radius, h = height - S(2) * corner_radius;
    const S q = pi<S>() / S(2);
    e.straight(w / S(2));
    for (int k = 0; k < laps; ++k) {
      e.arc(corner_radius, q).straight(h).arc(corner_radius, q).straight(w);
      e.arc(corner_radius, q).straight(h).arc(corner_radius, q);
      e.straight(w / S(2) * (k + 1 < laps ? S(2) : S(1)));
    }
  };
  auto gen = piece_generator<S>(pieces, opt, "rounded_rectangle: sizes and spacing must be positive and finite, with at most 2e6 samples (length / spacing)");
  return [=](auto& sink) {
    if (laps < 1) return BuildStatus{Status::invalid_params, "rounded_rectangle: laps must be >= 1"};
    if (!(width > S(2) * corner_radius && height > S(2) * corner_radius)) {
      return BuildStatus{Status::invalid_params,
                         "rounded_rectangle: width and height must exceed twice the corner radius"};
    }
    return gen(sink);
  };
}
}  // namespace detail

/// A straight line of the given length [m] along the local +x axis.
template <class S>
Result<Polyline<S>> line(S length, const ShapeOptions<S>& opt = {}) {
  return detail::to_polyline(detail::line_gen(length, opt), opt);
}
/// line() built in place into `out` (no heap with a StaticPolyline).
template <class S, class St>
BuildStatus line(BasicPolyline<S, St>& out, S length, const ShapeOptions<S>& opt = {}) {
  return out.generate(detail::line_gen(length, opt), detail::path_options(opt));
}

/// A circular arc of radius [m] through the signed angle [rad] (positive
/// turns left), starting at the origin heading along +x.
template <class S>
Result<Polyline<S>> arc(S radius, S angle, const ShapeOptions<S>& opt = {}) {
  return detail::to_polyline(detail::arc_gen(radius, angle, opt), opt);
}
/// arc() built in place into `out` (no heap with a StaticPolyline).
template <class S, class St>
BuildStatus arc(BasicPolyline<S, St>& out, S radius, S angle, const ShapeOptions<S>& opt = {}) {
  return out.generate(detail::arc_gen(radius, angle, opt), detail::path_options(opt));
}

/// A U-curve: a straight of length `straight` [m], a left half-circle of
/// `radius` [m], and the straight back.
template <class S>
Result<Polyline<S>> u_curve(S straight, S radius, const ShapeOptions<S>& opt = {}) {
  return detail::to_polyline(detail::u_curve_gen(straight, radius, opt), opt);
}
/// u_curve() built in place into `out` (no heap with a StaticPolyline).
template <class S, class St>
BuildStatus u_curve(BasicPolyline<S, St>& out, S straight, S radius, const ShapeOptions<S>& opt = {}) {
  return out.generate(detail::u_curve_gen(straight, radius, opt), detail::path_options(opt));
}

/// A stadium-shaped oval driven counter-clockwise `laps` times: straights of
/// length `straight` [m] joined by half-circles of `radius` [m]. Starts in
/// the middle of the lower straight heading +x. Lap length 2 straight + 2 pi radius.
template <class S>
Result<Polyline<S>> oval(S straight, S radius, int laps = 1, const ShapeOptions<S>& opt = {}) {
  return detail::to_polyline(detail::oval_gen(straight, radius, laps, opt), opt);
}
/// oval() built in place into `out` (no heap with a StaticPolyline).
template <class S, class St>
BuildStatus oval(BasicPolyline<S, St>& out, S straight, S radius, int laps = 1, const ShapeOptions<S>& opt = {}) {
  return out.generate(detail::oval_gen(straight, radius, laps, opt), detail::path_options(opt));
}

/// A rectangle of outer size width x height [m] with corners rounded to
/// `corner_radius` [m], driven counter-clockwise `laps` times from the middle
/// of the lower edge. Lap length 2 (width + height) - 8 r + 2 pi r.
template <class S>
Result<Polyline<S>> rounded_rectangle(S width, S height, S corner_radius, int laps = 1,
                                      const ShapeOptions<S>& opt = {}) {
  return detail::to_polyline(detail::rounded_rectangle_gen(width, height, corner_radius, laps, opt), opt);
}
/// rounded_rectangle() built in place into `out` (no heap with a StaticPolyline).
template <class S, class St>
BuildStatus rounded_rectangle(BasicPolyline<S, St>& out, S width, S height, S corner_radius, int laps = 1,
                              const ShapeOptions<S>& opt = {}) {
  return out.generate(detail::rounded_rectangle_gen(width, height, corner_radius, laps, opt),
                      detail::path_options(opt));
}

/// Length of one lap of the lemniscate of Bernoulli with half-width a [m]:
/// a * integral_0^{2 pi} dt / sqrt(1 + sin^2 t) = 5.2441151... a.
template <class S>
S lemniscate_lap_length(S a) {
  return a * S(5.24411510858423962092967917978223883);
}

namespace detail {
template <class S>
inline auto lemniscate_gen(S lap_length, int laps, const ShapeOptions<S>& opt) {
  return [=](auto& sink) {
    if (!(is_finite(lap_length) && lap_length > S(0)) || laps < 1 || !valid_spacing(opt.spacing) ||
        !sample_count_ok(static_cast<double>(lap_length) * laps, static_cast<double>(opt.spacing))) {
      return BuildStatus{Status::invalid_params,
                         "lemniscate: lap_length and spacing must be positive, laps >= 1, at most 2e6 samples"};
    }
    using T = shape_math_t<S>;
    const T a = static_cast<T>(static_cast<double>(lap_length) / 5.24411510858423962);
    auto eval = [a](T t, PathSample<T>* out) {
      const T st = std::sin(t);
      const T d = T(1) + st * st;
      if (out != nullptr) {
        const T ct = std::cos(t);
        out->x = a * ct / d;
        out->y = a * st * ct / d;
        const T dx = -a * st * (T(3) - st * st) / (d * d);
        const T dy = a * (std::cos(T(2) * t) * d - T(0.5) * std::sin(T(2) * t) * std::sin(T(2) * t)) / (d * d);
        out->theta = std::atan2(dy, dx);
        out->kappa = T(3) * ct / (a * std::sqrt(d));
        out->dkappa = T(-6) * st / (a * a * d);
      }
      return a / std::sqrt(d);  // ds/dt
    };
    const T half_pi = T(1.5707963267948966);
    Index lap_samples = 0;
    auto placed = [&](const PathSample<S>& q) {
      ++lap_samples;
      return sink(place(q, opt.origin));
    };
    // Every lap repeats the first one's samples (the first sample of a later
    // lap is the previous lap's last): the first lap is sampled, the others
    // are copied from the path (the values a new sampling gives, bit for bit).
    if (!sample_parametric<S, T>(eval, -half_pi, -half_pi + T(2.0 * 3.14159265358979323846),
                                 static_cast<double>(opt.spacing), static_cast<double>(lap_length), placed)) {
      return BuildStatus{};  // the sink is full: generate() reports it
    }
    for (int k = 1; k < laps && lap_samples > 1; ++k) {
      if (!sink.repeat(1, lap_samples - 1)) break;  // the sink is full: generate() reports it
    }
    return BuildStatus{};
  };
}
}  // namespace detail

/// The lemniscate of Bernoulli (x^2 + y^2)^2 = a^2 (x^2 - y^2), sized so that
/// one lap is `lap_length` [m], driven `laps` times. It starts at the
/// crossing heading -45 deg, turns left around the right lobe and right
/// around the left lobe. Closed forms with D = 1 + sin^2 t:
///   x = a cos t / D, y = a sin t cos t / D, ds/dt = a / sqrt(D),
///   kappa = 3 cos t / (a sqrt(D)) (|kappa| = 3 r / a^2),
///   dkappa/ds = -6 sin t / (a^2 D).
template <class S>
Result<Polyline<S>> lemniscate(S lap_length, int laps = 1, const ShapeOptions<S>& opt = {}) {
  return detail::to_polyline(detail::lemniscate_gen(lap_length, laps, opt), opt);
}
/// lemniscate() built in place into `out` (no heap with a StaticPolyline).
template <class S, class St>
BuildStatus lemniscate(BasicPolyline<S, St>& out, S lap_length, int laps = 1, const ShapeOptions<S>& opt = {}) {
  return out.generate(detail::lemniscate_gen(lap_length, laps, opt), detail::path_options(opt));
}

namespace detail {
template <class S>
inline auto sine_gen(S amplitude, S wavelength, S x_length, const ShapeOptions<S>& opt) {
  return [=](auto& sink) {
    if (!(is_finite(amplitude) && is_finite(wavelength) && wavelength > S(0) && is_finite(x_length) &&
          x_length > S(0)) ||
        !valid_spacing(opt.spacing)) {
      return BuildStatus{Status::invalid_params, "sine: wavelength, length and spacing must be positive and finite"};
    }
    using T = shape_math_t<S>;
    const double A = static_cast<double>(amplitude);
    const double k = 2.0 * 3.14159265358979323846 / static_cast<double>(wavelength);
    auto eval = [A_ = static_cast<T>(A), k_ = static_cast<T>(k)](T x, PathSample<T>* out) {
      const T y1 = A_ * k_ * std::cos(k_ * x);
      const T g = T(1) + y1 * y1;
      if (out != nullptr) {
        const T y2 = -A_ * k_ * k_ * std::sin(k_ * x);
        const T y3 = -A_ * k_ * k_ * k_ * std::cos(k_ * x);
        out->x = x;
        out->y = A_ * std::sin(k_ * x);
        out->theta = std::atan2(y1, T(1));
        out->kappa = y2 / std::pow(g, T(1.5));
        out->dkappa = (y3 * g - T(3) * y1 * y2 * y2) / (g * g * g);
      }
      return std::sqrt(g);  // ds/dx
    };
    const double approx = static_cast<double>(x_length) * std::sqrt(1.0 + 0.5 * A * A * k * k);
    if (!sample_count_ok(approx, static_cast<double>(opt.spacing))) {
      return BuildStatus{Status::invalid_params, "sine: more than 2e6 samples (length / spacing)"};
    }
    sample_parametric<S, T>(eval, T(0), static_cast<T>(x_length), static_cast<double>(opt.spacing), approx,
                         [&](const PathSample<S>& q) { return sink(place(q, opt.origin)); });
    return BuildStatus{};
  };
}
}  // namespace detail

/// A sine wave y = amplitude sin(2 pi x / wavelength) for x in [0, x_length]
/// [m]. Closed forms: kappa = y'' / (1 + y'^2)^(3/2) and
/// dkappa/ds = (y''' (1 + y'^2) - 3 y' y''^2) / (1 + y'^2)^3.
template <class S>
Result<Polyline<S>> sine(S amplitude, S wavelength, S x_length, const ShapeOptions<S>& opt = {}) {
  return detail::to_polyline(detail::sine_gen(amplitude, wavelength, x_length, opt), opt);
}
/// sine() built in place into `out` (no heap with a StaticPolyline).
template <class S, class St>
BuildStatus sine(BasicPolyline<S, St>& out, S amplitude, S wavelength, S x_length, const ShapeOptions<S>& opt = {}) {
  return out.generate(detail::sine_gen(amplitude, wavelength, x_length, opt), detail::path_options(opt));
}

}  // namespace shapes
}  // namespace pathctl
