// The interval re-check (src/verify/interval.hpp): every enclosure contains the exact result, checked with
// error-free transformations (TwoSum, FMA residuals) that give the exact rounding error of each operation; Sylvester
// verdicts on matrices whose definiteness is known by hand; and the verdict comparison truth table.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstdint>
#include <random>

#include "verify/interval.hpp"

namespace {

using uuvsmc::verify::Certificate;
using namespace uuvsmc::verify::detail;

constexpr std::uint32_t kSeed = 20240241;
constexpr int kSamples = 20000;

/// Exact x + y = s + err (Knuth's TwoSum); returns err.
double TwoSumError(double x, double y, double s) {
  const double bp = s - x;
  const double ap = s - bp;
  return (x - ap) + (y - bp);
}

/// The exact value v = r + err lies in [lo, hi] when err's sign is matched by the side of r it falls.
bool Encloses(const Interval& i, double r, double err) {
  if (err > 0.0) return i.upper() > r || (i.upper() == r && err == 0.0);
  if (err < 0.0) return i.lower() < r;
  return i.lower() <= r && r <= i.upper();
}

}  // namespace

BOOST_AUTO_TEST_SUITE(verify_interval)

BOOST_AUTO_TEST_CASE(arithmetic_encloses_the_exact_result) {
  std::mt19937_64 rng(kSeed);
  std::uniform_real_distribution<double> mant(-1.0, 1.0);
  std::uniform_int_distribution<int> expo(-30, 30);
  auto draw = [&] { return std::ldexp(mant(rng), expo(rng)); };
  for (int n = 0; n < kSamples; ++n) {
    const double x = draw(), y = draw();
    const Interval ix = Point(x), iy = Point(y);
    // x + y and x − y: TwoSum gives the exact error.
    const double s = x + y;
    BOOST_TEST_REQUIRE(Encloses(ix + iy, s, TwoSumError(x, y, s)));
    const double d = x - y;
    BOOST_TEST_REQUIRE(Encloses(ix - iy, d, TwoSumError(x, -y, d)));
    // x · y: the exact error is fma(x, y, −p).
    const double p = x * y;
    BOOST_TEST_REQUIRE(Encloses(ix * iy, p, std::fma(x, y, -p)));
    // x / y: the exact quotient is q + (x − q·y)/y, and x − q·y = −fma(q, y, −x) is exact.
    if (y != 0.0) {
      const double q = x / y;
      const double resid = -std::fma(q, y, -x);
      const double err_sign = (resid == 0.0) ? 0.0 : (((resid > 0.0) == (y > 0.0)) ? 1.0 : -1.0);
      BOOST_TEST_REQUIRE(Encloses(ix / iy, q, err_sign));
    }
    // √|x|: the exact root exceeds r iff |x| − r² > 0, and |x| − r² = −fma(r, r, −|x|) is exact.
    const double ax = std::abs(x);
    const double r = std::sqrt(ax);
    BOOST_TEST_REQUIRE(Encloses(boost::numeric::sqrt(Point(ax)), r, -std::fma(r, r, -ax)));
  }
}

BOOST_AUTO_TEST_CASE(a_chain_of_operations_encloses_a_rational_known_exactly) {
  // 1/3 + 1/3 + 1/3 = 1 exactly, but each third is rounded: the enclosure must contain 1 and be a few ulp wide.
  const Interval third = Point(1.0) / Point(3.0);
  const Interval one = third + third + third;
  BOOST_TEST(one.lower() <= 1.0);
  BOOST_TEST(one.upper() >= 1.0);
  BOOST_TEST(one.upper() - one.lower() < 1e-15);
  // (0.1 as a double) × 10 is not exactly 1; the enclosure contains the exact product 10·fl(0.1).
  const Interval tenth = Point(0.1) * Point(10.0);
  BOOST_TEST(Encloses(tenth, 0.1 * 10.0, std::fma(0.1, 10.0, -(0.1 * 10.0))));
}

BOOST_AUTO_TEST_CASE(sylvester_verdicts_on_matrices_known_by_hand) {
  auto m2 = [](double a, double b, double d) {
    return IntervalMatrix<2>{{{Point(a), Point(b)}, {Point(b), Point(d)}}};
  };
  BOOST_TEST((PositiveDefinite(m2(2.0, 1.0, 2.0)) == Tri::kTrue));    // eigenvalues 1, 3
  BOOST_TEST((PositiveDefinite(m2(1.0, 2.0, 1.0)) == Tri::kFalse));   // eigenvalues −1, 3
  BOOST_TEST((PositiveDefinite(m2(-1.0, 0.0, 2.0)) == Tri::kFalse));  // Δ₁ < 0
  // Singular PSD [1 1; 1 1]: Δ₂ = 0 exactly; rounding cannot settle its sign.
  BOOST_TEST((PositiveDefinite(m2(1.0, 1.0, 1.0)) == Tri::kUnknown));
  // 3×3: [2 −1 0; −1 2 −1; 0 −1 2] (minors 2, 3, 4) is PD; with a 1 in the corner it is [2 −1 0; −1 2 −1; 0 −1 1]
  // (minors 2, 3, 1) still PD; [1 2 0; 2 1 0; 0 0 1] (minor −3) is not.
  const IntervalMatrix<3> a{{{Point(2), Point(-1), Point(0)}, {Point(-1), Point(2), Point(-1)}, {Point(0), Point(-1), Point(2)}}};
  BOOST_TEST((PositiveDefinite(a) == Tri::kTrue));
  const std::array<Interval, 3> minors = LeadingMinors(a);
  BOOST_TEST((minors[1].lower() <= 3.0 && minors[1].upper() >= 3.0));
  BOOST_TEST((minors[2].lower() <= 4.0 && minors[2].upper() >= 4.0));
  const IntervalMatrix<3> b{{{Point(1), Point(2), Point(0)}, {Point(2), Point(1), Point(0)}, {Point(0), Point(0), Point(1)}}};
  BOOST_TEST((PositiveDefinite(b) == Tri::kFalse));
}

BOOST_AUTO_TEST_CASE(eigenvalues2_enclose_the_hand_eigenvalues) {
  // [0.1 −0.5; −0.5 5.1] (P of (15), paper gains): 2.6 ∓ √6.5.
  const IntervalMatrix<2> p{{{Point(0.1), Point(-0.5)}, {Point(-0.5), Point(5.1)}}};
  const std::array<Interval, 2> e = Eigenvalues2(p);
  const double lo = 2.6 - std::sqrt(6.5), hi = 2.6 + std::sqrt(6.5);
  BOOST_TEST(std::abs(0.5 * (e[0].lower() + e[0].upper()) - lo) < 1e-14);
  BOOST_TEST(std::abs(0.5 * (e[1].lower() + e[1].upper()) - hi) < 1e-14);
  BOOST_TEST(e[0].upper() - e[0].lower() < 1e-14);
}

BOOST_AUTO_TEST_CASE(verdict_comparison_truth_table) {
  BOOST_TEST((Compare(true, Tri::kTrue) == Certificate::kAgreed));
  BOOST_TEST((Compare(false, Tri::kFalse) == Certificate::kAgreed));
  BOOST_TEST((Compare(true, Tri::kFalse) == Certificate::kDisagree));
  BOOST_TEST((Compare(false, Tri::kTrue) == Certificate::kDisagree));
  BOOST_TEST((Compare(true, Tri::kUnknown) == Certificate::kUndecided));
  BOOST_TEST((Compare(false, Tri::kUnknown) == Certificate::kUndecided));
  BOOST_TEST((Positive(Interval(-1e-300, 1.0)) == Tri::kUnknown));
  BOOST_TEST((Positive(Interval(0.0, 0.0)) == Tri::kFalse));
  BOOST_TEST((WithinTolerance(Interval(-1e-10, 1e-10), 1e-9) == Tri::kTrue));
  BOOST_TEST((WithinTolerance(Interval(2e-9, 3e-9), 1e-9) == Tri::kFalse));
  BOOST_TEST((WithinTolerance(Interval(0.0, 2e-9), 1e-9) == Tri::kUnknown));
  BOOST_TEST((And(Tri::kTrue, Tri::kUnknown) == Tri::kUnknown));
  BOOST_TEST((And(Tri::kFalse, Tri::kUnknown) == Tri::kFalse));
}

BOOST_AUTO_TEST_SUITE_END()
