// SPDX-License-Identifier: MIT
// pathctl::sim - the fixed-rate closed-loop runner, its trace and metrics.
//
// run() drives any controller through the same loop: the plant's measurement
// becomes an Observation (plus the nearest obstacle and a followed target
// when the world has them), the controller returns a command, the plant
// advances one control period. Sub-paths (cusps) are driven in order, each
// with a fresh controller state. Metrics use the *true* pose, projected with
// a windowed projection onto the reference, so crossings are handled.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "pathctl/core/contract.hpp"
#include "pathctl/path/polyline.hpp"
#include "pathctl/world/footprint.hpp"
#include "pathctl/world/obstacle_set.hpp"
#include "pathctl/sim/plant.hpp"
#include "pathctl/sim/world.hpp"

namespace pathctl {
namespace sim {

/// One control period of a run.
template <class S>
struct TraceRow {
  S t{0};                  ///< time [s]
  Pose2<S> true_pose{};    ///< true pose [m, m, rad]
  Pose2<S> measured_pose{};  ///< measured pose [m, m, rad]
  std::array<S, 3> command{};  ///< native command channels (unused ones 0)
  S v_cmd{0};              ///< commanded forward speed [m/s]
  S omega_cmd{0};          ///< commanded yaw rate [rad/s]
  S speed{0};              ///< true forward speed v_x [m/s] (negative when reversing)
  S s{0};                  ///< arc length of the true pose on the reference (whole route) [m]
  S progress{0};           ///< the controller's own progress, Diagnostics::s on the route [m]
  S error{0};              ///< true cross-track error, positive left [m]
  S theta_e{0};            ///< true heading error [rad]
  S lyapunov{0};           ///< the controller's Lyapunov value (0 if none)
  S clearance{0};          ///< footprint clearance to the nearest obstacle [m] (large if none)
  int subpath{0};          ///< index of the sub-path being driven
  Status status{Status::ok};  ///< controller status
};

/// Summary of a run. Errors are |cross-track error| of the true pose.
template <class S>
struct Metrics {
  S mean_abs_error{0};   ///< mean |e| [m]
  S rms_error{0};        ///< RMS e [m]
  S max_abs_error{0};    ///< max |e| [m]
  S mean_error{0};       ///< mean signed e [m] (the thesis's e_avg)
  S std_error{0};        ///< standard deviation of e [m] (the thesis's sigma)
  S mean_speed{0};       ///< mean true |v_x| [m/s]
  S max_speed{0};        ///< max true |v_x| [m/s]
  S time{0};             ///< duration of the run [s]
  S distance{0};         ///< arc length covered on the reference [m]
  S progress{0};         ///< distance / route length [-]
  S laps{0};             ///< distance / lap length (0 without a lap length)
  bool completed{false};   ///< the goal of the last sub-path was reached
  S min_clearance{0};    ///< smallest footprint clearance [m] (large without obstacles)
  int stops{0};          ///< episodes of Status::blocked (the robot waits with a stop command)
  long blocked_steps{0}; ///< control steps with Status::blocked
  int collisions{0};     ///< times the footprint entered contact with an obstacle
  int nan_count{0};      ///< non-finite commands returned by the controller (runs stop at the first)
  int lost_steps{0};     ///< steps with Status::lost
  Status final_status{Status::ok};  ///< the last controller status
  std::string stop_reason;  ///< goal, timeout, stalled, non-finite command, controller failure
};

/// A run: its trace (when recorded) and metrics.
template <class S>
struct RunResult {
  std::vector<TraceRow<S>> trace;  ///< every period's trace row
  Metrics<S> metrics;  ///< metrics of the run
  std::vector<std::string> channel_names;  ///< names of the command channels

  /// Write the trace as CSV with a header row; false when not writable.
  bool write_csv(const std::string& path) const {
    std::ofstream f(path);
    if (!f) return false;
    f << "t,x,y,theta,x_meas,y_meas,theta_meas";
    for (const auto& n : channel_names) f << ',' << n;
    f << ",v_cmd,omega_cmd,speed,s,error,theta_e,lyapunov,clearance,subpath,status\n";
    char buf[64];
    auto num = [&](double v) {
      std::snprintf(buf, sizeof buf, "%.6g", v);
      f << buf;
    };
    for (const auto& r : trace) {
      num(double(r.t));
      for (double v : {double(r.true_pose.x), double(r.true_pose.y), double(r.true_pose.theta),
                       double(r.measured_pose.x), double(r.measured_pose.y), double(r.measured_pose.theta)}) {
        f << ',';
        num(v);
      }
      for (std::size_t i = 0; i < channel_names.size(); ++i) {
        f << ',';
        num(double(r.command[i]));
      }
      for (double v : {double(r.v_cmd), double(r.omega_cmd), double(r.speed), double(r.s), double(r.error),
                       double(r.theta_e), double(r.lyapunov), double(r.clearance)}) {
        f << ',';
        num(v);
      }
      f << ',' << r.subpath << ',' << to_string(r.status) << '\n';
    }
    return static_cast<bool>(f);
  }
};

/// A run's stop reason short enough for a table cell or a panel title:
/// "controller status X" becomes "X"; other reasons stay as they are.
inline std::string short_stop_reason(const std::string& reason) {
  const std::string prefix = "controller status ";
  return reason.rfind(prefix, 0) == 0 ? reason.substr(prefix.size()) : reason;
}

/// Configuration of a run.
template <class S>
struct RunConfig {
  S max_time{S(600)};        ///< stop after this simulated time [s]
  S stall_time{S(15)};       ///< stop when the reference progress is < 5 cm over this long [s] (progress: continuous
                             ///< forward motion along the reference; a jump of its projection to another pass is none)
  S lap_length{S(0)};        ///< length of one lap for the lap count [m] (0: none)
  bool record_trace{true};   ///< keep the per-step trace
  std::vector<Obstacle<S>> obstacles;  ///< static obstacles of the world
  Footprint<S> footprint{};  ///< robot footprint for clearance and collisions
  S sensor_range{S(10)};     ///< obstacles farther than this are not observed [m]
  bool wait_when_blocked{true};  ///< Status::blocked: keep running (the command is a stop); false: end the run
  S scan_spacing{S(0.05)};   ///< spacing of the simulated scan points on obstacle outlines [m]
  std::size_t max_scan_points{20000};  ///< capacity of the simulated scan
  /// Followed target at time t (for following controllers); empty: none.
  std::function<TargetObservation<S>(S t)> target;
  /// Moving obstacles (pedestrians, the followed person's body) at time t,
  /// written into `out` (cleared by the runner); scanned and checked for
  /// collisions like the static ones. Empty: none.
  std::function<void(S t, std::vector<Obstacle<S>>& out)> moving_obstacles;
  /// Moving obstacles that the robot's tracker labels as the target: checked
  /// for collisions but not in the scan handed to the controller.
  std::function<void(S t, std::vector<Obstacle<S>>& out)> target_body;

  /// Field-by-field check (static messages): times > 0, lap length >= 0,
  /// sensor range and scan spacing > 0, a valid footprint, finite obstacles.
  Validation validate() const noexcept {
    pathctl::detail::Validator v("RunConfig");
    v.positive("max_time", max_time)
        .positive("stall_time", stall_time)
        .nonnegative("lap_length", lap_length)
        .sub("footprint", footprint.validate())
        .positive("sensor_range", sensor_range)
        .positive("scan_spacing", scan_spacing)
        .that(max_scan_points > 0, "max_scan_points", max_scan_points, ">= 1");
    for (const auto& o : obstacles) {
      v.that(all_finite(o.center.x, o.center.y) && is_finite(o.radius) && is_finite(o.half_x) && is_finite(o.half_y) &&
                 is_finite(o.angle),
             "obstacles", o.radius, "finite centre, radius, half sizes and heading");
    }
    return v.result();
  }
};

/// Drive `controller` on `plant` along the sub-paths of `route` until the
/// goal of the last one, a timeout, a stall, a failed step or a non-finite
/// command (reported, never continued). `PlantT` is sim::Plant or any type
/// with its interface (S, Command, observe(), true_state(), true_twist(),
/// step(), time(), dt()): the physics plant of sim/mujoco_plant.hpp.
template <class Controller, class PlantT>
RunResult<typename PlantT::S> run(const Controller& controller, PlantT& plant,
                                  const std::vector<Polyline<typename PlantT::S>>& route,
                                  const RunConfig<typename PlantT::S>& cfg) {
  using S = typename PlantT::S;
  /// The model's native command.
  using Command = typename PlantT::Command;
  RunResult<S> res;
  for (const char* n : Command::names()) res.channel_names.push_back(n);
  Metrics<S>& m = res.metrics;
  if (const Validation cv = cfg.validate(); !cv.ok()) {
    m.stop_reason = to_error(cv).message;
    m.final_status = Status::invalid_params;
    return res;
  }
  if (route.empty() || route.front().empty()) {
    m.stop_reason = "empty route";
    m.final_status = Status::empty_path;
    return res;
  }
  S route_length = S(0);
  for (const auto& p : route) route_length += p.length();

  // Simulated scan of the obstacle outlines, rebuilt every period.
  ObstacleSet<S> scan;
  std::vector<Vec2<S>> scan_pts;
  std::vector<Obstacle<S>> world = cfg.obstacles;  // static + moving of this step
  std::vector<Obstacle<S>> moving, body;
  const bool any_obstacles = !cfg.obstacles.empty() || static_cast<bool>(cfg.moving_obstacles);
  if (any_obstacles) {
    scan.reserve(cfg.max_scan_points);
    scan_pts.reserve(cfg.max_scan_points);
  }

  std::size_t sub = 0;
  typename Controller::State state{};
  ProjectionHint<S> ref_hint;
  ProjectionParams<S> metric_projection;
  metric_projection.keep_place = false;
  S s_offset = S(0);  // length of the sub-paths already completed
  double sum_abs = 0, sum_sq = 0, sum = 0, sum_speed = 0;
  long n = 0;
  bool in_contact = false;
  bool was_blocked = false;
  m.min_clearance = std::numeric_limits<S>::max();
  // Stall detection: forward motion along the reference since stall_t,
  // summed from continuous increases of s only (a jump of the projection to
  // another pass, as when a robot started on the wrong pass re-acquires its
  // own, is not progress; driving back before turning round is not a stall).
  S best_s = S(0), stall_t = S(0), stall_progress = S(0), last_s = std::numeric_limits<S>::quiet_NaN();
  const S dt = plant.dt();
  const long max_steps = static_cast<long>(std::ceil(cfg.max_time / dt));
  m.stop_reason = "timeout";
  for (long k = 0; k < max_steps; ++k) {
    const S t = plant.time();
    Observation<S> obs = plant.observe();
    const Pose2<S> truth = plant.true_state().pose;
    if (cfg.moving_obstacles) {
      moving.clear();
      cfg.moving_obstacles(t, moving);
      world.resize(cfg.obstacles.size());
      world.insert(world.end(), moving.begin(), moving.end());
    }
    if (cfg.target_body) {
      body.clear();
      cfg.target_body(t, body);
    }
    if (any_obstacles) {
      obs.obstacle = nearest_obstacle(world, truth, cfg.sensor_range);
      scan_points(world, truth.position(), cfg.sensor_range, cfg.scan_spacing, scan_pts);
      scan.clear();
      for (const auto& p : scan_pts) scan.add(p);
      scan.build();
      obs.obstacles = &scan;
    }
    if (cfg.target) obs.target = cfg.target(t);
    const auto out = controller(obs, route[sub], state);

    // Reference errors and clearance from the true pose: the distance to
    // the nearest pass of the path (with the re-acquisition's hysteresis),
    // whatever the law's own progress (keep_place off: a robot that drives
    // back onto a part it left is measured against that part).
    const Projection<S> pr = route[sub].project(truth.position(), ref_hint, metric_projection);
    TraceRow<S> row;
    row.t = t;
    row.true_pose = truth;
    row.measured_pose = obs.pose;
    {
      const auto a = out.command.to_array();
      for (std::size_t i = 0; i < a.size() && i < row.command.size(); ++i) row.command[i] = a[i];
    }
    row.v_cmd = out.diag.v;
    row.omega_cmd = out.diag.omega;
    row.speed = plant.true_twist().vx;
    row.s = s_offset + pr.s;
    row.progress = s_offset + out.diag.s;
    row.error = pr.lateral;
    const S ref_heading = route[sub].direction() == Direction::forward ? pr.theta : pr.theta + pi<S>();
    row.theta_e = angle_diff(truth.theta, ref_heading);
    row.lyapunov = out.diag.lyapunov;
    row.subpath = static_cast<int>(sub);
    row.status = out.status;
    row.clearance = std::numeric_limits<S>::max();
    for (const auto& ob : world) row.clearance = std::min(row.clearance, ob.clearance(cfg.footprint, truth));
    for (const auto& ob : body) row.clearance = std::min(row.clearance, ob.clearance(cfg.footprint, truth));
    m.min_clearance = std::min(m.min_clearance, row.clearance);
    if (row.clearance <= S(0) && !in_contact) ++m.collisions;
    in_contact = row.clearance <= S(0);

    bool finite = detail::command_finite(out.command);
    if (!finite) {
      ++m.nan_count;
      m.final_status = Status::numerical_error;
      m.stop_reason = "controller returned a non-finite command";
      if (cfg.record_trace) res.trace.push_back(row);
      break;
    }
    m.final_status = out.status;
    if (out.status == Status::lost) ++m.lost_steps;
    if (out.status == Status::goal_reached) {
      if (cfg.record_trace) res.trace.push_back(row);
      if (sub + 1 < route.size()) {
        s_offset += route[sub].length();
        ++sub;
        state = typename Controller::State{};
        ref_hint = {};
        plant.step(out.command);
        continue;
      }
      m.completed = true;
      m.stop_reason = "goal";
      break;
    }
    const bool waiting = out.status == Status::blocked && cfg.wait_when_blocked;
    if (waiting) {
      if (!was_blocked) ++m.stops;
      ++m.blocked_steps;
    }
    was_blocked = out.status == Status::blocked;
    if (!is_operational(out.status) && !waiting) {
      m.stop_reason = std::string("controller status ") + to_string(out.status);
      if (cfg.record_trace) res.trace.push_back(row);
      break;
    }
    sum_abs += std::abs(double(row.error));
    sum_sq += double(row.error) * double(row.error);
    sum += double(row.error);
    sum_speed += std::abs(double(row.speed));
    ++n;
    m.max_abs_error = std::max(m.max_abs_error, std::abs(row.error));
    m.max_speed = std::max(m.max_speed, std::abs(row.speed));
    best_s = std::max(best_s, row.s);
    if (is_finite(last_s) && row.s > last_s && row.s - last_s < S(0.5)) stall_progress += row.s - last_s;
    last_s = row.s;
    if (stall_progress > S(0.05)) {
      stall_progress = S(0);
      stall_t = t;
    } else if (t - stall_t > cfg.stall_time) {
      m.stop_reason = "stalled";
      if (cfg.record_trace) res.trace.push_back(row);
      break;
    }
    if (cfg.record_trace) res.trace.push_back(row);
    plant.step(out.command);
  }
  m.time = plant.time();
  if (n > 0) {
    m.mean_abs_error = static_cast<S>(sum_abs / double(n));
    m.rms_error = static_cast<S>(std::sqrt(sum_sq / double(n)));
    m.mean_error = static_cast<S>(sum / double(n));
    m.std_error = static_cast<S>(std::sqrt(std::max(0.0, sum_sq / double(n) - (sum / double(n)) * (sum / double(n)))));
    m.mean_speed = static_cast<S>(sum_speed / double(n));
  }
  m.distance = m.completed ? route_length : best_s;
  m.progress = route_length > S(0) ? m.distance / route_length : S(0);
  m.laps = cfg.lap_length > S(0) ? m.distance / cfg.lap_length : S(0);
  return res;
}

/// Convenience overload for a single path.
template <class Controller, class PlantT>
RunResult<typename PlantT::S> run(const Controller& controller, PlantT& plant, const Polyline<typename PlantT::S>& path,
                                  const RunConfig<typename PlantT::S>& cfg) {
  return run(controller, plant, std::vector<Polyline<typename PlantT::S>>{path}, cfg);
}

}  // namespace sim
}  // namespace pathctl
