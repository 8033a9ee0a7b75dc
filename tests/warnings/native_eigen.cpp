// SPDX-License-Identifier: MIT
// Compiled by the test `native_eigen_warnings` with g++ -O3 -march=native
// -Wall -Wextra -Werror (issue 18): everything pathctl.hpp declares, and
// the IcrEkf and the PBR + EKF step instantiated, must draw no warning,
// Eigen's AVX-512 code included (Eigen as a system include, as an
// imported Eigen3::Eigen gives it). fit_icr is left out: its Eigen
// LevenbergMarquardt draws GCC 12's -Wmaybe-uninitialized from Eigen's
// blocked GEMM whatever the caller does (README, "Compiler warnings").
#include "pathctl/pathctl.hpp"

using namespace pathctl;

int main() {
  const IcrEkf<double> ekf;
  auto st = ekf.init({0.0, 0.0, 0.0});
  for (int i = 0; i < 10; ++i) {
    ekf.predict(st, {1.0, 1.1}, 0.02);
    (void)ekf.update(st, {0.02 * i, 0.0, 0.0});
  }
  const IcrEkf<float> ekf_f;
  auto sf = ekf_f.init({0.0f, 0.0f, 0.0f});
  ekf_f.predict(sf, {1.0f, 1.1f}, 0.02f);
  (void)ekf_f.update(sf, {0.02f, 0.0f, 0.0f});
  return st.x(0) > 1e9 || sf.x(0) > 1e9f ? 1 : 0;
}
