// SPDX-License-Identifier: MIT
// pathctl firmware example: the closed loop that runs on a Cortex-M4F under
// QEMU and, unchanged, on the host (for the agreement test).
//
// Everything here is firmware-safe: float only, no heap (the path lives in a
// StaticPolyline in static storage, built at start-up), no std::string, no
// printf, no exceptions. The platform supplies two functions:
//   void write(const char* text)    - text output (semihosting on the target)
//   std::uint32_t instructions()    - a free-running instruction counter
//                                     (QEMU -icount + SysTick; 0 on the host)
// and the stack high-water mark helpers (stack_paint / stack_used).
#pragma once

#include <cstdint>

#include "pathctl/control/hbz.hpp"
#include "pathctl/control/pure_pursuit.hpp"
#include "pathctl/model/bicycle.hpp"
#include "pathctl/model/presets.hpp"
#include "pathctl/model/skid_steer.hpp"
#include "pathctl/path/shapes.hpp"

namespace fw {

using pathctl::Index;

/// Vertex capacity of the reference path (a 40 m lemniscate lap at 5 cm
/// spacing has 801 vertices).
constexpr Index kPathCapacity = 1024;
/// The reference path type: fixed storage, no heap.
using Path = pathctl::StaticPolyline<float, kPathCapacity>;

/// Figures of one closed-loop run.
struct Figures {
  std::int32_t steps{0};          ///< control steps run
  std::int32_t goal{0};           ///< 1 when the law reported goal_reached
  std::int32_t nan{0};            ///< 1 when a command or pose was not finite
  std::int32_t mean_err_mm{0};    ///< mean distance to the path [mm]
  std::int32_t max_err_mm{0};     ///< largest distance to the path [mm]
  std::int32_t final_x_mm{0};     ///< final position x [mm]
  std::int32_t final_y_mm{0};     ///< final position y [mm]
  std::int32_t checksum{0};       ///< sum over steps of round(x + 2 y) in cm
  std::uint32_t insn_mean{0};     ///< mean instructions per control step
  std::uint32_t insn_max{0};      ///< most instructions in one control step (the first: cold projection)
  std::uint32_t insn_max_warm{0}; ///< most instructions in one step after the first
};

/// Integer to decimal text (no printf).
inline char* append_int(char* out, std::int64_t v) {
  char tmp[24];
  int n = 0;
  const bool neg = v < 0;
  std::uint64_t u = neg ? static_cast<std::uint64_t>(-(v + 1)) + 1u : static_cast<std::uint64_t>(v);
  do {
    tmp[n++] = static_cast<char>('0' + u % 10u);
    u /= 10u;
  } while (u != 0u);
  if (neg) *out++ = '-';
  while (n > 0) *out++ = tmp[--n];
  *out = '\0';
  return out;
}

/// Copy a C string (no strcpy from libc needed).
inline char* append_str(char* out, const char* s) {
  while (*s) *out++ = *s++;
  *out = '\0';
  return out;
}

inline std::int32_t to_i(float v) { return static_cast<std::int32_t>(v >= 0.0f ? v + 0.5f : v - 0.5f); }

/// Run `law` on a plant of the `truth` model from `start` for at most
/// `max_steps` periods of `dt` seconds. The plant applies the command one
/// period late, through the model's rate limits (the actuators), and
/// integrates the truth model (eq. 4.8 for the skid-steer, the bicycle for
/// the car); the controller sees the pose and twist.
template <class Law, class Model, class Platform>
Figures run(const Law& law, const Model& truth, const Path& path, const pathctl::Pose2<float>& start, float dt,
            int max_steps, Platform& pf) {
  using Command = typename Model::Command;
  typename Law::State state{};
  typename Model::State x = truth.make_state(start);
  Command delayed = truth.stop(x), applied = truth.stop(x);
  const auto rates = truth.rate_limits();
  pathctl::ProjectionHint<float> hint{};
  Figures f;
  double err_sum = 0.0;
  float err_max = 0.0f;
  std::uint64_t insn_sum = 0;
  // Cost of reading the counter itself (mean of 64 back-to-back reads),
  // subtracted from every step.
  const std::uint32_t c0 = pf.instructions();
  std::uint32_t c1 = c0;
  for (int i = 0; i < 64; ++i) c1 = pf.instructions();
  const std::uint32_t overhead = (c1 - c0 + 32u) / 64u;
  for (int k = 0; k < max_steps; ++k) {
    pathctl::Observation<float> obs;
    obs.pose = x.pose;
    obs.twist = truth.body_twist(x, applied);
    obs.steering = applied.to_array()[1];
    obs.dt = dt;
    const std::uint32_t t0 = pf.instructions();
    const auto out = law(obs, path, state);
    const std::uint32_t t1 = pf.instructions();
    const std::uint32_t used = t1 - t0 > overhead ? t1 - t0 - overhead : 0u;
    insn_sum += used;
    if (used > f.insn_max) f.insn_max = used;
    if (k > 0 && used > f.insn_max_warm) f.insn_max_warm = used;
    ++f.steps;
    if (out.status == pathctl::Status::goal_reached) {
      f.goal = 1;
      break;
    }
    if (!pathctl::is_operational(out.status)) break;
    // Plant: one period of delay, then rate-limited actuators.
    const auto want = delayed.to_array();
    auto have = applied.to_array();
    for (int c = 0; c < 2; ++c) {
      const float step = rates[c] * dt;
      const float d = want[c] - have[c];
      have[c] += d > step ? step : (d < -step ? -step : d);
    }
    applied = Command{have[0], have[1]};
    delayed = out.command;
    x = truth.integrate(x, applied, dt);
    if (!pathctl::all_finite(x.pose.x, x.pose.y, x.pose.theta, have[0], have[1])) {
      f.nan = 1;
      break;
    }
    const auto p = path.project(x.pose.position(), hint);
    err_sum += static_cast<double>(p.distance);
    if (p.distance > err_max) err_max = p.distance;
    f.checksum += to_i(100.0f * (x.pose.x + 2.0f * x.pose.y));
  }
  f.mean_err_mm = to_i(1000.0f * static_cast<float>(err_sum / (f.steps > 0 ? f.steps : 1)));
  f.max_err_mm = to_i(1000.0f * err_max);
  f.final_x_mm = to_i(1000.0f * x.pose.x);
  f.final_y_mm = to_i(1000.0f * x.pose.y);
  f.insn_mean = static_cast<std::uint32_t>(insn_sum / static_cast<std::uint64_t>(f.steps > 0 ? f.steps : 1));
  return f;
}

/// Print one result line: "law=<name> steps=... goal=... ...".
template <class Platform>
void report(Platform& pf, const char* name, const Figures& f) {
  char line[320];
  char* p = append_str(line, "law=");
  p = append_str(p, name);
  const char* keys[] = {" steps=", " goal=", " nan=", " mean_err_mm=", " max_err_mm=", " final_x_mm=",
                        " final_y_mm=", " checksum=", " insn_mean=", " insn_max=", " insn_max_warm="};
  const std::int64_t vals[] = {f.steps, f.goal, f.nan, f.mean_err_mm, f.max_err_mm, f.final_x_mm,
                               f.final_y_mm, f.checksum, f.insn_mean, f.insn_max, f.insn_max_warm};
  for (int i = 0; i < 11; ++i) {
    p = append_str(p, keys[i]);
    p = append_int(p, vals[i]);
  }
  append_str(p, "\n");
  pf.write(line);
}

/// Print why a law is invalid (static strings from validation(), no heap).
template <class Platform>
bool check_law(Platform& pf, const char* name, const pathctl::Validation& v) {
  if (v.ok()) return true;
  pf.write(name);
  pf.write(": invalid ");
  for (const char* w : v.within) {
    if (w[0] != '\0') {
      pf.write(w);
      pf.write(".");
    }
  }
  pf.write(v.field);
  pf.write(" must be ");
  pf.write(v.rule);
  pf.write("\n");
  return false;
}

/// The reference path, in static storage (no heap).
inline Path g_path;

/// One trial: check the law, run it with the stack painted, print its
/// figures and its stack high-water mark. Returns 1 on a failure (invalid
/// law, missed goal, NaN), else 0.
template <class Law, class Model, class Platform>
int trial(Platform& pf, const char* name, const Law& law, const Model& truth, const pathctl::Pose2<float>& start) {
  if (!check_law(pf, name, law.validation())) return 1;
  pf.stack_paint();
  const Figures f = run(law, truth, g_path, start, 0.02f, 4000, pf);
  const std::uint32_t stack = pf.stack_used();
  report(pf, name, f);
  char line[96];
  char* p = append_str(line, "stack law=");
  p = append_str(p, name);
  p = append_str(p, " bytes=");
  p = append_int(p, stack);
  append_str(p, "\n");
  pf.write(line);
  return (f.goal != 1 || f.nan != 0) ? 1 : 0;
}


/// The whole program: build the lemniscate into static storage, then run
/// Hbz<SkidSteer<float>> and PurePursuit<Bicycle<float>> around it at 50 Hz.
/// Returns 0 when both laws reach the goal without NaN.
template <class Platform>
int main_loop(Platform& pf) {
  using namespace pathctl;
#ifndef PATHCTL_FW_EMPTY
  shapes::ShapeOptions<float> so;
  so.spacing = 0.05f;
  const BuildStatus built = shapes::lemniscate(g_path, 40.0f, 1, so);
  if (!built) {
    pf.write("path: ");
    pf.write(built.message);
    pf.write("\n");
    return 1;
  }
  char line[96];
  char* p = append_str(line, "path vertices=");
  p = append_int(p, static_cast<std::int64_t>(g_path.size()));
  p = append_str(p, " length_mm=");
  p = append_int(p, to_i(1000.0f * g_path.length()));
  append_str(p, "\n");
  pf.write(line);

  int failures = 0;
  {
    // Summit XL on grass (eq. 4.59) as the controller's model; the plant's
    // treads are 3 % weaker (a parameter mismatch).
    const SkidSteer<float> model = presets::summit_xl(IcrParams<float>::grass());
    IcrParams<float> truth_p = IcrParams<float>::grass();
    truth_p.alpha_l *= 0.97f;
    truth_p.alpha_r *= 0.97f;
    const SkidSteer<float> truth(truth_p, model.limits());
    Hbz<SkidSteer<float>>::Params hp;
    hp.v_max = 1.5f;
    const Hbz<SkidSteer<float>> law(model, hp);
    failures += trial(pf, "hbz_skid_steer", law, truth, Pose2<float>{0.0f, 0.1f, -0.785f});
  }
  {
    Bicycle<float>::Limits lim;
    lim.max_speed = 2.0f;       // [m/s]
    lim.max_steer = 0.5f;       // [rad]
    lim.max_steer_rate = 1.5f;  // [rad/s]
    lim.max_accel = 2.0f;       // [m/s^2]
    const Bicycle<float> car({0.5f}, lim);  // wheelbase 0.5 m
    PurePursuit<Bicycle<float>>::Params pp;
    pp.cruise.speed = 1.5f;
    const PurePursuit<Bicycle<float>> law(car, pp);
    failures += trial(pf, "pure_pursuit_bicycle", law, car, Pose2<float>{0.0f, -0.1f, -0.785f});
  }
  pf.write(failures == 0 ? "result ok\n" : "result FAILED\n");
  return failures == 0 ? 0 : 1;
#else
  // The same program without the control code: start-up, output and the
  // platform only (the baseline of the size figures).
  pf.write("result ok\n");
  return 0;
#endif
}

}  // namespace fw
