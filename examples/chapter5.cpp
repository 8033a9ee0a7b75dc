// SPDX-License-Identifier: MIT
// pathctl_chapter5: the chapter 5 obstacle experiment in the simulator. The
// 99.15 m oval (three laps of 33.05 m) with three 0.5 m boxes on the path,
// driven at a desired speed of 2.5 m/s on the Summit XL plant (tread lag
// 0.15 s, one period of delay) by
//   - the proposed system: LocalPlanner (5 Hz) + Hbz (PlannedFollower),
//   - the dynamic window approach (Dwa) with its defaults and with a tuning
//     that passes the boxes,
//   - the potential field (PotentialField),
//   - each of the three with the gains pathctl_tune found for it on other
//     courses (pathctl_tune --robot obstacles; docs/planning.md).
// Prints laps completed, collisions, stops (steps the controller reported
// blocked), mean speed, minimum clearance and why the run ended, and a
// table of the local planner's search orders on the oval without boxes;
// writes the driven paths as SVG.
//   pathctl_chapter5 [OUT_DIR]
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "controllers.hpp"
#include "pathctl/pathctl.hpp"
#include "pathctl/sim/sim.hpp"

using namespace pathctl;
using S = double;

namespace {

struct Line {
  std::string name;
  sim::Metrics<S> m;
  std::vector<double> x, y;
};

template <class Law>
Line drive(const std::string& name, const Law& law, const sim::Scenario<SkidSteer<S>>& sc) {
  auto plant = sc.make_plant().value();
  const auto r = sim::run(law, plant, sc.route, sc.run_config());
  Line l{name, r.metrics, {}, {}};
  for (const auto& t : r.trace) {
    l.x.push_back(t.true_pose.x);
    l.y.push_back(t.true_pose.y);
  }
  return l;
}

using Planned = PlannedFollower<LocalPlanner<SkidSteer<S>>, Hbz<SkidSteer<S>>>;

Planned proposed(const sim::Scenario<SkidSteer<S>>& sc, SearchOrder order = SearchOrder::beam) {
  LocalPlanner<SkidSteer<S>>::Params lp;
  lp.footprint = sc.footprint;
  lp.order = order;
  Hbz<SkidSteer<S>>::Params hp;
  hp.v_max = 2.5;
  hp.max_omega = sc.max_omega;
  return Planned(LocalPlanner<SkidSteer<S>>(lp, sc.nominal), Hbz<SkidSteer<S>>(sc.nominal, hp));
}

}  // namespace

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "chapter5-out";
  std::filesystem::create_directories(out);
  const auto sc = sim::scenarios::chapter5_oval<S>();

  std::vector<Line> lines;
  lines.push_back(drive("LocalPlanner + Hbz", proposed(sc), sc));
  {
    Dwa<SkidSteer<S>>::Params dp;
    dp.footprint = sc.footprint;
    dp.v_max = 2.5;
    lines.push_back(drive("Dwa (defaults)", Dwa<SkidSteer<S>>(sc.nominal, dp), sc));
    dp.alpha = 0.2;
    dp.heading_time = 2.0;
    dp.aim_distance = 4.0;
    lines.push_back(drive("Dwa (alpha 0.2, heading 2 s, aim 4 m)", Dwa<SkidSteer<S>>(sc.nominal, dp), sc));
  }
  {
    PotentialField<SkidSteer<S>>::Params pp;
    pp.footprint = sc.footprint;
    pp.speed = 2.5;
    lines.push_back(drive("PotentialField", PotentialField<SkidSteer<S>>(sc.nominal, pp), sc));
  }
  // The same three systems with the gains the tuner found for them on two
  // other courses with boxes (examples/controllers.hpp, tuned_gains).
  for (const auto& k : pathctl_examples::obstacle_laws()) {
    const std::vector<double> x = pathctl_examples::tuned_gains("obstacles", k.key);
    if (x.size() == k.law.gains.size()) lines.push_back(drive(k.display + ", tuned", k.law.make(sc, 2.5, x), sc));
  }

  std::printf("pathctl chapter 5: oval %.2f m (3 laps), three 0.5 m boxes, desired speed 2.5 m/s, Summit XL plant\n\n",
              double(sc.length()));
  std::printf("%-40s %6s %6s %6s %10s %10s  %s\n", "controller", "laps", "hits", "stops", "mean v", "clearance",
              "end");
  for (const auto& l : lines) {
    std::printf("%-40s %6.2f %6d %6d %6.2f m/s %8.2f m  %s\n", l.name.c_str(), double(l.m.laps), l.m.collisions,
                l.m.stops, double(l.m.mean_speed), double(std::max<S>(l.m.min_clearance, 0)), l.m.stop_reason.c_str());
  }
  std::printf("(thesis, real robot: proposed approach 1.95 m/s without collision; DWA stopped at the third\n"
              " obstacle; the potential field ran over one)\n\n");

  // Search orders on the oval without boxes: how well the local path keeps
  // to the global path.
  auto free_oval = sc;
  free_oval.obstacles.clear();
  std::printf("local planner search orders, oval without boxes (mean / max |e| to the global path):\n");
  const std::pair<SearchOrder, const char*> orders[] = {{SearchOrder::beam, "beam (default)"},
                                                         {SearchOrder::breadth_first, "breadth-first"},
                                                         {SearchOrder::a_star, "A*"},
                                                         {SearchOrder::greedy, "greedy"}};
  for (const auto& o : orders) {
    const Line l = drive(o.second, proposed(free_oval, o.first), free_oval);
    std::printf("  %-16s mean |e| %.3f m, max |e| %.3f m, mean v %.2f m/s, laps %.2f\n", o.second,
                double(l.m.mean_abs_error), double(l.m.max_abs_error), double(l.m.mean_speed), double(l.m.laps));
  }

  sim::Figure fig("Chapter 5: oval with three boxes at 2.5 m/s", "x [m]", "y [m]", true, 1000, 620);
  {
    std::vector<double> rx, ry;
    const auto& p = sc.route.front();
    for (Index i = 0; i < p.size(); i += 4) {
      rx.push_back(p.vertex(i).x);
      ry.push_back(p.vertex(i).y);
    }
    fig.line(rx, ry, "#cccccc", 3.0, "global path");
  }
  for (std::size_t i = 0; i < lines.size(); ++i) fig.line(lines[i].x, lines[i].y, sim::palette(i), 1.2, lines[i].name);
  for (std::size_t k = 0; k < sc.obstacles.size(); ++k) {
    sim::draw_obstacle(fig, sc.obstacles[k], "#000000", k == 0 ? "obstacle (box)" : "", "box " + std::to_string(k + 1));
  }
  fig.save(out + "/chapter5_oval.svg");
  std::printf("\nwrote %s/chapter5_oval.svg\n", out.c_str());
  return lines.front().m.collisions == 0 && lines.front().m.completed ? 0 : 1;
}
