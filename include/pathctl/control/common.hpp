// SPDX-License-Identifier: MIT
// pathctl - DEPRECATED forwarding header (pathctl 0.1.0): core/contract.hpp is the
// new place; this one goes away in 0.2.0 (see CHANGELOG.md).
// pathctl-forwarding-header
#pragma once

#include "pathctl/core/contract.hpp"
