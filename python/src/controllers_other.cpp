// SPDX-License-Identifier: MIT
// pathctl Python bindings - the laws of steered (Bicycle, BiSteer) and
// omnidirectional robots: Stanley, PurePursuit, InputScaling, AckermannPid,
// OrthExp, Ofc, Dwa, PotentialField.
#include "bind.hpp"

namespace pathctl_py {

void bind_controllers_other(py::module_& m) {
  using BI = Bicycle<S>;
  using BS = BiSteer<S>;
  using OM = Omni<S>;
  bind_controller<BI, Stanley<BI>>(m, "Stanley", "Stanley (section 6.4.3, eq. 6.21).", [](auto& b) { fields_StanleyParams(b); });
  bind_controller<BS, Stanley<BS>>(m, "Stanley", "Stanley (section 6.4.3, eq. 6.21).", [](auto& b) { fields_StanleyParams(b); });
  bind_controller<BI, PurePursuit<BI>>(m, "PurePursuit", "Pure pursuit (Coulter 1992; section 6.4.2, eqs. 6.18-6.20).",
                                       [](auto& b) { fields_PurePursuitParams(b); });
  bind_controller<BS, PurePursuit<BS>>(m, "PurePursuit", "Pure pursuit (Coulter 1992; section 6.4.2, eqs. 6.18-6.20).",
                                       [](auto& b) { fields_PurePursuitParams(b); });
  bind_controller<OM, PurePursuit<OM>>(m, "PurePursuit", "Pure pursuit (Coulter 1992; section 6.4.2, eqs. 6.18-6.20).",
                                       [](auto& b) { fields_PurePursuitParams(b); });
  bind_controller<BI, InputScaling<BI>>(m, "InputScaling", "Path following in chained form (De Luca, Oriolo and Samson; section 6.4.1, eqs. 6.1-6.17).",
                                        [](auto& b) { fields_InputScalingParams(b); });
  bind_controller<BS, InputScaling<BS>>(m, "InputScaling", "Path following in chained form (De Luca, Oriolo and Samson; section 6.4.1, eqs. 6.1-6.17).",
                                        [](auto& b) { fields_InputScalingParams(b); });
  bind_controller<BI, AckermannPid<BI>>(m, "AckermannPid", "The PID line follower (section 6.4.4, eq. 6.22).",
                                        [](auto& b) { fields_AckermannPidParams(b); });
  bind_controller<BI, OrthExp<BI>>(m, "OrthExp", "The orthogonal-exponential approach (sections 3.2 and 3.4, eqs. 3.1-3.4, 3.11).",
                                   [](auto& b) { fields_OrthExpParams(b); });
  bind_controller<BS, OrthExp<BS>>(m, "OrthExp", "The orthogonal-exponential approach (sections 3.2 and 3.4, eqs. 3.1-3.4, 3.11).",
                                   [](auto& b) { fields_OrthExpParams(b); });
  bind_controller<OM, OrthExp<OM>>(m, "OrthExp", "The orthogonal-exponential approach (sections 3.2 and 3.4, eqs. 3.1-3.4, 3.11).",
                                   [](auto& b) { fields_OrthExpParams(b); });
  bind_controller<BI, Ofc<BI>>(m, "Ofc", "The object-following controller (section 6.4.5); Mode.path follows a point ahead on the path.", [](auto& b) {
    py::enum_<typename Ofc<BI>::Mode>(b.cls(), "Mode", "Follow the object (target) or a point ahead on the path.")
        .value("target", Ofc<BI>::Mode::target)
        .value("path", Ofc<BI>::Mode::path);
    fields_OfcParams(b);
  });
  bind_controller<BI, Dwa<BI>>(m, "Dwa", "The dynamic window approach as a path follower (section 5.6, eqs. 5.7-5.14).", [](auto& b) { fields_DwaParams(b); });
  bind_controller<OM, PotentialField<OM>>(m, "PotentialField", "The potential field method as a path follower (section 5.5, eqs. 5.5-5.6).",
                                          [](auto& b) { fields_PotentialFieldParams(b); });
  bind_controller<BI, PotentialField<BI>>(m, "PotentialField", "The potential field method as a path follower (section 5.5, eqs. 5.5-5.6).",
                                          [](auto& b) { fields_PotentialFieldParams(b); });
}

}  // namespace pathctl_py
