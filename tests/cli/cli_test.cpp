// The CLI's input validation: every bad input gets exit code 2, exactly one line on stderr naming the field, the
// value and what is allowed, and nothing written; an output the system cannot create or write gets exit code 4 and
// one line naming the path and the reason (docs/architecture.md, exit codes).
#include <boost/test/unit_test.hpp>
#include <nlohmann/json.hpp>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include "run_cli.hpp"

namespace {

using uuvsmc::test::CliResult;
using uuvsmc::test::CountEntries;
using uuvsmc::test::RunCli;
using uuvsmc::test::ScratchDir;

using uuvsmc::test::CountLines;

struct BadInput {
  const char* args;
  const char* must_mention;  // the field (and, where it makes sense, the value)
};

// Each case runs with --out inside the scratch dir, so "nothing written" is checked by counting entries.
const BadInput kBadInputs[] = {
    {"simulate no-such-scenario --out o", "SCENARIO"},
    {"simulate paper-s1 --controller lqr --out o", "--controller"},
    {"simulate paper-s1 --observer kalman --out o", "--observer"},
    {"simulate paper-s1 --integrator euler --out o", "--integrator"},
    {"simulate paper-s1 --integrator arkode45 --out o", "one of cvode, arkode, rk4"},
    {"simulate paper-s1 --attitude quat --out o", "--attitude = quat: one of euler, quaternion"},
    {"simulate paper-s1 --rtol abc --out o", "--rtol"},
    {"simulate paper-s1 --rtol -1 --out o", "--rtol"},
    {"simulate paper-s1 --rtol 0.5 --out o", "--rtol"},
    {"simulate paper-s1 --atol 0 --out o", "--atol"},
    {"simulate paper-s1 --dt 0 --out o", "--dt"},
    {"simulate paper-s1 --dt nan --out o", "--dt"},
    {"simulate paper-s1 --t-end -5 --out o", "--t-end"},
    {"simulate paper-s1 --t-end 1e-4 --out o", "--t-end"},
    {"simulate paper-s1 --seed -3 --out o", "--seed"},
    {"simulate paper-s1 --seed 1.5 --out o", "--seed"},
    {"simulate paper-s1 --csv-every 0 --out o", "--csv-every"},
    {"simulate paper-s1 --observer-substeps 0 --out o", "--observer-substeps"},
    {"simulate paper-s1 --t-end 0.01 --log-sliding", "--log-sliding"},  // nowhere to write the columns
    {"simulate paper-s1 --gains missing.yaml --out o", "missing.yaml"},
    {"simulate missing.yaml --out o", "missing.yaml"},
    {"simulate paper-s1 --no-such-option 1 --out o", "--no-such-option"},
    {"simulate --out o", "SCENARIO"},
    {"frobnicate", "frobnicate"},
};

}  // namespace

BOOST_AUTO_TEST_SUITE(cli_bad_input)

BOOST_AUTO_TEST_CASE(every_bad_input_gets_exit_2_one_line_and_writes_nothing) {
  ScratchDir dir("cli_bad_input");
  for (const BadInput& c : kBadInputs) {
    BOOST_TEST_CONTEXT(c.args) {
      const CliResult r = RunCli(c.args, dir.path());
      BOOST_TEST(r.exit_code == 2);
      BOOST_TEST(CountLines(r.err) == 1);
      BOOST_TEST(r.err.find(c.must_mention) != std::string::npos, "stderr: " << r.err);
      BOOST_TEST(r.out.empty());
      BOOST_TEST(CountEntries(dir.path()) == 0);
    }
  }
}

BOOST_AUTO_TEST_CASE(bad_yaml_files_name_the_field) {
  ScratchDir dir("cli_bad_yaml");
  {
    std::ofstream f(dir.path() / "gains.yaml");
    // The paper prints seven entries for K2 [Paper, Sec. 5.2]; six are required.
    f << "controller: { type: fstsmc, m: 3, C: [1,1,1,1,1,1], K1: [0.5,0.5,0.5,0.5,0.5,0.5],\n"
         "              K2: [0.01,0.01,0.01,100,100,100,100], K3: [0.001,0.001,0.001,0.001,0.001,0.001],\n"
         "              K4: [0.001,0.001,0.001,0.001,0.001,0.001] }\n";
  }
  {
    std::ofstream f(dir.path() / "scenario.yaml");
    f << "name: bad\nbase: paper-s1\nt_end: -1\n";
  }
  {
    std::ofstream f(dir.path() / "unknown.yaml");
    f << "name: bad\nbase: paper-s1\nhorizon: 10\n";
  }
  const int before = CountEntries(dir.path());
  const CliResult k2 = RunCli("simulate paper-s1 --gains gains.yaml --out o", dir.path());
  BOOST_TEST(k2.exit_code == 2);
  BOOST_TEST(CountLines(k2.err) == 1);
  BOOST_TEST(k2.err.find("K2") != std::string::npos, "stderr: " << k2.err);
  BOOST_TEST(k2.err.find('7') != std::string::npos, "stderr: " << k2.err);
  const CliResult t_end = RunCli("simulate scenario.yaml --out o", dir.path());
  BOOST_TEST(t_end.exit_code == 2);
  BOOST_TEST(CountLines(t_end.err) == 1);
  BOOST_TEST(t_end.err.find("t_end") != std::string::npos, "stderr: " << t_end.err);
  const CliResult unknown = RunCli("simulate unknown.yaml --out o", dir.path());
  BOOST_TEST(unknown.exit_code == 2);
  BOOST_TEST(unknown.err.find("horizon") != std::string::npos, "stderr: " << unknown.err);
  BOOST_TEST(CountEntries(dir.path()) == before);
}

BOOST_AUTO_TEST_CASE(a_good_run_writes_both_files_with_the_documented_keys) {
  ScratchDir dir("cli_good_run");
  const CliResult r = RunCli("simulate paper-s1 --controller pid --integrator rk4 --t-end 2 --out o", dir.path());
  BOOST_TEST_REQUIRE(r.exit_code == 0, "stderr: " << r.err);
  BOOST_TEST(std::filesystem::exists(dir.path() / "o" / "trajectory.csv"));
  const auto j = nlohmann::json::parse(uuvsmc::test::ReadAll(dir.path() / "o" / "metrics.json"));
  for (const char* key : {"scenario", "controller", "observer", "integrator", "dt", "t_end", "tracking", "thrust",
                          "integrator_stats", "wall_time_s"}) {
    BOOST_TEST(j.contains(key), key);
  }
  BOOST_TEST(j["scenario"] == "paper-s1");
  BOOST_TEST(j["controller"] == "pid");
  BOOST_TEST(j["tracking"]["rmse"].size() == 6u);
  BOOST_TEST(j["thrust"]["total_variation_per_s"].size() == 8u);
  // 2 s at dt = 1e-3: samples every 10th (default --csv-every) of k = 0…1999 give 200 rows, and the last sample
  // is always written: 201 rows plus the header.
  const std::string csv = uuvsmc::test::ReadAll(dir.path() / "o" / "trajectory.csv");
  BOOST_TEST(CountLines(csv) == 1 + 201);
  // No temporary file is left behind by the atomic writes.
  BOOST_TEST(CountEntries(dir.path() / "o") == 2);
}

BOOST_AUTO_TEST_CASE(the_arkode_integrator_is_selectable_and_recorded) {
  // 1 s at dt = 1e-3: ERKStep is reset at each of the 1000 periods and takes at least one step in each.
  ScratchDir dir("cli_arkode_run");
  const CliResult r = RunCli("simulate paper-s1 --integrator arkode --t-end 1 --out o", dir.path());
  BOOST_TEST_REQUIRE(r.exit_code == 0, "stderr: " << r.err);
  const auto j = nlohmann::json::parse(uuvsmc::test::ReadAll(dir.path() / "o" / "metrics.json"));
  BOOST_TEST(j["integrator"] == "arkode");
  BOOST_TEST(j["integrator_stats"]["reinitialisations"].get<long>() == 1000);
  BOOST_TEST(j["integrator_stats"]["steps"].get<long>() >= 1000);
  BOOST_TEST(j["integrator_stats"]["nonlinear_convergence_failures"].get<long>() == 0);
}

BOOST_AUTO_TEST_CASE(the_quaternion_attitude_is_selectable_and_recorded) {
  // The same run with --attitude quaternion and with the default: metrics.json records the option, and only the
  // quaternion run's trajectory.csv has the q_w…q_z columns (four more fields in every line, the same count of
  // lines); with a trajectory far from θ = ±90° the tracking RMSE agrees to the sixth digit.
  ScratchDir dir("cli_quaternion_run");
  const CliResult q = RunCli("simulate paper-s1 --attitude quaternion --t-end 1 --out q", dir.path());
  BOOST_TEST_REQUIRE(q.exit_code == 0, "stderr: " << q.err);
  const CliResult e = RunCli("simulate paper-s1 --attitude euler --t-end 1 --out e", dir.path());
  BOOST_TEST_REQUIRE(e.exit_code == 0, "stderr: " << e.err);
  const auto jq = nlohmann::json::parse(uuvsmc::test::ReadAll(dir.path() / "q" / "metrics.json"));
  const auto je = nlohmann::json::parse(uuvsmc::test::ReadAll(dir.path() / "e" / "metrics.json"));
  BOOST_TEST(jq["settings"]["attitude"] == "quaternion");
  BOOST_TEST(je["settings"]["attitude"] == "euler");
  for (std::size_t i = 0; i < 6; ++i) {
    const double a = jq["tracking"]["rmse"][i].get<double>();
    const double b = je["tracking"]["rmse"][i].get<double>();
    BOOST_TEST(std::fabs(a - b) <= 1e-6 * std::fabs(b) + 1e-12);
  }
  const std::string csv_q = uuvsmc::test::ReadAll(dir.path() / "q" / "trajectory.csv");
  const std::string csv_e = uuvsmc::test::ReadAll(dir.path() / "e" / "trajectory.csv");
  const std::string header_q = csv_q.substr(0, csv_q.find('\n'));
  const std::string header_e = csv_e.substr(0, csv_e.find('\n'));
  BOOST_TEST(header_q == header_e + ",q_w,q_x,q_y,q_z");
  BOOST_TEST(CountLines(csv_q) == CountLines(csv_e));
  BOOST_TEST(std::count(csv_q.begin(), csv_q.end(), ',') ==
             std::count(csv_e.begin(), csv_e.end(), ',') + 4 * static_cast<long>(CountLines(csv_e)));
}

BOOST_AUTO_TEST_CASE(an_output_directory_that_cannot_be_created_is_exit_4_naming_the_path_and_reason) {
  // A path below a regular file cannot be a directory, for root too (chmod would not stop root).
  ScratchDir dir("cli_io_error");
  { std::ofstream(dir.path() / "somefile") << "x"; }
  const int before = CountEntries(dir.path());
  const CliResult r = RunCli("simulate paper-s1 --t-end 1 --out somefile/sub", dir.path());
  BOOST_TEST(r.exit_code == 4, "stderr: " << r.err);
  BOOST_TEST(CountLines(r.err) == 1, "stderr: " << r.err);
  BOOST_TEST(r.err == "uuvsmc: cannot create directory somefile/sub: Not a directory\n");
  BOOST_TEST(r.out.empty());
  BOOST_TEST(CountEntries(dir.path()) == before);
}

BOOST_AUTO_TEST_CASE(a_file_that_cannot_be_written_is_exit_4_naming_the_users_path) {
  // /proc/self exists and is a directory, but no file can be created in it: the atomic writer's temporary
  // file fails, and the message names the user's path, not the temporary name.
  ScratchDir dir("cli_io_write");
  const CliResult r = RunCli("tune --objective bound --quiet --out /proc/self/g.yaml", dir.path());
  BOOST_TEST(r.exit_code == 4, "stderr: " << r.err);
  BOOST_TEST(CountLines(r.err) == 1, "stderr: " << r.err);
  BOOST_TEST(r.err == "uuvsmc: cannot write /proc/self/g.yaml: No such file or directory\n");
  BOOST_TEST(r.err.find(".tmp.") == std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()
