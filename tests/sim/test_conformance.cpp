// SPDX-License-Identifier: MIT
// Conformance (issue 13.4): every controller of the comparison registry
// (examples/controllers.hpp), the obstacle-aware laws, HbzDynamic and the
// composition PlannedFollower, on every model they support, through every
// adversarial scenario (sim/adversarial.hpp): the Cartesian product, on the
// reference plant (lag, one period of delay, 50 Hz). Each run must
//  - complete the route, or end with a documented non-ok status that names
//    the reason (unreachable_goal for a car beside or beyond the end,
//    infeasible_path for a turn tighter than the car can); never "stalled"
//    or "timeout";
//  - keep its own progress (Diagnostics::s) continuous: between steps it
//    moves by less than 0.5 m plus 2.5 times the distance to the path (at a
//    raw corner or a tight turn the nearest point moves round it), except on a step that
//    reports Status::lost (a re-acquisition says so);
//  - never answer ok with a command that does not move the robot for more
//    than 50 steps (1 s);
//  - return finite commands within the model's channel limits;
//  - allocate nothing in any step after the first (8 s of each run counted).
// `pathctl_adversarial` prints the same product as tables (docs/simulation.md).
// Under the sanitizers a seeded quarter of the product runs
// (PATHCTL_CONFORMANCE_STRIDE=4, tests/CMakeLists.txt).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "controllers.hpp"
#include "pathctl/sim/adversarial.hpp"
#include "test_support.hpp"

using namespace pathctl;
using namespace pathctl_examples;

namespace {

long stride() {
  const char* s = std::getenv("PATHCTL_CONFORMANCE_STRIDE");
  const long n = s && *s ? std::strtol(s, nullptr, 10) : 1;
  return n < 1 ? 1 : n;
}

// The controller of an entry with its allocations counted, from its second
// step on (the first creates the type-erased state).
template <class Model>
struct Counted {
  using S = double;
  using Output = typename sim::AnyController<Model>::Output;
  using State = typename sim::AnyController<Model>::State;
  sim::AnyController<Model> inner;
  Output operator()(const Observation<double>& o, const Polyline<double>& p, State& st) const {
    const bool first = !st.impl;
    g_counting = !first;
    const Output out = inner(o, p, st);
    g_counting = false;
    return out;
  }
};

// `rate_hz` > 0 runs the scenarios named in `only` (all when empty) at that
// control rate instead of the reference 50 Hz.
template <class Model>
void conform(const Model& robot, const Footprint<double>& fp, const std::vector<sim::ControllerEntry<Model>>& ctrls,
             long& cell, double rate_hz = 0, const std::vector<std::string>& only = {}) {
  const long every = stride();
  const long pick = static_cast<long>(pathctl_test::seed() % static_cast<std::uint64_t>(every));
  auto scs = sim::scenarios::adversarial(robot, fp);
  const bool car = detail::has_turning_limit<Model>::value;
  for (auto& sc : scs) {
    if (!only.empty() && std::find(only.begin(), only.end(), sc.name) == only.end()) continue;
    if (rate_hz > 0) sc.rate_hz = rate_hz;
    for (const auto& c : ctrls) {
      if (cell++ % every != pick) continue;
      const double v = commanded_speed(c.name);
      auto plant = sc.make_plant();
      REQUIRE(plant.ok());
      sim::RunConfig<double> cfg = adversarial_config(sc, v);
      cfg.record_trace = true;
      const auto r = sim::run(c.make(sc, v), plant.value(), sc.route, cfg);
      const auto& m = r.metrics;
      INFO(c.name << " on " << Model::name << ", " << sc.name << " at " << v << " m/s: " << m.stop_reason
                  << ", mean/max |e| " << m.mean_abs_error << "/" << m.max_abs_error << " m");
      CHECK(m.nan_count == 0);
      // Completed, or a documented status that names why not.
      const bool named = m.final_status == Status::unreachable_goal || m.final_status == Status::infeasible_path;
      CHECK((m.completed || named));
      if (sc.name == "start_beyond_end") {
        // A robot that turns in place drives back onto the end; a car says it cannot.
        if (car) {
          CHECK(m.final_status == Status::unreachable_goal);
        } else {
          CHECK(m.completed);
        }
      }
      if (sc.name == "u_turn_0.4m" && std::string(Model::name) == "bicycle") {
        // 0.81 m is the car's smallest radius: it cuts the turn (the default
        // TightTurnMode::cut), within 2 R of the path, and completes.
        CHECK(m.completed);
        CHECK(m.max_abs_error <= 2 * 0.81);
      }
      // Continuous progress, no ok stall, commands within the limits.
      const auto limits = sc.nominal.channel_limits();  // the limits the controller is told
      int stall = 0, worst_stall = 0;
      bool continuous = true, within = true;
      std::string jump;
      for (std::size_t k = 0; k < r.trace.size(); ++k) {
        const auto& row = r.trace[k];
        const bool moves = std::abs(row.v_cmd) + std::abs(row.omega_cmd) > 1e-6;
        stall = (row.status == Status::ok && !moves) ? stall + 1 : 0;
        worst_stall = std::max(worst_stall, stall);
        // A raw corner or a tight turn moves the nearest point round it by up
        // to about 2.5 times the distance to the path (before or after the
        // step): that is the same pass, not a jump.
        const double off = k > 0 ? std::max(std::abs(row.error), std::abs(r.trace[k - 1].error)) : 0.0;
        // The pushed loop (issue 39.1): the measured pose jumps 3 m back and
        // then forward again; the progress may follow by those 3 m, flagged
        // or not, but never to the path's end 70 m ahead.
        const bool pushed = sc.name == "pushed_near_closed_loop";
        if (k > 0 && row.subpath == r.trace[k - 1].subpath && (row.status != Status::lost || pushed) &&
            std::abs(row.progress - r.trace[k - 1].progress) >= 0.5 + 2.5 * off + (pushed ? 3.0 : 0.0)) {
          if (continuous) {
            jump = "progress jumps at t = " + std::to_string(row.t) + " s: " + std::to_string(r.trace[k - 1].progress) +
                   " -> " + std::to_string(row.progress) + " m, status " + to_string(row.status);
          }
          continuous = false;
        }
        for (std::size_t i = 0; i < limits.size(); ++i) {
          if (!(std::abs(row.command[i]) <= limits[i] * (1 + 1e-9) + 1e-12)) within = false;
        }
      }
      CHECK(worst_stall <= 50);
      INFO(jump);
      CHECK(continuous);
      CHECK(within);
      // Nothing allocated by any step after the first.
      auto again = sc.make_plant();
      sim::RunConfig<double> quick = sc.run_config();
      quick.record_trace = false;
      quick.max_time = 8.0;
      g_allocations = 0;
      (void)sim::run(Counted<Model>{c.make(sc, v)}, again.value(), sc.route, quick);
      CHECK(g_allocations.load() == 0);
    }
  }
}

}  // namespace

TEST_CASE("Conformance: every controller x model x adversarial scenario", "[conformance][issue13]") {
  namespace rb = sim::robots;
  long cell = 0;
  SECTION("Summit XL on grass") {
    conform(rb::summit_xl(IcrParams<double>::grass()), rb::summit_xl_footprint<double>(), adversarial_controllers<SkidSteer<double>>(),
            cell);
  }
  SECTION("Gloin, Ackermann") {
    cell = 1000;
    conform(rb::gloin<Bicycle<double>>(), rb::gloin_footprint<double>(true), adversarial_controllers<Bicycle<double>>(), cell);
  }
  SECTION("Gloin, bi-steer") {
    cell = 2000;
    conform(rb::gloin<BiSteer<double>>(), rb::gloin_footprint<double>(false), adversarial_controllers<BiSteer<double>>(), cell);
  }
  SECTION("Arnie, omnidirectional") {
    cell = 3000;
    conform(rb::arnie<double>(), rb::arnie_footprint<double>(), adversarial_controllers<Omni<double>>(), cell);
  }
  SECTION("Differential drive (presets::lab)") {
    cell = 4000;
    conform(presets::lab<Unicycle<double>>(), Footprint<double>{}, adversarial_controllers<Unicycle<double>>(), cell);
  }
}

// Issue 39.1 at a slow loop: the loops and the pushed loop at dt 0.1 s
// (10 Hz, one period of delay), every controller x model, the same checks.
TEST_CASE("Conformance at dt 0.1: the near-closed loop, pushed and not, and the path that runs back beside itself",
          "[conformance][issue39]") {
  namespace rb = sim::robots;
  const std::vector<std::string> only{"near_closed_loop", "pushed_near_closed_loop", "runs_back_beside"};
  long cell = 0;
  SECTION("Summit XL on grass") {
    conform(rb::summit_xl(IcrParams<double>::grass()), rb::summit_xl_footprint<double>(),
            adversarial_controllers<SkidSteer<double>>(), cell, 10.0, only);
  }
  SECTION("Gloin, Ackermann") {
    cell = 1000;
    conform(rb::gloin<Bicycle<double>>(), rb::gloin_footprint<double>(true), adversarial_controllers<Bicycle<double>>(),
            cell, 10.0, only);
  }
  SECTION("Gloin, bi-steer") {
    cell = 2000;
    conform(rb::gloin<BiSteer<double>>(), rb::gloin_footprint<double>(false), adversarial_controllers<BiSteer<double>>(),
            cell, 10.0, only);
  }
  SECTION("Arnie, omnidirectional") {
    cell = 3000;
    conform(rb::arnie<double>(), rb::arnie_footprint<double>(), adversarial_controllers<Omni<double>>(), cell, 10.0, only);
  }
  SECTION("Differential drive (presets::lab)") {
    cell = 4000;
    conform(presets::lab<Unicycle<double>>(), Footprint<double>{}, adversarial_controllers<Unicycle<double>>(), cell, 10.0,
            only);
  }
}
