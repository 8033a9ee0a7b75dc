// SPDX-License-Identifier: MIT
// pathctl_adversarial: every controller of adversarial_controllers() (the
// comparison registry, the obstacle-aware laws, HbzDynamic and
// PlannedFollower; examples/controllers.hpp) on every model it supports
// through every adversarial scenario (sim/adversarial.hpp), at 1 m/s
// commanded (0.5 m/s for gain sets tuned there): the product the
// conformance test (tests/sim/test_conformance.cpp) asserts on. Prints one
// markdown table per model: scenario x controller, each cell "mean/max |e|
// [m]" when the run completed, otherwise how it ended (the runner's stop
// reason: a status such as unreachable_goal, "stalled" or "timeout"). The
// tables of docs/simulation.md ("Adversarial scenarios") are this output.
//
//   pathctl_adversarial [--only SUBSTRING]...
#include <cstdio>
#include <string>
#include <vector>

#include "build_note.hpp"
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
      const double v = commanded_speed(c.name);
      const auto r = sim::run(c.make(sc, v), plant.value(), sc.route, adversarial_config(sc, v));
      std::printf(" %s |", cell(r.metrics).c_str());
    }
    std::printf("\n");
  }
}

}  // namespace

int main(int argc, char** argv) {
  pathctl_examples::print_build_note();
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
  std::printf("pathctl adversarial scenarios at 1 m/s commanded (0.5 m/s for the 0.5 m/s gain sets): mean/max |e| [m] "
              "of completed runs, otherwise how the run ended\n");
  table("Summit XL on grass", rb::summit_xl(IcrParams<double>::grass()), rb::summit_xl_footprint<double>(),
        adversarial_controllers<SkidSteer<double>>(), only);
  table("Gloin, Ackermann", rb::gloin<Bicycle<double>>(), rb::gloin_footprint<double>(true), adversarial_controllers<Bicycle<double>>(),
        only);
  table("Gloin, bi-steer", rb::gloin<BiSteer<double>>(), rb::gloin_footprint<double>(false), adversarial_controllers<BiSteer<double>>(),
        only);
  table("Arnie, omnidirectional", rb::arnie<double>(), rb::arnie_footprint<double>(), adversarial_controllers<Omni<double>>(), only);
  table("Differential drive (presets::lab)", presets::lab<Unicycle<double>>(), Footprint<double>{},
        adversarial_controllers<Unicycle<double>>(), only);
  return 0;
}
