// Gains YAML sections (registry::GainSet): a set with only one section given writes only that section ("no
// observer" for `uuvsmc tune`'s controller-only file), byte for byte, and reads back with the same sections.
#include <boost/test/unit_test.hpp>

#include <string>

#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/gains_yaml.hpp"

BOOST_AUTO_TEST_SUITE(gains_sections)

BOOST_AUTO_TEST_CASE(controller_only_set_writes_no_observer_section) {
  uuvsmc::io::GainsFile g;
  g.controller_type = "pid";
  g.controller_given = true;
  const std::string text = uuvsmc::io::GainsToYaml(g);
  // The PID defaults of control/gains.hpp, written by hand.
  BOOST_TEST(text ==
             "controller:\n  type: pid\n  kp: [1.4, 1.4, 1.4, 6, 6, 6]\n  ki: [0.2, 0.2, 0.2, 2, 2, 2]\n"
             "  kd: [2.2, 2.2, 2.2, 4.5, 4.5, 4.5]\n");
  const uuvsmc::io::GainsFile back = uuvsmc::io::ParseGainsYaml(text);
  BOOST_TEST(back.controller_given);
  BOOST_TEST(!back.observer_given);
  BOOST_TEST(back.controller_type == "pid");
}

BOOST_AUTO_TEST_CASE(observer_only_and_both_sections) {
  uuvsmc::io::GainsFile g;
  g.observer_type = "none";
  g.observer_given = true;
  BOOST_TEST(uuvsmc::io::GainsToYaml(g) == "observer:\n  type: none\n");
  g.observer_type = "ffteso";
  g.ffteso.alpha = 0.6;
  BOOST_TEST(uuvsmc::io::GainsToYaml(g) ==
             "observer:\n  type: ffteso\n  lambda1: 10\n  lambda2: 1\n  k1: 2\n  k2: 20\n  alpha: 0.6\n");
  g.controller_given = true;  // both given: both written
  const uuvsmc::io::GainsFile both = uuvsmc::io::ParseGainsYaml(uuvsmc::io::GainsToYaml(g));
  BOOST_TEST(both.controller_given);
  BOOST_TEST(both.observer_given);
  BOOST_TEST(both.ffteso.alpha == 0.6);
  g.controller_type = "lqr";
  BOOST_CHECK_THROW((void)uuvsmc::io::GainsToYaml(g), uuvsmc::InputError);
}

BOOST_AUTO_TEST_SUITE_END()
