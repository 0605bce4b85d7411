/// @file
/// What every controller sees and returns: the contract is the concept control::Controller below. Compute advances
/// the controller's own integral states by one control period dt and writes the commanded body wrench τ_cmd (N,
/// N·m); it never throws and never allocates. The closed loop is a template constrained by this concept, so the
/// call is static.
#pragma once

#include <concepts>

#include "uuvsmc/core/signals.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/types.hpp"

namespace uuvsmc::control {

// The signal types live in core/signals.hpp (below control, observer and scenario); the controllers name them
// unqualified.
using signals::ControlInput;
using signals::ObserverEstimate;
using signals::Reference;

/// A controller: `Reset(first)` before the first sample and `Compute(in, dt, &tau)` once per control period, both
/// noexcept, Compute returning a StepStatus (kOk, or why τ_cmd could not be formed). Fstsmc, Stismc and Pid satisfy
/// it (checked in src/sim/closed_loop.cpp).
template <class C>
concept Controller = requires(C& c, const ControlInput& in, double dt, Vector6* tau_out) {
  { c.Reset(in) } noexcept;
  { c.Compute(in, dt, tau_out) } noexcept -> std::same_as<StepStatus>;
};

/// The optional sliding-variable accessor of a controller: `s()` (FSTSMC, s_k [Paper, Eq. (36)]) or `sigma()`
/// (STISMC, σ_k), a noexcept `const Vector6&` of the last Compute. Controllers without one (PID) do not need it.
template <class C>
concept HasSlidingVariableS = requires(const C& c) {
  { c.s() } noexcept -> std::same_as<const Vector6&>;
};
template <class C>
concept HasSlidingVariableSigma = requires(const C& c) {
  { c.sigma() } noexcept -> std::same_as<const Vector6&>;
};

/// The controller's sliding variable of its last Compute, or nullptr when it offers none (resolved at compile
/// time: no cost for a controller without it).
template <Controller C>
[[nodiscard]] const Vector6* SlidingVariable(const C& c) noexcept {
  if constexpr (HasSlidingVariableS<C>) {
    return &c.s();
  } else if constexpr (HasSlidingVariableSigma<C>) {
    return &c.sigma();
  } else {
    return nullptr;
  }
}

}  // namespace uuvsmc::control
