// The proof matrices of include/uuvsmc/verify/matrices.hpp against values worked out by hand for the paper's gains
// (docs/equations.md §5.2, §7.3–§7.5), against an independent closed-form eigen solver and 2×2 Lyapunov solution
// written in verify_test_helpers.hpp / below, and the V̇ decomposition (46) against central finite differences of
// V along the flow of (44).
#include <boost/test/unit_test.hpp>

#include <cmath>

#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/verify/matrices.hpp"
#include "verify_test_helpers.hpp"

namespace {

using namespace uuvsmc::verify;
using uuvsmc_verify_test::Det3;
using uuvsmc_verify_test::HandPi;
using uuvsmc_verify_test::HandPi1;
using uuvsmc_verify_test::HandPi2;
using uuvsmc_verify_test::SymmetricEigenvalues3;

// Entries below are sums of a few products of O(1)–O(10⁴) numbers: 1e-14 relative is ~50 ulp.
constexpr double kEntryRelTol = 1e-14;
// docs/equations.md §7.5 prints the eigenvalues of Π₁ to 2–3 significant digits; half a unit in the last digit.
constexpr double kPrintedDigitsTol = 0.5;

bool Close(double a, double b, double rel) { return std::abs(a - b) <= rel * std::max(1.0, std::abs(b)); }

DofGains PaperDof(int dof) { return DofOf(uuvsmc::control::FstsmcGains{}, dof); }

}  // namespace

BOOST_AUTO_TEST_SUITE(verify_matrices)

BOOST_AUTO_TEST_CASE(observer_matrices_of_the_paper_gains_by_hand) {
  const uuvsmc::observer::EshsmoGains g;  // l₁ = 10, l₂ = 1, β = (2, 20, 10)
  const Matrix2 a = AbarChannel(g);
  BOOST_TEST(a(0, 0) == -10.0);
  BOOST_TEST(a(0, 1) == 1.0);
  BOOST_TEST(a(1, 0) == -1.0);
  BOOST_TEST(a(1, 1) == 0.0);
  // (15) with Λ = I: p₁₁ = (1 + 1)/20 = 0.1, p₁₂ = −0.5, p₂₂ = 1/20 + 1/20 + 10/2 = 5.1.
  const Matrix2 p = PChannel(g, LyapunovWeights{});
  BOOST_TEST(Close(p(0, 0), 0.1, kEntryRelTol));
  BOOST_TEST(p(0, 1) == -0.5);
  BOOST_TEST(Close(p(1, 1), 5.1, kEntryRelTol));
  // The 24×24 forms are the channel blocks ⊗ I₁₂ in the ordering [e₁; e₂].
  const Matrix24 pb = PClosedForm(g, LyapunovWeights{});
  const Matrix24 ab = Abar(g);
  for (int i = 0; i < 12; ++i) {
    BOOST_TEST(pb(i, i) == p(0, 0));
    BOOST_TEST(pb(i, 12 + i) == -0.5);
    BOOST_TEST(pb(12 + i, 12 + i) == p(1, 1));
    BOOST_TEST(ab(i, i) == -10.0);
    BOOST_TEST(ab(i, 12 + i) == 1.0);
    BOOST_TEST(ab(12 + i, i) == -1.0);
  }
  BOOST_TEST(pb(0, 13) == 0.0);
  BOOST_TEST(ab(1, 12) == 0.0);
  // (31)–(33): μ₁ = 10, μ₂ = 5; P′₁ = [55 −5; −5 1], P′₂ = [1050 −100; −100 10], M′ = [110 −10] (printed [35 −10]).
  const double mu1 = Mu1(g), mu2 = Mu2(g);
  BOOST_TEST(mu1 == 10.0);
  BOOST_TEST(mu2 == 5.0);
  const Matrix2 p1 = P1Prime(mu1, mu2), p2 = P2Prime(mu1, mu2);
  BOOST_TEST(p1(0, 0) == 55.0);
  BOOST_TEST(p1(0, 1) == -5.0);
  BOOST_TEST(p1(1, 1) == 1.0);
  BOOST_TEST(p2(0, 0) == 1050.0);
  BOOST_TEST(p2(0, 1) == -100.0);
  BOOST_TEST(p2(1, 1) == 10.0);
  BOOST_TEST(MPrimeDerived(mu1, mu2)[0] == 110.0);
  BOOST_TEST(MPrimeDerived(mu1, mu2)[1] == -10.0);
  BOOST_TEST(MPrimePrinted(mu1, mu2)[0] == 35.0);
  BOOST_TEST(MPrimePrinted(mu1, mu2)[1] == -10.0);
}

BOOST_AUTO_TEST_CASE(lyapunov_solver_against_hand_solutions) {
  // Diagonal: A = diag(−1, −2), Q = I ⇒ X = diag(1/2, 1/4).
  Eigen::MatrixXd a(2, 2), q = Eigen::MatrixXd::Identity(2, 2);
  a << -1.0, 0.0, 0.0, -2.0;
  Eigen::MatrixXd x = SolveLyapunov(a, q);
  BOOST_TEST(std::abs(x(0, 0) - 0.5) < 1e-15);
  BOOST_TEST(std::abs(x(1, 1) - 0.25) < 1e-15);
  BOOST_TEST(std::abs(x(0, 1)) < 1e-15);
  // A = [0 1; −2 −3], Q = I. AᵀX + XA = −I with X = [x y; y w]:
  //   (1,1): −4y = −1 → y = 1/4;  (1,2): x − 3y − 2w = 0;  (2,2): 2y − 6w = −1 → w = 1/4;  x = 3/4 + 1/2 = 5/4.
  a << 0.0, 1.0, -2.0, -3.0;
  x = SolveLyapunov(a, q);
  BOOST_TEST(std::abs(x(0, 0) - 1.25) < 1e-14);
  BOOST_TEST(std::abs(x(0, 1) - 0.25) < 1e-14);
  BOOST_TEST(std::abs(x(1, 0) - 0.25) < 1e-14);
  BOOST_TEST(std::abs(x(1, 1) - 0.25) < 1e-14);
  // A singular Sylvester operator (eigenvalues 1 and −1 of A sum to 0) gives NaN, not a wrong X.
  a << 1.0, 0.0, 0.0, -1.0;
  x = SolveLyapunov(a, q);
  BOOST_TEST(std::isnan(x(0, 0)));
}

BOOST_AUTO_TEST_CASE(controller_matrices_against_the_documents) {
  for (int dof = 0; dof < 6; ++dof) {
    const DofGains g = PaperDof(dof);
    const uuvsmc::Matrix3 pi = Pi(g), pi1 = Pi1(g), pi2 = Pi2(g);
    const auto hp = HandPi(g.m, g.k1, g.k2, g.k3, g.k4);
    const auto hp1 = HandPi1(g.m, g.k1, g.k2, g.k3, g.k4);
    const auto hp2 = HandPi2(g.m, g.k1, g.k2, g.k3, g.k4);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        BOOST_TEST(Close(pi(i, j), hp[i][j], kEntryRelTol));
        BOOST_TEST(Close(pi1(i, j), hp1[i][j], kEntryRelTol));
        BOOST_TEST(Close(pi2(i, j), hp2[i][j], kEntryRelTol));
      }
    }
    BOOST_TEST(Zeta(g)[0] == -g.k1);
    BOOST_TEST(Zeta(g)[1] == -g.k2);
    BOOST_TEST(Zeta(g)[2] == 2.0);
  }
  // m = 3, K₁ = ½, K₂ = 0.01, K₃ = 10⁻³ by hand: Π₁₁₁ = ½(3·10⁻³ + 2·¼)/3 = 0.0838333…, Π₁₁₃ = −2·¼/3.
  const uuvsmc::Matrix3 pi1 = Pi1(PaperDof(0));
  BOOST_TEST(Close(pi1(0, 0), 0.5 * (3e-3 + 0.5) / 3.0, kEntryRelTol));
  BOOST_TEST(Close(pi1(0, 2), -0.5 / 3.0, kEntryRelTol));
  BOOST_TEST(Close(pi1(2, 2), 1.0 / 3.0, kEntryRelTol));
}

BOOST_AUTO_TEST_CASE(pi1_eigenvalues_of_the_paper_gains_match_equations_md) {
  // docs/equations.md §7.5: K₂ = 0.01: {0.417, 0.0042, −0.0033}; K₂ = 100: {13334, 0.163, −0.267}.
  const auto lo = SymmetricEigenvalues3(HandPi1(3.0, 0.5, 0.01, 0.001, 0.001));
  BOOST_TEST(std::abs(lo[0] - (-0.0033)) <= kPrintedDigitsTol * 1e-4);
  BOOST_TEST(std::abs(lo[1] - 0.0042) <= kPrintedDigitsTol * 1e-4);
  BOOST_TEST(std::abs(lo[2] - 0.417) <= kPrintedDigitsTol * 1e-3);
  const auto hi = SymmetricEigenvalues3(HandPi1(3.0, 0.5, 100.0, 0.001, 0.001));
  BOOST_TEST(std::abs(hi[0] - (-0.267)) <= kPrintedDigitsTol * 1e-3);
  BOOST_TEST(std::abs(hi[1] - 0.163) <= kPrintedDigitsTol * 1e-3);
  BOOST_TEST(std::abs(hi[2] - 13334.0) <= kPrintedDigitsTol * 1.0);
}

BOOST_AUTO_TEST_CASE(gain_condition_is_det_pi1_over_a_positive_factor) {
  // Hand values (docs/equations.md §7.5): lhs 9·10⁻⁶; rhs K₂²(13.5·10⁻³ + 25/4).
  BOOST_TEST(Close(GainCondition(PaperDof(0)), 9e-6 - 1e-4 * (13.5e-3 + 6.25), 1e-12));
  BOOST_TEST(Close(GainCondition(PaperDof(3)), 9e-6 - 1e4 * (13.5e-3 + 6.25), 1e-12));
  // Printed expression: −(13.5·10⁻³ + 25·¼) + 9·10⁻⁶·K₂².
  BOOST_TEST(Close(PaperInequality(PaperDof(0)), -6.2635 + 9e-10, 1e-14));
  BOOST_TEST(Close(PaperInequality(PaperDof(3)), -6.2635 + 9e-2, 1e-14));
  // det Π₁ (cofactors) = K₁³(m−1)/m³ × condition, over a spread of gains.
  const double samples[][5] = {{3.0, 0.5, 0.01, 0.001, 0.001}, {2.5, 1.2, 0.7, 2.0, 4.5}, {6.0, 0.3, 3.0, 0.2, 80.0}};
  for (const auto& s : samples) {
    const DofGains g{s[0], s[1], s[2], s[3], s[4], 1.0};
    const double det = Det3(HandPi1(s[0], s[1], s[2], s[3], s[4]));
    const double factor = s[1] * s[1] * s[1] * (s[0] - 1.0) / (s[0] * s[0] * s[0]);
    // The condition is a difference of terms of size lhs ≈ rhs; compare relative to their scale.
    const double scale = factor * (s[0] * s[0] * s[3] * s[4] + s[2] * s[2] * (std::pow(s[0], 3) / (s[0] - 1.0) * s[3] +
                                                                           std::pow(2.0 * s[0] - 1.0, 2) * s[1] * s[1]));
    BOOST_TEST(std::abs(det - factor * GainCondition(g)) <= 1e-13 * scale);
  }
  BOOST_TEST(Lemma4Exponent(3.0) == 0.75);
  BOOST_TEST(Lemma4Exponent(2.0) == 0.5);
  BOOST_TEST(Close(Lemma4Exponent(4.0), 5.0 / 6.0, 1e-15));
}

BOOST_AUTO_TEST_CASE(vdot_decomposition_against_finite_differences_along_the_flow) {
  // V̇ = ∇V · f along (44), by a central difference of V in the direction of the vector field f, against
  // −Ω ξᵀΠ₁ξ − ξᵀΠ₂ξ + Γ̇ ζξ. Step h = 1e-6 relative: truncation O(h²) ≈ 1e-12, round-off O(ε/h) ≈ 1e-10.
  constexpr double kFdRelTol = 1e-7;
  const double gains[][5] = {{3.0, 0.5, 0.01, 0.001, 0.001}, {3.0, 1.0, 1.0, 1.0, 10.0}, {4.5, 2.0, 0.3, 0.5, 7.0},
                             {2.5, 0.8, 2.0, 1.5, 0.2}};
  const double states[][3] = {{0.7, -0.2, 0.0}, {-1.3, 0.4, 0.05}, {0.02, 0.1, -0.03}, {-0.004, -0.5, 0.02}, {3.0, 2.0, 0.0}};
  for (const auto& gs : gains) {
    const DofGains g{gs[0], gs[1], gs[2], gs[3], gs[4], 1.0};
    for (const auto& st : states) {
      const double s = st[0], z = st[1], gd = st[2];
      const double ds = -g.k1 * uuvsmc_verify_test::SignedPowRef(s, (g.m - 1.0) / g.m) - g.k2 * s + z;
      const double dz = -g.k3 * uuvsmc_verify_test::SignedPowRef(s, (g.m - 2.0) / g.m) - g.k4 * s + gd;
      const double h = 1e-6 * std::max(std::abs(s), std::abs(z)) / std::max(std::hypot(ds, dz), 1e-300);
      const double fd = (LyapunovV(g, s + h * ds, z + h * dz) - LyapunovV(g, s - h * ds, z - h * dz)) / (2.0 * h);
      const uuvsmc::Vector3 xi = Xi(s, z, g.m);
      const double omega = std::pow(std::abs(s), -1.0 / g.m);
      const double claimed = -omega * xi.dot(Pi1(g) * xi) - xi.dot(Pi2(g) * xi) + gd * Zeta(g).dot(xi);
      const double scale = omega * std::abs(xi.dot(Pi1(g) * xi)) + std::abs(xi.dot(Pi2(g) * xi)) +
                           std::abs(gd * Zeta(g).dot(xi)) + 1e-300;
      BOOST_TEST(std::abs(fd - claimed) <= kFdRelTol * scale, "m=" << g.m << " s=" << s << " z=" << z << ": fd " << fd
                                                                    << " claimed " << claimed);
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
