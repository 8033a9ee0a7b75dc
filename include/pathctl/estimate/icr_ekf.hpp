// SPDX-License-Identifier: MIT
// pathctl - IcrEkf: online estimation of the ICR coordinates of a
// skid-steered vehicle with an extended Kalman filter (thesis eq. 4.56, after
// Pentzer et al. 2014a).
//
// State x = [X, Y, theta, y_icr_r, y_icr_l, x_icr]. Kinematics without the
// alpha factors (eq. 4.55):
//   v_x = (V_l y_r - V_r y_l) / (y_r - y_l),  v_y = (V_r - V_l) x_icr / (y_r - y_l),
//   w   = (V_l - V_r) / (y_r - y_l);
// the ICR coordinates are random walks. The position rows are derived again
// from eq. 4.4: X' = v_x cos th - v_y sin th, Y' = v_x sin th + v_y cos th
// (eq. 4.56 prints "- v_y cos th" in the Y row, inconsistent with the
// rotation of eq. 4.4). The prediction integrates the constant body twist
// over dt exactly (SE(2) exponential); its Jacobian is obtained by forward
// automatic differentiation of that same integration, so it is exact too.
// Correction from the measured pose, with the heading innovation wrapped to
// [-pi, pi). The covariance is updated in Joseph form and symmetrised, which
// keeps it symmetric positive definite. Fixed-size Eigen types; no step
// allocates.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "pathctl/core/angles.hpp"
#include "pathctl/core/contract.hpp"
#include "pathctl/core/scalar.hpp"
#include "pathctl/core/status.hpp"
#include "pathctl/core/types.hpp"
#include "pathctl/core/validation.hpp"
#include "pathctl/detail/icr_kinematics.hpp"
#include "pathctl/detail/jet.hpp"
#include "pathctl/model/skid_steer.hpp"

namespace pathctl {

namespace detail {

/// The inverse of a symmetric positive definite 3 x 3 matrix A (its lower
/// triangle is read) from its Cholesky factor L (A = L L^T, A^-1 = L^-T
/// L^-1), written out: a fraction of the cost of Eigen's general
/// triangular solves at this size. False (and `inv` unspecified) when a
/// pivot is not positive or not finite: A is not positive definite.
template <class S>
inline bool spd_inverse3(const Eigen::Matrix<S, 3, 3>& A, Eigen::Matrix<S, 3, 3>& inv) noexcept {
  const S d0 = A(0, 0);
  if (!(d0 > S(0)) || !is_finite(d0)) return false;
  const S l00 = std::sqrt(d0);
  const S l10 = A(1, 0) / l00, l20 = A(2, 0) / l00;
  const S d1 = A(1, 1) - l10 * l10;
  if (!(d1 > S(0)) || !is_finite(d1)) return false;
  const S l11 = std::sqrt(d1);
  const S l21 = (A(2, 1) - l20 * l10) / l11;
  const S d2 = A(2, 2) - l20 * l20 - l21 * l21;
  if (!(d2 > S(0)) || !is_finite(d2)) return false;
  const S l22 = std::sqrt(d2);
  // M = L^-1 (lower triangular).
  const S m00 = S(1) / l00, m11 = S(1) / l11, m22 = S(1) / l22;
  const S m10 = -l10 * m00 * m11;
  const S m21 = -l21 * m11 * m22;
  const S m20 = -(l20 * m00 + l21 * m10) * m22;
  // A^-1 = M^T M.
  inv(0, 0) = m00 * m00 + m10 * m10 + m20 * m20;
  inv(1, 1) = m11 * m11 + m21 * m21;
  inv(2, 2) = m22 * m22;
  inv(0, 1) = inv(1, 0) = m10 * m11 + m20 * m21;
  inv(0, 2) = inv(2, 0) = m20 * m22;
  inv(1, 2) = inv(2, 1) = m21 * m22;
  return is_finite(inv(0, 0)) && is_finite(inv(0, 1)) && is_finite(inv(0, 2)) && is_finite(inv(1, 1)) &&
         is_finite(inv(1, 2)) && is_finite(inv(2, 2));
}

}  // namespace detail

/// Extended Kalman filter of pose and ICR parameters (thesis eq. 4.56): prediction from tread speeds, correction from the measured pose.
template <class S>
class IcrEkf {
 public:
  /// State vector [x, y, theta, y_icr_r, y_icr_l, x_icr] [m, m, rad, m, m, m].
  using Vec6 = Eigen::Matrix<S, 6, 1>;
  /// State covariance.
  using Mat6 = Eigen::Matrix<S, 6, 6>;
  /// Measurement vector (pose).
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  /// Measurement covariance.
  using Mat3 = Eigen::Matrix<S, 3, 3>;

  /// Filter parameters; defaults are those of the original implementation.
  struct Params {
    /// Initial ICR estimate: y_icr_r, y_icr_l, x_icr [m].
    S y_icr_r0{S(-0.45)};
    S y_icr_l0{S(0.45)};  ///< initial y_icr_l [m]
    S x_icr0{S(-0.004)};  ///< initial x_icr [m]
    /// Initial standard deviations (P0 = I in the original: 1 for each).
    S sigma0_pose{S(1)};      ///< [m] and [rad]
    S sigma0_icr{S(1)};       ///< [m]
    /// Process noise standard deviations per 0.02 s step (the original ran
    /// at 50 Hz); scaled by dt / 0.02 for other rates.
    S q_xy{S(0.1)};                    ///< [m]
    S q_theta{deg_to_rad(S(5))};       ///< [rad]
    S q_icr{S(0.001)};                 ///< [m]
    /// Measurement noise standard deviations.
    S r_xy{S(0.01)};                   ///< [m]
    S r_theta{deg_to_rad(S(1))};       ///< [rad]
    /// Physical bounds kept after every update: y_l - y_r >= min_track,
    /// |x_icr| <= max_abs_x_icr.
    S min_track{S(0.05)};     ///< [m]
    S max_abs_x_icr{S(2.0)};  ///< [m]

    /// Field-by-field check: the first field out of its documented range
    /// (static strings: firmware-safe).
    Validation validate() const noexcept {
      return detail::Validator("IcrEkf::Params")
          .finite("y_icr_r0", y_icr_r0)
          .finite("y_icr_l0", y_icr_l0)
          .finite("x_icr0", x_icr0)
          .positive("min_track", min_track)
          .that(y_icr_l0 - y_icr_r0 >= min_track, "y_icr_l0", y_icr_l0, "at least y_icr_r0 + min_track")
          .positive("sigma0_pose", sigma0_pose)
          .positive("sigma0_icr", sigma0_icr)
          .nonnegative("q_xy", q_xy)
          .nonnegative("q_theta", q_theta)
          .nonnegative("q_icr", q_icr)
          .positive("r_xy", r_xy)
          .positive("r_theta", r_theta)
          .positive("max_abs_x_icr", max_abs_x_icr)
          .result();
    }
    /// True when every field is finite and within its documented range (validate().ok()).
    bool valid() const noexcept { return validate().ok(); }
  };

  /// Filter state: mean and covariance.
  struct State {
    Vec6 x{Vec6::Zero()};  ///< estimate [x, y, theta, y_icr_r, y_icr_l, x_icr]
    Mat6 P{Mat6::Identity()};  ///< its covariance
    bool initialized{false};  ///< false until init()
  };

  /// A filter with the given noise and initial parameters.
  explicit IcrEkf(Params p = Params{}) noexcept : p_(p) {}
  /// The parameters.
  const Params& params() const noexcept { return p_; }

  /// A state at the measured pose with the initial ICR estimate.
  State init(const Pose2<S>& pose) const noexcept {
    State st;
    st.x << pose.x, pose.y, pose.theta, p_.y_icr_r0, p_.y_icr_l0, p_.x_icr0;
    st.P.setZero();
    st.P.diagonal() << sq(p_.sigma0_pose), sq(p_.sigma0_pose), sq(p_.sigma0_pose), sq(p_.sigma0_icr),
        sq(p_.sigma0_icr), sq(p_.sigma0_icr);
    st.initialized = true;
    return st;
  }

  /// Prediction with the tread speeds [m/s] applied during the last dt [s].
  /// Returns Status::invalid_input and leaves the state as it was when dt is
  /// outside [dt_min, dt_max] or the tread speeds are not finite (a stalled
  /// loop must not inflate the covariance by dt / 0.02 for a 1e9 s gap).
  Status predict(State& st, const TreadSpeeds<S>& treads, S dt) const noexcept {
    if (!(dt >= dt_min<S>() && dt <= dt_max<S>()) || !all_finite(treads.left, treads.right)) {
      return Status::invalid_input;
    }
    using J = detail::Jet<S, 6>;
    std::array<J, 6> xs;
    for (std::size_t i = 0; i < 6; ++i) xs[i] = J::variable(st.x(static_cast<Eigen::Index>(i)), i);
    const std::array<J, 3> next = transition(xs, treads, dt);
    // F = [[A, B], [0, I]]: only the pose rows (Ft = F's top three rows)
    // depend on the state. With Ft P = [M, N] (3 x 6),
    //   F P F^T = [[Ft P Ft^T, N], [N^T, P22]],
    // so only the pose rows and columns change: 162 products instead of
    // the 432 of two dense 6 x 6 products.
    Eigen::Matrix<S, 3, 6> Ft;
    for (int r = 0; r < 3; ++r) {
      st.x(r) = next[static_cast<std::size_t>(r)].v;
      for (int c = 0; c < 6; ++c) Ft(r, c) = next[static_cast<std::size_t>(r)].d[static_cast<std::size_t>(c)];
    }
    st.x(2) = wrap_angle(st.x(2));
    const S k = dt / S(0.02);
    // Coefficient-based products (lazyProduct): what Eigen picks at run
    // time for these sizes anyway, without instantiating its blocked GEMM,
    // whose AVX-512 code draws -Wmaybe-uninitialized from GCC 12 at -O3
    // -march=native in every file that includes this header.
    const Eigen::Matrix<S, 3, 6> FtP = Ft.lazyProduct(st.P);
    const Mat3 top = FtP.lazyProduct(Ft.transpose());
    st.P.template topRightCorner<3, 3>() = FtP.template rightCols<3>();
    st.P.template bottomLeftCorner<3, 3>() = FtP.template rightCols<3>().transpose();
    st.P.template topLeftCorner<3, 3>() = (top + top.transpose()) * S(0.5);
    Vec6 q;
    q << sq(p_.q_xy), sq(p_.q_xy), sq(p_.q_theta), sq(p_.q_icr), sq(p_.q_icr), sq(p_.q_icr);
    st.P.diagonal() += q * k;
    return Status::ok;
  }

  /// Correction with a measured pose. Returns Status::numerical_error (and
  /// leaves the state unchanged) when the innovation covariance is singular.
  Status update(State& st, const Pose2<S>& z) const noexcept {
    Vec3 innov;
    innov << z.x - st.x(0), z.y - st.x(1), angle_diff(z.theta, st.x(2));
    Mat3 R = Mat3::Zero();
    R.diagonal() << sq(p_.r_xy), sq(p_.r_xy), sq(p_.r_theta);
    const Mat3 Sm = st.P.template topLeftCorner<3, 3>() + R;
    // S is symmetric positive definite for a valid filter (P positive
    // semi-definite, R positive); its inverse from a Cholesky factor, whose
    // failure is the singular case.
    Mat3 Sinv;
    if (!detail::spd_inverse3(Sm, Sinv)) return Status::numerical_error;
    // K = P H^T S^-1 with H = [I 0]: P H^T is the first three columns of P.
    const Eigen::Matrix<S, 6, 3> PHt = st.P.template leftCols<3>();
    const Eigen::Matrix<S, 6, 3> K = PHt.lazyProduct(Sinv);
    if (!K.allFinite()) return Status::numerical_error;
    st.x += K * innov;
    st.x(2) = wrap_angle(st.x(2));
    // Joseph form, P = (I - K H) P (I - K H)^T + K R K^T, from H's
    // structure: (I - K H) P = P - K P_top (P_top = H P, the first three
    // rows), and X (I - K H)^T = X - X_left K^T (X_left = X H^T, the first
    // three columns); R is diagonal. 324 products instead of 594.
    const Mat6 IKHP = st.P - K.lazyProduct(st.P.template topRows<3>());
    const Eigen::Matrix<S, 6, 3> KR = K * R.diagonal().asDiagonal();
    st.P = IKHP - IKHP.template leftCols<3>().lazyProduct(K.transpose()) + KR.lazyProduct(K.transpose());
    symmetrize(st.P);
    enforce_bounds(st);
    return Status::ok;
  }

  /// The estimated ICR parameters (alpha = 1, the model of eq. 4.55).
  IcrParams<S> icr(const State& st) const noexcept {
    return {st.x(5), st.x(4), st.x(3), S(1), S(1)};
  }

  /// Exact discrete transition of the pose for constant treads over dt,
  /// on jets so that the Jacobian comes with it. Public for tests.
  template <class T>
  static std::array<T, 3> transition(const std::array<T, 6>& x, const TreadSpeeds<S>& t, S dt) noexcept {
    const T one(S(1));
    return detail::icr_step<T, S>(x[0], x[1], x[2], x[5], x[4], x[3], one, one, t.left, t.right, dt);
  }

 private:
  // Exactly symmetric: the sum is evaluated before P is written (assigned
  // lazily, P(j, i) would be read after P(i, j) had been overwritten, and
  // the result was only nearly symmetric).
  static void symmetrize(Mat6& P) noexcept { P = ((P + P.transpose()) * S(0.5)).eval(); }

  void enforce_bounds(State& st) const noexcept {
    S& yr = st.x(3);
    S& yl = st.x(4);
    if (yl - yr < p_.min_track) {
      const S mid = (yl + yr) / S(2);
      yl = mid + p_.min_track / S(2);
      yr = mid - p_.min_track / S(2);
    }
    st.x(5) = clamp(st.x(5), -p_.max_abs_x_icr, p_.max_abs_x_icr);
  }

  Params p_;
};

}  // namespace pathctl
