// Vehicles on the command line (docs/vehicles.md): `uuvsmc vehicles`, `uuvsmc show vehicle NAME`, `--vehicle`
// and `--plant-vehicle` on simulate, a scenario that names its vehicle, and every bad vehicle file answered with
// exit 2 and one line naming the field. The identity test compares against the built-in run's own files, byte for
// byte; the bad-input lines are matched on the field path written here from the file format.
#include <boost/test/unit_test.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"

namespace {

using uuvsmc::test::CliResult;
using uuvsmc::test::CountLines;
using uuvsmc::test::ReadAll;
using uuvsmc::test::RunCli;
using uuvsmc::test::ScratchDir;
using uuvsmc::test::Write;


/// metrics.json without what differs between two runs of the same numbers: the wall time and the vehicle's source.
nlohmann::json Comparable(const std::string& text) {
  nlohmann::json j = nlohmann::json::parse(text);
  j.erase("wall_time_s");
  j["vehicle"].erase("source");
  return j;
}

/// A valid vehicle file (an 8-thruster box-shaped ROV); each bad case replaces one piece of it.
const std::string kGood = R"(vehicle:
  name: test-rov
  description: a box with eight thrusters
  mass: 12.0
  inertia: [0.3, 0.3, 0.4]
  r_g: [0, 0, 0]
  r_b: [0, 0, -0.02]
  buoyancy: 118.0
  added_mass: [5, 6, 15, 0.1, 0.1, 0.2]
  linear_damping: [10, 10, 30, 0.5, 0.5, 0.5]
  quadratic_damping: [100, 150, 200, 1, 1, 1]
  thrusters:
    - { position: [0.2, 0.1, 0.05], direction: [1, -1, 0], min: -40, max: 50 }
    - { position: [0.2, -0.1, 0.05], direction: [1, 1, 0], min: -40, max: 50 }
    - { position: [-0.2, 0.1, 0.05], direction: [-1, -1, 0], min: -40, max: 50 }
    - { position: [-0.2, -0.1, 0.05], direction: [-1, 1, 0], min: -40, max: 50 }
    - { position: [0.1, 0.2, 0], direction: [0, 0, -1], min: -40, max: 50 }
    - { position: [0.1, -0.2, 0], direction: [0, 0, -1], min: -40, max: 50 }
    - { position: [-0.1, 0.2, 0], direction: [0, 0, -1], min: -40, max: 50 }
    - { position: [-0.1, -0.2, 0], direction: [0, 0, -1], min: -40, max: 50 }
)";

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  BOOST_REQUIRE_MESSAGE(at != std::string::npos, "the good file has no '" << from << "'");
  return text.replace(at, from.size(), to);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(cli_vehicles)

BOOST_AUTO_TEST_CASE(vehicles_lists_the_built_ins) {
  ScratchDir dir("cli_vehicles_list");
  const CliResult r = RunCli("vehicles", dir.path());
  BOOST_TEST(r.exit_code == 0);
  BOOST_TEST(CountLines(r.out) == 2);
  BOOST_TEST(r.out.find("paper") == 0);
  BOOST_TEST(r.out.find("bluerov2-heavy") != std::string::npos);
  BOOST_TEST(r.out.find("13.5 kg") != std::string::npos);
  BOOST_TEST(r.out.find("4187.5 kg") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(show_vehicle_paper_loaded_back_gives_byte_identical_outputs) {
  ScratchDir dir("cli_vehicles_identity");
  const CliResult show = RunCli("show vehicle paper", dir.path());
  BOOST_REQUIRE(show.exit_code == 0);
  Write(dir.path() / "paper.yaml", show.out);
  const CliResult a = RunCli("simulate paper-s1 --observer eshsmo --t-end 3 --out builtin", dir.path());
  const CliResult b =
      RunCli("simulate paper-s1 --observer eshsmo --t-end 3 --vehicle paper.yaml --out file", dir.path());
  BOOST_REQUIRE(a.exit_code == 0);
  BOOST_REQUIRE(b.exit_code == 0);
  const std::string csv_a = ReadAll(dir.path() / "builtin" / "trajectory.csv");
  BOOST_TEST(!csv_a.empty());
  BOOST_TEST((csv_a == ReadAll(dir.path() / "file" / "trajectory.csv")));
  const nlohmann::json ja = nlohmann::json::parse(ReadAll(dir.path() / "builtin" / "metrics.json"));
  const nlohmann::json jb = nlohmann::json::parse(ReadAll(dir.path() / "file" / "metrics.json"));
  BOOST_TEST(ja["vehicle"]["source"] == "built-in");
  BOOST_TEST(jb["vehicle"]["source"] == "paper.yaml");
  BOOST_TEST(ja["vehicle"]["mass"] == 4187.5);
  BOOST_TEST((Comparable(ReadAll(dir.path() / "builtin" / "metrics.json")) ==
              Comparable(ReadAll(dir.path() / "file" / "metrics.json"))));

  // The written file is complete: printed again from the file, it is the same text.
  const CliResult again = RunCli("show vehicle paper.yaml", dir.path());
  BOOST_TEST(again.exit_code == 0);
  BOOST_TEST((again.out == show.out));
}

BOOST_AUTO_TEST_CASE(a_written_bluerov2_reads_back_to_the_same_text) {
  ScratchDir dir("cli_vehicles_bluerov2");
  const CliResult show = RunCli("show vehicle bluerov2-heavy", dir.path());
  BOOST_REQUIRE(show.exit_code == 0);
  BOOST_TEST(show.out.find("mass: 13.5 ") != std::string::npos);
  BOOST_TEST(show.out.find("quadratic_damping: [141, 217, 190, 1.19, 0.47, 1.5]") != std::string::npos);
  Write(dir.path() / "b.yaml", show.out);
  BOOST_TEST((RunCli("show vehicle b.yaml", dir.path()).out == show.out));
}

BOOST_AUTO_TEST_CASE(simulate_on_the_bluerov2_runs_and_reports) {
  // The paper's gains are not tuned for a 13.5 kg vehicle: any outcome is allowed, but it is reported properly.
  ScratchDir dir("cli_vehicles_bluerov2_run");
  const CliResult r = RunCli("simulate paper-s1 --vehicle bluerov2-heavy --t-end 2", dir.path());
  BOOST_TEST_MESSAGE("exit " << r.exit_code << ": " << r.err);
  BOOST_TEST((r.exit_code == 0 || r.exit_code == 1));
  if (r.exit_code == 0) {
    const nlohmann::json j = nlohmann::json::parse(r.out);
    BOOST_TEST(j["vehicle"]["name"] == "bluerov2-heavy");
    BOOST_TEST(j["vehicle"]["thrusters"].size() == 8u);
    BOOST_TEST(j["status"]["code"] == "ok");
  } else {
    BOOST_TEST(r.err.rfind("uuvsmc: run failed (", 0) == 0);
    BOOST_TEST(CountLines(r.err) == 1);
  }
}

BOOST_AUTO_TEST_CASE(a_scenario_names_its_vehicle_and_a_perturbed_plant) {
  ScratchDir dir("cli_vehicles_scenario");
  std::filesystem::create_directories(dir.path() / "s" / "v");
  Write(dir.path() / "s" / "v" / "rov.yaml", kGood);
  Write(dir.path() / "s" / "scen.yaml",
        "base: paper-s1\nname: mine\nt_end: 1\nvehicle: paper\nplant_vehicle: v/rov.yaml\n");
  // The scenario's plant file is relative to the scenario; --plant-vehicle overrides it.
  CliResult r = RunCli("simulate s/scen.yaml", dir.path());
  BOOST_TEST_MESSAGE(r.err);
  BOOST_TEST((r.exit_code == 0 || r.exit_code == 1));
  if (r.exit_code == 0) {
    const nlohmann::json j = nlohmann::json::parse(r.out);
    BOOST_TEST(j["vehicle"]["name"] == "paper");
    BOOST_TEST(j["plant_vehicle"]["name"] == "test-rov");
    BOOST_TEST(j["plant_vehicle"]["source"] == "s/v/rov.yaml");
  }

  Write(dir.path() / "p.yaml",
        "base: paper-s1\nname: pert\nt_end: 1\nplant_perturbation: {added_mass: 0.2, linear_damping: -0.1, "
        "quadratic_damping: 0.1, mass: 0.05}\n");
  r = RunCli("simulate p.yaml --vehicle paper", dir.path());
  BOOST_REQUIRE(r.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  BOOST_TEST(j["plant_vehicle"]["mass"] == 4187.5 * 1.05);
  BOOST_TEST(j["plant_vehicle"]["added_mass"][2][2] == 7471.75 * 1.2);
  BOOST_TEST(j["plant_vehicle"]["linear_damping"][0][0] == 3610.0 * 0.9);
  BOOST_TEST(j["plant_vehicle"]["perturbation"]["mass"] == 0.05);
  BOOST_TEST(j["vehicle"]["mass"] == 4187.5);
  // The mismatch changes the run: the tracking differs from the matched run's.
  const CliResult matched = RunCli("simulate paper-s1 --t-end 1", dir.path());
  BOOST_REQUIRE(matched.exit_code == 0);
  BOOST_TEST((nlohmann::json::parse(matched.out)["tracking"]["rmse"] != j["tracking"]["rmse"]));
  BOOST_TEST(nlohmann::json::parse(matched.out).count("plant_vehicle") == 0u);
}

BOOST_AUTO_TEST_CASE(each_bad_vehicle_is_exit_2_with_one_line_naming_the_field) {
  ScratchDir dir("cli_vehicles_bad");
  struct Case {
    std::string from, to, field;
  };
  const Case cases[] = {
      {"inertia: [0.3, 0.3, 0.4]", "inertia: [0.3, -0.3, 0.4]", "vehicle.inertia = min eigenvalue -0.3"},
      {"inertia: [0.3, 0.3, 0.4]", "inertia: [[0.3, 0.5, 0], [0.5, 0.3, 0], [0, 0, 0.4]]", "vehicle.inertia = "},
      {"added_mass: [5, 6, 15, 0.1, 0.1, 0.2]", "added_mass: [5, 6, -15, 0.1, 0.1, 0.2]", "vehicle.added_mass = "},
      {"linear_damping: [10, 10, 30,", "linear_damping: [10, -10, 30,", "vehicle.linear_damping(1,1) = -10"},
      {"quadratic_damping: [100,", "quadratic_damping: [-100,", "vehicle.quadratic_damping[0] = -100"},
      {"direction: [-1, 1, 0], min: -40, max: 50 }\n    - { position: [0.1, 0.2",
       "direction: [0, 0, 0], min: -40, max: 50 }\n    - { position: [0.1, 0.2",
       "vehicle.thrusters[3].direction = [0, 0, 0]"},
      {"direction: [1, 1, 0]", "direction: [.nan, 1, 0]", "vehicle.thrusters[1].direction[0] = .nan"},
      {"direction: [1, -1, 0], min: -40, max: 50", "direction: [1, -1, 0], min: 50, max: 50",
       "vehicle.thrusters[0].min = 50"},
      {"mass: 12.0", "mass: 12.0\n  colour: yellow", "vehicle.colour = (unknown key)"},
      {"mass: 12.0", "mass: 12.0\n  mass: 13.0", "vehicle.mass = 13.0: each key at most once"},
      {"mass: 12.0", "mass: twelve", "vehicle.mass = twelve: a number"},
      // All vertical thrusters at one point: no roll or pitch moment.
      {"position: [0.1, -0.2, 0]", "position: [0.1, 0.2, 0]", "vehicle.thrusters"},
  };
  int i = 0;
  for (const Case& c : cases) {
    BOOST_TEST_CONTEXT("case " << i << ": " << c.to) {
      const std::string name = "bad" + std::to_string(i++) + ".yaml";
      std::string text = Replace(kGood, c.from, c.to);
      if (c.field == "vehicle.thrusters") {  // the under-actuated case moves all four vertical thrusters together
        text = Replace(text, "position: [-0.1, 0.2, 0]", "position: [0.1, 0.2, 0]");
        text = Replace(text, "position: [-0.1, -0.2, 0]", "position: [0.1, 0.2, 0]");
      }
      Write(dir.path() / name, text);
      const CliResult r = RunCli("simulate paper-s1 --t-end 1 --vehicle " + name, dir.path());
      BOOST_TEST(r.exit_code == 2);
      BOOST_TEST(r.out.empty());
      BOOST_TEST(CountLines(r.err) == 1);
      BOOST_TEST(r.err.rfind("uuvsmc: " + c.field, 0) == 0, "stderr: " << r.err);
    }
  }
  // An unknown name, on each command that takes --vehicle.
  for (const std::string cmd : {"simulate paper-s1 --t-end 1", "verify", "tune --objective bound"}) {
    const CliResult r = RunCli(cmd + " --vehicle submarine", dir.path());
    BOOST_TEST(r.exit_code == 2);
    BOOST_TEST(r.err ==
               "uuvsmc: --vehicle = submarine: a built-in vehicle (paper, bluerov2-heavy) or a YAML vehicle file "
               "(.yaml, .yml)\n");
  }
  const CliResult show = RunCli("show vehicle submarine", dir.path());
  BOOST_TEST(show.exit_code == 2);
  BOOST_TEST(show.err ==
             "uuvsmc: NAME = submarine: a built-in vehicle (paper, bluerov2-heavy) or a YAML vehicle file "
             "(.yaml, .yml)\n");
}


BOOST_AUTO_TEST_CASE(the_committed_bluerov2_gains_meet_theorem_2_on_that_vehicle_and_fly_its_missions, *boost::unit_test::label("slow")) {
  // examples/bluerov2-heavy/gains.yaml (made by `tune --scenario bluerov2-helix`, its header says how): verify in
  // controller scope on the BlueROV2 re-checks every Theorem 2 condition with interval certificates (exit 0), and
  // on each BlueROV2 scenario the gains complete the run without saturating a thruster (the numbers of
  // docs/vehicles.md "Gains").
  ScratchDir dir("cli_vehicles_bluerov2_gains");
  const std::string gains = std::string(UUVSMC_SOURCE_DIR) + "/examples/bluerov2-heavy/gains.yaml";
  const CliResult v = RunCli("verify --mode audit --vehicle bluerov2-heavy --gains " + gains, dir.path());
  BOOST_TEST(v.exit_code == 0, v.err);
  for (const char* name : {"bluerov2-helix", "bluerov2-lawnmower", "bluerov2-waypoints"}) {
    const CliResult r = RunCli(std::string("simulate ") + name + " --gains " + gains + " --t-end 30", dir.path());
    BOOST_TEST_REQUIRE(r.exit_code == 0, name << r.err);
    const nlohmann::json j = nlohmann::json::parse(r.out);
    BOOST_TEST(j["vehicle"]["name"] == "bluerov2-heavy");
    BOOST_TEST(j["status"]["code"] == "ok");
    BOOST_TEST(j["thrust"]["saturation_fraction"].get<double>() == 0.0, name);
  }
}

BOOST_AUTO_TEST_SUITE_END()
