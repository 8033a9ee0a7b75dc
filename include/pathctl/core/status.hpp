// SPDX-License-Identifier: MIT
// pathctl - status codes and a small Result<T> for fallible construction.
//
// Control steps never throw: they return a Status next to a safe command.
// Construction that can fail (paths from waypoints, parameter validation)
// returns Result<T>: a value, or an error code with a human-readable message.
#pragma once

#include <cassert>
#include <string>
#include <utility>

namespace pathctl {

/// Outcome of a control step, a construction or a query.
enum class Status {
  ok = 0,            ///< normal operation
  goal_reached,      ///< the end of the path is reached; the command is a stop
  invalid_input,     ///< NaN/infinite observation, dt <= 0, or similar; safe stop command
  invalid_params,    ///< controller, model or planner parameters failed validation
  empty_path,        ///< the path has no segments
  degenerate_path,   ///< the path has fewer than two distinct points
  lost,              ///< the robot is far from the path; projection re-acquired or failed
  singular,          ///< the law reached a singular configuration; safe command given
  numerical_error,   ///< a non-finite intermediate was caught; safe stop command
  not_found,         ///< a search found no solution
  fallback,          ///< a planner returned its fallback solution
  blocked,           ///< a planner found every option blocked; stop
  io_error,          ///< a file could not be read or written
  capacity_exceeded, ///< fixed caller-provided storage is too small (StaticPolyline)
  unreachable_goal,  ///< at the end of the path but not within the goal tolerance of it (beside or
                     ///< beyond the end): this law cannot drive back onto it; the command is a stop
  infeasible_path,   ///< the path ahead turns tighter than the robot can (a car-like robot's minimum
                     ///< turning radius): the robot stopped before that turn; the command is a stop
};

/// A short, stable, lower-case name for a Status.
inline const char* to_string(Status s) noexcept {
  switch (s) {
    case Status::ok: return "ok";
    case Status::goal_reached: return "goal_reached";
    case Status::unreachable_goal: return "unreachable_goal";
    case Status::infeasible_path: return "infeasible_path";
    case Status::invalid_input: return "invalid_input";
    case Status::invalid_params: return "invalid_params";
    case Status::empty_path: return "empty_path";
    case Status::degenerate_path: return "degenerate_path";
    case Status::lost: return "lost";
    case Status::singular: return "singular";
    case Status::numerical_error: return "numerical_error";
    case Status::not_found: return "not_found";
    case Status::fallback: return "fallback";
    case Status::blocked: return "blocked";
    case Status::io_error: return "io_error";
    case Status::capacity_exceeded: return "capacity_exceeded";
  }
  return "unknown";
}

/// True for statuses after which the returned command is a normal command
/// (ok, and the informational codes lost/fallback), false for failures.
inline bool is_operational(Status s) noexcept {
  return s == Status::ok || s == Status::lost || s == Status::fallback;
}

/// An error code with a message that says what was wrong and where.
struct Error {
  Status code{Status::invalid_params};  ///< what kind of failure
  std::string message;                  ///< human-readable explanation
};

/// Either a value of type T or an Error. Never throws; accessing the value of
/// an error Result is a programming error caught by an assertion.
template <class T>
class Result {
 public:
  /// A successful result holding v.
  Result(T v) : ok_(true), value_(std::move(v)) {}  // NOLINT: implicit by design
  /// A failed result holding e.
  Result(Error e) : ok_(false), value_(), error_(std::move(e)) {}  // NOLINT

  /// True when a value is held.
  bool ok() const noexcept { return ok_; }
  /// True when a value is held.
  explicit operator bool() const noexcept { return ok_; }

  /// The held value. Requires ok().
  const T& value() const& noexcept {
    assert(ok_);
    return value_;
  }
  /// The held value (mutable). Requires ok().
  T& value() & noexcept {
    assert(ok_);
    return value_;
  }
  /// The held value, moved out. Requires ok().
  T&& value() && noexcept {
    assert(ok_);
    return std::move(value_);
  }
  /// The held value. Requires ok().
  const T& operator*() const& noexcept { return value(); }
  /// The held value (mutable). Requires ok().
  T& operator*() & noexcept { return value(); }
  /// The held value, moved out. Requires ok().
  T&& operator*() && noexcept { return std::move(*this).value(); }
  /// Member access to the held value. Requires ok().
  const T* operator->() const noexcept { return &value(); }
  /// Member access to the held value (mutable). Requires ok().
  T* operator->() noexcept { return &value(); }

  /// The error (code Status::ok and an empty message when ok()).
  const Error& error() const noexcept { return error_; }
  /// Status::ok or the error code.
  Status status() const noexcept { return ok_ ? Status::ok : error_.code; }
  /// The error message, or an empty string.
  const std::string& message() const noexcept { return error_.message; }

 private:
  bool ok_;
  T value_;
  Error error_{Status::ok, {}};
};

/// Build an Error Result.
inline Error make_error(Status code, std::string message) {
  return Error{code, std::move(message)};
}

}  // namespace pathctl
