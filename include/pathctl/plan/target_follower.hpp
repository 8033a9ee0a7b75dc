// SPDX-License-Identifier: MIT
// pathctl - DEPRECATED forwarding header (pathctl 0.2): compose/target_follower.hpp is the
// new place; this one goes away in 0.3 (see CHANGELOG.md).
// pathctl-forwarding-header
#pragma once

#include "pathctl/compose/target_follower.hpp"
