// SPDX-License-Identifier: MIT
// pathctl demo: the flagship comparison. Every controller the library has
// for skid-steered robots drives the simulated Robotnik Summit XL and Segway
// RMP 440 (tread lag, one-period delay, tread limits) across commanded
// speeds, with matching terrain parameters and with a terrain mismatch
// (controller tuned for grass, robot on vinyl); the car-like and omni
// robots run the chapter 3 U-curve. Prints the tables and writes the
// pictures (SVG) to the folder given as the first argument.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "controllers.hpp"

using namespace pathctl;
using namespace pathctl_examples;

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "demo-output";
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) {
    std::fprintf(stderr, "cannot create %s: %s\n", out.c_str(), ec.message().c_str());
    return 1;
  }
  const auto t0 = std::chrono::steady_clock::now();
  namespace sc = sim::scenarios;
  namespace rb = sim::robots;
  using I = IcrParams<double>;
  sim::Comparison cmp(out, false);
  cmp.run(sim::Experiment<SkidSteer<double>>{sc::reference<double>(), skid_steer_controllers(),
                                             {0.5, 1.0, 1.5, 2.0, 2.5}, "summit_xl_grass_lemniscate"});
  cmp.run(sim::Experiment<SkidSteer<double>>{sc::reference<double>(I::vinyl(), I::grass()), skid_steer_controllers(),
                                             {1.0, 2.0, 2.5}, "summit_xl_vinyl_with_grass_params"});
  cmp.run(sim::Experiment<SkidSteer<double>>{sc::rmp440<double>(true), skid_steer_controllers(),
                                             {1.0, 2.0, 3.5, 6.0}, "rmp440_98m_lemniscate"});
  cmp.run(sim::Experiment<SkidSteer<double>>{sc::rmp440_large<double>(), skid_steer_controllers(),
                                             {2.0, 3.5, 6.0}, "rmp440_400m_lemniscate"});
  cmp.run(sim::Experiment<Bicycle<double>>{
      sc::u_curve(rb::gloin<Bicycle<double>>(), rb::gloin_footprint<double>(true)), bicycle_controllers(), {0.6}, ""});
  cmp.run(sim::Experiment<BiSteer<double>>{
      sc::u_curve(rb::gloin<BiSteer<double>>(), rb::gloin_footprint<double>(false)), bi_steer_controllers(), {0.7}, ""});
  cmp.run(sim::Experiment<Omni<double>>{sc::u_curve(rb::arnie<double>(), rb::arnie_footprint<double>()),
                                        omni_controllers(), {1.3}, ""});
  std::printf("pathctl %s demo: closed-loop simulation at 50 Hz with actuator lag and delay\n", version());
  std::printf("(errors of the true pose against the reference; v in m/s, e in m)\n");
  cmp.print_tables(stdout);
  const auto files = cmp.write_pictures();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("\n%zu pictures written to %s/ (%.1f s)\n", files.size(), out.c_str(), secs);
  for (const auto& r : cmp.rows()) {
    if (r.m.nan_count > 0) return 1;
  }
  return files.empty() ? 1 : 0;
}
