// Tests of the quaternion functions of model/kinematics.hpp against independent references: Eigen's Quaternion
// (product, rotation matrix, axis-angle composition), the Euler rotation R(Θ) of the same file, and the closed form
// of q̇ = ½ q ⊗ [0, ω] for a constant ω (q(t) = q₀ ⊗ [cos(|ω|t/2), sin(|ω|t/2) ω/|ω|]).
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Geometry>

#include "uuvsmc/core/math.hpp"
#include "uuvsmc/model/kinematics.hpp"

namespace {

using uuvsmc::Matrix3;
using uuvsmc::Vector3;
using uuvsmc::Vector4;
namespace model = uuvsmc::model;

constexpr unsigned kSeed = 8020041;
constexpr double kRoundoff = 1e-14;

double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Vector4 FromEigen(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }
Eigen::Quaterniond ToEigen(const Vector4& q) { return {q[0], q[1], q[2], q[3]}; }

}  // namespace

BOOST_AUTO_TEST_SUITE(quaternion)

BOOST_AUTO_TEST_CASE(product_and_rotation_agree_with_eigen) {
  std::mt19937_64 rng(kSeed);
  for (int i = 0; i < 200; ++i) {
    const Vector4 a = Vector4(Uniform(rng, -1, 1), Uniform(rng, -1, 1), Uniform(rng, -1, 1), Uniform(rng, -1, 1))
                          .normalized();
    const Vector4 b = Vector4(Uniform(rng, -1, 1), Uniform(rng, -1, 1), Uniform(rng, -1, 1), Uniform(rng, -1, 1))
                          .normalized();
    BOOST_TEST((model::QuaternionProduct(a, b) - FromEigen(ToEigen(a) * ToEigen(b))).cwiseAbs().maxCoeff() <
               kRoundoff);
    BOOST_TEST((model::QuaternionRotation(a) - ToEigen(a).toRotationMatrix()).cwiseAbs().maxCoeff() < kRoundoff);
  }
}

BOOST_AUTO_TEST_CASE(euler_conversions_match_the_zyx_rotation) {
  // q(Θ) is the axis-angle product R_z(ψ) R_y(θ) R_x(φ) (Eigen), its rotation is R(Θ), and Θ(q(Θ)) = Θ for
  // |θ| < 90°, |φ|, |ψ| < 180°, also for a q scaled away from unit norm.
  std::mt19937_64 rng(kSeed + 1);
  for (int i = 0; i < 500; ++i) {
    const Vector3 theta(Uniform(rng, -3.1, 3.1), Uniform(rng, -1.55, 1.55), Uniform(rng, -3.1, 3.1));
    const Eigen::Quaterniond expected = Eigen::AngleAxisd(theta[2], Eigen::Vector3d::UnitZ()) *
                                        Eigen::AngleAxisd(theta[1], Eigen::Vector3d::UnitY()) *
                                        Eigen::AngleAxisd(theta[0], Eigen::Vector3d::UnitX());
    const Vector4 q = model::QuaternionFromEuler(theta);
    BOOST_TEST((q - FromEigen(expected)).cwiseAbs().maxCoeff() < kRoundoff);
    BOOST_TEST(std::fabs(q.norm() - 1.0) < kRoundoff);
    BOOST_TEST((model::QuaternionRotation(q) - model::Rotation(theta)).cwiseAbs().maxCoeff() < kRoundoff);
    // atan2 of the rotation entries: within a few ulps of π, except θ near ±90° where cos θ is small.
    BOOST_TEST((model::EulerFromQuaternion(q) - theta).cwiseAbs().maxCoeff() < 1e-11);
    BOOST_TEST((model::EulerFromQuaternion(1.7 * q) - theta).cwiseAbs().maxCoeff() < 1e-11);
  }
}

BOOST_AUTO_TEST_CASE(euler_angles_at_the_singularity_are_finite) {
  // θ = 90° exactly: q = [cos 45°, 0, sin 45°, 0]; θ(q) = π/2, φ = ψ = 0 (R₂₁ = R₃₂ = 0), no NaN.
  const Vector4 q(std::cos(std::numbers::pi / 4), 0.0, std::sin(std::numbers::pi / 4), 0.0);
  const Vector3 theta = model::EulerFromQuaternion(q);
  BOOST_TEST(std::fabs(theta[1] - std::numbers::pi / 2) < kRoundoff);
  BOOST_TEST(std::fabs(theta[0]) < kRoundoff);
  BOOST_TEST(std::fabs(theta[2]) < kRoundoff);
}

BOOST_AUTO_TEST_CASE(rate_integrates_to_the_closed_form) {
  // q̇ = ½ q ⊗ [0, ω] with ω constant: classical RK4 at h = 1e-3 s over 10 s against
  // q(t) = q₀ ⊗ [cos(|ω|t/2), sin(|ω|t/2) ω/|ω|] (the body turns about the fixed body axis ω/|ω|).
  const Vector3 omega(0.7, -1.3, 0.4);
  const Vector4 q0 = model::QuaternionFromEuler(Vector3(0.2, -0.5, 2.0));
  const double h = 1e-3;
  Vector4 q = q0;
  double worst = 0.0;
  for (int k = 1; k <= 10000; ++k) {
    const Vector4 k1 = model::QuaternionRate(q, omega);
    const Vector4 k2 = model::QuaternionRate(q + 0.5 * h * k1, omega);
    const Vector4 k3 = model::QuaternionRate(q + 0.5 * h * k2, omega);
    const Vector4 k4 = model::QuaternionRate(q + h * k3, omega);
    q += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    const double t = k * h;
    const double half = 0.5 * omega.norm() * t;
    Vector4 turn;
    turn << std::cos(half), std::sin(half) * omega.normalized();
    worst = std::max(worst, (q - model::QuaternionProduct(q0, turn)).cwiseAbs().maxCoeff());
  }
  BOOST_TEST_MESSAGE("RK4 vs closed form over 10 s: " << worst);
  BOOST_TEST(worst < 1e-10);
}

BOOST_AUTO_TEST_SUITE_END()
