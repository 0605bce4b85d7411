/// @file
/// The observer interface and the trivial "none" observer. An observer is a class with
///   void Reset(const Vector6& eta0, const Vector6& v_r0) noexcept;     // x̂₁(0) = x₁(0), x̂₂(0) = 0
///   [[nodiscard]] StepStatus Step(const Vector6& eta_meas, const Vector6& v_r_meas,
///                                 const Vector6& tau_applied, double dt) noexcept;   // one period dt
///   [[nodiscard]] const signals::ObserverEstimate& estimate() const noexcept;
/// tau_applied is the wrench B·sat(B⁺τ) actually applied over the period (docs/equations.md §4.4).
#pragma once

#include "uuvsmc/core/signals.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/types.hpp"

namespace uuvsmc::observer {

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
