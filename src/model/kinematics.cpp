#include "uuvsmc/model/kinematics.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "uuvsmc/core/math.hpp"

namespace uuvsmc::model {
namespace {

// Sines and cosines of Θ = (φ, θ, ψ), computed once per evaluation and shared by R, T, T⁻¹ and Ṫ; 1/cos θ and
// tan θ are filled in by WithSecant once the singularity check has passed.
struct Trig {
  double sphi, cphi, sth, cth, spsi, cpsi;
  double inv_cth{0.0};
  double tth{0.0};
};

Trig WithSecant(Trig t) noexcept {
  t.inv_cth = 1.0 / t.cth;
  t.tth = t.sth * t.inv_cth;
  return t;
}

Trig ComputeTrig(const Vector6& eta) noexcept {
  return {std::sin(eta[3]), std::cos(eta[3]), std::sin(eta[4]),
          std::cos(eta[4]), std::sin(eta[5]), std::cos(eta[5])};
}

Trig ComputeTrig(const Vector3& theta) noexcept {
  return {std::sin(theta[0]), std::cos(theta[0]), std::sin(theta[1]),
          std::cos(theta[1]), std::sin(theta[2]), std::cos(theta[2])};
}

bool IsSingular(const Trig& t) noexcept { return std::fabs(t.cth) <= kEulerCosThreshold; }

// R(Θ) = R_z(ψ) R_y(θ) R_x(φ)   [Paper, Eq. (5)], docs/equations.md §2
void FillRotation(const Trig& t, Eigen::Ref<Matrix3> r) noexcept {
  r(0, 0) = t.cpsi * t.cth;
  r(0, 1) = -t.spsi * t.cphi + t.cpsi * t.sth * t.sphi;
  r(0, 2) = t.spsi * t.sphi + t.cpsi * t.cphi * t.sth;
  r(1, 0) = t.spsi * t.cth;
  r(1, 1) = t.cpsi * t.cphi + t.sphi * t.sth * t.spsi;
  r(1, 2) = -t.cpsi * t.sphi + t.sth * t.spsi * t.cphi;
  r(2, 0) = -t.sth;
  r(2, 1) = t.cth * t.sphi;
  r(2, 2) = t.cth * t.cphi;
}

// T(Θ), Θ̇ = T ω   docs/equations.md §2. Precondition: t from WithSecant (cos θ ≠ 0).
void FillEulerRate(const Trig& t, Eigen::Ref<Matrix3> m) noexcept {
  const double inv_cth = t.inv_cth;
  const double tth = t.tth;
  m(0, 0) = 1.0;
  m(0, 1) = t.sphi * tth;
  m(0, 2) = t.cphi * tth;
  m(1, 0) = 0.0;
  m(1, 1) = t.cphi;
  m(1, 2) = -t.sphi;
  m(2, 0) = 0.0;
  m(2, 1) = t.sphi * inv_cth;
  m(2, 2) = t.cphi * inv_cth;
}

// T⁻¹(Θ), ω = T⁻¹ Θ̇   docs/equations.md §2 (closed form, regular everywhere)
void FillEulerRateInverse(const Trig& t, Eigen::Ref<Matrix3> m) noexcept {
  m(0, 0) = 1.0;
  m(0, 1) = 0.0;
  m(0, 2) = -t.sth;
  m(1, 0) = 0.0;
  m(1, 1) = t.cphi;
  m(1, 2) = t.cth * t.sphi;
  m(2, 0) = 0.0;
  m(2, 1) = -t.sphi;
  m(2, 2) = t.cth * t.cphi;
}

// Ṫ = ∂T/∂φ φ̇ + ∂T/∂θ θ̇ with Θ̇ = T(Θ) ω   docs/equations.md §2. Precondition: t from WithSecant.
void FillEulerRateDerivative(const Trig& t, const Vector3& omega, Eigen::Ref<Matrix3> m) noexcept {
  const double inv_cth = t.inv_cth;
  const double tth = t.tth;
  const double inv_cth2 = inv_cth * inv_cth;
  const double q = omega[1];
  const double r = omega[2];
  const double phi_dot = omega[0] + (t.sphi * q + t.cphi * r) * tth;  // Θ̇ = T ω, row 1
  const double theta_dot = t.cphi * q - t.sphi * r;                   // Θ̇ = T ω, row 2
  m(0, 0) = 0.0;
  m(0, 1) = t.cphi * tth * phi_dot + t.sphi * theta_dot * inv_cth2;
  m(0, 2) = -t.sphi * tth * phi_dot + t.cphi * theta_dot * inv_cth2;
  m(1, 0) = 0.0;
  m(1, 1) = -t.sphi * phi_dot;
  m(1, 2) = -t.cphi * phi_dot;
  m(2, 0) = 0.0;
  m(2, 1) = (t.cphi * t.cth * phi_dot + t.sphi * t.sth * theta_dot) * inv_cth2;
  m(2, 2) = (-t.sphi * t.cth * phi_dot + t.cphi * t.sth * theta_dot) * inv_cth2;
}

void FillJacobian(const Trig& t, Matrix6* j) noexcept {
  j->topRightCorner<3, 3>().setZero();
  j->bottomLeftCorner<3, 3>().setZero();
  FillRotation(t, j->topLeftCorner<3, 3>());
  FillEulerRate(t, j->bottomRightCorner<3, 3>());
}

void FillJacobianInverse(const Trig& t, Matrix6* j_inv) noexcept {
  Matrix3 r;
  FillRotation(t, r);
  j_inv->topLeftCorner<3, 3>() = r.transpose();
  j_inv->topRightCorner<3, 3>().setZero();
  j_inv->bottomLeftCorner<3, 3>().setZero();
  FillEulerRateInverse(t, j_inv->bottomRightCorner<3, 3>());
}

// J̇ = blockdiag(R S(ω), Ṫ)   docs/equations.md §2 (no angular current)
void FillJacobianDerivative(const Trig& t, const Matrix3& r, const Vector3& omega, Matrix6* j_dot) noexcept {
  j_dot->topLeftCorner<3, 3>().noalias() = r * Skew(omega);  // Ṙ = R S(ω)
  j_dot->topRightCorner<3, 3>().setZero();
  j_dot->bottomLeftCorner<3, 3>().setZero();
  FillEulerRateDerivative(t, omega, j_dot->bottomRightCorner<3, 3>());
}

}  // namespace

Matrix3 Rotation(const Vector3& theta) noexcept {
  Matrix3 r;
  FillRotation(ComputeTrig(theta), r);
  return r;
}

Matrix3 EulerRateMatrixInverse(const Vector3& theta) noexcept {
  Matrix3 m;
  FillEulerRateInverse(ComputeTrig(theta), m);
  return m;
}

StepStatus EulerRateMatrix(const Vector3& theta, Matrix3* t_out) noexcept {
  if (!theta.allFinite()) return StepStatus::kNonFinite;
  const Trig raw = ComputeTrig(theta);
  if (IsSingular(raw)) return StepStatus::kEulerSingularity;
  const Trig t = WithSecant(raw);
  FillEulerRate(t, *t_out);
  return StepStatus::kOk;
}

StepStatus Jacobian(const Vector6& eta, Matrix6* j_out) noexcept {
  if (!eta.allFinite()) return StepStatus::kNonFinite;
  const Trig raw = ComputeTrig(eta);
  if (IsSingular(raw)) return StepStatus::kEulerSingularity;
  const Trig t = WithSecant(raw);
  FillJacobian(t, j_out);  // J(η) = blockdiag(R, T)   [Paper, Eq. (6)]
  return StepStatus::kOk;
}

Matrix6 JacobianInverse(const Vector6& eta) noexcept {
  Matrix6 j_inv;
  FillJacobianInverse(ComputeTrig(eta), &j_inv);  // J⁻¹ = blockdiag(Rᵀ, T⁻¹)   docs/equations.md §2
  return j_inv;
}

StepStatus JacobianDerivative(const Vector6& eta, const Vector6& nu, Matrix6* jdot_out) noexcept {
  if (!eta.allFinite() || !nu.allFinite()) return StepStatus::kNonFinite;
  const Trig raw = ComputeTrig(eta);
  if (IsSingular(raw)) return StepStatus::kEulerSingularity;
  const Trig t = WithSecant(raw);
  Matrix3 r;
  FillRotation(t, r);
  FillJacobianDerivative(t, r, nu.tail<3>(), jdot_out);
  return StepStatus::kOk;
}

StepStatus EtaDot(const Vector6& eta, const Vector6& v_r, const Vector6& v_f, Vector6* eta_dot_out) noexcept {
  if (!eta.allFinite() || !v_r.allFinite() || !v_f.allFinite()) return StepStatus::kNonFinite;
  const Trig raw = ComputeTrig(eta);
  if (IsSingular(raw)) return StepStatus::kEulerSingularity;
  const Trig t = WithSecant(raw);
  Matrix3 r;
  Matrix3 m;
  FillRotation(t, r);
  FillEulerRate(t, m);
  // η̇ = J(η) v_r + v_f   [Paper, Eq. (6)]
  eta_dot_out->head<3>().noalias() = r * v_r.head<3>();
  eta_dot_out->tail<3>().noalias() = m * v_r.tail<3>();
  *eta_dot_out += v_f;
  return StepStatus::kOk;
}

Vector6 BodyCurrent(const Vector6& eta, const Vector6& v_f) noexcept {
  const Trig t = ComputeTrig(eta);
  Matrix3 r;
  Matrix3 m;
  FillRotation(t, r);
  FillEulerRateInverse(t, m);
  // v_c = J(η)⁻¹ v_f   [Paper, Eq. (7)]
  Vector6 v_c;
  v_c.head<3>().noalias() = r.transpose() * v_f.head<3>();
  v_c.tail<3>().noalias() = m * v_f.tail<3>();
  return v_c;
}

StepStatus ComputeKinematics(const Vector6& eta, const Vector6& nu, KinematicsTerms* out) noexcept {
  if (!eta.allFinite() || !nu.allFinite()) return StepStatus::kNonFinite;
  const Trig raw = ComputeTrig(eta);
  if (IsSingular(raw)) return StepStatus::kEulerSingularity;
  const Trig t = WithSecant(raw);
  Matrix3 r;
  FillRotation(t, r);
  // J = blockdiag(R, T)   [Paper, Eq. (6)]
  out->j.topLeftCorner<3, 3>() = r;
  out->j.topRightCorner<3, 3>().setZero();
  out->j.bottomLeftCorner<3, 3>().setZero();
  FillEulerRate(t, out->j.bottomRightCorner<3, 3>());
  // J⁻¹ = blockdiag(Rᵀ, T⁻¹)   docs/equations.md §2
  out->j_inv.topLeftCorner<3, 3>() = r.transpose();
  out->j_inv.topRightCorner<3, 3>().setZero();
  out->j_inv.bottomLeftCorner<3, 3>().setZero();
  FillEulerRateInverse(t, out->j_inv.bottomRightCorner<3, 3>());
  // J̇ = blockdiag(R S(ω), Ṫ)   docs/equations.md §2
  FillJacobianDerivative(t, r, nu.tail<3>(), &out->j_dot);
  return StepStatus::kOk;
}

Vector4 QuaternionProduct(const Vector4& a, const Vector4& b) noexcept {
  const Vector3 ea = a.tail<3>();
  const Vector3 eb = b.tail<3>();
  Vector4 out;
  out[0] = a[0] * b[0] - ea.dot(eb);
  out.tail<3>() = a[0] * eb + b[0] * ea + ea.cross(eb);
  return out;
}

Vector4 QuaternionFromEuler(const Vector3& theta) noexcept {
  // Half angles of q_x(φ) = [cos φ/2, sin φ/2, 0, 0], q_y(θ), q_z(ψ); the product q_z ⊗ q_y ⊗ q_x written out.
  const double cphi = std::cos(0.5 * theta[0]), sphi = std::sin(0.5 * theta[0]);
  const double cth = std::cos(0.5 * theta[1]), sth = std::sin(0.5 * theta[1]);
  const double cpsi = std::cos(0.5 * theta[2]), spsi = std::sin(0.5 * theta[2]);
  Vector4 q;
  q[0] = cphi * cth * cpsi + sphi * sth * spsi;
  q[1] = sphi * cth * cpsi - cphi * sth * spsi;
  q[2] = cphi * sth * cpsi + sphi * cth * spsi;
  q[3] = cphi * cth * spsi - sphi * sth * cpsi;
  return q;
}

Vector3 EulerFromQuaternion(const Vector4& q) noexcept {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  // ‖q‖² R(q/‖q‖), the entries used: homogeneous of degree 2, so the scale of q cancels in every atan2.
  const double r11 = w * w + x * x - y * y - z * z;
  const double r21 = 2.0 * (x * y + w * z);
  const double r31 = 2.0 * (x * z - w * y);
  const double r32 = 2.0 * (y * z + w * x);
  const double r33 = w * w - x * x - y * y + z * z;
  return {std::atan2(r32, r33), std::atan2(-r31, std::hypot(r11, r21)), std::atan2(r21, r11)};
}

Matrix3 QuaternionRotation(const Vector4& q) noexcept {
  const Vector3 e = q.tail<3>();
  const Matrix3 s = Skew(e);
  return Matrix3::Identity() + 2.0 * q[0] * s + 2.0 * s * s;
}

Vector4 QuaternionRate(const Vector4& q, const Vector3& omega) noexcept {
  const Vector3 e = q.tail<3>();
  Vector4 out;
  out[0] = -0.5 * e.dot(omega);
  out.tail<3>() = 0.5 * (q[0] * omega + e.cross(omega));
  return out;
}

}  // namespace uuvsmc::model
