// The tracking objective's terms (src/tune/tracking.cpp) are computed online by a log sink. They must equal, bit
// for bit, the terms of the decimated log (every 5th sample) that the evaluator kept before, recomputed here from
// a DecimatedLog(5) of the same run with the former formulas (docs/tuning.md).
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <optional>

#include "tune/tracking.hpp"
#include "uuvsmc/control/fstsmc.hpp"
#include "uuvsmc/metrics/metrics.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/observer/eshsmo.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/closed_loop.hpp"
#include "uuvsmc/tune/tune.hpp"

namespace uuvsmc::tune {

BOOST_AUTO_TEST_SUITE(tracking_sink)

BOOST_AUTO_TEST_CASE(online_terms_equal_the_terms_of_the_decimated_log) {
  scenario::Scenario s = scenario::FindBuiltinScenario("paper-s2");  // ESHSMO, saturating start
  s.t_end = 10.0;
  const TrackingWeights w;
  const control::FstsmcGains gains;
  const std::optional<TrackingTerms> online = SimulateTracking(s, gains, w);
  BOOST_TEST_REQUIRE(online.has_value());

  // The same run (RK4, one step per period, the paper's observer gains) into a DecimatedLog(5).
  const model::Vehicle vehicle(model::VehicleParams::Paper());
  const model::ThrusterLayout layout = model::ThrusterLayout::Paper();
  sim::SimOptions o;
  o.integrator = sim::IntegratorKind::kRk4;
  o.rk4_substeps = 1;
  control::Fstsmc c(vehicle, gains);
  observer::Eshsmo obs(vehicle, observer::EshsmoGains{});
  sim::DecimatedLog log(kTrackingLogStride);
  const sim::RunResult r = sim::RunClosedLoop(s, vehicle, layout, c, obs, o, log);
  BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
  BOOST_TEST_REQUIRE(log.rows().size() == 2001u);
  const double dt = s.dt * kTrackingLogStride;
  TrackingTerms t;
  double smooth = 0.0;
  for (const sim::LogRow& row : log.rows()) {
    for (int i = 0; i < kDof; ++i) {
      const double e2 = row.error[i] * row.error[i];
      t.rmse[i] += e2;
      t.itse[i] += row.t * e2 * dt;
    }
    // The paper's symmetric form σ((max|u| − u_max)/w_σ), which the general excess over [min_i, max_i] equals bit
    // for bit when every min = −max = −u_max.
    const double peak = model::Allocate(layout, row.tau_command).u_command.cwiseAbs().maxCoeff();
    smooth += 1.0 / (1.0 + std::exp(-(peak - layout.max_thrust().maxCoeff()) / w.saturation_width));
  }
  const double n = static_cast<double>(log.rows().size());
  for (int i = 0; i < kDof; ++i) t.rmse[i] = std::sqrt(t.rmse[i] / n);
  const metrics::ThrustMetrics thrust = metrics::ComputeThrust(log.rows(), dt);
  BOOST_TEST(online->rmse == t.rmse);
  BOOST_TEST(online->itse == t.itse);
  BOOST_TEST(online->smooth_saturation == smooth / n);
  BOOST_TEST(online->total_variation == model::ThrustSum(thrust.total_variation_per_s));
  BOOST_TEST(online->saturation_fraction == thrust.saturation_fraction);
  BOOST_TEST(online->smooth_saturation > 0.0);  // the saturating start is in the window
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace uuvsmc::tune
