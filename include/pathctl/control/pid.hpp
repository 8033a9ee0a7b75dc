// SPDX-License-Identifier: MIT
// pathctl - Pid: the scalar PID primitive shared by AckermannPid, OrthExp
// and Ofc.
//
// u = kp e + ki integral(e) + kd D, with
//  * derivative on the measurement (D = -d measurement / dt, no kick when
//    the setpoint jumps) or on the error, through a first-order low-pass
//    filter with time constant tau_d (0 = unfiltered), discretised exactly;
//  * anti-windup by conditional integration: the integral only grows when
//    the output is not saturated or when the error drives it back, and is
//    clamped to [i_min, i_max];
//  * output limits [out_min, out_max].
// The state is explicit and caller-owned; the first update initialises the
// derivative memory (no derivative kick on start). An update with invalid
// parameters, non-finite input or dt outside [dt_min, dt_max] returns 0 and
// leaves the state as it was; a state that is not finite (set from outside,
// or overflowed) is reset and the update reports it in State::fault.
#pragma once

#include <algorithm>
#include <cmath>

#include "pathctl/core/contract.hpp"
#include "pathctl/core/scalar.hpp"
#include "pathctl/core/validation.hpp"

namespace pathctl {

/// The scalar PID primitive (see the file comment); output in the unit of
/// the output limits, dt in seconds.
template <class S>
class Pid {
 public:
  /// Parameters, immutable once the object is built (defaults and units per field).
  struct Params {
    S kp{S(1)};   ///< proportional gain
    S ki{S(0)};   ///< integral gain [1/s]
    S kd{S(0)};   ///< derivative gain [s]
    S tau_d{S(0)};   ///< derivative filter time constant [s], >= 0
    S out_min{-S(1e9)};  ///< output lower limit
    S out_max{S(1e9)};   ///< output upper limit
    S i_min{-S(1e9)};    ///< integral (of e) lower limit
    S i_max{S(1e9)};     ///< integral (of e) upper limit
    bool derivative_on_measurement{true};  ///< D from the measurement (else from the error)

    /// Field-by-field check: the first field out of its documented range
    /// (static strings: firmware-safe).
    Validation validate() const noexcept {
      return detail::Validator("Pid::Params")
          .finite("kp", kp)
          .nonnegative("ki", ki)
          .nonnegative("kd", kd)
          .nonnegative("tau_d", tau_d)
          .finite("out_min", out_min)
          .finite("out_max", out_max)
          .that(out_min < out_max, "out_max", out_max, "greater than out_min")
          .finite("i_min", i_min)
          .finite("i_max", i_max)
          .that(i_min <= i_max, "i_max", i_max, "at least i_min")
          .result();
    }
    /// True when every field is finite and within its documented range (validate().ok()).
    bool valid() const noexcept { return validate().ok(); }
  };
  /// Caller-owned state of one PID channel.
  struct State {
    S integral{0};      ///< integral of the error [error unit x s]
    S prev{0};          ///< previous measurement (or error)
    S d_filtered{0};    ///< filtered derivative [error unit / s]
    bool initialized{false};  ///< false until the first update
    bool fault{false};  ///< the last update found a non-finite state and reset it
  };

  /// A PID with the given parameters (checked by valid()).
  explicit Pid(Params p = Params{}) noexcept : p_(p), valid_(p.valid()) {}
  /// The parameters.
  const Params& params() const noexcept { return p_; }
  /// True when the parameters passed validation; an invalid Pid outputs 0.
  bool valid() const noexcept { return valid_; }
  /// Why valid() is false: the first failing field (static strings); ok when valid.
  Validation validation() const noexcept { return p_.validate(); }

  /// One update with setpoint and measurement over dt [s] (> 0). Returns the
  /// saturated output; non-finite input returns 0 and leaves the state.
  S operator()(S setpoint, S measurement, S dt, State& st) const noexcept {
    return update(setpoint - measurement, measurement, dt, st);
  }

  /// One update from an error that the caller computed (for example a
  /// wrapped angle difference) and the measurement used for the derivative.
  S update(S error, S measurement, S dt, State& st) const noexcept {
    if (!valid_ || !all_finite(error, measurement) || !(dt >= dt_min<S>() && dt <= dt_max<S>())) return S(0);
    const S src = p_.derivative_on_measurement ? measurement : error;
    st.fault = false;
    if (!st.initialized) {
      st.prev = src;
      st.d_filtered = S(0);
      st.initialized = true;
    }
    const S raw = (src - st.prev) / dt * (p_.derivative_on_measurement ? S(-1) : S(1));
    st.prev = src;
    const S a = p_.tau_d > S(0) ? S(1) - std::exp(-dt / p_.tau_d) : S(1);
    st.d_filtered += a * (raw - st.d_filtered);
    const S unsat_no_i = p_.kp * error + p_.kd * st.d_filtered;
    // Conditional integration: tentatively integrate, keep it only if the
    // output is unsaturated or the error reduces the saturation.
    const S i_new = clamp(st.integral + error * dt, p_.i_min, p_.i_max);
    const S u_new = unsat_no_i + p_.ki * i_new;
    const bool high = u_new > p_.out_max, low = u_new < p_.out_min;
    if (!(high && error > S(0)) && !(low && error < S(0))) st.integral = i_new;
    const S u = unsat_no_i + p_.ki * st.integral;
    if (!all_finite(u, st.integral, st.d_filtered)) {  // overflow: reset, report
      st = State{};
      st.fault = true;
      return S(0);
    }
    return clamp(u, p_.out_min, p_.out_max);
  }

 private:
  Params p_;
  bool valid_;
};

}  // namespace pathctl
