// Validation of the observer gain sets (src/observer/gains.cpp).
#include <boost/test/unit_test.hpp>

#include <limits>
#include <string>

#include "uuvsmc/core/status.hpp"
#include "uuvsmc/observer/gains.hpp"

namespace {

using uuvsmc::InputError;
using uuvsmc::observer::EshsmoGains;
using uuvsmc::observer::FftesoGains;

template <class Gains>
std::string FieldOfError(const Gains& gains) {
  try {
    gains.Validate();
  } catch (const InputError& e) {
    return e.field();
  }
  return "(no error)";
}

}  // namespace

BOOST_AUTO_TEST_SUITE(observer_gains)

BOOST_AUTO_TEST_CASE(defaults_are_valid_and_the_papers) {
  const EshsmoGains g;  // [Paper, Sec. 5.2], docs/equations.md §5.2
  BOOST_CHECK_NO_THROW(g.Validate());
  BOOST_TEST(g.l1 == 10.0);
  BOOST_TEST(g.l2 == 1.0);
  BOOST_TEST(g.beta1 == 2.0);
  BOOST_TEST(g.beta2 == 20.0);
  BOOST_TEST(g.beta3 == 10.0);
  const FftesoGains f;  // ESHSMO-matched, docs/baselines.md §4.3
  BOOST_CHECK_NO_THROW(f.Validate());
  BOOST_TEST(f.lambda1 == 10.0);
  BOOST_TEST(f.lambda2 == 1.0);
  BOOST_TEST(f.k1 == 2.0);
  BOOST_TEST(f.k2 == 20.0);
  BOOST_TEST(f.alpha == 0.75);
}

BOOST_AUTO_TEST_CASE(eshsmo_bad_values_name_the_field) {
  EshsmoGains g;
  g.beta2 = -1.0;
  BOOST_TEST(FieldOfError(g) == "observer.beta2");
  g = EshsmoGains{};
  g.l1 = 0.0;
  BOOST_TEST(FieldOfError(g) == "observer.l1");
  g = EshsmoGains{};
  g.l2 = std::numeric_limits<double>::quiet_NaN();
  BOOST_TEST(FieldOfError(g) == "observer.l2");
  g = EshsmoGains{};
  g.beta1 = -2.0;
  BOOST_TEST(FieldOfError(g) == "observer.beta1");
  g = EshsmoGains{};
  g.beta3 = std::numeric_limits<double>::infinity();
  BOOST_TEST(FieldOfError(g) == "observer.beta3");
}

BOOST_AUTO_TEST_CASE(ffteso_bad_values_name_the_field) {
  FftesoGains g;
  g.alpha = 0.5;  // 2α − 1 = 0 would be a sign function
  BOOST_TEST(FieldOfError(g) == "observer.alpha");
  g.alpha = 1.0;
  BOOST_TEST(FieldOfError(g) == "observer.alpha");
  g = FftesoGains{};
  g.lambda1 = -1.0;
  BOOST_TEST(FieldOfError(g) == "observer.lambda1");
  g = FftesoGains{};
  g.lambda2 = 0.0;
  BOOST_TEST(FieldOfError(g) == "observer.lambda2");
  g = FftesoGains{};
  g.k1 = -0.1;
  BOOST_TEST(FieldOfError(g) == "observer.k1");
  g = FftesoGains{};
  g.k2 = 0.0;
  BOOST_TEST(FieldOfError(g) == "observer.k2");
}

BOOST_AUTO_TEST_SUITE_END()
