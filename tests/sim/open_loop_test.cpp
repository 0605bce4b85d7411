// Open-loop runs (control/open_loop.hpp, docs/scenarios.md "Open-loop runs"): a constant surge wrench from rest
// tends to the closed-form terminal speed; a step schedule switches at the first sample at or after its time; a
// thruster schedule is clipped and applied as B u (an independent matrix product here); a CSV table interpolates
// linearly between rows (hand numbers); a thruster schedule of the wrong width is refused before the run.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <unistd.h>

#include "uuvsmc/core/schedule.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/scenario_yaml.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/registry/gain_set.hpp"
#include "uuvsmc/registry/registry.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/closed_loop.hpp"

namespace uuvsmc {
namespace {

using signals::Schedule;

std::shared_ptr<const Schedule> Steps(Schedule::Target target, std::vector<double> times,
                                      std::vector<ThrusterVector> values) {
  auto s = std::make_shared<Schedule>();
  s->target = target;
  s->form = times.size() == 1 ? Schedule::Form::kConstant : Schedule::Form::kSteps;
  s->times = std::move(times);
  s->values = std::move(values);
  s->field = "open_loop.test";
  return s;
}

ThrusterVector Values(std::initializer_list<double> v) {
  ThrusterVector out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (const double x : v) out[i++] = x;
  return out;
}

/// An open-loop run of the paper vehicle: no current, disturbance or noise (the Scenario defaults), RK4.
sim::RunResult Run(const std::shared_ptr<const Schedule>& schedule, double t_end, double dt) {
  scenario::Scenario s;
  s.name = "open-loop-test";
  s.t_end = t_end;
  s.dt = dt;
  s.open_loop = schedule;
  sim::SimOptions o;
  o.integrator = sim::IntegratorKind::kRk4;
  const model::Vehicle vehicle(model::VehicleParams::Paper());
  return registry::RunClosedLoop("open_loop", "none", registry::GainSet{}, s, vehicle,
                                 model::ThrusterLayout::Paper(), o);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(open_loop)

BOOST_AUTO_TEST_CASE(constant_surge_wrench_reaches_the_closed_form_terminal_speed) {
  const model::VehicleParams p = model::VehicleParams::Paper();
  const double f = 2000.0;  // N
  const double d_l = p.linear_damping(0, 0);
  const double d_n = p.quadratic_damping[0];
  // d_L u + d_N u² = F for u > 0: the positive root of the quadratic.
  const double u_inf = (-d_l + std::sqrt(d_l * d_l + 4.0 * d_n * f)) / (2.0 * d_n);
  // Near u∞ the error decays as exp(−t/T), T = (m + X_u̇) / (d_L + 2 d_N u∞); 25 T leave exp(−25) ≈ 1.4e-11.
  const double time_constant = (p.mass + p.added_mass(0, 0)) / (d_l + 2.0 * d_n * u_inf);
  const double t_end = std::ceil(25.0 * time_constant);
  BOOST_TEST_MESSAGE("u_inf = " << u_inf << " m/s, T = " << time_constant << " s, t_end = " << t_end << " s");
  const sim::RunResult r =
      Run(Steps(Schedule::Target::kWrench, {0.0}, {Values({f, 0.0, 0.0, 0.0, 0.0, 0.0})}), t_end, 1e-3);
  BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
  const sim::LogRow& last = r.log.back();
  BOOST_TEST(std::fabs(last.v_r[0] - u_inf) <= 1e-6 * u_inf, last.v_r[0] << " vs " << u_inf);
  double other = 0.0;
  for (const sim::LogRow& row : r.log) {
    other = std::max({other, row.v_r.tail<5>().cwiseAbs().maxCoeff(), row.eta.tail<5>().cwiseAbs().maxCoeff()});
  }
  BOOST_TEST(other <= 1e-9);  // the other DOFs stay at rest: only round-off of B B⁺ τ reaches them
  BOOST_TEST(last.eta[0] > 0.5 * u_inf * t_end);  // it did move forward
}

BOOST_AUTO_TEST_CASE(a_step_schedule_switches_at_the_first_sample_at_or_after_its_time) {
  const double dt = 1e-3;
  const std::vector<double> times{0.0, 0.0105, 0.02};
  const std::vector<ThrusterVector> values{Values({100.0, 0.0, 0.0, 0.0, 0.0, 0.0}),
                                           Values({-50.0, 20.0, 0.0, 0.0, 0.0, 5.0}),
                                           Values({0.0, 0.0, 300.0, 10.0, -10.0, 0.0})};
  const sim::RunResult r = Run(Steps(Schedule::Target::kWrench, times, values), 0.05, dt);
  BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
  BOOST_TEST_REQUIRE(r.log.size() == 51U);
  int switches_seen = 0;
  for (std::size_t k = 0; k < r.log.size(); ++k) {
    const double t = static_cast<double>(k) * dt;
    std::size_t expected = 0;  // the last step whose time is at or before the sample
    for (std::size_t i = 0; i < times.size(); ++i) {
      if (times[i] <= t) expected = i;
    }
    const Vector6 want = values[expected].head<6>();
    BOOST_TEST((r.log[k].tau_command - want).cwiseAbs().maxCoeff() == 0.0, "row " << k);
    BOOST_TEST((r.log[k].tau_applied - want).cwiseAbs().maxCoeff() <= 1e-9 * want.cwiseAbs().maxCoeff(), "row " << k);
    if (k > 0 && r.log[k].tau_command != r.log[k - 1].tau_command) ++switches_seen;
  }
  // By hand: 0.0105 s falls between samples 10 and 11; 0.02 s is sample 20.
  BOOST_TEST(r.log[10].tau_command[0] == 100.0);
  BOOST_TEST(r.log[11].tau_command[0] == -50.0);
  BOOST_TEST(r.log[19].tau_command[2] == 0.0);
  BOOST_TEST(r.log[20].tau_command[2] == 300.0);
  BOOST_TEST(switches_seen == 2);
}

BOOST_AUTO_TEST_CASE(a_thruster_schedule_is_clipped_and_applied_as_b_u) {
  const model::ThrusterLayout layout = model::ThrusterLayout::Paper();  // ±3600 N each
  const std::vector<ThrusterVector> values{Values({1000.0, -4000.0, 3600.0, 5000.0, 0.0, -100.0, 200.0, -3599.0}),
                                           Values({-3700.0, 10.0, 20.0, 30.0, 3601.0, -40.0, 50.0, 60.0})};
  const sim::RunResult r = Run(Steps(Schedule::Target::kThrusters, {0.0, 0.005}, values), 0.01, 1e-3);
  BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
  const ConfigurationMatrix& b = layout.configuration();
  for (std::size_t k = 0; k < r.log.size(); ++k) {
    const ThrusterVector& command = values[k < 5 ? 0 : 1];
    double want[6] = {0, 0, 0, 0, 0, 0};
    double want_command[6] = {0, 0, 0, 0, 0, 0};
    unsigned mask = 0;
    for (int i = 0; i < 8; ++i) {
      const double clipped = std::clamp(command[i], -3600.0, 3600.0);
      if (clipped != command[i]) mask |= 1U << i;
      BOOST_TEST(r.log[k].u[i] == clipped, "row " << k << " thruster " << i);
      for (int j = 0; j < 6; ++j) {
        want[j] += b(j, i) * clipped;
        want_command[j] += b(j, i) * command[i];
      }
    }
    BOOST_TEST(r.log[k].saturated_mask == mask, "row " << k);
    for (int j = 0; j < 6; ++j) {
      BOOST_TEST(std::fabs(r.log[k].tau_applied[j] - want[j]) <= 1e-9 * 3600.0, "row " << k << " dof " << j);
      BOOST_TEST(std::fabs(r.log[k].tau_command[j] - want_command[j]) <= 1e-9 * 5000.0, "row " << k << " dof " << j);
    }
  }
  BOOST_TEST(r.log[0].saturated_mask == 0b1010U);   // thrusters 1 and 3 clipped
  BOOST_TEST(r.log[5].saturated_mask == 0b10001U);  // thrusters 0 and 4 clipped
}

BOOST_AUTO_TEST_CASE(a_thruster_schedule_of_the_wrong_width_is_refused_before_the_run) {
  auto s = std::make_shared<Schedule>(*Steps(Schedule::Target::kThrusters, {0.0}, {Values({1, 2, 3, 4, 5, 6})}));
  s->field = "open_loop.thrusters.constant";
  try {
    (void)Run(s, 0.01, 1e-3);
    BOOST_FAIL("an 8-thruster vehicle took 6 thruster commands");
  } catch (const InputError& e) {
    BOOST_TEST(e.field() == "open_loop.thrusters.constant");
    BOOST_TEST(std::string(e.what()) ==
               "open_loop.thrusters.constant = 6 values: 8 values, one per thruster of the vehicle");
  }
}

BOOST_AUTO_TEST_CASE(a_table_interpolates_linearly_between_rows_and_holds_the_last) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("uuvsmc_open_loop_table_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "tables");
  {
    std::ofstream(dir / "tables" / "wrench.csv") << "t,X,Y,Z,K,M,N\n0,0,0,0,0,0,0\n2,100,0,-50,0,0,10\n"
                                                    "4,100,40,-50,0,0,10\n";
    std::ofstream(dir / "s.yaml") << "name: table-test\ndt: 0.01\nt_end: 5\nopen_loop: {wrench: {table: "
                                     "tables/wrench.csv}}\n";
  }
  const scenario::Scenario s = io::LoadScenarioYaml(dir / "s.yaml", "SCENARIO");
  std::filesystem::remove_all(dir);
  BOOST_TEST_REQUIRE(static_cast<bool>(s.open_loop));
  BOOST_TEST(s.default_controller == "open_loop");
  BOOST_TEST(s.default_observer == "none");
  const Schedule& table = *s.open_loop;
  BOOST_TEST(table.times.size() == 3U);
  // Hand numbers: t = 0.5 is a quarter of the first interval, t = 3 half of the second, t = 5 after the last.
  std::size_t index = 0;
  ThrusterVector v;
  table.Evaluate(0.5, &index, &v);
  BOOST_TEST(v[0] == 25.0);
  BOOST_TEST(v[2] == -12.5);
  BOOST_TEST(v[5] == 2.5);
  table.Evaluate(3.0, &index, &v);
  BOOST_TEST(v[0] == 100.0);
  BOOST_TEST(v[1] == 20.0);
  BOOST_TEST(v[2] == -50.0);
  table.Evaluate(5.0, &index, &v);
  BOOST_TEST(v[1] == 40.0);
  BOOST_TEST(v[5] == 10.0);
  // The same numbers in the run's log (samples 50, 300 and 500 at dt = 0.01 s).
  sim::SimOptions o;
  o.integrator = sim::IntegratorKind::kRk4;
  const model::Vehicle vehicle(model::VehicleParams::Paper());
  const sim::RunResult r = registry::RunClosedLoop("open_loop", "none", registry::GainSet{}, s, vehicle,
                                                   model::ThrusterLayout::Paper(), o);
  BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
  BOOST_TEST_REQUIRE(r.log.size() == 501U);
  BOOST_TEST(std::fabs(r.log[50].tau_command[0] - 25.0) <= 1e-12);
  BOOST_TEST(std::fabs(r.log[50].tau_command[2] + 12.5) <= 1e-12);
  BOOST_TEST(std::fabs(r.log[300].tau_command[1] - 20.0) <= 1e-12);
  BOOST_TEST(std::fabs(r.log[500].tau_command[1] - 40.0) <= 1e-12);
  BOOST_TEST(r.log[0].tau_command.cwiseAbs().maxCoeff() == 0.0);
}

BOOST_AUTO_TEST_CASE(a_schedule_refuses_non_increasing_times_and_non_finite_values) {
  Schedule s = *Steps(Schedule::Target::kWrench, {0.0, 1.0, 1.0},
                      {Values({1, 0, 0, 0, 0, 0}), Values({2, 0, 0, 0, 0, 0}), Values({3, 0, 0, 0, 0, 0})});
  s.field = "open_loop.wrench.steps";
  BOOST_CHECK_EXCEPTION(s.Validate(), InputError,
                        [](const InputError& e) { return e.field() == "open_loop.wrench.steps[2].t"; });
  s.times = {0.5, 1.0, 2.0};
  BOOST_CHECK_EXCEPTION(s.Validate(), InputError,
                        [](const InputError& e) { return e.field() == "open_loop.wrench.steps[0].t"; });
  s.times = {0.0, 1.0, 2.0};
  s.values[1][3] = std::nan("");
  BOOST_CHECK_EXCEPTION(s.Validate(), InputError,
                        [](const InputError& e) { return e.field() == "open_loop.wrench.steps[1].value"; });
  s.values[1] = Values({1, 2, 3, 4, 5});
  BOOST_CHECK_EXCEPTION(s.Validate(), InputError,
                        [](const InputError& e) { return e.field() == "open_loop.wrench.steps[1].value"; });
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace uuvsmc
