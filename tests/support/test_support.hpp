// SPDX-License-Identifier: MIT
// pathctl tests - shared helpers: seeded randomness from the environment,
// tolerances per scalar type, and a nominal closed loop (ideal actuators).
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <type_traits>

#include "pathctl/pathctl.hpp"

namespace pathctl_test {

/// Seed of the randomized tests: PATHCTL_TEST_SEED, default 20261213.
inline std::uint64_t seed() {
  const char* s = std::getenv("PATHCTL_TEST_SEED");
  return s && *s ? std::strtoull(s, nullptr, 10) : 20261213ULL;
}

/// Case count of a randomized test: PATHCTL_TEST_COUNT scales the default
/// (the value is the count for tests whose default is 100).
inline int count(int default_count) {
  const char* s = std::getenv("PATHCTL_TEST_COUNT");
  if (!(s && *s)) return default_count;
  const long n = std::strtol(s, nullptr, 10);
  const long scaled = n * default_count / 100;
  return static_cast<int>(scaled < 1 ? 1 : scaled);
}

/// A seeded random source; `salt` separates streams of different tests.
class Rng {
 public:
  explicit Rng(std::uint64_t salt = 0) : g_(seed() ^ (salt * 0x9E3779B97F4A7C15ULL)) {}
  template <class S>
  S uniform(S lo, S hi) {
    std::uniform_real_distribution<double> d(static_cast<double>(lo), static_cast<double>(hi));
    return static_cast<S>(d(g_));
  }
  template <class S>
  S normal(S sigma) {
    std::normal_distribution<double> d(0.0, static_cast<double>(sigma));
    return static_cast<S>(d(g_));
  }
  int integer(int lo, int hi) {
    std::uniform_int_distribution<int> d(lo, hi);
    return d(g_);
  }

 private:
  std::mt19937_64 g_;
};

/// The test robot of model type `Model`: pathctl::presets::lab<Model>().
template <class Model>
Model robot() {
  return pathctl::presets::lab<Model>();
}
/// The test robot of model type `Model` with parameters `p` (its limits).
template <class Model>
Model robot_with(const typename Model::Params& p) {
  return Model(p, robot<Model>().limits());
}

/// A valid value of a parameter structure: its default, or for the ICR
/// parameters (robot numbers, which have no default) the grass preset.
template <class P>
P valid_default() {
  if constexpr (std::is_same<P, pathctl::IcrParams<float>>::value ||
                std::is_same<P, pathctl::IcrParams<double>>::value) {
    return P::grass();
  } else {
    return P{};
  }
}

/// Tolerance by scalar type.
template <class S>
constexpr S tol(double for_double, double for_float) {
  return static_cast<S>(std::is_same<S, float>::value ? for_float : for_double);
}

/// Statistics of a nominal closed-loop run.
template <class S>
struct LoopStats {
  int steps{0};
  bool goal{false};
  bool failed{false};        // a status other than ok/lost/goal_reached
  S max_err_settled{0};      // max |y_e| after the settling distance
  S mean_err_settled{0};
  S final_remaining{0};
  pathctl::Pose2<S> final_pose{};
  S min_v{0}, max_v{0};
};

/// Drive `controller` on the nominal model (ideal actuators, exact
/// integration) from state x0 along `path` until goal or `max_steps`.
/// Errors count once the robot has progressed `settle` metres along s from
/// where it started.
template <class Controller, class Model, class Path>
LoopStats<typename Model::Scalar> run_nominal(const Controller& c, const Model& m, const Path& path,
                                              typename Model::State x,
                                              typename Model::Scalar settle,
                                              int max_steps = 200000,
                                              typename Model::Scalar dt = typename Model::Scalar(0.02)) {
  using S = typename Model::Scalar;
  LoopStats<S> r;
  typename Controller::State st{};
  double sum = 0;
  int n = 0;
  S s0 = S(0);
  typename Model::Command last = m.stop(x);  // the command being executed (ideal actuators)
  for (int k = 0; k < max_steps; ++k) {
    pathctl::Observation<S> o;
    o.pose = x.pose;
    o.twist = m.body_twist(x, last);  // measured = the motion of the last command
    o.steering = pathctl::steering_of(x);
    o.dt = dt;
    const auto out = c(o, path, st);
    r.steps = k + 1;
    if (out.status == pathctl::Status::goal_reached) {
      r.goal = true;
      r.final_remaining = out.diag.remaining;
      break;
    }
    if (!pathctl::is_operational(out.status)) {
      r.failed = true;
      break;
    }
    if (k == 0) s0 = out.diag.s;
    if (out.diag.s > s0 + settle) {
      const S e = std::abs(out.diag.y_e);
      r.max_err_settled = std::max(r.max_err_settled, e);
      sum += static_cast<double>(e);
      ++n;
    }
    r.min_v = std::min(r.min_v, out.diag.v);
    r.max_v = std::max(r.max_v, out.diag.v);
    x = m.integrate(x, out.command, dt);
    last = out.command;
  }
  r.mean_err_settled = n ? static_cast<S>(sum / n) : S(0);
  r.final_pose = x.pose;
  return r;
}

/// A pose beside the path: at arc length s [m], `lateral` [m] to the left
/// of it and turned by `dtheta` [rad] from the path heading.
template <class S>
pathctl::Pose2<S> offset_pose(const pathctl::Polyline<S>& path, S s, S lateral, S dtheta) {
  const pathctl::PathPoint<S> q = path.at(s);
  return {q.x - std::sin(q.theta) * lateral, q.y + std::cos(q.theta) * lateral,
          pathctl::wrap_angle(q.theta + dtheta)};
}

}  // namespace pathctl_test
