#include "uuvsmc/model/kinematics.hpp"

#include "uuvsmc/model/kinematics_kernels.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "uuvsmc/core/math.hpp"

namespace uuvsmc::model {
namespace {

// The kernels of model/kinematics_kernels.hpp at double (the Dual instantiation differentiates the same code).
using Trig = kernels::Trig<double>;
using kernels::FillEulerRate;
using kernels::FillEulerRateInverse;
using kernels::FillJacobianDerivative;
using kernels::FillRotation;
using kernels::IsSingular;
using kernels::WithSecant;

Trig ComputeTrig(const Vector6& eta) noexcept { return kernels::ComputeTrig<double>(eta, 3); }
Trig ComputeTrig(const Vector3& theta) noexcept { return kernels::ComputeTrig<double>(theta, 0); }

void FillJacobianInverse(const Trig& t, Matrix6* j_inv) noexcept {
  Matrix3 r;
  FillRotation(t, r);
  j_inv->topLeftCorner<3, 3>() = r.transpose();
  j_inv->topRightCorner<3, 3>().setZero();
  j_inv->bottomLeftCorner<3, 3>().setZero();
  FillEulerRateInverse(t, j_inv->bottomRightCorner<3, 3>());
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

StepStatus Jacobian(const Vector6& eta, Matrix6* j_out) noexcept { return kernels::JacobianOf<double>(eta, j_out); }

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
  FillJacobianDerivative(t, r, Vector3(nu.tail<3>()), jdot_out);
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
  return kernels::ComputeKinematicsOf<double>(eta, nu, out);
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
