// SPDX-License-Identifier: MIT
// pathctl_adversarial: every controller of the comparison registry
// (examples/controllers.hpp) on every model it supports through every
// adversarial scenario (sim/adversarial.hpp), at 1 m/s commanded. Prints one
// markdown table per model: scenario x controller, each cell "mean/max |e|
// [m]" when the run completed, otherwise how it ended (the runner's stop
// reason: a status such as unreachable_goal, "stalled" or "timeout"). The
// tables of docs/simulation.md ("Adversarial scenarios") are this output.
//
//   pathctl_adversarial [--only SUBSTRING]...
#include <cstdio>
#include <string>
#include <vector>

#include "controllers.hpp"
#include "pathctl/sim/adversarial.hpp"

using namespace pathctl;
using namespace pathctl_examples;

namespace {

std::string cell(const sim::Metrics<double>& m) {
  char b[64];
  if (m.completed) {
    std::snprintf(b, sizeof b, "%.3f/%.3f", double(m.mean_abs_error), double(m.max_abs_error));
    return b;
  }
  return "**" + sim::short_stop_reason(m.stop_reason) + "**";
}

template <class Model>
void table(const char* title, const Model& robot, const Footprint<double>& fp,
           const std::vector<sim::ControllerEntry<Model>>& ctrls, const std::vector<std::string>& only) {
  const auto scs = sim::scenarios::adversarial(robot, fp);
  std::printf("\n**%s** (`%s`)\n\n| scenario |", title, Model::name);
  for (const auto& c : ctrls) std::printf(" %s |", c.name.c_str());
  std::printf("\n|---|");
  for (std::size_t i = 0; i < ctrls.size(); ++i) std::printf("---|");
  std::printf("\n");
  for (const auto& sc : scs) {
    bool wanted = only.empty();
    for (const auto& o : only) wanted = wanted || sc.name.find(o) != std::string::npos;
    if (!wanted) continue;
    std::fprintf(stderr, "%s: %s ...\n", Model::name, sc.name.c_str());
    std::printf("| %s |", sc.name.c_str());
    for (const auto& c : ctrls) {
      auto plant = sc.make_plant();
      if (!plant) {
        std::printf(" plant: %s |", plant.message().c_str());
        continue;
      }
      sim::RunConfig<double> cfg = sc.run_config();
      cfg.record_trace = false;
      const auto r = sim::run(c.make(sc, 1.0), plant.value(), sc.route, cfg);
      std::printf(" %s |", cell(r.metrics).c_str());
    }
    std::printf("\n");
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> only;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--only" && i + 1 < argc) {
      only.push_back(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: %s [--only SUBSTRING]...\n", argv[0]);
      return 2;
    }
  }
  namespace rb = sim::robots;
  std::printf("pathctl adversarial scenarios at 1 m/s commanded: mean/max |e| [m] of completed runs, otherwise how "
              "the run ended\n");
  table("Summit XL on grass", rb::summit_xl(IcrParams<double>::grass()), rb::summit_xl_footprint<double>(),
        skid_steer_controllers(), only);
  table("Gloin, Ackermann", rb::gloin<Bicycle<double>>(), rb::gloin_footprint<double>(true), bicycle_controllers(),
        only);
  table("Gloin, bi-steer", rb::gloin<BiSteer<double>>(), rb::gloin_footprint<double>(false), bi_steer_controllers(),
        only);
  table("Arnie, omnidirectional", rb::arnie<double>(), rb::arnie_footprint<double>(), omni_controllers(), only);
  table("Differential drive (presets::lab)", presets::lab<Unicycle<double>>(), Footprint<double>{},
        unicycle_controllers(), only);
  return 0;
}
