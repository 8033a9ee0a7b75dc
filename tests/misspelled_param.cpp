// SPDX-License-Identifier: MIT
// Must NOT compile: "gama" is not a parameter of Hbz (it is gains.gamma).
// Built by the test misspelled_parameter_does_not_compile, which expects the
// build to fail. The correct spelling below it compiles (checked by
// test_hbz), so the failure can only come from the misspelling.
#include "pathctl/pathctl.hpp"

int main() {
  pathctl::Hbz<pathctl::SkidSteer<double>>::Params p;
  p.gains.gama = 8.0;
  return static_cast<int>(p.gains.gamma);
}
