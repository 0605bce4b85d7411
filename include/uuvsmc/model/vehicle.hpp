/// @file
/// The vehicle's dynamics terms [Paper, Eqs. (8)–(9)], [Fossen 2011, Ch. 3, 6, 7]:
///   M ν̇_r + C(ν_r)ν_r + D(ν_r)ν_r + g(η) = τ_T + τ_E,   f(ν_r, η) := C(ν_r)ν_r + D(ν_r)ν_r + g(η).
#pragma once

#include "uuvsmc/core/types.hpp"
#include "uuvsmc/model/vehicle_params.hpp"

namespace uuvsmc::model {

/// Validated parameters with the constant matrices (M, M⁻¹, M_RB) precomputed. Evaluation is const, noexcept and
/// allocation-free.
class Vehicle {
 public:
  /// @throws InputError if params.Validate() does.
  explicit Vehicle(const VehicleParams& params);

  [[nodiscard]] const VehicleParams& params() const noexcept { return params_; }
  /// M_RB for a general r_G [Fossen 2011, Eq. (3.44)]: [m I, −m S(r_G); m S(r_G), I_g − m S(r_G)²].
  [[nodiscard]] const Matrix6& rigid_body_mass() const noexcept { return m_rb_; }
  /// M = M_RB + M_A (symmetric positive definite).
  [[nodiscard]] const Matrix6& mass_matrix() const noexcept { return m_; }
  [[nodiscard]] const Matrix6& mass_matrix_inverse() const noexcept { return m_inv_; }

  /// C(ν) = C_RB(ν) + C_A(ν), each in the skew form of Fossen's m2c [Fossen 2011, Eqs. (3.46), (6.43)]:
  /// [0, −S(M₁₁ν₁ + M₁₂ν₂); −S(M₁₁ν₁ + M₁₂ν₂), −S(M₂₁ν₁ + M₂₂ν₂)] for each symmetric mass matrix.
  [[nodiscard]] Matrix6 Coriolis(const Vector6& nu) const noexcept;
  /// C(ν)ν without forming the matrix.
  [[nodiscard]] Vector6 CoriolisTimesVelocity(const Vector6& nu) const noexcept;
  /// D(ν) = D_L + diag(d_N,i |ν_i|) [Paper, Sec. 5.1]; D_L may be a full dissipative matrix (D_L + D_Lᵀ ⪰ 0).
  [[nodiscard]] Matrix6 Damping(const Vector6& nu) const noexcept;
  /// g(η) for general W, B, r_G, r_B [Fossen 2011, Eq. (4.6)].
  [[nodiscard]] Vector6 Restoring(const Vector6& eta) const noexcept;
  /// g(η) from d = R(Θ)ᵀ e_z = [−sin θ, cos θ sin φ, cos θ cos φ]ᵀ, the NED down axis in B, which is the third
  /// row of R(Θ) (so of J(η)): no trigonometry. Restoring(η) is this with d computed from η.
  [[nodiscard]] Vector6 RestoringFromDown(const Vector3& down_in_body) const noexcept;
  /// f(ν, η) = C(ν)ν + D(ν)ν + g(η) [Paper, Eq. (9)].
  [[nodiscard]] Vector6 F(const Vector6& nu, const Vector6& eta) const noexcept;
  /// f(ν, η) with g(η) from the down axis in B, d = R(Θ)ᵀ e_z (the third row of R(Θ), transposed), for callers
  /// that hold J(η) already: the same arithmetic as F(ν, η) without its sin and cos of φ and θ. (A name of its
  /// own, not an overload of F: an Eigen expression converts implicitly to both Vector6 and Vector3.)
  [[nodiscard]] Vector6 FWithDown(const Vector6& nu, const Vector3& down_in_body) const noexcept;
  /// ν̇_r = M⁻¹ (τ − f(ν_r, η)) for a total wrench τ (thrust plus environment) [Paper, Eq. (8)].
  [[nodiscard]] Vector6 Acceleration(const Vector6& nu, const Vector6& eta, const Vector6& tau) const noexcept;
  /// The same with g(η) from d = R(Θ)ᵀ e_z (see FWithDown).
  [[nodiscard]] Vector6 AccelerationWithDown(const Vector6& nu, const Vector3& down_in_body,
                                             const Vector6& tau) const noexcept;

  /// ½ νᵀ M ν (J).
  [[nodiscard]] double KineticEnergy(const Vector6& nu) const noexcept;
  /// Potential energy of the restoring forces (J), with z_N the depth of CO (NED, z down) and e_z = [0, 0, 1]ᵀ:
  ///   U(η) = −W z_G,N + B z_B,N = −(W − B) z_N − (W r_G − B r_B)ᵀ R(Θ)ᵀ e_z,
  /// where z_G,N = z_N + e_zᵀ R r_G and z_B,N = z_N + e_zᵀ R r_B are the depths of CG and CB. It is the potential of
  /// g: g(η) = J(η)ᵀ ∇_η U, so dU/dt = g(η)ᵀ ν along η̇ = J(η) ν (docs/conventions.md). For the paper's W = B,
  /// r_G = 0 it is the righting potential −B·0.493·cos φ cos θ. Defined up to a constant; U = 0 at η = 0 when
  /// r_G = r_B = 0.
  [[nodiscard]] double PotentialEnergy(const Vector6& eta) const noexcept;

 private:
  VehicleParams params_;
  Matrix6 m_rb_;
  Matrix6 m_;
  Matrix6 m_inv_;
  Vector6 linear_damping_diagonal_;
  bool linear_damping_is_diagonal_{true};
};

}  // namespace uuvsmc::model
