// The tracking objective simulates the vehicle it is given (`uuvsmc tune --vehicle`): the evaluator's RMSE on the
// BlueROV2 Heavy equals the RMSE recomputed from a DecimatedLog(5) of the library's run on that vehicle, and differs
// from the paper vehicle's.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <optional>

#include "tune/tracking.hpp"
#include "uuvsmc/control/fstsmc.hpp"
#include "uuvsmc/model/bluerov2_heavy.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/observer/observer.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/closed_loop.hpp"
#include "uuvsmc/tune/tune.hpp"

namespace uuvsmc::tune {

BOOST_AUTO_TEST_SUITE(tracking_vehicle)

BOOST_AUTO_TEST_CASE(the_evaluator_simulates_the_given_vehicle) {
  scenario::Scenario s = scenario::FindBuiltinScenario("paper-s1");  // no observer
  s.t_end = 2.0;
  const control::FstsmcGains gains;
  const model::VehicleParams rov = model::VehicleParams::BlueRov2Heavy();
  TrackingEvaluator evaluator(s, TrackingWeights{}, rov, model::BlueRov2HeavyThrusters());
  const std::optional<TrackingTerms> terms = evaluator.Simulate(gains);
  BOOST_TEST_REQUIRE(terms.has_value());

  const model::Vehicle vehicle(rov);
  const model::ThrusterLayout layout = model::BlueRov2HeavyThrusters();
  sim::SimOptions o;
  o.integrator = sim::IntegratorKind::kRk4;
  o.rk4_substeps = 1;
  control::Fstsmc c(vehicle, gains);
  observer::NoObserver none;
  sim::DecimatedLog log(kTrackingLogStride);
  const sim::RunResult r = sim::RunClosedLoop(s, vehicle, layout, c, none, o, log);
  BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
  Vector6 rmse = Vector6::Zero();
  for (const sim::LogRow& row : log.rows()) rmse += row.error.cwiseProduct(row.error);
  rmse = (rmse / static_cast<double>(log.rows().size())).cwiseSqrt();
  BOOST_TEST((terms->rmse == rmse));

  const std::optional<TrackingTerms> paper = SimulateTracking(s, gains, TrackingWeights{});
  BOOST_TEST_REQUIRE(paper.has_value());
  BOOST_TEST((paper->rmse != terms->rmse));
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace uuvsmc::tune
