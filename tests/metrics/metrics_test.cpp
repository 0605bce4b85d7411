// Metrics against closed forms: RMSE of a sinusoid, the settling time of an exponential, a mean.
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <numbers>

#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/metrics/metrics.hpp"

namespace {

using uuvsmc::metrics::ComputeThrust;
using uuvsmc::metrics::ComputeTracking;
using uuvsmc::metrics::ConvergenceTime;
using uuvsmc::sim::LogRow;

std::vector<LogRow> MakeLog(double dt, int n, auto error_of_t) {
  std::vector<LogRow> log(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    log[static_cast<std::size_t>(k)].t = k * dt;
    log[static_cast<std::size_t>(k)].error = error_of_t(k * dt);
  }
  return log;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(metrics)

BOOST_AUTO_TEST_CASE(convergence_time_of_an_exponential_is_ln_of_the_band) {
  // e(t) = e0 exp(−t/τ): |e| ≤ b|e0| from t_c = τ ln(1/b) on; sampled at dt, t_c is the first sample after it.
  const double dt = 1e-3;
  const double tau = 2.0;
  std::vector<double> t, e;
  for (int k = 0; k <= 30000; ++k) {
    t.push_back(k * dt);
    e.push_back(-3.0 * std::exp(-k * dt / tau));
  }
  for (double band : {0.02, 0.05}) {
    const auto tc = ConvergenceTime(t, e, band);
    BOOST_REQUIRE(tc.has_value());
    BOOST_TEST(std::fabs(*tc - tau * std::log(1.0 / band)) <= dt);
  }
  // A signal that leaves the band again later: the last exit counts.
  e[25000] = 1.0;
  BOOST_TEST(std::fabs(*ConvergenceTime(t, e, 0.02) - 25.001) < 1e-9);
  // Not settled at the end, or no initial error: not defined.
  e.back() = 2.0;
  BOOST_TEST(!ConvergenceTime(t, e, 0.02).has_value());
  e.front() = 0.0;
  BOOST_TEST(!ConvergenceTime(t, e, 0.02).has_value());
}

BOOST_AUTO_TEST_CASE(rmse_of_a_sinusoid_and_steady_state_mean) {
  // e_x = A sin(ωt) over whole periods: RMSE = A/√2; angles are reported in degrees.
  const double dt = 1e-3;
  const double a = 0.4;
  const double w = 2.0 * std::numbers::pi;  // period 1 s, 10 periods
  auto log = MakeLog(dt, 10000, [&](double t) {
    uuvsmc::Vector6 e = uuvsmc::Vector6::Zero();
    e[0] = a * std::sin(w * t);
    e[5] = uuvsmc::DegToRad(1.0) + 0.0 * t;  // constant 1°
    e[2] = t < 5.0 ? 1.0 : 0.25;             // steady state over the last half: 0.25
    return e;
  });
  const auto m = ComputeTracking(log, uuvsmc::metrics::MetricsOptions{});
  BOOST_TEST(std::fabs(m.rmse[0] - a / std::sqrt(2.0)) < 1e-9);
  BOOST_TEST(std::fabs(m.rmse[5] - 1.0) < 1e-9);
  BOOST_TEST(std::fabs(m.steady_state_error[2] - 0.25) < 1e-12);
  BOOST_TEST(std::fabs(m.final_error[5] - 1.0) < 1e-9);
}

BOOST_AUTO_TEST_CASE(thrust_indices) {
  // u₁ alternates ±100 N every sample for 1 s at dt = 0.01: total variation 200 N per step × 99 steps / 1 s;
  // energy ∫u² dt = 100² × 1 s; thruster 2 saturated in 25 of 100 samples.
  const double dt = 0.01;
  std::vector<LogRow> log(100);
  for (int k = 0; k < 100; ++k) {
    auto& r = log[static_cast<std::size_t>(k)];
    r.t = k * dt;
    r.u = uuvsmc::ThrusterVector::Zero(8);
    r.u[0] = (k % 2 == 0) ? 100.0 : -100.0;
    r.saturated_mask = k < 25 ? 0x2 : 0;
  }
  const auto m = ComputeThrust(log, dt);
  BOOST_TEST(std::fabs(m.total_variation_per_s[0] - 200.0 * 99) < 1e-9);
  BOOST_TEST(m.total_variation_per_s[1] == 0.0);
  BOOST_TEST(std::fabs(m.energy - 1e4) < 1e-6);
  BOOST_TEST(m.saturation_fraction == 0.25);
}

BOOST_AUTO_TEST_CASE(options_are_validated) {
  uuvsmc::metrics::MetricsOptions o;
  o.settling_band = 0.0;
  BOOST_CHECK_THROW(o.Validate(), uuvsmc::InputError);
  o = {};
  o.steady_state_fraction = 1.5;
  BOOST_CHECK_THROW(o.Validate(), uuvsmc::InputError);
}

BOOST_AUTO_TEST_CASE(compute_tracking_validates_its_options) {
  // Where the options enter the library: a band outside (0, 1) is an InputError naming it, not a silent result.
  const auto log = MakeLog(1e-3, 100, [](double) { return uuvsmc::Vector6::Constant(1.0); });
  uuvsmc::metrics::MetricsOptions o;
  o.settling_band_alt = 1.0;
  try {
    (void)ComputeTracking(log, o);
    BOOST_FAIL("no InputError");
  } catch (const uuvsmc::InputError& e) {
    BOOST_TEST(e.field() == "metrics.settling_band_alt");
  }
}

BOOST_AUTO_TEST_SUITE_END()
