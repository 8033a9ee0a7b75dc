// SPDX-License-Identifier: MIT
// pathctl - a law as the tuner sees it: its tunable gains and a factory
// from a gain vector. No NLopt here: the declarations (pathctl/tune/laws.hpp)
// serve the comparison tools with fixed gain vectors too; the search is in
// pathctl/tune/tune.hpp.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "pathctl/sim/any_controller.hpp"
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
};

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
