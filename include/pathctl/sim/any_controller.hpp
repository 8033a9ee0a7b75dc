// SPDX-License-Identifier: MIT
// pathctl::sim - AnyController: a type-erased controller for one model, so
// that comparison tools can hold different laws in one list. It is itself a
// controller (same call, its State creates the erased state on first use).
// It allocates and is meant for simulation and tooling, not for firmware.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>

#include "pathctl/core/contract.hpp"
#include "pathctl/path/polyline.hpp"

namespace pathctl {
namespace sim {

/// A type-erased controller for one model (simulation and tools only: it allocates).
template <class Model>
class AnyController {
 public:
  /// Scalar type (float or double).
  using S = typename Model::Scalar;
  /// The model's native command.
  using Command = typename Model::Command;
  /// Result of one step: command, status, diagnostics.
  using Output = pathctl::Output<Command, S>;

  /// Caller-owned state: holds the wrapped controller's state.
  struct State {
    std::shared_ptr<void> impl;  ///< the wrapped controller's state
  };

  AnyController() = default;

  /// Wrap controller `c` (copied) under a display name.
  template <class C>
  AnyController(std::string name, C c) : name_(std::move(name)) {
    auto ctrl = std::make_shared<C>(std::move(c));
    make_ = [] { return std::shared_ptr<void>(std::make_shared<typename C::State>()); };
    step_ = [ctrl](const Observation<S>& o, const Polyline<S>& p, void* st) {
      return (*ctrl)(o, p, *static_cast<typename C::State*>(st));
    };
  }

  /// Display name.
  const std::string& name() const noexcept { return name_; }
  /// True when a controller is held.
  explicit operator bool() const noexcept { return static_cast<bool>(step_); }

  /// One step of the wrapped controller (creates its state on first use).
  Output operator()(const Observation<S>& o, const Polyline<S>& p, State& st) const {
    if (!st.impl) st.impl = make_();
    return step_(o, p, st.impl.get());
  }

 private:
  std::string name_;
  std::function<std::shared_ptr<void>()> make_;
  std::function<Output(const Observation<S>&, const Polyline<S>&, void*)> step_;
};

}  // namespace sim
}  // namespace pathctl
