// SPDX-License-Identifier: MIT
// pathctl - a law as the tuner sees it: its tunable gains and a factory
// from a gain vector; the yaw-rate smoothness every law is held to. No NLopt here: the declarations (pathctl/tune/laws.hpp)
// serve the comparison tools with fixed gain vectors too; the search is in
// pathctl/tune/tune.hpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "pathctl/sim/any_controller.hpp"
#include "pathctl/sim/runner.hpp"
#include "pathctl/sim/scenarios.hpp"

namespace pathctl {
namespace tune {

/// One tunable gain of a law.
struct Gain {
  std::string name;      ///< the Params field it sets, e.g. "gains.zeta"
  double lo{0};          ///< lower bound (the field's unit)
  double hi{1};          ///< upper bound (the field's unit), > lo
  bool log_scale{true};  ///< searched in log(value) (then lo > 0): for gains that span decades
  double initial{0};     ///< the published default, evaluated first (within [lo, hi])

  /// Where `value` lies in the range, in the searched scale: 0 at lo, 1 at hi
  /// (clamped to [0, 1]).
  double unit(double value) const {
    const double u = log_scale ? std::log(value / lo) / std::log(hi / lo) : (value - lo) / (hi - lo);
    return std::clamp(u, 0.0, 1.0);
  }
  /// The gain value at unit coordinate u in [0, 1] (clamped), the inverse of unit().
  double value(double u) const {
    const double t = std::clamp(u, 0.0, 1.0);
    return log_scale ? lo * std::pow(hi / lo, t) : lo + t * (hi - lo);
  }
};

/// Smoothness of a run's commanded yaw rate: (mean |w_k - w_{k-1}| [rad/s
/// per period], fraction of periods with |w| >= 0.99 max_omega [-]).
template <class S>
std::pair<double, double> yaw_smoothness(const std::vector<sim::TraceRow<S>>& trace, double max_omega) {
  double steps = 0, saturated = 0;
  for (std::size_t i = 1; i < trace.size(); ++i) {
    steps += std::abs(double(trace[i].omega_cmd) - double(trace[i - 1].omega_cmd));
    saturated += std::abs(double(trace[i].omega_cmd)) >= 0.99 * max_omega ? 1.0 : 0.0;
  }
  const double n = double(std::max<std::size_t>(1, trace.size() > 0 ? trace.size() - 1 : 0));
  return {steps / n, saturated / n};
}

/// A law as the tuner sees it: its gains and how to build it from them.
template <class Model>
struct Law {
  std::string name;         ///< display name
  std::vector<Gain> gains;  ///< the tunable gains, in the order of the gain vectors
  /// Builds the controller for a scenario, a commanded speed [m/s] and gain
  /// values (in the order of `gains`).
  std::function<sim::AnyController<Model>(const sim::Scenario<Model>&, double, const std::vector<double>&)> make;
};

}  // namespace tune
}  // namespace pathctl
