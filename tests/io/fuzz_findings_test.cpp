// Regression tests for the findings of the libFuzzer targets (fuzz/README.md "Findings"): each input is the
// minimal one the fuzzer reported, and each test asserts the documented outcome, an InputError with the exact
// one-line message (before the fix, another exception escaped: exit code 5, "internal error").
#include <boost/test/unit_test.hpp>

#include <string>

#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/gains_yaml.hpp"
#include "uuvsmc/io/scenario_yaml.hpp"

namespace {

/// The message of the InputError that parsing `text` as a scenario raises; fails the test if none is raised.
std::string ScenarioErrorOf(const std::string& text) {
  try {
    (void)uuvsmc::io::ParseScenarioYaml(text, "s.yaml");
  } catch (const uuvsmc::InputError& e) {
    return e.what();
  }
  BOOST_FAIL("no InputError for: " << text);
  return "";
}

}  // namespace

BOOST_AUTO_TEST_SUITE(fuzz_findings)

// fuzz_scenario, seed corpus bad_complex_key.yaml: a key that is a list made yaml-cpp's "bad conversion" escape
// from the unknown-key check.
BOOST_AUTO_TEST_CASE(scenario_non_scalar_key_is_bad_input) {
  BOOST_TEST(ScenarioErrorOf("? [name]\n: x\n") == "scenario key = a list of 1: a plain name");
  BOOST_TEST(ScenarioErrorOf("name: x\nreference: {? {a: 1} : 2}\n") == "reference key = a mapping: a plain name");
  BOOST_TEST(ScenarioErrorOf("name: x\ncurrent: {? [] : 2}\n") == "current key = a list of 0: a plain name");
}

BOOST_AUTO_TEST_SUITE_END()
