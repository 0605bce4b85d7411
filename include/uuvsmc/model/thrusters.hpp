/// @file
/// Thruster geometry, the 6×8 configuration matrix B and allocation with saturation [Paper, Eq. (10), Table 1],
/// convention of docs/equations.md §4 (see docs/conventions.md for why this sign).
#pragma once

#include <array>
#include <cstdint>

#include "uuvsmc/core/types.hpp"

namespace uuvsmc::model {

/// One thruster: position in B (m) and the unit direction of its thrust for a positive command.
struct Thruster {
  Vector3 position{Vector3::Zero()};
  Vector3 direction{Vector3::UnitX()};
};

/// Eight thrusters; column i of B is [d_i; r_i × d_i].
class ThrusterLayout {
 public:
  /// @throws InputError for a non-unit or non-finite direction, a non-finite position, a non-positive or
  ///         non-finite limit, or a B of rank < 6.
  ThrusterLayout(const std::array<Thruster, kThrusters>& thrusters, double max_thrust);

  /// The paper's Table 1: four horizontal thrusters at ±35°/145°/215° to Ox and four vertical ones tilted ±10°
  /// from Oz; ±3600 N each [Paper, Sec. 5.1].
  [[nodiscard]] static ThrusterLayout Paper();

  [[nodiscard]] const std::array<Thruster, kThrusters>& thrusters() const noexcept { return thrusters_; }
  [[nodiscard]] const Matrix6x8& configuration() const noexcept { return b_; }
  /// B⁺ = Bᵀ (B Bᵀ)⁻¹, the minimum-norm right inverse.
  [[nodiscard]] const Matrix8x6& pseudo_inverse() const noexcept { return b_pinv_; }
  [[nodiscard]] double max_thrust() const noexcept { return max_thrust_; }

 private:
  std::array<Thruster, kThrusters> thrusters_;
  double max_thrust_;
  Matrix6x8 b_;
  Matrix8x6 b_pinv_;
};

/// Result of one allocation: u = sat(B⁺ τ_cmd), τ_applied = B u.
struct Allocation {
  Vector8 u_command{Vector8::Zero()};  ///< B⁺ τ_cmd before saturation, N
  Vector8 u{Vector8::Zero()};          ///< saturated thrusts, N
  Vector6 tau_applied{Vector6::Zero()};///< B u, the wrench the plant and the observer receive
  std::uint8_t saturated_mask{0};      ///< bit i set when thruster i was clipped: |u_command,i| > max_thrust
  [[nodiscard]] bool any_saturated() const noexcept { return saturated_mask != 0; }
};

/// u = sat(B⁺ τ) per thruster [docs/equations.md §4.4]. noexcept, allocation-free.
[[nodiscard]] Allocation Allocate(const ThrusterLayout& layout, const Vector6& tau_command) noexcept;

}  // namespace uuvsmc::model
