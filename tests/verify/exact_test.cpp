// Exact rationals and the exact positive-definiteness test (include/uuvsmc/verify/exact.hpp) against values worked
// out by hand: the binary expansion of 0.1, LDLᵀ pivots of small matrices, and the determinant of the 4×4 Hilbert
// matrix (1/6048000, a classical closed form) as the product of the pivots.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "uuvsmc/verify/certify.hpp"
#include "uuvsmc/verify/exact.hpp"
#include "uuvsmc/verify/formulas.hpp"

namespace {

using uuvsmc::verify::exact::DecidePositiveDefinite;
using uuvsmc::verify::exact::FromDouble;
using uuvsmc::verify::exact::Parse;
using uuvsmc::verify::exact::Rational;
using uuvsmc::verify::exact::ScaledMinEigenvalue;
using uuvsmc::verify::exact::ToString;

BOOST_AUTO_TEST_CASE(from_double_is_the_binary_value) {
  // 0.1 = 0x1.999999999999ap-4 = 7205759403792794 / 2^56 = 3602879701896397 / 2^55.
  BOOST_TEST(ToString(FromDouble(0.1)) == "3602879701896397/36028797018963968");
  BOOST_TEST(ToString(FromDouble(-0.5)) == "-1/2");
  BOOST_TEST(ToString(FromDouble(3.0)) == "3");
  BOOST_TEST(ToString(FromDouble(0.0)) == "0");
  // 2^-1074, the smallest subnormal: denominator 2^1074 (324 digits).
  const Rational tiny = FromDouble(std::numeric_limits<double>::denorm_min());
  BOOST_TEST(boost::multiprecision::numerator(tiny) == 1);
  BOOST_TEST(boost::multiprecision::denominator(tiny) == boost::multiprecision::mpz_int(1) << 1074);
  BOOST_TEST(ToString(FromDouble(1e300)).find('/') == std::string::npos);
  for (const double x : {0.1, 1e-9, 123.456, -7.25e-300, 6.0946}) {
    BOOST_TEST(uuvsmc::verify::exact::ToDouble(FromDouble(x)) == x);
  }
}

BOOST_AUTO_TEST_CASE(parse_round_trips_and_rejects) {
  for (const char* text : {"0", "-3", "3602879701896397/36028797018963968", "-1/2"}) {
    const auto q = Parse(text);
    BOOST_REQUIRE(q.has_value());
    BOOST_TEST(ToString(*q) == text);
  }
  BOOST_TEST(ToString(*Parse("6/4")) == "3/2");
  for (const char* bad : {"", "-", "1/0", "1/", "/2", "1.5", "1e3", "--1", "1/-2", " 1", "0x10"}) {
    BOOST_TEST(!Parse(bad).has_value(), bad);
  }
}

BOOST_AUTO_TEST_CASE(ldlt_pivots_by_hand) {
  // [2 1; 1 2]: d₁ = 2, d₂ = 2 − 1/2 = 3/2.
  const auto pd = DecidePositiveDefinite(std::vector<Rational>{2, 1, 1, 2}, 2);
  BOOST_TEST(pd.positive_definite);
  BOOST_TEST(pd.first_non_positive == -1);
  BOOST_REQUIRE(pd.pivots.size() == 2U);
  BOOST_TEST(ToString(pd.pivots[1]) == "3/2");
  // [1 2; 2 1]: d₂ = 1 − 4 = −3.
  const auto indefinite = DecidePositiveDefinite(std::vector<Rational>{1, 2, 2, 1}, 2);
  BOOST_TEST(!indefinite.positive_definite);
  BOOST_TEST(indefinite.first_non_positive == 1);
  BOOST_TEST(ToString(indefinite.pivots[1]) == "-3");
  // Singular [1 1; 1 1] is not positive definite (d₂ = 0 exactly; floating eigenvalues would give ±1e-16).
  const auto singular = DecidePositiveDefinite(std::vector<Rational>{1, 1, 1, 1}, 2);
  BOOST_TEST(!singular.positive_definite);
  BOOST_TEST(singular.pivots[1] == 0);
  // First pivot negative: stops at once.
  const auto negative = DecidePositiveDefinite(std::vector<Rational>{-1, 0, 0, 5}, 2);
  BOOST_TEST(negative.first_non_positive == 0);
  BOOST_TEST(negative.pivots.size() == 1U);
}

BOOST_AUTO_TEST_CASE(hilbert_determinant_is_the_pivot_product) {
  uuvsmc::verify::formulas::SquareArray<Rational, 4> h{};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) h[i][j] = Rational(1, i + j + 1);
  }
  const auto pd = DecidePositiveDefinite(h);
  BOOST_TEST(pd.positive_definite);
  Rational det = 1;
  for (const Rational& d : pd.pivots) det *= d;
  BOOST_TEST(ToString(det) == "1/6048000");
}

BOOST_AUTO_TEST_CASE(near_singular_decided_exactly) {
  // [1 1; 1 1 + δ] with δ = 2^-52: positive definite (d₂ = δ) though floating eigenvalues sit at rounding level;
  // with the off-diagonal 1 + 2^-52 instead it is indefinite (d₂ = −2^-52 − 2^-104 < 0).
  const Rational delta = FromDouble(std::ldexp(1.0, -52));
  const auto pd = DecidePositiveDefinite(std::vector<Rational>{1, 1, 1, 1 + delta}, 2);
  BOOST_TEST(pd.positive_definite);
  BOOST_TEST(pd.pivots[1] == delta);
  const auto indefinite = DecidePositiveDefinite(std::vector<Rational>{1, 1 + delta, 1 + delta, 1}, 2);
  BOOST_TEST(!indefinite.positive_definite);
}

BOOST_AUTO_TEST_CASE(scaled_margin_is_scale_invariant) {
  // A = [4 2; 2 4]: D^-½AD^-½ = [1 ½; ½ 1], λ_min = ½. S A S with S = diag(1e6, 1e-3) keeps it.
  const double base = ScaledMinEigenvalue(std::vector<double>{4, 2, 2, 4}, 2);
  BOOST_TEST(std::abs(base - 0.5) <= 1e-15);
  const double s1 = 1e6;
  const double s2 = 1e-3;
  const double scaled =
      ScaledMinEigenvalue(std::vector<double>{4 * s1 * s1, 2 * s1 * s2, 2 * s1 * s2, 4 * s2 * s2}, 2);
  BOOST_TEST(std::abs(scaled - 0.5) <= 1e-12);
  // A non-positive diagonal: min a_ii / max |a_ii|.
  BOOST_TEST(ScaledMinEigenvalue(std::vector<double>{-1, 0, 0, 4}, 2) == -0.25);
  BOOST_TEST(ScaledMinEigenvalue(std::vector<double>{0, 0, 0, 0}, 2) == 0.0);
}

BOOST_AUTO_TEST_CASE(verdicts_combine_to_the_weakest) {
  using uuvsmc::verify::Combine;
  using uuvsmc::verify::Verdict;
  BOOST_TEST((Combine({Verdict::kProven, Verdict::kProven}) == Verdict::kProven));
  BOOST_TEST((Combine({Verdict::kProven, Verdict::kInconclusive}) == Verdict::kInconclusive));
  BOOST_TEST((Combine({Verdict::kInconclusive, Verdict::kRefuted, Verdict::kProven}) == Verdict::kRefuted));
  BOOST_TEST((Combine({}) == Verdict::kInconclusive));
  BOOST_TEST(uuvsmc::verify::ExitCode(Verdict::kInconclusive) == 3);
}

}  // namespace
