// Validation of the controller gain sets (src/control/gains.cpp): positive finite diagonals, m > 2, positive
// filter time constant, with InputError naming the offending field.
#include <boost/test/unit_test.hpp>

#include <limits>
#include <string>

#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/core/status.hpp"

namespace {

using uuvsmc::InputError;
using uuvsmc::control::FstsmcGains;
using uuvsmc::control::StismcGains;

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

BOOST_AUTO_TEST_SUITE(control_gains)

BOOST_AUTO_TEST_CASE(defaults_are_the_papers_and_valid) {
  const FstsmcGains g;  // [Paper, Sec. 5.2] as read in docs/equations.md §6.1
  BOOST_CHECK_NO_THROW(g.Validate());
  BOOST_TEST(g.m == 3.0);
  for (int i = 0; i < 6; ++i) {
    BOOST_TEST(g.C[i] == 1.0);
    BOOST_TEST(g.K1[i] == 0.5);
    BOOST_TEST(g.K2[i] == (i < 3 ? 0.01 : 100.0));
    BOOST_TEST(g.K3[i] == 0.001);
    BOOST_TEST(g.K4[i] == 0.001);
  }
  BOOST_TEST((g.vf_dot_mode == uuvsmc::control::VfDotMode::kFiltered));  // docs/equations.md §6.2 item 2
  BOOST_TEST(g.vf_dot_filter_time_constant == 0.05);
  BOOST_CHECK_NO_THROW(StismcGains{}.Validate());
}

BOOST_AUTO_TEST_CASE(fstsmc_bad_values_name_the_field) {
  FstsmcGains g;
  g.m = 2.0;
  BOOST_TEST(FieldOfError(g) == "controller.m");
  g.m = std::numeric_limits<double>::infinity();
  BOOST_TEST(FieldOfError(g) == "controller.m");
  g = FstsmcGains{};
  g.K2[3] = -1.0;
  BOOST_TEST(FieldOfError(g) == "controller.K2[3]");
  g = FstsmcGains{};
  g.K4[0] = 0.0;
  BOOST_TEST(FieldOfError(g) == "controller.K4[0]");
  g = FstsmcGains{};
  g.C[5] = std::numeric_limits<double>::quiet_NaN();
  BOOST_TEST(FieldOfError(g) == "controller.C[5]");
  g = FstsmcGains{};
  g.K1[2] = -0.5;
  BOOST_TEST(FieldOfError(g) == "controller.K1[2]");
  g = FstsmcGains{};
  g.K3[1] = 0.0;
  BOOST_TEST(FieldOfError(g) == "controller.K3[1]");
  g = FstsmcGains{};
  g.vf_dot_filter_time_constant = 0.0;
  BOOST_TEST(FieldOfError(g) == "controller.vf_dot_filter_time_constant");
}

BOOST_AUTO_TEST_CASE(fstsmc_message_has_value_and_allowed_range) {
  FstsmcGains g;
  g.K2[4] = -3.5;
  try {
    g.Validate();
    BOOST_FAIL("no InputError");
  } catch (const InputError& e) {
    BOOST_TEST(e.value() == "-3.5");
    BOOST_TEST(std::string(e.what()).find("controller.K2[4] = -3.5") != std::string::npos);
    BOOST_TEST(e.allowed().find("> 0") != std::string::npos);
  }
}

BOOST_AUTO_TEST_CASE(stismc_bad_values_name_the_field) {
  StismcGains g;
  g.lambda[1] = 0.0;
  BOOST_TEST(FieldOfError(g) == "controller.lambda[1]");
  g = StismcGains{};
  g.k1[0] = -1.0;
  BOOST_TEST(FieldOfError(g) == "controller.k1[0]");
  g = StismcGains{};
  g.k2[5] = std::numeric_limits<double>::infinity();
  BOOST_TEST(FieldOfError(g) == "controller.k2[5]");
  g = StismcGains{};
  g.C[3] = -2.0;
  BOOST_TEST(FieldOfError(g) == "controller.C[3]");
  g = StismcGains{};
  g.vf_dot_filter_time_constant = -1.0;
  BOOST_TEST(FieldOfError(g) == "controller.vf_dot_filter_time_constant");
}

BOOST_AUTO_TEST_SUITE_END()
