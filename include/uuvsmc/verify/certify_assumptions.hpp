/// @file
/// The assumptions of certify mode (docs/certify.md "Assumptions"): every constant a certified condition rests on,
/// as an input. Defaults are derived from the vehicle and the scenario in use (each with a provenance line); a
/// user replaces any of them with `verify --assume FILE` or an `assumptions:` section of a gains or scenario file.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "uuvsmc/core/types.hpp"

namespace uuvsmc::verify {

/// Assumptions of Theorems 1 and 2 in certify mode. Per-channel arrays follow the observer's 12 channels
/// (x, y, z, φ, θ, ψ of η paired with v_f, then u, v, w, p, q, r of v_r paired with τ_MD); per-DOF arrays the six
/// DOFs x, y, z, φ, θ, ψ.
struct CertifyAssumptions {
  // Theorem 1 (ESHSMO).
  /// δᵢ ≥ sup |ẋ₂,ᵢ(t)|: the rate of the unknown state per channel (v̇_f in m/s², τ̇_MD in m/s³ or rad/s³).
  std::array<double, 12> xdot2_bound{};
  /// |e₂,ᵢ(0)| ≤ this: the initial estimation error of x₂ (with x̂₂(0) = 0 it is |x₂,ᵢ(0)|).
  std::array<double, 12> e2_initial{};
  /// sup |ω| (rad/s) of the vehicle's angular velocity, for J̇ in Γ̇ = J̇e_τ + J ė_τ + C_s ė_v_f.
  double angular_rate_bound{0.0};
  /// Constants of the paper's Lyapunov route (audit mode; reported in certify mode, not used by its argument).
  double lipschitz{0.0};               ///< L_k of Assumption 5, 1/s
  double lambda1{1.0};                 ///< Λ = blockdiag(λ₁I, λ₂I) of Lemma 1
  double lambda2{1.0};
  double sgn_integral_bound{1.0};      ///< W ≥ |∫₀ᵗ sgn(e₁ᵢ)dτ|, s
  // Theorem 2 (FSTSMC).
  /// Yᵢ ≥ sup |Γ̇ᵢ(t)| per DOF. Empty: derived (with an observer, from Theorem 1's certified bounds; without one,
  /// from the scenario's current and disturbance rates and angular_rate_bound).
  std::optional<Vector6> gamma_dot_bound;
  Vector6 s0_bound{Vector6::Zero()};   ///< initial set: |sᵢ(0)| ≤ this
  Vector6 z0_bound{Vector6::Zero()};   ///< initial set: |zᵢ(0)| ≤ this (z of eq. (44))
  double kappa_fraction{0.5};          ///< κ₁ = fraction·b, κ₂ = fraction·c in Lemma 4

  /// One line per field, "name = value: where it came from" (derived from …, default, --assume FILE).
  std::vector<std::string> provenance;
};

}  // namespace uuvsmc::verify
