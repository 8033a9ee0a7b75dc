// SPDX-License-Identifier: MIT
// PATHCTL_FLOAT_SHAPE_MATH (the firmware option, defined for this whole test
// binary): float paths evaluate the lemniscate and the sine in float. The
// samples must stay on the curve and uniform in arc length to within float
// accuracy, against the same shapes in double.
#define PATHCTL_FLOAT_SHAPE_MATH
#include <catch2/catch.hpp>

#include <cmath>
#include <type_traits>

#include "pathctl/path/shapes.hpp"

using namespace pathctl;

static_assert(std::is_same<shapes::detail::shape_math_t<float>, float>::value, "float math for float paths");
static_assert(std::is_same<shapes::detail::shape_math_t<double>, double>::value, "double paths stay in double");

namespace {
template <class F, class D>
void require_close(const F& f, const D& d, double pos_tol, double kappa_tol) {
  REQUIRE(f.size() == d.size());
  CHECK(std::abs(double(f.length()) - d.length()) < pos_tol);
  double worst = 0, worst_k = 0;
  for (Index i = 0; i < f.size(); ++i) {
    const auto a = f.vertex(i);
    const auto b = d.vertex(i);
    worst = std::max(worst, std::hypot(double(a.x) - b.x, double(a.y) - b.y));
    worst_k = std::max(worst_k, std::abs(double(a.kappa) - b.kappa));
  }
  CHECK(worst < pos_tol);
  CHECK(worst_k < kappa_tol);
}
}  // namespace

TEST_CASE("float shape math: the lemniscate and the sine agree with double to float accuracy", "[shapes]") {
  // 40 m and 120 m lemniscate laps (the firmware's is 40 m), 2 laps.
  for (double lap : {40.0, 120.0}) {
    const auto f = shapes::lemniscate<float>(float(lap), 2).value();
    const auto d = shapes::lemniscate<double>(lap, 2).value();
    require_close(f, d, 1e-4, 1e-5);
  }
  const auto f = shapes::sine<float>(1.0f, 10.0f, 60.0f).value();
  const auto d = shapes::sine<double>(1.0, 10.0, 60.0).value();
  require_close(f, d, 1e-4, 1e-5);
}
