// SPDX-License-Identifier: MIT
// pathctl tests - helpers for the tests that use the simulator (kept out of
// test_support.hpp so that the other tests do not compile sim/).
#pragma once

#include "pathctl/sim/plant.hpp"
#include "test_support.hpp"

namespace pathctl_test {

/// An ideal plant of the test robot: no lag, delay or noise.
template <class Model>
pathctl::sim::PlantParams<Model> ideal_plant() {
  pathctl::sim::PlantParams<Model> p;
  p.truth = robot<Model>();
  return p;
}

}  // namespace pathctl_test
