/// @file
/// FFTESO baseline, fast finite-time extended state observer, RECONSTRUCTED (docs/baselines.md §4.2–4.3; the
/// original paper could not be obtained), on the paper's 12 + 12 structure (11). With e_η = η − η̂ (angles
/// wrapped, as in Eshsmo), e_v = v_r − v̂_r:
///   η̂̇   = J(η̂) v̂_r + v̂_f + λ₁ e_η + k₁ ⌈e_η⌋^α
///   v̂̇_r  = −M₀⁻¹ f(v̂_r, η̂) + M₀⁻¹ τ_app + τ̂_MD + λ₁ e_v + k₁ ⌈e_v⌋^α
///   v̂̇_f  = λ₂ e_η + k₂ ⌈e_η⌋^(2α−1)
///   τ̂̇_MD = λ₂ e_v + k₂ ⌈e_v⌋^(2α−1),          ½ < α < 1.
/// Same interface and time stepping (forward Euler) as Eshsmo.
#pragma once

#include "uuvsmc/core/signals.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/types.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/observer/gains.hpp"

namespace uuvsmc::observer {

class Ffteso {
 public:
  /// @throws InputError (field "observer.…") if gains.Validate() does.
  Ffteso(const model::Vehicle& vehicle, const FftesoGains& gains);

  /// x̂₁(0) = x₁(0), x̂₂(0) = 0 (docs/baselines.md §4.6).
  void Reset(const Vector6& eta0, const Vector6& v_r0) noexcept;

  /// One forward-Euler step; semantics, outputs and statuses as Eshsmo::Step.
  [[nodiscard]] StepStatus Step(const Vector6& eta_meas, const Vector6& v_r_meas, const Vector6& tau_applied,
                                double dt) noexcept;

  [[nodiscard]] const signals::ObserverEstimate& estimate() const noexcept { return estimate_; }
  [[nodiscard]] const Vector6& eta_hat() const noexcept { return eta_hat_; }
  [[nodiscard]] const Vector6& v_r_hat() const noexcept { return v_r_hat_; }
  [[nodiscard]] const Vector6& v_f_hat() const noexcept { return estimate_.v_f_hat; }
  [[nodiscard]] const Vector6& tau_md_hat() const noexcept { return estimate_.tau_md_hat; }
  /// τ̂_D = M₀ τ̂_MD (N, N·m).
  [[nodiscard]] Vector6 tau_d_hat() const noexcept;
  [[nodiscard]] const FftesoGains& gains() const noexcept { return gains_; }

 private:
  model::Vehicle vehicle_;
  FftesoGains gains_;
  Vector6 eta_hat_{Vector6::Zero()};
  Vector6 v_r_hat_{Vector6::Zero()};
  signals::ObserverEstimate estimate_;
};

}  // namespace uuvsmc::observer
