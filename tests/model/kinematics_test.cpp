// Tests of uuvsmc::model kinematics: R against Eigen's axis-angle product, T against Ṙ = R S(ω) by finite
// differences, T T⁻¹ = I, J⁻¹ J = I, J̇ against a central difference of J(η(t)) along η̇ = J(η)ν(t), and the
// singularity contract (status, untouched outputs, finite T⁻¹).
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <ostream>
#include <limits>
#include <numbers>
#include <random>

#include <Eigen/Geometry>

#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/model/kinematics.hpp"

namespace uuvsmc {
// Lets Boost.Test print a StepStatus in a failure message (found by ADL).
inline std::ostream& boost_test_print_type(std::ostream& os, StepStatus s) { return os << ToString(s); }
}  // namespace uuvsmc

namespace {

using uuvsmc::Matrix3;
using uuvsmc::Matrix6;
using uuvsmc::StepStatus;
using uuvsmc::Vector3;
using uuvsmc::Vector6;
namespace model = uuvsmc::model;

constexpr unsigned kSeed = 8020041;
// Entries are O(1) trigonometric products (|θ| ≤ 70°, so 1/cos θ ≤ 3): a few ulps each.
constexpr double kRoundoff = 1e-13;
constexpr double kHalfPi = std::numbers::pi / 2.0;

double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Vector3 RandomTheta(std::mt19937_64& rng) {
  return {Uniform(rng, -3.1, 3.1), Uniform(rng, -1.2, 1.2), Uniform(rng, -3.1, 3.1)};
}

Vector6 RandomEta(std::mt19937_64& rng) {
  Vector6 eta;
  eta.head<3>() = Vector3(Uniform(rng, -20, 20), Uniform(rng, -20, 20), Uniform(rng, -20, 20));
  eta.tail<3>() = RandomTheta(rng);
  return eta;
}

Vector6 RandomNu(std::mt19937_64& rng) {
  Vector6 nu;
  for (int i = 0; i < 6; ++i) nu[i] = Uniform(rng, -2.0, 2.0);
  return nu;
}

template <typename A, typename B>
boost::test_tools::assertion_result Close(const A& a, const B& b, double tol) {
  const double err = (a - b).cwiseAbs().maxCoeff();
  if (err <= tol) return true;
  boost::test_tools::assertion_result r(false);
  r.message() << "max |a - b| = " << err << " > " << tol << "\na =\n" << a << "\nb =\n" << b;
  return r;
}

Matrix6 JacobianOrDie(const Vector6& eta) {
  Matrix6 j;
  BOOST_REQUIRE(model::Jacobian(eta, &j) == StepStatus::kOk);
  return j;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(kinematics)

BOOST_AUTO_TEST_CASE(rotation_is_zyx_product_and_orthonormal) {
  std::mt19937_64 rng(kSeed);
  for (int k = 0; k < 50; ++k) {
    const Vector3 theta = RandomTheta(rng);
    // R = R_z(ψ) R_y(θ) R_x(φ) from Eigen's axis-angle rotations, independent of the closed form.
    const Matrix3 expected = (Eigen::AngleAxisd(theta[2], Vector3::UnitZ()) *
                              Eigen::AngleAxisd(theta[1], Vector3::UnitY()) *
                              Eigen::AngleAxisd(theta[0], Vector3::UnitX()))
                                 .toRotationMatrix();
    const Matrix3 r = model::Rotation(theta);
    BOOST_TEST(Close(r, expected, kRoundoff));
    BOOST_TEST(Close(r.transpose() * r, Matrix3::Identity(), kRoundoff));
    BOOST_TEST(r.determinant() == 1.0, boost::test_tools::tolerance(kRoundoff));
  }
  // Hand case: ψ = 90° turns body x (forward) to NED y (east).
  BOOST_TEST(Close(model::Rotation(Vector3(0, 0, kHalfPi)) * Vector3::UnitX(), Vector3::UnitY(), kRoundoff));
}

BOOST_AUTO_TEST_CASE(euler_rate_matrix_reproduces_rotation_derivative) {
  // Ṙ = R S(ω) when Θ̇ = T(Θ) ω: a central difference of R along Θ ± h T ω must give R S(ω).
  // Truncation h²/6 |R'''| ≈ 2e-13, round-off ε/h ≈ 2e-10; tolerance 2e-9.
  constexpr double kStep = 1e-6;
  constexpr double kFdTol = 2e-9;
  std::mt19937_64 rng(kSeed + 1);
  for (int k = 0; k < 50; ++k) {
    const Vector3 theta = RandomTheta(rng);
    const Vector3 omega = RandomNu(rng).tail<3>();
    Matrix3 t;
    BOOST_REQUIRE(model::EulerRateMatrix(theta, &t) == StepStatus::kOk);
    const Vector3 theta_dot = t * omega;
    const Matrix3 r_dot =
        (model::Rotation(theta + kStep * theta_dot) - model::Rotation(theta - kStep * theta_dot)) / (2.0 * kStep);
    BOOST_TEST(Close(r_dot, model::Rotation(theta) * uuvsmc::Skew(omega), kFdTol));
    // The closed-form inverse.
    BOOST_TEST(Close(t * model::EulerRateMatrixInverse(theta), Matrix3::Identity(), kRoundoff));
    BOOST_TEST(Close(model::EulerRateMatrixInverse(theta) * t, Matrix3::Identity(), kRoundoff));
  }
}

BOOST_AUTO_TEST_CASE(jacobian_inverse_is_inverse) {
  std::mt19937_64 rng(kSeed + 2);
  for (int k = 0; k < 50; ++k) {
    const Vector6 eta = RandomEta(rng);
    const Matrix6 j = JacobianOrDie(eta);
    const Matrix6 j_inv = model::JacobianInverse(eta);
    BOOST_TEST(Close(j_inv * j, Matrix6::Identity(), kRoundoff));
    BOOST_TEST(Close(j * j_inv, Matrix6::Identity(), kRoundoff));
    // Off-diagonal blocks are zero; the translational block is R.
    BOOST_TEST((j.topRightCorner<3, 3>().isZero(0.0)));
    BOOST_TEST((j.bottomLeftCorner<3, 3>().isZero(0.0)));
  }
}

BOOST_AUTO_TEST_CASE(jacobian_derivative_matches_finite_difference_along_trajectory) {
  // A smooth η(t) (translation irrelevant to J; angles with |θ| ≤ 1.1 rad) and ν(t) := J(η(t))⁻¹ η̇(t), so that
  // η̇ = J(η)ν holds exactly along it. Then dJ/dt by central differences must equal J̇(η(t), ν(t)).
  // Truncation h²/6 |J'''| ≈ 1e-10 · O(10) (1/cos³θ ≤ 5 and rates ~2 rad/s), round-off ε·3/h ≈ 1e-11;
  // tolerance 1e-8.
  constexpr double kStep = 1e-5;
  constexpr double kFdTol = 1e-8;
  auto eta_at = [](double t) {
    Vector6 eta;
    eta << 2.0 * t, std::sin(t), -0.5 * t * t, 0.9 * std::sin(1.3 * t + 0.2), 1.1 * std::sin(0.7 * t - 0.4),
        2.0 * std::cos(0.9 * t);
    return eta;
  };
  auto eta_dot_at = [](double t) {
    Vector6 d;
    d << 2.0, std::cos(t), -t, 0.9 * 1.3 * std::cos(1.3 * t + 0.2), 1.1 * 0.7 * std::cos(0.7 * t - 0.4),
        -2.0 * 0.9 * std::sin(0.9 * t);
    return d;
  };
  for (double t = 0.0; t < 10.0; t += 0.37) {
    const Vector6 eta = eta_at(t);
    const Vector6 nu = model::JacobianInverse(eta) * eta_dot_at(t);
    BOOST_REQUIRE(Close(JacobianOrDie(eta) * nu, eta_dot_at(t), kRoundoff * 10));
    const Matrix6 fd = (JacobianOrDie(eta_at(t + kStep)) - JacobianOrDie(eta_at(t - kStep))) / (2.0 * kStep);
    Matrix6 j_dot;
    BOOST_REQUIRE(model::JacobianDerivative(eta, nu, &j_dot) == StepStatus::kOk);
    BOOST_TEST(Close(j_dot, fd, kFdTol));
  }
}

BOOST_AUTO_TEST_CASE(compute_kinematics_agrees_with_separate_functions) {
  std::mt19937_64 rng(kSeed + 3);
  for (int k = 0; k < 50; ++k) {
    const Vector6 eta = RandomEta(rng);
    const Vector6 nu = RandomNu(rng);
    model::KinematicsTerms terms;
    BOOST_REQUIRE(model::ComputeKinematics(eta, nu, &terms) == StepStatus::kOk);
    Matrix6 j_dot;
    BOOST_REQUIRE(model::JacobianDerivative(eta, nu, &j_dot) == StepStatus::kOk);
    BOOST_TEST(Close(terms.j, JacobianOrDie(eta), kRoundoff));
    BOOST_TEST(Close(terms.j_inv, model::JacobianInverse(eta), kRoundoff));
    BOOST_TEST(Close(terms.j_dot, j_dot, kRoundoff));
  }
}

BOOST_AUTO_TEST_CASE(eta_dot_and_body_current) {
  std::mt19937_64 rng(kSeed + 4);
  for (int k = 0; k < 20; ++k) {
    const Vector6 eta = RandomEta(rng);
    const Vector6 v_r = RandomNu(rng);
    Vector6 v_f = RandomNu(rng);
    Vector6 eta_dot;
    BOOST_REQUIRE(model::EtaDot(eta, v_r, v_f, &eta_dot) == StepStatus::kOk);
    BOOST_TEST(Close(eta_dot, JacobianOrDie(eta) * v_r + v_f, kRoundoff * 10));  // [Paper, Eq. (6)]
    // v_f = J v_c   [Paper, Eq. (7)]
    BOOST_TEST(Close(JacobianOrDie(eta) * model::BodyCurrent(eta, v_f), v_f, kRoundoff * 10));
    // ν = v_r + v_c gives η̇ = J ν.
    BOOST_TEST(Close(JacobianOrDie(eta) * (v_r + model::BodyCurrent(eta, v_f)), eta_dot, kRoundoff * 10));
  }
  // Hand case: heading east (ψ = 90°), level; a 0.3 m/s current toward north comes from the vehicle's port side
  // and flows to port in B: v_c = [0, −0.3, 0, 0, 0, 0] (y starboard).
  Vector6 eta;
  eta << 0, 0, 0, 0, 0, kHalfPi;
  Vector6 v_f;
  v_f << 0.3, 0, 0, 0, 0, 0;
  Vector6 expected;
  expected << 0, -0.3, 0, 0, 0, 0;
  BOOST_TEST(Close(model::BodyCurrent(eta, v_f), expected, kRoundoff));
}

BOOST_AUTO_TEST_CASE(singularity_is_reported_and_outputs_untouched) {
  constexpr double kSentinel = 7.25;
  const Vector6 nu = (Vector6() << 1, 2, 3, 0.1, 0.2, 0.3).finished();
  for (const double theta : {kHalfPi - 1e-9, -(kHalfPi - 1e-9), kHalfPi - 1e-4, -(kHalfPi - 5e-4), kHalfPi,
                             -kHalfPi, 3.0 * kHalfPi}) {
    BOOST_TEST_CONTEXT("theta = " << theta) {
      const Vector3 angles(0.3, theta, -0.7);
      Vector6 eta;
      eta << 1, 2, 3, angles;
      Matrix3 t = Matrix3::Constant(kSentinel);
      BOOST_TEST(model::EulerRateMatrix(angles, &t) == StepStatus::kEulerSingularity);
      BOOST_TEST((t.array() == kSentinel).all());
      Matrix6 j = Matrix6::Constant(kSentinel);
      BOOST_TEST(model::Jacobian(eta, &j) == StepStatus::kEulerSingularity);
      BOOST_TEST((j.array() == kSentinel).all());
      Matrix6 j_dot = Matrix6::Constant(kSentinel);
      BOOST_TEST(model::JacobianDerivative(eta, nu, &j_dot) == StepStatus::kEulerSingularity);
      BOOST_TEST((j_dot.array() == kSentinel).all());
      model::KinematicsTerms terms{Matrix6::Constant(kSentinel), Matrix6::Constant(kSentinel),
                                   Matrix6::Constant(kSentinel)};
      BOOST_TEST(model::ComputeKinematics(eta, nu, &terms) == StepStatus::kEulerSingularity);
      BOOST_TEST((terms.j.array() == kSentinel).all());
      BOOST_TEST((terms.j_inv.array() == kSentinel).all());
      BOOST_TEST((terms.j_dot.array() == kSentinel).all());
      Vector6 eta_dot = Vector6::Constant(kSentinel);
      BOOST_TEST(model::EtaDot(eta, nu, nu, &eta_dot) == StepStatus::kEulerSingularity);
      BOOST_TEST((eta_dot.array() == kSentinel).all());
      // The regular ones stay finite and exact there.
      const Matrix3 t_inv = model::EulerRateMatrixInverse(angles);
      BOOST_TEST(t_inv.allFinite());
      BOOST_TEST(std::fabs(t_inv(0, 2) + std::sin(theta)) <= kRoundoff);
      BOOST_TEST(model::JacobianInverse(eta).allFinite());
      BOOST_TEST(model::BodyCurrent(eta, nu).allFinite());
    }
  }
}

BOOST_AUTO_TEST_CASE(singularity_threshold_boundary) {
  // Just outside the threshold the functions work (and T's entries are ≈ 1/cos θ ≈ 1000, finite); just inside
  // they refuse.
  const double theta_ok = std::acos(1.01 * model::kEulerCosThreshold);
  const double theta_bad = std::acos(0.99 * model::kEulerCosThreshold);
  Matrix3 t;
  BOOST_TEST(model::EulerRateMatrix(Vector3(0.1, theta_ok, 0.0), &t) == StepStatus::kOk);
  BOOST_TEST(t.allFinite());
  BOOST_TEST(t(2, 2) == std::cos(0.1) / (1.01 * model::kEulerCosThreshold), boost::test_tools::tolerance(1e-9));
  BOOST_TEST(model::EulerRateMatrix(Vector3(0.1, -theta_ok, 0.0), &t) == StepStatus::kOk);
  BOOST_TEST(model::EulerRateMatrix(Vector3(0.1, theta_bad, 0.0), &t) == StepStatus::kEulerSingularity);
  BOOST_TEST(model::EulerRateMatrix(Vector3(0.1, -theta_bad, 0.0), &t) == StepStatus::kEulerSingularity);
}

BOOST_AUTO_TEST_CASE(non_finite_input_is_reported) {
  constexpr double kSentinel = -3.5;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Vector6 eta;
  eta << 0, 0, 0, 0.1, nan, 0.2;
  const Vector6 nu = Vector6::Ones();
  Matrix6 j = Matrix6::Constant(kSentinel);
  BOOST_TEST(model::Jacobian(eta, &j) == StepStatus::kNonFinite);
  BOOST_TEST((j.array() == kSentinel).all());
  model::KinematicsTerms terms{Matrix6::Constant(kSentinel), Matrix6::Constant(kSentinel),
                               Matrix6::Constant(kSentinel)};
  BOOST_TEST(model::ComputeKinematics(eta, nu, &terms) == StepStatus::kNonFinite);
  BOOST_TEST((terms.j_inv.array() == kSentinel).all());
  Vector6 bad_nu = nu;
  bad_nu[4] = std::numeric_limits<double>::infinity();
  BOOST_TEST(model::ComputeKinematics(Vector6::Zero(), bad_nu, &terms) == StepStatus::kNonFinite);
  Vector6 eta_dot = Vector6::Constant(kSentinel);
  BOOST_TEST(model::EtaDot(Vector6::Zero(), nu, bad_nu, &eta_dot) == StepStatus::kNonFinite);
  BOOST_TEST((eta_dot.array() == kSentinel).all());
}

BOOST_AUTO_TEST_SUITE_END()
