// The log sinks (sim/log_sinks.hpp) against the default FullLog of the same run: DecimatedLog keeps exactly every
// N-th row, StreamingCsvLog writes byte for byte what io::TrajectoryCsv writes from the FullLog, and the sink of a
// stopped run has seen exactly the rows before the failure; the concepts reject near-miss types at compile time.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "uuvsmc/control/fstsmc.hpp"
#include "uuvsmc/control/pid.hpp"
#include "uuvsmc/control/stismc.hpp"
#include "uuvsmc/io/output.hpp"
#include "uuvsmc/metrics/metrics.hpp"
#include "uuvsmc/metrics/online.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/observer/eshsmo.hpp"
#include "uuvsmc/observer/observer.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/closed_loop.hpp"
#include "test_controllers.hpp"

namespace uuvsmc::sim {
namespace {

// Near misses of the contracts, each one requirement off.
struct ControllerWithoutNoexcept {
  void Reset(const signals::ControlInput& /*first*/) noexcept {}
  StepStatus Compute(const signals::ControlInput& /*in*/, double /*dt*/, Vector6* /*tau_out*/) { return {}; }
};
struct ControllerReturningBool {
  void Reset(const signals::ControlInput& /*first*/) noexcept {}
  bool Compute(const signals::ControlInput& /*in*/, double /*dt*/, Vector6* /*tau_out*/) noexcept { return true; }
};
struct ControllerWithoutReset {
  StepStatus Compute(const signals::ControlInput& /*in*/, double /*dt*/, Vector6* /*tau_out*/) noexcept { return {}; }
};
struct ObserverWithThrowingStep {
  void Reset(const Vector6& /*eta0*/, const Vector6& /*v_r0*/) noexcept {}
  StepStatus Step(const Vector6& /*e*/, const Vector6& /*v*/, const Vector6& /*tau*/, double /*dt*/) { return {}; }
  const signals::ObserverEstimate& estimate() const noexcept { return est; }
  signals::ObserverEstimate est;
};
struct ObserverReturningEstimateByValue {
  void Reset(const Vector6& /*eta0*/, const Vector6& /*v_r0*/) noexcept {}
  StepStatus Step(const Vector6& /*e*/, const Vector6& /*v*/, const Vector6& /*tau*/, double /*dt*/) noexcept {
    return {};
  }
  signals::ObserverEstimate estimate() const noexcept { return {}; }
};
struct SinkWithThrowingOnSample {
  void Begin(const RunInfo& /*info*/) {}
  void OnSample(const SampleView& /*view*/) {}
  void End(const RunStatus& /*status*/) noexcept {}
};
struct SinkWithoutEnd {
  void Begin(const RunInfo& /*info*/) {}
  void OnSample(const SampleView& /*view*/) noexcept {}
};
struct PathReturningPose {
  Vector6 Evaluate(double /*t*/) const noexcept { return Vector6::Zero(); }
};
struct PathWithoutNoexcept {
  signals::Reference Evaluate(double /*t*/) const { return {}; }
};
struct PlantWithThrowingAdvance : Rk4Plant {
  using Rk4Plant::Rk4Plant;
  PlantStatus AdvanceTo(double /*t*/) { return {}; }
};

// The positive cases (the built-in types) are asserted in src/sim/closed_loop.cpp and the headers.
static_assert(!control::Controller<ControllerWithoutNoexcept>);
static_assert(!control::Controller<ControllerReturningBool>);
static_assert(!control::Controller<ControllerWithoutReset>);
static_assert(!observer::Observer<ObserverWithThrowingStep>);
static_assert(!observer::Observer<ObserverReturningEstimateByValue>);
static_assert(!LogSink<SinkWithThrowingOnSample>);
static_assert(!LogSink<SinkWithoutEnd>);
static_assert(!scenario::Path<PathReturningPose>);
static_assert(!scenario::Path<PathWithoutNoexcept>);
static_assert(!Plant<PlantWithThrowingAdvance>);
static_assert(Plant<Rk4Plant>);  // the base of the near miss does satisfy it

const model::Vehicle& PaperVehicle() {
  static const model::Vehicle kVehicle(model::VehicleParams::Paper());
  return kVehicle;
}

const model::ThrusterLayout& PaperLayout() {
  static const model::ThrusterLayout kLayout = model::ThrusterLayout::Paper();
  return kLayout;
}

scenario::Scenario Short(const std::string& name, double t_end) {
  scenario::Scenario s = scenario::FindBuiltinScenario(name);
  s.t_end = t_end;
  return s;
}

bool SameRow(const LogRow& p, const LogRow& q) {
  return p.t == q.t && p.eta == q.eta && p.v_r == q.v_r && p.eta_d == q.eta_d && p.error == q.error &&
         p.v_f == q.v_f && p.v_f_hat == q.v_f_hat && p.tau_md == q.tau_md && p.tau_md_hat == q.tau_md_hat &&
         p.tau_command == q.tau_command && p.tau_applied == q.tau_applied && p.u == q.u &&
         p.saturated_mask == q.saturated_mask;
}

/// The sliding variable the sink is shown, and s_k = J(η)v_r + v̂_f − η̇_d + C e [Paper, Eqs. (36)–(37)] from the
/// controller's input at the same sample.
struct SlidingVariableSink {
  Vector6 c;
  long samples{0};
  long missing{0};
  double worst{0.0};
  void Begin(const RunInfo& /*info*/) {}
  void OnSample(const SampleView& view) noexcept {
    ++samples;
    if (view.sliding_variable == nullptr) {
      ++missing;
      return;
    }
    const signals::ControlInput& in = view.input;
    Matrix6 j;
    if (model::Jacobian(in.eta, &j) != StepStatus::kOk) return;
    const Vector6 e = PoseError(in.eta, in.ref.eta_d);
    const Vector6 s = j * in.v_r + in.estimate.v_f_hat - in.ref.eta_d_dot + c.cwiseProduct(e);
    worst = std::max(worst, (*view.sliding_variable - s).cwiseAbs().maxCoeff());
  }
  void End(const RunStatus& /*status*/) noexcept {}
};

using uuvsmc::test::NanAfterController;

/// Counts Begin and End and remembers the status End got.
struct CountingSink {
  int begins{0};
  int ends{0};
  long samples{0};
  RunStatusCode end_code{RunStatusCode::kOk};
  void Begin(const RunInfo& /*info*/) { ++begins; }
  void OnSample(const SampleView& /*view*/) noexcept { ++samples; }
  void End(const RunStatus& status) noexcept {
    ++ends;
    end_code = status.code;
  }
};

/// Keeps every row, and says it does not read q (so the loop leaves LogRow::q at its default).
struct RowsWithoutQuaternion {
  static constexpr bool kReadsQuaternion = false;
  std::vector<LogRow> rows;
  void Begin(const RunInfo& /*info*/) {}
  void OnSample(const SampleView& view) noexcept { rows.push_back(view.row); }
  void End(const RunStatus& /*status*/) noexcept {}
};

}  // namespace

BOOST_AUTO_TEST_SUITE(log_sinks)

BOOST_AUTO_TEST_CASE(the_quaternion_is_filled_exactly_for_the_sinks_that_read_it) {
  metrics::OnlineMetricsSink online(metrics::MetricsOptions{});
  FullLog full;
  RowsWithoutQuaternion bare;
  CountingSink counting;  // says nothing: gets q
  BOOST_TEST(!ReadsQuaternion(online));
  BOOST_TEST(!ReadsQuaternion(bare));
  BOOST_TEST(ReadsQuaternion(full));
  BOOST_TEST(ReadsQuaternion(counting));
  TeeSink<metrics::OnlineMetricsSink, FullLog> online_full(online, full);
  TeeSink<metrics::OnlineMetricsSink, RowsWithoutQuaternion> online_bare(online, bare);
  BOOST_TEST(ReadsQuaternion(online_full));
  BOOST_TEST(!ReadsQuaternion(online_bare));
  BOOST_TEST(SinkRef(online_full).reads_quaternion());
  BOOST_TEST(!SinkRef(online_bare).reads_quaternion());
  BOOST_TEST(!SinkRef(online).reads_quaternion());
  // The CSV writes q (and so reads it) only for a run that integrates a quaternion, known after Begin.
  std::ostringstream out;
  StreamingCsvLog csv(out);
  SimOptions euler;
  SimOptions quaternion;
  quaternion.attitude = AttitudeKind::kQuaternion;
  const Matrix6 m = PaperVehicle().mass_matrix();
  csv.Begin(RunInfo{0.001, 10, euler, m, 8});
  BOOST_TEST(!csv.reads_quaternion());
  csv.Begin(RunInfo{0.001, 10, quaternion, m, 8});
  BOOST_TEST(csv.reads_quaternion());

  // The same run into both: every number the same, q only where read, and there q(Θ) of the logged Euler angles
  // (model::QuaternionFromEuler, the Euler plant's definition of it).
  const scenario::Scenario s = Short("paper-s1", 0.5);
  const auto run = [&](auto& sink) {
    control::Fstsmc c(PaperVehicle(), control::FstsmcGains{});
    observer::NoObserver obs;
    const RunResult r = RunClosedLoop(s, PaperVehicle(), PaperLayout(), c, obs, SimOptions{}, sink);
    BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
  };
  run(full);
  run(bare);
  BOOST_REQUIRE_EQUAL(full.rows().size(), 501u);
  BOOST_REQUIRE_EQUAL(bare.rows.size(), 501u);
  const Vector4 identity(1.0, 0.0, 0.0, 0.0);
  double largest_turn = 0.0;
  for (std::size_t i = 0; i < bare.rows.size(); ++i) {
    const LogRow& f = full.rows()[i];
    BOOST_TEST(SameRow(bare.rows[i], f), "row " << i);
    BOOST_TEST((bare.rows[i].q == identity), "row " << i);
    BOOST_TEST((f.q == model::QuaternionFromEuler(f.eta.segment<3>(3))), "row " << i);
    largest_turn = std::max(largest_turn, (f.q - identity).cwiseAbs().maxCoeff());
  }
  BOOST_TEST(largest_turn > 1e-3);  // the helix turns ψ: the filled q is not the default
}

BOOST_AUTO_TEST_CASE(decimated_log_keeps_exactly_every_nth_full_log_row) {
  // paper-s2 with ESHSMO (estimates non-zero), 0.5 s = 501 samples; N = 7 keeps k = 0, 7, …, 497 (72 rows).
  const scenario::Scenario s = Short("paper-s2", 0.5);
  const auto run = [&](auto& sink) {
    control::Fstsmc c(PaperVehicle(), control::FstsmcGains{});
    observer::Eshsmo obs(PaperVehicle(), observer::EshsmoGains{});
    const RunResult r = RunClosedLoop(s, PaperVehicle(), PaperLayout(), c, obs, SimOptions{}, sink);
    BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
    BOOST_TEST(r.log.empty());  // with a sink the rows are the sink's
  };
  FullLog full;
  run(full);
  DecimatedLog decimated(7);
  run(decimated);
  BOOST_REQUIRE_EQUAL(full.rows().size(), 501u);
  BOOST_REQUIRE_EQUAL(decimated.rows().size(), 72u);
  for (std::size_t i = 0; i < decimated.rows().size(); ++i) {
    BOOST_TEST(SameRow(decimated.rows()[i], full.rows()[7 * i]), "row " << i);
  }
  // FullLog is what RunClosedLoop without a sink returns, and honours SimOptions::log_every the same way.
  control::Fstsmc c(PaperVehicle(), control::FstsmcGains{});
  observer::Eshsmo obs(PaperVehicle(), observer::EshsmoGains{});
  SimOptions every7;
  every7.log_every = 7;
  const RunResult r = RunClosedLoop(s, PaperVehicle(), PaperLayout(), c, obs, every7);
  BOOST_REQUIRE_EQUAL(r.log.size(), decimated.rows().size());
  for (std::size_t i = 0; i < r.log.size(); ++i) BOOST_TEST(SameRow(r.log[i], decimated.rows()[i]), "row " << i);
  BOOST_CHECK_THROW(DecimatedLog(0), InputError);
}

BOOST_AUTO_TEST_CASE(streaming_csv_equals_trajectory_csv_of_the_full_log) {
  // 1.2 s of paper-s2 (1201 rows, ~1 MB of CSV at stride 1: many buffer flushes). Stride 7 ends off the stride
  // (k = 1200), so the last row comes from End, as TrajectoryCsv always writes the last row.
  const scenario::Scenario s = Short("paper-s2", 1.2);
  FullLog full;
  std::ostringstream csv1;
  std::ostringstream csv7;
  StreamingCsvLog stream1(csv1);
  StreamingCsvLog stream7(csv7, 7);
  TeeSink<StreamingCsvLog, StreamingCsvLog> streams(stream1, stream7);
  TeeSink<FullLog, decltype(streams)> all(full, streams);
  control::Fstsmc c(PaperVehicle(), control::FstsmcGains{});
  observer::Eshsmo obs(PaperVehicle(), observer::EshsmoGains{});
  const RunResult r = RunClosedLoop(s, PaperVehicle(), PaperLayout(), c, obs, SimOptions{}, all);
  BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
  BOOST_REQUIRE_EQUAL(full.rows().size(), 1201u);
  BOOST_TEST(stream1.ok());
  BOOST_TEST(stream7.ok());
  BOOST_TEST(stream1.rows_written() == 1201);
  BOOST_TEST(stream7.rows_written() == 173);  // k = 0, 7, …, 1197 and 1200
  const std::string expected1 = io::TrajectoryCsv(full.rows(), 1);
  const std::string expected7 = io::TrajectoryCsv(full.rows(), 7);
  BOOST_TEST(expected1.size() > std::size_t{8} << 16);  // more than 8 buffers of 64 KiB
  BOOST_TEST((csv1.str() == expected1));
  BOOST_TEST((csv7.str() == expected7));
}

BOOST_AUTO_TEST_CASE(trajectory_csv_has_one_column_per_thruster_of_the_layout) {
  // The paper's layout twice over (16 thrusters, the capacity): the header names u1…u16, every row has 62 + 16
  // fields (t, 60 six-vector entries, n thrusts, the mask; 70 for the paper's 8), the stream equals the full-log
  // writer, and the thrust metrics have one entry per thruster.
  const model::ThrusterLayout paper = model::ThrusterLayout::Paper();
  std::vector<model::Thruster> twice(paper.thrusters().begin(), paper.thrusters().end());
  twice.insert(twice.end(), paper.thrusters().begin(), paper.thrusters().end());
  const model::ThrusterLayout layout(twice);
  const scenario::Scenario s = Short("paper-s2", 0.2);
  FullLog full;
  std::ostringstream csv;
  StreamingCsvLog stream(csv);
  TeeSink<FullLog, StreamingCsvLog> both(full, stream);
  control::Fstsmc c(PaperVehicle(), control::FstsmcGains{});
  observer::Eshsmo obs(PaperVehicle(), observer::EshsmoGains{});
  const RunResult r = RunClosedLoop(s, PaperVehicle(), layout, c, obs, SimOptions{}, both);
  BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
  const std::string text = csv.str();
  BOOST_TEST((text == io::TrajectoryCsv(full.rows(), 1)));
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  BOOST_TEST(line.find(",tau_N,u1,u2,") != std::string::npos);
  BOOST_TEST(line.size() > std::string(",u16,saturated_mask").size());
  BOOST_TEST(line.substr(line.size() - std::string(",u16,saturated_mask").size()) == ",u16,saturated_mask");
  int rows = 0;
  do {
    BOOST_TEST(std::count(line.begin(), line.end(), ',') + 1 == 62 + 16);
    ++rows;
  } while (std::getline(lines, line));
  BOOST_TEST(rows == 1 + 201);
  for (const LogRow& row : full.rows()) BOOST_TEST(row.u.size() == 16);
  BOOST_TEST(metrics::ComputeThrust(full.rows(), s.dt).total_variation_per_s.size() == 16);
}

BOOST_AUTO_TEST_CASE(a_failed_stream_is_reported) {
  const scenario::Scenario s = Short("paper-s1", 0.01);
  std::ostringstream out;
  out.setstate(std::ios::badbit);
  StreamingCsvLog stream(out);
  control::Pid pid(PaperVehicle(), control::PidGains{});
  observer::NoObserver obs;
  const RunResult r = RunClosedLoop(s, PaperVehicle(), PaperLayout(), pid, obs, SimOptions{}, stream);
  BOOST_TEST(r.status.ok());
  BOOST_TEST(!stream.ok());
  BOOST_TEST(out.str().empty());
}

BOOST_AUTO_TEST_CASE(a_stopped_run_ends_the_sink_once_after_the_samples_before_the_failure) {
  // NaN from t = 0.0105 s: samples k = 0 … 10 are complete, the run stops in k = 11 before its sample is taken.
  const scenario::Scenario s = Short("paper-s1", 0.05);
  NanAfterController c{0.0105};
  observer::NoObserver obs;
  CountingSink counter;
  FullLog full;
  TeeSink<CountingSink, FullLog> both(counter, full);
  const RunResult r = RunClosedLoop(s, PaperVehicle(), PaperLayout(), c, obs, SimOptions{}, both);
  BOOST_TEST((r.status.code == RunStatusCode::kNonFinite));
  BOOST_TEST(counter.begins == 1);
  BOOST_TEST(counter.ends == 1);
  BOOST_TEST((counter.end_code == RunStatusCode::kNonFinite));
  BOOST_TEST(counter.samples == 11);
  BOOST_TEST(full.rows().size() == 11u);
}

BOOST_AUTO_TEST_CASE(the_sink_sees_the_controllers_sliding_variable_where_it_has_one) {
  // FSTSMC on paper-s2 with ESHSMO: the view's s_k is the controller's, recomputed here from the view's input
  // (rounding only: the same expression). PID has none: nullptr at every sample.
  const scenario::Scenario s = Short("paper-s2", 0.3);
  const control::FstsmcGains gains;
  SlidingVariableSink fstsmc_sink{gains.C};
  control::Fstsmc c(PaperVehicle(), gains);
  observer::Eshsmo obs(PaperVehicle(), observer::EshsmoGains{});
  const RunResult r = RunClosedLoop(s, PaperVehicle(), PaperLayout(), c, obs, SimOptions{}, fstsmc_sink);
  BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
  BOOST_TEST(fstsmc_sink.samples == 301);
  BOOST_TEST(fstsmc_sink.missing == 0);
  BOOST_TEST(fstsmc_sink.worst <= 1e-12);

  SlidingVariableSink pid_sink{Vector6::Zero()};
  control::Pid pid(PaperVehicle(), control::PidGains{});
  observer::NoObserver none;
  const RunResult rp = RunClosedLoop(s, PaperVehicle(), PaperLayout(), pid, none, SimOptions{}, pid_sink);
  BOOST_TEST_REQUIRE(rp.status.ok(), rp.status.message);
  BOOST_TEST(pid_sink.missing == 301);
}

namespace {

constexpr double kPi = std::numbers::pi;

/// The comma-separated fields of one CSV line (no quoting in trajectory.csv).
std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(f);
  return out;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) out.push_back(line);
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_angular_column_is_in_degrees_and_named_so) {
  // One row with known rotational rates and accelerations: π/4 rad/s is 45 deg/s, π rad/s² is 180 deg/s²; the
  // translational components and the wrenches stay as they are.
  LogRow row;
  row.t = 0.5;
  row.eta << 1.0, 2.0, 3.0, kPi / 2.0, -kPi / 6.0, kPi;
  row.v_r << 0.25, -0.5, 0.75, kPi / 4.0, -kPi / 2.0, kPi / 180.0;
  row.v_f << 0.1, 0.0, 0.0, kPi / 4.0, 0.0, 0.0;
  row.tau_md << 0.0, 0.0, 0.0, 0.0, kPi, 0.0;
  row.tau_command << 10.0, 0.0, 0.0, 5.0, 0.0, 0.0;
  row.u = uuvsmc::ThrusterVector::Zero(8);
  std::string text;
  AppendCsvHeader(&text, 8);
  AppendCsvRow(row, &text);
  const std::vector<std::string> lines = Lines(text);
  BOOST_TEST_REQUIRE(lines.size() == 2u);
  const std::vector<std::string> header = Fields(lines[0]);
  const std::vector<std::string> values = Fields(lines[1]);
  BOOST_TEST_REQUIRE(header.size() == values.size());
  BOOST_TEST(header.size() == 1u + 10u * 6u + 8u + 1u);  // t, ten 6-vectors, u1…u8, saturated_mask
  const auto value = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return std::stod(values[i]);
    }
    BOOST_FAIL("no column " << name);
    return 0.0;
  };
  BOOST_TEST(value("phi_deg") == 90.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(value("theta_deg") == -30.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(value("u") == 0.25);
  BOOST_TEST(value("p_deg_s") == 45.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(value("q_deg_s") == -90.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(value("r_deg_s") == 1.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(value("v_f_1") == 0.1);
  BOOST_TEST(value("v_f_4_deg_s") == 45.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(value("tau_md_5_deg_s2") == 180.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(value("tau_cmd_X") == 10.0);
  BOOST_TEST(value("tau_cmd_K") == 5.0);  // N m, not converted
  // Every column name with an angular unit says it; no other suffix.
  for (const std::string& h : header) {
    const bool angular = h.ends_with("_deg") || h.ends_with("_deg_s") || h.ends_with("_deg_s2");
    const bool rotational_rate = h == "p" || h == "q" || h == "r";
    BOOST_TEST(!rotational_rate, h);
    if (h.starts_with("v_f_") && (h[h.size() - 1] >= '4' && h[h.size() - 1] <= '6')) BOOST_TEST(angular, h);
  }
}

BOOST_AUTO_TEST_CASE(sliding_columns_only_when_asked_and_nan_without_a_sliding_variable) {
  // FSTSMC on a short paper-s1: the streamed s_1…s_6 are the view's sliding variable (rotations in deg/s), the rest
  // of every line is the file without the columns; PID writes NaN there.
  const scenario::Scenario s = Short("paper-s1", 0.02);
  std::ostringstream plain_csv, sliding_csv;
  StreamingCsvLog plain(plain_csv, 5);
  StreamingCsvLog sliding(sliding_csv, 5, true);
  SlidingVariableSink check{control::FstsmcGains{}.C};
  TeeSink<StreamingCsvLog, StreamingCsvLog> both(plain, sliding);
  TeeSink<TeeSink<StreamingCsvLog, StreamingCsvLog>, SlidingVariableSink> all(both, check);
  control::Fstsmc c(PaperVehicle(), control::FstsmcGains{});
  observer::NoObserver obs;
  const RunResult r = RunClosedLoop(s, PaperVehicle(), PaperLayout(), c, obs, SimOptions{}, all);
  BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
  const std::vector<std::string> a = Lines(plain_csv.str());
  const std::vector<std::string> b = Lines(sliding_csv.str());
  BOOST_TEST_REQUIRE(a.size() == b.size());
  BOOST_TEST(a.size() == 6u);  // header, k = 0, 5, 10, 15, 20
  BOOST_TEST(b[0] == a[0] + ",s_1,s_2,s_3,s_4_deg_s,s_5_deg_s,s_6_deg_s");
  for (std::size_t i = 1; i < a.size(); ++i) {
    BOOST_TEST(b[i].starts_with(a[i] + ","));
    BOOST_TEST(Fields(b[i]).size() == Fields(a[i]).size() + 6u);
  }
  // The last sample's s (the controller's state after the run), recomputed from its definition by the sink.
  const std::vector<std::string> last = Fields(b.back());
  for (int i = 0; i < 6; ++i) {
    const double expected = i < 3 ? c.s()[i] : c.s()[i] * 180.0 / kPi;
    BOOST_TEST(std::stod(last[last.size() - 6 + static_cast<std::size_t>(i)]) == expected,
               boost::test_tools::tolerance(1e-9));
  }
  BOOST_TEST(check.missing == 0);
  BOOST_TEST(check.worst <= 1e-12);

  std::ostringstream pid_csv;
  StreamingCsvLog pid_stream(pid_csv, 5, true);
  control::Pid pid(PaperVehicle(), control::PidGains{});
  const RunResult rp = RunClosedLoop(s, PaperVehicle(), PaperLayout(), pid, obs, SimOptions{}, pid_stream);
  BOOST_TEST_REQUIRE(rp.status.ok(), rp.status.message);
  const std::vector<std::string> pid_last = Fields(Lines(pid_csv.str()).back());
  for (std::size_t i = pid_last.size() - 6; i < pid_last.size(); ++i) BOOST_TEST(pid_last[i] == "nan");
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace uuvsmc::sim
