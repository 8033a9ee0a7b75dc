// SPDX-License-Identifier: MIT
// pathctl Python bindings - the laws of skid-steered (and unicycle) robots:
// Hbz, HbzDynamic, HbzFollow, Slpinl, Pbr, and PurePursuit, OrthExp,
// InputScaling, Ofc, Dwa, PotentialField on those models.
#include "bind.hpp"

namespace pathctl_py {

void bind_controllers_skid(py::module_& m) {
  using SK = SkidSteer<S>;
  using UN = Unicycle<S>;
  bind_controller<SK, Hbz<SK>>(m, "Hbz", "HBZ: path following for skid-steered vehicles at high speed (thesis chapter 4, eq. 4.15 on the ICR model).",
                               [](auto& b) { fields_HbzParams(b); });
  bind_controller<SK, HbzDynamic<SK>>(m, "HbzDynamic", "The HBZ law backstepped into the dynamics (section 4.6, eqs. 4.44-4.50).",
                                      [](auto& b) { fields_HbzDynamicParams(b); });
  bind_controller<SK, HbzFollow<SK>>(m, "HbzFollow", "Target (person) following with the HBZ law (section 5.4, eqs. 5.2-5.4).",
                                     [](auto& b) { fields_HbzFollowParams(b); });
  bind_controller<SK, Slpinl<SK>>(m, "Slpinl", "SLPINL: Soetanto-Lapierre-Pascoal law with the Indiveri-Paulus-Ploeger speed control (section 4.7).", [](auto& b) { fields_SlpinlParams(b); });
  bind_controller<UN, Slpinl<UN>>(m, "Slpinl", "SLPINL: Soetanto-Lapierre-Pascoal law with the Indiveri-Paulus-Ploeger speed control (section 4.7).", [](auto& b) { fields_SlpinlParams(b); });
  bind_controller<SK, Pbr<SK>>(m, "Pbr", "PBR: Pentzer-Brennan-Reichard path following with the ICR EKF (section 4.8, eqs. 4.55-4.58).", [](auto& b) { fields_PbrParams(b); });
  bind_controller<SK, PurePursuit<SK>>(m, "PurePursuit", "Pure pursuit (Coulter 1992; section 6.4.2, eqs. 6.18-6.20).",
                                       [](auto& b) { fields_PurePursuitParams(b); });
  bind_controller<UN, PurePursuit<UN>>(m, "PurePursuit", "Pure pursuit (Coulter 1992; section 6.4.2, eqs. 6.18-6.20).",
                                       [](auto& b) { fields_PurePursuitParams(b); });
  bind_controller<SK, OrthExp<SK>>(m, "OrthExp", "The orthogonal-exponential approach (sections 3.2 and 3.4, eqs. 3.1-3.4, 3.11).",
                                   [](auto& b) { fields_OrthExpParams(b); });
  bind_controller<UN, OrthExp<UN>>(m, "OrthExp", "The orthogonal-exponential approach (sections 3.2 and 3.4, eqs. 3.1-3.4, 3.11).",
                                   [](auto& b) { fields_OrthExpParams(b); });
  bind_controller<UN, InputScaling<UN>>(m, "InputScaling", "Path following in chained form (De Luca, Oriolo and Samson; section 6.4.1, eqs. 6.1-6.17).",
                                        [](auto& b) { fields_InputScalingParams(b); });
  {
    auto c = bind_controller<UN, Ofc<UN>>(m, "Ofc", "The object-following controller (section 6.4.5); Mode.path follows a point ahead on the path.", [](auto& b) {
      py::enum_<typename Ofc<UN>::Mode>(b.cls(), "Mode", "Follow the object (target) or a point ahead on the path.")
          .value("target", Ofc<UN>::Mode::target)
          .value("path", Ofc<UN>::Mode::path);
      fields_OfcParams(b);
    });
    (void)c;
  }
  bind_controller<UN, Dwa<UN>>(m, "Dwa", "The dynamic window approach as a path follower (section 5.6, eqs. 5.7-5.14).", [](auto& b) { fields_DwaParams(b); });
  bind_controller<SK, Dwa<SK>>(m, "Dwa", "The dynamic window approach as a path follower (section 5.6, eqs. 5.7-5.14).", [](auto& b) { fields_DwaParams(b); });
  bind_controller<SK, PotentialField<SK>>(m, "PotentialField", "The potential field method as a path follower (section 5.5, eqs. 5.5-5.6).",
                                          [](auto& b) { fields_PotentialFieldParams(b); });
}

}  // namespace pathctl_py
