// SPDX-License-Identifier: MIT
// pathctl::detail - the skeleton every law shares (LawBase): its model, its
// parameters, their validity, the accessors of the law contract and the
// checks at the start of a step.
#pragma once

#include "pathctl/core/contract.hpp"
#include "pathctl/core/validation.hpp"

namespace pathctl {
namespace detail {

/// The skeleton every law shares: the robot model it drives, its parameters,
/// whether both passed validation, and the accessors of the law contract
/// (docs/concepts.md, "The contract"). A law derives from it, passes its name
/// (a static string) to the constructor, and reads model_, p_ and valid_.
template <class Model, class Params>
class LawBase {
 public:
  /// Scalar type (float or double).
  using S = typename Model::Scalar;
  /// The model's native command.
  using Command = typename Model::Command;
  /// Result of one step: command, status, diagnostics.
  using Output = pathctl::Output<Command, S>;

  /// The parameters.
  const Params& params() const noexcept { return p_; }
  /// The model the law was built with.
  const Model& model() const noexcept { return model_; }
  /// True when the model and the parameters passed validation; when false
  /// every step returns Status::invalid_params and the model's safe command.
  bool valid() const noexcept { return valid_; }
  /// Why valid() is false: the first failing field of the model (as
  /// "model.<field>") or of the parameters ("params.<field>"), as static
  /// strings (firmware-safe); ok when valid.
  Validation validation() const noexcept { return law_validation(name_, model_, p_); }

 protected:
  /// The checks at the start of every step (detail::precheck: the law's
  /// validity, the observation, the path): ok, or the status the step
  /// returns with the model's safe command. (Each step first checks at
  /// compile time that `Path` has the members the law reads:
  /// detail::PathInterface, whose message must come before any other.)
  template <class Path>
  Status checked(const Observation<S>& obs, const Path& path) const noexcept {
    return precheck(valid_, obs, path, model_);
  }

  /// The law named `name` (static storage) driving `model` with `params`.
  LawBase(const char* name, const Model& model, const Params& params) noexcept
      : model_(model), p_(params), valid_(model.valid() && params.valid()), name_(name) {}

  Model model_;  ///< the robot
  Params p_;     ///< the parameters
  bool valid_;   ///< model and parameters passed validation

 private:
  const char* name_;  // the law's name, for validation()
};

}  // namespace detail
}  // namespace pathctl
