// SPDX-License-Identifier: MIT
// pathctl::sim - Plant: a simulated robot that is harder to drive than its
// kinematic model.
//
// On top of the exact kinematics of a model (with *true* parameters that may
// differ from the controller's), a plant adds, in this order each control
// period:
//   1. a command delay of N control periods (a FIFO of commands),
//   2. actuator saturation per channel (tread/wheel speed, steering angle),
//   3. a first-order lag per channel, du/dt = (u_cmd - u) / tau, together with
//      a rate limit per channel (acceleration, steering rate),
//   4. integration with `substeps` exact steps per period, the lagged
//      actuator value held constant within a substep,
//   5. for SkidSteer, optional speed-dependent slip (below),
//   6. measurement: seeded Gaussian noise on pose and body twist, and pose
//      jumps (a localization error that lasts for a while).
// The plant reports the true pose (for metrics) and the measured one (for the
// controller). sim/ may allocate and is not bound by the rules of a step.
//
// Speed-dependent slip (SkidSteer only). Lateral acceleration a = |v_x omega|
// moves the ICRs outwards and backwards, as tread slip grows with the
// centripetal force:
//   x_icr' = x_icr + slip_x a,
//   y_icr_l' = y_icr_l (1 + slip_y a),  y_icr_r' = y_icr_r (1 + slip_y a),
// with slip_x [s^2] and slip_y [s^2/m] (both 0 by default), a taken from the
// previous substep so the update is explicit.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "pathctl/core/contract.hpp"
#include "pathctl/core/status.hpp"
#include "pathctl/core/types.hpp"
#include "pathctl/model/skid_steer.hpp"
#include "pathctl/model/unicycle.hpp"

namespace pathctl {
namespace sim {

/// A localization error: from `start` [s] for `duration` [s] the measured
/// pose is offset by `offset` (world frame) [m, m, rad].
template <class S>
struct PoseJump {
  S start{0};  ///< start time [s]
  S duration{0};  ///< duration [s]
  Pose2<S> offset{};  ///< offset added to the measured pose [m, m, rad]
};

/// From `time` [s] on, the plant's true model is `truth` (a terrain change).
template <class Model>
struct TruthChange {
  typename Model::Scalar time{0};  ///< time of the change [s]
  Model truth{};  ///< the true model from then on
};

/// Everything that makes a plant differ from its nominal model.
template <class Model>
struct PlantParams {
  /// Scalar type (float or double).
  using S = typename Model::Scalar;
  /// Number of command channels.
  static constexpr int N = Model::Command::channels;

  Model truth{};                 ///< the true model (terrain parameters, limits)
  std::array<S, N> tau{};        ///< first-order lag per channel [s], >= 0 (0 = none)
  int delay_periods{0};          ///< command delay in control periods, >= 0
  int substeps{10};              ///< integration substeps per control period, >= 1
  S pose_sigma_xy{0};            ///< measured position noise, standard deviation [m]
  S pose_sigma_theta{0};         ///< measured heading noise [rad]
  S twist_sigma_v{0};            ///< measured velocity noise [m/s]
  S twist_sigma_omega{0};        ///< measured yaw-rate noise [rad/s]
  std::uint64_t seed{1};         ///< noise seed; the same seed gives the same run
  std::vector<PoseJump<S>> jumps;  ///< localization jumps
  S slip_x{0};                   ///< SkidSteer slip: x_icr growth per m/s^2 [s^2]
  S slip_y{0};                   ///< SkidSteer slip: relative y_icr growth per m/s^2 [s^2/m]
  std::vector<TruthChange<Model>> changes;  ///< terrain changes in time order (the last one started applies)

  /// Set the same lag for every channel.
  PlantParams& with_lag(S t) {
    tau.fill(t);
    return *this;
  }

  /// Field-by-field check (static messages, like every Params): the true
  /// model (a default-constructed one is no robot), lags, delay, substeps,
  /// noise, slip, pose jumps and terrain changes (in time order).
  Validation validate() const noexcept {
    pathctl::detail::Validator v("PlantParams");
    v.sub("truth", truth.validate());
    for (int i = 0; i < N; ++i) v.nonnegative("tau", tau[static_cast<std::size_t>(i)]);
    v.that(delay_periods >= 0, "delay_periods", delay_periods, ">= 0")
        .that(substeps >= 1, "substeps", substeps, ">= 1")
        .nonnegative("pose_sigma_xy", pose_sigma_xy)
        .nonnegative("pose_sigma_theta", pose_sigma_theta)
        .nonnegative("twist_sigma_v", twist_sigma_v)
        .nonnegative("twist_sigma_omega", twist_sigma_omega)
        .nonnegative("slip_x", slip_x)
        .nonnegative("slip_y", slip_y);
    for (const auto& j : jumps) {
      v.finite("jumps.start", j.start)
          .nonnegative("jumps.duration", j.duration)
          .that(j.offset.is_finite(), "jumps.offset", j.offset.x + j.offset.y + j.offset.theta, "finite");
    }
    for (std::size_t i = 0; i < changes.size(); ++i) {
      v.finite("changes.time", changes[i].time)
          .that(i == 0 || changes[i].time >= changes[i - 1].time, "changes.time", changes[i].time,
                "in time order (>= the previous change's)")
          .sub("changes.truth", changes[i].truth.validate());
    }
    return v.result();
  }
  /// validate() as an Error with a message naming the field (host code).
  Error check() const { return to_error(validate()); }
};

/// What the robot's sensors report.
template <class S>
struct Measurement {
  Pose2<S> pose{};    ///< measured pose [m, m, rad]
  Twist2<S> twist{};  ///< measured body twist [m/s, m/s, rad/s]
  S steering{0};      ///< measured steering angle [rad] (car-like)
  WheelObservation<S> wheels{};  ///< wheel/tread encoder speeds (skid-steer, unicycle)
};

/// The controller's Observation of a measurement `m` with control period
/// `dt` [s] (every plant hands its sensors to a controller this way).
template <class S>
Observation<S> observation_of(const Measurement<S>& m, S dt) noexcept {
  Observation<S> o;
  o.pose = m.pose;
  o.twist = m.twist;
  o.steering = m.steering;
  o.dt = dt;
  o.wheels = m.wheels;
  return o;
}

namespace plant_detail {

/// The drive of a plant, shared by sim::Plant and the physics plant
/// (sim/mujoco_plant.hpp): steps 1-3 of the list at the top of this file,
/// the command delay (a FIFO of control periods), saturation per channel at
/// the true model's limits (a non-finite channel becomes 0), and per
/// substep the first-order lag with the rate limit.
template <class Model>
class DriveChain {
 public:
  /// Scalar type (float or double).
  using S = typename Model::Scalar;
  /// The model's native command.
  using Command = typename Model::Command;
  /// Number of command channels.
  static constexpr int N = Command::channels;

  /// Start at rest in `initial`: the applied values and the delay queue
  /// hold the model's stop command.
  void reset(const PlantParams<Model>& p, const typename Model::State& initial) {
    applied_ = p.truth.stop(initial).to_array();
    queue_.clear();
    for (int i = 0; i < p.delay_periods; ++i) queue_.push_back(p.truth.stop(initial));
  }

  /// The target of one control period for the controller's `cmd`: delayed,
  /// saturated [channel units].
  std::array<S, N> target(const PlantParams<Model>& p, const Command& cmd) {
    Command c = cmd;
    if (p.delay_periods > 0) {
      queue_.push_back(cmd);
      c = queue_.front();
      queue_.pop_front();
    }
    std::array<S, N> t = c.to_array();
    const std::array<S, N> lim = p.truth.channel_limits();
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = is_finite(t[i]) ? clamp(t[i], -lim[i], lim[i]) : S(0);
    return t;
  }

  /// One substep of `h` [s] towards `target`: lag, then rate limit.
  void substep(const PlantParams<Model>& p, const std::array<S, N>& target, S h) {
    const std::array<S, N> rate = p.truth.rate_limits();
    for (std::size_t i = 0; i < target.size(); ++i) {
      const S tau = p.tau[i];
      const S a = tau > S(0) ? S(1) - std::exp(-h / tau) : S(1);
      S du = (target[i] - applied_[i]) * a;
      const S max_du = rate[i] * h;
      du = clamp(du, -max_du, max_du);
      applied_[i] += du;
    }
  }

  /// The values applied now, per channel.
  const std::array<S, N>& applied() const noexcept { return applied_; }

 private:
  std::array<S, N> applied_{};
  std::deque<Command> queue_;
};

/// The sensors of a plant, shared by sim::Plant and the physics plant: step
/// 6 of the list at the top of this file (pose jumps, then seeded Gaussian
/// noise on the pose, the body twist and the wheel encoders).
template <class S>
class Sensors {
 public:
  /// Seed the noise.
  void seed(std::uint64_t s) { rng_.seed(s); }

  /// The measurement of a true `pose`, `twist`, `steering` angle and wheel
  /// speeds at `time` [s] (noise on the wheels only when they are valid).
  template <class Model>
  Measurement<S> measure(const PlantParams<Model>& p, S time, const Pose2<S>& pose, const Twist2<S>& twist,
                         S steering, const WheelObservation<S>& wheels) {
    Pose2<S> m = pose;
    for (const auto& j : p.jumps) {
      if (time >= j.start && time < j.start + j.duration) {
        m.x += j.offset.x;
        m.y += j.offset.y;
        m.theta += j.offset.theta;
      }
    }
    m.x += gauss(p.pose_sigma_xy);
    m.y += gauss(p.pose_sigma_xy);
    m.theta = wrap_angle(m.theta + gauss(p.pose_sigma_theta));
    Twist2<S> t = twist;
    t.vx += gauss(p.twist_sigma_v);
    t.vy += gauss(p.twist_sigma_v);
    t.omega += gauss(p.twist_sigma_omega);
    WheelObservation<S> wh = wheels;
    if (wh.valid) {
      wh.left += gauss(p.twist_sigma_v);
      wh.right += gauss(p.twist_sigma_v);
    }
    return {m, t, steering, wh};
  }

 private:
  S gauss(S sigma) {
    if (!(sigma > S(0))) return S(0);
    std::normal_distribution<double> d(0.0, static_cast<double>(sigma));
    return static_cast<S>(d(rng_));
  }
  std::mt19937_64 rng_{};
};

}  // namespace plant_detail

/// A simulated robot: model with true parameters, actuators, sensors.
template <class Model>
class Plant {
 public:
  /// Scalar type (float or double).
  using S = typename Model::Scalar;
  /// The model's state.
  using State = typename Model::State;
  /// The model's native command.
  using Command = typename Model::Command;
  /// Number of command channels.
  static constexpr int N = Command::channels;

  /// Build a plant at `initial` with control period `dt` [s] (> 0). Fails
  /// with a message on invalid parameters.
  static Result<Plant> create(PlantParams<Model> params, State initial, S dt) {
    Error e = params.check();
    if (e.code != Status::ok) return e;
    if (!(is_finite(dt) && dt > S(0))) {
      return make_error(Status::invalid_params, "Plant: control period dt must be finite and > 0");
    }
    if (!initial.pose.is_finite()) {
      return make_error(Status::invalid_params, "Plant: initial pose must be finite");
    }
    Plant p;
    p.params_ = std::move(params);
    p.dt_ = dt;
    p.x_ = initial;
    p.sensors_.seed(p.params_.seed);
    p.drive_.reset(p.params_, initial);
    p.measure();
    return p;
  }

  Plant() = default;

  /// Advance one control period with `cmd` (the controller's output).
  void step(const Command& cmd) {
    const std::array<S, N> target = drive_.target(params_, cmd);  // 1. delay, 2. saturation
    const S h = dt_ / to_scalar<S>(params_.substeps);
    for (int k = 0; k < params_.substeps; ++k) {
      drive_.substep(params_, target, h);  // 3. lag and rate limit
      // 4./5. integrate the true model (with slip for SkidSteer)
      const Model m = effective_model();
      const Command u = Command::from_array(drive_.applied());
      last_twist_ = m.body_twist(x_, u);
      x_ = m.integrate(x_, u, h);
    }
    ++steps_;
    time_ = to_scalar<S>(steps_) * dt_;  // no drift from summing substeps
    measure();
  }

  /// True state (metrics use this).
  const State& true_state() const noexcept { return x_; }
  /// True body twist during the last substep.
  const Twist2<S>& true_twist() const noexcept { return last_twist_; }
  /// What the sensors report.
  const Measurement<S>& measured() const noexcept { return meas_; }
  /// The actuator values applied in the last substep (after delay, lag, limits).
  Command applied() const noexcept { return Command::from_array(drive_.applied()); }
  /// Simulated time [s].
  S time() const noexcept { return time_; }
  /// Control period [s].
  S dt() const noexcept { return dt_; }
  /// The plant parameters.
  const PlantParams<Model>& params() const noexcept { return params_; }
  /// The true model now (params().truth or the latest terrain change).
  const Model& truth() const { return current_truth(); }

  /// An observation for a controller from the current measurement.
  Observation<S> observe() const noexcept { return observation_of(meas_, dt_); }

 private:
  const Model& current_truth() const {
    const Model* m = &params_.truth;
    for (const auto& c : params_.changes) {
      if (time_ >= c.time) m = &c.truth;
    }
    return *m;
  }

  Model effective_model() const {
    const Model& truth = current_truth();
    if constexpr (std::is_same<Model, SkidSteer<S>>::value) {
      if (params_.slip_x > S(0) || params_.slip_y > S(0)) {
        const S a = std::abs(last_twist_.vx * last_twist_.omega);
        IcrParams<S> p = truth.params();
        p.x_icr += params_.slip_x * a;
        p.y_icr_l *= S(1) + params_.slip_y * a;
        p.y_icr_r *= S(1) + params_.slip_y * a;
        return Model(p, truth.limits());
      }
    }
    return truth;
  }

  void measure() {
    // Wheel / tread encoders report the actuator state (with velocity noise).
    WheelObservation<S> wh{};
    const auto& a = drive_.applied();
    if constexpr (std::is_same<Command, TreadSpeeds<S>>::value) {
      wh = {true, a[0], a[1]};
    } else if constexpr (std::is_same<Model, Unicycle<S>>::value) {
      const auto w = params_.truth.to_wheels(Command::from_array(a));
      wh = {true, w.left, w.right};
    }
    meas_ = sensors_.measure(params_, time_, x_.pose, last_twist_, steering_of(x_), wh);
  }

  PlantParams<Model> params_{};
  S dt_{S(0.02)};
  State x_{};
  plant_detail::DriveChain<Model> drive_;
  Twist2<S> last_twist_{};
  Measurement<S> meas_{};
  S time_{0};
  long steps_{0};
  plant_detail::Sensors<S> sensors_;
};

}  // namespace sim
}  // namespace pathctl
