// The per-sample path of RunClosedLoop does not allocate: a run of 1000 samples makes exactly as many heap
// allocations as a run of 100 (the log is reserved up front; setup and the final message are the same).
// This file replaces the global operator new of the test_sim executable with a counting one.
#include <boost/test/unit_test.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include "uuvsmc/control/pid.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/observer/observer.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/closed_loop.hpp"

namespace {
std::atomic<long> g_allocations{0};

void* CountedAllocate(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}

void* CountedAllocateAligned(std::size_t size, std::align_val_t align) {
  ++g_allocations;
  const std::size_t a = static_cast<std::size_t>(align);
  const std::size_t rounded = (size + a - 1) / a * a;
  if (void* p = std::aligned_alloc(a, rounded == 0 ? a : rounded)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) {
  return CountedAllocate(size);
}
void* operator new[](std::size_t size) {
  return CountedAllocate(size);
}
void* operator new(std::size_t size, std::align_val_t align) {
  return CountedAllocateAligned(size, align);
}
void* operator new[](std::size_t size, std::align_val_t align) {
  return CountedAllocateAligned(size, align);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}

namespace uuvsmc::sim {

BOOST_AUTO_TEST_SUITE(allocation)

BOOST_AUTO_TEST_CASE(allocations_do_not_grow_with_the_number_of_samples) {
  const model::Vehicle vehicle(model::VehicleParams::Paper());
  const model::ThrusterLayout layout = model::ThrusterLayout::Paper();
  for (const IntegratorKind kind : {IntegratorKind::kCvode, IntegratorKind::kRk4}) {
    for (const char* name : {"paper-s1", "paper-s1-noise"}) {
      auto count = [&](double t_end) {
        scenario::Scenario s = scenario::FindBuiltinScenario(name);
        s.t_end = t_end;
        SimOptions o;
        o.integrator = kind;
        control::Pid pid(vehicle, control::PidGains{});
        observer::NoObserver obs;
        const long before = g_allocations.load();
        const RunResult r = RunClosedLoop(s, vehicle, layout, pid, obs, o);
        const long after = g_allocations.load();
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
