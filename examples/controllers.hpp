// pathctl examples - the controller registry of the comparison tools: for
// each model, the laws that drive it and how they are configured for a
// scenario and a commanded speed. New controllers join the default
// comparison by adding an entry here.
#pragma once

#include <vector>

#include "pathctl/pathctl.hpp"
#include "pathctl/sim/comparison.hpp"

namespace pathctl_examples {

using namespace pathctl;

template <class Model>
sim::ControllerEntry<Model> pure_pursuit_entry() {
  return {"PurePursuit", [](const sim::Scenario<Model>& sc, double v) {
            typename PurePursuit<Model>::Params p;
            p.speed = v;
            return sim::AnyController<Model>("PurePursuit", PurePursuit<Model>(sc.nominal, p));
          }};
}

/// Every controller that drives a skid-steered robot.
inline std::vector<sim::ControllerEntry<SkidSteer<double>>> skid_steer_controllers() {
  return {pure_pursuit_entry<SkidSteer<double>>()};
}

/// Every controller for an Ackermann robot.
inline std::vector<sim::ControllerEntry<Bicycle<double>>> bicycle_controllers() {
  return {pure_pursuit_entry<Bicycle<double>>()};
}

/// Every controller for a bi-steerable robot.
inline std::vector<sim::ControllerEntry<BiSteer<double>>> bi_steer_controllers() {
  return {pure_pursuit_entry<BiSteer<double>>()};
}

/// Every controller for an omnidirectional robot.
inline std::vector<sim::ControllerEntry<Omni<double>>> omni_controllers() {
  return {pure_pursuit_entry<Omni<double>>()};
}

/// Every controller for a unicycle / differential drive.
inline std::vector<sim::ControllerEntry<Unicycle<double>>> unicycle_controllers() {
  return {pure_pursuit_entry<Unicycle<double>>()};
}

}  // namespace pathctl_examples
