// SPDX-License-Identifier: MIT
// pathctl::sim - umbrella header of the simulator (plants, runner, metrics,
// scenarios, comparisons, SVG). Kept out of pathctl.hpp: sim/ allocates and
// does I/O, and firmware that only runs controllers need not compile it.
#pragma once

#include "pathctl/sim/adversarial.hpp"
#include "pathctl/sim/any_controller.hpp"
#include "pathctl/sim/calibration.hpp"
#include "pathctl/sim/comparison.hpp"
#include "pathctl/sim/parallel.hpp"
#include "pathctl/sim/plant.hpp"
#include "pathctl/sim/runner.hpp"
#include "pathctl/sim/scenarios.hpp"
#include "pathctl/sim/svg.hpp"
#include "pathctl/sim/world.hpp"
