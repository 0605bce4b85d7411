// What the CVODE and ARKODE plant tests (plant_test.cpp, arkode_plant_test.cpp) share: the smooth open-loop
// manoeuvre, a disturbance that overflows, and the check that a SUNDIALS plant survives a move.
#pragma once

#include <boost/test/unit_test.hpp>

#include <cfloat>
#include <utility>

#include "uuvsmc/core/math.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/plant.hpp"

namespace uuvsmc::sim::plant_fixtures {

inline const model::Vehicle& PaperVehicle() {
  static const model::Vehicle kVehicle(model::VehicleParams::Paper());
  return kVehicle;
}

// A smooth open-loop manoeuvre that exercises every term of (6) + (8) without any input jump: a constant held
// wrench, a gentle sinusoidal environmental wrench, a slowly varying current, and an initial state with all six
// velocities and all three angles non-zero. No thruster saturation is involved (the wrench is given directly).
inline PlantModel SmoothManoeuvre(const model::Vehicle& vehicle = PaperVehicle()) {
  scenario::Signal6 current;
  current.amplitude << 0.2, -0.1, 0.05, 0.0, 0.0, 0.0;
  current.frequency.setConstant(0.3);
  current.phase << 0.0, 0.5, 1.0, 0.0, 0.0, 0.0;
  scenario::Signal6 disturbance;
  disturbance.amplitude << 2000.0, 1500.0, 1000.0, 500.0, 800.0, 1000.0;
  disturbance.frequency << 0.7, 0.9, 0.5, 1.1, 0.6, 0.8;
  disturbance.phase << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6;
  return PlantModel(vehicle, current, disturbance);
}

inline const Vector6 kHeldWrench = (Vector6() << 500.0, -300.0, 200.0, 100.0, -150.0, 250.0).finished();

inline Vector12 SmoothInitialState() {
  Vector12 x0;
  x0 << 0.0, 0.0, 0.0, DegToRad(10.0), DegToRad(-5.0), DegToRad(20.0), 0.5, -0.2, 0.1, 0.05, -0.05, 0.1;
  return x0;
}

// No current, and τ_E,x(t) = DBL_MAX + DBL_MAX sin(t): finite (and enormous) at t = 0, +inf for t > 1e-16, so that
// the right-hand side refuses every evaluation after the first.
inline PlantModel OverflowingDisturbance() {
  scenario::Signal6 disturbance;
  disturbance.offset[0] = DBL_MAX;
  disturbance.amplitude[0] = DBL_MAX;
  disturbance.frequency[0] = 1.0;
  return PlantModel(PaperVehicle(), scenario::Signal6{}, disturbance);
}

// The solver's user data points into the wrapper's heap block, so moving the wrapper (by construction, then by
// assignment) must not change a result: the moved plant must agree exactly with a witness that never moved.
template <typename Plant>
void CheckSurvivesAMove() {
  const PlantModel model = SmoothManoeuvre();
  const SimOptions o;
  Plant original(model, o);
  Plant witness(model, o);
  for (Plant* p : {&original, &witness}) {
    BOOST_REQUIRE(p->Reset(0.0, SmoothInitialState()).ok());
    BOOST_REQUIRE(p->BeginPeriod(kHeldWrench, 0.5).ok());
    BOOST_REQUIRE(p->AdvanceTo(0.25).ok());
  }
  Plant moved(std::move(original));
  Plant assigned(model, o);
  BOOST_REQUIRE(moved.AdvanceTo(0.5).ok());
  BOOST_REQUIRE(witness.AdvanceTo(0.5).ok());
  BOOST_TEST((moved.state() - witness.state()).cwiseAbs().maxCoeff() == 0.0);
  assigned = std::move(moved);
  BOOST_REQUIRE(assigned.BeginPeriod(kHeldWrench, 1.0).ok());
  BOOST_REQUIRE(witness.BeginPeriod(kHeldWrench, 1.0).ok());
  BOOST_REQUIRE(assigned.AdvanceTo(1.0).ok());
  BOOST_REQUIRE(witness.AdvanceTo(1.0).ok());
  BOOST_TEST((assigned.state() - witness.state()).cwiseAbs().maxCoeff() == 0.0);
  BOOST_TEST(assigned.stats().steps == witness.stats().steps);
}

}  // namespace uuvsmc::sim::plant_fixtures
