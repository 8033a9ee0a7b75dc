// SPDX-License-Identifier: MIT
// pathctl Python bindings - planning and the compositions: LocalPlanner
// (chapter 5) with a plan() for Python, PlannedFollower (local planner +
// follower: Hbz on SkidSteer, Stanley on Bicycle, PurePursuit on Unicycle)
// and TargetFollower (the chapter-5 person follower on SkidSteer).
#include "bind.hpp"

namespace pathctl_py {

namespace {

template <class Model>
void bind_local_planner(py::module_& m) {
  using LP = LocalPlanner<Model>;
  const std::string name = std::string("LocalPlanner_") + model_name<Model>();
  py::class_<LP> cls(m, name.c_str(), "The local planner of chapter 5 (circular discretisation, costs of eq. 5.1).");
  bind_struct<typename LP::Params>(cls, "Params", "Parameters of the local planner.",
                                   [](auto& b) { fields_LocalPlannerParams(b); });
  cls.def(py::init([](const typename LP::Params& p, const Model& model) {
            raise_if_invalid(model.validate(), "LocalPlanner model");
            LP lp(p, model);
            raise_if_invalid(lp.params().validate(), "LocalPlanner params");
            return lp;
          }),
          py::arg("params"), py::arg("model"), "The planner for `model` (its wheelbase, where it has one).")
      .def_property_readonly("params", [](const LP& lp) { return lp.params(); })
      .def(
          "plan",
          [](const LP& lp, const Pose2<S>& start, S speed, const Polyline<S>& global, const ObstacleSet<S>& obstacles) {
            typename LP::Workspace ws;
            Status st;
            {
              py::gil_scoped_release release;
              ws.reserve(lp.params());
              st = lp.plan(start, speed, global, obstacles, ws);
            }
            return py::make_tuple(st, ws.path);
          },
          py::arg("start"), py::arg("speed"), py::arg("global_path"), py::arg("obstacles"),
          "One plan from `start` at `speed` [m/s] along `global_path` around `obstacles`: (Status, local Polyline).");
  cls.attr("model_type") = class_of<Model>();
}

template <class Model, class Follower>
void bind_planned_follower(py::module_& m, const char* follower_name) {
  using LP = LocalPlanner<Model>;
  using PF = PlannedFollower<LP, Follower>;
  const std::string name = std::string("PlannedFollower_") + model_name<Model>();
  auto cls = bind_law_class<Model, PF>(
      m, name, "PlannedFollower",
      "A local planner and a path follower as one controller (section 5.2): replans a local path around "
      "obstacles, follows it, reports progress on the global path.",
      [](auto& b) { fields_PlannedFollowerParams(b); });
  cls.def(py::init([](const LP& planner, const Follower& follower, const typename PF::Params& p) {
            raise_if_invalid(p.validate(), "PlannedFollower params");
            PF c(planner, follower, p);
            if (!c.valid()) throw py::value_error("PlannedFollower: the planner or the follower is not valid");
            return c;
          }),
          py::arg("planner"), py::arg("follower"), py::arg("params"));
  cls.def_static(
      "from_model",
      [](const Model& model, const typename PF::Params& p) {
        raise_if_invalid(model.validate(), "PlannedFollower model");
        raise_if_invalid(p.validate(), "PlannedFollower params");
        return PF(LP(typename LP::Params{}, model), Follower(model, typename Follower::Params{}), p);
      },
      py::arg("model"), py::arg("params"), "The default planner and follower for `model` with `params`.");
  cls.def_property_readonly("planner", &PF::planner, "The local planner.");
  cls.def_property_readonly("follower", &PF::follower, "The path follower.");
  cls.attr("follower_type") = class_of<Follower>();
  cls.attr("follower_name") = follower_name;
}

}  // namespace

void bind_compositions(py::module_& m) {
  py::enum_<SearchOrder>(m, "SearchOrder", "Search order of the local planner (docs/planning.md).")
      .value("breadth_first", SearchOrder::breadth_first)
      .value("a_star", SearchOrder::a_star)
      .value("greedy", SearchOrder::greedy)
      .value("beam", SearchOrder::beam);
  py::enum_<PathFrame>(m, "PathFrame", "Frame of the local planner's output path.")
      .value("world", PathFrame::world)
      .value("robot", PathFrame::robot);
  bind_struct<PlannerWeights<S>>(m, "PlannerWeights", "Cost weights of the local planner (eq. 5.1).",
                                 [](auto& b) { fields_PlannerWeights(b); });
  bind_struct<typename KinematicAStar<S>::Params>(m, "KinematicAStarParams", "Kinematic A* over an occupancy grid (section 6.3.1).",
                                                  [](auto& b) { fields_KinematicAStarParams(b); });
  using SK = SkidSteer<S>;
  using BI = Bicycle<S>;
  using UN = Unicycle<S>;
  bind_local_planner<SK>(m);
  bind_local_planner<BI>(m);
  bind_local_planner<UN>(m);
  bind_planned_follower<SK, Hbz<SK>>(m, "Hbz");
  bind_planned_follower<BI, Stanley<BI>>(m, "Stanley");
  bind_planned_follower<UN, PurePursuit<UN>>(m, "PurePursuit");

  using TF = TargetFollower<SK>;
  auto cls = bind_law_class<SK, TF>(
      m, "TargetFollower_SkidSteer", "TargetFollower",
      "The chapter-5 person follower: kinematic A* to a moving target, the local planner around obstacles and "
      "HbzFollow at a desired distance.",
      [](auto& b) { fields_TargetFollowerParams(b); });
  cls.def(py::init([](const LocalPlanner<SK>& planner, const HbzFollow<SK>& follower, const TF::Params& p) {
            raise_if_invalid(p.validate(), "TargetFollower params");
            TF c(planner, follower, p);
            if (!c.valid()) throw py::value_error("TargetFollower: the planner or the follower is not valid");
            return c;
          }),
          py::arg("planner"), py::arg("follower"), py::arg("params"));
  cls.def_static(
      "from_model",
      [](const SK& model, const TF::Params& p) {
        raise_if_invalid(model.validate(), "TargetFollower model");
        raise_if_invalid(p.validate(), "TargetFollower params");
        return TF(LocalPlanner<SK>(LocalPlanner<SK>::Params{}, model), HbzFollow<SK>(model, HbzFollow<SK>::Params{}), p);
      },
      py::arg("model"), py::arg("params"), "The default planner and follower for `model` with `params`.");
}

}  // namespace pathctl_py
