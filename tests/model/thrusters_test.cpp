// Tests of uuvsmc::model::ThrusterLayout and Allocate: B against the symbolic and numeric forms of docs/equations.md
// §4.2–4.3, B⁺ against an independent pseudo-inverse, hand-computed allocation vectors (§4.4), one allocation
// derived analytically from the symmetry of B, saturation, and constructor validation.
#include <boost/test/unit_test.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>

#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/model/thrusters.hpp"

namespace {

using uuvsmc::Matrix6;
using uuvsmc::Vector3;
using uuvsmc::Vector6;
// The paper's layout at its fixed size (the test's own types, independent of the library's thruster capacity).
using Matrix6x8 = Eigen::Matrix<double, 6, 8>;
using Matrix8x6 = Eigen::Matrix<double, 8, 6>;
using Vector8 = Eigen::Matrix<double, 8, 1>;
using uuvsmc::model::Allocate;
using uuvsmc::model::Allocation;
using uuvsmc::model::Thruster;
using uuvsmc::model::ThrusterLayout;

constexpr double kMaxThrust = 3600.0;
// Entries of B are O(1) sums of two products: a few ulps.
constexpr double kRoundoff = 1e-13;
// docs/equations.md §4.3 prints B to 4 decimals: half a unit of the last digit, plus round-off.
constexpr double kPrintedB = 5e-5 + 1e-12;
// §4.4 prints u to 2 decimals: half a unit of the last digit, plus round-off.
constexpr double kPrintedU = 5e-3 + 1e-9;

template <typename A, typename B>
boost::test_tools::assertion_result Close(const A& a, const B& b, double tol) {
  const double err = (a - b).cwiseAbs().maxCoeff();
  if (err <= tol) return true;
  boost::test_tools::assertion_result r(false);
  r.message() << "max |a - b| = " << err << " > " << tol << "\na =\n" << a << "\nb =\n" << b;
  return r;
}

// docs/equations.md §4.2, the symbolic B written out entry by entry (columns T1…T8).
Matrix6x8 SymbolicB() {
  const double c35 = std::cos(uuvsmc::DegToRad(35.0)), s35 = std::sin(uuvsmc::DegToRad(35.0));
  const double c10 = std::cos(uuvsmc::DegToRad(10.0)), s10 = std::sin(uuvsmc::DegToRad(10.0));
  const double k = 0.678 * c10 - 0.875 * s10;
  const double a = 1.25 * s35 + 0.96 * c35;
  Matrix6x8 b;
  b << c35, c35, -c35, -c35, 0, 0, 0, 0,                                            //
      s35, -s35, s35, -s35, s10, -s10, s10, -s10,                                   //
      0, 0, 0, 0, c10, c10, c10, c10,                                               //
      0.185 * s35, -0.185 * s35, 0.185 * s35, -0.185 * s35, -k, k, -k, k,          //
      -0.185 * c35, -0.185 * c35, 0.185 * c35, 0.185 * c35, -0.925 * c10, -0.925 * c10, 0.925 * c10,
      0.925 * c10,                                                                  //
      a, -a, -a, a, 0.925 * s10, -0.925 * s10, -0.925 * s10, 0.925 * s10;
  return b;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(thrusters)

BOOST_AUTO_TEST_CASE(paper_configuration_matches_equations_md) {
  const ThrusterLayout layout = ThrusterLayout::Paper();
  BOOST_TEST(layout.size() == 8);
  const Matrix6x8 b = layout.configuration();
  BOOST_TEST(Close(b, SymbolicB(), kRoundoff));
  // docs/equations.md §4.3, the numeric table.
  Matrix6x8 printed;
  printed << +0.8192, +0.8192, -0.8192, -0.8192, 0, 0, 0, 0,             //
      +0.5736, -0.5736, +0.5736, -0.5736, +0.1736, -0.1736, +0.1736, -0.1736,  //
      0, 0, 0, 0, +0.9848, +0.9848, +0.9848, +0.9848,                         //
      +0.1061, -0.1061, +0.1061, -0.1061, -0.5158, +0.5158, -0.5158, +0.5158,  //
      -0.1515, -0.1515, +0.1515, +0.1515, -0.9109, -0.9109, +0.9109, +0.9109,  //
      +1.5034, -1.5034, -1.5034, +1.5034, +0.1606, -0.1606, -0.1606, +0.1606;
  BOOST_TEST(Close(b, printed, kPrintedB));
  BOOST_TEST(Close(layout.max_thrust(), Vector8::Constant(kMaxThrust), 0.0));
  BOOST_TEST(Close(layout.min_thrust(), Vector8::Constant(-kMaxThrust), 0.0));
  BOOST_TEST(layout.symmetric_limits());
  for (const Thruster& t : layout.thrusters()) BOOST_TEST(t.weight == 1.0);
  // Why this convention (docs/equations.md §4.1): each horizontal thruster's yaw arm |x sin α − y cos α| is 1.503 m.
  for (int i = 0; i < 4; ++i) BOOST_TEST(std::fabs(b(5, i)) == 1.5034, boost::test_tools::tolerance(1e-4));
  // The mirrored convention (α → −α) would give 0.069 m: shown here with the positions of Table 1.
  const auto& t = layout.thrusters();
  for (std::size_t i = 0; i < 4; ++i) {
    const Vector3 d = t[i].direction;
    const Vector3 mirrored(d.x(), -d.y(), 0.0);
    BOOST_TEST(std::fabs(t[i].position.cross(mirrored).z()) == 0.069, boost::test_tools::tolerance(1e-2));
  }
}

BOOST_AUTO_TEST_CASE(pseudo_inverse_is_right_inverse_of_full_rank_b) {
  const ThrusterLayout layout = ThrusterLayout::Paper();
  const Matrix6x8 b = layout.configuration();
  const Eigen::JacobiSVD<Matrix6x8> svd(b, Eigen::ComputeFullV);
  // Rank 6, with margin: σ_min is O(1) (the smallest is ≈ 1.6, for the roll/pitch/sway combination).
  BOOST_TEST(svd.singularValues()[5] > 0.5);
  BOOST_TEST(Close(b * layout.pseudo_inverse(), Matrix6::Identity(), 1e-12));
  // Against Eigen's complete orthogonal decomposition, an independent algorithm for the Moore–Penrose inverse.
  const Matrix8x6 reference = Eigen::CompleteOrthogonalDecomposition<Matrix6x8>(b).pseudoInverse();
  BOOST_TEST(Close(layout.pseudo_inverse(), reference, 1e-12));
  // Minimum norm: u = B⁺τ is orthogonal to the null space of B (the last two right singular vectors).
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> dist(-2000.0, 2000.0);
  for (int k = 0; k < 20; ++k) {
    Vector6 tau;
    for (int i = 0; i < 6; ++i) tau[i] = dist(rng);
    const Allocation a = Allocate(layout, tau);
    BOOST_TEST(Close(b * a.u_command, tau, 1e-9));
    BOOST_TEST(Close(svd.matrixV().rightCols<2>().transpose() * a.u_command, Eigen::Vector2d::Zero(), 1e-9));
  }
}

BOOST_AUTO_TEST_CASE(hand_computed_allocations) {
  const ThrusterLayout layout = ThrusterLayout::Paper();
  // docs/equations.md §4.4 test vectors (computed independently of this code).
  {
    const Allocation a = Allocate(layout, 1000.0 * Vector6::Unit(0));
    Vector8 expected;
    expected << 305.19, 305.19, -305.19, -305.19, -50.77, -50.77, 50.77, 50.77;
    BOOST_TEST(Close(a.u, expected, kPrintedU));
    BOOST_TEST(a.saturated_mask == 0);
    BOOST_TEST(Close(a.tau_applied, 1000.0 * Vector6::Unit(0), 1e-9));
  }
  {
    const Allocation a = Allocate(layout, 1000.0 * Vector6::Unit(5));
    Vector8 expected;
    expected << 164.42, -164.42, -164.42, 164.42, 17.57, -17.57, -17.57, 17.57;
    BOOST_TEST(Close(a.u, expected, kPrintedU));
    BOOST_TEST(Close(a.tau_applied, 1000.0 * Vector6::Unit(5), 1e-9));
  }
}

BOOST_AUTO_TEST_CASE(yaw_allocation_derived_from_symmetry) {
  // The N row b_N = [A, −A, −A, A, n, −n, −n, n] (A = 1.25 s35 + 0.96 c35, n = 0.925 s10, from Table 1) is
  // orthogonal to the five other rows of the symbolic B (sign patterns cancel pairwise). Hence for τ = τ_N e_N the
  // vector u = τ_N b_N / ‖b_N‖² satisfies B u = τ and lies in the row space of B, so it is THE minimum-norm solution
  // B⁺τ: u_1 = τ_N A / (4(A² + n²)), u_5 = τ_N n / (4(A² + n²)).
  const Matrix6x8 b = SymbolicB();
  for (int row = 0; row < 5; ++row) BOOST_TEST(std::fabs(b.row(row).dot(b.row(5))) <= kRoundoff);
  const double big_a = 1.25 * std::sin(uuvsmc::DegToRad(35.0)) + 0.96 * std::cos(uuvsmc::DegToRad(35.0));
  const double n = 0.925 * std::sin(uuvsmc::DegToRad(10.0));
  constexpr double kTauN = 1000.0;
  const double ua = kTauN * big_a / (4.0 * (big_a * big_a + n * n));
  const double un = kTauN * n / (4.0 * (big_a * big_a + n * n));
  Vector8 expected;
  expected << ua, -ua, -ua, ua, un, -un, -un, un;
  const Allocation a = Allocate(ThrusterLayout::Paper(), kTauN * Vector6::Unit(5));
  BOOST_TEST(Close(a.u_command, expected, 1e-10));
  // Consistent with the §4.4 printed values.
  BOOST_TEST(ua == 164.42, boost::test_tools::tolerance(kPrintedU / 164.42));
}

BOOST_AUTO_TEST_CASE(saturation_clips_and_reports) {
  const ThrusterLayout layout = ThrusterLayout::Paper();
  const Matrix6x8 b = SymbolicB();
  Vector6 tau;
  tau << 1e6, -5e5, 2e5, 1e5, -3e5, 4e5;
  const Allocation a = Allocate(layout, tau);
  BOOST_TEST(a.any_saturated());
  int clipped = 0;
  for (int i = 0; i < 8; ++i) {
    BOOST_TEST_CONTEXT("thruster " << i) {
      BOOST_TEST(std::fabs(a.u[i]) <= kMaxThrust);
      const bool over = std::fabs(a.u_command[i]) > kMaxThrust;
      BOOST_TEST(((a.saturated_mask >> i) & 1U) == (over ? 1U : 0U));
      if (over) {
        ++clipped;
        BOOST_TEST(a.u[i] == std::copysign(kMaxThrust, a.u_command[i]));
      } else {
        BOOST_TEST(a.u[i] == a.u_command[i]);
      }
    }
  }
  BOOST_TEST(clipped > 0);
  // τ_applied = B u with the test's own B.
  BOOST_TEST(Close(a.tau_applied, b * a.u, 1e-9 * 3600.0));
  // Yaw 1e6 N·m: by the e_N allocation (×1000 of 164.42 and 17.57 N) every thruster is clipped, with the signs of
  // b_N; then τ_applied = 3600 B sgn(b_N) = 3600 [0, 0, 0, 0, 0, 4A + 4n] exactly by the same symmetry.
  const Allocation yaw = Allocate(layout, 1e6 * Vector6::Unit(5));
  BOOST_TEST(yaw.saturated_mask == 0xFF);
  Vector8 signs;
  signs << 1, -1, -1, 1, 1, -1, -1, 1;
  BOOST_TEST(Close(yaw.u, kMaxThrust * signs, 0.0));
  const double big_a = 1.25 * std::sin(uuvsmc::DegToRad(35.0)) + 0.96 * std::cos(uuvsmc::DegToRad(35.0));
  const double n = 0.925 * std::sin(uuvsmc::DegToRad(10.0));
  BOOST_TEST(Close(yaw.tau_applied, kMaxThrust * 4.0 * (big_a + n) * Vector6::Unit(5), 1e-9));
  // A command that saturates only some thrusters, just: surge 11 850 N, above the 11 796 N single-DOF limit of
  // §4.4; the horizontal ones get 11850 · 0.30519 = 3616.5 N > 3600 N, the vertical ones 601.6 N.
  const Allocation partial = Allocate(layout, 11850.0 * Vector6::Unit(0));
  BOOST_TEST(partial.saturated_mask == 0x0F);
  for (int i = 0; i < 4; ++i) BOOST_TEST(std::fabs(partial.u[i]) == kMaxThrust);
  for (int i = 0; i < 4; ++i) BOOST_TEST(std::fabs(partial.u_command[i]) == 3616.5, boost::test_tools::tolerance(1e-4));
  BOOST_TEST(Close(partial.tau_applied, b * partial.u, 1e-9 * 3600.0));
  BOOST_TEST(partial.tau_applied[0] < 12000.0);
  // Below the limit nothing is clipped and τ is reproduced.
  const Allocation small = Allocate(layout, 11000.0 * Vector6::Unit(0));
  BOOST_TEST(small.saturated_mask == 0);
  BOOST_TEST(Close(small.tau_applied, 11000.0 * Vector6::Unit(0), 1e-8));
}

BOOST_AUTO_TEST_CASE(constructor_validates) {
  const ThrusterLayout paper = ThrusterLayout::Paper();  // alive while its thrusters() span is read
  const std::vector<Thruster> good(paper.thrusters().begin(), paper.thrusters().end());
  auto expect_field = [&](const std::vector<Thruster>& t, const std::string& field) {
    try {
      const ThrusterLayout layout(t);
      BOOST_ERROR("no InputError for " << field);
    } catch (const uuvsmc::InputError& e) {
      BOOST_TEST(e.field() == field);
      BOOST_TEST(std::string(e.what()).find(field) != std::string::npos);
    }
  };
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  BOOST_CHECK_NO_THROW(ThrusterLayout{good});
  // Count: none, or more than the capacity (17 copies of a valid layout's thrusters).
  expect_field({}, "thrusters");
  std::vector<Thruster> many = good;
  many.insert(many.end(), good.begin(), good.end());
  many.push_back(good[0]);
  BOOST_TEST(many.size() == 17u);
  expect_field(many, "thrusters");
  many.pop_back();
  BOOST_CHECK_NO_THROW(ThrusterLayout{many});  // 16: the capacity itself is accepted
  auto bad = good;
  bad[2].direction = Vector3(1.0, 0.1, 0.0);
  expect_field(bad, "thrusters[2].direction");
  bad = good;
  bad[7].direction = Vector3(0.0, kNaN, 1.0);
  expect_field(bad, "thrusters[7].direction");
  bad = good;
  bad[3].direction = Vector3::Zero();
  expect_field(bad, "thrusters[3].direction");
  bad = good;
  bad[5].position[1] = kNaN;
  expect_field(bad, "thrusters[5].position");
  bad = good;
  bad[0].position[2] = kInf;
  expect_field(bad, "thrusters[0].position");
  // Limits: min >= max (equal, crossed), min > 0, max < 0, non-finite.
  for (const auto& [lo, hi, field] : std::vector<std::tuple<double, double, std::string>>{
           {0.0, 0.0, "thrusters[1].min"},
           {-5.0, -10.0, "thrusters[1].max"},
           {10.0, 20.0, "thrusters[1].min"},
           {kNaN, 100.0, "thrusters[1].min"},
           {-kInf, 100.0, "thrusters[1].min"},
           {-100.0, kNaN, "thrusters[1].max"},
           {-100.0, kInf, "thrusters[1].max"}}) {
    BOOST_TEST_CONTEXT("min " << lo << ", max " << hi) {
      bad = good;
      bad[1].min_thrust = lo;
      bad[1].max_thrust = hi;
      expect_field(bad, field);
    }
  }
  // One-sided thrusters are valid: [0, max] and [min, 0].
  bad = good;
  bad[4].min_thrust = 0.0;
  bad[6].max_thrust = 0.0;
  BOOST_CHECK_NO_THROW(ThrusterLayout{bad});
  BOOST_TEST(!ThrusterLayout{bad}.symmetric_limits());
  for (const double w : {0.0, -1.0, kNaN, kInf}) {
    bad = good;
    bad[6].weight = w;
    expect_field(bad, "thrusters[6].weight");
  }
  // Rank-deficient: four vertical thrusters replaced by copies of the horizontal ones cannot produce heave.
  bad = good;
  for (std::size_t i = 4; i < 8; ++i) bad[i] = good[i - 4];
  expect_field(bad, "thrusters");
  // Rank 1: all at the origin pushing forward: only surge.
  expect_field(std::vector<Thruster>(8), "thrusters");
  try {
    const ThrusterLayout layout(std::vector<Thruster>(8));
  } catch (const uuvsmc::InputError& e) {
    BOOST_TEST(e.allowed() == "cannot actuate sway, heave, roll, pitch, yaw");
    BOOST_TEST(e.value() == "rank 1 of 6");
  }
}

BOOST_AUTO_TEST_SUITE_END()
