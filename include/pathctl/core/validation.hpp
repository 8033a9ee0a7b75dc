// SPDX-License-Identifier: MIT
// pathctl - parameter validation with static messages.
//
// Every Params, model and policy has `Validation validate() const noexcept`
// (and `bool valid()`, its ok()). A failed validation names the structure,
// the field, the rule it breaks and the offending value, all as static
// strings and a number: no allocation, usable in firmware. Host code can
// format it with describe() (pathctl/core/status.hpp's Error, std::string).
#pragma once

#include <cmath>
#include <limits>
#include <cstdio>
#include <string>

#include "pathctl/core/status.hpp"

namespace pathctl {

/// Outcome of a parameter validation: ok, or which field broke which rule.
struct Validation {
  Status status{Status::ok};  ///< Status::ok or Status::invalid_params
  const char* owner{""};      ///< the structure checked, e.g. "Hbz::Params" ("" when ok)
  const char* field{""};      ///< the offending field, e.g. "gains.zeta"
  const char* rule{""};       ///< the rule it breaks, e.g. "finite and > 0"
  double value{0.0};          ///< the offending value (NaN/inf as given)
  /// Enclosing fields when nested, outermost first, e.g. {"params",
  /// "cruise", "goal"} for a law's params.cruise.goal.tolerance; unused
  /// entries are "". Deeper nesting keeps the outermost kMaxDepth.
  const char* within[4]{"", "", "", ""};
  static constexpr int kMaxDepth = 4;  ///< entries of `within`
  /// True when every field passed.
  constexpr bool ok() const noexcept { return status == Status::ok; }
  /// True when every field passed.
  constexpr explicit operator bool() const noexcept { return ok(); }
};

namespace detail {

/// Builds a Validation field by field; the first failure is kept, later
/// checks are skipped. Every check is noexcept and allocation-free.
class Validator {
 public:
  /// Checks of the structure named `owner` (a static string).
  constexpr explicit Validator(const char* owner) noexcept : owner_(owner) {}

  /// `cond` must hold for `field` with value `value`; `rule` says what it is.
  template <class T>
  Validator& that(bool cond, const char* field, T value, const char* rule) noexcept {
    if (r_.ok() && !cond) {
      r_.status = Status::invalid_params;
      r_.owner = owner_;
      r_.field = field;
      r_.rule = robot_numbers_ && std::isnan(value) ? kGiven : rule;
      r_.value = static_cast<double>(value);
    }
    return *this;
  }
  /// Finite.
  template <class T>
  Validator& finite(const char* field, T v) noexcept {
    return that(std::isfinite(v), field, v, "finite");
  }
  /// Finite and > 0.
  template <class T>
  Validator& positive(const char* field, T v) noexcept {
    return that(std::isfinite(v) && v > T(0), field, v, "finite and > 0");
  }
  /// Finite and >= 0.
  template <class T>
  Validator& nonnegative(const char* field, T v) noexcept {
    return that(std::isfinite(v) && v >= T(0), field, v, "finite and >= 0");
  }
  /// Finite and in [lo, hi]; `rule` names the range.
  template <class T>
  Validator& in(const char* field, T v, T lo, T hi, const char* rule) noexcept {
    return that(std::isfinite(v) && v >= lo && v <= hi, field, v, rule);
  }
  /// The checks that follow are of robot numbers, which have no default:
  /// a NaN (the "not set" value of every model field) fails with the rule
  /// "given: ..." instead of the range rule.
  Validator& robot_numbers() noexcept {
    robot_numbers_ = true;
    return *this;
  }
  /// The model was built from numbers (not default-constructed): `built` is
  /// false for a default-constructed model, which stands for no robot. The
  /// checks that follow are of robot numbers (robot_numbers()).
  Validator& robot(bool built) noexcept {
    that(built, "robot", std::numeric_limits<double>::quiet_NaN(),
         "built from your robot's numbers or a preset (pathctl/model/presets.hpp); a default-constructed "
         "model is no robot");
    return robot_numbers();
  }
  /// A nested structure's validation, reported within `field`.
  Validator& sub(const char* field, const Validation& v) noexcept {
    if (r_.ok() && !v.ok()) {
      r_ = v;
      for (int i = Validation::kMaxDepth - 1; i > 0; --i) r_.within[i] = r_.within[i - 1];
      r_.within[0] = field;
    }
    return *this;
  }
  /// The result.
  constexpr Validation result() const noexcept { return r_; }

 private:
  const char* owner_;
  Validation r_{};
  bool robot_numbers_{false};
  static constexpr const char* kGiven =
      "given: a robot's numbers have no defaults (use your robot's value or pathctl/model/presets.hpp)";
};

}  // namespace detail

/// The Validation as an Error with a message (host code, allocates):
/// "<within...>.<field> (<owner>) = <value>: must be <rule>", or an ok Error.
inline Error to_error(const Validation& v) {
  if (v.ok()) return Error{Status::ok, {}};
  std::string m;
  for (const char* w : v.within) {
    if (w[0] != '\0') m += std::string(w) + ".";
  }
  char value[32];
  std::snprintf(value, sizeof value, "%.6g", v.value);
  m += std::string(v.field) + " (" + v.owner + ") = " + value + ": must be " + v.rule;
  return Error{v.status, m};
}

}  // namespace pathctl
