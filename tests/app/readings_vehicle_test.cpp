// The readings text (app::ReadingsSummary) states the facts of the vehicle that ran: the paper's registers 10, 11
// and 14 ("W = B = m g", "rebuilt from Table 1") only for the built-in paper vehicle; for the BlueROV2 Heavy its W
// and B, checked against von Benzon et al. 2022, Table A1 (m = 13.5 kg, g = 9.82 m/s², ρ = 1000 kg/m³,
// ∇ = 0.0134 m³) written out here.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_cli.hpp"
#include "uuvsmc/app/experiment.hpp"
#include "uuvsmc/io/vehicle_yaml.hpp"
#include "uuvsmc/scenario/scenario.hpp"

namespace {

using uuvsmc::test::RunCli;
using uuvsmc::test::ScratchDir;

/// The number after the first occurrence of `key` in `text` (e.g. "W = ").
double NumberAfter(const std::string& text, const std::string& key) {
  const std::size_t at = text.find(key);
  BOOST_TEST_REQUIRE(at != std::string::npos, "no '" << key << "' in: " << text);
  return std::stod(text.substr(at + key.size()));
}

constexpr double kRovWeight = 13.5 * 9.82;              // W = m g, N
constexpr double kRovBuoyancy = 1000.0 * 9.82 * 0.0134;  // B = ρ g ∇, N

}  // namespace

BOOST_AUTO_TEST_SUITE(readings_vehicle)

BOOST_AUTO_TEST_CASE(a_bluerov2_run_reads_its_own_weight_and_buoyancy_not_the_papers_claim) {
  ScratchDir dir("readings_rov");
  const auto r = RunCli("simulate demo-line --vehicle bluerov2-heavy --t-end 0.05 --out run", dir.path());
  BOOST_TEST_REQUIRE(r.exit_code == 0, "stderr: " << r.err);
  std::ifstream f(dir.path() / "run" / "metrics.json");
  const nlohmann::json j = nlohmann::json::parse(f);
  const std::string readings = j.at("settings").at("readings").get<std::string>();
  BOOST_TEST(readings.find("vehicle bluerov2-heavy (built-in): ") != std::string::npos, readings);
  BOOST_TEST(std::fabs(NumberAfter(readings, "W = ") - kRovWeight) <= 1e-9 * kRovWeight);
  BOOST_TEST(std::fabs(NumberAfter(readings, "B = ") - kRovBuoyancy) <= 1e-9 * kRovBuoyancy);
  BOOST_TEST(readings.find("thruster matrix B of vehicle bluerov2-heavy: 8 thrusters") != std::string::npos);
  // None of the paper vehicle's readings.
  BOOST_TEST(readings.find("W = B = m g") == std::string::npos);
  BOOST_TEST(readings.find("Table 1") == std::string::npos);
  BOOST_TEST(readings.find("register 10") == std::string::npos);
  BOOST_TEST(readings.find("register 14") == std::string::npos);
}

BOOST_AUTO_TEST_CASE(a_mismatched_plant_is_read_with_its_own_weight_and_buoyancy) {
  uuvsmc::app::Experiment ex;
  ex.scenario = uuvsmc::scenario::FindBuiltinScenario("paper-s1");
  ex.plant_vehicle = uuvsmc::io::ResolveVehicle("bluerov2-heavy", "--plant-vehicle");
  const std::string readings = uuvsmc::app::ReadingsSummary(ex);
  // The nominal model is the paper's: its readings stay; the plant's line is the BlueROV2's.
  BOOST_TEST(readings.find("W = B = m g (register 10, 11)") != std::string::npos);
  const std::size_t plant = readings.find("plant: vehicle bluerov2-heavy: ");
  BOOST_TEST_REQUIRE(plant != std::string::npos, readings);
  const std::string line = readings.substr(plant);
  BOOST_TEST(std::fabs(NumberAfter(line, "W = ") - kRovWeight) <= 1e-9 * kRovWeight);
  BOOST_TEST(std::fabs(NumberAfter(line, "B = ") - kRovBuoyancy) <= 1e-9 * kRovBuoyancy);
  // Without a mismatch there is no plant line.
  uuvsmc::app::Experiment same;
  same.scenario = ex.scenario;
  BOOST_TEST(uuvsmc::app::ReadingsSummary(same).find("plant:") == std::string::npos);
}

BOOST_AUTO_TEST_CASE(the_papers_claims_follow_the_vehicles_numbers_not_its_name) {
  uuvsmc::app::Experiment ex;
  ex.scenario = uuvsmc::scenario::FindBuiltinScenario("paper-s1");
  BOOST_TEST(uuvsmc::app::ReadingsSummary(ex).find("W = B = m g") != std::string::npos);
  // Still named "paper", but 1 % more buoyant: W = B no longer holds and the readings say what the vehicle has.
  ex.vehicle.vehicle.params.buoyancy = 1.01 * ex.vehicle.vehicle.params.weight;
  const std::string readings = uuvsmc::app::ReadingsSummary(ex);
  BOOST_TEST(readings.find("W = B = m g") == std::string::npos, readings);
  const double w = 4187.5 * 9.81;  // m g of Sec. 5.1
  BOOST_TEST(std::fabs(NumberAfter(readings, "W = ") - w) <= 1e-12 * w);
  BOOST_TEST(std::fabs(NumberAfter(readings, "B = ") - 1.01 * w) <= 1e-12 * w);
}

BOOST_AUTO_TEST_SUITE_END()
