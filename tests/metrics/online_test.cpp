// metrics::OnlineMetricsSink (metrics/online.hpp) against ComputeTracking / ComputeObserver / ComputeThrust on the
// FullLog of the same run (one run, both sinks fed by a TeeSink). Every online sum takes the same values in the
// same order as the batch functions, so the tolerance is zero: every metric must be bit-identical.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "uuvsmc/control/fstsmc.hpp"
#include "uuvsmc/metrics/metrics.hpp"
#include "uuvsmc/metrics/online.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/observer/eshsmo.hpp"
#include "uuvsmc/observer/observer.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/closed_loop.hpp"
#include "test_controllers.hpp"

namespace uuvsmc::metrics {
namespace {

const model::Vehicle& PaperVehicle() {
  static const model::Vehicle kVehicle(model::VehicleParams::Paper());
  return kVehicle;
}

void CheckSame(const Array6& online, const Array6& batch, const char* what) {
  for (int i = 0; i < 6; ++i) {
    BOOST_TEST(online[i].has_value() == batch[i].has_value(), what << " DOF " << i);
    if (online[i] && batch[i]) BOOST_TEST(*online[i] == *batch[i], what << " DOF " << i);
  }
}

/// One run of FSTSMC with `observer_name` on `scenario`; the online metrics (stride `every`) against the batch
/// metrics of the rows every `every`-th sample. Returns the batch tracking metrics for further checks.
TrackingMetrics CompareOnlineWithBatch(const scenario::Scenario& s, const std::string& observer_name, int every) {
  const model::ThrusterLayout layout = model::ThrusterLayout::Paper();
  const MetricsOptions options;
  const bool with_observer = observer_name != "none";
  sim::DecimatedLog log(every);
  OnlineMetricsSink online(options, with_observer, every);
  sim::TeeSink<sim::DecimatedLog, OnlineMetricsSink> both(log, online);
  control::Fstsmc c(PaperVehicle(), control::FstsmcGains{});
  sim::RunResult r;
  if (with_observer) {
    observer::Eshsmo obs(PaperVehicle(), observer::EshsmoGains{});
    r = sim::RunClosedLoop(s, PaperVehicle(), layout, c, obs, sim::SimOptions{}, both);
  } else {
    observer::NoObserver obs;
    r = sim::RunClosedLoop(s, PaperVehicle(), layout, c, obs, sim::SimOptions{}, both);
  }
  BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
  BOOST_TEST_REQUIRE(online.samples() == static_cast<long>(log.rows().size()));
  const RunMetrics m = online.metrics();
  const TrackingMetrics t = ComputeTracking(log.rows(), options);
  const ThrustMetrics th = ComputeThrust(log.rows(), s.dt * every);
  BOOST_TEST(m.tracking.rmse == t.rmse);
  BOOST_TEST(m.tracking.steady_state_error == t.steady_state_error);
  BOOST_TEST(m.tracking.final_error == t.final_error);
  CheckSame(m.tracking.convergence_time, t.convergence_time, "convergence time");
  CheckSame(m.tracking.convergence_time_alt, t.convergence_time_alt, "convergence time (alt band)");
  BOOST_TEST(m.thrust.saturation_fraction == th.saturation_fraction);
  BOOST_TEST(m.thrust.total_variation_per_s == th.total_variation_per_s);
  BOOST_TEST(m.thrust.energy == th.energy);
  BOOST_TEST(m.observer.has_value() == with_observer);
  if (with_observer && m.observer) {
    const ObserverMetrics o = ComputeObserver(log.rows(), PaperVehicle().mass_matrix());
    BOOST_TEST(m.observer->current_rmse == o.current_rmse);
    BOOST_TEST(m.observer->disturbance_rmse == o.disturbance_rmse);
    BOOST_TEST(m.observer->disturbance_rmse_force == o.disturbance_rmse_force);
    BOOST_TEST(o.current_rmse.maxCoeff() > 0.0);  // the observer ran: the comparison is not of zeros
  }
  return t;
}

using uuvsmc::test::NanAfterController;

}  // namespace

BOOST_AUTO_TEST_SUITE(online_metrics)

BOOST_AUTO_TEST_CASE(paper_s1_fstsmc_online_equals_the_full_log_metrics, *boost::unit_test::label("slow")) {
  const scenario::Scenario s = scenario::FindBuiltinScenario("paper-s1");
  const TrackingMetrics t = CompareOnlineWithBatch(s, "none", 1);
  // The comparison covers defined convergence times (paper-s1 settles in every position DOF).
  for (int i = 0; i < 3; ++i) BOOST_TEST(t.convergence_time[i].has_value());
}

BOOST_AUTO_TEST_CASE(paper_s2_eshsmo_online_equals_the_full_log_metrics, *boost::unit_test::label("slow")) {
  const scenario::Scenario s = scenario::FindBuiltinScenario("paper-s2");
  CompareOnlineWithBatch(s, "eshsmo", 1);
}

BOOST_AUTO_TEST_CASE(with_a_stride_online_equals_the_decimated_log_metrics) {
  // The tuner's convention (docs/tuning.md): every 5th sample, the thrust indices with dt·5.
  scenario::Scenario s = scenario::FindBuiltinScenario("paper-s2");
  s.t_end = 20.0;
  CompareOnlineWithBatch(s, "eshsmo", 5);
}

BOOST_AUTO_TEST_CASE(online_convergence_time_equals_the_backward_scan) {
  // Hand-made histories with exits and re-entries, a last sample outside, e(0) = 0 and a single sample.
  const std::vector<std::vector<double>> histories = {
      {1.0, 0.5, 0.04, 0.06, 0.01, 0.0},   // re-exit at k = 3: t_c = t_4
      {-2.0, 0.05, 0.09, 0.2, 0.08},       // band 0.1: last exit at k = 3, t_c = t_4
      {1.0, 0.01, 0.01, 0.5},              // last sample outside: undefined
      {0.0, 1.0, 0.0},                     // e(0) = 0: undefined
      {3.0},                               // one sample, outside its own band: undefined
      {1.0, -0.049, 0.049, -0.049},        // in the band from k = 1
  };
  for (const double band : {0.05, 0.1}) {
    for (const std::vector<double>& e : histories) {
      std::vector<double> t(e.size());
      OnlineConvergence online;
      online.Reset(band);
      for (std::size_t k = 0; k < e.size(); ++k) {
        t[k] = 0.25 * static_cast<double>(k);
        online.Add(t[k], e[k]);
      }
      const std::optional<double> batch = ConvergenceTime(t, e, band);
      BOOST_TEST(online.value().has_value() == batch.has_value());
      if (online.value() && batch) BOOST_TEST(*online.value() == *batch);
    }
  }
  // Against the hand derivation for the first history at 5 %: the last sample outside 0.05 is k = 3 (0.06).
  OnlineConvergence c;
  c.Reset(0.05);
  for (int k = 0; k < 6; ++k) c.Add(0.25 * k, histories[0][static_cast<std::size_t>(k)]);
  BOOST_TEST(c.value().value_or(-1.0) == 1.0);
}

BOOST_AUTO_TEST_CASE(a_stopped_run_has_no_steady_state_window) {
  // A controller that fails (NaN) from t = 0.5 s stops a 1 s run after samples k = 0 … 499 of 1001: the window of
  // the complete run was never reached, so the steady-state error is NaN; the other metrics are the samples'.
  scenario::Scenario s = scenario::FindBuiltinScenario("paper-s1");
  s.t_end = 1.0;
  OnlineMetricsSink online(MetricsOptions{});
  sim::FullLog log;
  sim::TeeSink<sim::FullLog, OnlineMetricsSink> both(log, online);
  NanAfterController c{0.4995};
  observer::NoObserver obs;
  const sim::RunResult r =
      sim::RunClosedLoop(s, PaperVehicle(), model::ThrusterLayout::Paper(), c, obs, sim::SimOptions{}, both);
  BOOST_TEST(!r.status.ok());
  BOOST_TEST(online.samples() == 500);
  BOOST_TEST_REQUIRE(log.rows().size() == 500u);
  const RunMetrics m = online.metrics();
  for (int i = 0; i < 6; ++i) BOOST_TEST(std::isnan(m.tracking.steady_state_error[i]));
  const TrackingMetrics t = ComputeTracking(log.rows(), MetricsOptions{});
  BOOST_TEST(m.tracking.rmse == t.rmse);
  BOOST_TEST(m.tracking.final_error == t.final_error);
  BOOST_TEST(m.thrust.energy == ComputeThrust(log.rows(), s.dt).energy);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace uuvsmc::metrics
