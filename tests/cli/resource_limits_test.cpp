// The run-length limits through the executable (docs/architecture.md "Resource limits"): a horizon that is not a
// whole number of control periods and one beyond the sample cap are bad input (exit 2), one stderr line naming
// what the user wrote (the CLI flag or the YAML key), before any work, and the previous outputs stay as they were.
#include <boost/test/unit_test.hpp>
#include <nlohmann/json.hpp>

#include <fstream>
#include <string>

#include "run_cli.hpp"

namespace {

using uuvsmc::test::CliResult;
using uuvsmc::test::CountEntries;
using uuvsmc::test::ReadAll;
using uuvsmc::test::RunCli;
using uuvsmc::test::ScratchDir;
using uuvsmc::test::Write;

using uuvsmc::test::CountLines;


}  // namespace

BOOST_AUTO_TEST_SUITE(cli_resource_limits)

BOOST_AUTO_TEST_CASE(a_horizon_that_is_not_a_whole_number_of_periods_is_bad_input) {
  ScratchDir dir("cli_horizon");
  const CliResult good = RunCli("simulate paper-s1 --integrator rk4 --t-end 1 --out o", dir.path());
  BOOST_TEST_REQUIRE(good.exit_code == 0, "stderr: " << good.err);
  const std::string csv = ReadAll(dir.path() / "o" / "trajectory.csv");
  const std::string json = ReadAll(dir.path() / "o" / "metrics.json");
  BOOST_TEST(nlohmann::json::parse(json).at("t_end").get<double>() == 1.0);  // the horizon run: 1000 × 1 ms

  // --t-end 1.0005 at dt = 1 ms is 1000.5 periods.
  const CliResult flag = RunCli("simulate paper-s1 --integrator rk4 --t-end 1.0005 --out o", dir.path());
  BOOST_TEST(flag.exit_code == 2);
  BOOST_TEST(CountLines(flag.err) == 1);
  BOOST_TEST(flag.err.find("--t-end") != std::string::npos, "stderr: " << flag.err);
  BOOST_TEST(flag.err.find("whole number of control periods") != std::string::npos, "stderr: " << flag.err);
  // The same horizon from a YAML file names its key, not a flag the user never passed.
  Write(dir.path() / "odd.yaml", "name: odd\nbase: paper-s1\nt_end: 1.0005\n");
  const CliResult yaml = RunCli("simulate odd.yaml --integrator rk4 --out o", dir.path());
  BOOST_TEST(yaml.exit_code == 2);
  BOOST_TEST(CountLines(yaml.err) == 1);
  BOOST_TEST(yaml.err.find("t_end") != std::string::npos, "stderr: " << yaml.err);
  BOOST_TEST(yaml.err.find("--t-end") == std::string::npos, "stderr: " << yaml.err);
  // --dt that does not divide the scenario's horizon names --dt: 200 s / 0.3 s = 666.67 periods.
  const CliResult dt = RunCli("simulate paper-s1 --integrator rk4 --dt 0.3 --out o", dir.path());
  BOOST_TEST(dt.exit_code == 2);
  BOOST_TEST(dt.err.find("--dt") != std::string::npos, "stderr: " << dt.err);

  // The previous outputs are byte-identical and nothing was added.
  BOOST_TEST(ReadAll(dir.path() / "o" / "trajectory.csv") == csv);
  BOOST_TEST(ReadAll(dir.path() / "o" / "metrics.json") == json);
  BOOST_TEST(CountEntries(dir.path() / "o") == 2);
}

BOOST_AUTO_TEST_CASE(the_sample_cap_is_bad_input_before_the_run_for_simulate_and_tune) {
  ScratchDir dir("cli_sample_cap");
  // 3e4 s at 1 ms = 3e7 periods > 2e7: refused before anything runs or is reserved (formerly an 11 GB log).
  const CliResult simulate = RunCli("simulate paper-s1 --t-end 30000 --out o", dir.path());
  BOOST_TEST(simulate.exit_code == 2);
  BOOST_TEST(CountLines(simulate.err) == 1);
  BOOST_TEST(simulate.err.find("--t-end") != std::string::npos, "stderr: " << simulate.err);
  BOOST_TEST(simulate.err.find("at most 20000000 control periods") != std::string::npos, "stderr: " << simulate.err);
  // 200 s at 1 µs = 2e8 periods: the flag that made it so is --dt.
  const CliResult dt = RunCli("simulate paper-s1 --dt 1e-6", dir.path());
  BOOST_TEST(dt.exit_code == 2);
  BOOST_TEST(dt.err.find("--dt") != std::string::npos, "stderr: " << dt.err);
  BOOST_TEST(!std::filesystem::exists(dir.path() / "o" / "trajectory.csv"));
  // tune's tracking objective simulates too: a 1e5 s scenario (1e8 samples) is refused at setup, before the solve.
  Write(dir.path() / "long.yaml", "name: long\nbase: paper-s1\nt_end: 100000\n");
  const CliResult tune = RunCli("tune --objective tracking --scenario long.yaml --out g.yaml", dir.path());
  BOOST_TEST(tune.exit_code == 2);
  BOOST_TEST(CountLines(tune.err) == 1);
  BOOST_TEST(tune.err.find("t_end") != std::string::npos, "stderr: " << tune.err);
  BOOST_TEST(tune.err.find("at most 20000000 control periods") != std::string::npos, "stderr: " << tune.err);
  BOOST_TEST(!std::filesystem::exists(dir.path() / "g.yaml"));
}

BOOST_AUTO_TEST_SUITE_END()
