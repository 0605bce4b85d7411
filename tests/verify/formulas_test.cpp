// The formula templates of include/uuvsmc/verify/formulas.hpp, instantiated as the library does: for double (verify),
// for outward-rounded intervals (the certificate) and for Eigen AutoDiff (tune's Jacobians). At a few gain sets:
// every interval result is a narrow enclosure of the double result (where the formula needs only +, −, ×, ÷, √ and
// |·|: the interval policy has no rigorous power); every AutoDiff value equals the double value bit for bit, and its
// derivatives equal central differences of the double instantiation; and one DOF, one observer channel, the
// observer's bound constants and Lemma 4's constants and time against values worked out by hand.
#include <boost/test/unit_test.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>
#include <vector>

#include "uuvsmc/verify/formulas.hpp"
#include "uuvsmc/verify/formulas_autodiff.hpp"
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

/// The observer's bound constants of (24)–(26) at x = (λ_min(Λ), λ_min(P), λ_max(P), ‖P‖_F, L_k, p₁₂, p₂₂, β₁, β₂,
/// β₃, W, channels, M_D, κ fraction, μ₁, μ₂), chained as verify::ComputeObserverConstants chains them.
struct ObserverBoundOutputs {
  static constexpr std::size_t kInputs = 16;
  template <class S>
  std::vector<S> operator()(const std::array<S, kInputs>& x) const {
    const S b0 = formulas::B0(x[0], x[2], x[4]);
    const S b1_norm = formulas::B1NormBound(x[5], x[6], x[7], x[8], x[9], x[10], x[11]);
    const S c0 = formulas::C0(x[12], x[2], b1_norm, x[1]);
    const S kappa0 = formulas::Kappa(x[13], b0);
    return {b0, formulas::B0AsPrinted(x[0], x[3], x[2], x[4]), b1_norm, c0, kappa0, formulas::EBar(c0, kappa0, x[1]),
            formulas::MPrimePrintedMinusDerived(x[14], x[15])};
  }
};

/// V = ξᵀΠξ of one DOF at x = (m, k₁, k₂, k₃, k₄, ξ₀, ξ₁, ξ₂), ξ given (so that no power is needed).
struct LyapunovOutputs {
  static constexpr std::size_t kInputs = 8;
  template <class S>
  std::vector<S> operator()(const std::array<S, kInputs>& x) const {
    const formulas::ControllerGains<S> g{x[0], x[1], x[2], x[3], x[4]};
    return {formulas::LyapunovV(formulas::Pi(g), std::array<S, 3>{x[5], x[6], x[7]})};
  }
};

/// The constants of (53) and Lemma 4's time at x = (m, λ_min(Π), λ_min(Π₁), λ_min(Π₂), λ_max(Π), Y, ‖ζ‖, κ fraction,
/// k₁, k₂, k₃, k₄, s, z), chained as verify::ComputeControllerConstants and ComputeTimeBounds chain them (powers:
/// AutoDiff and double only).
struct ControllerBoundOutputs {
  static constexpr std::size_t kInputs = 14;
  template <class S>
  std::vector<S> operator()(const std::array<S, kInputs>& x) const {
    const S& m = x[0];
    const S b3 = formulas::B3(x[1], x[2], x[4], m);
    const S c3 = formulas::C3(x[3], x[4]);
    const S a3 = formulas::Lemma4Exponent(m);
    const S kappa31 = formulas::Kappa(x[7], b3), kappa32 = formulas::Kappa(x[7], c3);
    const formulas::ControllerGains<S> g{m, x[8], x[9], x[10], x[11]};
    const std::array<S, 3> xi = formulas::Xi(x[12], x[13], m);
    const S v0 = formulas::LyapunovV(formulas::Pi(g), xi);
    return {b3,
            c3,
            formulas::D3(x[5], x[6], x[1]),
            xi[0],
            formulas::SignedPow(S(-x[12]), a3),
            v0,
            formulas::Lemma4Time(b3, c3, a3, kappa31, kappa32, v0),
            formulas::Lemma4TimePrinted(b3, c3, a3, kappa31, kappa32, v0)};
  }
};

template <class F>
using Inputs = std::array<double, F::kInputs>;

/// Checks the instantiations of F against each other at x: double against AutoDiff always (the derivatives only
/// where `derivatives`), and against intervals if constexpr `kIntervals`.
template <class F, bool kIntervals = true>
void CheckInstantiations(const F& f, const Inputs<F>& x, bool derivatives = true) {
  constexpr std::size_t n = F::kInputs;
  const std::vector<double> d = f(x);

  // Intervals: each enclosure contains the double result and is a few ulp wide.
  if constexpr (kIntervals) {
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

BOOST_AUTO_TEST_CASE(observer_bound_constants_agree_across_double_interval_and_autodiff) {
  // (λ_min(Λ), λ_min(P), λ_max(P), ‖P‖_F, L_k, p₁₂, p₂₂, β₁, β₂, β₃, W, channels, M_D, f, μ₁, μ₂): the spectrum of
  // P and the gains of the paper with Λ = I (P of l = (10, 1): eigenvalues 0.03799…, 10.1248…, ‖P‖_F of the 24×24
  // P = √12 × 10.1262…), with L_k small enough for b₀ > 0 (ē needs it) and not so close to λ_min(Λ)/(2‖P‖) that ē's
  // curvature in L_k spoils the central difference, and two generic sets.
  const Inputs<ObserverBoundOutputs> sets[] = {
      {1.0, 0.037994, 10.124756, 35.078, 0.02, -0.5, 10.1, 2.0, 20.0, 10.0, 1.0, 12.0, 0.028581, 0.5, 10.0, 5.0},
      {1.0, 0.0625, 0.25, 0.5, 0.25, -0.5, 0.25, 2.5, 2.0, 1.0, 1.0, 4.0, 2.0, 0.5, 0.5, 0.25},
      {2.3, 0.41, 1.7, 3.9, 0.3, 0.35, -0.8, 1.3, 0.7, 2.9, 1.6, 7.0, 0.11, 0.3, 1.9, 0.6}};
  for (const auto& x : sets) {
    BOOST_TEST_CONTEXT("lambda_min = " << x[0] << ", p = (" << x[1] << ", " << x[2] << "), L_k = " << x[4]) {
      CheckInstantiations(ObserverBoundOutputs{}, x);
    }
  }
}

BOOST_AUTO_TEST_CASE(lyapunov_v_agrees_across_double_interval_and_autodiff) {
  const Inputs<LyapunovOutputs> sets[] = {{3.0, 0.5, 0.01, 0.001, 0.001, -0.63, -5.25, 0.0},
                                          {2.5, 1.25, 0.75, 2.0, 4.5, 1.7, 2.2, -0.4},
                                          {5.3, 0.27, 3.1, 0.13, 8.2, -0.9, -0.8, 1.1}};
  for (const auto& x : sets) {
    BOOST_TEST_CONTEXT("m = " << x[0] << ", xi = (" << x[5] << ", " << x[6] << ", " << x[7] << ")") {
      CheckInstantiations(LyapunovOutputs{}, x);
    }
  }
}

BOOST_AUTO_TEST_CASE(controller_bound_constants_and_lemma4_time_agree_across_double_and_autodiff) {
  // (m, λ_min(Π), λ_min(Π₁), λ_min(Π₂), λ_max(Π), Y, ‖ζ‖, f, k₁, k₂, k₃, k₄, s, z); s < 0 and s > 0 both reach
  // SignedPow's two branches (the outputs take ⌈s⌋ and ⌈−s⌋). The eigenvalues are O(1): the difference step is
  // 1e-5 absolute below 1, and b₃ and T₃ are far from linear in an eigenvalue of 1e-3.
  const Inputs<ControllerBoundOutputs> sets[] = {
      {3.0, 0.9, 0.11, 1.2, 3.9, 0.05, 2.06, 0.5, 0.5, 0.01, 0.001, 0.001, -5.25, 0.0},
      {2.5, 0.8, 0.35, 0.6, 4.4, 0.2, 2.7, 0.4, 1.25, 0.75, 2.0, 4.5, 1.7, -0.4},
      {5.3, 0.06, 0.021, 0.17, 12.0, 0.09, 3.4, 0.25, 0.27, 3.1, 0.13, 8.2, 0.37, 1.1}};
  for (const auto& x : sets) {
    BOOST_TEST_CONTEXT("m = " << x[0] << ", s = " << x[12]) {
      CheckInstantiations<ControllerBoundOutputs, false>(ControllerBoundOutputs{}, x);
    }
  }
}

BOOST_AUTO_TEST_CASE(observer_bound_constants_by_hand) {
  // λ_min(Λ) = 1, λ_min(P) = 1/16, λ_max(P) = 1/4, ‖P‖_F = ½, L_k = ¼, by hand from (24)–(26):
  //   b₀ = (1 − 2·¼·¼)/¼ = (7/8)·4 = 3.5;  as printed: (1 − 2·½·√¼)/¼ = ½·4 = 2;
  //   p₁₂ = −½, p₂₂ = ¼, β = (5/2, 2, 1), W = 1, 4 channels: b₁ₐ = 2·½·(2 + 1) = 3, b₁ᵦ = 2·½·5/2 + 2·¼·3 = 4,
  //   ‖B̄₁‖ ≤ √(4(9 + 16)) = 10;  M_D = 2: c₀ = (2·2·¼ + 10)/√(1/16) = 11·4 = 44;
  //   κ₀ = ½·3.5 = 1.75, ē = (44/1.75)/¼ = 704/7;  μ = (½, ¼): printed − derived M′₁₁ = (½ + 1/16) − (¼ + ½) = −3/16.
  BOOST_TEST(formulas::B0(1.0, 0.25, 0.25) == 3.5);
  BOOST_TEST(formulas::B0AsPrinted(1.0, 0.5, 0.25, 0.25) == 2.0);
  const double b1 = formulas::B1NormBound(-0.5, 0.25, 2.5, 2.0, 1.0, 1.0, 4.0);
  BOOST_TEST(b1 == 10.0);
  const double c0 = formulas::C0(2.0, 0.25, b1, 0.0625);
  BOOST_TEST(c0 == 44.0);
  const double kappa0 = formulas::Kappa(0.5, 3.5);
  BOOST_TEST(kappa0 == 1.75);
  BOOST_TEST(Close(formulas::EBar(c0, kappa0, 0.0625), 704.0 / 7.0, kHandRelTol));
  BOOST_TEST(formulas::MPrimePrintedMinusDerived(0.5, 0.25) == -0.1875);
}

BOOST_AUTO_TEST_CASE(lemma4_constants_and_time_by_hand) {
  // m = 3 (a₃ = ¾, 1/(2m−2) = ¼), λ_min(Π) = 16, λ_min(Π₁) = 3, λ_min(Π₂) = 2, λ_max(Π) = 4, by hand from (53):
  //   b₃ = 16^¼·3/4 = 2·3/4 = 1.5, c₃ = 2/4 = ½, d₃ = Y‖ζ‖/√16 = ½·3/4 = 0.375 (Y = ½, ‖ζ‖ = 3).
  // Lemma 4 with b = 2, c = 1, a = ¾, κ₁ = 1, κ₂ = ½, V₀ = 16: c − κ₂ = ½, b − κ₁ = 1, V₀^(1−a) = 16^¼ = 2, so
  //   T = ln(1 + ½·2/1)/(½·¼) = 8 ln 2;  as printed: ln 2/(½)^¼ = 2^¼ ln 2.
  // V of Π = [3.5, 0.5, −0.5; 0.5, 3.5, −0.5; −0.5, −0.5, 1] (one_dof_by_hand) at ξ = (8^(2/3) = 4, 8, 0), i.e.
  // s = 8, z = 0: 3.5·16 + 2·0.5·4·8 + 3.5·64 = 56 + 32 + 224 = 312.
  BOOST_TEST(Close(formulas::B3(16.0, 3.0, 4.0, 3.0), 1.5, kHandRelTol));
  BOOST_TEST(formulas::C3(2.0, 4.0) == 0.5);
  BOOST_TEST(formulas::D3(0.5, 3.0, 16.0) == 0.375);
  const double a = formulas::Lemma4Exponent(3.0);
  BOOST_TEST(a == 0.75);
  BOOST_TEST(Close(formulas::Lemma4Time(2.0, 1.0, a, 1.0, 0.5, 16.0), 8.0 * std::log(2.0), kHandRelTol));
  BOOST_TEST(Close(formulas::Lemma4TimePrinted(2.0, 1.0, a, 1.0, 0.5, 16.0), std::pow(2.0, 0.25) * std::log(2.0),
                   kHandRelTol));
  const formulas::ControllerGains<double> g{3.0, 1.0, 1.0, 2.0, 3.0};
  const std::array<double, 3> xi = formulas::Xi(8.0, 0.0, 3.0);
  BOOST_TEST(Close(xi[0], 4.0, kHandRelTol));
  BOOST_TEST(xi[1] == 8.0);
  BOOST_TEST(xi[2] == 0.0);
  BOOST_TEST(Close(formulas::LyapunovV(formulas::Pi(g), xi), 312.0, kHandRelTol));
  BOOST_TEST(Close(formulas::SignedPow(-8.0, 2.0 / 3.0), -4.0, kHandRelTol));
  BOOST_TEST(formulas::SignedPow(0.0, 0.75) == 0.0);
}

BOOST_AUTO_TEST_SUITE_END()
