/// @file
/// Gain sets of the controllers, validated where they enter. Per-DOF gains are 6-vectors (diagonals) in the order
/// x, y, z, φ, θ, ψ. Defaults are the paper's values [Paper, Sec. 5.2] as read in docs/equations.md §6.1.
#pragma once

#include "uuvsmc/core/types.hpp"

namespace uuvsmc::control {

/// How the derivative of v̂_f enters the control law (41) (docs/equations.md §6.2 item 2, register item 9).
enum class VfDotMode {
  kLiteral,   ///< the observer's own right-hand side dv̂_f/dt, discontinuous for ESHSMO
  kFiltered,  ///< first-order low-pass of it with time constant vf_dot_filter_time_constant
  kOmit,      ///< dropped from (41)
};

/// FSTSMC [Paper, Eqs. (36)–(41)]: s = ė̂ + C e; ṡ = −(K₁⌈s⌋^((m−1)/m) + K₂ s) − ∫(K₃⌈s⌋^((m−2)/m) + K₄ s).
struct FstsmcGains {
  double m{3.0};  ///< exponent parameter, m > 2
  Vector6 C{Vector6::Ones()};                 ///< C_s, the paper's "C" (1/s)
  Vector6 K1{Vector6::Constant(0.5)};
  Vector6 K2{(Vector6() << 0.01, 0.01, 0.01, 100.0, 100.0, 100.0).finished()};
  Vector6 K3{Vector6::Constant(0.001)};
  Vector6 K4{Vector6::Constant(0.001)};
  VfDotMode vf_dot_mode{VfDotMode::kFiltered};
  double vf_dot_filter_time_constant{0.05};  ///< s
  /// @throws InputError ("controller.K2[3]", …) unless every entry is finite and positive and m > 2.
  void Validate() const;
};

/// STISMC baseline, reconstructed (docs/baselines.md §3): σ = ė̂ + 2Λe + Λ²ε, ε̇ = e, STA reaching law.
struct StismcGains {
  enum class Variant {
    kIsm,        ///< ε(0) chosen so that σ(0) = 0 (default)
    kReaching,   ///< ε(0) = 0
    kPaperLike,  ///< σ = ė̂ + C e, no integral (FSTSMC with m = 2, K₂ = K₄ = 0)
  };
  Variant variant{Variant::kIsm};
  Vector6 lambda{(Vector6() << 1.0, 1.0, 1.0, 2.0, 2.0, 2.0).finished()};  ///< Λ (1/s)
  Vector6 C{Vector6::Ones()};                                              ///< C_s for kPaperLike
  Vector6 k1{(Vector6() << 0.5, 0.5, 0.5, 1.0, 1.0, 1.0).finished()};
  Vector6 k2{(Vector6() << 0.05, 0.05, 0.05, 0.1, 0.1, 0.1).finished()};
  VfDotMode vf_dot_mode{VfDotMode::kFiltered};
  double vf_dot_filter_time_constant{0.05};
  void Validate() const;
};

/// Task-space computed-torque PID baseline (control/pid.hpp):
/// τ = f(v_r, η) − M₀τ̂_MD + M₀ J⁻¹(η̈_d − J̇ v_r − K_d ė − K_p e − K_i ∫e), error dynamics s³ + K_d s² + K_p s + K_i.
/// Defaults place the poles at {−0.2, −1, −1} 1/s for x, y, z, i.e. (s + 0.2)(s + 1)², and at {−0.5, −2, −2} 1/s
/// for φ, θ, ψ, i.e. (s + 0.5)(s + 2)²: the double pole matches FSTSMC's C_s = 1 rate for translations, and the
/// slow integral pole keeps the integrator wind-up of the saturated start (5 m initial surge error) to an overshoot
/// of about 1.7 m in paper-s1.
struct PidGains {
  Vector6 kp{(Vector6() << 1.4, 1.4, 1.4, 6.0, 6.0, 6.0).finished()};  ///< 1/s²
  Vector6 ki{(Vector6() << 0.2, 0.2, 0.2, 2.0, 2.0, 2.0).finished()};  ///< 1/s³
  Vector6 kd{(Vector6() << 2.2, 2.2, 2.2, 4.5, 4.5, 4.5).finished()};  ///< 1/s
  /// @throws InputError ("controller.kp[2]", …) unless every entry is finite, kp_i > 0, ki_i ≥ 0, kd_i ≥ 0 and,
  /// where ki_i > 0, kd_i kp_i > ki_i. ki = 0 is a PD controller, ki = kd = 0 a P controller.
  void Validate() const;
};

}  // namespace uuvsmc::control
