// The per-sample path of RunClosedLoop does not allocate: a run of 1000 samples makes exactly as many heap
// allocations as a run of 100 (the log is reserved up front; setup and the final message are the same), with each
// of the three plant integrators. This file replaces the global operator new of the test_sim executable with a
// counting one; SUNDIALS allocates with malloc, which this cannot see (the benchmarks' malloc-level counter,
// heap_allocs_per_run of BM_Run, covers CVODE and ARKODE).
#include <boost/test/unit_test.hpp>

#include "uuvsmc/control/pid.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/observer/observer.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/closed_loop.hpp"

#define UUVSMC_DEFINE_COUNTING_NEW
#include "counting_new.hpp"

namespace uuvsmc::sim {

BOOST_AUTO_TEST_SUITE(allocation)

BOOST_AUTO_TEST_CASE(allocations_do_not_grow_with_the_number_of_samples) {
  const model::Vehicle vehicle(model::VehicleParams::Paper());
  const model::ThrusterLayout layout = model::ThrusterLayout::Paper();
  for (const IntegratorKind kind : {IntegratorKind::kCvode, IntegratorKind::kArkode, IntegratorKind::kRk4}) {
    for (const char* name : {"paper-s1", "paper-s1-noise"}) {
      auto count = [&](double t_end) {
        scenario::Scenario s = scenario::FindBuiltinScenario(name);
        s.t_end = t_end;
        SimOptions o;
        o.integrator = kind;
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
      BOOST_TEST_MESSAGE(name << " integrator " << static_cast<int>(kind) << ": " << short_run << " allocations");
      BOOST_TEST(long_run == short_run);
      BOOST_TEST(short_run > 0);  // the counter works (the log reservation at least)
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace uuvsmc::sim
