// SPDX-License-Identifier: MIT
// pathctl examples - a note on stderr when a tool was built with the test
// command's flag (PATHCTL_TOOLS_OPTIMIZE, e.g. -O1): its results are the
// same, its wall times are not the documented ones.
#pragma once

#include <cstdio>

namespace pathctl_examples {

/// Print the note (nothing in a build with the build type's flags).
inline void print_build_note() {
#ifdef PATHCTL_TOOLS_OPTIMIZE_FLAG
  std::fprintf(stderr,
               "note: built with %s (PATHCTL_TOOLS_OPTIMIZE, the test command's build): the results are the same, "
               "the wall times are not the documented ones; reconfigure with -DPATHCTL_TOOLS_OPTIMIZE= and rebuild\n",
               PATHCTL_TOOLS_OPTIMIZE_FLAG);
#endif
}

}  // namespace pathctl_examples
