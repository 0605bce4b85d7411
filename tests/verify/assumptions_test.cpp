// Vehicle-derived bound assumptions (verify/assumptions.hpp): L_k and M_D from the vehicle and the scenario,
// checked against hand computations from the paper's published numbers (docs/verification.md "Options") and the
// restoring stiffness against a finite difference of model::Vehicle::Restoring.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>

#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/verify/assumptions.hpp"

namespace uuvsmc::verify {
namespace {

/// The largest singular value of [0 1; −k, −d] in closed form: σ² = (F² + √(F⁴ − 4 det²))/2, F² = 1 + k² + d²,
/// det = k.
double HandBlockNorm(double k, double d) {
  const double f2 = 1.0 + k * k + d * d;
  return std::sqrt(0.5 * (f2 + std::sqrt(f2 * f2 - 4.0 * k * k)));
}

/// ∂g_i/∂η_i at η = 0 by a central difference of Vehicle::Restoring.
Vector6 FiniteDifferenceStiffness(const model::Vehicle& v) {
  constexpr double kH = 1e-6;
  Vector6 out;
  for (int i = 0; i < 6; ++i) {
    Vector6 plus = Vector6::Zero();
    Vector6 minus = Vector6::Zero();
    plus[i] = kH;
    minus[i] = -kH;
    out[i] = (v.Restoring(plus)[i] - v.Restoring(minus)[i]) / (2.0 * kH);
  }
  return out;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(derived_assumptions)

BOOST_AUTO_TEST_CASE(papers_vehicle_gives_the_documented_lipschitz_constant) {
  const model::Vehicle v(model::VehicleParams::Paper());
  // Roll, by hand from Sec. 5.1: G₄₄ = B·0.493 = 4187.5·9.81·0.493 ≈ 20252, M₄₄ = I_xx + A₄₄ = 2038 + 1664 = 3702,
  // D₄₄ = 9810.
  const double hand = HandBlockNorm(20252.0 / 3702.0, 9810.0 / 3702.0);
  // 20252 is G₄₄ = 20252.13 rounded to the newton: it moves the norm by ≈ 3e-5.
  BOOST_TEST(std::fabs(hand - 6.0946) < 1e-4);
  const double derived = DeriveLipschitz(v);
  BOOST_TEST(std::fabs(derived - 6.0946) < 5e-5);  // the documented default, to its four decimals
  BOOST_TEST(std::fabs(derived - hand) < 1e-4);
  // Exactly the closed form of the roll block with the exact G₄₄.
  BOOST_TEST(derived == HandBlockNorm(4187.5 * 9.81 * 0.493 / 3702.0, 9810.0 / 3702.0),
             boost::test_tools::tolerance(1e-13));
}

BOOST_AUTO_TEST_CASE(restoring_stiffness_is_the_derivative_of_the_restoring_force) {
  model::VehicleParams offset = model::VehicleParams::Paper();
  offset.r_g = Vector3(0.05, -0.02, 0.1);
  offset.r_b = Vector3(-0.03, 0.04, -0.2);
  offset.buoyancy = 1.02 * offset.weight;  // positively buoyant: the force rows would show W − B if they entered
  for (const model::VehicleParams& p : {model::VehicleParams::Paper(), offset}) {
    const model::Vehicle v(p);
    const Vector6 exact = RestoringStiffness(p);
    const Vector6 fd = FiniteDifferenceStiffness(v);
    const double scale = std::max(1.0, exact.cwiseAbs().maxCoeff());
    BOOST_TEST((exact - fd).cwiseAbs().maxCoeff() <= 1e-6 * scale, "exact " << exact.transpose() << ", fd "
                                                                             << fd.transpose());
    BOOST_TEST(exact[3] == p.weight * p.r_g[2] - p.buoyancy * p.r_b[2]);
  }
}

BOOST_AUTO_TEST_CASE(paper_s2_gives_the_documented_xdot2_bound) {
  const model::Vehicle v(model::VehicleParams::Paper());
  const scenario::Scenario& s2 = scenario::FindBuiltinScenario("paper-s2");
  // By hand: |v̇_f,x| = |v̇_f,y| ≤ 0.3·0.05; every τ_D,i = 1000 sin(0.05t + p) sin(0.05t + q), |τ̇_D,i| ≤ 1000·0.05,
  // divided by M_ii = m + A_ii (translations) or I_ii + A_ii (rotations) of Sec. 5.1.
  const double m_ii[6] = {4187.5 + 3261.35, 4187.5 + 4664.31, 4187.5 + 7471.75,
                          2038.0 + 1664.00, 3587.0 + 4118.17, 3587.0 + 3708.41};
  double sum = 2.0 * 0.015 * 0.015;
  for (const double m : m_ii) sum += (50.0 / m) * (50.0 / m);
  const double hand = std::sqrt(sum);
  const double derived = DeriveXdot2Bound(v, s2);
  BOOST_TEST(derived == hand, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(std::fabs(derived - 0.028581) < 5e-7);
  // No current and no disturbance (paper-s1): nothing moves x₂.
  BOOST_TEST(DeriveXdot2Bound(v, scenario::FindBuiltinScenario("paper-s1")) == 0.0);
}

BOOST_AUTO_TEST_CASE(a_coupled_mass_matrix_bounds_the_inverse_elementwise) {
  // The paper's vehicle with a surge–sway added-mass coupling c: M's (x, y) block is [a c; c b], its inverse
  // [b −c; −c a]/(ab − c²), and |(M⁻¹τ̇_D)_i| ≤ Σ_j |(M⁻¹)_ij|·50 (|τ̇_D,j| ≤ 1000·0.05 in paper-s2).
  model::VehicleParams p = model::VehicleParams::Paper();
  constexpr double kC = 2000.0;
  p.added_mass(0, 1) = kC;
  p.added_mass(1, 0) = kC;
  const model::Vehicle v(p);
  const double a = 4187.5 + 3261.35;
  const double b = 4187.5 + 4664.31;
  const double det = a * b - kC * kC;
  const double x = (b + kC) * 50.0 / det;  // |b|/det·50 + |−c|/det·50
  const double y = (kC + a) * 50.0 / det;
  const double m_rest[4] = {4187.5 + 7471.75, 2038.0 + 1664.00, 3587.0 + 4118.17, 3587.0 + 3708.41};
  double sum = 2.0 * 0.015 * 0.015 + x * x + y * y;
  for (const double m : m_rest) sum += (50.0 / m) * (50.0 / m);
  const double hand = std::sqrt(sum);
  const double derived = DeriveXdot2Bound(v, scenario::FindBuiltinScenario("paper-s2"));
  BOOST_TEST(derived == hand, boost::test_tools::tolerance(1e-12));
  // Dividing by M_ii alone would understate the x and y terms (50/a < x): the coupled bound is larger.
  const double diagonal_only = DeriveXdot2Bound(model::Vehicle(model::VehicleParams::Paper()),
                                                scenario::FindBuiltinScenario("paper-s2"));
  BOOST_TEST(derived > diagonal_only);
}

BOOST_AUTO_TEST_CASE(the_papers_diagonal_mass_matrix_keeps_the_division_by_m_ii_bit_for_bit) {
  const model::Vehicle v(model::VehicleParams::Paper());
  const scenario::Scenario& s2 = scenario::FindBuiltinScenario("paper-s2");
  // The formula before coupled mass matrices were handled, term by term in the same order.
  double sum = 0.0;
  for (int i = 0; i < 6; ++i) {
    const double current = std::fabs(s2.current.amplitude[i] * s2.current.frequency[i]);
    const double disturbance = std::fabs(s2.disturbance.amplitude[i] * s2.disturbance.frequency[i]) /
                               v.mass_matrix()(i, i);
    sum += current * current + disturbance * disturbance;
  }
  BOOST_TEST(DeriveXdot2Bound(v, s2) == std::sqrt(sum));
}

BOOST_AUTO_TEST_CASE(derive_assumptions_fills_both_and_says_where_each_constant_came_from) {
  const model::Vehicle v(model::VehicleParams::Paper());
  const DerivedAssumptions d = DeriveAssumptions(v, scenario::FindBuiltinScenario("paper-s2"));
  BOOST_TEST(d.assumptions.lipschitz == DeriveLipschitz(v));
  BOOST_TEST(d.assumptions.xdot2_bound == DeriveXdot2Bound(v, scenario::FindBuiltinScenario("paper-s2")));
  const BoundAssumptions defaults;
  BOOST_TEST(d.assumptions.sgn_integral_bound == defaults.sgn_integral_bound);
  BOOST_TEST(d.assumptions.gamma_dot_bound == defaults.gamma_dot_bound);
  BOOST_TEST_REQUIRE(d.provenance.size() == 7u);
  BOOST_TEST(d.provenance[1].starts_with("lipschitz = 6.0945"));
  BOOST_TEST(d.provenance[2].find("scenario paper-s2") != std::string::npos);
  BOOST_TEST(d.provenance[3].ends_with("default"));
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace uuvsmc::verify
