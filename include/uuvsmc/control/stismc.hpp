/// @file
/// STISMC baseline: super-twisting integral sliding-mode control, RECONSTRUCTED (docs/baselines.md §3.2–3.4; the
/// original paper could not be obtained). Same task-space framework and feedforward as FSTSMC (41):
///   e = η − η_d,  ė̂ = J(η) v_r + v̂_f − η̇_d,
///   ism / reaching:  σ = ė̂ + 2Λe + Λ²ε,  ε̇ = e,
///     τ = f − M₀τ̂_MD − M₀J⁻¹[J̇v_r + v̂̇_f − η̈_d + 2Λė̂ + Λ²e + k₁⌈σ⌋^½ + ν],   ν̇ = k₂ sgn(σ), ν(0) = 0;
///     ism: ε(0) = −Λ⁻²(ė̂(0) + 2Λe(0)) so σ(0) = 0;  reaching: ε(0) = 0.
///   paper_like:  σ = ė̂ + C e,  τ = f − M₀τ̂_MD − M₀J⁻¹[J̇v_r + v̂̇_f − η̈_d + Cė̂ + k₁⌈σ⌋^½ + ν]
///     (FSTSMC with m = 2 and K₂ = K₄ = 0, docs/baselines.md §3.3).
/// With the exact model σ̇ = −k₁⌈σ⌋^½ − ν, the super-twisting algorithm.
#pragma once

#include "uuvsmc/control/controller.hpp"
#include "uuvsmc/control/fstsmc.hpp"
#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/types.hpp"
#include "uuvsmc/model/vehicle.hpp"

namespace uuvsmc::control {

class Stismc {
 public:
  /// @throws InputError (field "controller.…") if gains.Validate() does.
  Stismc(const model::Vehicle& vehicle, const StismcGains& gains);

  /// ν ← 0; ε ← −Λ⁻²(ė̂(0) + 2Λe(0)) for kIsm (σ(0) = 0), 0 otherwise; the v̂̇_f filter starts at the first
  /// sample's derivative.
  void Reset(const ControlInput& first) noexcept;

  /// Evaluates the law at `in`, writes τ_cmd (N, N·m), then advances ν and ε by one explicit Euler step dt (s):
  /// ν_{k+1} = ν_k + dt k₂ sgn(σ_k), ε_{k+1} = ε_k + dt e_k. Status and failure semantics as Fstsmc::Compute.
  [[nodiscard]] StepStatus Compute(const ControlInput& in, double dt, Vector6* tau_out) noexcept;

  /// σ_k of the last Compute (m/s, rad/s).
  [[nodiscard]] const Vector6& sigma() const noexcept { return sigma_; }
  /// ν_k, the super-twisting integral that entered the last τ (m/s², rad/s²).
  [[nodiscard]] const Vector6& nu() const noexcept { return nu_used_; }
  /// ε_k, the error integral that entered σ_k (m·s, rad·s); always 0 for kPaperLike.
  [[nodiscard]] const Vector6& epsilon() const noexcept { return epsilon_used_; }
  [[nodiscard]] const Vector6& error() const noexcept { return e_; }
  [[nodiscard]] const Vector6& v_f_hat_dot_used() const noexcept { return vf_dot_used_; }
  [[nodiscard]] const StismcGains& gains() const noexcept { return gains_; }

 private:
  model::Vehicle vehicle_;
  StismcGains gains_;
  VfDotFeed feed_;
  Vector6 nu_{Vector6::Zero()};
  Vector6 nu_used_{Vector6::Zero()};
  Vector6 epsilon_{Vector6::Zero()};
  Vector6 epsilon_used_{Vector6::Zero()};
  Vector6 sigma_{Vector6::Zero()};
  Vector6 e_{Vector6::Zero()};
  Vector6 vf_dot_used_{Vector6::Zero()};
};

}  // namespace uuvsmc::control
