// Property tests over generated vehicles (docs/vehicles.md): for 128 valid vehicles drawn with a fixed seed — a
// rotated inertia tensor, an offset CG, a full symmetric positive definite M_A and a full dissipative D_L (a
// positive semi-definite part plus a skew part) — M is symmetric positive definite, C(ν) is skew-symmetric, and
// with τ = 0 and the restoring forces off the mechanical energy ½νᵀMν never increases along an RK4 run. Each
// property is the physics, checked on numbers the code under test computes; nothing is compared with itself.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "uuvsmc/core/status.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"

namespace {

using uuvsmc::Matrix3;
using uuvsmc::Matrix6;
using uuvsmc::Vector3;
using uuvsmc::Vector6;
using uuvsmc::model::Vehicle;
using uuvsmc::model::VehicleParams;

constexpr unsigned kSeed = 8020041;  // the paper's DOI suffix
constexpr int kVehicles = 128;

class Generator {
 public:
  explicit Generator(unsigned seed) : rng_(seed) {}

  double Uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

  template <int R, int C>
  Eigen::Matrix<double, R, C> Gaussian(double sigma) {
    std::normal_distribution<double> n(0.0, sigma);
    Eigen::Matrix<double, R, C> a;
    for (int r = 0; r < R; ++r) {
      for (int c = 0; c < C; ++c) a(r, c) = n(rng_);
    }
    return a;
  }

  /// A valid vehicle whose mass scale is `mass` (kg): every matrix full, W = B, r_G = r_B (restoring off).
  VehicleParams Vehicle(double mass) {
    VehicleParams p;
    p.mass = mass;
    const double length = std::cbrt(mass / 1000.0);  // m, the size of a body of that mass in water
    const Matrix3 q = Eigen::Quaterniond(Eigen::Vector4d(Gaussian<4, 1>(1.0)).normalized()).toRotationMatrix();
    const Vector3 principal(Uniform(0.05, 0.2), Uniform(0.05, 0.2), Uniform(0.05, 0.2));
    p.inertia_cg = mass * length * length * q * principal.asDiagonal() * q.transpose();
    p.inertia_cg = (0.5 * (p.inertia_cg + p.inertia_cg.transpose())).eval();
    p.r_g = Gaussian<3, 1>(0.05 * length);
    p.r_b = p.r_g;  // with W = B: no restoring force or moment at any attitude
    p.weight = mass * 9.81;
    p.buoyancy = p.weight;
    Vector6 scale;
    scale << 1, 1, 1, length, length, length;  // kg for translation, kg m² for rotation
    const Matrix6 a = Gaussian<6, 6>(1.0);
    p.added_mass = scale.asDiagonal() * (0.3 * mass * (a * a.transpose() / 6.0)) * scale.asDiagonal();
    p.added_mass = (0.5 * (p.added_mass + p.added_mass.transpose())).eval();
    const Matrix6 b = Gaussian<6, 6>(1.0);
    const Matrix6 s = 0.2 * mass * (b * b.transpose() / 6.0 + 0.05 * Matrix6::Identity());  // νᵀSν > 0
    const Matrix6 k0 = Gaussian<6, 6>(0.1 * mass);
    p.linear_damping = scale.asDiagonal() * (s + (k0 - k0.transpose())) * scale.asDiagonal();  // S + skew
    for (int i = 0; i < 6; ++i) p.quadratic_damping[i] = Uniform(0.0, 5.0) * mass * scale[i];
    return p;
  }

 private:
  std::mt19937 rng_;
};

}  // namespace

BOOST_AUTO_TEST_SUITE(vehicle_properties)

BOOST_AUTO_TEST_CASE(generated_vehicles_are_valid_and_physical) {
  Generator gen(kSeed);
  for (int n = 0; n < kVehicles; ++n) {
    const double mass = std::pow(10.0, gen.Uniform(0.5, 3.7));  // 3 kg to 5 t
    const VehicleParams p = gen.Vehicle(mass);
    BOOST_TEST_CONTEXT("vehicle " << n << ", mass " << mass) {
      BOOST_REQUIRE_NO_THROW(p.Validate());
      const Vehicle v(p);

      // M symmetric positive definite.
      const Matrix6& m = v.mass_matrix();
      BOOST_TEST((m - m.transpose()).cwiseAbs().maxCoeff() == 0.0);
      const Eigen::SelfAdjointEigenSolver<Matrix6> eig(m, Eigen::EigenvaluesOnly);
      BOOST_TEST(eig.eigenvalues().minCoeff() > 0.0);
      BOOST_TEST((m * v.mass_matrix_inverse() - Matrix6::Identity()).cwiseAbs().maxCoeff() < 1e-9);

      // C(ν) skew-symmetric at random velocities; C(ν)ν does no work: νᵀC(ν)ν = 0.
      for (int k = 0; k < 4; ++k) {
        const Vector6 nu = gen.Gaussian<6, 1>(1.0);
        const Matrix6 c = v.Coriolis(nu);
        const double scale = std::max(c.cwiseAbs().maxCoeff(), 1e-300);
        BOOST_TEST((c + c.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * scale);
        const Vector6 cnu = v.CoriolisTimesVelocity(nu);
        BOOST_TEST(std::fabs(nu.dot(cnu)) <= 1e-12 * scale * nu.squaredNorm());
        BOOST_TEST((cnu - c * nu).cwiseAbs().maxCoeff() <= 1e-12 * scale * nu.cwiseAbs().maxCoeff());
      }

      // Energy: ν̇ = M⁻¹(−C(ν)ν − D(ν)ν), τ = 0, g = 0 (W = B, r_G = r_B): dE/dt = −νᵀD(ν)ν < 0. A test-local RK4
      // with a step well inside the fastest decay (h · ‖M⁻¹D‖ ≪ 1) never lets E grow by more than round-off.
      Vector6 nu = gen.Gaussian<6, 1>(0.5);
      const Vector6 eta = Vector6::Zero();
      const Vector6 zero = Vector6::Zero();
      BOOST_TEST(v.Restoring((Vector6() << 0, 0, 0, 0.4, -0.3, 1.0).finished()).cwiseAbs().maxCoeff() == 0.0);
      const Matrix6 rate = v.mass_matrix_inverse() * v.Damping(nu);
      const double h = 0.02 / std::max(1.0, rate.cwiseAbs().rowwise().sum().maxCoeff());
      double energy = v.KineticEnergy(nu);
      const double e0 = energy;
      bool increased = false;
      for (int step = 0; step < 400; ++step) {
        const Vector6 k1 = v.Acceleration(nu, eta, zero);
        const Vector6 k2 = v.Acceleration(nu + 0.5 * h * k1, eta, zero);
        const Vector6 k3 = v.Acceleration(nu + 0.5 * h * k2, eta, zero);
        const Vector6 k4 = v.Acceleration(nu + h * k3, eta, zero);
        nu += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        const double next = v.KineticEnergy(nu);
        if (next > energy + 1e-14 * e0) increased = true;
        energy = next;
      }
      BOOST_TEST(!increased);
      BOOST_TEST(energy < e0);  // and it does decrease: the damping is strictly dissipative
    }
  }
}

BOOST_AUTO_TEST_CASE(full_linear_damping_enters_f_as_a_matrix) {
  // f(ν, 0) for the paper's vehicle (diagonal M, r_G = 0, W = B) and ν along x: C(ν)ν = 0 (ν₁ ∥ Mν) and g(0) = 0,
  // so f = D_L ν + d_N|ν|ν, the matrix product written out by hand.
  VehicleParams p = VehicleParams::Paper();
  p.linear_damping(1, 0) = 500.0;  // a sway force from surge: D_L + D_Lᵀ stays positive definite
  p.linear_damping(0, 1) = -500.0;
  const Vehicle v(p);
  Vector6 nu = Vector6::Zero();
  nu[0] = 0.7;
  const Vector6 f = v.F(nu, Vector6::Zero());
  BOOST_TEST(f[0] == p.linear_damping(0, 0) * 0.7 + p.quadratic_damping[0] * 0.7 * 0.7);
  BOOST_TEST(std::fabs(f[1] - 500.0 * 0.7) <= 1e-12 * 500.0);  // the off-diagonal entry acts
  BOOST_TEST((v.Damping(nu)(1, 0)) == 500.0);
}

BOOST_AUTO_TEST_CASE(dissipativity_and_perturbation_are_checked) {
  VehicleParams p = VehicleParams::Paper();
  p.linear_damping(0, 1) = 1e5;  // ≫ √(d₀₀ d₁₁): D_L + D_Lᵀ indefinite
  BOOST_CHECK_THROW(p.Validate(), uuvsmc::InputError);
  try {
    p.Validate();
  } catch (const uuvsmc::InputError& e) {
    BOOST_TEST(e.field() == "vehicle.linear_damping");
  }

  const VehicleParams nominal = VehicleParams::Paper();
  uuvsmc::model::VehiclePerturbation r;
  r.mass = 0.05;
  r.added_mass = 0.2;
  r.linear_damping = -0.1;
  r.quadratic_damping = 0.1;
  const VehicleParams plant = r.Apply(nominal);
  BOOST_TEST(plant.mass == 4187.5 * 1.05);
  BOOST_TEST(plant.added_mass(2, 2) == 7471.75 * 1.2);
  BOOST_TEST(plant.linear_damping(3, 3) == 9810.0 * (1.0 - 0.1));
  BOOST_TEST(plant.quadratic_damping[5] == 2085.52 * 1.1);
  BOOST_TEST(plant.weight == nominal.weight);  // the inertial mass only
  r.mass = -1.0;
  BOOST_CHECK_THROW((void)r.Apply(nominal), uuvsmc::InputError);
}

BOOST_AUTO_TEST_SUITE_END()
