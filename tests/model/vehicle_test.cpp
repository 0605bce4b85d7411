// Tests of uuvsmc::model::Vehicle: M, C, D, g, f and the energies, each against an independent computation
// (docs/equations.md §3, a hand sum, Newton–Euler, Kirchhoff's equations, Fossen's component formula, finite
// differences, and a test-local RK4 for the energy balance).
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"

namespace uuvsmc {
// Lets Boost.Test print a StepStatus in a failure message (found by ADL).
inline std::ostream& boost_test_print_type(std::ostream& os, StepStatus s) { return os << ToString(s); }
}  // namespace uuvsmc

namespace {

using uuvsmc::Matrix3;
using uuvsmc::Matrix6;
using uuvsmc::Vector3;
using uuvsmc::Vector6;
using uuvsmc::model::Vehicle;
using uuvsmc::model::VehicleParams;

// Relative tolerance for two evaluations of the same closed form in a different order of operations: each entry
// is a sum of ≲ 20 products of O(1e4) numbers, so round-off is a few hundred ulps of the scale at most.
constexpr double kRoundoffRel = 1e-12;

constexpr unsigned kSeed = 20240241;  // fixed seed (the paper's doi suffix 8020041, spelled loosely)

double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

template <int N>
Eigen::Matrix<double, N, 1> RandomVector(std::mt19937_64& rng, double scale) {
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) v[i] = Uniform(rng, -scale, scale);
  return v;
}

// η with |φ|, |θ| ≤ 60° (well inside the Euler-regular region) and arbitrary ψ.
Vector6 RandomEta(std::mt19937_64& rng) {
  Vector6 eta;
  eta.head<3>() = RandomVector<3>(rng, 10.0);
  eta[3] = Uniform(rng, -1.0, 1.0);
  eta[4] = Uniform(rng, -1.0, 1.0);
  eta[5] = Uniform(rng, -3.0, 3.0);
  return eta;
}

// A general vehicle: r_G ≠ 0, arbitrary r_B, W ≠ B, a full (non-diagonal) symmetric positive definite M_A and
// a rotated inertia tensor. Scales follow the paper's platform.
VehicleParams GeneralParams(std::mt19937_64& rng) {
  VehicleParams p = VehicleParams::Paper();
  p.r_g = Vector3(0.05, -0.03, 0.12);
  p.r_b = Vector3(-0.02, 0.04, -0.45);
  p.weight = p.mass * 9.81;
  p.buoyancy = 1.02 * p.weight;  // slightly positively buoyant
  const Matrix3 q = Eigen::Quaterniond(0.9, 0.2, -0.3, 0.1).normalized().toRotationMatrix();
  p.inertia_cg = q * Vector3(2038.0, 3587.0, 3000.0).asDiagonal() * q.transpose();
  p.inertia_cg = 0.5 * (p.inertia_cg + p.inertia_cg.transpose()).eval();
  Matrix6 a;
  for (int i = 0; i < 6; ++i) a.col(i) = RandomVector<6>(rng, 40.0);
  const Vector6 diagonal(3000.0, 4000.0, 7000.0, 1500.0, 4000.0, 3500.0);
  p.added_mass = a * a.transpose() + Matrix6(diagonal.asDiagonal());
  return p;
}

boost::test_tools::assertion_result MatricesClose(const Matrix6& a, const Matrix6& b, double tol) {
  const double err = (a - b).cwiseAbs().maxCoeff();
  if (err <= tol) return true;
  boost::test_tools::assertion_result r(false);
  r.message() << "max |a - b| = " << err << " > " << tol << "\na =\n" << a << "\nb =\n" << b;
  return r;
}

boost::test_tools::assertion_result VectorsClose(const Vector6& a, const Vector6& b, double tol) {
  const double err = (a - b).cwiseAbs().maxCoeff();
  if (err <= tol) return true;
  boost::test_tools::assertion_result r(false);
  r.message() << "max |a - b| = " << err << " > " << tol << "\na = " << a.transpose() << "\nb = " << b.transpose();
  return r;
}

double MinEigenvalue(const Matrix6& a) {
  return Eigen::SelfAdjointEigenSolver<Matrix6>(a, Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
}

}  // namespace

BOOST_AUTO_TEST_SUITE(vehicle)

BOOST_AUTO_TEST_CASE(paper_mass_matrix_matches_equations_md) {
  const Vehicle vehicle(VehicleParams::Paper());
  // docs/equations.md §3.2 [V]: M = diag(7448.85, 8851.81, 11659.25, 3702.00, 7705.17, 7295.41), the hand sums
  // m + M_A,ii (i ≤ 3) and I_ii + M_A,ii (i ≥ 4) of the Sec. 5.1 numbers.
  Vector6 expected_diag;
  expected_diag << 7448.85, 8851.81, 11659.25, 3702.00, 7705.17, 7295.41;
  const Matrix6 expected = expected_diag.asDiagonal();
  BOOST_TEST(MatricesClose(vehicle.mass_matrix(), expected, kRoundoffRel * 1.2e4));
  BOOST_TEST((vehicle.mass_matrix() == vehicle.mass_matrix().transpose()));
  BOOST_TEST(MinEigenvalue(vehicle.mass_matrix()) > 3700.0);
  BOOST_TEST(MatricesClose(vehicle.mass_matrix_inverse() * vehicle.mass_matrix(), Matrix6::Identity(), 1e-12));
}

BOOST_AUTO_TEST_CASE(rigid_body_mass_matches_kinetic_energy_of_offset_cg) {
  std::mt19937_64 rng(kSeed);
  const VehicleParams p = GeneralParams(rng);
  const Vehicle vehicle(p);
  const Matrix6& m_rb = vehicle.rigid_body_mass();
  BOOST_TEST((m_rb == m_rb.transpose()));
  BOOST_TEST(MinEigenvalue(m_rb) > 0.0);
  BOOST_TEST(MinEigenvalue(vehicle.mass_matrix()) > 0.0);
  BOOST_TEST(vehicle.mass_matrix().llt().info() == Eigen::Success);
  BOOST_TEST(MatricesClose(vehicle.mass_matrix_inverse() * vehicle.mass_matrix(), Matrix6::Identity(), 1e-12));
  for (int k = 0; k < 20; ++k) {
    const Vector6 nu = RandomVector<6>(rng, 2.0);
    const Vector3 v = nu.head<3>();
    const Vector3 w = nu.tail<3>();
    // T = ½ m |v_G|² + ½ ωᵀ I_g ω with v_G = v + ω × r_G (König's theorem): independent of M_RB's block form.
    const Vector3 v_g = v + w.cross(p.r_g);
    const double t_expected = 0.5 * p.mass * v_g.squaredNorm() + 0.5 * w.dot(p.inertia_cg * w);
    const double t_model = 0.5 * nu.dot(m_rb * nu);
    BOOST_TEST(t_model == t_expected, boost::test_tools::tolerance(kRoundoffRel));
  }
}

BOOST_AUTO_TEST_CASE(coriolis_is_skew_symmetric_for_general_mass) {
  std::mt19937_64 rng(kSeed + 1);
  const Vehicle general(GeneralParams(rng));
  const Vehicle paper(VehicleParams::Paper());
  for (const Vehicle* vehicle : {&general, &paper}) {
    for (int k = 0; k < 50; ++k) {
      const Vector6 nu = RandomVector<6>(rng, 2.0);
      const Matrix6 c = vehicle->Coriolis(nu);
      const double scale = vehicle->mass_matrix().cwiseAbs().maxCoeff() * nu.cwiseAbs().maxCoeff();
      BOOST_TEST(MatricesClose(c + c.transpose(), Matrix6::Zero(), kRoundoffRel * scale));
      // νᵀ C(ν) ν = 0: C does no work.
      BOOST_TEST(std::fabs(nu.dot(c * nu)) <= kRoundoffRel * scale * nu.squaredNorm());
      BOOST_TEST(VectorsClose(vehicle->CoriolisTimesVelocity(nu), c * nu, kRoundoffRel * scale * nu.norm()));
    }
  }
}

BOOST_AUTO_TEST_CASE(coriolis_matches_kirchhoff_equations) {
  // Kirchhoff's equations for a body with kinetic energy T(ν) = ½ νᵀ M ν (see Fossen 2011, Ch. 6):
  //   C(ν)ν = [ω × ∂T/∂v; v × ∂T/∂v + ω × ∂T/∂ω].
  // ∂T/∂ν is taken here by central differences of KineticEnergy, which are exact for a quadratic up to round-off,
  // so the test does not use M ν or the m2c block structure.
  constexpr double kStep = 1e-3;
  // Round-off of the difference quotient: ε·T/h ≈ 2e-16·1e5/1e-3 = 2e-8 against |∂T/∂ν| ~ 1e4.
  constexpr double kGradientTolRel = 1e-9;
  std::mt19937_64 rng(kSeed + 2);
  const Vehicle vehicle(GeneralParams(rng));
  for (int k = 0; k < 20; ++k) {
    const Vector6 nu = RandomVector<6>(rng, 2.0);
    Vector6 grad;
    for (int i = 0; i < 6; ++i) {
      Vector6 plus = nu;
      Vector6 minus = nu;
      plus[i] += kStep;
      minus[i] -= kStep;
      grad[i] = (vehicle.KineticEnergy(plus) - vehicle.KineticEnergy(minus)) / (2.0 * kStep);
    }
    const Vector3 v = nu.head<3>();
    const Vector3 w = nu.tail<3>();
    const Vector3 dt_dv = grad.head<3>();
    const Vector3 dt_dw = grad.tail<3>();
    Vector6 expected;
    expected.head<3>() = w.cross(dt_dv);
    expected.tail<3>() = v.cross(dt_dv) + w.cross(dt_dw);
    const double scale = grad.cwiseAbs().maxCoeff() * nu.cwiseAbs().maxCoeff();
    BOOST_TEST(VectorsClose(vehicle.CoriolisTimesVelocity(nu), expected, kGradientTolRel * scale));
  }
}

BOOST_AUTO_TEST_CASE(rigid_body_coriolis_matches_newton_euler) {
  // With M_A = 0, C(ν)ν is the rigid body's Newton–Euler bias about CO (Fossen 2011, Ch. 3):
  //   [m (ω × v + ω × (ω × r_G)); ω × (I_b ω) + m r_G × (ω × v)],  I_b = I_g − m S(r_G)².
  std::mt19937_64 rng(kSeed + 3);
  VehicleParams p = GeneralParams(rng);
  p.added_mass.setZero();
  const Vehicle vehicle(p);
  const Matrix3 s = uuvsmc::Skew(p.r_g);
  const Matrix3 i_b = p.inertia_cg - p.mass * s * s;
  for (int k = 0; k < 20; ++k) {
    const Vector6 nu = RandomVector<6>(rng, 2.0);
    const Vector3 v = nu.head<3>();
    const Vector3 w = nu.tail<3>();
    Vector6 expected;
    expected.head<3>() = p.mass * (w.cross(v) + w.cross(w.cross(p.r_g)));
    expected.tail<3>() = w.cross(i_b * w) + p.mass * p.r_g.cross(w.cross(v));
    BOOST_TEST(VectorsClose(vehicle.CoriolisTimesVelocity(nu), expected, kRoundoffRel * 1e5));
  }
}

BOOST_AUTO_TEST_CASE(damping_is_positive_definite_and_matches_paper) {
  const Vehicle vehicle(VehicleParams::Paper());
  std::mt19937_64 rng(kSeed + 4);
  for (int k = 0; k < 20; ++k) {
    const Vector6 nu = RandomVector<6>(rng, 3.0);
    const Matrix6 d = vehicle.Damping(nu);
    BOOST_TEST(MatricesClose(d, Matrix6(d.diagonal().asDiagonal()), 0.0));
    // Smallest D_L entry is 2462.99 (sway), and D_N only adds.
    BOOST_TEST(MinEigenvalue(d) >= 2462.99 - 1e-9);
    BOOST_TEST(nu.dot(d * nu) > 0.0);
  }
  // Hand values [Paper, Sec. 5.1]: D(ν)ν for ν = (−2, 0, 0, 0, 0, 0.5).
  Vector6 nu;
  nu << -2.0, 0.0, 0.0, 0.0, 0.0, 0.5;
  Vector6 expected;
  expected << (3610.00 + 952.00 * 2.0) * -2.0, 0.0, 0.0, 0.0, 0.0, (5841.54 + 2085.52 * 0.5) * 0.5;
  BOOST_TEST(VectorsClose(vehicle.Damping(nu) * nu, expected, 1e-9));
}

BOOST_AUTO_TEST_CASE(restoring_matches_fossen_component_formula) {
  std::mt19937_64 rng(kSeed + 5);
  const VehicleParams p = GeneralParams(rng);
  const Vehicle vehicle(p);
  const double w = p.weight;
  const double b = p.buoyancy;
  const double xg = p.r_g.x(), yg = p.r_g.y(), zg = p.r_g.z();
  const double xb = p.r_b.x(), yb = p.r_b.y(), zb = p.r_b.z();
  for (int k = 0; k < 30; ++k) {
    const Vector6 eta = RandomEta(rng);
    const double sphi = std::sin(eta[3]), cphi = std::cos(eta[3]);
    const double sth = std::sin(eta[4]), cth = std::cos(eta[4]);
    // [Fossen 2011, Eq. (4.6)] written out component by component.
    Vector6 expected;
    expected << (w - b) * sth,
        -(w - b) * cth * sphi,
        -(w - b) * cth * cphi,
        -(yg * w - yb * b) * cth * cphi + (zg * w - zb * b) * cth * sphi,
        (zg * w - zb * b) * sth + (xg * w - xb * b) * cth * cphi,
        -(xg * w - xb * b) * cth * sphi - (yg * w - yb * b) * sth;
    BOOST_TEST(VectorsClose(vehicle.Restoring(eta), expected, kRoundoffRel * w));
  }
  // The paper's platform, docs/equations.md §3.2: g = [0, 0, 0, 0.493 B cθ sφ, 0.493 B sθ, 0], 0.493 B = 20252.1 N·m.
  const Vehicle paper(VehicleParams::Paper());
  const double arm = 0.493 * 4187.5 * 9.81;
  BOOST_TEST(arm == 20252.1, boost::test_tools::tolerance(1e-5));
  Vector6 eta;
  eta << 1.0, 2.0, 3.0, 0.3, -0.2, 1.1;
  Vector6 expected;
  expected << 0.0, 0.0, 0.0, arm * std::cos(-0.2) * std::sin(0.3), arm * std::sin(-0.2), 0.0;
  BOOST_TEST(VectorsClose(paper.Restoring(eta), expected, 1e-9));
}

BOOST_AUTO_TEST_CASE(potential_energy_is_the_potential_of_restoring_force) {
  // d/dt U(η(t)) along η̇ = J(η)ν must equal g(η)ᵀν for every ν; with ν = e_1 … e_6 this fixes g = Jᵀ∇U.
  // Central difference along η ± h J ν: truncation h²/6 |U'''| ≲ 1e-10/6 · 2e4 ≈ 3e-7 W per unit |ν| (|W r_G −
  // B r_B| ≈ 2e4 N·m); round-off ε |U| / h ≈ 2e-16 · 3e4 / 1e-5 ≈ 7e-7 W. The tolerance 1e-5 W per unit |ν| has
  // a margin of 10 over both and is ~1e-9 of |g| ≈ 2e4, so a wrong sign or factor in any component of g shows.
  constexpr double kStep = 1e-5;
  constexpr double kFdTolAbs = 1e-5;
  std::mt19937_64 rng(kSeed + 6);
  const Vehicle general(GeneralParams(rng));
  const Vehicle paper(VehicleParams::Paper());
  for (const Vehicle* vehicle : {&general, &paper}) {
    for (int k = 0; k < 20; ++k) {
      const Vector6 eta = RandomEta(rng);
      Matrix6 j;
      BOOST_REQUIRE(uuvsmc::model::Jacobian(eta, &j) == uuvsmc::StepStatus::kOk);
      for (int i = 0; i < 7; ++i) {
        const Vector6 nu = i < 6 ? Vector6(Vector6::Unit(i)) : RandomVector<6>(rng, 1.0);
        const Vector6 eta_dot = j * nu;
        const double du_dt = (vehicle->PotentialEnergy(eta + kStep * eta_dot) -
                              vehicle->PotentialEnergy(eta - kStep * eta_dot)) / (2.0 * kStep);
        BOOST_TEST(std::fabs(du_dt - vehicle->Restoring(eta).dot(nu)) <= kFdTolAbs * nu.norm());
      }
    }
  }
  // Hand value for the paper's platform (docs/conventions.md): U = −0.493 B cos φ cos θ.
  Vector6 eta;
  eta << 4.0, -1.0, 7.0, 0.4, 0.25, -2.0;
  BOOST_TEST(paper.PotentialEnergy(eta) == -0.493 * 4187.5 * 9.81 * std::cos(0.4) * std::cos(0.25),
             boost::test_tools::tolerance(kRoundoffRel));
}

BOOST_AUTO_TEST_CASE(f_and_acceleration_compose_the_terms) {
  std::mt19937_64 rng(kSeed + 7);
  const Vehicle vehicle(GeneralParams(rng));
  for (int k = 0; k < 10; ++k) {
    const Vector6 nu = RandomVector<6>(rng, 2.0);
    const Vector6 eta = RandomEta(rng);
    const Vector6 tau = RandomVector<6>(rng, 5000.0);
    // f = C(ν)ν + D(ν)ν + g(η) [Paper, Eq. (9)], from the matrix forms.
    const Vector6 f = vehicle.Coriolis(nu) * nu + vehicle.Damping(nu) * nu + vehicle.Restoring(eta);
    BOOST_TEST(VectorsClose(vehicle.F(nu, eta), f, kRoundoffRel * 1e5));
    // M ν̇ + f = τ [Paper, Eq. (8)].
    const Vector6 nu_dot = vehicle.Acceleration(nu, eta, tau);
    BOOST_TEST(VectorsClose(vehicle.mass_matrix() * nu_dot + f, tau, kRoundoffRel * 1e5));
  }
}

BOOST_AUTO_TEST_CASE(f_from_the_down_axis_in_j_equals_the_trigonometric_path) {
  // FWithDown, RestoringFromDown and AccelerationWithDown take d = R(Θ)ᵀe_z as the third row of R(Θ) (what the
  // control step and the plant read out of J(η)) instead of computing sin and cos of φ and θ themselves. Against
  // F(ν, η), Restoring(η), Acceleration(ν, η, τ): the same products of the same sines and cosines, so equal to the
  // last ulp; allowed here is 4 ulp of each vector's scale, far below any wrong sign or swapped component.
  constexpr double kUlps = 4.0 * std::numeric_limits<double>::epsilon();
  std::mt19937_64 rng(kSeed + 11);
  for (const bool paper : {true, false}) {
    const Vehicle vehicle(paper ? VehicleParams::Paper() : GeneralParams(rng));
    for (int k = 0; k < 200; ++k) {
      const Vector6 nu = RandomVector<6>(rng, 2.0);
      Vector6 eta = RandomEta(rng);
      if (k == 0) eta.tail<3>() << 0.0, 0.0, 0.0;
      if (k == 1) eta.tail<3>() << -3.0, 1.5, 3.1;  // |θ| near 86°, φ beyond ±π/2
      const Vector6 tau = RandomVector<6>(rng, 5000.0);
      Matrix6 j;
      BOOST_REQUIRE(uuvsmc::model::Jacobian(eta, &j) == uuvsmc::StepStatus::kOk);
      const Vector3 down = j.block<1, 3>(2, 0).transpose();
      const Vector3 rotation_row = uuvsmc::model::Rotation(eta.tail<3>()).row(2).transpose();
      BOOST_TEST((down - rotation_row).cwiseAbs().maxCoeff() == 0.0);
      // Rᵀe_z written out [Fossen 2011, Eq. (4.6)]: [−sin θ, cos θ sin φ, cos θ cos φ].
      const Vector3 by_hand(-std::sin(eta[4]), std::cos(eta[4]) * std::sin(eta[3]),
                            std::cos(eta[4]) * std::cos(eta[3]));
      BOOST_TEST((down - by_hand).cwiseAbs().maxCoeff() <= kUlps);
      const Vector6 g = vehicle.Restoring(eta);
      const Vector6 f = vehicle.F(nu, eta);
      const Vector6 a = vehicle.Acceleration(nu, eta, tau);
      const auto scale = [](const Vector6& v) { return std::max(1.0, v.cwiseAbs().maxCoeff()); };
      BOOST_TEST((vehicle.RestoringFromDown(down) - g).cwiseAbs().maxCoeff() <= kUlps * scale(g));
      BOOST_TEST((vehicle.FWithDown(nu, down) - f).cwiseAbs().maxCoeff() <= kUlps * scale(f));
      BOOST_TEST((vehicle.AccelerationWithDown(nu, down, tau) - a).cwiseAbs().maxCoeff() <= kUlps * scale(a));
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------------------------------
// Energy: unforced, no current. E = ½νᵀMν + U(η) obeys dE/dt = νᵀ M ν̇ + gᵀν = −νᵀ(Cν + Dν) = −νᵀD(ν)ν ≤ 0.

namespace {

struct State {
  Vector6 eta;
  Vector6 nu;
  double dissipated;  // ∫ νᵀ D(ν) ν dt, integrated alongside for the energy balance
};

State Derivative(const Vehicle& vehicle, const State& x) {
  Matrix6 j;
  BOOST_REQUIRE(uuvsmc::model::Jacobian(x.eta, &j) == uuvsmc::StepStatus::kOk);
  return {j * x.nu, vehicle.Acceleration(x.nu, x.eta, Vector6::Zero()), x.nu.dot(vehicle.Damping(x.nu) * x.nu)};
}

State Axpy(const State& x, double h, const State& k) {
  return {x.eta + h * k.eta, x.nu + h * k.nu, x.dissipated + h * k.dissipated};
}

// Classical RK4, written here so that the test does not depend on the simulator.
State Rk4Step(const Vehicle& vehicle, const State& x, double h) {
  const State k1 = Derivative(vehicle, x);
  const State k2 = Derivative(vehicle, Axpy(x, 0.5 * h, k1));
  const State k3 = Derivative(vehicle, Axpy(x, 0.5 * h, k2));
  const State k4 = Derivative(vehicle, Axpy(x, h, k3));
  return {x.eta + h / 6.0 * (k1.eta + 2.0 * k2.eta + 2.0 * k3.eta + k4.eta),
          x.nu + h / 6.0 * (k1.nu + 2.0 * k2.nu + 2.0 * k3.nu + k4.nu),
          x.dissipated + h / 6.0 * (k1.dissipated + 2.0 * k2.dissipated + 2.0 * k3.dissipated + k4.dissipated)};
}

double Energy(const Vehicle& vehicle, const State& x) {
  return vehicle.KineticEnergy(x.nu) + vehicle.PotentialEnergy(x.eta);
}

struct EnergyRun {
  double e_initial;
  double e_final;
  double dissipated;
  double worst_step_excess;  // max over steps of E(t_{k+1}) − E(t_k) − allowance_k (≤ 0 when the test passes)
  double max_allowance;
};

// Integrates 30 s with h = 0.01 s. At each step the RK4 local error is estimated by step doubling (one step of h
// against two of h/2; Richardson: err(h) ≈ 16/15 (y_h − y_{h/2})), and the allowance on the energy increase is
// kSafety times the energy of that estimate plus the round-off of evaluating E. The exact flow never increases E,
// so E(t_{k+1}) − E(t_k) ≤ |local energy error| is what a correct model must satisfy; a model that injects power
// P raises E by ≈ P h per step, orders of magnitude above the O(h⁵) allowance.
EnergyRun RunUnforced(const Vehicle& vehicle, const State& x0) {
  constexpr double kStep = 0.01;
  constexpr int kSteps = 3000;
  constexpr double kSafety = 4.0;          // the step-doubling estimate is asymptotic; allow a factor 4 over it
  constexpr double kEnergyRoundoff = 1e-13;  // relative round-off of E = T + U, summed from ~50 flops
  State x = x0;
  EnergyRun run{Energy(vehicle, x0), 0.0, 0.0, -1e300, 0.0};
  double e = run.e_initial;
  for (int k = 0; k < kSteps; ++k) {
    const State full = Rk4Step(vehicle, x, kStep);
    const State half = Rk4Step(vehicle, Rk4Step(vehicle, x, 0.5 * kStep), 0.5 * kStep);
    const double e_next = Energy(vehicle, full);
    const double local_error = 16.0 / 15.0 * std::fabs(e_next - Energy(vehicle, half));
    const double allowance =
        kSafety * local_error +
        kEnergyRoundoff * (vehicle.KineticEnergy(full.nu) + std::fabs(vehicle.PotentialEnergy(full.eta)) +
                           std::fabs(e));
    run.worst_step_excess = std::max(run.worst_step_excess, e_next - e - allowance);
    run.max_allowance = std::max(run.max_allowance, allowance);
    x = full;
    e = e_next;
  }
  run.e_final = e;
  run.dissipated = x.dissipated;
  return run;
}

constexpr double kBalanceTol = 1e-7;

State TiltedMovingState() {
  State x;
  x.eta << 1.0, -2.0, 3.0, uuvsmc::DegToRad(20.0), uuvsmc::DegToRad(-15.0), uuvsmc::DegToRad(30.0);
  x.nu << 1.0, -0.5, 0.3, 0.2, -0.15, 0.1;
  x.dissipated = 0.0;
  return x;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(vehicle_energy)

BOOST_AUTO_TEST_CASE(paper_vehicle_energy_never_increases) {
  const Vehicle vehicle(VehicleParams::Paper());
  const EnergyRun run = RunUnforced(vehicle, TiltedMovingState());
  BOOST_TEST_MESSAGE("paper: E0 = " << run.e_initial << ", E(30 s) = " << run.e_final
                                    << ", max allowance = " << run.max_allowance);
  BOOST_TEST(run.worst_step_excess <= 0.0);
  // Overall decrease towards the upright rest energy U_min = −0.493 B: the slowest linear mode (sway,
  // M_22/D_L,22 = 3.6 s) decays its energy as e^{−2t/3.6}, i.e. by e^{−16} over 30 s; demand a factor 1e-3.
  const double u_min = -0.493 * 4187.5 * 9.81;
  BOOST_TEST(run.e_final < run.e_initial);
  BOOST_TEST(run.e_final - u_min < 1e-3 * (run.e_initial - u_min));
  // Energy balance: E(0) − E(T) = ∫ νᵀDν dt, the integral carried as an extra RK4 state. Both sides carry the
  // RK4 global error O(h⁴) (~1e-9 relative at h = 0.01 s); kBalanceTol leaves a margin of ~30.
  BOOST_TEST(run.e_initial - run.e_final == run.dissipated, boost::test_tools::tolerance(kBalanceTol));
}

BOOST_AUTO_TEST_CASE(general_vehicle_energy_never_increases) {
  std::mt19937_64 rng(kSeed + 8);
  const Vehicle vehicle(GeneralParams(rng));
  const EnergyRun run = RunUnforced(vehicle, TiltedMovingState());
  BOOST_TEST_MESSAGE("general: E0 = " << run.e_initial << ", E(30 s) = " << run.e_final
                                      << ", max allowance = " << run.max_allowance);
  BOOST_TEST(run.worst_step_excess <= 0.0);
  BOOST_TEST(run.e_final < run.e_initial);
  BOOST_TEST(run.e_initial - run.e_final == run.dissipated, boost::test_tools::tolerance(kBalanceTol));
}

BOOST_AUTO_TEST_SUITE_END()
