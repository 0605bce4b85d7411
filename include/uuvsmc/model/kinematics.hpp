/// @file
/// 6-DOF kinematics with ZYX Euler angles [Paper, Eqs. (5)–(7)], [Fossen 2011, Sec. 2.2]:
///   η̇ = J(η) ν + …,  J(η) = blockdiag(R(Θ), T(Θ)),  Θ = (φ, θ, ψ).
/// T(Θ), hence J and J̇, carry 1/cos θ; the functions that need it return StepStatus::kEulerSingularity when
/// |cos θ| ≤ kEulerCosThreshold and leave their outputs untouched; they return StepStatus::kNonFinite, outputs
/// untouched too, for a non-finite input. R, Rᵀ and T⁻¹ are regular everywhere. Angles in rad.
#pragma once

#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/types.hpp"

namespace uuvsmc::model {

/// |cos θ| at or below which T(Θ) is treated as singular (θ within 0.057° of ±90°).
inline constexpr double kEulerCosThreshold = 1e-3;

/// R(Θ) = R_z(ψ) R_y(θ) R_x(φ): body-to-NED rotation [docs/equations.md §2].
[[nodiscard]] Matrix3 Rotation(const Vector3& theta) noexcept;

/// T⁻¹(Θ): Euler-angle rates to body angular velocity, ω = T⁻¹ Θ̇. Regular for every Θ.
[[nodiscard]] Matrix3 EulerRateMatrixInverse(const Vector3& theta) noexcept;

/// T(Θ): body angular velocity to Euler-angle rates, Θ̇ = T ω. Singular at θ = ±90°.
[[nodiscard]] StepStatus EulerRateMatrix(const Vector3& theta, Matrix3* t_out) noexcept;

/// J(η) = blockdiag(R, T) [Paper, Eq. (6)].
[[nodiscard]] StepStatus Jacobian(const Vector6& eta, Matrix6* j_out) noexcept;

/// J(η)⁻¹ = blockdiag(Rᵀ, T⁻¹) in closed form [docs/equations.md §2]. Regular for every η.
[[nodiscard]] Matrix6 JacobianInverse(const Vector6& eta) noexcept;

/// J̇(η, ν) = blockdiag(R S(ω), Ṫ) with Θ̇ = T(Θ) ω, ω = ν₄…₆ [docs/equations.md §2; no angular current].
[[nodiscard]] StepStatus JacobianDerivative(const Vector6& eta, const Vector6& nu, Matrix6* jdot_out) noexcept;

/// η̇ = J(η) v_r + v_f [Paper, Eq. (6)]: v_r is the body velocity relative to the water, v_f the current in N
/// (m/s; its angular part is rad/s and zero in every scenario). Singular at θ = ±90° (uses T); on
/// kEulerSingularity or a non-finite input *eta_dot_out is left untouched.
[[nodiscard]] StepStatus EtaDot(const Vector6& eta, const Vector6& v_r, const Vector6& v_f,
                                Vector6* eta_dot_out) noexcept;

/// v_c = J(η)⁻¹ v_f, the current expressed in B [Paper, Eq. (7)], so that ν = v_r + v_c. Regular for every η.
[[nodiscard]] Vector6 BodyCurrent(const Vector6& eta, const Vector6& v_f) noexcept;

/// All three at one η: J, J⁻¹ and J̇ share their trigonometry, so the control step calls this once.
/// (A template over the scalar type for model/kinematics_kernels.hpp; KinematicsTerms is the double one.)
template <class S>
struct KinematicsTermsOf {
  Eigen::Matrix<S, 6, 6> j;
  Eigen::Matrix<S, 6, 6> j_inv;
  Eigen::Matrix<S, 6, 6> j_dot;
};
using KinematicsTerms = KinematicsTermsOf<double>;
/// Returns kEulerSingularity (|cos θ| ≤ kEulerCosThreshold) or kNonFinite (η or ν not finite) and then leaves *out
/// untouched, J⁻¹ included; kOk otherwise.
[[nodiscard]] StepStatus ComputeKinematics(const Vector6& eta, const Vector6& nu, KinematicsTerms* out) noexcept;

// Unit quaternions q = [η, ε₁, ε₂, ε₃] = [w, x, y, z] (scalar first), body to NED, [Fossen 2011, Sec. 2.2.2];
// docs/equations.md §2.1. Regular for every attitude (the plant's quaternion option, sim::AttitudeKind).

/// The Hamilton product a ⊗ b.
[[nodiscard]] Vector4 QuaternionProduct(const Vector4& a, const Vector4& b) noexcept;

/// q(Θ) = q_z(ψ) ⊗ q_y(θ) ⊗ q_x(φ), the unit quaternion of R(Θ) = R_z(ψ) R_y(θ) R_x(φ), with w ≥ 0 for |θ| ≤ 90°
/// and |φ|, |ψ| ≤ 180°.
[[nodiscard]] Vector4 QuaternionFromEuler(const Vector3& theta) noexcept;

/// The ZYX Euler angles of q: φ = atan2(R₃₂, R₃₃), θ = atan2(−R₃₁, √(R₁₁² + R₂₁²)), ψ = atan2(R₂₁, R₁₁), with the
/// entries of R written as quadratic forms of q, so a q that is not of unit norm gives the angles of q/‖q‖. φ, ψ in
/// (−π, π], θ in [−π/2, π/2] (at θ = ±90° only φ ∓ ψ is defined; the split is atan2's).
[[nodiscard]] Vector3 EulerFromQuaternion(const Vector4& q) noexcept;

/// R(q) = I₃ + 2η S(ε) + 2 S(ε)² [Fossen 2011, Eq. (2.72)], for a unit q (no normalisation).
[[nodiscard]] Matrix3 QuaternionRotation(const Vector4& q) noexcept;

/// q̇ = ½ q ⊗ [0, ω] = ½ [−εᵀω; η ω + ε × ω], ω the body angular velocity [Fossen 2011, Eq. (2.87)].
[[nodiscard]] Vector4 QuaternionRate(const Vector4& q, const Vector3& omega) noexcept;

}  // namespace uuvsmc::model
