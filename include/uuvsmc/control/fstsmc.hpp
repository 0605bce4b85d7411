/// @file
/// FSTSMC, the paper's fast finite-time super-twisting sliding-mode controller [Paper, Eqs. (34)–(41)], in the
/// reading of docs/equations.md §6:
///   e = η − η_d (angles wrapped),  ė̂ = J(η) v_r + v̂_f − η̇_d,  s = ė̂ + C e,
///   τ = f(v_r, η) − M₀ τ̂_MD − M₀ J⁻¹ [J̇ v_r + v̂̇_f − η̈_d] − M₀ J⁻¹ C ė̂
///       − M₀ J⁻¹ [K₁ ⌈s⌋^((m−1)/m) + K₂ s] − M₀ J⁻¹ ζ,   ζ̇ = K₃ ⌈s⌋^((m−2)/m) + K₄ s,  ζ(0) = 0,
/// with J = J(η) at the measured η, its closed-form inverse, and J̇ = J̇(η, v_r). With the exact model this
/// makes ṡ = −K₁⌈s⌋^((m−1)/m) − K₂ s − ζ, the reaching law (40). Time stepping: docs/controllers.md.
#pragma once

#include <limits>

#include "uuvsmc/control/controller.hpp"
#include "uuvsmc/control/fstsmc_kernels.hpp"
#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/types.hpp"
#include "uuvsmc/model/vehicle.hpp"

namespace uuvsmc::control {

/// The v̂̇_f feed of the control laws (41) and docs/baselines.md §3.2, shared by Fstsmc and Stismc: literal, a
/// first-order low-pass of the observer's derivative, or zero (docs/equations.md §6.2 item 2). The filter is advanced
/// once per control period with the exact discretisation of T_f ẏ = x − y for x held over the period:
///   y ← y + (1 − exp(−Δt/T_f)) (x − y), and the updated y is used at that sample.
class VfDotFeed {
 public:
  VfDotFeed(VfDotMode mode, double time_constant) noexcept : mode_(mode), time_constant_(time_constant) {}
  /// Starts the filter at the first sample's derivative (so a constant input passes unchanged).
  void Reset(const Vector6& first) noexcept { state_ = first; }
  /// The derivative to use at this sample; `*next_state` receives the filter state to commit on success.
  [[nodiscard]] Vector6 Evaluate(const Vector6& raw, double dt, Vector6* next_state) const noexcept;
  void Commit(const Vector6& next_state) noexcept { state_ = next_state; }
  [[nodiscard]] VfDotMode mode() const noexcept { return mode_; }

 private:
  VfDotMode mode_;
  double time_constant_;
  Vector6 state_{Vector6::Zero()};
  // The filter gain 1 − exp(−Δt/T_f) for the last Δt seen (a cache, not state: NaN never matches, so the first
  // call computes it).
  mutable double gain_dt_{std::numeric_limits<double>::quiet_NaN()};
  mutable double gain_{0.0};
};

/// True when every quantity of the sample that a control law reads (η, v_r, reference, estimates) is finite.
[[nodiscard]] bool IsFinite(const ControlInput& in) noexcept;

/// The FSTSMC control law. Holds a copy of the (nominal) vehicle model M₀, f; Compute is noexcept and
/// allocation-free.
class Fstsmc {
 public:
  /// @throws InputError (field "controller.…") if gains.Validate() does.
  Fstsmc(const model::Vehicle& vehicle, const FstsmcGains& gains);

  /// ζ ← 0; the v̂̇_f filter starts at first.estimate.v_f_hat_dot; s is set from the first sample.
  void Reset(const ControlInput& first) noexcept;

  /// Evaluates (41) at the sample `in` and writes τ_cmd (N, N·m) to *tau_out; then advances ζ by one explicit
  /// Euler step of length dt (s): ζ_{k+1} = ζ_k + dt (K₃⌈s_k⌋^((m−2)/m) + K₄ s_k). τ_k uses ζ_k.
  /// @returns kEulerSingularity when |cos θ| ≤ model::kEulerCosThreshold at the measured η, kNonFinite for a
  ///          non-finite input, dt ≤ 0 or a non-finite result; on failure no state changes and *tau_out is
  ///          left untouched.
  [[nodiscard]] StepStatus Compute(const ControlInput& in, double dt, Vector6* tau_out) noexcept;

  /// Sliding variable s_k = ė̂ + C e of the last Compute (m/s, rad/s) [Paper, Eq. (36)].
  [[nodiscard]] const Vector6& s() const noexcept { return s_; }
  /// ζ_k, the integral term that entered the last τ (m/s², rad/s²) [Paper, Eq. (41)].
  [[nodiscard]] const Vector6& zeta() const noexcept { return zeta_used_; }
  /// ζ_{k+1}, the integral state the next Compute will use.
  [[nodiscard]] const Vector6& zeta_next() const noexcept { return zeta_; }
  /// Tracking error e_k = η − η_d of the last Compute (m, rad) [Paper, Eq. (34)].
  [[nodiscard]] const Vector6& error() const noexcept { return e_; }
  /// The v̂̇_f actually used in the last τ (after the feed mode).
  [[nodiscard]] const Vector6& v_f_hat_dot_used() const noexcept { return vf_dot_used_; }
  [[nodiscard]] const FstsmcGains& gains() const noexcept { return gains_; }

 private:
  model::Vehicle vehicle_;
  FstsmcGains gains_;
  /// C, K₁…K₄ and −1/m (q = |s|^(−1/m) gives both exponents (m − 1)/m and (m − 2)/m) for kernels::FstsmcLaw.
  kernels::FstsmcGainsOf<double> law_gains_;
  VfDotFeed feed_;
  Vector6 zeta_{Vector6::Zero()};
  Vector6 zeta_used_{Vector6::Zero()};
  Vector6 s_{Vector6::Zero()};
  Vector6 e_{Vector6::Zero()};
  Vector6 vf_dot_used_{Vector6::Zero()};
};

}  // namespace uuvsmc::control
