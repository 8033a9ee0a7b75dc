// SPDX-License-Identifier: MIT
// pathctl - umbrella header: includes every public module of the library,
// in the layer order of docs/concepts.md (each folder includes only the
// folders above it, and detail/). sim/ is not included: it may allocate and
// print; include "pathctl/sim/sim.hpp" for it.
#pragma once

#include "pathctl/version.hpp"

#include "pathctl/core/angles.hpp"
#include "pathctl/core/contract.hpp"
#include "pathctl/core/scalar.hpp"
#include "pathctl/core/status.hpp"
#include "pathctl/core/types.hpp"

#include "pathctl/path/interface.hpp"
#include "pathctl/path/polyline.hpp"
#include "pathctl/path/shapes.hpp"
#include "pathctl/path/spline.hpp"
#include "pathctl/path/subpaths.hpp"

#include "pathctl/model/bicycle.hpp"
#include "pathctl/model/omni.hpp"
#include "pathctl/model/presets.hpp"
#include "pathctl/model/skid_steer.hpp"
#include "pathctl/model/unicycle.hpp"

#include "pathctl/world/clearance.hpp"
#include "pathctl/world/footprint.hpp"
#include "pathctl/world/obstacle_set.hpp"
#include "pathctl/world/occupancy_grid.hpp"

#include "pathctl/estimate/icr_ekf.hpp"
#include "pathctl/estimate/icr_fit.hpp"

#include "pathctl/speed/cruise.hpp"
#include "pathctl/speed/goal.hpp"
#include "pathctl/speed/hbz_speed.hpp"
#include "pathctl/speed/heuristic.hpp"
#include "pathctl/speed/obstacle_factor.hpp"
#include "pathctl/speed/policy.hpp"

#include "pathctl/control/ackermann_pid.hpp"
#include "pathctl/control/dwa.hpp"
#include "pathctl/control/hbz.hpp"
#include "pathctl/control/hbz_dynamic.hpp"
#include "pathctl/control/hbz_follow.hpp"
#include "pathctl/control/input_scaling.hpp"
#include "pathctl/control/ofc.hpp"
#include "pathctl/control/orth_exp.hpp"
#include "pathctl/control/pbr.hpp"
#include "pathctl/control/pid.hpp"
#include "pathctl/control/potential_field.hpp"
#include "pathctl/control/pure_pursuit.hpp"
#include "pathctl/control/slpinl.hpp"
#include "pathctl/control/stanley.hpp"

#include "pathctl/plan/grid_planner.hpp"
#include "pathctl/plan/local_planner.hpp"
#include "pathctl/plan/static_planner.hpp"

#include "pathctl/compose/planned_follower.hpp"
#include "pathctl/compose/target_follower.hpp"
