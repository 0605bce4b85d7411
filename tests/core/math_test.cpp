// sgn and the signed power ⌈x⌋^a of core/math.hpp at 0, at tiny (1e-300, subnormal) and huge (1e300) arguments:
// finite, odd and equal to |x|^a sgn(x) computed here in closed form (exponent arithmetic on powers of ten).
// WrapAngle's in-range shortcut against the remainder form it replaces (bit for bit), and FSTSMC's one-pow pair
// SignedPowsOfM against the two direct powers.
#include <boost/test/unit_test.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "uuvsmc/core/math.hpp"

namespace {

// Relative agreement with the closed forms below. The exponents 1/3 and 2/3 are rounded to double (|Δa| ≤ 2^-54·a),
// which changes x^a by the factor e^(Δa·ln x): at |ln x| ≤ 745 (down to denorm_min) that is ≤ 0.67·5.6e-17·745 ≈
// 2.8e-14, plus a few ulp from std::pow. 1e-13 covers both with margin and still rejects any wrong power.
constexpr double kRelTol = 1e-13;

bool Close(double a, double b) { return std::fabs(a - b) <= kRelTol * std::fabs(b); }

// The smallest signed angle as WrapAngle computed it before the in-range shortcut: remainder, then −π → π.
double WrapByRemainder(double angle) {
  constexpr double kPi = std::numbers::pi;
  double wrapped = std::remainder(angle, 2.0 * kPi);
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(core_math)

BOOST_AUTO_TEST_CASE(sgn_values) {
  BOOST_TEST(uuvsmc::Sgn(0.0) == 0.0);
  BOOST_TEST(uuvsmc::Sgn(-0.0) == 0.0);
  BOOST_TEST(uuvsmc::Sgn(1e-300) == 1.0);
  BOOST_TEST(uuvsmc::Sgn(-1e-300) == -1.0);
  const double denormal = std::numeric_limits<double>::denorm_min();
  BOOST_TEST(uuvsmc::Sgn(denormal) == 1.0);
  BOOST_TEST(uuvsmc::Sgn(-denormal) == -1.0);
  BOOST_TEST(uuvsmc::Sgn(1e300) == 1.0);
  BOOST_TEST(uuvsmc::Sgn(-1e300) == -1.0);
  BOOST_TEST(uuvsmc::Sgn(std::numeric_limits<double>::quiet_NaN()) == 0.0);  // documented: NaN → 0
}

BOOST_AUTO_TEST_CASE(signed_power_at_zero) {
  for (const double a : {1.0 / 3.0, 0.5, 2.0 / 3.0, 0.75, 1.0, 2.0}) {
    BOOST_TEST(uuvsmc::SignedPow(0.0, a) == 0.0);
    BOOST_TEST(uuvsmc::SignedPow(-0.0, a) == 0.0);
  }
  BOOST_TEST(uuvsmc::SignedPow(0.0, 0.0) == 0.0);  // a = 0 is sgn, and sgn(0) = 0
  BOOST_TEST(uuvsmc::SignedPow(-2.5, 0.0) == -1.0);
}

BOOST_AUTO_TEST_CASE(signed_power_tiny_and_huge_are_finite_odd_and_exact) {
  // (1e-300)^(1/3) = 1e-100, (1e-300)^(2/3) = 1e-200, (1e300)^(1/3) = 1e100, (1e300)^(2/3) = 1e200,
  // (1e-300)^(1/2) = 1e-150, (1e300)^(1/2) = 1e150.
  struct Case {
    double x, a, expected;
  };
  const Case cases[] = {{1e-300, 1.0 / 3.0, 1e-100}, {1e-300, 2.0 / 3.0, 1e-200}, {1e300, 1.0 / 3.0, 1e100},
                        {1e300, 2.0 / 3.0, 1e200},   {1e-300, 0.5, 1e-150},       {1e300, 0.5, 1e150},
                        {8.0, 1.0 / 3.0, 2.0},       {0.25, 0.5, 0.5}};
  for (const Case& c : cases) {
    const double plus = uuvsmc::SignedPow(c.x, c.a);
    const double minus = uuvsmc::SignedPow(-c.x, c.a);
    BOOST_TEST(std::isfinite(plus));
    BOOST_TEST(Close(plus, c.expected), c.x << "^" << c.a << " = " << plus << ", expected " << c.expected);
    BOOST_TEST(minus == -plus);  // odd
  }
}

BOOST_AUTO_TEST_CASE(signed_power_subnormal) {
  // denorm_min = 2^-1074 exactly, so ⌈x⌋^(1/2) = 2^-537 and ⌈x⌋^(2/3) = 2^-716, both normal numbers.
  const double x = std::numeric_limits<double>::denorm_min();
  BOOST_TEST(Close(uuvsmc::SignedPow(x, 0.5), std::ldexp(1.0, -537)));
  BOOST_TEST(Close(uuvsmc::SignedPow(x, 2.0 / 3.0), std::ldexp(1.0, -716)));
  BOOST_TEST(uuvsmc::SignedPow(-x, 0.5) == -uuvsmc::SignedPow(x, 0.5));
  BOOST_TEST(uuvsmc::SignedPow(-x, 2.0 / 3.0) > -1e-200);  // tiny, negative, finite
  BOOST_TEST(uuvsmc::SignedPow(-x, 2.0 / 3.0) < 0.0);
}

BOOST_AUTO_TEST_CASE(vector_forms_are_element_wise) {
  uuvsmc::Vector6 v;
  v << -8.0, 0.0, 1e-300, -1e300, 0.125, -0.0;
  const uuvsmc::Vector6 p = uuvsmc::SignedPow<6>(v, 1.0 / 3.0);
  const uuvsmc::Vector6 s = uuvsmc::Sgn<6>(v);
  const double expected_p[6] = {-2.0, 0.0, 1e-100, -1e100, 0.5, 0.0};
  const double expected_s[6] = {-1.0, 0.0, 1.0, -1.0, 1.0, 0.0};
  for (int i = 0; i < 6; ++i) {
    BOOST_TEST((expected_p[i] == 0.0 ? p[i] == 0.0 : Close(p[i], expected_p[i])), "component " << i);
    BOOST_TEST(s[i] == expected_s[i]);
  }
}

BOOST_AUTO_TEST_CASE(pose_error_wraps_angles_only) {
  uuvsmc::Vector6 eta, eta_d;
  eta << 10.0, -3.0, 2.0, 3.0, -3.0, 0.1;
  eta_d << -10.0, 4.0, 2.0, -3.0, 3.0, 0.1 + 4.0 * std::numbers::pi;
  const uuvsmc::Vector6 e = uuvsmc::PoseError(eta, eta_d);
  BOOST_TEST(e[0] == 20.0);  // positions are not wrapped
  BOOST_TEST(e[1] == -7.0);
  BOOST_TEST(e[2] == 0.0);
  BOOST_TEST(std::fabs(e[3] - (6.0 - 2.0 * std::numbers::pi)) <= 1e-12);
  BOOST_TEST(std::fabs(e[4] - (-6.0 + 2.0 * std::numbers::pi)) <= 1e-12);
  BOOST_TEST(std::fabs(e[5]) <= 1e-12);
}

BOOST_AUTO_TEST_CASE(wrap_angle_is_bit_identical_to_the_remainder_form) {
  constexpr double kPi = std::numbers::pi;
  std::vector<double> angles = {0.0,
                                -0.0,
                                1e-300,
                                -1e-300,
                                std::numeric_limits<double>::denorm_min(),
                                0.0458,  // arguments where glibc's remainder is slow (benchmarks/README.md)
                                0.0249,
                                kPi,
                                -kPi,
                                std::nextafter(kPi, 0.0),
                                std::nextafter(kPi, 4.0),
                                std::nextafter(-kPi, 0.0),
                                std::nextafter(-kPi, -4.0),
                                2.0 * kPi,
                                -2.0 * kPi,
                                3.0 * kPi,
                                -3.0 * kPi,
                                1e6,
                                -1e6,
                                1e300};
  for (int i = -4000; i <= 4000; ++i) angles.push_back(i * (4.0 * kPi / 4000.0));  // [−4π, 4π], ±π, ±2π on it
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> inside(-kPi, kPi);
  std::uniform_real_distribution<double> outside(-50.0, 50.0);
  for (int i = 0; i < 20000; ++i) {
    angles.push_back(inside(rng));
    angles.push_back(outside(rng));
    angles.push_back(inside(rng) * 1e-6);  // small tracking errors
  }
  for (const double x : angles) {
    const double wrapped = uuvsmc::WrapAngle(x);
    const double reference = WrapByRemainder(x);
    BOOST_TEST(std::bit_cast<std::uint64_t>(wrapped) == std::bit_cast<std::uint64_t>(reference),
               "x = " << x << ": " << wrapped << " vs " << reference);
    BOOST_TEST((wrapped > -kPi && wrapped <= kPi), "x = " << x);
  }
  BOOST_TEST(uuvsmc::WrapAngle(-kPi) == kPi);  // (−π, π]: −π maps to π
  BOOST_TEST(uuvsmc::WrapAngle(kPi) == kPi);
  BOOST_TEST(std::isnan(uuvsmc::WrapAngle(std::numeric_limits<double>::quiet_NaN())));
}

BOOST_AUTO_TEST_CASE(signed_pows_of_m_match_the_two_direct_powers) {
  // Bound on |ours − direct| / |direct| (ε = 2^-52): ours rounds −1/m (|Δ| ≤ ε/(2m), a factor e^(Δ ln|s|)), pow
  // (< 1 ulp) and one or two products (½ ulp each), and the second power uses q twice; the direct form rounds
  // (m − k)/m (|Δ| ≤ ε/2) and pow (< 1 ulp). Sum for the second power: 4ε + (1/m + ½)|ln|s||ε ≤ (6 + |ln|s||)ε.
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  std::vector<double> values = {1e-12, 1e-8, 1e-3, 0.0458, 0.5, 1.0, 2.0, 7.3, 1e3, 1e4, 1e-300,
                                std::numeric_limits<double>::denorm_min()};
  for (int i = -120; i <= 40; ++i) values.push_back(std::pow(10.0, i / 10.0) * 1.37);  // |s| from 1e-12 to 1e4
  for (const double m : {2.5, 3.0, 5.0}) {
    const double a1 = (m - 1.0) / m;
    const double a2 = (m - 2.0) / m;
    const uuvsmc::SignedPowPair at_zero = uuvsmc::SignedPowsOfM(0.0, -1.0 / m);
    BOOST_TEST(at_zero.first == 0.0);
    BOOST_TEST(at_zero.second == 0.0);
    const uuvsmc::SignedPowPair at_minus_zero = uuvsmc::SignedPowsOfM(-0.0, -1.0 / m);
    BOOST_TEST(at_minus_zero.first == 0.0);
    BOOST_TEST(at_minus_zero.second == 0.0);
    for (const double magnitude : values) {
      const double bound = (6.0 + std::fabs(std::log(magnitude))) * kEps;
      for (const double s : {magnitude, -magnitude}) {
        const uuvsmc::SignedPowPair p = uuvsmc::SignedPowsOfM(s, -1.0 / m);
        const double d1 = uuvsmc::SignedPow(s, a1);
        const double d2 = uuvsmc::SignedPow(s, a2);
        BOOST_TEST(std::isfinite(p.first));
        BOOST_TEST(std::isfinite(p.second));
        BOOST_TEST(std::fabs(p.first - d1) <= bound * std::fabs(d1), "m = " << m << ", s = " << s << ": " << p.first
                                                                             << " vs " << d1);
        BOOST_TEST(std::fabs(p.second - d2) <= bound * std::fabs(d2), "m = " << m << ", s = " << s << ": "
                                                                              << p.second << " vs " << d2);
        BOOST_TEST(std::signbit(p.first) == (s < 0.0));
        BOOST_TEST(std::signbit(p.second) == (s < 0.0));
      }
      const uuvsmc::SignedPowPair plus = uuvsmc::SignedPowsOfM(magnitude, -1.0 / m);
      const uuvsmc::SignedPowPair minus = uuvsmc::SignedPowsOfM(-magnitude, -1.0 / m);
      BOOST_TEST(minus.first == -plus.first);  // odd, exactly
      BOOST_TEST(minus.second == -plus.second);
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
