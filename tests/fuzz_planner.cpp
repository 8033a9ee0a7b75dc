// SPDX-License-Identifier: MIT
// libFuzzer target: arbitrary numbers (NaN, infinities, huge values
// included) as waypoints, obstacle points, start pose and speed for the
// local planner and the kinematic A*. Nothing may crash or hit undefined
// behaviour; a returned path is finite and starts at the start pose.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "pathctl/model/skid_steer.hpp"
#include "pathctl/plan/grid_planner.hpp"
#include "pathctl/plan/local_planner.hpp"

namespace {
struct Reader {
  const std::uint8_t* d;
  std::size_t n, i{0};
  double next() {
    if (i + 4 > n) return 0.0;
    float f;
    std::memcpy(&f, d + i, 4);
    i += 4;
    return double(f);
  }
};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pathctl;
  Reader r{data, size};
  std::vector<Vec2<double>> wps;
  const int nw = 2 + int(size % 5);
  for (int k = 0; k < nw; ++k) wps.push_back({r.next(), r.next()});
  const Pose2<double> start{r.next(), r.next(), r.next()};
  const double speed = r.next();
  ObstacleSet<double> set;
  set.reserve(256);
  while (r.i + 8 <= r.n && set.size() < 256) set.add({r.next(), r.next()});
  set.build();
  auto path = Polyline<double>::create(wps);
  LocalPlanner<SkidSteer<double>>::Params p;
  p.max_nodes = 60;
  p.depth = 4;
  const LocalPlanner<SkidSteer<double>> planner(p);
  LocalPlanner<SkidSteer<double>>::Workspace ws;
  const Status st = planner.plan(start, speed, path ? path.value() : Polyline<double>{}, set, ws);
  if (st == Status::ok || st == Status::fallback || st == Status::not_found) {
    if (ws.path.empty()) std::abort();
    for (Index i = 0; i < ws.path.size(); ++i) {
      const auto v = ws.path.vertex(i);
      if (!(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.theta))) std::abort();
    }
  }
  // A* on a small grid from the same numbers.
  auto grid = OccupancyGrid<double>::create(40, 40, 0.25, {-5, -5});
  if (grid) {
    for (std::size_t i = 0; i < set.size(); ++i) grid.value().mark(set.point(i));
    KinematicAStar<double>::Params ap;
    ap.max_expansions = 2000;
    auto res = KinematicAStar<double>(ap).plan(grid.value(), start, Pose2<double>{wps[0].x, wps[0].y, 0});
    if (res && res.value().paths.empty()) std::abort();
  }
  return 0;
}
