// VerifyOptions::Validate and ObserverChannelOptions::Validate: the defaults pass; each out-of-range field is an
// InputError that names it, raised where the options enter the library (VerifyGains, RunVerification,
// CompareObserverChannelWithBounds); and FailingRequiredChecks lists exactly the required checks that
// AllRequiredHold does not count as holding.
#include <boost/test/unit_test.hpp>

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "uuvsmc/core/status.hpp"
#include "uuvsmc/verify/check.hpp"
#include "uuvsmc/verify/matrices.hpp"
#include "uuvsmc/verify/reduced_sim.hpp"
#include "uuvsmc/verify/verify.hpp"

namespace {

namespace verify = uuvsmc::verify;

/// The field of the InputError that f throws ("" if it throws none).
std::string FieldOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const uuvsmc::InputError& e) {
    return e.field();
  }
  return "";
}

verify::Check MakeCheck(std::string id, bool required, bool holds, verify::Certificate certificate) {
  verify::Check c;
  c.id = std::move(id);
  c.required = required;
  c.holds = holds;
  c.certificate = certificate;
  return c;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(verify_options)

BOOST_AUTO_TEST_CASE(verify_options_name_the_bad_field) {
  BOOST_CHECK_NO_THROW(verify::VerifyOptions{}.Validate());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<std::function<void(verify::VerifyOptions&)>, std::string>> cases{
      {[](verify::VerifyOptions& o) { o.assumptions.weights.lambda1 = 0.0; }, "verify.assumptions.weights.lambda1"},
      {[](verify::VerifyOptions& o) { o.assumptions.weights.lambda2 = -1.0; }, "verify.assumptions.weights.lambda2"},
      {[](verify::VerifyOptions& o) { o.assumptions.lipschitz = -0.1; }, "verify.assumptions.lipschitz"},
      {[&](verify::VerifyOptions& o) { o.assumptions.xdot2_bound = nan; }, "verify.assumptions.xdot2_bound"},
      {[](verify::VerifyOptions& o) { o.assumptions.sgn_integral_bound = -1.0; },
       "verify.assumptions.sgn_integral_bound"},
      {[](verify::VerifyOptions& o) { o.assumptions.e2_bound_assumed = -0.1; }, "verify.assumptions.e2_bound_assumed"},
      {[](verify::VerifyOptions& o) { o.assumptions.gamma_dot_bound = -0.05; }, "verify.assumptions.gamma_dot_bound"},
      {[](verify::VerifyOptions& o) { o.assumptions.kappa_fraction = 1.0; }, "verify.assumptions.kappa_fraction"},
      {[](verify::VerifyOptions& o) { o.identity_rel_tolerance = 0.0; }, "verify.identity_rel_tolerance"},
      {[](verify::VerifyOptions& o) { o.reduced_loop_dt = 0.5; }, "verify.reduced_loop_dt"},
      {[&](verify::VerifyOptions& o) { o.initial.tracking_error[4] = nan; }, "verify.initial.tracking_error[4]"},
      {[&](verify::VerifyOptions& o) { o.initial.observer_e2[11] = nan; }, "verify.initial.observer_e2[11]"},
  };
  for (const auto& [spoil, field] : cases) {
    verify::VerifyOptions o;
    spoil(o);
    BOOST_TEST(FieldOf([&] { o.Validate(); }) == field);
    BOOST_TEST(FieldOf([&] { (void)verify::VerifyGains({}, {}, o); }) == field);
    BOOST_TEST(FieldOf([&] { (void)verify::RunVerification({}, {}, o); }) == field);
  }
  // The boundary values the checks' own tests use stay valid: L_k = 0 and W = 0.
  verify::VerifyOptions o;
  o.assumptions.lipschitz = 0.0;
  o.assumptions.sgn_integral_bound = 0.0;
  BOOST_CHECK_NO_THROW(o.Validate());
}

BOOST_AUTO_TEST_CASE(observer_channel_options_name_the_bad_field) {
  BOOST_CHECK_NO_THROW(verify::ObserverChannelOptions{}.Validate());
  const std::vector<std::pair<std::function<void(verify::ObserverChannelOptions&)>, std::string>> cases{
      {[](verify::ObserverChannelOptions& o) { o.dt = 0.0; }, "observer_channel.dt"},
      {[](verify::ObserverChannelOptions& o) { o.e2_bound = -1.0; }, "observer_channel.e2_bound"},
      {[](verify::ObserverChannelOptions& o) { o.lipschitz = -1.0; }, "observer_channel.lipschitz"},
      {[](verify::ObserverChannelOptions& o) { o.xdot2_amplitude = -1.0; }, "observer_channel.xdot2_amplitude"},
      {[](verify::ObserverChannelOptions& o) { o.xdot2_frequency = 0.0; }, "observer_channel.xdot2_frequency"},
      {[](verify::ObserverChannelOptions& o) { o.kappa_fraction = 0.0; }, "observer_channel.kappa_fraction"},
      {[](verify::ObserverChannelOptions& o) { o.t2_horizon_cap = 0.0; }, "observer_channel.t2_horizon_cap"},
  };
  for (const auto& [spoil, field] : cases) {
    verify::ObserverChannelOptions o;
    spoil(o);
    BOOST_TEST(FieldOf([&] { o.Validate(); }) == field);
    BOOST_TEST(FieldOf([&] { (void)verify::CompareObserverChannelWithBounds({}, o, {verify::Vector2(0.01, 0.0)}); }) ==
               field);
  }
  // ē = 0 is a valid (false) hypothesis: the simulation tests use it to see a violated assumption flagged.
  verify::ObserverChannelOptions o;
  o.e2_bound = 0.0;
  BOOST_CHECK_NO_THROW(o.Validate());
}

BOOST_AUTO_TEST_CASE(failing_required_checks_are_those_all_required_hold_rejects) {
  using verify::Certificate;
  const std::vector<verify::Check> checks{
      MakeCheck("a", true, true, Certificate::kAgreed),          // holds
      MakeCheck("b", true, true, Certificate::kNotApplicable),   // holds (no re-check exists)
      MakeCheck("c", true, true, Certificate::kDisagree),        // fails: contradicted
      MakeCheck("d", true, true, Certificate::kUndecided),       // fails: left open
      MakeCheck("e", true, false, Certificate::kAgreed),         // fails
      MakeCheck("f", false, false, Certificate::kAgreed),        // not required
  };
  const std::vector<const verify::Check*> failing = verify::FailingRequiredChecks(checks);
  BOOST_TEST_REQUIRE(failing.size() == 3u);
  BOOST_TEST(failing[0]->id == "c");
  BOOST_TEST(failing[1]->id == "d");
  BOOST_TEST(failing[2]->id == "e");
  BOOST_TEST(!verify::AllRequiredHold(checks));
  const std::vector<verify::Check> passing(checks.begin(), checks.begin() + 2);
  BOOST_TEST(verify::FailingRequiredChecks(passing).empty());
  BOOST_TEST(verify::AllRequiredHold(passing));
}

BOOST_AUTO_TEST_SUITE_END()
