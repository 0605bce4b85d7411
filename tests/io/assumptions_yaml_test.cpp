// Certify mode's assumptions as input (io/assumptions_yaml.hpp): every key read with its shape, the scalar-for-all
// form, the `assumptions:` section of a gains and a scenario file, precedence with provenance, and each bad input
// naming its key.
#include <boost/test/unit_test.hpp>

#include <array>
#include <string>

#include "run_cli.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/assumptions_yaml.hpp"
#include "uuvsmc/io/gains_yaml.hpp"
#include "uuvsmc/io/scenario_yaml.hpp"

namespace {

using uuvsmc::InputError;
using uuvsmc::io::AssumptionsInput;
using uuvsmc::io::ParseAssumptionsYaml;

/// The message of the InputError that parsing `text` throws (fails the test if none is thrown).
std::string ErrorOf(const std::string& text) {
  try {
    (void)ParseAssumptionsYaml(text, "--assume");
  } catch (const InputError& e) {
    return e.what();
  }
  BOOST_FAIL("no InputError for: " << text);
  return "";
}

}  // namespace

BOOST_AUTO_TEST_SUITE(assumptions_yaml)

BOOST_AUTO_TEST_CASE(every_key_with_its_shape) {
  const AssumptionsInput in = ParseAssumptionsYaml(
      "xdot2_bound: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]\n"
      "e2_initial: 0.25\n"
      "angular_rate_bound: 0\n"
      "lipschitz: 6.5\n"
      "lambda: [2, 0.5]\n"
      "sgn_integral_bound: 3\n"
      "gamma_dot_bound: [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]\n"
      "s0_bound: 1.5\n"
      "z0_bound: [0, 0, 0, 0, 0, 1e-3]\n"
      "kappa_fraction: 0.25\n",
      "--assume");
  BOOST_TEST_REQUIRE(in.xdot2_bound.has_value());
  BOOST_TEST((*in.xdot2_bound)[0] == 1.0);
  BOOST_TEST((*in.xdot2_bound)[11] == 12.0);
  BOOST_TEST_REQUIRE(in.e2_initial.has_value());
  for (const double x : *in.e2_initial) BOOST_TEST(x == 0.25);  // one number for all 12 channels
  BOOST_TEST(*in.angular_rate_bound == 0.0);
  BOOST_TEST(*in.lipschitz == 6.5);
  BOOST_TEST((*in.lambda)[0] == 2.0);
  BOOST_TEST((*in.lambda)[1] == 0.5);
  BOOST_TEST(*in.sgn_integral_bound == 3.0);
  BOOST_TEST((*in.gamma_dot_bound)[5] == 0.6);
  BOOST_TEST((*in.s0_bound)[3] == 1.5);
  BOOST_TEST((*in.z0_bound)[5] == 1e-3);
  BOOST_TEST(*in.kappa_fraction == 0.25);
  // A key left out stays unset (the next source down keeps it).
  const AssumptionsInput one = ParseAssumptionsYaml("lipschitz: 2\n", "--assume");
  BOOST_TEST(!one.xdot2_bound.has_value());
  BOOST_TEST(!one.gamma_dot_bound.has_value());
}

BOOST_AUTO_TEST_CASE(bad_input_names_the_key) {
  BOOST_TEST(ErrorOf("lipshitz: 2\n").rfind("lipshitz = (unknown key): one of ", 0) == 0);
  BOOST_TEST(ErrorOf("lipschitz: 0\n") == "lipschitz = 0: a finite number > 0");
  BOOST_TEST(ErrorOf("lipschitz: -1\n") == "lipschitz = -1: a finite number > 0");
  BOOST_TEST(ErrorOf("lipschitz: .nan\n") == "lipschitz = .nan: a finite number");
  BOOST_TEST(ErrorOf("lipschitz: abc\n") == "lipschitz = abc: a number");
  BOOST_TEST(ErrorOf("sgn_integral_bound: 0\n") == "sgn_integral_bound = 0: a finite number > 0");
  BOOST_TEST(ErrorOf("angular_rate_bound: -0.1\n") == "angular_rate_bound = -0.1: a finite number >= 0");
  BOOST_TEST(ErrorOf("kappa_fraction: 1\n") == "kappa_fraction = 1: a number in (0, 1)");
  BOOST_TEST(ErrorOf("xdot2_bound: [1, 2, 3]\n") ==
             "xdot2_bound = a list of 3: a list of exactly 12 values, or one number for all");
  BOOST_TEST(ErrorOf("gamma_dot_bound: [1, 2, 3, 4, 5, -6]\n") ==
             "gamma_dot_bound[5] = -6: a finite number >= 0 (one for all, or a list of 6)");
  BOOST_TEST(ErrorOf("s0_bound: -1\n") == "s0_bound = -1: a finite number >= 0 (one for all, or a list of 6)");
  BOOST_TEST(ErrorOf("e2_initial: {a: 1}\n") ==
             "e2_initial = a mapping: one number or a list of 12 a finite number >= 0 values");
  // Λ = blockdiag(λ₁I, λ₂I) must be positive definite: λ₁, λ₂ > 0.
  BOOST_TEST(ErrorOf("lambda: [1, 0]\n") ==
             "lambda[1] = 0: a number > 0: Lambda = blockdiag(lambda1 I, lambda2 I) must be positive definite");
  BOOST_TEST(ErrorOf("lambda: [-1, 1]\n").rfind("lambda[0] = -1: a number > 0", 0) == 0);
  BOOST_TEST(ErrorOf("lambda: 1\n").rfind("lambda = 1: [lambda1, lambda2], both > 0", 0) == 0);
  BOOST_TEST(ErrorOf("lambda: [1, 2, 3]\n").rfind("lambda = a list of 3: [lambda1, lambda2]", 0) == 0);
  BOOST_TEST(ErrorOf("lipschitz: 1\nlipschitz: 2\n") == "lipschitz = 2: each key at most once");
  BOOST_TEST(ErrorOf("[1, 2]\n").rfind("--assume = a list of 2: a mapping of the keys", 0) == 0);
  BOOST_TEST(ErrorOf("a: [1\n").rfind("--assume = YAML syntax error at line", 0) == 0);
}

BOOST_AUTO_TEST_CASE(section_in_a_gains_and_a_scenario_file) {
  uuvsmc::test::ScratchDir dir("assumptions_section");
  const auto gains = dir.path() / "g.yaml";
  uuvsmc::test::Write(gains, "controller: {type: fstsmc}\nassumptions:\n  lipschitz: 3\n  s0_bound: 2\n");
  // The gains parser accepts the section (and validates it) ...
  BOOST_TEST(uuvsmc::io::LoadGainsYaml(gains.string()).controller_type == "fstsmc");
  const auto section = uuvsmc::io::LoadAssumptionsSection(gains.string(), "--gains");
  BOOST_TEST_REQUIRE(section.has_value());
  BOOST_TEST(*section->lipschitz == 3.0);
  BOOST_TEST((*section->s0_bound)[0] == 2.0);
  // ... and names a bad key with its section.
  try {
    (void)uuvsmc::io::ParseGainsYaml("assumptions: {lipschitz: 0}\n");
    BOOST_FAIL("no InputError");
  } catch (const InputError& e) {
    BOOST_TEST(std::string(e.what()) == "assumptions.lipschitz = 0: a finite number > 0");
  }
  const auto scenario = dir.path() / "s.yaml";
  uuvsmc::test::Write(scenario, "base: paper-s2\nname: mine\nassumptions: {kappa_fraction: 0.75}\n");
  BOOST_TEST(uuvsmc::io::LoadScenarioYaml(scenario, "SCENARIO").name == "mine");
  BOOST_TEST(*uuvsmc::io::LoadAssumptionsSection(scenario.string(), "--scenario")->kappa_fraction == 0.75);
  uuvsmc::test::Write(scenario, "base: paper-s2\nname: mine\nassumptions: {kappa: 0.75}\n");
  try {
    (void)uuvsmc::io::LoadScenarioYaml(scenario, "SCENARIO");
    BOOST_FAIL("no InputError");
  } catch (const InputError& e) {
    BOOST_TEST(std::string(e.what()).rfind("assumptions.kappa = (unknown key): one of ", 0) == 0);
  }
  // A file without the section has none.
  uuvsmc::test::Write(gains, "controller: {type: fstsmc}\n");
  BOOST_TEST(!uuvsmc::io::LoadAssumptionsSection(gains.string(), "--gains").has_value());
}

BOOST_AUTO_TEST_CASE(apply_records_the_source) {
  uuvsmc::verify::CertifyAssumptions a;
  a.lipschitz = 6.0;
  std::array<std::string, 10> provenance;
  provenance[3] = "lipschitz = 6: derived";
  uuvsmc::io::ApplyAssumptions(ParseAssumptionsYaml("lipschitz: 2.5\nxdot2_bound: 0.1\n", "--assume"),
                               "--assume a.yaml", &a, &provenance);
  BOOST_TEST(a.lipschitz == 2.5);
  BOOST_TEST(a.xdot2_bound[7] == 0.1);
  BOOST_TEST(provenance[3] == "lipschitz = 2.5: --assume a.yaml");
  BOOST_TEST(provenance[0] == "xdot2_bound = 0.1 (all 12): --assume a.yaml");
  BOOST_TEST(provenance[9].empty());  // kappa_fraction not given: untouched
}

BOOST_AUTO_TEST_SUITE_END()
