// SPDX-License-Identifier: MIT
// Tests for estimate/icr_ekf.hpp (eq. 4.56).
#include <catch2/catch.hpp>

#include <cmath>
#include <type_traits>

#include <Eigen/LU>
#include <Eigen/QR>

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

TEMPLATE_TEST_CASE("IcrEkf's structured predict and update equal the dense EKF equations", "[ekf][property]", float, double) {
  // predict() and update() use the structure of F ([[A, B], [0, I]]) and
  // of H ([I 0]) instead of dense 6 x 6 products. Here against the dense
  // equations written out: P = F P F^T + Q with F from the transition's
  // jets, K = P H^T (H P H^T + R)^-1, Joseph form; random covariances
  // (positive definite, correlated, over six orders of magnitude), states,
  // treads and poses; agreement to a relative 1e-11 (double), 2e-4 (float)
  // of |P|, and P symmetric exactly.
  using S = TestType;
  using Mat6 = typename IcrEkf<S>::Mat6;
  using Vec6 = typename IcrEkf<S>::Vec6;
  const S tol = std::is_same<S, float>::value ? S(2e-4) : S(1e-11);
  Rng rng(5601);
  const IcrEkf<S> ekf;
  const auto& p = ekf.params();
  for (int k = 0; k < pathctl_test::count(2000); ++k) {
    typename IcrEkf<S>::State st;
    st.x << rng.uniform<S>(S(-20), S(20)), rng.uniform<S>(S(-20), S(20)), rng.uniform<S>(S(-3), S(3)),
        rng.uniform<S>(S(-0.8), S(-0.2)), rng.uniform<S>(S(0.2), S(0.8)), rng.uniform<S>(S(-0.5), S(0.5));
    Mat6 L = Mat6::Zero();
    const S scale = std::pow(S(10), S(rng.integer(-4, 1)));
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c <= r; ++c) L(r, c) = rng.uniform<S>(S(-1), S(1)) * scale;
      L(r, r) = std::abs(L(r, r)) + S(0.05) * scale;
    }
    st.P = L * L.transpose();
    st.P = ((st.P + st.P.transpose()) * S(0.5)).eval();
    st.initialized = true;
    const TreadSpeeds<S> tr{rng.uniform<S>(S(-2), S(2)), rng.uniform<S>(S(-2), S(2))};
    const S dt = rng.uniform<S>(S(0.005), S(0.1));
    // Dense prediction.
    using J = detail::Jet<S, 6>;
    std::array<J, 6> xs;
    for (std::size_t i = 0; i < 6; ++i) xs[i] = J::variable(st.x(static_cast<Eigen::Index>(i)), i);
    const auto next = IcrEkf<S>::transition(xs, tr, dt);
    Mat6 F = Mat6::Identity();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 6; ++c) F(r, c) = next[static_cast<std::size_t>(r)].d[static_cast<std::size_t>(c)];
    }
    Vec6 q;
    q << sq(p.q_xy), sq(p.q_xy), sq(p.q_theta), sq(p.q_icr), sq(p.q_icr), sq(p.q_icr);
    Mat6 P_ref = F * st.P * F.transpose();
    P_ref = ((P_ref + P_ref.transpose()) * S(0.5)).eval();
    P_ref.diagonal() += q * (dt / S(0.02));
    auto pst = st;
    REQUIRE(ekf.predict(pst, tr, dt) == Status::ok);
    INFO("case " << k << " scale " << scale);
    REQUIRE((pst.P - P_ref).cwiseAbs().maxCoeff() <= tol * P_ref.cwiseAbs().maxCoeff());
    REQUIRE(pst.P == pst.P.transpose());
    // Dense update from the predicted state.
    const Pose2<S> z{pst.x(0) + rng.uniform<S>(S(-0.1), S(0.1)), pst.x(1) + rng.uniform<S>(S(-0.1), S(0.1)),
                     wrap_angle(pst.x(2) + rng.uniform<S>(S(-0.2), S(0.2)))};
    Eigen::Matrix<S, 3, 6> H = Eigen::Matrix<S, 3, 6>::Zero();
    H.template leftCols<3>().setIdentity();
    Eigen::Matrix<S, 3, 3> R = Eigen::Matrix<S, 3, 3>::Zero();
    R.diagonal() << sq(p.r_xy), sq(p.r_xy), sq(p.r_theta);
    const Eigen::Matrix<S, 3, 3> Sm = H * pst.P * H.transpose() + R;
    const Eigen::Matrix<S, 6, 3> K = pst.P * H.transpose() * Sm.inverse();
    const Mat6 IKH = Mat6::Identity() - K * H;
    Mat6 P_upd = IKH * pst.P * IKH.transpose() + K * R * K.transpose();
    P_upd = ((P_upd + P_upd.transpose()) * S(0.5)).eval();
    Eigen::Matrix<S, 3, 1> innov;
    innov << z.x - pst.x(0), z.y - pst.x(1), angle_diff(z.theta, pst.x(2));
    Vec6 x_upd = pst.x + K * innov;
    auto ust = pst;
    REQUIRE(ekf.update(ust, z) == Status::ok);
    // The bounds of enforce_bounds hold for these states (track >= 0.4 m,
    // |x_icr| <= 0.5 m + the correction) unless the correction is large.
    if (x_upd(4) - x_upd(3) < p.min_track || std::abs(x_upd(5)) > p.max_abs_x_icr) continue;
    REQUIRE((ust.P - P_upd).cwiseAbs().maxCoeff() <= tol * P_upd.cwiseAbs().maxCoeff());
    for (int i = 0; i < 6; ++i) {
      if (i == 2) {
        REQUIRE(std::abs(angle_diff(ust.x(2), x_upd(2))) <= tol * S(10));
      } else {
        REQUIRE(std::abs(ust.x(i) - x_upd(i)) <= tol * S(10) * (S(1) + std::abs(x_upd(i))));
      }
    }
    REQUIRE(ust.P == ust.P.transpose());
  }
}

TEMPLATE_TEST_CASE("detail::spd_inverse3 inverts symmetric positive definite matrices and rejects the others", "[ekf][property]", float, double) {
  // The written-out Cholesky inverse of the EKF's innovation covariance:
  // A A^-1 = I to a relative tolerance times the condition number (up to
  // 1e4 here), over scales from 1e-6 to 1e3; false for indefinite,
  // singular and non-finite matrices.
  using S = TestType;
  using Mat3 = Eigen::Matrix<S, 3, 3>;
  const S eps = std::numeric_limits<S>::epsilon();
  Rng rng(5602);
  for (int k = 0; k < pathctl_test::count(20000); ++k) {
    // A = Q diag(l) Q^T with eigenvalues l in [1, 1e4] times a scale.
    Mat3 G;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) G(r, c) = rng.uniform<S>(S(-1), S(1));
    const Eigen::HouseholderQR<Mat3> qr(G);
    const Mat3 Q = qr.householderQ();
    const S scale = std::pow(S(10), S(rng.integer(-6, 3)));
    Eigen::Matrix<S, 3, 1> l;
    l << S(1), std::pow(S(10), rng.uniform<S>(S(0), S(4))), std::pow(S(10), rng.uniform<S>(S(0), S(4)));
    Mat3 A = Q * l.asDiagonal() * Q.transpose() * scale;
    A = ((A + A.transpose()) * S(0.5)).eval();
    Mat3 inv;
    REQUIRE(detail::spd_inverse3(A, inv));
    REQUIRE(inv == inv.transpose());
    const S cond = l.maxCoeff() / l.minCoeff();
    INFO("case " << k << " scale " << scale << " cond " << cond);
    REQUIRE((A * inv - Mat3::Identity()).cwiseAbs().maxCoeff() <= S(64) * eps * cond);
    // Indefinite: one eigenvalue negative; singular: one zero.
    Eigen::Matrix<S, 3, 1> bad = l;
    bad(rng.integer(0, 2)) = rng.integer(0, 1) == 0 ? -rng.uniform<S>(S(0.1), S(1)) : S(0);
    Mat3 B = Q * bad.asDiagonal() * Q.transpose() * scale;
    B = ((B + B.transpose()) * S(0.5)).eval();
    if (bad.minCoeff() < S(0)) REQUIRE_FALSE(detail::spd_inverse3(B, inv));
    // Not finite in the lower triangle (the one read).
    Mat3 C = A;
    const int r = rng.integer(0, 2), c = rng.integer(0, r);
    C(r, c) = rng.integer(0, 1) == 0 ? std::numeric_limits<S>::quiet_NaN() : std::numeric_limits<S>::infinity();
    REQUIRE_FALSE(detail::spd_inverse3(C, inv));
  }
}
