// Reference paths and templates at the command line: each bad path input exits 2 with one line naming the field
// (small YAML and CSV files written here), `show scenario NAME` loads back to byte-identical runs for every built-in
// scenario, `show gains` loads back to the default gains' run, and demo-lawnmower runs end to end.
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
using uuvsmc::test::Write;

/// metrics.json without its wall-clock line (the one field that differs between two identical runs).
std::string WithoutWallTime(const std::string& json) {
  std::string out;
  std::size_t pos = 0;
  while (pos < json.size()) {
    std::size_t end = json.find('\n', pos);
    if (end == std::string::npos) end = json.size();
    const std::string line = json.substr(pos, end - pos);
    if (line.find("wall_time_s") == std::string::npos) out += line + "\n";
    pos = end + 1;
  }
  return out;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(cli_paths)

BOOST_AUTO_TEST_CASE(bad_paths_exit_2_naming_the_field) {
  ScratchDir dir("cli_paths_bad");
  const auto& d = dir.path();
  const std::string wp = "name: bad\nreference: {kind: waypoints, ";
  Write(d / "one.yaml", wp + "waypoints: [[0, 0, 0, 0, 0, 0]], speed: 1}\n");
  Write(d / "repeat.yaml", wp + "waypoints: [[0, 0, 0], [1, 0, 0], [1, 0, 0]], speed: 1, heading: path}\n");
  Write(d / "speed.yaml", wp + "waypoints: [[0, 0, 0, 0, 0, 0], [1, 0, 0, 0, 0, 0]], speed: 0}\n");
  Write(d / "unknown.yaml", wp + "waypoints: [[0, 0, 0, 0, 0, 0], [1, 0, 0, 0, 0, 0]], speed: 1, radius: 2}\n");
  Write(d / "radius.yaml",
        "name: bad\nreference: {kind: lawnmower, row_length: 10, spacing: 2, rows: 3, depth: 1, speed: 0.5, "
        "turn_radius: 1.5}\n");
  std::filesystem::create_directories(d / "sub");
  Write(d / "sub/table.yaml", "name: bad\nreference: {kind: table, file: rows.csv}\n");
  Write(d / "sub/rows.csv", "t,x,y,z,phi,theta,psi\n0,0,0,0,0,0,0\n2,1,0,0,0,0,0\n2,2,0,0,0,0,0\n");
  Write(d / "short.yaml", "name: bad\nreference: {kind: table, file: short.csv}\n");
  Write(d / "short.csv", "t,x,y,z,phi,theta,psi\n0,0,0,0,0,0,0\n");
  Write(d / "nan.yaml", "name: bad\nreference: {kind: table, file: nan.csv}\n");
  Write(d / "nan.csv", "t,x,y,z,phi,theta,psi\n0,0,0,0,0,0,0\n1,nan,0,0,0,0,0\n");
  Write(d / "missing.yaml", "name: bad\nreference: {kind: table, file: none.csv}\n");
  const std::pair<const char*, std::string> cases[] = {
      {"one.yaml", "uuvsmc: reference.waypoints = a list of 1: a list of at least 2 waypoints\n"},
      {"repeat.yaml",
       "uuvsmc: reference.waypoints[2] = [1, 0, 0, 0, 0, 0]: a waypoint different from the previous one (waypoint "
       "1)\n"},
      {"speed.yaml", "uuvsmc: reference.speed = 0: a number > 0 (m/s)\n"},
      {"unknown.yaml", "uuvsmc: reference.radius = (unknown key): one of heading, kind, speed, times, waypoints\n"},
      {"radius.yaml", "uuvsmc: reference.turn_radius = 1.5: a radius of at most spacing / 2 = 1 m\n"},
      {"sub/table.yaml",
       "uuvsmc: reference.file line 4 = t = 2: a time greater than the previous row's (2 s)\n"},
      {"short.yaml", "uuvsmc: reference.file = short.csv (1 rows): a table of at least 2 rows\n"},
      {"nan.yaml", "uuvsmc: reference.file line 3 = 1,nan,0,0,0,0,0: 7 finite numbers t,x,y,z,phi,theta,psi\n"},
  };
  for (const auto& [file, line] : cases) {
    const auto r = RunCli(std::string("simulate ") + file + " --t-end 1", d);
    BOOST_TEST(r.exit_code == 2, file);
    BOOST_TEST(r.err == line, file);
    BOOST_TEST(r.out.empty());
  }
  // A table file that does not exist: one line naming reference.file (io::ReadInputFile).
  const auto r = RunCli("simulate missing.yaml --t-end 1", d);
  BOOST_TEST(r.exit_code == 2);
  BOOST_TEST(CountLines(r.err) == 1);
  BOOST_TEST(r.err.rfind("uuvsmc: reference.file = ", 0) == 0, r.err);
}

BOOST_AUTO_TEST_CASE(show_scenario_loads_back_to_byte_identical_runs, *boost::unit_test::label("slow")) {
  ScratchDir dir("cli_paths_show");
  const auto& d = dir.path();
  const auto list = RunCli("scenarios", d);
  BOOST_TEST_REQUIRE(list.exit_code == 0);
  int shown = 0;
  for (const char* name : {"paper-s1", "paper-s1-noise", "paper-s2", "pool-heading-depth", "pool-station-keeping",
                           "demo-line", "demo-waypoints", "demo-lawnmower", "bluerov2-helix", "bluerov2-lawnmower",
                           "bluerov2-waypoints"}) {
    BOOST_TEST(list.out.find(name) != std::string::npos);
    const auto show = RunCli(std::string("show scenario ") + name, d);
    BOOST_TEST_REQUIRE(show.exit_code == 0, name);
    Write(d / (std::string(name) + ".yaml"), show.out);
    const auto a = RunCli(std::string("simulate ") + name + ".yaml --t-end 3 --csv-every 1 --out a_" + name, d);
    const auto b = RunCli(std::string("simulate ") + name + " --t-end 3 --csv-every 1 --out b_" + name, d);
    BOOST_TEST_REQUIRE((a.exit_code == 0 && b.exit_code == 0), name << a.err << b.err);
    const std::string csv = ReadAll(d / ("a_" + std::string(name)) / "trajectory.csv");
    BOOST_TEST(CountLines(csv) == 3002);
    BOOST_TEST(csv == ReadAll(d / ("b_" + std::string(name)) / "trajectory.csv"), name);
    BOOST_TEST(WithoutWallTime(ReadAll(d / ("a_" + std::string(name)) / "metrics.json")) ==
                   WithoutWallTime(ReadAll(d / ("b_" + std::string(name)) / "metrics.json")),
               name);
    ++shown;
  }
  BOOST_TEST(shown == 11);
  const auto none = RunCli("show scenario paper-s9", d);
  BOOST_TEST(none.exit_code == 2);
  BOOST_TEST(none.err.rfind("uuvsmc: SCENARIO = paper-s9: one of paper-s1", 0) == 0, none.err);
  const auto kind = RunCli("show vehicles x", d);
  BOOST_TEST(kind.exit_code == 2);
  BOOST_TEST(kind.err == "uuvsmc: KIND = vehicles: scenario, gains or vehicle\n");
}

BOOST_AUTO_TEST_CASE(show_gains_loads_back_to_the_default_gains) {
  ScratchDir dir("cli_paths_gains");
  const auto& d = dir.path();
  for (const char* pair : {"--controller fstsmc --observer eshsmo", "--controller stismc --observer ffteso",
                           "--controller pid --observer none"}) {
    const auto show = RunCli(std::string("show gains ") + pair, d);
    BOOST_TEST_REQUIRE(show.exit_code == 0, pair);
    Write(d / "g.yaml", show.out);
    const auto a = RunCli("simulate paper-s2 --t-end 2 --gains g.yaml --out a", d);
    const auto b = RunCli(std::string("simulate paper-s2 --t-end 2 ") + pair + " --out b", d);
    BOOST_TEST_REQUIRE((a.exit_code == 0 && b.exit_code == 0), pair << a.err << b.err);
    BOOST_TEST(ReadAll(d / "a" / "trajectory.csv") == ReadAll(d / "b" / "trajectory.csv"), pair);
  }
  const auto bad = RunCli("show gains --controller lqr", d);
  BOOST_TEST(bad.exit_code == 2);
  BOOST_TEST(bad.err == "uuvsmc: --controller = lqr: one of fstsmc, stismc, pid, open_loop\n");
}

BOOST_AUTO_TEST_CASE(demo_lawnmower_runs_end_to_end_with_fstsmc_and_pid, *boost::unit_test::label("slow")) {
  ScratchDir dir("cli_paths_lawnmower");
  for (const char* controller : {"fstsmc", "pid"}) {
    const auto r = RunCli(std::string("simulate demo-lawnmower --controller ") + controller + " --out o", dir.path());
    BOOST_TEST_REQUIRE(r.exit_code == 0, controller << r.err);
    // 110 s at 1 kHz, every 10th sample: 11 001 rows and the header.
    BOOST_TEST(CountLines(ReadAll(dir.path() / "o" / "trajectory.csv")) == 11002);
    const std::string metrics = ReadAll(dir.path() / "o" / "metrics.json");
    BOOST_TEST(metrics.find("\"demo-lawnmower\"") != std::string::npos);
    const auto json = nlohmann::json::parse(metrics);
    BOOST_TEST(json["controller"] == controller);
    // Tracked: the position RMSE (dominated by the initial 0.5 m offsets) is a fraction of the 3 m row spacing.
    for (int i = 0; i < 3; ++i) BOOST_TEST(json["tracking"]["rmse"][i].get<double>() < 0.2);
  }
}

BOOST_AUTO_TEST_SUITE_END()
