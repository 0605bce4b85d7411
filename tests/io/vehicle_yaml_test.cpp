// The vehicle file (io/vehicle_yaml.hpp, docs/vehicles.md): a written vehicle reads back to the same doubles (full
// matrices, random values with all 17 significant digits, a rotated inertia), the defaults of the optional keys,
// the normalisation of a non-unit thruster direction, and the messages of the document-level errors.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <random>
#include <string>

#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/vehicle_yaml.hpp"
#include "uuvsmc/model/bluerov2_heavy.hpp"

namespace {

using uuvsmc::Matrix6;
using uuvsmc::Vector3;
using uuvsmc::Vector6;
using uuvsmc::io::ParseVehicleYaml;
using uuvsmc::io::VehicleFile;
using uuvsmc::io::VehicleToYaml;

std::string FieldOf(const std::string& text) {
  try {
    (void)ParseVehicleYaml(text, "test");
  } catch (const uuvsmc::InputError& e) {
    return e.field();
  }
  return "(accepted)";
}

void ExpectSame(const VehicleFile& a, const VehicleFile& b) {
  BOOST_TEST(a.name == b.name);
  BOOST_TEST(a.description == b.description);
  BOOST_TEST(a.params.mass == b.params.mass);
  BOOST_TEST((a.params.inertia_cg == b.params.inertia_cg));
  BOOST_TEST((a.params.r_g == b.params.r_g));
  BOOST_TEST((a.params.r_b == b.params.r_b));
  BOOST_TEST(a.params.gravity == b.params.gravity);
  BOOST_TEST(a.params.weight == b.params.weight);
  BOOST_TEST(a.params.buoyancy == b.params.buoyancy);
  BOOST_TEST((a.params.added_mass == b.params.added_mass));
  BOOST_TEST((a.params.linear_damping == b.params.linear_damping));
  BOOST_TEST((a.params.quadratic_damping == b.params.quadratic_damping));
  BOOST_TEST((a.layout.configuration() == b.layout.configuration()));
  BOOST_TEST((a.layout.pseudo_inverse() == b.layout.pseudo_inverse()));
}

}  // namespace

BOOST_AUTO_TEST_SUITE(vehicle_yaml)

BOOST_AUTO_TEST_CASE(built_ins_round_trip_exactly) {
  for (const char* name : {"paper", "bluerov2-heavy"}) {
    const VehicleFile v = uuvsmc::io::BuiltinVehicle(name, "--vehicle");
    const std::string text = VehicleToYaml(v);
    ExpectSame(ParseVehicleYaml(text, "test"), v);
    BOOST_TEST((VehicleToYaml(ParseVehicleYaml(text, "test")) == text));
  }
}

BOOST_AUTO_TEST_CASE(generated_full_vehicles_round_trip_exactly) {
  std::mt19937 rng(8020041);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int k = 0; k < 100; ++k) {
    VehicleFile v = uuvsmc::io::BuiltinVehicle("bluerov2-heavy", "--vehicle");
    v.name = "gen-" + std::to_string(k);
    v.description = "with \"quotes\" and a backslash \\";
    uuvsmc::Matrix3 a;
    for (int i = 0; i < 9; ++i) a(i / 3, i % 3) = n(rng);
    v.params.inertia_cg = 0.1 * (a * a.transpose() + uuvsmc::Matrix3::Identity());
    v.params.inertia_cg = (0.5 * (v.params.inertia_cg + v.params.inertia_cg.transpose())).eval();
    Matrix6 b;
    for (int i = 0; i < 36; ++i) b(i / 6, i % 6) = n(rng);
    v.params.added_mass = b * b.transpose();
    v.params.added_mass = (0.5 * (v.params.added_mass + v.params.added_mass.transpose())).eval();
    v.params.linear_damping = b * b.transpose() + 0.3 * (b - b.transpose());  // dissipative, not symmetric
    v.params.r_g = Vector3(n(rng), n(rng), n(rng)) * 0.01;
    v.params.weight = 100.0 + n(rng);
    v.params.gravity = 9.8 + 0.01 * n(rng);
    BOOST_REQUIRE_NO_THROW(v.params.Validate());
    const std::string text = VehicleToYaml(v);
    BOOST_TEST_CONTEXT("vehicle " << k) { ExpectSame(ParseVehicleYaml(text, "test"), v); }
  }
}

BOOST_AUTO_TEST_CASE(defaults_and_normalised_directions) {
  std::string text = VehicleToYaml(uuvsmc::io::BuiltinVehicle("bluerov2-heavy", "--vehicle"));
  // Drop weight, buoyancy and g: W = m · 9.81, B = W.
  for (const char* key : {"  g: ", "  weight: ", "  buoyancy: "}) {
    const std::size_t at = text.find(key);
    BOOST_REQUIRE(at != std::string::npos);
    text.erase(at, text.find('\n', at) + 1 - at);
  }
  // A direction of length 2 is divided by its length.
  const std::string unit = "direction: [0, 0, -1]";
  const std::size_t at = text.find(unit);
  BOOST_REQUIRE(at != std::string::npos);
  text.replace(at, unit.size(), "direction: [0, 0, -2]");
  const VehicleFile v = ParseVehicleYaml(text, "test");
  BOOST_TEST(v.params.weight == 13.5 * 9.81);
  BOOST_TEST(v.params.buoyancy == v.params.weight);
  BOOST_TEST(v.params.gravity == 9.81);
  const VehicleFile builtin = uuvsmc::io::BuiltinVehicle("bluerov2-heavy", "--vehicle");
  BOOST_TEST((v.layout.configuration() == builtin.layout.configuration()));
}

BOOST_AUTO_TEST_CASE(document_errors_name_what_is_wrong) {
  BOOST_TEST(FieldOf("") == "test");
  BOOST_TEST(FieldOf("- 1\n- 2\n") == "test");
  BOOST_TEST(FieldOf("vehicles: {}\n") == "vehicles");
  BOOST_TEST(FieldOf("vehicle: 3\n") == "vehicle");
  BOOST_TEST(FieldOf("vehicle: {name: x}\n") == "vehicle.mass");
  BOOST_TEST(FieldOf("vehicle: {name: x}\n---\nvehicle: {}\n") == "test");
  std::string text = VehicleToYaml(uuvsmc::io::BuiltinVehicle("paper", "--vehicle"));
  const std::size_t at = text.find("inertia: [2038, 3587, 3587]");
  BOOST_REQUIRE(at != std::string::npos);
  BOOST_TEST(FieldOf(std::string(text).replace(at, 27, "inertia: [2038, 3587]")) == "vehicle.inertia");
  BOOST_TEST(FieldOf(std::string(text).replace(at, 27, "inertia: [[1, 0, 0], [0, 1], [0, 0, 1]]")) ==
             "vehicle.inertia[1]");
  BOOST_TEST(FieldOf(std::string(text).replace(at, 27, "inertia: [[1, 2, 0], [0, 1, 0], [0, 0, 1]]")) ==
             "vehicle.inertia");  // not symmetric
}

BOOST_AUTO_TEST_SUITE_END()
