// Tests of VehicleParams: the paper's numbers (Sec. 5.1, docs/equations.md §3.1–3.2) and that every invalid field
// throws InputError naming it.
#include <boost/test/unit_test.hpp>

#include <functional>
#include <limits>
#include <string>

#include "uuvsmc/core/status.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"

namespace {

using uuvsmc::Matrix3;
using uuvsmc::Matrix6;
using uuvsmc::Vector3;
using uuvsmc::Vector6;
using uuvsmc::model::Vehicle;
using uuvsmc::model::VehicleParams;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Applies `mutate` to the paper's parameters and checks that both Validate() and the Vehicle constructor throw an
// InputError whose field() is `field` (or starts with it, for an indexed element) and whose what() names it.
void ExpectRejected(const std::function<void(VehicleParams&)>& mutate, const std::string& field) {
  BOOST_TEST_CONTEXT("field " << field) {
    VehicleParams p = VehicleParams::Paper();
    mutate(p);
    bool thrown = false;
    try {
      p.Validate();
    } catch (const uuvsmc::InputError& e) {
      thrown = true;
      BOOST_TEST(e.field().rfind(field, 0) == 0, "field() = " << e.field());
      BOOST_TEST(std::string(e.what()).find(field) != std::string::npos, "what() = " << e.what());
      BOOST_TEST(!e.allowed().empty());
    }
    BOOST_TEST(thrown);
    BOOST_CHECK_THROW(Vehicle{p}, uuvsmc::InputError);
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(vehicle_params)

BOOST_AUTO_TEST_CASE(paper_values) {
  const VehicleParams p = VehicleParams::Paper();
  BOOST_CHECK_NO_THROW(p.Validate());
  BOOST_TEST(p.mass == 4187.5);
  BOOST_TEST((p.inertia_cg == Matrix3(Vector3(2038.0, 3587.0, 3587.0).asDiagonal())));
  BOOST_TEST((p.r_g == Vector3::Zero()));
  BOOST_TEST((p.r_b == Vector3(0.0, 0.0, -0.493)));
  // W = B = m g = 41079.375 N (docs/equations.md §3.2 prints 41079.4).
  BOOST_TEST(p.weight == 41079.375, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(p.buoyancy == p.weight);
  Vector6 added;
  added << 3261.35, 4664.31, 7471.75, 1664.00, 4118.17, 3708.41;
  BOOST_TEST((p.added_mass == Matrix6(added.asDiagonal())));
  // Positive signs (docs/equations.md §3.1 [C]).
  BOOST_TEST((p.linear_damping.diagonal().array() > 0.0).all());
  BOOST_TEST(p.linear_damping(3, 3) == 9810.0);
  BOOST_TEST((p.linear_damping - Matrix6(p.linear_damping.diagonal().asDiagonal())).cwiseAbs().maxCoeff() == 0.0);
  BOOST_TEST(p.quadratic_damping[5] == 2085.52);
}

BOOST_AUTO_TEST_CASE(each_invalid_field_is_named) {
  ExpectRejected([](VehicleParams& p) { p.mass = 0.0; }, "vehicle.mass");
  ExpectRejected([](VehicleParams& p) { p.mass = -1.0; }, "vehicle.mass");
  ExpectRejected([](VehicleParams& p) { p.mass = kNan; }, "vehicle.mass");
  ExpectRejected([](VehicleParams& p) { p.inertia_cg(0, 1) = 10.0; }, "vehicle.inertia_cg");  // asymmetric
  ExpectRejected([](VehicleParams& p) { p.inertia_cg(2, 2) = -1.0; }, "vehicle.inertia_cg");  // indefinite
  ExpectRejected([](VehicleParams& p) { p.inertia_cg.setZero(); }, "vehicle.inertia_cg");     // singular
  ExpectRejected([](VehicleParams& p) { p.inertia_cg(1, 1) = kInf; }, "vehicle.inertia_cg");
  ExpectRejected(
      [](VehicleParams& p) {  // symmetric, positive diagonal, but indefinite
        p.inertia_cg(0, 1) = p.inertia_cg(1, 0) = 5000.0;
      },
      "vehicle.inertia_cg");
  ExpectRejected([](VehicleParams& p) { p.r_g.y() = kNan; }, "vehicle.r_g");
  ExpectRejected([](VehicleParams& p) { p.r_b.z() = -kInf; }, "vehicle.r_b");
  ExpectRejected([](VehicleParams& p) { p.weight = 0.0; }, "vehicle.weight");
  ExpectRejected([](VehicleParams& p) { p.weight = kInf; }, "vehicle.weight");
  ExpectRejected([](VehicleParams& p) { p.buoyancy = -5.0; }, "vehicle.buoyancy");
  ExpectRejected([](VehicleParams& p) { p.added_mass(0, 3) = 100.0; }, "vehicle.added_mass");  // asymmetric
  ExpectRejected([](VehicleParams& p) { p.added_mass(4, 4) = -4118.17; }, "vehicle.added_mass");
  ExpectRejected([](VehicleParams& p) { p.added_mass(2, 5) = kNan; }, "vehicle.added_mass");
  ExpectRejected([](VehicleParams& p) { p.linear_damping(2, 2) = -1.0; }, "vehicle.linear_damping");
  ExpectRejected([](VehicleParams& p) { p.linear_damping(0, 0) = kNan; }, "vehicle.linear_damping");
  ExpectRejected([](VehicleParams& p) { p.quadratic_damping[5] = -0.1; }, "vehicle.quadratic_damping");
  ExpectRejected([](VehicleParams& p) { p.quadratic_damping[1] = kInf; }, "vehicle.quadratic_damping");
}

BOOST_AUTO_TEST_CASE(boundary_values_are_accepted) {
  VehicleParams p = VehicleParams::Paper();
  p.added_mass.setZero();          // M_A = 0 is positive semi-definite
  p.linear_damping.setZero();      // D = 0 is allowed (an undamped model)
  p.quadratic_damping.setZero();
  p.buoyancy = 0.5 * p.weight;     // W ≠ B
  p.r_g = Vector3(0.1, -0.2, 0.3);
  BOOST_CHECK_NO_THROW(p.Validate());
  BOOST_CHECK_NO_THROW(Vehicle{p});
}

BOOST_AUTO_TEST_SUITE_END()
