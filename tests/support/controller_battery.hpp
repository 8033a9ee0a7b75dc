// SPDX-License-Identifier: MIT
// pathctl tests - the adversarial battery over every controller and model,
// shared by the libFuzzer target (tests/fuzz_controllers.cpp) and the
// seeded property test (tests/test_battery.cpp): bytes are decoded into a
// model with its limits, a controller with its parameters (at, around and
// beyond their bounds), a path (shapes, raw waypoints, degenerate ones) and
// an observation sequence that mixes closed-loop motion with bad values
// (NaN, infinities, denormals, huge numbers, dt out of range). Each step is
// checked against the contract:
//   * the command and the diagnostics are finite;
//   * every channel is within the model's limits (when the model is valid);
//   * an input the contract calls invalid (bad params, bad observation, dt
//     outside [dt_min, dt_max], magnitudes beyond sensor_fault_factor, an
//     empty path) gives a non-operational status and the model's stop;
//   * no allocation inside a step (counted by the caller's hook);
//   * bounded time per step.
#pragma once

#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

#include "pathctl/pathctl.hpp"

namespace pathctl_test {

/// Counts of the battery: every violation counter must stay 0.
struct BatteryCounts {
  long steps{0};
  long invalid_inputs{0};       ///< steps whose input the oracle calls invalid
  long operational{0};          ///< steps answered ok or fallback (the law ran)
  long non_finite{0};           ///< non-finite command or diagnostics
  long limit_violations{0};     ///< a channel beyond the model's limit
  long unflagged_invalid{0};    ///< invalid input answered with an operational status or a non-stop command
  long allocations{0};          ///< allocations inside steps
  long slow_steps{0};           ///< steps longer than the time bound
  long path_queries{0};         ///< path queries asked (issue 46)
  long path_faults{0};          ///< path queries answered with a non-finite field, a wrong flag or a moved hint
  double max_step_seconds{0};   ///< slowest step [s]
  bool ok() const {
    return non_finite == 0 && limit_violations == 0 && unflagged_invalid == 0 && allocations == 0 &&
           slow_steps == 0 && path_faults == 0;
  }
  void add(const BatteryCounts& o) {
    steps += o.steps;
    invalid_inputs += o.invalid_inputs;
    operational += o.operational;
    non_finite += o.non_finite;
    limit_violations += o.limit_violations;
    unflagged_invalid += o.unflagged_invalid;
    allocations += o.allocations;
    slow_steps += o.slow_steps;
    path_queries += o.path_queries;
    path_faults += o.path_faults;
    max_step_seconds = std::max(max_step_seconds, o.max_step_seconds);
  }
};

/// Reads values from fuzzer bytes. Every read is defined for any input (0
/// past the end). A value byte picks a special number (NaN, infinities,
/// denormals, huge, zero, bounds) or a number in a plausible range.
class ByteSource {
 public:
  ByteSource(const std::uint8_t* data, std::size_t size) : d_(data), n_(size) {}
  std::uint8_t byte() { return i_ < n_ ? d_[i_++] : std::uint8_t(0); }
  int pick(int count) { return count <= 1 ? 0 : int(byte()) % count; }
  bool chance(int percent) { return int(byte()) % 100 < percent; }
  /// A number: plausible in [lo, hi] most of the time, special otherwise.
  double value(double lo, double hi) {
    const std::uint8_t k = byte();
    if (k < 232) return lo + (hi - lo) * (double(k) / 231.0) * (0.5 + double(byte()) / 510.0) * 1.0;
    static const double special[] = {std::numeric_limits<double>::quiet_NaN(),
                                     std::numeric_limits<double>::infinity(),
                                     -std::numeric_limits<double>::infinity(),
                                     std::numeric_limits<double>::denorm_min(),
                                     -std::numeric_limits<double>::denorm_min(),
                                     0.0,
                                     1e308,
                                     -1e308,
                                     1e-300,
                                     1e30,
                                     -1e30,
                                     lo,
                                     hi,
                                     hi * 1.000001,
                                     lo - 1e-9 * (std::abs(lo) + 1.0),
                                     1e6,
                                     -1e6,
                                     std::numeric_limits<double>::max(),
                                     std::numeric_limits<double>::min(),
                                     -0.0,
                                     0.5 * (lo + hi),
                                     3.14159265358979,
                                     1.5707963267948966,
                                     2.0 * hi};
    return special[(k - 232) % (sizeof(special) / sizeof(special[0]))];
  }
  bool exhausted() const { return i_ >= n_; }

 private:
  const std::uint8_t* d_;
  std::size_t n_, i_{0};
};

/// The battery's oracle for "the contract calls this input invalid".
template <class S, class Model, class Path>
bool input_invalid(const pathctl::Observation<S>& o, const Model& m, const Path& path, bool controller_valid,
                   bool path_required = true) {
  using namespace pathctl;
  if (!controller_valid || (path_required && path.empty())) return true;
  if (!o.pose.is_finite() || !o.twist.is_finite() || !is_finite(o.steering)) return true;
  if (o.wheels.valid && !all_finite(o.wheels.left, o.wheels.right)) return true;
  if (!(std::abs(o.steering) <= pi<S>())) return true;
  if (!(o.dt >= dt_min<S>() && o.dt <= dt_max<S>())) return true;
  return detail::check_magnitudes(o, m) != Status::ok;
}

namespace battery_detail {

using namespace pathctl;

template <class Model>
Model make_model(ByteSource& in) {
  using S = typename Model::Scalar;
  // From the lab robot (models have no default numbers), then perturbed.
  typename Model::Limits lim = presets::lab<Model>().limits();
  typename Model::Params par = presets::lab<Model>().params();
  if constexpr (std::is_same<Model, SkidSteer<S>>::value) {
    const int preset = in.pick(4);
    par = preset == 0 ? IcrParams<S>::grass() : preset == 1 ? IcrParams<S>::vinyl() : preset == 2 ? IcrParams<S>::macadam() : IcrParams<S>::rmp440();
    if (in.chance(10)) lim.max_tread_speed = S(in.value(0.2, 8.0));
    if (in.chance(5)) par.y_icr_l = S(in.value(0.1, 1.5));
    if (in.chance(5)) par.alpha_r = S(in.value(0.5, 1.0));
  } else if constexpr (std::is_same<Model, Bicycle<S>>::value || std::is_same<Model, BiSteer<S>>::value) {
    if (in.chance(10)) lim.max_steer = S(in.value(0.05, 1.55));
    if (in.chance(10)) lim.max_speed = S(in.value(0.2, 10.0));
    if (in.chance(5)) par.wheelbase = S(in.value(0.2, 4.0));
  } else if constexpr (std::is_same<Model, Unicycle<S>>::value || std::is_same<Model, Omni<S>>::value) {
    if (in.chance(10)) lim.max_speed = S(in.value(0.2, 5.0));
    if (in.chance(10)) lim.max_omega = S(in.value(0.2, 5.0));
  }
  return Model(par, lim);
}

template <class S>
Polyline<S> make_path(ByteSource& in) {
  shapes::ShapeOptions<S> so;
  if (in.chance(10)) so.spacing = S(in.value(0.005, 2.0));
  if (in.chance(20)) so.direction = Direction::reverse;
  switch (in.pick(8)) {
    case 0: {
      auto r = shapes::line<S>(S(in.value(0.1, 40.0)), so);
      return r ? r.value() : Polyline<S>{};
    }
    case 1: {
      auto r = shapes::arc<S>(S(in.value(0.3, 20.0)), S(in.value(-6.0, 6.0)), so);
      return r ? r.value() : Polyline<S>{};
    }
    case 2: {
      auto r = shapes::lemniscate<S>(S(in.value(5.0, 60.0)), 1 + in.pick(3), so);
      return r ? r.value() : Polyline<S>{};
    }
    case 3: {
      auto r = shapes::oval<S>(S(in.value(0.5, 20.0)), S(in.value(0.5, 8.0)), 1 + in.pick(3), so);
      return r ? r.value() : Polyline<S>{};
    }
    case 4: {
      auto r = shapes::sine<S>(S(in.value(-3.0, 3.0)), S(in.value(1.0, 30.0)), S(in.value(1.0, 50.0)), so);
      return r ? r.value() : Polyline<S>{};
    }
    case 5: {  // raw waypoints, sharp corners, duplicates, anything
      std::vector<Vec2<S>> w;
      const int n = 2 + in.pick(8);
      for (int k = 0; k < n; ++k) w.push_back({S(in.value(-20.0, 20.0)), S(in.value(-20.0, 20.0))});
      PolylineOptions<S> po;
      po.direction = so.direction;
      if (in.chance(5)) po.min_spacing = S(in.value(0.0, 1.0));
      auto r = Polyline<S>::create(w, po);
      return r ? r.value() : Polyline<S>{};
    }
    case 6:
      return Polyline<S>{};  // empty
    default: {
      auto r = smooth_path<S>({{0, 0}, {S(in.value(1, 10)), S(in.value(-5, 5))}, {S(in.value(5, 20)), S(in.value(-5, 5))}},
                              S(0.05));
      return r ? r.value() : Polyline<S>{};
    }
  }
}

/// One observation: the true state plus, sometimes, a bad value.
template <class Model>
Observation<typename Model::Scalar> observe(ByteSource& in, const Model& m, const typename Model::State& x,
                                            const typename Model::Command& last) {
  using S = typename Model::Scalar;
  Observation<S> o;
  o.pose = x.pose;
  o.twist = m.body_twist(x, last);
  o.steering = steering_of(x);
  o.dt = S(0.02);
  if (in.chance(15)) {
    switch (in.pick(9)) {
      case 0: o.pose.x = S(in.value(-1e3, 1e3)); break;
      case 1: o.pose.theta = S(in.value(-10.0, 10.0)); break;
      case 2: o.twist.vx = S(in.value(-20.0, 20.0)); break;
      case 3: o.twist.omega = S(in.value(-20.0, 20.0)); break;
      case 4: o.steering = S(in.value(-3.2, 3.2)); break;
      case 5: o.dt = S(in.value(0.0, 12.0)); break;
      case 6: o.dt = S(in.value(1e-6, 2e-5)); break;
      case 7:
        o.wheels.valid = true;
        o.wheels.left = S(in.value(-5.0, 5.0));
        o.wheels.right = S(in.value(-5.0, 5.0));
        break;
      default: o.pose.y = S(in.value(-1e3, 1e3)); break;
    }
  }
  if (in.chance(10)) {
    o.target.valid = true;
    o.target.pose = {S(in.value(-20, 20)), S(in.value(-20, 20)), S(in.value(-4, 4))};
    o.target.speed = S(in.value(-2, 4));
  }
  if (in.chance(10)) {
    o.obstacle.valid = true;
    o.obstacle.range = S(in.value(0, 5));
    o.obstacle.bearing = S(in.value(-4, 4));
  }
  return o;
}

template <class C, class = void>
struct has_reserve : std::false_type {};
template <class C>
struct has_reserve<C, std::void_t<decltype(std::declval<const C&>().reserve(std::declval<typename C::State&>()))>>
    : std::true_type {};

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Drive controller `c` through up to `steps` observations and check each.
template <class C, class Model, class AllocCount>
BatteryCounts drive(ByteSource& in, const C& c, const Model& m, const Polyline<typename Model::Scalar>& path,
                    const ObstacleSet<typename Model::Scalar>* obstacles, int steps, AllocCount allocs,
                    double step_time_bound, bool path_required = true) {
  using S = typename Model::Scalar;
  BatteryCounts r;
  typename C::State st{};
  if constexpr (has_reserve<C>::value) c.reserve(st);  // the one allocating call, before the loop
  auto x = m.make_state(path.empty() ? Pose2<S>{} : Pose2<S>{path.front().x, path.front().y, path.front().theta});
  if (in.chance(50)) {  // start off the path, turned, or far away
    x.pose.x += S(in.value(-6.0, 6.0));
    x.pose.y += S(in.value(-6.0, 6.0));
    x.pose.theta = S(in.value(-3.14, 3.14));
    if (!x.pose.is_finite()) x.pose = {};
  }
  typename Model::Command last = m.stop(x);
  const bool model_valid = m.valid();
  for (int k = 0; k < steps && !in.exhausted(); ++k) {
    Observation<S> o = observe(in, m, x, last);
    o.obstacles = obstacles;
    const bool invalid = input_invalid(o, m, path, c.valid(), path_required);
    const long a0 = allocs();
    const auto t0 = std::chrono::steady_clock::now();
    const auto out = c(o, path, st);
    const double dt_wall = seconds_since(t0);
    const long a1 = allocs();
    ++r.steps;
    if (is_operational(out.status)) ++r.operational;
    r.allocations += a1 - a0;
    r.max_step_seconds = std::max(r.max_step_seconds, dt_wall);
    if (dt_wall > step_time_bound) ++r.slow_steps;
    const auto cmd = out.command.to_array();
    bool finite = detail::diagnostics_finite(out.diag);
    for (auto v : cmd) finite = finite && std::isfinite(v);
    if (!finite) {
      ++r.non_finite;
      if (std::getenv("PATHCTL_BATTERY_DEBUG")) {
        std::fprintf(stderr, "non-finite: status %s cmd0 %g diag s %g x_e %g y_e %g th %g k %g rem %g v %g w %g lyap %g\n",
                     to_string(out.status), double(cmd[0]), double(out.diag.s), double(out.diag.x_e),
                     double(out.diag.y_e), double(out.diag.theta_e), double(out.diag.kappa),
                     double(out.diag.remaining), double(out.diag.v), double(out.diag.omega), double(out.diag.lyapunov));
      }
    }
    if (model_valid) {
      const auto lim = m.channel_limits();
      for (std::size_t i = 0; i < cmd.size() && i < lim.size(); ++i) {
        if (std::abs(cmd[i]) > lim[i] * S(1.000001) + S(1e-6)) ++r.limit_violations;
      }
    }
    if (invalid) {
      ++r.invalid_inputs;
      const auto stop = m.stop(m.make_state(o.pose, o.steering)).to_array();
      bool is_stop = true;
      for (std::size_t i = 0; i < cmd.size(); ++i) is_stop = is_stop && cmd[i] == stop[i];
      if (is_operational(out.status) || out.status == Status::goal_reached || !is_stop) {
        ++r.unflagged_invalid;
        if (std::getenv("PATHCTL_BATTERY_DEBUG")) {
          std::fprintf(stderr,
                       "unflagged: status %s, valid %d, path %zu, pose (%g %g %g) twist (%g %g %g) steer %g dt %g "
                       "wheels %d (%g %g), cmd0 %g stop0 %g\n",
                       to_string(out.status), int(c.valid()), std::size_t(path.size()), double(o.pose.x),
                       double(o.pose.y), double(o.pose.theta), double(o.twist.vx), double(o.twist.vy),
                       double(o.twist.omega), double(o.steering), double(o.dt), int(o.wheels.valid),
                       double(o.wheels.left), double(o.wheels.right), double(cmd[0]), double(stop[0]));
        }
      }
    }
    // Close the loop on the true state with the command (finite by now).
    if (finite) {
      last = out.command;
      x = m.integrate(x, out.command, S(0.02));
      if (!x.pose.is_finite() || std::abs(x.pose.x) > S(1e6) || std::abs(x.pose.y) > S(1e6)) {
        x = m.make_state(Pose2<S>{});
      }
    }
  }
  return r;
}

/// Issue 46: the public path queries are total. Asks `count` queries of
/// every kind with values from `in` (NaN, infinities, huge numbers, indices
/// past the end) and counts the answers that break the promise: a
/// non-finite field, a projection of a non-finite point flagged valid, a
/// hint moved by a query that was not answered.
template <class Path>
BatteryCounts path_query_faults(ByteSource& in, const Path& path, int count) {
  using S = std::remove_cv_t<decltype(path.length())>;
  BatteryCounts r;
  auto point_ok = [](const PathPoint<S>& q) { return all_finite(q.s, q.x, q.y, q.theta, q.kappa, q.dkappa); };
  auto projection_ok = [](const Projection<S>& q) {
    return all_finite(q.s, q.point.x, q.point.y, q.theta, q.kappa, q.dkappa, q.lateral, q.along, q.distance);
  };
  ProjectionHint<S> hint;
  for (int k = 0; k < count && !in.exhausted(); ++k) {
    const Vec2<S> p{S(in.value(-40.0, 40.0)), S(in.value(-40.0, 40.0))};
    const S s = S(in.value(-5.0, 80.0));
    const Index i = in.chance(20) ? static_cast<Index>(-1) - Index(in.byte()) : Index(in.byte()) * Index(in.byte());
    const ProjectionHint<S> before = hint;
    const Projection<S> a = in.chance(50) ? path.project(p, hint) : path.project_point(p, hint);
    const Projection<S> g = path.project_global(p);
    const bool answerable = !path.empty() && all_finite(p.x, p.y);
    bool ok = projection_ok(a) && projection_ok(g) && all_finite(hint.s, hint.position.x, hint.position.y);
    if (!answerable) {
      ok = ok && !a.valid && !g.valid && hint.s == before.s && hint.segment == before.segment &&
           hint.valid == before.valid && hint.path == before.path;
    }
    Index seg = in.chance(50) ? Path::npos : i;
    const bool points = point_ok(path.at(s, seg)) && point_ok(path.vertex(i)) && point_ok(path.front()) &&
                        point_ok(path.back());
    const bool curvatures = is_finite(path.curvature_at(s, seg)) && is_finite(path.curvature_rate_at(s, seg));
    const S sum = path.curvature_sum(s, S(in.value(0.0, 20.0)), S(in.value(0.001, 1.0)), seg);
    const bool rest = is_finite(path.length()) && (path.size() == 0 || path.vertex(i).segment + 1 < path.size());
    if (std::getenv("PATHCTL_BATTERY_DEBUG") && !(points && curvatures && is_finite(sum) && rest)) {
      std::fprintf(stderr, "  points %d curvatures %d sum %g rest %d\n", int(points), int(curvatures), double(sum),
                   int(rest));
    }
    ok = ok && points && curvatures && is_finite(sum) && rest;
    r.path_queries += 7;
    if (!ok) {
      ++r.path_faults;
      if (std::getenv("PATHCTL_BATTERY_DEBUG")) {
        std::fprintf(stderr,
                     "path query fault: size %zu, p (%g %g), s %g, i %zu; a valid %d s %g lat %g d %g; g valid %d s %g "
                     "d %g; hint s %g (was %g) valid %d\n",
                     std::size_t(path.size()), double(p.x), double(p.y), double(s), std::size_t(i), int(a.valid),
                     double(a.s), double(a.lateral), double(a.distance), int(g.valid), double(g.s), double(g.distance),
                     double(hint.s), double(before.s), int(hint.valid));
      }
    }
  }
  return r;
}

}  // namespace battery_detail

/// Number of (model, controller) pairs the battery covers.
constexpr int kBatteryPairs = 38;

/// The laws' part of a battery case (see run_battery_case); `queries` gets
/// the path queries' counts.
template <class AllocCount>
BatteryCounts run_battery_laws(const std::uint8_t* data, std::size_t size, AllocCount allocs,
                               double step_time_bound, int max_steps, BatteryCounts& queries) {
  using namespace pathctl;
  using namespace battery_detail;
  using S = double;
  ByteSource in(data, size);
  const int pair = in.pick(kBatteryPairs);
  const Polyline<S> path = make_path<S>(in);
  {
    // The path's own queries (issue 46), read from the bytes after the
    // path's by a second reader, so the laws' decoding is the same.
    ByteSource q = in;
    queries = path_query_faults(q, path, 12);
  }
  // Obstacle points for the laws that use them.
  static thread_local ObstacleSet<S> obstacles;
  static thread_local bool reserved = false;
  if (!reserved) {
    obstacles.reserve(64);
    reserved = true;
  }
  obstacles.clear();
  const int npts = in.pick(12);
  for (int k = 0; k < npts; ++k) obstacles.add({S(in.value(-20, 20)), S(in.value(-20, 20))});
  obstacles.build();
  const ObstacleSet<S>* obs = in.chance(70) ? &obstacles : nullptr;
  const int steps = 8 + in.pick(max_steps);
  auto tweak = [&](S& field, double lo, double hi) {
    if (in.chance(12)) field = S(in.value(lo, hi));
  };
  auto go = [&](const auto& c, const auto& m, bool path_required = true) {
    return drive(in, c, m, path, obs, steps, allocs, step_time_bound, path_required);
  };

  switch (pair) {
#define PATHCTL_BATTERY_PP(N, M)                         \
  case N: {                                              \
    const auto m = make_model<M>(in);                    \
    PurePursuit<M>::Params p;                            \
    tweak(p.cruise.speed, 0.01, 10.0);                   \
    tweak(p.lookahead_gain, 0.0, 5.0);                   \
    tweak(p.lookahead_min, 0.01, 5.0);                   \
    return go(PurePursuit<M>(m, p), m);                  \
  }
    PATHCTL_BATTERY_PP(0, Unicycle<S>)
    PATHCTL_BATTERY_PP(1, SkidSteer<S>)
    PATHCTL_BATTERY_PP(2, Bicycle<S>)
    PATHCTL_BATTERY_PP(3, BiSteer<S>)
    PATHCTL_BATTERY_PP(4, Omni<S>)
#undef PATHCTL_BATTERY_PP
    case 5: {
      const auto m = make_model<SkidSteer<S>>(in);
      Hbz<SkidSteer<S>>::Params p;
      tweak(p.v_max, 0.01, 8.0);
      tweak(p.gains.zeta, 0.1, 100.0);
      tweak(p.max_omega, 0.05, 5.0);
      if (in.chance(20)) p.omega_source = static_cast<OmegaSource>(in.pick(3));
      if (in.chance(20)) p.gains.crab_compensation = !p.gains.crab_compensation;
      return go(Hbz<SkidSteer<S>>(m, p), m);
    }
    case 6: {
      const auto m = make_model<SkidSteer<S>>(in);
      HbzDynamic<SkidSteer<S>>::Params p;
      tweak(p.v_max, 0.01, 8.0);
      tweak(p.tau_d, 0.001, 5.0);
      tweak(p.max_omega, 0.05, 5.0);
      return go(HbzDynamic<SkidSteer<S>>(m, p), m);
    }
    case 7: {
      const auto m = make_model<SkidSteer<S>>(in);
      HbzFollow<SkidSteer<S>>::Params p;
      return go(HbzFollow<SkidSteer<S>>(m, p), m);
    }
    case 8: case 9: {
      if (pair == 8) {
        const auto m = make_model<Unicycle<S>>(in);
        Slpinl<Unicycle<S>>::Params p;
        tweak(p.v_max, 0.01, 8.0);
        tweak(p.gamma, 0.01, 50.0);
        return go(Slpinl<Unicycle<S>>(m, p), m);
      }
      const auto m = make_model<SkidSteer<S>>(in);
      Slpinl<SkidSteer<S>>::Params p;
      tweak(p.v_max, 0.01, 8.0);
      tweak(p.k_delta, 0.01, 10.0);
      return go(Slpinl<SkidSteer<S>>(m, p), m);
    }
    case 10: {
      const auto m = make_model<SkidSteer<S>>(in);
      Pbr<SkidSteer<S>>::Params p;
      tweak(p.speed, 0.01, 8.0);
      tweak(p.max_omega, 0.05, 5.0);
      if (in.chance(30)) p.curvature_feedforward = true;
      return go(Pbr<SkidSteer<S>>(m, p), m);
    }
#define PATHCTL_BATTERY_CAR(N, LAW, M)                   \
  case N: {                                              \
    const auto m = make_model<M>(in);                    \
    LAW<M>::Params p;                                    \
    tweak(p.cruise.speed, 0.01, 12.0);                   \
    return go(LAW<M>(m, p), m);                          \
  }
    PATHCTL_BATTERY_CAR(11, Stanley, Bicycle<S>)
    PATHCTL_BATTERY_CAR(12, Stanley, BiSteer<S>)
    PATHCTL_BATTERY_CAR(13, InputScaling, Unicycle<S>)
    PATHCTL_BATTERY_CAR(14, InputScaling, Bicycle<S>)
    PATHCTL_BATTERY_CAR(15, InputScaling, BiSteer<S>)
    PATHCTL_BATTERY_CAR(16, AckermannPid, Bicycle<S>)
    PATHCTL_BATTERY_CAR(17, OrthExp, Omni<S>)
    PATHCTL_BATTERY_CAR(18, OrthExp, Unicycle<S>)
    PATHCTL_BATTERY_CAR(19, OrthExp, SkidSteer<S>)
    PATHCTL_BATTERY_CAR(20, OrthExp, Bicycle<S>)
    PATHCTL_BATTERY_CAR(21, OrthExp, BiSteer<S>)
#undef PATHCTL_BATTERY_CAR
#define PATHCTL_BATTERY_OFC(N, M)                                  \
  case N: {                                                        \
    const auto m = make_model<M>(in);                              \
    Ofc<M>::Params p;                                              \
    if (in.chance(40)) p.mode = Ofc<M>::Mode::path;                \
    tweak(p.cruise.speed, 0.01, 12.0);                             \
    tweak(p.max_speed, 0.01, 12.0);                                \
    /* target mode follows the object, not the path */             \
    return go(Ofc<M>(m, p), m, p.mode == Ofc<M>::Mode::path);      \
  }
    PATHCTL_BATTERY_OFC(22, Unicycle<S>)
    PATHCTL_BATTERY_OFC(23, Bicycle<S>)
#undef PATHCTL_BATTERY_OFC
#define PATHCTL_BATTERY_DWA(N, M)                        \
  case N: {                                              \
    const auto m = make_model<M>(in);                    \
    Dwa<M>::Params p;                                    \
    tweak(p.v_max, 0.01, 8.0);                           \
    tweak(p.horizon, 0.05, 20.0);                        \
    tweak(p.window_time, 0.001, 5.0);                    \
    return go(Dwa<M>(m, p), m);                          \
  }
    PATHCTL_BATTERY_DWA(24, Unicycle<S>)
    PATHCTL_BATTERY_DWA(25, SkidSteer<S>)
    PATHCTL_BATTERY_DWA(26, Bicycle<S>)
#undef PATHCTL_BATTERY_DWA
#define PATHCTL_BATTERY_PF(N, M)                         \
  case N: {                                              \
    const auto m = make_model<M>(in);                    \
    PotentialField<M>::Params p;                         \
    tweak(p.speed, 0.01, 8.0);                           \
    tweak(p.horizon, 0.05, 20.0);                        \
    tweak(p.rho0, 0.01, 10.0);                           \
    return go(PotentialField<M>(m, p), m);               \
  }
    PATHCTL_BATTERY_PF(27, SkidSteer<S>)
    PATHCTL_BATTERY_PF(28, Omni<S>)
    PATHCTL_BATTERY_PF(29, Bicycle<S>)
#undef PATHCTL_BATTERY_PF
    case 30: case 31: {  // heuristic speed policy (eq. 3.10) over two laws
      if (pair == 30) {
        const auto m = make_model<Bicycle<S>>(in);
        HeuristicSpeed<S> h;
        tweak(h.lookahead, 0.0, 1000.0);
        tweak(h.sample_spacing, 1e-4, 1.0);
        return go(with_speed_policy(Stanley<Bicycle<S>>(m, {}), h), m);
      }
      const auto m = make_model<Omni<S>>(in);
      HeuristicSpeed<S> h;
      tweak(h.lookahead, 0.0, 1000.0);
      return go(with_speed_policy(OrthExp<Omni<S>>(m, {}), h), m);
    }
    default: {  // planner + follower compositions (reserved before the loop)
      if (pair % 2 == 0) {
        const auto m = make_model<SkidSteer<S>>(in);
        using PF = PlannedFollower<LocalPlanner<SkidSteer<S>>, Hbz<SkidSteer<S>>>;
        LocalPlanner<SkidSteer<S>>::Params lp;
        lp.depth = 4 + in.pick(4);
        lp.max_nodes = 40 + in.pick(100);
        tweak(lp.max_step, 0.3, 100.0);
        return go(PF(LocalPlanner<SkidSteer<S>>(lp, m), Hbz<SkidSteer<S>>(m, {})), m);
      }
      const auto m = make_model<Bicycle<S>>(in);
      using PF = PlannedFollower<LocalPlanner<Bicycle<S>>, Stanley<Bicycle<S>>>;
      LocalPlanner<Bicycle<S>>::Params lp;
      lp.depth = 4 + in.pick(4);
      lp.max_nodes = 40 + in.pick(100);
      return go(PF(LocalPlanner<Bicycle<S>>(lp, m), Stanley<Bicycle<S>>(m, {})), m);
    }
  }
}

/// Run one battery case decoded from bytes: model, controller, parameters,
/// path and observation sequence, and the path's own queries (issue 46).
/// `allocs()` returns the allocation count.
template <class AllocCount>
BatteryCounts run_battery_case(const std::uint8_t* data, std::size_t size, AllocCount allocs,
                               double step_time_bound = 2.0, int max_steps = 64) {
  BatteryCounts queries;
  BatteryCounts r = run_battery_laws(data, size, allocs, step_time_bound, max_steps, queries);
  r.path_queries += queries.path_queries;
  r.path_faults += queries.path_faults;
  return r;
}

}  // namespace pathctl_test
