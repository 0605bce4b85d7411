// The formula templates of include/uuvsmc/verify/formulas.hpp, instantiated as the library does: for double (verify),
// for outward-rounded intervals (the certificate) and for Eigen AutoDiff (tune's Jacobians). At a few gain sets:
// every interval result is a narrow enclosure of the double result; every AutoDiff value equals the double value
// bit for bit, and its derivatives equal central differences of the double instantiation; and one DOF and one
// observer channel against values worked out by hand.
#include <boost/test/unit_test.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>
#include <vector>

#include "uuvsmc/verify/formulas.hpp"
#include "verify/interval.hpp"

namespace {

namespace formulas = uuvsmc::verify::formulas;
using uuvsmc::verify::detail::Interval;
using uuvsmc::verify::detail::Point;

// Central differences with step h = 1e-5·max(1, |x|): truncation O(h²) and rounding O(ε/h) are both ≲ 1e-10
// relative where the input's share of the output is not swamped by other terms (see the gain sets below).
constexpr double kStepRel = 1e-5;
constexpr double kDerivativeRelTol = 1e-6;
// An enclosure of a few dozen outward-rounded operations on point inputs is a few dozen ulp wide (of the larger
// of the result and the O(1)–O(100) terms it is the difference of).
constexpr double kWidthRelTol = 1e-13;
constexpr double kWidthScaleFloor = 100.0;
// Hand values with a rounded quotient (8/3, 13/3, …): a few ulp.
constexpr double kHandRelTol = 1e-15;

template <class S, std::size_t N>
void Append(std::vector<S>* out, const formulas::SquareArray<S, N>& a) {
  for (const auto& row : a) {
    for (const S& x : row) out->push_back(x);
  }
}

template <class S, std::size_t N>
void Append(std::vector<S>* out, const std::array<S, N>& a) {
  for (const S& x : a) out->push_back(x);
}

/// Every controller formula of one DOF at x = (m, k₁, k₂, k₃, k₄), flattened.
struct ControllerOutputs {
  static constexpr std::size_t kInputs = 5;
  template <class S>
  std::vector<S> operator()(const std::array<S, kInputs>& x) const {
    const formulas::ControllerGains<S> g{x[0], x[1], x[2], x[3], x[4]};
    std::vector<S> out;
    Append(&out, formulas::Pi(g));
    Append(&out, formulas::Pi1(g));
    Append(&out, formulas::Pi2(g));
    Append(&out, formulas::Zeta(g));
    const formulas::GainConditionSides<S> sides = formulas::GainConditionTerms(g);
    out.push_back(sides.lhs);
    out.push_back(sides.rhs);
    out.push_back(formulas::GainCondition(g));
    out.push_back(formulas::PaperInequality(g));
    out.push_back(formulas::Lemma4Exponent(x[0]));
    return out;
  }
};

/// Every observer formula of one channel at x = (l₁, l₂, λ₁, λ₂, β₁, β₂, β₃), flattened.
struct ObserverOutputs {
  static constexpr std::size_t kInputs = 7;
  template <class S>
  std::vector<S> operator()(const std::array<S, kInputs>& x) const {
    std::vector<S> out;
    Append(&out, formulas::AbarChannel(x[0], x[1]));
    Append(&out, formulas::PChannel(x[0], x[1], x[2], x[3]));
    const S mu1 = formulas::Mu1(x[4], x[5]);
    const S mu2 = formulas::Mu2(x[4], x[6]);
    out.push_back(mu1);
    out.push_back(mu2);
    Append(&out, formulas::APrime(mu1, mu2));
    Append(&out, formulas::P1Prime(mu1, mu2));
    Append(&out, formulas::P2Prime(mu1, mu2));
    Append(&out, formulas::MPrimeDerived(mu1, mu2));
    Append(&out, formulas::MPrimePrinted(mu1, mu2));
    return out;
  }
};

template <class F>
using Inputs = std::array<double, F::kInputs>;

/// Checks the three instantiations of F against each other at x; the derivatives only where `derivatives`.
template <class F>
void CheckInstantiations(const F& f, const Inputs<F>& x, bool derivatives = true) {
  constexpr std::size_t n = F::kInputs;
  const std::vector<double> d = f(x);

  // Intervals: each enclosure contains the double result and is a few ulp wide.
  std::array<Interval, n> xi;
  for (std::size_t i = 0; i < n; ++i) xi[i] = Point(x[i]);
  const std::vector<Interval> iv = f(xi);
  BOOST_TEST_REQUIRE(iv.size() == d.size());
  for (std::size_t k = 0; k < d.size(); ++k) {
    BOOST_TEST_CONTEXT("interval output " << k << " = " << d[k]) {
      BOOST_TEST(iv[k].lower() <= d[k]);
      BOOST_TEST(d[k] <= iv[k].upper());
      BOOST_TEST(iv[k].upper() - iv[k].lower() <= kWidthRelTol * std::max(kWidthScaleFloor, std::abs(d[k])));
    }
  }

  // AutoDiff: values bit-identical to the double code, derivatives equal to central differences of it.
  using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, static_cast<int>(n), 1>>;
  std::array<Ad, n> xa;
  for (std::size_t i = 0; i < n; ++i) xa[i] = Ad(x[i], static_cast<int>(n), static_cast<int>(i));
  const std::vector<Ad> ad = f(xa);
  BOOST_TEST_REQUIRE(ad.size() == d.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double h = kStepRel * std::max(1.0, std::abs(x[i]));
    Inputs<F> xp = x, xm = x;
    xp[i] += h;
    xm[i] -= h;
    const std::vector<double> dp = f(xp), dm = f(xm);
    for (std::size_t k = 0; k < d.size(); ++k) {
      BOOST_TEST_CONTEXT("output " << k << ", input " << i) {
        if (i == 0) BOOST_TEST(ad[k].value() == d[k]);
        if (!derivatives) continue;
        const double fd = (dp[k] - dm[k]) / (xp[i] - xm[i]);
        const double exact = ad[k].derivatives()[static_cast<Eigen::Index>(i)];
        BOOST_TEST(std::abs(exact - fd) <= kDerivativeRelTol * std::max(std::abs(exact), std::abs(fd)));
      }
    }
  }
}

bool Close(double a, double b, double rel) { return std::abs(a - b) <= rel * std::max(1.0, std::abs(b)); }

}  // namespace

BOOST_AUTO_TEST_SUITE(verify_formulas)

BOOST_AUTO_TEST_CASE(controller_formulas_agree_across_double_interval_and_autodiff) {
  // The paper's gains (both K₂ of Table 1), a gain set on the condition's boundary (condition exactly 0), and two
  // generic ones. At the paper's gains with K₂ = 0.01, the K₂ and K₄ terms of the printed inequality are
  // m²K₃K₄K₂² ≈ 1e-9 against a value of −6.26: the rounding error of a central difference, ε·6.26/h ≈ 1e-10 at
  // h = 1e-5, is 1e-3 of their derivatives (≈ 1e-7), so that set checks values and intervals only.
  const Inputs<ControllerOutputs> sets[] = {{3.0, 0.5, 0.01, 0.001, 0.001},
                                            {3.0, 0.5, 100.0, 0.001, 0.001},
                                            {3.0, 0.75, 1.0, 1.5625, 2.5},
                                            {2.5, 1.25, 0.75, 2.0, 4.5},
                                            {5.3, 0.27, 3.1, 0.13, 8.2}};
  bool first = true;
  for (const auto& x : sets) {
    BOOST_TEST_CONTEXT("m = " << x[0] << ", k = (" << x[1] << ", " << x[2] << ", " << x[3] << ", " << x[4] << ")") {
      CheckInstantiations(ControllerOutputs{}, x, !first);
    }
    first = false;
  }
}

BOOST_AUTO_TEST_CASE(observer_formulas_agree_across_double_interval_and_autodiff) {
  const Inputs<ObserverOutputs> sets[] = {{10.0, 1.0, 1.0, 1.0, 2.0, 20.0, 10.0},  // the paper's gains, Λ = I
                                          {3.5, 0.25, 2.0, 0.5, 0.5, 3.0, 7.25},
                                          {0.7, 1.3, 0.9, 1.7, 1.1, 2.3, 0.3}};
  for (const auto& x : sets) {
    BOOST_TEST_CONTEXT("l = (" << x[0] << ", " << x[1] << "), beta = (" << x[4] << ", " << x[5] << ", " << x[6]
                               << ")") {
      CheckInstantiations(ObserverOutputs{}, x);
    }
  }
}

BOOST_AUTO_TEST_CASE(one_dof_by_hand) {
  // m = 3, k₁ = 1, k₂ = 1, k₃ = 2, k₄ = 3, by hand from (45), (46) and the boxed condition of docs/equations.md §7.4:
  //   Π  = ½[2·3/2·2 + 1, 1, −1; 1, 2·3 + 1, −1; −1, −1, 2] = [3.5, 0.5, −0.5; 0.5, 3.5, −0.5; −0.5, −0.5, 1]
  //   Π₁ = ⅓[1·(3·2 + 2·1), 0, −2; 0, 1·(8·1 + 3·3), −5·1·1; −2, −5, 2·1] = [8/3, 0, −2/3; 0, 17/3, −5/3; …, 2/3]
  //   Π₂ = [1·(2 + 7/3), 0, 0; 0, 1·(1 + 3), −1; 0, −1, 1] = [13/3, 0, 0; 0, 4, −1; 0, −1, 1]
  //   condition: m²k₃k₄ = 9·2·3 = 54, k₂²[m³k₃/(m−1) + (2m−1)²k₁²] = 27·2/2 + 25 = 52, so 54 − 52 = 2; and indeed
  //   det Π₁ = (1/27)[8(2·17 − 25) − 2(2·17)] = 4/27 = k₁³(m−1)/m³ · 2.
  //   printed: −[27·2/2 + (36 − 12 + 1)·1] + 9·2·3·1 = 2 (k₂ = 1, so the misplaced k₂² does not show);
  //   a₃ = (6 − 3)/(6 − 2) = 3/4.
  const formulas::ControllerGains<double> g{3.0, 1.0, 1.0, 2.0, 3.0};
  const formulas::Array3<double> pi = formulas::Pi(g), pi1 = formulas::Pi1(g), pi2 = formulas::Pi2(g);
  const double pi_hand[3][3] = {{3.5, 0.5, -0.5}, {0.5, 3.5, -0.5}, {-0.5, -0.5, 1.0}};
  const double pi1_hand[3][3] = {{8.0 / 3, 0.0, -2.0 / 3}, {0.0, 17.0 / 3, -5.0 / 3}, {-2.0 / 3, -5.0 / 3, 2.0 / 3}};
  const double pi2_hand[3][3] = {{13.0 / 3, 0.0, 0.0}, {0.0, 4.0, -1.0}, {0.0, -1.0, 1.0}};
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = 0; j < 3; ++j) {
      BOOST_TEST_CONTEXT("(" << i << "," << j << ")") {
        BOOST_TEST(Close(pi[i][j], pi_hand[i][j], kHandRelTol));
        BOOST_TEST(Close(pi1[i][j], pi1_hand[i][j], kHandRelTol));
        BOOST_TEST(Close(pi2[i][j], pi2_hand[i][j], kHandRelTol));
      }
    }
  }
  const formulas::GainConditionSides<double> sides = formulas::GainConditionTerms(g);
  BOOST_TEST(sides.lhs == 54.0);
  BOOST_TEST(sides.rhs == 52.0);
  BOOST_TEST(formulas::GainCondition(g) == 2.0);
  BOOST_TEST(formulas::PaperInequality(g) == 2.0);
  BOOST_TEST(formulas::Lemma4Exponent(3.0) == 0.75);
  const std::array<double, 3> zeta = formulas::Zeta(g);
  BOOST_TEST(zeta[0] == -1.0);
  BOOST_TEST(zeta[1] == -1.0);
  BOOST_TEST(zeta[2] == 2.0);
}

BOOST_AUTO_TEST_CASE(one_observer_channel_by_hand) {
  // l₁ = 2, l₂ = 4, Λ = I, by hand from (15): p₁₁ = (1 + 4)/4 = 1.25, p₁₂ = −½, p₂₂ = 1/16 + 1/4 + 2/8 = 0.5625;
  // check: Ā = [−2 1; −4 0], ĀᵀP = [−2.5 + 2, 1 − 2.25; 1.25, −0.5] = [−0.5 −1.25; 1.25 −0.5], and
  // ĀᵀP + PĀ = ĀᵀP + (ĀᵀP)ᵀ = −I. β = (4, 2, 1): μ₁ = ½, μ₂ = ¼, P′₁ = [1/8 + 1/4, −1/4; −1/4, 1],
  // P′₂ = [1/8 + 1/8, −1/4; −1/4, 1/2], M′ = [1/4 + 1/2, −1/2], printed M′ = [1/2 + 1/16, −1/2].
  const formulas::Array2<double> a = formulas::AbarChannel(2.0, 4.0);
  const formulas::Array2<double> p = formulas::PChannel(2.0, 4.0, 1.0, 1.0);
  BOOST_TEST(a[0][0] == -2.0);
  BOOST_TEST(a[0][1] == 1.0);
  BOOST_TEST(a[1][0] == -4.0);
  BOOST_TEST(a[1][1] == 0.0);
  BOOST_TEST(p[0][0] == 1.25);
  BOOST_TEST(p[0][1] == -0.5);
  BOOST_TEST(p[1][0] == -0.5);
  BOOST_TEST(p[1][1] == 0.5625);
  for (std::size_t i = 0; i < 2; ++i) {
    for (std::size_t j = 0; j < 2; ++j) {
      double r = 0.0;
      for (std::size_t k = 0; k < 2; ++k) r += a[k][i] * p[k][j] + p[i][k] * a[k][j];
      BOOST_TEST(r == (i == j ? -1.0 : 0.0));  // dyadic: exact
    }
  }
  const double mu1 = formulas::Mu1(4.0, 2.0), mu2 = formulas::Mu2(4.0, 1.0);
  BOOST_TEST(mu1 == 0.5);
  BOOST_TEST(mu2 == 0.25);
  const formulas::Array2<double> p1 = formulas::P1Prime(mu1, mu2), p2 = formulas::P2Prime(mu1, mu2);
  BOOST_TEST(p1[0][0] == 0.375);
  BOOST_TEST(p1[0][1] == -0.25);
  BOOST_TEST(p1[1][1] == 1.0);
  BOOST_TEST(p2[0][0] == 0.25);
  BOOST_TEST(p2[0][1] == -0.25);
  BOOST_TEST(p2[1][1] == 0.5);
  BOOST_TEST(formulas::MPrimeDerived(mu1, mu2)[0] == 0.75);
  BOOST_TEST(formulas::MPrimeDerived(mu1, mu2)[1] == -0.5);
  BOOST_TEST(formulas::MPrimePrinted(mu1, mu2)[0] == 0.5625);
  BOOST_TEST(formulas::MPrimePrinted(mu1, mu2)[1] == -0.5);
}

BOOST_AUTO_TEST_SUITE_END()
