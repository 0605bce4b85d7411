/// @file
/// The vehicle's dynamics terms [Paper, Eqs. (8)–(9)], [Fossen 2011, Ch. 3, 6, 7]:
///   M ν̇_r + C(ν_r)ν_r + D(ν_r)ν_r + g(η) = τ_T + τ_E,   f(ν_r, η) := C(ν_r)ν_r + D(ν_r)ν_r + g(η).
#pragma once

#include <type_traits>

#include <Eigen/Geometry>  // cross() in the Vehicle::*Of templates

#include "uuvsmc/core/scalar.hpp"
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

  /// CoriolisTimesVelocity, RestoringFromDown, FWithDown and AccelerationWithDown for a scalar type S (double or
  /// core/dual.hpp's Dual): the double members are these templates at double (definitions below the class).
  template <class S>
  [[nodiscard]] Vec6<S> CoriolisTimesVelocityOf(const Vec6<S>& nu) const noexcept;
  template <class S>
  [[nodiscard]] Vec6<S> RestoringFromDownOf(const Vec3<S>& down_in_body) const noexcept;
  template <class S>
  [[nodiscard]] Vec6<S> FWithDownOf(const Vec6<S>& nu, const Vec3<S>& down_in_body) const noexcept;
  template <class S>
  [[nodiscard]] Vec6<S> AccelerationWithDownOf(const Vec6<S>& nu, const Vec3<S>& down_in_body,
                                               const Vec6<S>& tau) const noexcept;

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

/// |v| element-wise for a scalar type S (cwiseAbs for double).
template <class S, int N>
[[nodiscard]] inline Eigen::Matrix<S, N, 1> CwiseAbsOf(const Eigen::Matrix<S, N, 1>& v) noexcept {
  if constexpr (std::is_same_v<S, double>) {
    return v.cwiseAbs();
  } else {
    Eigen::Matrix<S, N, 1> out;
    for (int i = 0; i < N; ++i) out[i] = ScalarOps<S>::Abs(v[i]);
    return out;
  }
}

template <class S>
Vec6<S> Vehicle::CoriolisTimesVelocityOf(const Vec6<S>& nu) const noexcept {
  // C(ν)ν = [ν₂ × a; ν₁ × a + ν₂ × b], [a; b] = M ν (docs/equations.md §3.2; Munk moment ν₁ × a included).
  const Vec6<S> p = m_ * nu;
  const Vec3<S> a = p.template head<3>();
  const Vec3<S> b = p.template tail<3>();
  const Vec3<S> nu1 = nu.template head<3>();
  const Vec3<S> nu2 = nu.template tail<3>();
  Vec6<S> out;
  out.template head<3>() = nu2.cross(a);
  out.template tail<3>() = nu1.cross(a) + nu2.cross(b);
  return out;
}

template <class S>
Vec6<S> Vehicle::RestoringFromDownOf(const Vec3<S>& down_in_body) const noexcept {
  // g(η) = −[f_g + f_b; r_G × f_g + r_B × f_b], f_g = W Rᵀe_z, f_b = −B Rᵀe_z   [Fossen 2011, Eq. (4.6)]
  const Vec3<S>& f = down_in_body;
  const Vector3 moment_arm = params_.weight * params_.r_g - params_.buoyancy * params_.r_b;  // W r_G − B r_B
  Vec6<S> g;
  g.template head<3>() = -(params_.weight - params_.buoyancy) * f;
  g.template tail<3>() = f.cross(moment_arm.template cast<S>());
  return g;
}

template <class S>
Vec6<S> Vehicle::FWithDownOf(const Vec6<S>& nu, const Vec3<S>& down_in_body) const noexcept {
  // f(ν, η) = C(ν)ν + D(ν)ν + g(η)   [Paper, Eq. (9)]
  if (linear_damping_is_diagonal_) {
    const Vec6<S> d = linear_damping_diagonal_ + params_.quadratic_damping.cwiseProduct(CwiseAbsOf(nu));
    return CoriolisTimesVelocityOf(nu) + d.cwiseProduct(nu) + RestoringFromDownOf(down_in_body);
  }
  Vec6<S> damping;
  damping.noalias() = params_.linear_damping * nu;
  damping += params_.quadratic_damping.cwiseProduct(CwiseAbsOf(nu)).cwiseProduct(nu);
  return CoriolisTimesVelocityOf(nu) + damping + RestoringFromDownOf(down_in_body);
}

template <class S>
Vec6<S> Vehicle::AccelerationWithDownOf(const Vec6<S>& nu, const Vec3<S>& down_in_body,
                                        const Vec6<S>& tau) const noexcept {
  // ν̇_r = M⁻¹ (τ − f(ν_r, η))   [Paper, Eq. (8)]
  return m_inv_ * (tau - FWithDownOf(nu, down_in_body));
}

}  // namespace uuvsmc::model
