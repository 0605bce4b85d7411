// The per-sample path of RunClosedLoop does not allocate: a run of 1000 samples makes exactly as many heap
// allocations as a run of 100 (the log is reserved up front; setup and the final message are the same), with each
// of the three plant integrators and both attitude coordinates (Euler angles, quaternion); with the O(1) sink metrics::OnlineMetricsSink not even the bytes grow with the
// horizon. This file replaces the global operator new of the test_sim executable with a
// counting one; SUNDIALS allocates with malloc, which this cannot see (the benchmarks' malloc-level counter,
// heap_allocs_per_run of BM_Run, covers CVODE and ARKODE).
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <memory>
#include <ostream>
#include <streambuf>

#include "uuvsmc/app/experiment.hpp"
#include "uuvsmc/control/fstsmc.hpp"
#include "uuvsmc/control/open_loop.hpp"
#include "uuvsmc/core/schedule.hpp"
#include "uuvsmc/control/pid.hpp"
#include "uuvsmc/metrics/online.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/observer/observer.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/closed_loop.hpp"

#define UUVSMC_DEFINE_COUNTING_NEW
#include "counting_new.hpp"

namespace uuvsmc::sim {
namespace {

/// A stream buffer that accepts and drops everything (the CSV sink's output, without a file).
class DiscardingBuffer : public std::streambuf {
 protected:
  int overflow(int c) override { return traits_type::not_eof(c); }
  std::streamsize xsputn(const char* /*s*/, std::streamsize n) override { return n; }
};

}  // namespace

BOOST_AUTO_TEST_SUITE(allocation)

BOOST_AUTO_TEST_CASE(allocations_do_not_grow_with_the_number_of_samples) {
  const model::Vehicle vehicle(model::VehicleParams::Paper());
  const model::ThrusterLayout layout = model::ThrusterLayout::Paper();
  for (const IntegratorKind kind : {IntegratorKind::kCvode, IntegratorKind::kArkode, IntegratorKind::kRk4}) {
    for (const AttitudeKind attitude : {AttitudeKind::kEuler, AttitudeKind::kQuaternion}) {
      for (const char* name : {"paper-s1", "paper-s1-noise"}) {
        auto count = [&](double t_end) {
          scenario::Scenario s = scenario::FindBuiltinScenario(name);
          s.t_end = t_end;
          SimOptions o;
          o.integrator = kind;
          o.attitude = attitude;
          control::Pid pid(vehicle, control::PidGains{});
          observer::NoObserver obs;
          const long before = uuvsmc::test::AllocationCount();
          const RunResult r = RunClosedLoop(s, vehicle, layout, pid, obs, o);
          const long after = uuvsmc::test::AllocationCount();
          BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
          return after - before;
        };
        const long short_run = count(0.1);
        const long long_run = count(1.0);
        BOOST_TEST_MESSAGE(name << " integrator " << static_cast<int>(kind) << " attitude "
                                << static_cast<int>(attitude) << ": " << short_run << " allocations");
        BOOST_TEST(long_run == short_run);
        BOOST_TEST(short_run > 0);  // the counter works (the log reservation at least)
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(the_other_path_kinds_do_not_allocate_per_sample) {
  // demo-line, demo-waypoints and demo-lawnmower (scenario/path.hpp): a run of 1000 samples makes exactly as many
  // heap allocations as one of 100 (RK4, PID): Evaluate allocates nothing.
  const model::Vehicle vehicle(model::VehicleParams::Paper());
  const model::ThrusterLayout layout = model::ThrusterLayout::Paper();
  for (const char* name : {"demo-line", "demo-waypoints", "demo-lawnmower"}) {
    auto count = [&](double t_end) {
      scenario::Scenario s = scenario::FindBuiltinScenario(name);
      s.t_end = t_end;
      SimOptions o;
      o.integrator = IntegratorKind::kRk4;
      control::Pid pid(vehicle, control::PidGains{});
      observer::NoObserver obs;
      const long before = uuvsmc::test::AllocationCount();
      const RunResult r = RunClosedLoop(s, vehicle, layout, pid, obs, o);
      const long after = uuvsmc::test::AllocationCount();
      BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
      return after - before;
    };
    const long short_run = count(0.1);
    BOOST_TEST(count(1.0) == short_run, name);
    BOOST_TEST(short_run > 0);
  }
}

BOOST_AUTO_TEST_CASE(the_open_loop_controller_does_not_allocate_per_sample) {
  // control::OpenLoop with a wrench step schedule (allocated) and a thruster table (clipped, B u): a run of 1000
  // samples makes exactly as many heap allocations as one of 100 (RK4, both attitude coordinates).
  const model::Vehicle vehicle(model::VehicleParams::Paper());
  const model::ThrusterLayout layout = model::ThrusterLayout::Paper();
  auto wrench = std::make_shared<signals::Schedule>();
  wrench->form = signals::Schedule::Form::kSteps;
  wrench->field = "open_loop.wrench.steps";
  for (int i = 0; i < 4; ++i) {
    wrench->times.push_back(0.25 * i);
    ThrusterVector v = ThrusterVector::Zero(6);
    v[i] = 100.0 * (i + 1);
    wrench->values.push_back(v);
  }
  auto thrusters = std::make_shared<signals::Schedule>();
  thrusters->target = signals::Schedule::Target::kThrusters;
  thrusters->form = signals::Schedule::Form::kTable;
  thrusters->field = "open_loop.thrusters.table";
  for (int i = 0; i < 5; ++i) {
    thrusters->times.push_back(0.2 * i);
    thrusters->values.push_back(ThrusterVector::Constant(8, 1000.0 * i));  // saturates from row 4 on
  }
  for (const auto& schedule : {std::shared_ptr<const signals::Schedule>(wrench),
                               std::shared_ptr<const signals::Schedule>(thrusters)}) {
    for (const AttitudeKind attitude : {AttitudeKind::kEuler, AttitudeKind::kQuaternion}) {
      auto count = [&](double t_end) {
        scenario::Scenario s;
        s.name = "open-loop";
        s.t_end = t_end;
        SimOptions o;
        o.integrator = IntegratorKind::kRk4;
        o.attitude = attitude;
        control::OpenLoop open_loop(schedule);
        observer::NoObserver obs;
        const long before = uuvsmc::test::AllocationCount();
        const RunResult r = RunClosedLoop(s, vehicle, layout, open_loop, obs, o);
        const long after = uuvsmc::test::AllocationCount();
        BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
        return after - before;
      };
      const long short_run = count(0.1);
      BOOST_TEST(count(1.0) == short_run, schedule->field);
      BOOST_TEST(short_run > 0);
    }
  }
}

BOOST_AUTO_TEST_CASE(online_metrics_memory_does_not_depend_on_the_horizon, *boost::unit_test::label("slow")) {
  // paper-s1 with FSTSMC (RK4, one step per period): the heap allocations and bytes of a run with
  // metrics::OnlineMetricsSink, and those of StreamingCsvLog, are the same for 20 s and 200 s (20 001 and 200 001
  // samples); those of the default FullLog grow by exactly the reserved rows, sizeof(LogRow) per extra sample, so
  // the counter sees the log.
  const model::Vehicle vehicle(model::VehicleParams::Paper());
  const model::ThrusterLayout layout = model::ThrusterLayout::Paper();
  struct Usage {
    long allocations;
    long bytes;
    std::size_t message_length;  ///< the final status message ("completed at t=200 s"), the one string of a run
  };
  enum class Sink { kOnline, kFull, kCsv };
  const auto run = [&](double t_end, Sink which) {
    scenario::Scenario s = scenario::FindBuiltinScenario("paper-s1");
    s.t_end = t_end;
    SimOptions o;
    o.integrator = IntegratorKind::kRk4;
    control::Fstsmc c(vehicle, control::FstsmcGains{});
    observer::NoObserver obs;
    metrics::OnlineMetricsSink metrics_sink(metrics::MetricsOptions{});
    FullLog full_log;
    DiscardingBuffer discard;
    std::ostream null_stream(&discard);
    StreamingCsvLog csv(null_stream);
    const long count_before = uuvsmc::test::AllocationCount();
    const long bytes_before = uuvsmc::test::AllocatedBytes();
    const RunResult r = which == Sink::kOnline ? RunClosedLoop(s, vehicle, layout, c, obs, o, metrics_sink)
                        : which == Sink::kFull ? RunClosedLoop(s, vehicle, layout, c, obs, o, full_log)
                                               : RunClosedLoop(s, vehicle, layout, c, obs, o, csv);
    const Usage used{uuvsmc::test::AllocationCount() - count_before, uuvsmc::test::AllocatedBytes() - bytes_before,
                     r.status.message.size()};
    BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
    const long expected = std::lround(t_end / s.dt) + 1;
    if (which == Sink::kOnline) BOOST_TEST(metrics_sink.samples() == expected);
    if (which == Sink::kFull) BOOST_TEST(static_cast<long>(full_log.rows().size()) == expected);
    if (which == Sink::kCsv) BOOST_TEST((csv.ok() && csv.rows_written() == expected));
    return used;
  };
  const Usage online_short = run(20.0, Sink::kOnline);
  const Usage online_long = run(200.0, Sink::kOnline);
  BOOST_TEST_MESSAGE("OnlineMetricsSink: " << online_long.allocations << " allocations, " << online_long.bytes
                                           << " bytes for 200 s");
  BOOST_TEST(online_long.allocations == online_short.allocations);
  // Equal but for the one extra digit of the final message's time, which its heap string holds.
  BOOST_TEST(online_long.message_length == online_short.message_length + 1);
  BOOST_TEST(online_long.bytes - online_short.bytes == 1);
  // StreamingCsvLog (to a stream that discards): its buffer is bounded, the same for both horizons.
  const Usage csv_short = run(20.0, Sink::kCsv);
  const Usage csv_long = run(200.0, Sink::kCsv);
  BOOST_TEST_MESSAGE("StreamingCsvLog: " << csv_long.allocations << " allocations, " << csv_long.bytes
                                         << " bytes for 200 s");
  BOOST_TEST(csv_long.allocations == csv_short.allocations);
  BOOST_TEST(csv_long.bytes - csv_short.bytes == 1);
  const Usage full_short = run(2.0, Sink::kFull);
  const Usage full_long = run(20.0, Sink::kFull);
  BOOST_TEST_MESSAGE("FullLog: " << full_long.bytes << " bytes for 20 s, sizeof(LogRow) = " << sizeof(LogRow));
  BOOST_TEST(full_long.allocations == full_short.allocations);
  BOOST_TEST(full_long.message_length == full_short.message_length + 1);
  BOOST_TEST(full_long.bytes - full_short.bytes == 18000 * static_cast<long>(sizeof(LogRow)) + 1);
}

BOOST_AUTO_TEST_CASE(simulate_memory_does_not_depend_on_the_horizon) {
  // The path of `uuvsmc simulate` without --out (app::RunExperimentOnline: registry dispatch, online metrics): the
  // same heap allocations and bytes for 2 s and 8 s (2001 and 8001 samples; the final messages "completed at
  // t=2 s" and "t=8 s" have the same length). The full-log path, RunExperiment, grows by at least sizeof(LogRow)
  // per extra sample, so the counter sees a log.
  struct Usage {
    long allocations;
    long bytes;
  };
  enum class Path { kOnline, kFullLog };
  const auto run = [&](double t_end, Path path) {
    app::Experiment ex;
    ex.scenario = scenario::FindBuiltinScenario("paper-s1");
    ex.scenario.t_end = t_end;
    ex.options.integrator = IntegratorKind::kRk4;
    const long count_before = uuvsmc::test::AllocationCount();
    const long bytes_before = uuvsmc::test::AllocatedBytes();
    const app::ExperimentResult r = path == Path::kOnline ? app::RunExperimentOnline(ex) : app::RunExperiment(ex);
    const Usage used{uuvsmc::test::AllocationCount() - count_before, uuvsmc::test::AllocatedBytes() - bytes_before};
    BOOST_TEST_REQUIRE(r.run.status.ok(), r.run.status.message);
    BOOST_TEST(r.metrics.tracking.rmse.allFinite());
    return used;
  };
  const Usage online_short = run(2.0, Path::kOnline);
  const Usage online_long = run(8.0, Path::kOnline);
  BOOST_TEST_MESSAGE("RunExperimentOnline: " << online_long.allocations << " allocations, " << online_long.bytes
                                             << " bytes for 8 s");
  BOOST_TEST(online_long.allocations == online_short.allocations);
  BOOST_TEST(online_long.bytes == online_short.bytes);
  // The full log's 6000 extra rows, and the batch metrics' per-sample temporaries on top.
  const Usage full_short = run(2.0, Path::kFullLog);
  const Usage full_long = run(8.0, Path::kFullLog);
  BOOST_TEST(full_long.bytes - full_short.bytes >= 6000 * static_cast<long>(sizeof(LogRow)));
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace uuvsmc::sim
