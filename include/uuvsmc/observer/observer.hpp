/// @file
/// The observer contract, the concept observer::Observer below, and the trivial "none" observer. Step advances the
/// observer by dt with a measurement and tau_applied, the wrench B·sat(B⁺τ) actually applied over that interval
/// (docs/equations.md §4.4); estimate() is what the controller receives.
#pragma once

#include <concepts>

#include "uuvsmc/core/signals.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/types.hpp"

namespace uuvsmc::observer {

/// An observer: `Reset(eta0, v_r0)` (x̂₁(0) = x₁(0), x̂₂(0) = 0), `Step(eta_meas, v_r_meas, tau_applied, dt)`
/// returning a StepStatus, and `estimate()`, all noexcept. Eshsmo, Ffteso and NoObserver satisfy it (checked in
/// src/sim/closed_loop.cpp).
template <class O>
concept Observer = requires(O& o, const O& co, const Vector6& v, double dt) {
  { o.Reset(v, v) } noexcept;
  { o.Step(v, v, v, dt) } noexcept -> std::same_as<StepStatus>;
  { co.estimate() } noexcept -> std::same_as<const signals::ObserverEstimate&>;
};

/// No observer: every estimate is zero (scenario 1).
class NoObserver {
 public:
  void Reset(const Vector6& /*eta0*/, const Vector6& /*v_r0*/) noexcept {}
  [[nodiscard]] StepStatus Step(const Vector6& /*eta_meas*/, const Vector6& /*v_r_meas*/,
                                const Vector6& /*tau_applied*/, double /*dt*/) noexcept {
    return StepStatus::kOk;
  }
  [[nodiscard]] const signals::ObserverEstimate& estimate() const noexcept { return estimate_; }

 private:
  signals::ObserverEstimate estimate_;
};

}  // namespace uuvsmc::observer
