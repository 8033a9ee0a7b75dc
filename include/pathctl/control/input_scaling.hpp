// SPDX-License-Identifier: MIT
// pathctl - InputScaling: path following in chained form (De Luca, Oriolo
// and Samson 1998; thesis section 6.4.1, eqs. 6.1-6.17) for Unicycle,
// Bicycle (Ackermann) and BiSteer.
//
// Path coordinates: s (arc length of the projection), d (signed distance,
// positive left), theta_e = theta - theta_path, c = c(s), c' = dc/ds.
//
// Unicycle (eqs. 6.2-6.9). Chained coordinates (eq. 6.4)
//   x1 = s, x2 = (1 - d c) tan theta_e, x3 = d,
// input transform (eq. 6.5)
//   v = (1 - d c) / cos theta_e u1,
//   w = u2 cos^2 theta_e / (1 - d c) + u1 (c (1 + sin^2 theta_e) + d c' sin theta_e cos theta_e / (1 - d c)),
// and the input-scaling law u1 = s' (desired path speed),
//   u2 = -k1 |u1| x3 - k2 u1 x2 ... written as in eq. 6.9 with |u1| on the
// x2 term (De Luca et al.) so that u1 < 0 is stable too:
//   u2 = -k1 u1 x3 - k2 |u1| x2,
// giving x3'' + k2 x3' + k1 x3 = 0 in x1: k1 = k^2, k2 = 2 k (double pole).
//
// Ackermann / BiSteer (eqs. 6.13-6.17) with K = 1 (Ackermann) or 2
// (bi-steer: tan phi / L becomes 2 tan phi / L, eq. 6.11):
//   x2 = -c' d tan theta_e - c (1 - d c) (1 + sin^2 theta_e) / cos^2 theta_e
//        + (1 - d c)^2 K tan phi / (L cos^3 theta_e),
//   x3 = (1 - d c) tan theta_e,  x4 = d,
//   v = (1 - d c) / cos theta_e u1,  phi' = alpha2 (u2 - alpha1 u1)      (eq. 6.15)
//   alpha1 = dx2/ds + dx2/dd (1 - d c) tan theta_e
//            + dx2/dtheta_e (K tan phi (1 - d c) / (L cos theta_e) - c),
//   alpha2 = L cos^3 theta_e cos^2 phi / (K (1 - d c)^2)                   (eq. 6.16)
//   u2 = -k1 |u1| x4 - k2 u1 x3 - k3 |u1| x2,  k1 = k^3, k2 = 3 k^2, k3 = 3 k  (eq. 6.17)
// alpha1 and alpha2 are derived again from eq. 6.14 (the original code
// marked its version wrong): alpha1 u1 is the part of x2' that does not
// depend on phi', with s' = u1, d' = u1 (1 - d c) tan theta_e and
// theta_e' = u1 (K tan phi (1 - d c) / (L cos theta_e) - c); the partial
// derivatives of x2 are taken by forward automatic differentiation of x2
// itself, with c(s) and c'(s) carried as functions of s (c'' by a central
// difference of the path's c'). The tests check eq. 6.3 by differencing the
// chained coordinates along closed-loop trajectories.
//
// The command is the steering rate phi' (eq. 6.12); the controller state
// integrates it to the steering angle the Bicycle/BiSteer command carries,
// starting from the measured angle. Reverse sub-paths need no special case:
// with the path tangent as reference, theta_e ~ pi gives v < 0 for u1 > 0
// and the law with |u1| is stable for the real vehicle.
//
// Where the chained form is defined. The transformation eqs. 6.4 / 6.14 is
// singular exactly on: 1 - d c = 0 (the robot at the centre of curvature),
// cos theta_e = 0 (perpendicular to the path) and cos phi = 0 (steering at
// +-pi/2, outside every valid model: max_steer < pi/2). Only the last can
// occur with a valid model and a measured steering beyond pi/2; it returns
// Status::singular with the safe command. The first two are left by a
// recovery manoeuvre instead of a stop (Status::fallback while it runs):
//  - heading: when the heading error against the driving direction of the
//    path, |theta_d| (theta_d = theta_e, or theta_e - pi on a reverse
//    path), exceeds Params::turn_heading (default 1.2 rad, 69 deg; the
//    chart ends at pi/2), the robot turns toward the driving direction
//    first (a unicycle turns in place; a car drives at Params::turn_speed
//    on full lock towards it) until |theta_d| < turn_heading - 0.2. So a
//    car that starts facing against a forward path turns around and then
//    drives forward, instead of following the path backwards;
//  - centre of curvature: while 1 - d c < 0.1 (within 10 % of the radius
//    of curvature of the centre, or beyond it), the robot heads for its
//    projection on the path (unicycle: turn, then drive; car: drive on
//    the steering that points at it) until 1 - d c > 0.2.
// The steering angle itself is never treated as singular inside the
// model's range.
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "pathctl/core/contract.hpp"
#include "pathctl/detail/law_base.hpp"
#include "pathctl/detail/jet.hpp"
#include "pathctl/model/bicycle.hpp"
#include "pathctl/model/unicycle.hpp"
#include "pathctl/path/interface.hpp"
#include "pathctl/path/polyline.hpp"
#include "pathctl/speed/cruise.hpp"

namespace pathctl {

namespace detail {

/// Chained coordinates of the unicycle (eq. 6.4): {x1, x2, x3}.
template <class T>
inline std::array<T, 3> chained_unicycle(const T& s, const T& d, const T& th, const T& c) noexcept {
  using std::tan;
  return {s, (T(1) - d * c) * tan(th), d};
}

/// Unicycle inputs from chained inputs (eq. 6.5): {v, w}.
template <class S>
inline std::array<S, 2> unicycle_inputs(S u1, S u2, S d, S th, S c, S dc) noexcept {
  const S g = S(1) - d * c, ct = std::cos(th), st = std::sin(th);
  return {g / ct * u1, u2 * ct * ct / g + u1 * (c * (S(1) + st * st) + d * dc * st * ct / g)};
}

/// The trigonometric values of a car step: of th_e and of the steering phi,
/// each evaluated once (the chained coordinates, their jets and the alphas
/// all read them).
template <class S>
struct CarTrig {
  S ct;  ///< cos th_e [-]
  S st;  ///< sin th_e [-]
  S tt;  ///< tan th_e [-]
  S tp;  ///< tan phi [-]
  S cp;  ///< cos phi [-]
  /// The values for th_e [rad], whose cosine cos_th is known, and phi [rad].
  CarTrig(S th, S cos_th, S phi) noexcept
      : ct(cos_th), st(std::sin(th)), tt(std::tan(th)), tp(std::tan(phi)), cp(std::cos(phi)) {}
  /// The values for th_e [rad] and phi [rad].
  CarTrig(S th, S phi) noexcept : CarTrig(th, std::cos(th), phi) {}
};

/// x2 of eq. 6.14 from cos, sin and tan of th_e and tan phi (as T).
template <class T, class S>
inline T chained_car_x2_trig(const T& d, const T& c, const T& dc, const T& ct, const T& st, const T& tt,
                             const T& tp, S L, S K) noexcept {
  const T g = T(S(1)) - d * c;
  return -dc * d * tt - c * g * (T(S(1)) + st * st) / (ct * ct) + g * g * T(K) * tp / (T(L) * ct * ct * ct);
}

/// x2 of eq. 6.14 for curvature factor K (1 Ackermann, 2 bi-steer). c and
/// dc are the curvature and its derivative at s (jets carry d/ds).
template <class T, class S>
inline T chained_car_x2(const T& d, const T& th, const T& phi, const T& c, const T& dc, S L, S K) noexcept {
  using std::cos;
  using std::sin;
  using std::tan;
  return chained_car_x2_trig<T, S>(d, c, dc, cos(th), sin(th), tan(th), tan(phi), L, K);
}

/// alpha1 and alpha2 of eq. 6.16 (derived again from eq. 6.14), from the
/// step's trigonometric values k of th and phi.
template <class S>
inline std::array<S, 2> chained_car_alphas(S d, S th, S c, S dc, S ddc, S L, S K, const CarTrig<S>& k) noexcept {
  // Jet over (s, d, theta_e): c(s) and c'(s) carry their s-derivatives;
  // the jets of cos, sin and tan th_e are made from k's values (what
  // cos(), sin() and tan() of the jet compute).
  using J = Jet<S, 3>;
  const J jd = J::variable(d, 1), jt = J::variable(th, 2);
  const J jc = J::make(c, {dc, S(0), S(0)});
  const J jdc = J::make(dc, {ddc, S(0), S(0)});
  const J x2 = chained_car_x2_trig<J, S>(jd, jc, jdc, chain(jt, k.ct, -k.st), chain(jt, k.st, k.ct),
                                         chain(jt, k.tt, S(1) + k.tt * k.tt), chain(J(S(0)), k.tp, S(1) + k.tp * k.tp),
                                         L, K);
  const S g = S(1) - d * c, ct = k.ct;
  const S alpha1 = x2.d[0] + x2.d[1] * g * k.tt + x2.d[2] * (K * k.tp * g / (L * ct) - c);
  const S cp = k.cp;
  const S alpha2 = L * ct * ct * ct * cp * cp / (K * g * g);
  return {alpha1, alpha2};
}

/// alpha1 and alpha2 of eq. 6.16 for th_e [rad] and phi [rad].
template <class S>
inline std::array<S, 2> chained_car_alphas(S d, S th, S phi, S c, S dc, S ddc, S L, S K) noexcept {
  return chained_car_alphas(d, th, c, dc, ddc, L, K, CarTrig<S>(th, phi));
}

}  // namespace detail

/// Parameters, immutable once the object is built (defaults and units per field).
/// (The Params of InputScaling<Model>.)
template <class Model>
struct InputScalingParams {
  /// Scalar type (float or double).
  using S = typename Model::Scalar;
  /// Pole location k [1/m]: gains k1 = k^2, k2 = 2k (unicycle) or
  /// k1 = k^3, k2 = 3 k^2, k3 = 3k (steered models), poles at -k in x1.
  S k{S(3.0)};
  Cruise<S> cruise{};   ///< desired path speed u1, goal approach
  ProjectionParams<S> projection{};  ///< settings of the windowed projection onto the path
  /// |heading error| against the driving direction beyond which the robot
  /// turns toward it before the law takes over [rad], in (0, pi/2).
  S turn_heading{S(1.2)};
  /// Speed of the recovery manoeuvre of steered models [m/s], > 0 (capped
  /// by the model's limit and the cruise speed).
  S turn_speed{S(0.3)};

  /// Field-by-field check: the first field out of its documented range
  /// (static strings: firmware-safe).
  Validation validate() const noexcept {
    return detail::Validator("InputScaling::Params")
        .positive("k", k)
        .sub("cruise", cruise.validate())
        .that(is_finite(turn_heading) && turn_heading > S(0.2) && turn_heading < pi<S>() / S(2), "turn_heading",
              turn_heading, "in (0.2, pi/2)")
        .positive("turn_speed", turn_speed)
        .result();
  }
  /// True when every field is finite and within its documented range (validate().ok()).
  bool valid() const noexcept { return validate().ok(); }
};

/// Input-scaling control of the chained form (thesis eqs. 6.1-6.17): Unicycle, Bicycle and BiSteer.
template <class Model>
class InputScaling : public detail::LawBase<Model, InputScalingParams<Model>> {
  using Base = detail::LawBase<Model, InputScalingParams<Model>>;
  using Base::model_, Base::p_, Base::valid_;

 public:
  using typename Base::S, typename Base::Command;
  /// The parameters (InputScalingParams).
  using Params = InputScalingParams<Model>;
  static constexpr bool steered = std::is_same<Command, SteerCommand<S>>::value;  ///< true for car-like (steered) models
  static_assert(steered || std::is_same<Model, Unicycle<S>>::value,
                "pathctl: InputScaling drives Unicycle<S>, Bicycle<S> and BiSteer<S> models only (the chained form, eqs. 6.1-6.17)");

  /// Output: the native command, plus the steering rate for steered models.
  struct Output : pathctl::Output<Command, S> {
    S steer_rate{0};  ///< commanded steering rate phi' [rad/s] (steered models)
    S u1{0};          ///< chained input u1 = s' [m/s]
    S u2{0};          ///< chained input u2
  };

  /// Caller-owned state of one run; a default-constructed State starts afresh.
  struct State {
    ProjectionHint<S> hint{};  ///< windowed projection hint
    S steer_cmd{0};        ///< integrated steering angle [rad]
    bool started{false};  ///< false until the first step
    bool turning{false};   ///< the heading manoeuvre is running (hysteresis)
    bool centring{false};  ///< the centre-of-curvature manoeuvre is running
    S centring_heading{0}; ///< heading the centring manoeuvre drives along (fixed at its start) [rad]
    TurnCheck<S> turn{};  ///< how far the path was checked for turns tighter than the robot can (car-like models)
  };

  /// A law driving `model` (required: a law without a robot does not
  /// compile) with `params` (default: the documented gains); check valid()
  /// before use.
  explicit InputScaling(Model model, Params params = Params{}) noexcept
      : Base("InputScaling", model, params) {}

  /// One control step: the command for `obs` on `path`, updating `st` (const, noexcept, no allocation).
  template <class Path>
  Output operator()(const Observation<S>& obs, const Path& path, State& st) const noexcept {
    const typename Model::State x = model_.make_state(obs.pose, obs.steering);
    static_assert(detail::PathInterface<Path, S>::ok, "pathctl: see the path-interface error above");
    if (const Status pre = this->checked(obs, path); pre != Status::ok) return detail::safe_output_as<Output>(model_, x, pre);
    // Never keep a non-finite state: reset it and report numerical_error.
    if (!(is_finite(st.steer_cmd))) return detail::reset_state<Output>(model_, x, st);
    const Projection<S> pr = path.project(obs.pose.position(), st.hint, p_.projection);
    Output out;
    detail::fill_errors(out.diag, pr, obs.pose, path.length(), path.direction());
    if (const Status g = detail::goal_status(model_, p_.cruise.goal, out.diag.remaining, path, obs); g != Status::ok) {
      detail::end_of_path(model_, x, out, g, path, p_.cruise.goal);
      return out;
    }
    // A turn ahead tighter than a car-like robot can drive: cut it slowly, or stop before it.
    S to_stop = out.diag.remaining;
    S v_top = model_.max_speed();  // capped while cutting a tight turn
    if (const Status f = detail::turn_limit(model_, path, p_.cruise, out.diag, to_stop, v_top, st.turn); f != Status::ok) {
      detail::stop_at_goal(model_, x, out, f);
      return out;
    }
    // Path coordinates against the path tangent (no flip: see the header).
    const S d = pr.lateral, c = pr.kappa;
    const S th = angle_diff(obs.pose.theta, pr.theta);
    const S g = S(1) - d * c, ct = std::cos(th);
    // The true singular set (cos phi = 0): stop with the errors as diagnostics.
    auto singular = [&] {
      Output o = detail::safe_output_as<Output>(model_, x, Status::singular);
      o.diag = out.diag;
      return o;
    };
    // Outside the chart of the chained form: the recovery manoeuvres.
    const Direction dir = path.direction();
    const S sgn = direction_sign<S>(dir);
    const S th_d = dir == Direction::forward ? th : angle_diff(th, pi<S>());
    const S drive_heading = dir == Direction::forward ? obs.pose.theta : wrap_angle(obs.pose.theta + pi<S>());
    const bool was_centring = st.centring;
    st.centring = g < (st.centring ? S(0.2) : S(0.1));
    if (st.centring && !was_centring) {
      // Towards the projection, fixed for the whole manoeuvre: near the
      // centre of curvature every path point is nearly equidistant and the
      // projection may move from step to step.
      const Vec2<S> to_path = pr.point - obs.pose.position();
      st.centring_heading = to_path.squared_norm() > tiny<S>() ? std::atan2(to_path.y, to_path.x) : drive_heading;
    }
    st.turning = !st.centring && std::abs(th_d) > (st.turning ? p_.turn_heading - S(0.2) : p_.turn_heading);
    if (st.turning || st.centring) return recover(obs, x, st, out, th_d, drive_heading, sgn);
    // u1 = s' from the cruise speed, scaled so that |v| = |g / cos th| u1
    // stays within the model's speed limit (or the tight-turn speed).
    detail::model_capped(p_.cruise.speed, model_.max_speed(), out.diag);
    S u1 = p_.cruise(v_top, to_stop, c);
    u1 = std::min(u1, v_top * std::abs(ct) / std::abs(g));
    if constexpr (!steered) {
      chained_unicycle(out, u1, pr, th);
    } else if (!chained_car(obs, path, st, out, u1, pr, th, ct)) {
      return singular();
    }
    out.status = pr.reacquired ? Status::lost : Status::ok;
    detail::finalize(model_, x, out);
    if (!all_finite(out.steer_rate, out.u1, out.u2)) return detail::safe_output_as<Output>(model_, x, Status::numerical_error);
    return out;
  }

 private:
  // The recovery manoeuvres outside the chart of the chained form (turning
  // towards the path heading, or centring towards the projection): the
  // command towards the target heading, Status::fallback.
  Output recover(const Observation<S>& obs, const typename Model::State& x, State& st, Output& out, S th_d,
                 S drive_heading, S sgn) const noexcept {
    // Target heading in the driving frame: the path's, or the centring one.
    const S target = st.turning ? drive_heading - th_d : st.centring_heading;
    const S e = angle_diff(drive_heading, target);  // > 0: turn right (in the driving frame)
    const S v_turn = std::min(std::min(p_.turn_speed, p_.cruise.speed), model_.max_speed());
    if constexpr (!steered) {
      const S w = clamp(S(-2) * e, -model_.limits().max_omega, model_.limits().max_omega);
      const S v = std::abs(e) < S(0.3) ? sgn * v_turn : S(0);  // turn in place, then drive
      out.command = {v, w};
      out.diag.v = v;
      out.diag.omega = w;
    } else {
      // Steering that turns the driving direction towards the target
      // (driving backwards mirrors it), full lock for large errors.
      // Full lock, but at most a yaw rate of 1.5 rad/s at the manoeuvre
      // speed (a steering near pi/2 would spin the car on the spot).
      const S lock = std::min(model_.limits().max_steer, model_.steer_for_curvature(S(1.5) / std::max(v_turn, S(0.05))));
      const S want = clamp(S(-4) * e * sgn, -lock, lock);
      if (!st.started) {
        st.steer_cmd = clamp(obs.steering, -lock, lock);
        st.started = true;
      }
      const S step = model_.limits().max_steer_rate * obs.dt;
      const S change = clamp(want - st.steer_cmd, -step, step);
      st.steer_cmd += change;
      const S v = sgn * v_turn;
      out.command = {v, st.steer_cmd};
      out.steer_rate = change / obs.dt;
      out.diag.v = v;
      out.diag.omega = v * model_.curvature(obs.steering);
    }
    out.status = Status::fallback;
    detail::finalize(model_, x, out);
    return out;
  }

  // The unicycle's chained-form step (eqs. 6.4-6.9): u2 from the chained
  // coordinates, then (v, omega).
  void chained_unicycle(Output& out, S u1, const Projection<S>& pr, S th) const noexcept {
    const S d = pr.lateral, c = pr.kappa, dc = pr.dkappa;
    const S k = p_.k;
    const auto xc = detail::chained_unicycle(pr.s, d, th, c);
    const S u2 = -k * k * u1 * xc[2] - S(2) * k * std::abs(u1) * xc[1];
    const auto vw = detail::unicycle_inputs(u1, u2, d, th, c, dc);
    out.command = {vw[0], vw[1]};
    out.diag.v = vw[0];
    out.diag.omega = vw[1];
    out.u1 = u1;
    out.u2 = u2;
  }

  // The car's chained-form step (eqs. 6.13-6.17): the steering rate from
  // the chained coordinates, integrated into the steering command. False at
  // the singular set cos phi = 0.
  template <class Path>
  bool chained_car(const Observation<S>& obs, const Path& path, State& st, Output& out, S u1,
                   const Projection<S>& pr, S th, S ct) const noexcept {
    const S d = pr.lateral, c = pr.kappa, dc = pr.dkappa;
    const S g = S(1) - d * c;
    const S k = p_.k;
    const S K = std::is_same<Model, BiSteer<S>>::value ? S(2) : S(1);
    const S L = model_.wheelbase();
    const S phi = obs.steering;
    const detail::CarTrig<S> trig(th, ct, phi);
    if (!(std::abs(trig.cp) > S(1e-6))) return false;
    // c'' by a central difference of c' along the path.
    const S h = S(0.05);
    Index ahead = pr.segment, behind = pr.segment;
    constexpr auto dkappa = detail::CurvatureField::dkappa;
    const S ddc = (detail::path_curvature<dkappa>(path, pr.s + h, ahead, 0) -
                   detail::path_curvature<dkappa>(path, pr.s - h, behind, 0)) /
                  (S(2) * h);
    const S x2 = detail::chained_car_x2_trig<S, S>(d, c, dc, trig.ct, trig.st, trig.tt, trig.tp, L, K);
    const S x3 = g * trig.tt, x4 = d;
    const S u2 = -k * k * k * std::abs(u1) * x4 - S(3) * k * k * u1 * x3 - S(3) * k * std::abs(u1) * x2;  // eq. 6.17
    const auto al = detail::chained_car_alphas(d, th, c, dc, ddc, L, K, trig);
    S rate = al[1] * (u2 - al[0] * u1);  // eq. 6.15
    rate = clamp(rate, -model_.limits().max_steer_rate, model_.limits().max_steer_rate);
    if (!st.started) {
      st.steer_cmd = phi;
      st.started = true;
    }
    st.steer_cmd = clamp(st.steer_cmd + rate * obs.dt, -model_.limits().max_steer, model_.limits().max_steer);
    const S v = g / ct * u1;
    out.command = {v, st.steer_cmd};
    out.steer_rate = rate;
    out.diag.v = v;
    out.diag.omega = v * model_.curvature(phi);
    out.u1 = u1;
    out.u2 = u2;
    return true;
  }
};

}  // namespace pathctl
