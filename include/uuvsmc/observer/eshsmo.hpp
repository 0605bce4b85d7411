/// @file
/// ESHSMO, the paper's extended-state higher-order sliding-mode observer [Paper, Eq. (12)], in the component form
/// of docs/equations.md §5.2. With e_η = η − η̂ (angle components wrapped to (−π, π], so a measured heading that wraps
/// does not jolt the observer) and e_v = v_r − v̂_r (sgn(0) = 0, scalar gains on every channel):
///   η̂̇   = J(η̂) v̂_r + v̂_f + l₁ e_η + β₁ sgn(e_η)
///   v̂̇_r  = −M₀⁻¹ f(v̂_r, η̂) + M₀⁻¹ τ_app + τ̂_MD + l₁ e_v + β₁ sgn(e_v)
///   v̂̇_f  = l₂ e_η + β₂ sgn(e_η) + β₃ I_η,     İ_η = sgn(e_η)
///   τ̂̇_MD = l₂ e_v + β₂ sgn(e_v) + β₃ I_v,     İ_v = sgn(e_v)
/// τ̂_MD = M₀⁻¹τ̂_D is an acceleration (m/s², rad/s²; docs/equations.md §5.1). f₁ is evaluated at the estimate.
/// One Step is one forward-Euler step of this 36-state system (docs/controllers.md).
#pragma once

#include "uuvsmc/core/signals.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/types.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/observer/gains.hpp"

namespace uuvsmc::observer {

class Eshsmo {
 public:
  /// @throws InputError (field "observer.…") if gains.Validate() does.
  Eshsmo(const model::Vehicle& vehicle, const EshsmoGains& gains);

  /// x̂₁(0) = x₁(0) = (η₀, v_r0), x̂₂(0) = 0, both ∫sgn states 0; estimate() all zero [docs/equations.md §5.2].
  void Reset(const Vector6& eta0, const Vector6& v_r0) noexcept;

  /// One forward-Euler step of length dt (s) with the measurement (η, v_r) and the applied wrench τ_app (N, N·m)
  /// held over the step. The right-hand side is evaluated at the state before the step; afterwards estimate()
  /// holds the new v̂_f, τ̂_MD and, as v_f_hat_dot, the right-hand side of v̂_f used by this step.
  /// @returns kEulerSingularity when |cos θ̂| ≤ model::kEulerCosThreshold (J(η̂) undefined), kNonFinite for a
  ///          non-finite input, dt ≤ 0 or a non-finite new state; on failure the state is not changed.
  [[nodiscard]] StepStatus Step(const Vector6& eta_meas, const Vector6& v_r_meas, const Vector6& tau_applied,
                                double dt) noexcept;

  [[nodiscard]] const signals::ObserverEstimate& estimate() const noexcept { return estimate_; }
  /// η̂ (m, rad) and v̂_r (m/s, rad/s).
  [[nodiscard]] const Vector6& eta_hat() const noexcept { return eta_hat_; }
  [[nodiscard]] const Vector6& v_r_hat() const noexcept { return v_r_hat_; }
  /// v̂_f, inertial current estimate (m/s, rad/s).
  [[nodiscard]] const Vector6& v_f_hat() const noexcept { return estimate_.v_f_hat; }
  /// τ̂_MD, lumped disturbance as an acceleration (m/s², rad/s²).
  [[nodiscard]] const Vector6& tau_md_hat() const noexcept { return estimate_.tau_md_hat; }
  /// τ̂_D = M₀ τ̂_MD, the lumped disturbance as a wrench (N, N·m) [docs/equations.md §5.1].
  [[nodiscard]] Vector6 tau_d_hat() const noexcept;
  /// ∫₀ᵗ sgn(e_η) and ∫₀ᵗ sgn(e_v) (s).
  [[nodiscard]] const Vector6& sgn_integral_eta() const noexcept { return int_sgn_eta_; }
  [[nodiscard]] const Vector6& sgn_integral_v() const noexcept { return int_sgn_v_; }
  [[nodiscard]] const EshsmoGains& gains() const noexcept { return gains_; }

 private:
  model::Vehicle vehicle_;
  EshsmoGains gains_;
  Vector6 eta_hat_{Vector6::Zero()};
  Vector6 v_r_hat_{Vector6::Zero()};
  Vector6 int_sgn_eta_{Vector6::Zero()};
  Vector6 int_sgn_v_{Vector6::Zero()};
  signals::ObserverEstimate estimate_;
};

}  // namespace uuvsmc::observer
