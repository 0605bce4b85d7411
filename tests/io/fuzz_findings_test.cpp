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
  BOOST_TEST(ScenarioErrorOf("? [name]\n: x\n") == "(top level) = a list of 1 (a key): keys must be plain names");
  BOOST_TEST(ScenarioErrorOf("name: x\nreference: {? {a: 1} : 2}\n") ==
             "reference = a mapping (a key): keys must be plain names");
  BOOST_TEST(ScenarioErrorOf("name: x\ncurrent: {? [] : 2}\n") ==
             "current = a list of 0 (a key): keys must be plain names");
}

// fuzz_gains and fuzz_scenario: an InputError's message is one line (core/status.hpp), but the parsers put the
// user's text into it as it was: a block mapping written back, a quoted scalar with a line break.
BOOST_AUTO_TEST_CASE(messages_with_the_users_line_breaks_are_one_line) {
  try {
    (void)uuvsmc::io::ParseGainsYaml("a:\n  b: 1\n  c: 2\n");
    BOOST_ERROR("no InputError");
  } catch (const uuvsmc::InputError& e) {
    BOOST_TEST(std::string(e.what()) ==
               "a = b: 1 c: 2: unknown key; allowed at the top level: controller, observer, assumptions");
  }
  try {
    (void)uuvsmc::io::ParseGainsYaml("controller: {type: \"a\\nb\"}\n");
    BOOST_ERROR("no InputError");
  } catch (const uuvsmc::InputError& e) {
    BOOST_TEST(std::string(e.what()) == "controller.type = 'a b': one of fstsmc, stismc, pid, open_loop");
  }
  BOOST_TEST(ScenarioErrorOf("name: x\nt_end: \"1\\n2\"\n") == "t_end = 1 2: a number");
  BOOST_TEST(ScenarioErrorOf("name: x\nangle_unit: \"g\\rrad\"\n") == "angle_unit = g rad: deg or rad");
}

// fuzz_scenario: a key with a NUL byte (YAML's "\0" escape) cut the message short: "uuvsmc: " and nothing else.
BOOST_AUTO_TEST_CASE(messages_with_the_users_nul_bytes_are_whole) {
  const std::string scenario = ScenarioErrorOf("\"a\\0b\": 1\n");
  BOOST_TEST(scenario.rfind("a b = (unknown key): one of angle_unit, assumptions, base, ", 0) == 0, scenario);
  try {
    (void)uuvsmc::io::ParseGainsYaml("controller: {type: \"a\\0b\"}\n");
    BOOST_ERROR("no InputError");
  } catch (const uuvsmc::InputError& e) {
    BOOST_TEST(std::string(e.what()) == "controller.type = 'a b': one of fstsmc, stismc, pid, open_loop");
    BOOST_TEST(e.value() == "'a b'");
  }
}

// fuzz_gains and fuzz_scenario, seed corpus hang_not_utf8.yaml: text that is not UTF-8 (here 0xA7 and 0x97
// bytes) made yaml-cpp 0.7 read memory it had not decoded; under ASan (which fills new memory) the parse never
// ended. Both parsers now refuse such text before yaml-cpp sees it.
BOOST_AUTO_TEST_CASE(text_that_is_not_utf8_never_reaches_yaml_cpp) {
  const std::string scenario_text = ",eN amt[,a\x97, ma" + std::string(12, '\xa7') + "88" + std::string(21, '\xa7') +
                                    "l\n\n";
  BOOST_TEST(ScenarioErrorOf(scenario_text) == "s.yaml = text with bytes that are not UTF-8: YAML text in UTF-8");
  const std::string gains_text = std::string(120, ',') + std::string(70, '\0') + "\xa9" + std::string(1, '\0') +
                                 "\x80\xe7" + std::string(2, '\0') + "`a" + std::string(2, '\0') + "cont [\n";
  try {
    (void)uuvsmc::io::ParseGainsYaml(gains_text);
    BOOST_FAIL("no InputError");
  } catch (const uuvsmc::InputError& e) {
    BOOST_TEST(std::string(e.what()) == "gains = text with bytes that are not UTF-8: YAML text in UTF-8");
  }
}

// fuzz_gains and fuzz_scenario, seed corpus hang_loadall.yaml: yaml-cpp 0.7's LoadAll loops without end on these
// malformed streams (its parser keeps reporting new empty documents). The parsers read at most two documents.
BOOST_AUTO_TEST_CASE(malformed_streams_end_in_an_answer) {
  for (const std::string& text : {std::string(", er: [1, 2\n&"), std::string("[a,? b],")}) {
    try {
      (void)uuvsmc::io::ParseGainsYaml(text);
      BOOST_FAIL("no InputError for: " << text);
    } catch (const uuvsmc::InputError& e) {
      BOOST_TEST(std::string(e.what()).rfind("gains = ", 0) == 0, e.what());
    }
    BOOST_TEST(ScenarioErrorOf(text).rfind("s.yaml = ", 0) == 0);
  }
}

BOOST_AUTO_TEST_SUITE_END()
