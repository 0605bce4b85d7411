// The derivative of v̂_f that the closed loop hands the controller (SimOptions::vf_dot_feed). With ESHSMO
// sub-stepped, the right-hand side of the last sub-step is a sample of the ±β₂ sign chattering, aliased into a bias;
// the period average is what the sub-steps integrated. Checked against the observer's own trajectory.
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <vector>

#include "uuvsmc/control/fstsmc.hpp"
#include "uuvsmc/observer/eshsmo.hpp"
#include "uuvsmc/sim/closed_loop.hpp"
#include "uuvsmc/sim/log_sinks.hpp"

namespace {

/// Records the estimates the controller receives at every sample.
struct EstimateSink {
  std::vector<uuvsmc::signals::ObserverEstimate> received;
  void Begin(const uuvsmc::sim::RunInfo& info) { received.reserve(static_cast<std::size_t>(info.n_periods + 1)); }
  void OnSample(const uuvsmc::sim::SampleView& view) noexcept { received.push_back(view.input.estimate); }
  void End(const uuvsmc::sim::RunStatus& /*status*/) noexcept {}
};

std::vector<uuvsmc::signals::ObserverEstimate> Run(int substeps, uuvsmc::sim::SimOptions::VfDotFeed feed) {
  const uuvsmc::model::Vehicle vehicle(uuvsmc::model::VehicleParams::Paper());
  const auto layout = uuvsmc::model::ThrusterLayout::Paper();
  uuvsmc::scenario::Scenario s = uuvsmc::scenario::FindBuiltinScenario("paper-s2");
  s.t_end = 2.0;
  s.observer_substeps = substeps;
  uuvsmc::sim::SimOptions o;
  o.integrator = uuvsmc::sim::IntegratorKind::kRk4;
  o.vf_dot_feed = feed;
  uuvsmc::control::Fstsmc c(vehicle, uuvsmc::control::FstsmcGains{});
  uuvsmc::observer::Eshsmo obs(vehicle, uuvsmc::observer::EshsmoGains{});
  EstimateSink sink;
  const auto r = uuvsmc::sim::RunClosedLoop(s, vehicle, layout, c, obs, o, sink);
  BOOST_REQUIRE(r.status.ok());
  BOOST_REQUIRE_EQUAL(sink.received.size(), 2001u);
  return sink.received;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(vf_dot_feed)

BOOST_AUTO_TEST_CASE(one_substep_both_feeds_are_the_observer_right_hand_side) {
  // Forward Euler over one step: v̂_f(t_k) − v̂_f(t_{k−1}) = Δt · RHS, so both feeds agree to rounding.
  using Feed = uuvsmc::sim::SimOptions::VfDotFeed;
  const auto avg = Run(1, Feed::kPeriodAverage);
  const auto last = Run(1, Feed::kLastSubstep);
  BOOST_REQUIRE_EQUAL(avg.size(), last.size());
  double worst = 0.0;
  for (std::size_t k = 1; k < avg.size(); ++k) {
    worst = std::max(worst, (avg[k].v_f_hat_dot - last[k].v_f_hat_dot).cwiseAbs().maxCoeff());
  }
  // |RHS| ≤ l₂|e| + β₂ + β₃∫… ≈ 20–30 m/s²; the difference quotient loses ~|v̂_f|·ε/Δt ≈ 1e-13 · 1e3.
  BOOST_TEST(worst < 1e-8);
}

BOOST_AUTO_TEST_CASE(sub_stepped_period_average_integrates_to_the_estimate_and_last_substep_does_not) {
  using Feed = uuvsmc::sim::SimOptions::VfDotFeed;
  const double dt = 1e-3;
  const auto avg = Run(10, Feed::kPeriodAverage);
  const auto last = Run(10, Feed::kLastSubstep);
  // Σ_k feed_k Δt over k = 1…N against v̂_f(t_N) − v̂_f(t_0), surge channel.
  double sum_avg = 0.0;
  double sum_last = 0.0;
  for (std::size_t k = 1; k < avg.size(); ++k) {
    sum_avg += avg[k].v_f_hat_dot[0] * dt;
    sum_last += last[k].v_f_hat_dot[0] * dt;
  }
  const double change_avg = avg.back().v_f_hat[0] - avg.front().v_f_hat[0];
  const double change_last = last.back().v_f_hat[0] - last.front().v_f_hat[0];
  BOOST_TEST(std::fabs(sum_avg - change_avg) < 1e-9);  // telescoping sum, rounding only
  // The last-sub-step samples do not integrate to the estimate's change: the sign chattering at the 1e-4 s
  // sub-step rate aliases into the 1e-3 s samples (β₂ = 20 m/s² per sample, over 2000 samples).
  BOOST_TEST(std::fabs(sum_last - change_last) > 0.1);
}

BOOST_AUTO_TEST_SUITE_END()
