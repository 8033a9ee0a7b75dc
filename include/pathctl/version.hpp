// SPDX-License-Identifier: MIT
// pathctl - version. The version lives here and only here: CMakeLists.txt
// reads it from this file (project(pathctl VERSION ...)), the package
// version file is generated from it, and the test `changelog_version`
// checks that CHANGELOG.md's newest release is this version. Shipped as a
// plain header so that copying include/ into a firmware tree is enough.
#pragma once

#define PATHCTL_VERSION_MAJOR 0
#define PATHCTL_VERSION_MINOR 1
#define PATHCTL_VERSION_PATCH 0
#define PATHCTL_VERSION_STRING "0.1.0"

namespace pathctl {
/// Library version as "major.minor.patch".
inline constexpr const char* version() noexcept { return PATHCTL_VERSION_STRING; }
}  // namespace pathctl
