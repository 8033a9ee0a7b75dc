// SPDX-License-Identifier: MIT
// Explicit instantiation of every public class template for float and double
// (compiled with -fno-exceptions -fno-rtti and the full warning set), so that
// code paths no test happens to use still compile cleanly for both scalars.
#include "pathctl/pathctl.hpp"
#include "pathctl/sim/sim.hpp"

#include <sstream>

#define PATHCTL_INSTANTIATE_FOR(S)                          \
  template class pathctl::Result<pathctl::Polyline<S>>;     \
  template class pathctl::Polyline<S>;                      \
  template class pathctl::shapes::Builder<S>;               \
  template class pathctl::Unicycle<S>;                      \
  template class pathctl::SkidSteer<S>;                     \
  template class pathctl::Bicycle<S>;                       \
  template class pathctl::BiSteer<S>;                       \
  template class pathctl::Omni<S>;                          \
  template class pathctl::PurePursuit<pathctl::Unicycle<S>>;  \
  template class pathctl::PurePursuit<pathctl::SkidSteer<S>>; \
  template class pathctl::PurePursuit<pathctl::Bicycle<S>>;   \
  template class pathctl::PurePursuit<pathctl::BiSteer<S>>;   \
  template class pathctl::PurePursuit<pathctl::Omni<S>>;     \
  template class pathctl::Hbz<pathctl::SkidSteer<S>>;        \
  template class pathctl::HbzDynamic<pathctl::SkidSteer<S>>; \
  template class pathctl::HbzFollow<pathctl::SkidSteer<S>>;  \
  template class pathctl::Slpinl<pathctl::Unicycle<S>>;      \
  template class pathctl::Slpinl<pathctl::SkidSteer<S>>;     \
  template class pathctl::Pbr<pathctl::SkidSteer<S>>;        \
  template class pathctl::IcrEkf<S>;                         \
  template class pathctl::Pid<S>;                            \
  template class pathctl::Stanley<pathctl::Bicycle<S>>;      \
  template class pathctl::Stanley<pathctl::BiSteer<S>>;      \
  template class pathctl::InputScaling<pathctl::Unicycle<S>>; \
  template class pathctl::InputScaling<pathctl::Bicycle<S>>; \
  template class pathctl::InputScaling<pathctl::BiSteer<S>>; \
  template class pathctl::AckermannPid<pathctl::Bicycle<S>>; \
  template class pathctl::ObstacleSet<S>;                    \
  template class pathctl::OrthExp<pathctl::Omni<S>>;         \
  template class pathctl::OrthExp<pathctl::Unicycle<S>>;     \
  template class pathctl::OrthExp<pathctl::SkidSteer<S>>;    \
  template class pathctl::OrthExp<pathctl::Bicycle<S>>;      \
  template class pathctl::OrthExp<pathctl::BiSteer<S>>;      \
  template class pathctl::Ofc<pathctl::Unicycle<S>>;         \
  template class pathctl::Ofc<pathctl::Bicycle<S>>;          \
  template class pathctl::Dwa<pathctl::Unicycle<S>>;         \
  template class pathctl::Dwa<pathctl::SkidSteer<S>>;        \
  template class pathctl::Dwa<pathctl::Bicycle<S>>;          \
  template class pathctl::PotentialField<pathctl::SkidSteer<S>>; \
  template class pathctl::PotentialField<pathctl::Omni<S>>;  \
  template class pathctl::PotentialField<pathctl::Bicycle<S>>; \
  template class pathctl::LocalPlanner<pathctl::Bicycle<S>>; \
  template class pathctl::LocalPlanner<pathctl::SkidSteer<S>>; \
  template class pathctl::LocalPlanner<pathctl::Unicycle<S>>; \
  template class pathctl::PlannedFollower<pathctl::LocalPlanner<pathctl::SkidSteer<S>>, pathctl::Hbz<pathctl::SkidSteer<S>>>; \
  template class pathctl::PlannedFollower<pathctl::LocalPlanner<pathctl::Bicycle<S>>, pathctl::Stanley<pathctl::Bicycle<S>>>; \
  template class pathctl::OccupancyGrid<S>;                  \
  template class pathctl::KinematicAStar<S>;                 \
  template struct pathctl::StaticSegment<S>;                 \
  template class pathctl::TargetFollower<pathctl::SkidSteer<S>>; \
  template class pathctl::sim::Plant<pathctl::Unicycle<S>>;  \
  template class pathctl::sim::Plant<pathctl::SkidSteer<S>>; \
  template class pathctl::sim::Plant<pathctl::Bicycle<S>>;   \
  template class pathctl::sim::Plant<pathctl::BiSteer<S>>;   \
  template class pathctl::sim::Plant<pathctl::Omni<S>>;      \
  template struct pathctl::sim::Scenario<pathctl::SkidSteer<S>>; \
  template class pathctl::sim::AnyController<pathctl::SkidSteer<S>>;

PATHCTL_INSTANTIATE_FOR(float)
PATHCTL_INSTANTIATE_FOR(double)

// Member templates are instantiated by use.
namespace {
template <class S, class Model>
[[maybe_unused]] void use_step() {
  const auto path = pathctl::shapes::lemniscate<S>(S(20)).value();
  const pathctl::PurePursuit<Model> c(pathctl::presets::lab<Model>());
  typename pathctl::PurePursuit<Model>::State st;
  pathctl::Observation<S> o;
  o.dt = S(0.02);  // [s]
  (void)c(o, path, st);
}
}  // namespace

template <class S>
[[maybe_unused]] void use_sim() {
  auto sc = pathctl::sim::scenarios::reference<S>();
  auto plant = sc.make_plant().value();
  (void)pathctl::sim::run(pathctl::PurePursuit<pathctl::SkidSteer<S>>(sc.nominal, {}), plant, sc.route,
                          sc.run_config());
}

template <class S, template <class> class C, class Model>
[[maybe_unused]] void use_law() {
  const auto path = pathctl::shapes::lemniscate<S>(S(20)).value();
  const C<Model> c(pathctl::presets::lab<Model>());
  typename C<Model>::State st;
  pathctl::Observation<S> o;
  o.dt = S(0.02);  // [s]
  (void)c(o, path, st);
}

void pathctl_instantiate_steps();
void pathctl_instantiate_steps() {
  use_step<float, pathctl::Unicycle<float>>();
  use_step<double, pathctl::Unicycle<double>>();
  use_step<float, pathctl::SkidSteer<float>>();
  use_step<double, pathctl::SkidSteer<double>>();
  use_step<float, pathctl::Bicycle<float>>();
  use_step<double, pathctl::Bicycle<double>>();
  use_step<float, pathctl::BiSteer<float>>();
  use_step<double, pathctl::BiSteer<double>>();
  use_step<float, pathctl::Omni<float>>();
  use_step<double, pathctl::Omni<double>>();
  use_law<float, pathctl::Hbz, pathctl::SkidSteer<float>>();
  use_law<double, pathctl::Hbz, pathctl::SkidSteer<double>>();
  use_law<float, pathctl::HbzDynamic, pathctl::SkidSteer<float>>();
  use_law<double, pathctl::HbzDynamic, pathctl::SkidSteer<double>>();
  use_law<float, pathctl::HbzFollow, pathctl::SkidSteer<float>>();
  use_law<double, pathctl::HbzFollow, pathctl::SkidSteer<double>>();
  use_law<float, pathctl::Slpinl, pathctl::Unicycle<float>>();
  use_law<double, pathctl::Slpinl, pathctl::SkidSteer<double>>();
  use_law<float, pathctl::Pbr, pathctl::SkidSteer<float>>();
  use_law<double, pathctl::Pbr, pathctl::SkidSteer<double>>();
  use_law<float, pathctl::Stanley, pathctl::Bicycle<float>>();
  use_law<double, pathctl::Stanley, pathctl::BiSteer<double>>();
  use_law<float, pathctl::InputScaling, pathctl::Unicycle<float>>();
  use_law<double, pathctl::InputScaling, pathctl::Bicycle<double>>();
  use_law<float, pathctl::InputScaling, pathctl::BiSteer<float>>();
  use_law<float, pathctl::AckermannPid, pathctl::Bicycle<float>>();
  use_law<double, pathctl::AckermannPid, pathctl::Bicycle<double>>();
  use_law<float, pathctl::OrthExp, pathctl::Omni<float>>();
  use_law<double, pathctl::OrthExp, pathctl::BiSteer<double>>();
  use_law<float, pathctl::OrthExp, pathctl::Unicycle<float>>();
  use_law<float, pathctl::Ofc, pathctl::SkidSteer<float>>();
  use_law<double, pathctl::Ofc, pathctl::Bicycle<double>>();
  use_law<float, pathctl::Dwa, pathctl::SkidSteer<float>>();
  use_law<double, pathctl::Dwa, pathctl::Bicycle<double>>();
  use_law<float, pathctl::PotentialField, pathctl::Omni<float>>();
  use_law<double, pathctl::PotentialField, pathctl::Bicycle<double>>();
  {
    auto law = pathctl::with_speed_policy(pathctl::OrthExp<pathctl::Omni<float>>(pathctl::presets::lab<pathctl::Omni<float>>()), pathctl::HeuristicSpeed<float>{});
    decltype(law)::State st;
    const auto path = pathctl::shapes::line<float>(5.0f).value();
    (void)law(pathctl::Observation<float>{}, path, st);
    auto both = pathctl::with_speed_policy(pathctl::Hbz<pathctl::SkidSteer<double>>(pathctl::presets::lab<pathctl::SkidSteer<double>>()),
                                           pathctl::Compose<pathctl::SpeedLimit<double>, pathctl::GoalPolicy<double>,
                                                            pathctl::ObstaclePolicy<double>>{});
    decltype(both)::State st2;
    const auto p2 = pathctl::shapes::line<double>(5.0).value();
    (void)both(pathctl::Observation<double>{}, p2, st2);
  }
  {
    // Planners: plan() and the composed steps.
    const auto path = pathctl::shapes::line<float>(5.0f).value();
    pathctl::ObstacleSet<float> set;
    pathctl::LocalPlanner<pathctl::Bicycle<float>>::Workspace ws;
    (void)pathctl::LocalPlanner<pathctl::Bicycle<float>>({}, pathctl::presets::lab<pathctl::Bicycle<float>>()).plan(pathctl::Pose2<float>{}, 1.0f, path, set, ws);
    using PF = pathctl::PlannedFollower<pathctl::LocalPlanner<pathctl::SkidSteer<double>>, pathctl::Hbz<pathctl::SkidSteer<double>>>;
    PF::State pst;
    const auto p2 = pathctl::shapes::line<double>(5.0).value();
    (void)PF(pathctl::LocalPlanner<pathctl::SkidSteer<double>>({}, pathctl::presets::lab<pathctl::SkidSteer<double>>()), pathctl::Hbz<pathctl::SkidSteer<double>>(pathctl::presets::lab<pathctl::SkidSteer<double>>()))(
        pathctl::Observation<double>{}, p2, pst);
    using TF = pathctl::TargetFollower<pathctl::SkidSteer<float>>;
    TF::State tst;
    (void)TF(pathctl::LocalPlanner<pathctl::SkidSteer<float>>({}, pathctl::presets::lab<pathctl::SkidSteer<float>>()), pathctl::HbzFollow<pathctl::SkidSteer<float>>(pathctl::presets::lab<pathctl::SkidSteer<float>>()))(
        pathctl::Observation<float>{}, path, tst);
    auto grid = pathctl::OccupancyGrid<float>::create(10, 10, 0.1f).value();
    (void)pathctl::KinematicAStar<float>{}.plan(grid, pathctl::Pose2<float>{0.2f, 0.2f, 0}, pathctl::Pose2<float>{0.8f, 0.2f, 0});
    (void)pathctl::static_plan<float>(pathctl::Pose2<float>{}, {pathctl::StaticSegment<float>::straight(1.0f)});
  }
  {
    // The ICR fit and its CSV reader, both scalars.
    std::vector<pathctl::IcrLogSample<double>> log;
    (void)pathctl::fit_icr(log);
    std::vector<pathctl::IcrLogSample<float>> logf;
    (void)pathctl::fit_icr(logf);
    std::istringstream in("t,v_left,v_right,x,y,theta\n");
    (void)pathctl::read_icr_log_csv<double>(in);
  }
  use_sim<float>();
  use_sim<double>();
}
