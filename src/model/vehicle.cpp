#include "uuvsmc/model/vehicle.hpp"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include "uuvsmc/core/math.hpp"

namespace uuvsmc::model {
namespace {

// Rᵀ(Θ) e_z: the NED down axis expressed in B. Only φ and θ enter.
Vector3 DownInBody(const Vector6& eta) noexcept {
  const double sphi = std::sin(eta[3]);
  const double cphi = std::cos(eta[3]);
  const double sth = std::sin(eta[4]);
  const double cth = std::cos(eta[4]);
  return {-sth, cth * sphi, cth * cphi};
}

}  // namespace

Vehicle::Vehicle(const VehicleParams& params) : params_(params) {
  params_.Validate();
  // The diagonal fast path of FWithDown: (d_L,i + d_N,i |ν_i|) ν_i per DOF, the paper's arithmetic bit for bit.
  linear_damping_diagonal_ = params_.linear_damping.diagonal();
  linear_damping_is_diagonal_ =
      params_.linear_damping == Matrix6(linear_damping_diagonal_.asDiagonal());
  const double m = params_.mass;
  const Matrix3 s = Skew(params_.r_g);
  const Matrix3 inertia_g = 0.5 * (params_.inertia_cg + params_.inertia_cg.transpose());
  // M_RB = [m I, −m S(r_G); m S(r_G), I_g − m S(r_G)²]   [Fossen 2011, Eq. (3.44)]
  // (I_b = I_g − m S²(r_G) is the parallel-axes inertia about CO.)
  m_rb_.topLeftCorner<3, 3>() = m * Matrix3::Identity();
  m_rb_.topRightCorner<3, 3>() = -m * s;
  m_rb_.bottomLeftCorner<3, 3>() = m * s;
  m_rb_.bottomRightCorner<3, 3>() = inertia_g - m * s * s;
  // M = M_RB + M_A   [Paper, Eq. (8)]; M_A symmetrised so that M is exactly symmetric.
  m_ = m_rb_ + 0.5 * (params_.added_mass + params_.added_mass.transpose());
  // −m S(r_G)² is symmetric only to round-off; M is made exactly symmetric (a no-op for a diagonal M, the paper's).
  m_ = (0.5 * (m_ + m_.transpose())).eval();
  // M is positive definite: M_RB ≻ 0 (its Schur complement is I_g ≻ 0) and M_A ⪰ 0, both checked by Validate().
  m_inv_ = m_.llt().solve(Matrix6::Identity());
}

Matrix6 Vehicle::Coriolis(const Vector6& nu) const noexcept {
  // m2c is linear in the mass matrix, so m2c(M_RB, ν) + m2c(M_A, ν) = m2c(M, ν) with M = M_RB + M_A.
  // [Fossen 2011, Eqs. (3.46), (6.43)]: a = M₁₁ν₁ + M₁₂ν₂, b = M₂₁ν₁ + M₂₂ν₂, i.e. [a; b] = M ν.
  const Vector6 p = m_ * nu;
  const Matrix3 sa = Skew(p.head<3>());
  Matrix6 c;
  c.topLeftCorner<3, 3>().setZero();
  c.topRightCorner<3, 3>() = -sa;
  c.bottomLeftCorner<3, 3>() = -sa;
  c.bottomRightCorner<3, 3>() = -Skew(p.tail<3>());
  return c;
}

Vector6 Vehicle::CoriolisTimesVelocity(const Vector6& nu) const noexcept { return CoriolisTimesVelocityOf<double>(nu); }

Matrix6 Vehicle::Damping(const Vector6& nu) const noexcept {
  // D(ν) = D_L + diag(d_N,i |ν_i|)   [Paper, Sec. 5.1], positive signs (docs/equations.md §3.1)
  Matrix6 d = params_.linear_damping;
  d.diagonal() += params_.quadratic_damping.cwiseProduct(nu.cwiseAbs());
  return d;
}

Vector6 Vehicle::Restoring(const Vector6& eta) const noexcept { return RestoringFromDown(DownInBody(eta)); }

Vector6 Vehicle::RestoringFromDown(const Vector3& down_in_body) const noexcept {
  return RestoringFromDownOf<double>(down_in_body);
}

Vector6 Vehicle::F(const Vector6& nu, const Vector6& eta) const noexcept { return FWithDown(nu, DownInBody(eta)); }

Vector6 Vehicle::FWithDown(const Vector6& nu, const Vector3& down_in_body) const noexcept {
  return FWithDownOf<double>(nu, down_in_body);
}

Vector6 Vehicle::Acceleration(const Vector6& nu, const Vector6& eta, const Vector6& tau) const noexcept {
  return AccelerationWithDown(nu, DownInBody(eta), tau);
}

Vector6 Vehicle::AccelerationWithDown(const Vector6& nu, const Vector3& down_in_body,
                                      const Vector6& tau) const noexcept {
  return AccelerationWithDownOf<double>(nu, down_in_body, tau);
}

double Vehicle::KineticEnergy(const Vector6& nu) const noexcept { return 0.5 * nu.dot(m_ * nu); }

double Vehicle::PotentialEnergy(const Vector6& eta) const noexcept {
  // U = −W z_G,N + B z_B,N = −(W − B) z_N − (W r_G − B r_B)ᵀ Rᵀ e_z; g(η) = J(η)ᵀ ∇U (docs/conventions.md).
  const Vector3 f = DownInBody(eta);
  const Vector3 moment_arm = params_.weight * params_.r_g - params_.buoyancy * params_.r_b;
  return -(params_.weight - params_.buoyancy) * eta[2] - moment_arm.dot(f);
}

}  // namespace uuvsmc::model
