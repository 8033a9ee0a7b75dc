// SPDX-License-Identifier: MIT
// pathctl Python bindings - the models (SkidSteer, Unicycle, Bicycle,
// BiSteer, Omni) with their parameters, limits, states, native commands and
// presets; each model's step Output and its type-erased AnyController.
#include "bind.hpp"

namespace pathctl_py {

namespace {

template <class St>
void bind_pose_state(py::handle scope) {
  py::class_<St>(scope, "State", "Model state: the pose of the reference point [m, m, rad].")
      .def(py::init([](const Pose2<S>& p) { return St{p}; }), py::arg("pose") = Pose2<S>{})
      .def_readwrite("pose", &St::pose, "pose [m, m, rad]")
      .def("__repr__", [](const St& s) {
        return "State(pose=" + std::string(py::repr(py::cast(s.pose))) + ")";
      });
}

template <class Model, class LimitsFields, class ParamsFields, class StateBinder>
py::class_<Model> bind_model(py::module_& m, const char* doc, ParamsFields&& params_fields, LimitsFields&& limits_fields,
                             const char* params_name, StateBinder&& bind_state) {
  using St = typename Model::State;
  using Cmd = typename Model::Command;
  py::class_<Model> cls(m, model_name<Model>(), doc);
  bind_state(cls);
  bind_struct<typename Model::Limits>(cls, "Limits", "Actuator limits (no defaults: give every field).", limits_fields);
  if (params_name) bind_struct<typename Model::Params>(cls, "Params", "Geometry (no defaults: give every field).", params_fields);
  const std::string name = model_name<Model>();
  cls.def(py::init([name](const typename Model::Params& p, const typename Model::Limits& l) {
            Model md(p, l);
            raise_if_invalid(md.validate(), name);
            return md;
          }),
          py::arg("params"), py::arg("limits"), "The model from its numbers; ValueError names a missing or out-of-range field.")
      .def_property_readonly("params", [](const Model& md) { return md.params(); }, "The parameters (a copy).")
      .def_property_readonly("limits", [](const Model& md) { return md.limits(); }, "The limits (a copy).")
      .def_property_readonly_static("name", [](py::object) { return std::string(Model::name); }, "The model's name.")
      .def("validate", [](const Model& md) -> py::object {
             const Validation v = md.validate();
             return v.ok() ? py::object(py::none()) : py::object(py::str(to_error(v).message));
           }, "None, or the message naming the invalid field.")
      .def("max_speed", &Model::max_speed, "Largest forward speed the limits allow [m/s].")
      .def("make_state", [](const Model& md, const Pose2<S>& p, S steer) { return md.make_state(p, steer); },
           py::arg("pose"), py::arg("steer") = 0.0, "A state at `pose` (steering angle [rad] for steered models).")
      .def("from_body", [](const Model& md, S vx, S omega, const St& x) { return md.from_body(vx, omega, x); },
           py::arg("vx"), py::arg("omega"), py::arg("state") = St{},
           "The native command for a forward speed [m/s] and yaw rate [rad/s].")
      .def("body_twist", [](const Model& md, const Cmd& c, const St& x) { return md.body_twist(x, c); },
           py::arg("command"), py::arg("state") = St{}, "The body twist a native command produces.")
      .def("saturate", [](const Model& md, const Cmd& c, const St& x) { return md.saturate(c, x); },
           py::arg("command"), py::arg("state") = St{}, "The command within the limits.")
      .def("integrate", [](const Model& md, const St& x, const Cmd& c, S dt) { return md.integrate(x, c, dt); },
           py::arg("state"), py::arg("command"), py::arg("dt"), "The state after `dt` [s] with command `c` (exact).");
  return cls;
}

template <class Model>
void bind_output_and_any(py::module_& m, const char* command_name) {
  using Out = OutputOf<Model>;
  const std::string out_name = std::string("Output_") + command_name;
  if (!py::detail::get_type_info(typeid(Out))) {
    py::class_<Out>(m, out_name.c_str(), "Result of one control step: the native command, a Status and diagnostics.")
        .def(py::init<>())
        .def_readwrite("command", &Out::command, "native command, already saturated by the model")
        .def_readwrite("status", &Out::status, "ok, goal_reached, or why the command is a safe stop")
        .def_readwrite("diag", &Out::diag, "errors and internal values of this step")
        .def("__repr__", [](const Out& o) {
          return "Output(command=" + std::string(py::repr(py::cast(o.command))) + ", status=" + to_string(o.status) +
                 ")";
        });
  }
  using A = sim::AnyController<Model>;
  using St = typename A::State;
  const std::string any_name = std::string("AnyController_") + model_name<Model>();
  py::class_<A> a(m, any_name.c_str(),
                  "A controller of any law for this model (what the simulator runs); every controller converts to it.");
  py::class_<St>(a, "State", "State of the wrapped controller (created on the first call).").def(py::init<>());
  a.def_property_readonly("name", &A::name, "Display name.")
      .def("__call__", [](const A& c, const Observation<S>& o, const Polyline<S>& p, St& st) { return c(o, p, st); },
           py::arg("observation"), py::arg("path"), py::arg("state"), "One control step.");
}

template <class Cmd, class F>
void bind_command(py::module_& m, const char* name, const char* doc, F&& fields) {
  bind_struct<Cmd>(m, name, doc, fields);
  py::reinterpret_borrow<py::class_<Cmd>>(class_of<Cmd>())
      .def("to_array", [](const Cmd& c) { return c.to_array(); }, "The channels as a list.")
      .def_property_readonly_static("channel_names", [](py::object) {
        std::vector<std::string> n;
        for (const char* c : Cmd::names()) n.emplace_back(c);
        return n;
      }, "Names of the command channels.");
}

}  // namespace

void bind_models(py::module_& m) {
  bind_struct<IcrParams<S>>(m, "IcrParams",
                            "ICR parameters of a skid-steered vehicle (Figure 4.3, eqs. 4.1-4.8): x_icr, y_icr_l, "
                            "y_icr_r [m], alpha_l, alpha_r [-]; no defaults.",
                            [](auto& b) { fields_IcrParams(b); });
  py::reinterpret_borrow<py::class_<IcrParams<S>>>(class_of<IcrParams<S>>())
      .def_static("grass", &IcrParams<S>::grass, "Summit XL on grass, eq. 4.59.")
      .def_static("vinyl", &IcrParams<S>::vinyl, "Summit XL on vinyl, eq. 4.60.")
      .def_static("macadam", &IcrParams<S>::macadam, "Summit XL on macadam, eq. 4.61.")
      .def_static("rmp440", &IcrParams<S>::rmp440, "Segway RMP 440, eq. 4.62.")
      .def_static("gravel", &IcrParams<S>::gravel, "Summit XL on gravel (original implementation).")
      .def_static("corridor", &IcrParams<S>::corridor, "Summit XL in a corridor (original implementation).")
      .def_static("differential", &IcrParams<S>::differential, py::arg("track"),
                  "An ideal differential drive with wheels `track` [m] apart.");

  bind_command<TreadSpeeds<S>>(m, "TreadSpeeds", "Native command of a skid-steered vehicle: tread speeds [m/s].",
                               [](auto& b) { fields_TreadSpeeds(b); });
  bind_command<UnicycleCommand<S>>(m, "UnicycleCommand", "Native command of a unicycle: v [m/s], omega [rad/s].",
                                   [](auto& b) { fields_UnicycleCommand(b); });
  bind_command<SteerCommand<S>>(m, "SteerCommand", "Native command of a steered model: v [m/s], steer [rad].",
                                [](auto& b) { fields_SteerCommand(b); });
  bind_command<OmniCommand<S>>(m, "OmniCommand", "Native command of an omnidirectional robot: vx, vy [m/s], omega [rad/s].",
                               [](auto& b) { fields_OmniCommand(b); });

  {
    auto c = bind_model<SkidSteer<S>>(
        m, "The ICR model of a skid-steered vehicle (eqs. 4.2, 4.3, 4.8); params are IcrParams.",
        [](auto&) {}, [](auto& b) { fields_SkidSteerLimits(b); }, nullptr,
        [](auto& cl) { bind_pose_state<SkidSteer<S>::State>(cl); });
    c.attr("Params") = class_of<IcrParams<S>>();
  }
  {
    auto c = bind_model<Unicycle<S>>(m, "A differential-drive (unicycle) robot.", [](auto& b) { fields_UnicycleParams(b); },
                                     [](auto& b) { fields_UnicycleLimits(b); }, "Params",
                                     [](auto& cl) { bind_pose_state<Unicycle<S>::State>(cl); });
  }
  {
    auto c = bind_model<Bicycle<S>>(m, "Ackermann vehicle as a bicycle, rear-axle reference (eqs. 6.10, 6.12).",
                                    [](auto& b) { fields_SteeredParams(b); }, [](auto& b) { fields_SteeredLimits(b); },
                                    "Params", [](auto& cl) {
                                      bind_struct<Bicycle<S>::State>(cl, "State", "Pose [m, m, rad] and front steering angle [rad].",
                                                                     [](auto& b) { fields_SteeredState(b); });
                                    });
    c.def("front_axle", [](const Bicycle<S>& md, const Bicycle<S>::State& x) { return md.front_axle(x); },
          py::arg("state"), "Front-axle centre [m].");
  }
  {
    auto c = bind_model<BiSteer<S>>(m, "Symmetric double-steering vehicle, centre reference (eq. 6.11).",
                                    [](auto& b) { fields_SteeredParams(b); }, [](auto& b) { fields_SteeredLimits(b); },
                                    "Params", [](auto& cl) {
                                      bind_struct<BiSteer<S>::State>(cl, "State", "Pose [m, m, rad] and front steering angle [rad].",
                                                                     [](auto& b) { fields_SteeredState(b); });
                                    });
  }
  {
    py::class_<Omni<S>> c(m, "Omni", "An omnidirectional robot (kinematic).");
    bind_struct<Omni<S>::Limits>(c, "Limits", "Limits (no defaults).", [](auto& b) { fields_OmniLimits(b); });
    c.def(py::init([](const Omni<S>::Limits& l) {
            Omni<S> md({}, l);
            raise_if_invalid(md.validate(), "Omni");
            return md;
          }),
          py::arg("limits"))
        .def_property_readonly("limits", [](const Omni<S>& md) { return md.limits(); })
        .def_property_readonly_static("name", [](py::object) { return std::string(Omni<S>::name); })
        .def("max_speed", &Omni<S>::max_speed)
        .def("make_state", [](const Omni<S>& md, const Pose2<S>& p) { return md.make_state(p); }, py::arg("pose"))
        .def("integrate", [](const Omni<S>& md, const Omni<S>::State& x, const OmniCommand<S>& cmd, S dt) {
               return md.integrate(x, cmd, dt);
             }, py::arg("state"), py::arg("command"), py::arg("dt"));
    bind_pose_state<Omni<S>::State>(c);
  }

  py::module_ pr = m.def_submodule("presets", "Named robots (pathctl/model/presets.hpp).");
  pr.def("summit_xl", &presets::summit_xl<S>, py::arg("terrain") = IcrParams<S>::grass(),
         "Robotnik Summit XL (section 4.9.1): tread limit 3 m/s, 4 m/s^2, on `terrain`.");
  pr.def("rmp440", &presets::rmp440<S>, py::arg("terrain") = IcrParams<S>::rmp440(),
         "Segway RMP 440 (section 4.9.2): tread limit 8 m/s, 3 m/s^2, ICR eq. 4.62.");
  pr.def(
      "gloin",
      [](const std::string& kind) -> py::object {
        if (kind == "bicycle") return py::cast(presets::gloin<Bicycle<S>>());
        if (kind == "bi_steer") return py::cast(presets::gloin<BiSteer<S>>());
        throw py::value_error("presets.gloin: kind must be 'bicycle' or 'bi_steer'");
      },
      py::arg("kind") = "bicycle", "Gloin (chapter 3): wheelbase 0.36 m, 0.42 rad, 1.2 rad/s, 1 m/s, 1 m/s^2.");
  pr.def("arnie", &presets::arnie<S>, "Arnie (chapter 3), omnidirectional: 2 m/s, 3 rad/s, 2.5 m/s^2.");
  pr.def(
      "lab",
      [](const std::string& kind) -> py::object {
        if (kind == "skid_steer") return py::cast(presets::lab<SkidSteer<S>>());
        if (kind == "unicycle") return py::cast(presets::lab<Unicycle<S>>());
        if (kind == "bicycle") return py::cast(presets::lab<Bicycle<S>>());
        if (kind == "bi_steer") return py::cast(presets::lab<BiSteer<S>>());
        if (kind == "omni") return py::cast(presets::lab<Omni<S>>());
        throw py::value_error("presets.lab: kind must be skid_steer, unicycle, bicycle, bi_steer or omni");
      },
      py::arg("kind"), "The small lab robot of a model kind that tests and examples use.");

  bind_output_and_any<SkidSteer<S>>(m, "TreadSpeeds");
  bind_output_and_any<Unicycle<S>>(m, "UnicycleCommand");
  bind_output_and_any<Bicycle<S>>(m, "SteerCommand");
  bind_output_and_any<BiSteer<S>>(m, "SteerCommand");
  bind_output_and_any<Omni<S>>(m, "OmniCommand");
}

}  // namespace pathctl_py
