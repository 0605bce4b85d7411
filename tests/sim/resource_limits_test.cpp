// The run-length limits shared by every command that simulates (sim::CheckRunLength, docs/architecture.md
// "Resource limits"), the horizon as a whole number of periods, the log-row cap of FullLog, the divergence limits
// per physical quantity, and the streamed outputs of `simulate --out` (app::RunExperimentToDirectory) against the
// full-log writer they replace.
#include <boost/test/unit_test.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "run_cli.hpp"
#include "uuvsmc/app/experiment.hpp"
#include "uuvsmc/control/pid.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/output.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/observer/observer.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/closed_loop.hpp"

namespace uuvsmc::sim {
namespace {

/// The InputError's field and expectation of f(), or {"", ""} if it does not throw one.
template <class F>
std::pair<std::string, std::string> ErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return {e.field(), e.what()};
  }
  return {"", ""};
}

void WriteFile(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

/// A sink that counts its calls: Begin must not be reached when the run is refused up front.
struct CountingSink {
  int begins{0};
  long samples{0};
  void Begin(const RunInfo& /*info*/) { ++begins; }
  void OnSample(const SampleView& /*view*/) noexcept { ++samples; }
  void End(const RunStatus& /*status*/) noexcept {}
};

}  // namespace

BOOST_AUTO_TEST_SUITE(resource_limits)

BOOST_AUTO_TEST_CASE(run_length_is_a_whole_number_of_periods_within_the_cap) {
  // N = t_end / dt by hand: 200 / 1e-3 = 200 000, 1 / 1e-3 = 1000, 2e4 / 1e-3 = 2e7 (the cap itself).
  BOOST_TEST(CheckRunLength(200.0, 1e-3, 1, "t", "s") == 200000);
  BOOST_TEST(CheckRunLength(1.0, 1e-3, 1, "t", "s") == 1000);
  BOOST_TEST(CheckRunLength(0.3, 0.1, 1, "t", "s") == 3);  // 0.3 / 0.1 = 2.9999999999999996 in binary
  BOOST_TEST(CheckRunLength(2e4, 1e-3, 10, "t", "s") == kMaxControlPeriods);
  // 1.0005 s at 1 ms is 1000.5 periods: bad input naming the given field, with the nearest whole horizon.
  const auto half = ErrorOf([] { (void)CheckRunLength(1.0005, 1e-3, 1, "--t-end", "s"); });
  BOOST_TEST(half.first == "--t-end");
  BOOST_TEST(half.second.find("whole number of control periods") != std::string::npos, half.second);
  // One period over the cap, and a sub-step count that makes 2e7 × 11 = 2.2e8 > 2e8 sub-steps.
  const auto over = ErrorOf([] { (void)CheckRunLength(2e4 + 1e-3, 1e-3, 1, "scenario.t_end", "s"); });
  BOOST_TEST(over.first == "scenario.t_end");
  BOOST_TEST(over.second.find("at most 20000000 control periods") != std::string::npos, over.second);
  BOOST_TEST(ErrorOf([] { (void)CheckRunLength(2e4, 1e-3, 11, "t", "--observer-substeps"); }).first ==
             "--observer-substeps");
  // 1e5 s at 1 µs (1e11 periods) is refused by the cap, not allocated.
  BOOST_TEST(ErrorOf([] { (void)CheckRunLength(1e5, 1e-6, 1, "t", "s"); }).first == "t");
}

BOOST_AUTO_TEST_CASE(a_run_that_is_not_a_whole_number_of_periods_is_refused_before_the_sink_begins) {
  const model::Vehicle vehicle(model::VehicleParams::Paper());
  const model::ThrusterLayout layout = model::ThrusterLayout::Paper();
  scenario::Scenario s = scenario::FindBuiltinScenario("paper-s1");
  s.t_end = 1.0005;
  control::Pid pid(vehicle, control::PidGains{});
  observer::NoObserver obs;
  CountingSink sink;
  const auto e = ErrorOf([&] { (void)RunClosedLoop(s, vehicle, layout, pid, obs, SimOptions{}, sink); });
  BOOST_TEST(e.first == "scenario.t_end");
  BOOST_TEST(sink.begins == 0);
  BOOST_TEST(sink.samples == 0);
  // 1.0 s runs N = 1000 periods: samples k = 0 … 1000.
  s.t_end = 1.0;
  SimOptions rk4;
  rk4.integrator = IntegratorKind::kRk4;
  const RunResult r = RunClosedLoop(s, vehicle, layout, pid, obs, rk4, sink);
  BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
  BOOST_TEST(sink.samples == 1001);
  BOOST_TEST(r.status.t == 1.0);
}

BOOST_AUTO_TEST_CASE(a_full_log_beyond_its_row_cap_is_refused_before_it_reserves) {
  // 2e7 periods at stride 1 would reserve 2e7 × 656 B = 13.1 GB: refused, nothing reserved; stride 5 fits
  // ((2e7 − 5)/5 + 1 = 4e6 rows, the cap).
  SimOptions o;
  FullLog log;
  const auto e = ErrorOf([&] { log.Begin(RunInfo{1e-3, kMaxControlPeriods, o, Matrix6::Identity()}); });
  BOOST_TEST(e.first == "scenario.t_end");
  BOOST_TEST(e.second.find("at most 4000000 logged rows") != std::string::npos, e.second);
  BOOST_TEST(log.rows().capacity() == 0u);
  o.log_every = 5;
  log.Begin(RunInfo{1e-3, kMaxControlPeriods - 5, o, Matrix6::Identity()});
  BOOST_TEST(log.rows().capacity() == static_cast<std::size_t>(kMaxLogRows));
}

BOOST_AUTO_TEST_CASE(each_quantity_has_its_own_divergence_limit) {
  // A component of 2 in each quantity's block (position, angle, linear and angular velocity): diverged when that
  // quantity's limit is 1, not when it is 3, and never because of the other quantities' limits of 1.
  const char* const names[4] = {"sim.divergence.position", "sim.divergence.angle",
                                "sim.divergence.linear_velocity", "sim.divergence.angular_velocity"};
  for (int q = 0; q < 4; ++q) {
    Vector12 x = Vector12::Zero();
    x[4] = 0.1;  // θ, away from the Euler check and under every angle limit used here
    x[3 * q + 2] = -2.0;  // z, ψ, w or r
    SimOptions::DivergenceLimits tight{10.0, 10.0, 10.0, 10.0};
    double* own[4] = {&tight.position, &tight.angle, &tight.linear_velocity, &tight.angular_velocity};
    *own[q] = 1.0;
    BOOST_TEST(static_cast<int>(detail::CheckState(x, tight)) == static_cast<int>(RunStatusCode::kDiverged));
    double limit = 0.0;
    BOOST_TEST(detail::DivergedComponent(x, tight, &limit) == 3 * q + 2);
    BOOST_TEST(limit == 1.0);
    const RunStatus s = detail::StateFailure(RunStatusCode::kDiverged, 0.5, x, tight);
    BOOST_TEST(s.message.find(names[q]) != std::string::npos, s.message);
    *own[q] = 3.0;
    for (int other = 0; other < 4; ++other) {
      if (other != q) *own[other] = 1.0;
    }
    BOOST_TEST(static_cast<int>(detail::CheckState(x, tight)) == static_cast<int>(RunStatusCode::kOk));
  }
  // Validation names the quantity.
  SimOptions o;
  o.divergence.angular_velocity = 0.0;
  BOOST_TEST(ErrorOf([&] { o.Validate(); }).first == "sim.divergence.angular_velocity");
  o = SimOptions{};
  o.divergence.angle = std::nan("");
  BOOST_TEST(ErrorOf([&] { o.Validate(); }).first == "sim.divergence.angle");
}

BOOST_AUTO_TEST_CASE(an_angle_limit_stops_a_spinning_run_in_rad) {
  // A constant 1e4 N·m yaw disturbance spins the vehicle up: ψ passes 0.5 rad and the run stops there with the
  // angle limit of 0.5 rad, far below every position or velocity limit.
  const model::Vehicle vehicle(model::VehicleParams::Paper());
  const model::ThrusterLayout layout = model::ThrusterLayout::Paper();
  scenario::Scenario s = scenario::FindBuiltinScenario("paper-s1");
  s.t_end = 5.0;
  s.disturbance.offset[5] = 1e4;
  SimOptions o;
  o.integrator = IntegratorKind::kRk4;
  o.divergence.angle = 0.5;
  control::Pid pid(vehicle, control::PidGains{});
  observer::NoObserver obs;
  CountingSink sink;
  const RunResult r = RunClosedLoop(s, vehicle, layout, pid, obs, o, sink);
  BOOST_TEST_MESSAGE(r.status.message);
  BOOST_TEST(static_cast<int>(r.status.code) == static_cast<int>(RunStatusCode::kDiverged));
  BOOST_TEST(std::fabs(r.status.state[5]) > 0.5);
  BOOST_TEST(r.status.message.find("|psi|") != std::string::npos);
  BOOST_TEST(r.status.message.find("sim.divergence.angle") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(streamed_outputs_equal_those_of_the_full_log) {
  // The same experiment through the full log (RunExperiment + WriteRunOutputs) and streamed
  // (RunExperimentToDirectory): trajectory.csv byte for byte, metrics.json equal but for the wall time; with a
  // stride (7) whose last sample is off the stride, and an observer (so the observer metrics are online too).
  for (const char* observer : {"none", "eshsmo"}) {
    app::Experiment ex;
    ex.scenario = scenario::FindBuiltinScenario("paper-s2");
    ex.scenario.t_end = 0.5;
    ex.observer = observer;
    ex.options.integrator = IntegratorKind::kRk4;
    uuvsmc::test::ScratchDir dir(std::string("streamed_") + observer);
    std::filesystem::create_directories(dir.path() / "full");
    std::filesystem::create_directories(dir.path() / "stream");
    const app::ExperimentResult full = app::RunExperiment(ex);
    BOOST_TEST_REQUIRE(full.run.status.ok());
    app::WriteRunOutputs(dir.path() / "full", ex, full, 7);
    const app::ExperimentResult streamed = app::RunExperimentToDirectory(ex, dir.path() / "stream", 7);
    BOOST_TEST_REQUIRE(streamed.run.status.ok());
    BOOST_TEST(streamed.run.log.empty());
    const std::string csv = uuvsmc::test::ReadAll(dir.path() / "stream" / "trajectory.csv");
    BOOST_TEST(csv == uuvsmc::test::ReadAll(dir.path() / "full" / "trajectory.csv"));
    BOOST_TEST(csv.size() > 10000u);
    auto a = nlohmann::json::parse(uuvsmc::test::ReadAll(dir.path() / "full" / "metrics.json"));
    auto b = nlohmann::json::parse(uuvsmc::test::ReadAll(dir.path() / "stream" / "metrics.json"));
    a.erase("wall_time_s");
    b.erase("wall_time_s");
    BOOST_TEST(a.dump() == b.dump());
    BOOST_TEST(uuvsmc::test::CountEntries(dir.path() / "stream") == 2);  // no temporary left behind
  }
}

BOOST_AUTO_TEST_CASE(a_failed_streamed_run_writes_nothing_and_keeps_the_previous_outputs) {
  app::Experiment ex;
  ex.scenario = scenario::FindBuiltinScenario("paper-s1");
  ex.scenario.t_end = 1.0;
  ex.scenario.disturbance.offset[0] = 1e8;  // the run stops within 0.2 s (Euler singularity of the tumbling hull)
  ex.options.integrator = IntegratorKind::kRk4;
  uuvsmc::test::ScratchDir dir("streamed_failure");
  WriteFile(dir.path() / "trajectory.csv", "previous csv\n");
  WriteFile(dir.path() / "metrics.json", "{\"previous\": true}\n");
  const app::ExperimentResult r = app::RunExperimentToDirectory(ex, dir.path(), 10);
  BOOST_TEST(!r.run.status.ok());
  BOOST_TEST(r.run.status.t < 0.2);
  BOOST_TEST(uuvsmc::test::ReadAll(dir.path() / "trajectory.csv") == "previous csv\n");
  BOOST_TEST(uuvsmc::test::ReadAll(dir.path() / "metrics.json") == "{\"previous\": true}\n");
  BOOST_TEST(uuvsmc::test::CountEntries(dir.path()) == 2);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace uuvsmc::sim
