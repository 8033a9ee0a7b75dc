// SPDX-License-Identifier: MIT
// Tests for estimate/icr_ekf.hpp (eq. 4.56).
#include <catch2/catch.hpp>

#include <cmath>

#include "pathctl/sim/sim.hpp"
#include "test_support.hpp"

using namespace pathctl;
using pathctl_test::Rng;

namespace {

// Drive a simulated skid-steer with known ICR (alpha = 1, the EKF's model)
// with tread speeds `treads(t)`, feed the EKF with encoder speeds and noisy
// poses; return the final estimate and filter state.
template <class S, class F>
std::pair<IcrParams<S>, typename IcrEkf<S>::State> drive(const IcrParams<S>& truth, F treads, S seconds,
                                                          std::uint64_t seed) {
  sim::PlantParams<SkidSteer<S>> pp;
  pp.truth = SkidSteer<S>(truth, {S(3), S(4)});
  pp.with_lag(S(0.1));
  pp.pose_sigma_xy = S(0.01);
  pp.pose_sigma_theta = S(0.005);
  pp.twist_sigma_v = S(0.01);
  pp.seed = seed;
  auto plant = sim::Plant<SkidSteer<S>>::create(pp, {}, S(0.02)).value();
  const IcrEkf<S> ekf;
  auto st = ekf.init(plant.measured().pose);
  const int n = static_cast<int>(seconds / S(0.02));
  for (int k = 0; k < n; ++k) {
    plant.step(treads(S(0.02) * S(k)));
    const auto o = plant.observe();
    ekf.predict(st, {o.wheels.left, o.wheels.right}, S(0.02));
    REQUIRE(ekf.update(st, o.pose) == Status::ok);
    REQUIRE(st.x.allFinite());
    REQUIRE(st.P.allFinite());
  }
  return {ekf.icr(st), st};
}

}  // namespace

TEMPLATE_TEST_CASE("IcrEkf transition Jacobian equals finite differences", "[ekf][derivatives]", float, double) {
  using S = TestType;
  Rng rng(80);
  for (int i = 0; i < pathctl_test::count(50); ++i) {
    std::array<double, 6> x{double(rng.uniform<S>(-3, 3)), double(rng.uniform<S>(-3, 3)), double(rng.uniform<S>(-3, 3)),
                            double(rng.uniform<S>(S(-0.6), S(-0.3))), double(rng.uniform<S>(S(0.3), S(0.6))),
                            double(rng.uniform<S>(S(-0.5), S(0.5)))};
    const TreadSpeeds<double> t{double(rng.uniform<S>(-2, 2)), double(rng.uniform<S>(-2, 2))};
    const double dt = 0.02 * (1 + i % 5);
    using J = detail::Jet<double, 6>;
    std::array<J, 6> xj;
    for (std::size_t k = 0; k < 6; ++k) xj[k] = J::variable(x[k], k);
    const auto f = IcrEkf<double>::transition(xj, t, dt);
    for (std::size_t c = 0; c < 6; ++c) {
      const double h = 1e-6;
      auto xp = x, xm = x;
      xp[c] += h;
      xm[c] -= h;
      const auto fp = IcrEkf<double>::transition(xp, t, dt);
      const auto fm = IcrEkf<double>::transition(xm, t, dt);
      for (std::size_t r = 0; r < 3; ++r) {
        REQUIRE(f[r].d[c] == Approx((fp[r] - fm[r]) / (2 * h)).margin(1e-6));
      }
    }
    // The position rows are eq. 4.4 with the corrected sign: for small dt,
    // Y' = v_x sin th + v_y cos th.
    const double d = x[3] - x[4];
    const double vx = (t.left * x[3] - t.right * x[4]) / d, vy = (t.right - t.left) * x[5] / d;
    const auto small = IcrEkf<double>::transition(x, t, 1e-7);
    REQUIRE((small[1] - x[1]) / 1e-7 == Approx(vx * std::sin(x[2]) + vy * std::cos(x[2])).margin(1e-5));
    REQUIRE((small[0] - x[0]) / 1e-7 == Approx(vx * std::cos(x[2]) - vy * std::sin(x[2])).margin(1e-5));
  }
}

TEST_CASE("IcrEkf converges to the true ICR coordinates", "[ekf][convergence]") {
  // Curving both ways at varying speed for 120 s.
  for (const IcrParams<double>& truth :
       {IcrParams<double>{0.25, 0.42, -0.38, 1, 1}, IcrParams<double>{-0.1, 0.35, -0.5, 1, 1},
        IcrParams<double>{0.5, 0.7, -0.65, 1, 1}}) {
    auto treads = [](double t) { return TreadSpeeds<double>{0.8 + 0.6 * std::sin(0.3 * t), 0.8 + 0.6 * std::cos(0.21 * t)}; };
    const auto r = drive<double>(truth, treads, 120.0, pathctl_test::seed());
    INFO("truth " << truth.x_icr << " " << truth.y_icr_l << " " << truth.y_icr_r << " estimate " << r.first.x_icr
                  << " " << r.first.y_icr_l << " " << r.first.y_icr_r);
    // Stated tolerance: 0.03 m on each coordinate after 120 s.
    REQUIRE(r.first.x_icr == Approx(truth.x_icr).margin(0.03));
    REQUIRE(r.first.y_icr_l == Approx(truth.y_icr_l).margin(0.03));
    REQUIRE(r.first.y_icr_r == Approx(truth.y_icr_r).margin(0.03));
    // Covariance symmetric positive definite.
    const auto& P = r.second.P;
    REQUIRE((P - P.transpose()).cwiseAbs().maxCoeff() < 1e-12);
    Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt(P);
    REQUIRE(llt.info() == Eigen::Success);
  }
}

TEST_CASE("IcrEkf stays bounded when driving straight (poorly observable)", "[ekf]") {
  const IcrParams<double> truth{0.25, 0.42, -0.38, 1, 1};
  auto straight = [](double) { return TreadSpeeds<double>{1.2, 1.2}; };
  const auto r = drive<double>(truth, straight, 120.0, pathctl_test::seed() + 1);
  const IcrEkf<double> ekf;
  // Finite, within the physical bounds, track at least min_track.
  REQUIRE(r.first.y_icr_l - r.first.y_icr_r >= ekf.params().min_track - 1e-12);
  REQUIRE(std::abs(r.first.x_icr) <= ekf.params().max_abs_x_icr);
  REQUIRE(std::abs(r.first.y_icr_l) < 2.0);
  REQUIRE(std::abs(r.first.y_icr_r) < 2.0);
  // The filter knows it does not know: the ICR variances did not shrink
  // much below their initial value (1 m^2).
  REQUIRE(r.second.P(5, 5) > 0.1);
}

TEST_CASE("IcrEkf wraps the heading innovation", "[ekf]") {
  const IcrEkf<double> ekf;
  auto st = ekf.init({0, 0, 3.1});
  for (int k = 0; k < 20; ++k) REQUIRE(ekf.update(st, {0, 0, 3.1}) == Status::ok);
  const double before = st.x(2);
  // A measured heading 0.083 rad away, across -pi, is a small innovation:
  // the estimate moves towards it by less than that, instead of by 2 pi.
  REQUIRE(ekf.update(st, {0, 0, -3.1}) == Status::ok);
  REQUIRE(std::abs(angle_diff(st.x(2), before)) < 0.084);
  REQUIRE(angle_diff(st.x(2), before) > 0.001);  // towards the measurement, across the wrap
  REQUIRE(std::abs(st.x(2)) <= 3.1416);
}
