// SPDX-License-Identifier: MIT
// pathctl against what a careful user writes instead (issue 18): hand-written
// pure pursuit and Stanley with a windowed nearest-segment search from the
// last index (Nav2 style: forward while the distance falls, 24 segments at
// most, 2 back), one sincos per step and no diagnostics, against
// pathctl::PurePursuit and pathctl::Stanley, on the same loop: the same
// 5 cm lemniscate (20,000 vertices), the same model integrated by the same
// call, the same start, the same reset at the end of the path, double and
// float. The figure of merit is the ratio pathctl / reference in one run
// (docs/benchmarks.md); each benchmark reports the mean |e| of its own
// closed loop (counter "mean_e_mm": of the reference point; the reference
// Stanley's "front_axle_e_mm": of the front axle, the only point it
// projects), so that the two are seen to drive alike.
#include <benchmark/benchmark.h>

#include "build_note.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "baseline.hpp"
#include "pathctl/pathctl.hpp"

using namespace pathctl;

BENCHMARK(BM_BaselineKernel);

namespace {

template <class S>
Polyline<S> lemniscate_path() {
  shapes::ShapeOptions<S> o;
  o.spacing = S(0.05);
  const S lap = S(22.15);
  const int laps = static_cast<int>(std::ceil(20000.0 * 0.05 / 22.15));
  return shapes::lemniscate<S>(lap, laps, o).value();
}

// The path as a careful user keeps it: vertices and cumulative arc length.
template <class S>
struct RefPath {
  std::vector<S> x, y, s;
  explicit RefPath(const Polyline<S>& p) {
    for (Index i = 0; i < p.size(); ++i) {
      const PathPoint<S> v = p.vertex(i);
      x.push_back(v.x);
      y.push_back(v.y);
      s.push_back(v.s);
    }
  }
  std::size_t segments() const { return x.size() - 1; }
  S length() const { return s.back(); }
};

// Nearest point on the segments around `idx`: forward while the distance
// falls (at most 24 segments), and 2 back. Returns the arc length and
// updates idx; `e` is the signed lateral offset (left of the path > 0).
template <class S>
S nearest(const RefPath<S>& P, std::size_t& idx, S px, S py, S& e) {
  auto d2_on = [&](std::size_t i, S& t) {
    const S ax = P.x[i], ay = P.y[i], dx = P.x[i + 1] - ax, dy = P.y[i + 1] - ay;
    const S l2 = dx * dx + dy * dy;
    t = std::clamp(((px - ax) * dx + (py - ay) * dy) / l2, S(0), S(1));
    const S qx = ax + t * dx - px, qy = ay + t * dy - py;
    return qx * qx + qy * qy;
  };
  const std::size_t n = P.segments();
  std::size_t lo = idx > 2 ? idx - 2 : 0;
  S best_t = 0, t = 0;
  S best = d2_on(lo, best_t);
  std::size_t best_i = lo;
  for (std::size_t i = lo + 1; i < n && i <= idx + 24; ++i) {
    const S d = d2_on(i, t);
    if (d < best) {
      best = d;
      best_i = i;
      best_t = t;
    } else if (i > idx + 1) {
      break;  // the distance rises again
    }
  }
  idx = best_i;
  const S dx = P.x[best_i + 1] - P.x[best_i], dy = P.y[best_i + 1] - P.y[best_i];
  const S cross = dx * (py - P.y[best_i]) - dy * (px - P.x[best_i]);
  e = std::copysign(std::sqrt(best), cross);
  return P.s[best_i] + best_t * (P.s[best_i + 1] - P.s[best_i]);
}

// The point at arc length s, walking forward from segment j (updated).
template <class S>
void point_at(const RefPath<S>& P, std::size_t& j, S s, S& x, S& y) {
  const std::size_t n = P.segments();
  while (j + 1 < n && P.s[j + 1] < s) ++j;
  const S t = std::clamp((s - P.s[j]) / (P.s[j + 1] - P.s[j]), S(0), S(1));
  x = P.x[j] + t * (P.x[j + 1] - P.x[j]);
  y = P.y[j] + t * (P.y[j + 1] - P.y[j]);
}

// What the reference gets of pathctl, to show what each part costs (the
// rows "reference + ..." of docs/benchmarks.md): nothing; pathctl's
// certified projection (Polyline::project_point: the window's nearest
// point, proven, with re-acquisition) instead of its nearest-segment search;
// or the contract's checks around its own step (detail::precheck of the
// observation, detail::goal_status, detail::finalize: saturation and the
// finiteness of command and diagnostics).
enum class Part { none, projection, checks };

// Part::checks before the step: the observation a pathctl law gets (pose,
// measured speed, 50 Hz) in `o`, and whether detail::precheck accepts it.
template <class Model, class S>
bool checked_input(const Model& m, const Polyline<S>& path, const Pose2<S>& pose, S speed, Observation<S>& o) {
  o.dt = S(0.02);
  o.pose = pose;
  o.twist.vx = speed;
  return detail::precheck(true, o, path, m) == Status::ok;
}

// Part::checks after the step: the command through detail::finalize
// (saturated; the safe stop if anything is not finite).
template <class Model, class S = typename Model::Scalar>
typename Model::Command finalized(const Model& m, const typename Model::State& x, const typename Model::Command& cmd,
                                  S v, S omega) {
  Output<typename Model::Command, S> out;
  out.command = cmd;
  out.diag.v = v;
  out.diag.omega = omega;
  detail::finalize(m, x, out);
  return out.command;
}

// Hand-written pure pursuit (eqs. 6.18-6.19): look-ahead k_l |v| in
// [l_min, l_max], curvature 2 y_b / l^2, the model's from_curvature.
template <class Model, Part part = Part::none>
struct RefPurePursuit {
  using S = typename Model::Scalar;
  const RefPath<S>& P;
  Model m;
  const Polyline<S>* path{nullptr};  // for Part::projection and Part::checks
  S v{1}, k_l{S(0.8)}, l_min{S(0.4)}, l_max{6};
  std::size_t idx{0}, target{0};
  S e{0};
  ProjectionHint<S> hint{};
  GoalApproach<S> goal{};

  typename Model::Command step(const Pose2<S>& pose, S speed) {
    const typename Model::State x = m.make_state(pose);
    Observation<S> o;
    if constexpr (part == Part::checks) {
      if (!checked_input(m, *path, pose, speed, o)) return m.stop(x);
    }
    S s = 0;
    if constexpr (part == Part::projection) {
      const Projection<S> pr = path->project_point(pose.position(), hint);
      s = pr.s;
      idx = pr.segment;
      e = pr.distance;
    } else {
      s = nearest(P, idx, pose.x, pose.y, e);
    }
    if constexpr (part == Part::checks) {
      if (detail::goal_status(m, goal, std::max(P.length() - s, S(0)), *path, o) != Status::ok) return m.stop(x);
    }
    const S l = std::clamp(k_l * std::abs(speed), l_min, l_max);
    if (target < idx) target = idx;
    S tx = 0, ty = 0;
    point_at(P, target, std::min(s + l, P.length()), tx, ty);
    const S c = std::cos(pose.theta), sn = std::sin(pose.theta);
    const S dx = tx - pose.x, dy = ty - pose.y;
    const S bx = c * dx + sn * dy, by = -sn * dx + c * dy;
    const S kappa = S(2) * by / std::max(bx * bx + by * by, l_min * l_min / S(4));
    if constexpr (part == Part::checks) {
      return finalized(m, x, m.from_curvature(v, kappa, x), v, v * kappa);
    } else {
      return m.from_curvature(v, kappa, x);
    }
  }
  // Squared distances: a hypot here cost the reference about 9 ns a step
  // (78 -> 69 ns, measured 2026-12-24), which flattered pathctl's ratio.
  bool at_end(const Pose2<S>& pose) const {
    const S ex = pose.x - P.x.back(), ey = pose.y - P.y.back();
    return P.s[idx] > P.length() - S(0.3) || ex * ex + ey * ey < S(0.05 * 0.05);
  }
  void restart() {
    idx = target = 0;
    hint = {};
  }
};

// Hand-written Stanley (eq. 6.21) on an Ackermann robot: the front axle's
// nearest point, heading error plus atan(k e / (k_soft + v)).
template <class S, Part part = Part::none>
struct RefStanley {
  const RefPath<S>& P;
  Bicycle<S> m;
  const Polyline<S>* path{nullptr};  // for Part::projection and Part::checks
  S v{1}, k{2}, k_soft{S(0.5)};
  std::size_t idx{0};
  S e{0};
  ProjectionHint<S> hint{};
  GoalApproach<S> goal{};

  SteerCommand<S> step(const Pose2<S>& pose, S speed) {
    Observation<S> o;
    if constexpr (part == Part::checks) {
      if (!checked_input(m, *path, pose, speed, o)) return m.stop(m.make_state(pose));
    }
    const S c = std::cos(pose.theta), sn = std::sin(pose.theta);
    const S L = m.params().wheelbase;
    const S fx = pose.x + L * c, fy = pose.y + L * sn;
    S ef = 0, heading_err = 0;
    if constexpr (part == Part::projection) {
      // pathctl's projection with its Frenet errors: the lateral error and
      // the path heading at the foot (interpolated between the vertices).
      const Projection<S> pr = path->project({fx, fy}, hint);
      idx = pr.segment;
      ef = pr.lateral;
      heading_err = angle_diff(pr.theta, pose.theta);
    } else {
      const S sf = nearest(P, idx, fx, fy, ef);
      if constexpr (part == Part::checks) {
        if (detail::goal_status(m, goal, std::max(P.length() - sf, S(0)), *path, o) != Status::ok) {
          return m.stop(m.make_state(pose));
        }
      }
      const std::size_t i = idx;
      const S dx = P.x[i + 1] - P.x[i], dy = P.y[i + 1] - P.y[i];
      // Heading error from the segment direction (cos/sin of the path heading
      // from dx, dy: no second trigonometric call for the difference).
      const S inv = S(1) / std::sqrt(dx * dx + dy * dy);
      const S pc = dx * inv, ps = dy * inv;
      heading_err = std::atan2(ps * c - pc * sn, pc * c + ps * sn);
    }
    // e > 0: the axle is left of the path, steer right.
    const S steer = heading_err - std::atan(k * ef / (k_soft + std::abs(speed)));
    const S lim = m.limits().max_steer;
    e = ef;
    if constexpr (part == Part::checks) {
      return finalized(m, m.make_state(pose), SteerCommand<S>{v, steer}, v, S(0));
    } else {
      return {v, std::clamp(steer, -lim, lim)};
    }
  }
  bool at_end(const Pose2<S>&) const { return P.s[idx] > P.length() - S(0.5); }
  void restart() {
    idx = 0;
    hint = {};
  }
};

template <class Model>
typename Model::State start_state(const Model& m) {
  using S = typename Model::Scalar;
  return m.make_state({S(0.1), S(-0.1), S(-0.7)});
}

}  // namespace

namespace {

// One closed loop of `steps` per benchmark iteration: step(pose) returns
// the command and its loop's |e|; done(status-or-pose) restarts the run.
template <class Model, class Step, class Restart>
void drive(benchmark::State& state, const Model& m, Step step, Restart restart, const char* counter) {
  using S = typename Model::Scalar;
  auto x = start_state(m);
  const S dt = S(0.02);
  double err = 0;
  long n = 0;
  for (auto _ : state) {
    bool again = false;
    const auto cmd = step(x, dt, err, again);
    benchmark::DoNotOptimize(cmd);
    x = m.integrate(x, cmd, dt);
    ++n;
    if (again || restart(x)) x = start_state(m);
  }
  state.counters[counter] = 1000.0 * err / double(std::max<long>(n, 1));
}

// A pathctl law on the loop (projection, goal and speed rules, validation
// and diagnostics included); restarted when it reports anything but ok.
template <class Law, class Model, class Path>
void drive_pathctl(benchmark::State& state, const Model& m, const Law& law, const Path& path,
                   const char* counter = "mean_e_mm") {
  using S = typename Model::Scalar;
  typename Law::State st;
  drive(
      state, m,
      [&](const typename Model::State& x, S dt, double& err, bool& again) {
        Observation<S> o;
        o.dt = dt;
        o.pose = x.pose;
        o.twist.vx = S(1);  // the commanded 1 m/s, as the reference assumes
        o.steering = steering_of(x);
        const auto out = law(o, path, st);
        err += std::abs(double(out.diag.y_e));
        again = out.status != Status::ok;
        if (again) st = {};
        return out.command;
      },
      [](const typename Model::State&) { return false; }, counter);
}

// A reference law on the loop; restarted at the end of the path.
template <class Ref, class Model>
void drive_reference(benchmark::State& state, const Model& m, Ref& ref, const char* counter) {
  using S = typename Model::Scalar;
  drive(
      state, m,
      [&](const typename Model::State& x, S, double& err, bool&) {
        const auto cmd = ref.step(x.pose, S(1));
        err += std::abs(double(ref.e));
        return cmd;
      },
      [&](const typename Model::State& x) {
        if (!ref.at_end(x.pose)) return false;
        ref.restart();
        return true;
      },
      counter);
}

}  // namespace

// The reference pure pursuit driving the lemniscate (plant included).
template <class Model>
static void BM_RefPurePursuit(benchmark::State& state) {
  using S = typename Model::Scalar;
  static const Polyline<S> path = lemniscate_path<S>();
  static const RefPath<S> P(path);
  const Model m = presets::lab<Model>();
  RefPurePursuit<Model> pp{P, m};
  drive_reference(state, m, pp, "mean_e_mm");
}

// The reference pure pursuit with pathctl's certified projection, or with
// the contract's checks (Part).
template <class Model, Part part>
static void ref_pure_pursuit_with(benchmark::State& state) {
  using S = typename Model::Scalar;
  static const Polyline<S> path = lemniscate_path<S>();
  static const RefPath<S> P(path);
  const Model m = presets::lab<Model>();
  RefPurePursuit<Model, part> pp{P, m, &path};
  drive_reference(state, m, pp, "mean_e_mm");
}
template <class Model>
static void BM_RefPurePursuitWithProjection(benchmark::State& state) {
  ref_pure_pursuit_with<Model, Part::projection>(state);
}
template <class Model>
static void BM_RefPurePursuitWithChecks(benchmark::State& state) {
  ref_pure_pursuit_with<Model, Part::checks>(state);
}

// pathctl::PurePursuit on the same loop.
template <class Model>
static void BM_PathctlPurePursuit(benchmark::State& state) {
  using S = typename Model::Scalar;
  static const Polyline<S> path = lemniscate_path<S>();
  const Model m = presets::lab<Model>();
  typename PurePursuit<Model>::Params p;
  p.cruise.speed = S(1);
  drive_pathctl(state, m, PurePursuit<Model>(m, p), path, "mean_e_mm");
}

// The reference Stanley on an Ackermann robot.
template <class S>
static void BM_RefStanley(benchmark::State& state) {
  static const Polyline<S> path = lemniscate_path<S>();
  static const RefPath<S> P(path);
  const Bicycle<S> m = presets::lab<Bicycle<S>>();
  RefStanley<S> law{P, m};
  drive_reference(state, m, law, "front_axle_e_mm");
}

// The reference Stanley with pathctl's projection (of its front axle, the
// one point it projects), or with the contract's checks (Part).
template <class S, Part part>
static void ref_stanley_with(benchmark::State& state) {
  static const Polyline<S> path = lemniscate_path<S>();
  static const RefPath<S> P(path);
  const Bicycle<S> m = presets::lab<Bicycle<S>>();
  RefStanley<S, part> law{P, m, &path};
  drive_reference(state, m, law, "front_axle_e_mm");
}
template <class S>
static void BM_RefStanleyWithProjection(benchmark::State& state) {
  ref_stanley_with<S, Part::projection>(state);
}
template <class S>
static void BM_RefStanleyWithChecks(benchmark::State& state) {
  ref_stanley_with<S, Part::checks>(state);
}

// pathctl::Stanley on the same loop.
template <class S>
static void BM_PathctlStanley(benchmark::State& state) {
  static const Polyline<S> path = lemniscate_path<S>();
  const Bicycle<S> m = presets::lab<Bicycle<S>>();
  typename Stanley<Bicycle<S>>::Params p;
  p.cruise.speed = S(1);
  drive_pathctl(state, m, Stanley<Bicycle<S>>(m, p), path, "mean_e_mm");
}

BENCHMARK_TEMPLATE(BM_RefPurePursuit, Unicycle<double>);
BENCHMARK_TEMPLATE(BM_RefPurePursuitWithProjection, Unicycle<double>);
BENCHMARK_TEMPLATE(BM_RefPurePursuitWithChecks, Unicycle<double>);
BENCHMARK_TEMPLATE(BM_PathctlPurePursuit, Unicycle<double>);
BENCHMARK_TEMPLATE(BM_RefPurePursuit, Bicycle<double>);
BENCHMARK_TEMPLATE(BM_RefPurePursuitWithProjection, Bicycle<double>);
BENCHMARK_TEMPLATE(BM_RefPurePursuitWithChecks, Bicycle<double>);
BENCHMARK_TEMPLATE(BM_PathctlPurePursuit, Bicycle<double>);
BENCHMARK_TEMPLATE(BM_RefPurePursuit, Bicycle<float>);
BENCHMARK_TEMPLATE(BM_PathctlPurePursuit, Bicycle<float>);
BENCHMARK_TEMPLATE(BM_RefStanley, double);
BENCHMARK_TEMPLATE(BM_RefStanleyWithProjection, double);
BENCHMARK_TEMPLATE(BM_RefStanleyWithChecks, double);
BENCHMARK_TEMPLATE(BM_PathctlStanley, double);
BENCHMARK_TEMPLATE(BM_RefStanley, float);
BENCHMARK_TEMPLATE(BM_PathctlStanley, float);
