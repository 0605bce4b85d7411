// Open-loop scenarios at the command line (docs/scenarios.md "Open-loop runs"): `simulate FILE --out DIR` of a
// wrench schedule and of a thruster table writes the usual trajectory.csv and metrics.json (the controller
// open_loop, the observer none, the schedule recorded), and each bad open_loop input exits 2 with one line naming
// the field.
#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_cli.hpp"

namespace {

using uuvsmc::test::CountLines;
using uuvsmc::test::ReadAll;
using uuvsmc::test::RunCli;
using uuvsmc::test::ScratchDir;

void Write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(cli_open_loop)

BOOST_AUTO_TEST_CASE(an_open_loop_scenario_writes_the_usual_files) {
  ScratchDir dir("cli_open_loop_run");
  const auto& d = dir.path();
  Write(d / "wrench.yaml",
        "name: surge-steps\nt_end: 2\nopen_loop:\n  wrench:\n    steps:\n      - {t: 0, value: [500, 0, 0, 0, 0, 0]}\n"
        "      - {t: 1, value: [0, 0, 0, 0, 0, 50]}\n");
  std::filesystem::create_directories(d / "sub");
  Write(d / "sub/thrusters.yaml", "name: thruster-table\nt_end: 2\nopen_loop: {thrusters: {table: u.csv}}\n");
  Write(d / "sub/u.csv", "t,u1,u2,u3,u4,u5,u6,u7,u8\n0,0,0,0,0,0,0,0,0\n1,100,100,100,100,0,0,0,0\n");
  for (const char* file : {"wrench.yaml", "sub/thrusters.yaml"}) {
    const auto r = RunCli(std::string("simulate ") + file + " --csv-every 1 --out out", d);
    BOOST_TEST_REQUIRE(r.exit_code == 0, file << r.err);
    const std::string csv = ReadAll(d / "out" / "trajectory.csv");
    BOOST_TEST(CountLines(csv) == 2002, file);  // header + 2001 samples
    const auto j = nlohmann::json::parse(ReadAll(d / "out" / "metrics.json"));
    BOOST_TEST(j["controller"] == "open_loop", file);
    BOOST_TEST(j["observer"] == "none", file);
    BOOST_TEST(j["experiment"]["scenario"].contains("open_loop"), file);
    std::filesystem::remove_all(d / "out");
  }
  const auto j = [&] {
    BOOST_TEST_REQUIRE(RunCli("simulate wrench.yaml --out out2", d).exit_code == 0);
    return nlohmann::json::parse(ReadAll(d / "out2" / "metrics.json"));
  }();
  const auto& steps = j["experiment"]["scenario"]["open_loop"]["wrench"]["steps"];
  BOOST_TEST_REQUIRE(steps.size() == 2U);
  BOOST_TEST(steps[1]["t"].get<double>() == 1.0);
  BOOST_TEST(steps[1]["value"][5].get<double>() == 50.0);
  // The CLI may still run an observer on an open-loop scenario.
  BOOST_TEST(RunCli("simulate wrench.yaml --observer eshsmo --t-end 0.5", d).exit_code == 0);
}

BOOST_AUTO_TEST_CASE(bad_open_loop_input_exits_2_naming_the_field) {
  ScratchDir dir("cli_open_loop_bad");
  const auto& d = dir.path();
  const std::string head = "name: bad\nopen_loop: ";
  Write(d / "both.yaml", head + "{wrench: {constant: [1, 0, 0, 0, 0, 0]}, thrusters: {constant: [1]}}\n");
  Write(d / "neither.yaml", head + "{}\n");
  Write(d / "width.yaml", head + "{thrusters: {constant: [1, 2, 3, 4, 5, 6]}}\n");
  Write(d / "wrench5.yaml", head + "{wrench: {constant: [1, 2, 3, 4, 5]}}\n");
  Write(d / "order.yaml",
        head + "{wrench: {steps: [{t: 0, value: [1, 0, 0, 0, 0, 0]}, {t: 2, value: [2, 0, 0, 0, 0, 0]}, "
               "{t: 2, value: [3, 0, 0, 0, 0, 0]}]}}\n");
  Write(d / "start.yaml", head + "{wrench: {steps: [{t: 1, value: [1, 0, 0, 0, 0, 0]}]}}\n");
  Write(d / "unknown.yaml", head + "{wrench: {constant: [1, 0, 0, 0, 0, 0]}, gain: 2}\n");
  Write(d / "unknown2.yaml", head + "{wrench: {constant: [1, 0, 0, 0, 0, 0], ramp: 1}}\n");
  Write(d / "empty.yaml", head + "{wrench: {table: empty.csv}}\n");
  Write(d / "empty.csv", "t,X,Y,Z,K,M,N\n");
  Write(d / "columns.yaml", head + "{wrench: {table: columns.csv}}\n");
  Write(d / "columns.csv", "t,X,Y,Z,K,M,N\n0,1,0,0,0,0,0\n1,1,0,0,0,0\n");
  Write(d / "times.yaml", head + "{wrench: {table: times.csv}}\n");
  Write(d / "times.csv", "t,X,Y,Z,K,M,N\n0,1,0,0,0,0,0\n1,1,0,0,0,0,0\n1,2,0,0,0,0,0\n");
  Write(d / "nan.yaml", head + "{wrench: {table: nan.csv}}\n");
  Write(d / "nan.csv", "t,X,Y,Z,K,M,N\n0,1,0,0,0,0,0\n1,nan,0,0,0,0,0\n");
  Write(d / "table5.yaml", head + "{wrench: {table: table5.csv}}\n");
  Write(d / "table5.csv", "t,X,Y,Z,K,M\n0,1,0,0,0,0\n");
  const std::pair<const char*, std::string> cases[] = {
      {"both.yaml",
       "uuvsmc: open_loop = both wrench and thrusters: exactly one of wrench (6 values, N and N m) or thrusters "
       "(one value per thruster, N)\n"},
      {"neither.yaml",
       "uuvsmc: open_loop = neither wrench nor thrusters: exactly one of wrench (6 values, N and N m) or thrusters "
       "(one value per thruster, N)\n"},
      {"width.yaml",
       "uuvsmc: open_loop.thrusters.constant = 6 values: 8 values, one per thruster of the vehicle\n"},
      {"wrench5.yaml",
       "uuvsmc: open_loop.wrench.constant = 5 values: 6 values: a body wrench [X, Y, Z, K, M, N]\n"},
      {"order.yaml",
       "uuvsmc: open_loop.wrench.steps[2].t = 2: times strictly increasing (the previous is 2)\n"},
      {"start.yaml", "uuvsmc: open_loop.wrench.steps[0].t = 1: the first step at t = 0\n"},
      {"unknown.yaml", "uuvsmc: open_loop.gain = (unknown key): one of thrusters, wrench\n"},
      {"unknown2.yaml", "uuvsmc: open_loop.wrench.ramp = (unknown key): one of constant, steps, table\n"},
      {"empty.yaml", "uuvsmc: open_loop.wrench.table = empty.csv (0 rows): a table of at least 1 row\n"},
      {"columns.yaml",
       "uuvsmc: open_loop.wrench.table line 3 = 1,1,0,0,0,0: 7 comma-separated numbers, as the header\n"},
      {"times.yaml",
       "uuvsmc: open_loop.wrench.table line 4 = t = 1: a time greater than the previous row's (1 s)\n"},
      {"nan.yaml", "uuvsmc: open_loop.wrench.table line 3 = 1,nan,0,0,0,0,0: 7 finite numbers\n"},
      {"table5.yaml",
       "uuvsmc: open_loop.wrench.table = 5 values: 6 values: a body wrench [X, Y, Z, K, M, N]\n"},
  };
  for (const auto& [file, line] : cases) {
    const auto r = RunCli(std::string("simulate ") + file + " --t-end 1 --out out", d);
    BOOST_TEST(r.exit_code == 2, file);
    BOOST_TEST(r.err == line, file);
    BOOST_TEST(r.out.empty(), file);
    BOOST_TEST(!std::filesystem::exists(d / "out"), file);  // refused before any output
  }
  // The open_loop controller on a scenario without a schedule.
  const auto r = RunCli("simulate paper-s1 --controller open_loop --t-end 1", d);
  BOOST_TEST(r.exit_code == 2);
  BOOST_TEST(CountLines(r.err) == 1);
  BOOST_TEST(r.err.rfind("uuvsmc: controller = open_loop: ", 0) == 0, r.err);
}

BOOST_AUTO_TEST_SUITE_END()
