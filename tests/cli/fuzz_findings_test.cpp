// Regression tests for the command-line findings of fuzz_cli (fuzz/README.md "Findings"), run through the
// executable: exit code 2 and exactly one line on stderr.
#include <boost/test/unit_test.hpp>

#include <string>

#include "run_cli.hpp"

BOOST_AUTO_TEST_SUITE(cli_fuzz_findings)

// An unknown command word was echoed as given: one with a line break made two lines on stderr.
BOOST_AUTO_TEST_CASE(an_unknown_command_word_with_a_line_break_is_one_line) {
  const uuvsmc::test::ScratchDir dir("cli_fuzz_command_word");
  const uuvsmc::test::CliResult r = uuvsmc::test::RunCli("'fro\nb'", dir.path());
  BOOST_TEST(r.exit_code == 2);
  BOOST_TEST(r.err == "uuvsmc: COMMAND = fro b: one of simulate, scenarios, vehicles, show, reproduce, verify, tune, campaign, report\n");
  BOOST_TEST(r.out.empty());
}

BOOST_AUTO_TEST_SUITE_END()
