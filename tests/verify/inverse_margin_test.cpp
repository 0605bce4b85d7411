// BisectLimit (verify/inverse_margin.hpp) against predicates with known thresholds.
#include <boost/test/unit_test.hpp>

#include "uuvsmc/verify/inverse_margin.hpp"

BOOST_AUTO_TEST_SUITE(inverse_margin)

BOOST_AUTO_TEST_CASE(finds_the_threshold_within_the_tolerance) {
  using uuvsmc::verify::BisectLimit;
  int calls = 0;
  const auto below = [&](double f) { ++calls; return f <= 3.7; };
  const auto limit = BisectLimit(below, /*largest=*/true);
  BOOST_TEST_REQUIRE(limit.has_value());
  BOOST_TEST(*limit <= 3.7);                 // proven there
  BOOST_TEST(*limit >= 3.7 / (1 + 1e-3));    // and within rel_tol of the threshold
  BOOST_TEST(calls < 30);
  const auto above = [](double f) { return f >= 0.0123; };
  const auto smallest = BisectLimit(above, /*largest=*/false);
  BOOST_TEST_REQUIRE(smallest.has_value());
  BOOST_TEST(*smallest >= 0.0123);
  BOOST_TEST(*smallest <= 0.0123 * (1 + 1e-3));
}

BOOST_AUTO_TEST_CASE(no_limit_and_no_margin) {
  using uuvsmc::verify::BisectLimit;
  bool reached = false;
  BOOST_TEST(!BisectLimit([](double) { return true; }, true, {}, &reached).has_value());
  BOOST_TEST(reached);  // proven over the whole range [1, 1e6]
  BOOST_TEST(!BisectLimit([](double f) { return f < 1.0; }, true, {}, &reached).has_value());
  BOOST_TEST(!reached);  // not proven at the current value: no margin
  // The range end itself: proven up to 1e6 exactly but not beyond is "no limit found".
  BOOST_TEST(!BisectLimit([](double f) { return f <= 1e6; }, true, {}, &reached).has_value());
  BOOST_TEST(reached);
  const auto tight = BisectLimit([](double f) { return f <= 1.5; }, true, {1e6, 1e-6});
  BOOST_TEST(*tight <= 1.5);
  BOOST_TEST(*tight >= 1.5 / (1 + 1e-6));
}

BOOST_AUTO_TEST_SUITE_END()
