// TuneOptions::Validate covers the verify options the tuner hands to verify (VerifyOptions::Validate): a bad
// assumption is an InputError naming it before any solve.
#include <boost/test/unit_test.hpp>

#include <string>

#include "uuvsmc/core/status.hpp"
#include "uuvsmc/tune/tune.hpp"

namespace tune = uuvsmc::tune;

BOOST_AUTO_TEST_SUITE(tune_options)

BOOST_AUTO_TEST_CASE(invalid_verify_options_are_an_input_error_naming_the_field) {
  tune::TuneOptions o;
  BOOST_CHECK_NO_THROW(o.Validate());
  o.verify.assumptions.kappa_fraction = 1.5;
  try {
    o.Validate();
    BOOST_FAIL("no InputError");
  } catch (const uuvsmc::InputError& e) {
    BOOST_TEST(e.field() == "verify.assumptions.kappa_fraction");
    BOOST_TEST(e.value() == "1.5");
  }
  BOOST_CHECK_THROW(tune::Tune(o), uuvsmc::InputError);
}

BOOST_AUTO_TEST_SUITE_END()
