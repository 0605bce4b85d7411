// Scenarios against the paper's formulas written out independently [Paper, Eq. (54), Sec. 5.3].
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <numbers>

#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/scenario_yaml.hpp"
#include "uuvsmc/scenario/scenario.hpp"

namespace {

using uuvsmc::Vector6;
using uuvsmc::scenario::FindBuiltinScenario;
constexpr double kPi = std::numbers::pi;
constexpr double kExact = 1e-12;  // same formula, rounding only

}  // namespace

BOOST_AUTO_TEST_SUITE(scenarios)

BOOST_AUTO_TEST_CASE(paper_s1_reference_is_eq_54_with_derivatives) {
  const auto& s = FindBuiltinScenario("paper-s1");
  for (double t : {0.0, 1.3, 37.0, 149.9}) {
    const auto ref = s.reference->Evaluate(t);
    // [Paper, Eq. (54)]: x_d = 5 sin(0.05 t), y_d = 5 cos(0.05 t), z_d = 0.05 t, angles 0.
    BOOST_TEST(std::fabs(ref.eta_d[0] - 5.0 * std::sin(0.05 * t)) < kExact);
    BOOST_TEST(std::fabs(ref.eta_d[1] - 5.0 * std::cos(0.05 * t)) < kExact);
    BOOST_TEST(std::fabs(ref.eta_d[2] - 0.05 * t) < kExact);
    BOOST_TEST(ref.eta_d.tail<3>().norm() == 0.0);
    // Derivatives against central differences of the evaluated reference (h = 1e-4: error O(h²·|x'''|) ~ 1e-11).
    const double h = 1e-4;
    const auto ref_p = s.reference->Evaluate(t + h);
    const auto ref_m = s.reference->Evaluate(t - h);
    const Vector6 d_fd = (ref_p.eta_d - ref_m.eta_d) / (2 * h);
    const Vector6 dd_fd = (ref_p.eta_d_dot - ref_m.eta_d_dot) / (2 * h);
    BOOST_TEST((d_fd - ref.eta_d_dot).norm() < 1e-9);
    BOOST_TEST((dd_fd - ref.eta_d_ddot).norm() < 1e-9);
  }
  // η(0) = [−5, 8, 0.5, −2°, 2°, 2°] (angles in degrees, docs/equations.md §8.1).
  BOOST_TEST(s.eta0[0] == -5.0);
  BOOST_TEST(s.eta0[1] == 8.0);
  BOOST_TEST(s.eta0[2] == 0.5);
  BOOST_TEST(std::fabs(s.eta0[3] + 2.0 * kPi / 180.0) < kExact);
  BOOST_TEST(std::fabs(s.eta0[5] - 2.0 * kPi / 180.0) < kExact);
}

BOOST_AUTO_TEST_CASE(paper_s2_current_and_disturbance_match_the_printed_formulas) {
  const auto& s = FindBuiltinScenario("paper-s2");
  for (double t : {0.0, 2.5, 41.0, 120.0}) {
    const double a = 0.05 * t;
    const Vector6 vf = s.current.Evaluate(t);
    BOOST_TEST(std::fabs(vf[0] - 0.3 * std::sin(a + kPi / 3)) < kExact);
    BOOST_TEST(std::fabs(vf[1] - 0.3 * std::sin(a + kPi / 3)) < kExact);
    BOOST_TEST(vf.tail<4>().norm() == 0.0);
    // τ_D as printed [Paper, Sec. 5.3] (docs/equations.md §8.3), with cos written as cos.
    Vector6 expected;
    expected << std::cos(a + kPi / 3) * std::sin(a), std::cos(a + kPi / 4) * std::cos(a),
        std::cos(a + kPi / 6) * std::sin(a + kPi / 4), std::cos(a + kPi / 3) * std::cos(a + kPi / 10),
        std::sin(a) * std::sin(a + kPi / 3), std::sin(a + kPi / 3) * std::cos(a);
    expected *= 1000.0;
    BOOST_TEST((s.disturbance.Evaluate(t) - expected).norm() < 1e-9);
  }
}

BOOST_AUTO_TEST_CASE(all_builtins_validate_and_names_are_unique) {
  const auto& all = uuvsmc::scenario::BuiltinScenarios();
  // the paper's five, demo-line, demo-waypoints, demo-lawnmower and the three BlueROV2 scenarios
  BOOST_TEST(all.size() == 11u);
  for (std::size_t i = 0; i < all.size(); ++i) {
    BOOST_CHECK_NO_THROW(all[i].Validate());
    for (std::size_t j = i + 1; j < all.size(); ++j) BOOST_TEST(all[i].name != all[j].name);
  }
  BOOST_CHECK_THROW((void)FindBuiltinScenario("paper-s3"), uuvsmc::InputError);
}

BOOST_AUTO_TEST_CASE(yaml_scenario_overrides_a_base_and_converts_degrees) {
  const auto s = uuvsmc::io::ParseScenarioYaml(
      "base: paper-s1\nname: short\nt_end: 12.5\neta0: [1, 2, 3, 10, -20, 30]\n"
      "current: { offset: [0.1, 0, 0, 0, 0, 0] }\n",
      "test");
  BOOST_TEST(s.name == "short");
  BOOST_TEST(s.t_end == 12.5);
  const auto* helix = dynamic_cast<const uuvsmc::scenario::HelixPath*>(s.reference.get());
  BOOST_TEST_REQUIRE(helix != nullptr);
  BOOST_TEST(helix->radius() == 5.0);  // from the base
  BOOST_TEST(std::fabs(s.eta0[4] + 20.0 * kPi / 180.0) < kExact);
  BOOST_TEST(s.current.Evaluate(3.0)[0] == 0.1);
  const auto r = uuvsmc::io::ParseScenarioYaml("name: r\nangle_unit: rad\neta0: [0, 0, 0, 0.1, 0.2, 0.3]\n", "t");
  BOOST_TEST(r.eta0[5] == 0.3);
}

BOOST_AUTO_TEST_CASE(yaml_errors_name_the_key) {
  const std::pair<const char*, const char*> cases[] = {
      {"name: a\nt_end: abc\n", "t_end"},
      {"name: a\neta0: [1, 2, 3]\n", "eta0"},
      {"name: a\nreference: { kind: circle }\n", "reference.kind"},
      {"name: a\ncurrent: { gain: 1 }\n", "current.gain"},
      {"name: a\ndt: 0\n", "dt"},
      {"name: a\neta0: [0, 0, 0, 0, 95, 0]\n", "eta0"},  // θ beyond the Euler singularity
      {"t_end: 5\n", "name"},
      {"name: a\nobserver_substeps: 2.5\n", "observer_substeps"},
      {"[1, 2]", "test"},
  };
  for (const auto& [text, field] : cases) {
    BOOST_TEST_CONTEXT(text) {
      try {
        (void)uuvsmc::io::ParseScenarioYaml(text, "test");
        BOOST_ERROR("no InputError");
      } catch (const uuvsmc::InputError& e) {
        BOOST_TEST(std::string(e.what()).find(field) != std::string::npos, e.what());
      }
    }
  }
}

namespace {

/// The message of the InputError that ParseScenarioYaml throws for `text`.
std::string ScenarioError(const std::string& text) {
  try {
    (void)uuvsmc::io::ParseScenarioYaml(text, "s.yaml");
  } catch (const uuvsmc::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

BOOST_AUTO_TEST_CASE(yaml_pitch_limit_is_exact_in_the_unit_written) {
  const std::string deg = "a pitch with |theta| < 89 deg (ZYX Euler angles are singular at +-90 deg)";
  BOOST_TEST(ScenarioError("name: a\neta0: [0, 0, 0, 0, 89, 0]\n") == "eta0[4] = 89: " + deg);
  BOOST_TEST(ScenarioError("name: a\neta0: [0, 0, 0, 0, -89, 0]\n") == "eta0[4] = -89: " + deg);
  BOOST_TEST(ScenarioError("name: a\nreference: {center: [0, 0, 0, 0, -89, 0]}\n") ==
             "reference.center[4] = -89: " + deg);
  const auto s = uuvsmc::io::ParseScenarioYaml("name: a\neta0: [0, 0, 0, 0, 88.999999, 0]\n", "s.yaml");
  BOOST_TEST(s.eta0[4] == 88.999999 * (std::numbers::pi / 180.0));
  // In rad the limit is DegToRad(89) = 89 pi / 180 rounded once: 1.5533430342749535; the double below it passes.
  BOOST_TEST(ScenarioError("name: a\nangle_unit: rad\neta0: [0, 0, 0, 0, -1.5533430342749535, 0]\n") ==
             "eta0[4] = -1.5533430342749535: a pitch with |theta| < 89 deg = 1.5533430342749535 rad (angle_unit rad; "
             "ZYX Euler angles are singular at +-90 deg)");
  BOOST_TEST(ScenarioError("name: a\nangle_unit: rad\neta0: [0, 0, 0, 0, 1.5533430342749532, 0]\n") == "(no error)");
}

BOOST_AUTO_TEST_CASE(yaml_dt_limits_are_those_of_the_cli) {
  BOOST_TEST(ScenarioError("name: a\ndt: 1e-6\nt_end: 1\n") == "(no error)");
  BOOST_TEST(ScenarioError("name: a\ndt: 9.99e-7\nt_end: 1\n") ==
             "scenario.dt = 9.99e-07: a control period in [1e-6, 1] s");
  BOOST_TEST(ScenarioError("name: a\ndt: 5e-324\n") == "scenario.dt = 5e-324: a control period in [1e-6, 1] s");
  BOOST_TEST(ScenarioError("name: a\ndt: 1\nt_end: 1\n") == "(no error)");
  BOOST_TEST(ScenarioError("name: a\ndt: 1.0000000000000002\nt_end: 2\n") ==
             "scenario.dt = 1.0000000000000002: a control period in [1e-6, 1] s");
  BOOST_TEST(ScenarioError("name: a\nobserver_substeps: 10001\n") ==
             "observer_substeps = 10001: an integer in [1, 10000]");
}

BOOST_AUTO_TEST_CASE(yaml_keys_once_one_document_plain_names_utf8) {
  BOOST_TEST(ScenarioError("name: a\nreference: {radius: 1, radius: 2}\n") ==
             "reference.radius = 2: each key at most once");
  BOOST_TEST(ScenarioError("name: a\nt_end: 1\nt_end: 2\n") == "t_end = 2: each key at most once");
  BOOST_TEST(ScenarioError("name: a\n...\n---\nname: b\n") ==
             "s.yaml = a second YAML document at line 4: a YAML mapping of scenario keys (one YAML document, no "
             "second ---)");
  BOOST_TEST(ScenarioError("name: a\ncurrent: {{x: 1}: 2}\n") ==
             "current = a mapping (a key): keys must be plain names");
  BOOST_TEST(ScenarioError("name: a\nt_end: {x: 1}\n") == "t_end = a mapping: a number");
  BOOST_TEST(ScenarioError("") == "s.yaml = null: a YAML mapping of scenario keys");
  // Text that is not UTF-8 is refused whole, before yaml-cpp sees it (tests/io/fuzz_findings_test.cpp).
  BOOST_TEST(ScenarioError("name: \"a\xff\"\n") == "s.yaml = text with bytes that are not UTF-8: YAML text in UTF-8");
  BOOST_TEST(ScenarioError("name: a\ndescription: \"\xc0\xaf\"\n") ==
             "s.yaml = text with bytes that are not UTF-8: YAML text in UTF-8");
  BOOST_TEST(ScenarioError("name: a\nbase: paper-s9\n") ==
             "base = paper-s9: a built-in scenario: one of paper-s1, paper-s1-noise, paper-s2, pool-heading-depth, "
             "pool-station-keeping, demo-line, demo-waypoints, demo-lawnmower, bluerov2-helix, bluerov2-lawnmower, "
             "bluerov2-waypoints");
  BOOST_TEST(ScenarioError("name: a\nobserver: kalman\n") == "observer = kalman: one of eshsmo, ffteso, none");
}

BOOST_AUTO_TEST_SUITE_END()
