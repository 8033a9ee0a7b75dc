// SPDX-License-Identifier: MIT
// pathctl - offline identification of the ICR parameters (x_icr, y_icr_l,
// y_icr_r, alpha_l, alpha_r) of a skid-steered vehicle from a logged drive
// (thesis section 4.9 did this with evolutionary algorithms in external
// tools).
//
// The log holds, at every sample, the time, the two tread speeds and a
// measured pose. The fit finds the parameters that make the ICR model
// (eq. 4.3 for the body twist, eq. 4.8 for the pose) integrate the logged
// tread speeds into the measured trajectory:
//  * the log is cut into windows of `window` seconds (integration drift
//    stays small in a window); each window starts at its first measured pose
//    and every later sample contributes the residual (dX, dY, heading_weight
//    dtheta) between the integrated and the measured pose; between two
//    samples the tread speeds are the mean of the two readings (encoders
//    are sampled at the ends of the interval);
//  * bounds by reparametrisation: x_icr = x_max tanh(u0), y_l = exp(u1),
//    y_r = -exp(u2), alpha = alpha_max / (1 + exp(-u)), so alpha in
//    (0, alpha_max], y_l > 0 > y_r and |x_icr| < x_max always hold;
//  * Levenberg-Marquardt (Eigen's unsupported LevenbergMarquardt module) on
//    the unconstrained u, with the exact Jacobian from forward automatic
//    differentiation of the same integration (detail::Jet);
//  * robust loss: Huber, by iteratively reweighted least squares (a few
//    rounds; the Huber threshold is 1.345 x the robust scale of the
//    residuals, 1.4826 x their median absolute value), so pose jumps and
//    outliers are down-weighted instead of pulling the fit;
//  * start: a linear least-squares fit of eq. 4.3 to the body twist
//    differentiated from the measured poses (eq. 4.3 is linear in
//    alpha_r / D, alpha_l / D, alpha_r y_l / D, alpha_l y_r / D with
//    D = y_l - y_r); when that is not a valid vehicle the `initial`
//    parameters are used;
//  * uncertainty: the covariance of the parameters, cluster-robust over the
//    windows (samples of one window share its start-pose error, so they are
//    not independent): (J'WJ)^-1 (sum_w J_w' W r_w r_w' W J_w) (J'WJ)^-1,
//    mapped from u to the parameters with the reparametrisation's Jacobian.
//    J'WJ is regularised by 1e-12 of its trace, so directions the log does
//    not excite (a straight-line-only drive) show up as huge standard
//    deviations instead of a confident wrong answer; a standard deviation is
//    half the image of u +- sigma_u under the reparametrisation, which stays
//    large for a parameter pinned at a bound; `well_determined` is false
//    when the worst relative standard deviation exceeds 10 %.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <istream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <unsupported/Eigen/LevenbergMarquardt>

#include "pathctl/core/angles.hpp"
#include "pathctl/core/scalar.hpp"
#include "pathctl/core/status.hpp"
#include "pathctl/core/types.hpp"
#include "pathctl/detail/icr_kinematics.hpp"
#include "pathctl/detail/jet.hpp"
#include "pathctl/model/skid_steer.hpp"

namespace pathctl {

/// One sample of a calibration log.
template <class S>
struct IcrLogSample {
  S t{0};          ///< time [s], strictly increasing
  S v_left{0};     ///< left tread speed [m/s] (encoders; commanded if nothing else)
  S v_right{0};    ///< right tread speed [m/s]
  Pose2<S> pose{}; ///< measured pose [m, m, rad] (external reference: motion capture, RTK GNSS, ...)
};

/// Options of fit_icr.
template <class S>
struct IcrFitOptions {
  S window{S(2.0)};            ///< window length [s]
  S stride{S(1.0)};            ///< time between window starts [s] (< window: overlapping)
  S min_motion{S(0.3)};        ///< windows shorter than this path [m] and turn [rad] are skipped
  S max_gap{S(0.5)};           ///< a time step longer than this [s] ends a window
  S heading_weight{S(1.0)};    ///< metres per radian of heading residual [m/rad]
  S x_icr_bound{S(1.0)};       ///< |x_icr| < this [m]
  S alpha_max{S(1.5)};         ///< alpha in (0, alpha_max]
  int robust_rounds{3};        ///< IRLS rounds (0: plain least squares)
  int max_evaluations{400};    ///< LM function evaluations per round
  IcrParams<S> initial{S(0), S(0.3), S(-0.3), S(1), S(1)};  ///< start when the linear fit fails (or is off)
  bool linear_start{true};     ///< start from the linear least-squares fit of eq. 4.3

  /// Validate; the message names the offending field (Status::ok when valid).
  Error check() const {
    if (!(all_finite(window, stride, min_motion, max_gap, heading_weight, x_icr_bound, alpha_max) && window > S(0) &&
          stride > S(0) && min_motion >= S(0) && max_gap > S(0) && heading_weight >= S(0) && x_icr_bound > S(0) &&
          alpha_max > S(0))) {
      return make_error(Status::invalid_params, "IcrFitOptions: sizes must be finite and positive");
    }
    if (robust_rounds < 0 || max_evaluations < 10) {
      return make_error(Status::invalid_params, "IcrFitOptions: robust_rounds >= 0, max_evaluations >= 10");
    }
    if (!(initial.y_icr_l > S(0) && initial.y_icr_r < S(0) && initial.alpha_l > S(0) && initial.alpha_r > S(0) &&
          initial.alpha_l <= alpha_max && initial.alpha_r <= alpha_max && std::abs(initial.x_icr) < x_icr_bound)) {
      return make_error(Status::invalid_params, "IcrFitOptions: initial parameters outside the bounds");
    }
    return Error{Status::ok, {}};
  }
};

/// Result of fit_icr.
template <class S>
struct IcrFitResult {
  IcrParams<S> params{};              ///< fitted (x_icr, y_icr_l, y_icr_r, alpha_l, alpha_r)
  std::array<S, 5> sigma{};           ///< standard deviations, same order [m, m, m, -, -]
  Eigen::Matrix<S, 5, 5> covariance = Eigen::Matrix<S, 5, 5>::Zero();  ///< same order
  S rms_position{0};                  ///< RMS position residual of the fitted model [m]
  S rms_heading{0};                   ///< RMS heading residual [rad]
  S rms_position_initial{0};          ///< the same with the start parameters [m]
  int windows{0};                     ///< windows used
  int windows_skipped{0};             ///< windows without enough motion
  int samples{0};                     ///< residual samples used
  int evaluations{0};                 ///< LM function evaluations, all rounds
  S downweighted{0};                  ///< fraction of samples the robust loss down-weighted
  bool linear_start{false};           ///< the start came from the linear fit
  bool well_determined{false};        ///< every relative sigma <= 10 % (|x_icr|: sigma <= 0.05 m)
  bool at_bound{false};               ///< a parameter ended at its bound (its sigma is then infinite)
  /// Curvature bounds of the fitted model, eqs. 4.23 and 4.25 [1/m], with
  /// standard deviations propagated from the covariance.
  S c_max{0};        ///< upper bound of the fitted curvature range [1/m]
  S c_min{0};        ///< lower bound of the fitted curvature range [1/m]
  S sigma_c_max{0};  ///< standard deviation of c_max [1/m]
  S sigma_c_min{0};  ///< standard deviation of c_min [1/m]
};

namespace detail_icr {

template <class T, class S>
inline T logistic(const T& u, S scale) {
  using std::exp;
  return T(scale) / (T(S(1)) + exp(-u));
}

// Parameters from the unconstrained vector u.
template <class T, class S>
inline std::array<T, 5> from_u(const std::array<T, 5>& u, const IcrFitOptions<S>& o) {
  using std::exp;
  using std::tanh;
  return {T(o.x_icr_bound) * tanh(u[0]), exp(u[1]), -exp(u[2]), logistic(u[3], o.alpha_max),
          logistic(u[4], o.alpha_max)};
}

template <class S>
inline std::array<S, 5> to_u(const IcrParams<S>& p, const IcrFitOptions<S>& o) {
  auto logit = [&](S a) {
    const S f = clamp(a / o.alpha_max, S(1e-6), S(1) - S(1e-6));
    return std::log(f / (S(1) - f));
  };
  const S xr = clamp(p.x_icr / o.x_icr_bound, S(-0.999999), S(0.999999));
  return {std::atanh(xr), std::log(p.y_icr_l), std::log(-p.y_icr_r), logit(p.alpha_l), logit(p.alpha_r)};
}

struct Window {
  std::size_t begin, end;  // samples [begin, end), begin = start pose
};

// Eq. 4.3 linear in (a, b, c, d): w = a V_r - b V_l, v_x = c V_r + d V_l.
template <class S>
bool linear_start(const std::vector<IcrLogSample<S>>& log, IcrParams<S>& out) {
  Eigen::Matrix<double, 2, 2> Aw = Eigen::Matrix<double, 2, 2>::Zero(), Av = Aw;
  Eigen::Vector2d bw = Eigen::Vector2d::Zero(), bv = bw;
  double vy_w = 0, w_w = 0;
  const std::size_t h = 5;  // differentiation stride [samples]
  std::size_t used = 0;
  for (std::size_t i = 0; i + h < log.size(); i += 1) {
    const auto& a = log[i];
    const auto& b = log[i + h];
    const double dt = double(b.t - a.t);
    if (!(dt > 0) || dt > 1.0) continue;
    const double th = double(a.pose.theta) + 0.5 * double(angle_diff(b.pose.theta, a.pose.theta));
    const double dx = double(b.pose.x - a.pose.x), dy = double(b.pose.y - a.pose.y);
    const double vx = (std::cos(th) * dx + std::sin(th) * dy) / dt;
    const double vy = (-std::sin(th) * dx + std::cos(th) * dy) / dt;
    const double w = double(angle_diff(b.pose.theta, a.pose.theta)) / dt;
    // Mean tread speeds over the stride.
    double vl = 0, vr = 0;
    for (std::size_t k = i; k < i + h; ++k) {
      vl += double(log[k].v_left) / double(h);
      vr += double(log[k].v_right) / double(h);
    }
    const Eigen::Vector2d x_w(vr, -vl), x_v(vr, vl);
    Aw += x_w * x_w.transpose();
    bw += x_w * w;
    Av += x_v * x_v.transpose();
    bv += x_v * vx;
    vy_w += vy * w;
    w_w += w * w;
    ++used;
  }
  if (used < 20) return false;
  const Eigen::Vector2d ab = Aw.colPivHouseholderQr().solve(bw);
  const Eigen::Vector2d cd = Av.colPivHouseholderQr().solve(bv);
  const double a = ab(0), b = ab(1), c = cd(0), d = cd(1);
  if (!(a > 1e-6 && b > 1e-6)) return false;
  const double yl = c / a, yr = -d / b;
  const double D = yl - yr;
  IcrParams<S> p{S(w_w > 0 ? -vy_w / w_w : 0.0), S(yl), S(yr), S(b * D), S(a * D)};
  if (!(p.y_icr_l > S(0.01) && p.y_icr_r < S(-0.01) && p.alpha_l > S(0.05) && p.alpha_r > S(0.05) &&
        all_finite(p.x_icr, p.y_icr_l, p.y_icr_r, p.alpha_l, p.alpha_r))) {
    return false;
  }
  out = p;
  return true;
}

// The least-squares problem over the windows, for Eigen's LM.
template <class S>
struct Problem : Eigen::DenseFunctor<S> {
  using Base = Eigen::DenseFunctor<S>;
  using typename Base::InputType;
  using typename Base::JacobianType;
  using typename Base::ValueType;

  const std::vector<IcrLogSample<S>>* log;
  const std::vector<Window>* windows;
  const IcrFitOptions<S>* opt;
  const std::vector<S>* weight;  // per residual sample (sqrt applied here)

  Problem(const std::vector<IcrLogSample<S>>& l, const std::vector<Window>& w, const IcrFitOptions<S>& o,
          const std::vector<S>& wt, int residuals)
      : Base(5, residuals), log(&l), windows(&w), opt(&o), weight(&wt) {}

  // Residuals (and, with J, the Jacobian) at u.
  template <class T>
  void eval(const std::array<T, 5>& u, T* out) const {
    const std::array<T, 5> q = from_u<T, S>(u, *opt);
    std::size_t r = 0, k = 0;
    for (const auto& w : *windows) {
      const auto& s0 = (*log)[w.begin];
      T X(s0.pose.x), Y(s0.pose.y), th(s0.pose.theta);
      for (std::size_t i = w.begin + 1; i < w.end; ++i, ++k) {
        const auto& a = (*log)[i - 1];
        const auto& b = (*log)[i];
        const std::array<T, 3> n =
            detail::icr_step<T, S>(X, Y, th, q[0], q[1], q[2], q[3], q[4], (a.v_left + b.v_left) / S(2),
                                   (a.v_right + b.v_right) / S(2), b.t - a.t);
        X = n[0];
        Y = n[1];
        th = n[2];
        const S sw = std::sqrt((*weight)[k]);
        out[r++] = (X - T(b.pose.x)) * T(sw);
        out[r++] = (Y - T(b.pose.y)) * T(sw);
        // Heading residual wrapped by the measured value's nearest turn.
        const S turn = S(2) * pi<S>() * std::round((detail::value_of(th) - b.pose.theta) / (S(2) * pi<S>()));
        out[r++] = (th - T(b.pose.theta + turn)) * T(opt->heading_weight * sw);
      }
    }
  }

  int operator()(const InputType& x, ValueType& fvec) const {
    std::array<S, 5> u{};
    for (int i = 0; i < 5; ++i) u[static_cast<std::size_t>(i)] = x(i);
    eval<S>(u, fvec.data());
    return fvec.allFinite() ? 0 : -1;
  }

  int df(const InputType& x, JacobianType& fjac) const {
    using J = detail::Jet<S, 5>;
    std::array<J, 5> u;
    for (std::size_t i = 0; i < 5; ++i) u[i] = J::variable(x(static_cast<Eigen::Index>(i)), i);
    std::vector<J> res(static_cast<std::size_t>(this->values()));
    eval<J>(u, res.data());
    for (Eigen::Index r = 0; r < fjac.rows(); ++r) {
      for (Eigen::Index c = 0; c < 5; ++c) fjac(r, c) = res[static_cast<std::size_t>(r)].d[static_cast<std::size_t>(c)];
    }
    return fjac.allFinite() ? 0 : -1;
  }
};

}  // namespace detail_icr

/// Check a log: at least 10 samples, finite values, strictly increasing time.
template <class S>
Error check_icr_log(const std::vector<IcrLogSample<S>>& log) {
  if (log.empty()) return make_error(Status::invalid_input, "ICR log: no samples");
  if (log.size() < 10) {
    return make_error(Status::invalid_input,
                      "ICR log: " + std::to_string(log.size()) + " sample(s); at least 10 are needed");
  }
  for (std::size_t i = 0; i < log.size(); ++i) {
    const auto& s = log[i];
    if (!all_finite(s.t, s.v_left, s.v_right) || !s.pose.is_finite()) {
      return make_error(Status::invalid_input, "ICR log: sample " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && !(s.t > log[i - 1].t)) {
      return make_error(Status::invalid_input,
                        "ICR log: time does not increase at sample " + std::to_string(i) + " (t = " +
                            std::to_string(double(s.t)) + " s after " + std::to_string(double(log[i - 1].t)) + " s)");
    }
  }
  return Error{Status::ok, {}};
}

/// Fit the ICR parameters to a log (see the file comment). Errors with a
/// message: invalid_input (bad log), invalid_params (options), not_found
/// (no window with enough motion), numerical_error (the fit diverged).
template <class S>
Result<IcrFitResult<S>> fit_icr(const std::vector<IcrLogSample<S>>& log, const IcrFitOptions<S>& opt = {}) {
  using detail_icr::Window;
  if (Error e = opt.check(); e.code != Status::ok) return e;
  if (Error e = check_icr_log(log); e.code != Status::ok) return e;
  IcrFitResult<S> res;
  // Windows.
  std::vector<Window> windows;
  std::size_t i0 = 0;
  while (i0 + 2 < log.size()) {
    std::size_t i1 = i0 + 1;
    S path = S(0), turn = S(0);
    while (i1 < log.size() && log[i1].t - log[i0].t <= opt.window && log[i1].t - log[i1 - 1].t <= opt.max_gap) {
      path += distance(log[i1].pose.position(), log[i1 - 1].pose.position());
      turn += std::abs(angle_diff(log[i1].pose.theta, log[i1 - 1].pose.theta));
      ++i1;
    }
    if (i1 - i0 >= 3 && (path >= opt.min_motion || turn >= opt.min_motion)) {
      windows.push_back({i0, i1});
    } else {
      ++res.windows_skipped;
    }
    // Next start: `stride` later (at least one sample on).
    std::size_t n = i0 + 1;
    while (n < log.size() && log[n].t - log[i0].t < opt.stride) ++n;
    i0 = n;
  }
  if (windows.empty()) {
    return make_error(Status::not_found, "fit_icr: no window of the log has enough motion (" +
                                             std::to_string(res.windows_skipped) + " skipped)");
  }
  std::size_t samples = 0;
  for (const auto& w : windows) samples += w.end - w.begin - 1;
  res.windows = static_cast<int>(windows.size());
  res.samples = static_cast<int>(samples);
  const int m = static_cast<int>(3 * samples);

  IcrParams<S> start = opt.initial;
  res.linear_start = opt.linear_start && detail_icr::linear_start(log, start);
  if (!res.linear_start) start = opt.initial;
  // Keep the start inside the bounds.
  start.alpha_l = std::min(start.alpha_l, opt.alpha_max * S(0.999));
  start.alpha_r = std::min(start.alpha_r, opt.alpha_max * S(0.999));
  start.x_icr = clamp(start.x_icr, -opt.x_icr_bound * S(0.99), opt.x_icr_bound * S(0.99));

  std::vector<S> weight(samples, S(1));
  detail_icr::Problem<S> prob(log, windows, opt, weight, m);
  Eigen::Matrix<S, Eigen::Dynamic, 1> u(5);
  {
    const auto u0 = detail_icr::to_u(start, opt);
    for (int i = 0; i < 5; ++i) u(i) = u0[static_cast<std::size_t>(i)];
  }
  Eigen::Matrix<S, Eigen::Dynamic, 1> r(m);
  auto residual_stats = [&](const Eigen::Matrix<S, Eigen::Dynamic, 1>& uu, S& rms_pos, S& rms_head) {
    std::vector<S> ones(samples, S(1));
    detail_icr::Problem<S> plain(log, windows, opt, ones, m);
    plain(uu, r);
    double sp = 0, sh = 0;
    for (std::size_t k = 0; k < samples; ++k) {
      sp += double(sq(r(Eigen::Index(3 * k))) + sq(r(Eigen::Index(3 * k + 1))));
      const double hw = opt.heading_weight > S(0) ? double(opt.heading_weight) : 1.0;
      sh += double(sq(r(Eigen::Index(3 * k + 2)))) / (hw * hw);
    }
    rms_pos = S(std::sqrt(sp / double(samples)));
    rms_head = opt.heading_weight > S(0) ? S(std::sqrt(sh / double(samples))) : S(0);
  };
  {
    S h = 0;
    residual_stats(u, res.rms_position_initial, h);
  }
  for (int round = 0; round <= opt.robust_rounds; ++round) {
    Eigen::LevenbergMarquardt<detail_icr::Problem<S>> lm(prob);
    lm.setMaxfev(opt.max_evaluations);
    lm.setXtol(S(1e-10));
    lm.setFtol(S(1e-10));
    lm.minimize(u);
    res.evaluations += static_cast<int>(lm.nfev());
    if (!u.allFinite()) return make_error(Status::numerical_error, "fit_icr: the fit diverged");
    if (round == opt.robust_rounds) break;
    // Huber weights from the unweighted residual norm per sample.
    std::vector<S> ones(samples, S(1));
    detail_icr::Problem<S> plain(log, windows, opt, ones, m);
    plain(u, r);
    std::vector<S> norms(samples);
    for (std::size_t k = 0; k < samples; ++k) {
      norms[k] = std::sqrt(sq(r(Eigen::Index(3 * k))) + sq(r(Eigen::Index(3 * k + 1))) + sq(r(Eigen::Index(3 * k + 2))));
    }
    std::vector<S> sorted = norms;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(samples / 2), sorted.end());
    const S scale = std::max(S(1.4826) * sorted[samples / 2], S(1e-6));
    const S delta = S(1.345) * scale;
    std::size_t down = 0;
    for (std::size_t k = 0; k < samples; ++k) {
      weight[k] = norms[k] <= delta ? S(1) : delta / norms[k];
      down += norms[k] > delta ? 1 : 0;
    }
    res.downweighted = S(down) / S(samples);
  }

  // Parameters and their covariance.
  std::array<S, 5> uu{};
  for (int i = 0; i < 5; ++i) uu[static_cast<std::size_t>(i)] = u(i);
  std::array<S, 5> q = detail_icr::from_u<S, S>(uu, opt);
  // The reparametrisation keeps the bounds in exact arithmetic; exp and the
  // logistic can still round to 0 (or alpha_max) far out. Keep the result a
  // valid vehicle: y_icr_l >= 1 mm, y_icr_r <= -1 mm, alpha >= 1e-3 alpha_max.
  q[1] = std::max(q[1], S(1e-3));
  q[2] = std::min(q[2], S(-1e-3));
  q[3] = clamp(q[3], S(1e-3) * opt.alpha_max, opt.alpha_max);
  q[4] = clamp(q[4], S(1e-3) * opt.alpha_max, opt.alpha_max);
  q[0] = clamp(q[0], -opt.x_icr_bound, opt.x_icr_bound);
  res.params = {q[0], q[1], q[2], q[3], q[4]};
  residual_stats(u, res.rms_position, res.rms_heading);
  {
    Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> J(m, 5);
    prob.df(u, J);
    prob(u, r);
    Eigen::Matrix<S, 5, 5> H = J.transpose() * J;
    const S tr = H.trace();
    H += Eigen::Matrix<S, 5, 5>::Identity() * (tr * S(1e-12) + std::numeric_limits<S>::min());
    const Eigen::Matrix<S, 5, 5> Hinv = H.inverse();
    Eigen::Matrix<S, 5, 5> meat = Eigen::Matrix<S, 5, 5>::Zero();
    std::size_t row = 0;
    for (const auto& w : windows) {
      const auto n = static_cast<Eigen::Index>(3 * (w.end - w.begin - 1));
      const Eigen::Matrix<S, 5, 1> g = J.middleRows(static_cast<Eigen::Index>(row), n).transpose() *
                                       r.segment(static_cast<Eigen::Index>(row), n);
      meat += g * g.transpose();
      row += static_cast<std::size_t>(n);
    }
    const Eigen::Matrix<S, 5, 5> cov_u = Hinv * meat * Hinv;
    const S s2 = r.squaredNorm() / S(std::max(1, m - 5));
    // d params / d u (diagonal).
    Eigen::Matrix<S, 5, 5> G = Eigen::Matrix<S, 5, 5>::Zero();
    G(0, 0) = opt.x_icr_bound * (S(1) - sq(std::tanh(uu[0])));
    G(1, 1) = q[1];
    G(2, 2) = q[2];
    G(3, 3) = q[3] * (S(1) - q[3] / opt.alpha_max);
    G(4, 4) = q[4] * (S(1) - q[4] / opt.alpha_max);
    res.covariance = G * cov_u * G.transpose();
    // Standard deviations: half the image of [u - s_u, u + s_u] under the
    // reparametrisation. Unlike the linearised G s_u this stays large for a
    // parameter pinned at a bound (where G vanishes) that the log does not
    // determine.
    for (int i = 0; i < 5; ++i) {
      // The sandwich vanishes with its gradient in a direction the log does
      // not excite; the classic s^2 (J'WJ)^-1 is the floor there.
      const S su = std::sqrt(std::max({cov_u(i, i), s2 * Hinv(i, i), S(0)}));
      std::array<S, 5> lo = uu, hi = uu;
      lo[static_cast<std::size_t>(i)] -= su;
      hi[static_cast<std::size_t>(i)] += su;
      const auto a = detail_icr::from_u<S, S>(lo, opt), b = detail_icr::from_u<S, S>(hi, opt);
      S s = std::abs(b[static_cast<std::size_t>(i)] - a[static_cast<std::size_t>(i)]) / S(2);
      if (!is_finite(s)) s = std::numeric_limits<S>::infinity();
      res.sigma[static_cast<std::size_t>(i)] = s;
    }
    // A parameter pinned at a bound is not determined by the log.
    const bool pinned[5] = {std::abs(q[0]) > S(0.99) * opt.x_icr_bound, q[1] <= S(1e-3), q[2] >= S(-1e-3),
                            q[3] > S(0.99) * opt.alpha_max || q[3] < S(0.01) * opt.alpha_max,
                            q[4] > S(0.99) * opt.alpha_max || q[4] < S(0.01) * opt.alpha_max};
    for (int i = 0; i < 5; ++i) {
      if (pinned[i]) {
        res.sigma[static_cast<std::size_t>(i)] = std::numeric_limits<S>::infinity();
        res.at_bound = true;
      }
    }
  }
  const auto& s = res.sigma;
  res.well_determined = s[0] <= S(0.05) && s[1] <= S(0.1) * std::abs(q[1]) && s[2] <= S(0.1) * std::abs(q[2]) &&
                        s[3] <= S(0.1) * q[3] && s[4] <= S(0.1) * q[4];
  // Curvature bounds (eqs. 4.23, 4.25) and their deviations (delta method).
  {
    const S xi = res.params.x_icr, yl = res.params.y_icr_l, yr = res.params.y_icr_r;
    const S nl = std::hypot(yl, xi), nr = std::hypot(yr, xi);
    res.c_max = S(1) / nl;
    res.c_min = -S(1) / nr;
    Eigen::Matrix<S, 5, 1> gmax = Eigen::Matrix<S, 5, 1>::Zero(), gmin = gmax;
    gmax(0) = -xi / (nl * nl * nl);
    gmax(1) = -yl / (nl * nl * nl);
    gmin(0) = xi / (nr * nr * nr);
    gmin(2) = yr / (nr * nr * nr);
    res.sigma_c_max = std::sqrt(std::max(S(gmax.transpose() * res.covariance * gmax), S(0)));
    res.sigma_c_min = std::sqrt(std::max(S(gmin.transpose() * res.covariance * gmin), S(0)));
  }
  return res;
}

/// Read a calibration log from CSV. The first line is a header naming the
/// columns; these are required (any order, other columns ignored):
///   t [s], v_left [m/s], v_right [m/s], x [m], y [m], theta [rad].
/// Lines starting with '#' and empty lines are skipped. Errors name the line
/// and column: missing columns, a non-numeric or non-finite value, a missing
/// value, time not strictly increasing; an empty file; no data rows.
template <class S>
Result<std::vector<IcrLogSample<S>>> read_icr_log_csv(std::istream& in) {
  const char* names[6] = {"t", "v_left", "v_right", "x", "y", "theta"};
  auto split = [](const std::string& line) {
    std::vector<std::string> f;
    std::string cur;
    for (char c : line) {
      if (c == ',') {
        f.push_back(cur);
        cur.clear();
      } else if (c != '\r') {
        cur += c;
      }
    }
    f.push_back(cur);
    for (auto& s : f) {
      const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
      s = a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
    }
    return f;
  };
  std::string line;
  std::size_t lineno = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string::npos) continue;
    header = split(line);
    break;
  }
  if (header.empty()) return make_error(Status::invalid_input, "CSV log: the file is empty (no header line)");
  int col[6];
  std::string missing;
  for (int k = 0; k < 6; ++k) {
    col[k] = -1;
    for (std::size_t j = 0; j < header.size(); ++j) {
      if (header[j] == names[k]) col[k] = static_cast<int>(j);
    }
    if (col[k] < 0) missing += std::string(missing.empty() ? "" : ", ") + names[k];
  }
  if (!missing.empty()) {
    return make_error(Status::invalid_input, "CSV log: missing column(s) " + missing +
                                                 " in the header (line " + std::to_string(lineno) +
                                                 "); required: t, v_left, v_right, x, y, theta");
  }
  std::vector<IcrLogSample<S>> out;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto f = split(line);
    double v[6];
    for (int k = 0; k < 6; ++k) {
      const auto j = static_cast<std::size_t>(col[k]);
      if (j >= f.size() || f[j].empty()) {
        return make_error(Status::invalid_input, "CSV log: line " + std::to_string(lineno) + ": no value for column " +
                                                     names[k]);
      }
      std::istringstream ss(f[j]);
      ss.imbue(std::locale::classic());
      double d = 0;
      ss >> d;
      if (ss.fail() || !ss.eof() || !std::isfinite(d)) {
        return make_error(Status::invalid_input, "CSV log: line " + std::to_string(lineno) + ", column " + names[k] +
                                                     ": '" + f[j] + "' is not a finite number");
      }
      v[k] = d;
    }
    if (!out.empty() && !(S(v[0]) > out.back().t)) {
      return make_error(Status::invalid_input, "CSV log: line " + std::to_string(lineno) +
                                                   ": time does not increase (" + f[static_cast<std::size_t>(col[0])] +
                                                   " s after " + std::to_string(double(out.back().t)) + " s)");
    }
    out.push_back({S(v[0]), S(v[1]), S(v[2]), {S(v[3]), S(v[4]), S(v[5])}});
  }
  if (out.empty()) return make_error(Status::invalid_input, "CSV log: a header but no data rows");
  return out;
}

}  // namespace pathctl
