/// @file
/// Task-space computed-torque PID baseline (not in the paper; a reference point for FSTSMC and STISMC):
///   e = η − η_d (angles wrapped),   ė = J(η) v_r + v̂_f − η̇_d,
///   τ = f(v_r, η) − M₀ τ̂_MD + M₀ J⁻¹ (η̈_d − J̇ v_r − K_d ė − K_p e − K_i ∫e),
/// with J = J(η) and J̇ = J̇(η, v_r) at measured η, v_r and J⁻¹ in closed form (docs/equations.md §2). With the exact
/// model and no disturbance or current (scenario 1), η̈ = J̇ v_r + J v̇_r gives the linear error dynamics
///   ë + K_d ė + K_p e + K_i ∫e = 0  per DOF,
/// stable iff K_d K_p > K_i (Routh–Hurwitz for s³ + K_d s² + K_p s + K_i), while no thruster saturates.
/// The feed-forward uses the same f, M₀, J, J̇ and η̈_d as (41), so the comparison isolates the feedback law.
#pragma once

#include "uuvsmc/control/controller.hpp"
#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/types.hpp"
#include "uuvsmc/model/vehicle.hpp"

namespace uuvsmc::control {

/// The PID law above. Holds a copy of the (nominal) vehicle model M₀, f; Compute is noexcept and allocation-free.
class Pid {
 public:
  /// @throws InputError (field "controller.kp[i]", …) if gains.Validate() does.
  Pid(const model::Vehicle& vehicle, const PidGains& gains);

  /// ∫e ← 0 (the first sample needs nothing else).
  void Reset(const ControlInput& first) noexcept;

  /// Evaluates the law at the sample `in` with the integral ∫₀^{t_k} e of the samples before it, writes τ_cmd
  /// (N, N·m) to *tau_out, then advances the integral by one rectangle: ∫e ← ∫e + dt·e_k (dt in s).
  /// @returns kEulerSingularity when |cos θ| ≤ model::kEulerCosThreshold at the measured η (J and J̇ need T(Θ)),
  ///          kNonFinite for a non-finite input, dt ∉ (0, ∞) or a non-finite result; on failure no state changes
  ///          and *tau_out is left untouched.
  [[nodiscard]] StepStatus Compute(const ControlInput& in, double dt, Vector6* tau_out) noexcept;

  /// ∫e, the state the next Compute uses (m·s, rad·s).
  [[nodiscard]] const Vector6& integral() const noexcept { return integral_; }
  /// e_k = η − η_d of the last Compute (m, rad).
  [[nodiscard]] const Vector6& error() const noexcept { return e_; }
  /// ė_k of the last Compute (m/s, rad/s).
  [[nodiscard]] const Vector6& error_rate() const noexcept { return e_dot_; }
  [[nodiscard]] const PidGains& gains() const noexcept { return gains_; }

 private:
  model::Vehicle vehicle_;
  PidGains gains_;
  Vector6 integral_{Vector6::Zero()};
  Vector6 e_{Vector6::Zero()};
  Vector6 e_dot_{Vector6::Zero()};
};

}  // namespace uuvsmc::control
