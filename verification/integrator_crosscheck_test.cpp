// The reproduction's metrics do not depend on the integrator: CVODE (adaptive Adams, rtol 1e-10) and fixed-step
// RK4 (4 sub-steps per 1 ms period, local error O(h⁵) with h = 0.25 ms) integrate the same hybrid loop; the plant
// state they hand the digital controller at each sample differs by far less than the metrics' printed digits.
#include <boost/test/unit_test.hpp>
#include <cmath>

#include "uuvsmc/app/experiment.hpp"

namespace {

using uuvsmc::app::Experiment;
using uuvsmc::app::ExperimentResult;

Experiment Make(const char* scenario, const char* observer, uuvsmc::sim::IntegratorKind kind, double rtol) {
  Experiment ex;
  ex.scenario = uuvsmc::scenario::FindBuiltinScenario(scenario);
  ex.scenario.t_end = 30.0;  // covers the transient and the convergence times of Tables 2 and 3 (≤ 10 s)
  ex.controller = "fstsmc";
  ex.observer = observer;
  ex.options.integrator = kind;
  ex.options.rtol = rtol;
  ex.options.atol = rtol * 1e-2;
  ex.options.rk4_substeps = 4;
  return ex;
}

/// Largest relative difference of the RMSE and convergence-time vectors, relative to max(|a|, floor).
double MetricsDistance(const ExperimentResult& a, const ExperimentResult& b) {
  double worst = 0.0;
  for (int i = 0; i < 6; ++i) {
    const double ra = a.metrics.tracking.rmse[i];
    const double rb = b.metrics.tracking.rmse[i];
    worst = std::max(worst, std::fabs(ra - rb) / std::max(std::fabs(ra), 1e-6));
    const auto& ta = a.metrics.tracking.convergence_time[static_cast<std::size_t>(i)];
    const auto& tb = b.metrics.tracking.convergence_time[static_cast<std::size_t>(i)];
    BOOST_REQUIRE(ta.has_value() == tb.has_value());
    if (ta) worst = std::max(worst, std::fabs(*ta - *tb) / std::max(*ta, 1e-3));
  }
  return worst;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(integrator_crosscheck)

BOOST_AUTO_TEST_CASE(paper_s1_metrics_agree_between_cvode_and_rk4) {
  const auto cvode = uuvsmc::app::RunExperiment(Make("paper-s1", "none", uuvsmc::sim::IntegratorKind::kCvode, 1e-10));
  const auto rk4 = uuvsmc::app::RunExperiment(Make("paper-s1", "none", uuvsmc::sim::IntegratorKind::kRk4, 1e-10));
  BOOST_REQUIRE(cvode.run.status.ok());
  BOOST_REQUIRE(rk4.run.status.ok());
  // Both errors are ≲ 1e-9 relative on the state; the closed loop does not amplify them (it is contracting after
  // the 0.2 s saturated start), and a convergence time moves by at most one 1 ms sample: 1e-3 / 8 s ≈ 1.3e-4.
  const double d = MetricsDistance(cvode, rk4);
  BOOST_TEST_MESSAGE("CVODE vs RK4 metrics distance " << d);
  BOOST_TEST(d < 2e-4);
}

BOOST_AUTO_TEST_CASE(paper_s2_metrics_agree_between_cvode_and_rk4) {
  const auto cvode =
      uuvsmc::app::RunExperiment(Make("paper-s2", "eshsmo", uuvsmc::sim::IntegratorKind::kCvode, 1e-10));
  const auto rk4 = uuvsmc::app::RunExperiment(Make("paper-s2", "eshsmo", uuvsmc::sim::IntegratorKind::kRk4, 1e-10));
  BOOST_REQUIRE(cvode.run.status.ok());
  BOOST_REQUIRE(rk4.run.status.ok());
  const double d = MetricsDistance(cvode, rk4);
  BOOST_TEST_MESSAGE("CVODE vs RK4 metrics distance " << d);
  BOOST_TEST(d < 2e-4);
  // The observation RMSEs of Table 3, too (sign chattering of ESHSMO makes them the most sensitive numbers).
  for (int i = 0; i < 2; ++i) {
    const double a = cvode.metrics.observer->current_rmse[i];
    const double b = rk4.metrics.observer->current_rmse[i];
    BOOST_TEST(std::fabs(a - b) / a < 1e-2);
  }
}

BOOST_AUTO_TEST_CASE(paper_s1_metrics_have_converged_in_the_tolerance) {
  const auto loose = uuvsmc::app::RunExperiment(Make("paper-s1", "none", uuvsmc::sim::IntegratorKind::kCvode, 1e-6));
  const auto tight = uuvsmc::app::RunExperiment(Make("paper-s1", "none", uuvsmc::sim::IntegratorKind::kCvode, 1e-10));
  BOOST_REQUIRE(loose.run.status.ok());
  // rtol 1e-6 already gives the metrics to better than 1e-3 relative: the reproduction's default 1e-8 is converged.
  const double d = MetricsDistance(loose, tight);
  BOOST_TEST_MESSAGE("rtol 1e-6 vs 1e-10 metrics distance " << d);
  BOOST_TEST(d < 1e-3);
}

BOOST_AUTO_TEST_SUITE_END()
