// No heap allocation on the hot path: Eshsmo::Step, Ffteso::Step, Fstsmc::Compute and Stismc::Compute, 10 000
// calls each after construction. A replacement global operator new/delete (this executable only, test_alloc)
// counts every allocation; the count must not change across the loops.
#include <boost/test/unit_test.hpp>

#include <Eigen/Core>
#include <cmath>
#include <cstdlib>

#include <memory>
#include <random>
#include <vector>

#include "uuvsmc/control/fstsmc.hpp"
#include "uuvsmc/control/open_loop.hpp"
#include "uuvsmc/control/stismc.hpp"
#include "random_layouts.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/observer/eshsmo.hpp"
#include "uuvsmc/observer/ffteso.hpp"

#define UUVSMC_DEFINE_COUNTING_NEW
#include "counting_new.hpp"

namespace {

using uuvsmc::StepStatus;
using uuvsmc::Vector6;

constexpr int kSteps = 10000;

uuvsmc::signals::ControlInput Input(int k) {
  uuvsmc::signals::ControlInput in;
  const double t = 1e-3 * k;
  in.t = t;
  in.eta << 0.1 * t, -0.2, 0.3, 0.01, -0.02, 0.5 + 0.001 * k;
  in.v_r << 0.2, -0.1, 0.05, 0.01, 0.02, -0.01;
  in.ref.eta_d << 0.0, 0.1, 0.2, 0.0, 0.0, 0.4;
  in.ref.eta_d_dot << 0.25, 0.0, 0.05, 0.0, 0.0, 0.0;
  in.estimate.v_f_hat << 0.1, -0.1, 0.0, 0.0, 0.0, 0.0;
  in.estimate.v_f_hat_dot << (k % 2 == 0 ? 20.0 : -20.0), 0.0, 0.0, 0.0, 0.0, 0.0;
  return in;
}

template <class Controller>
long ControllerAllocations(Controller& controller) {
  controller.Reset(Input(0));
  Vector6 tau;
  const long before = uuvsmc::test::AllocationCount();
  int failures = 0;
  for (int k = 0; k < kSteps; ++k) failures += controller.Compute(Input(k), 1e-3, &tau) == StepStatus::kOk ? 0 : 1;
  const long count = uuvsmc::test::AllocationCount() - before;
  BOOST_TEST(failures == 0);
  return count;
}

template <class Observer>
long ObserverAllocations(Observer& observer) {
  Vector6 eta, v, tau;
  eta << 1.0, 2.0, 3.0, 0.01, 0.02, 0.3;
  v << 0.1, 0.0, -0.1, 0.0, 0.01, 0.0;
  tau << 100.0, -50.0, 20.0, 5.0, -5.0, 10.0;
  observer.Reset(eta, v);
  const long before = uuvsmc::test::AllocationCount();
  int failures = 0;
  for (int k = 0; k < kSteps; ++k) {
    eta[0] += 1e-4;
    failures += observer.Step(eta, v, tau, 1e-4) == StepStatus::kOk ? 0 : 1;
  }
  const long count = uuvsmc::test::AllocationCount() - before;
  BOOST_TEST(failures == 0);
  return count;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(step_allocations)

BOOST_AUTO_TEST_CASE(counter_sees_allocations) {
  // The replacement is active: a vector allocation is counted (otherwise the zero counts below prove nothing).
  const long before = uuvsmc::test::AllocationCount();
  auto* v = new std::vector<double>(100, 1.0);
  delete v;
  BOOST_TEST(uuvsmc::test::AllocationCount() - before >= 2);
}

BOOST_AUTO_TEST_CASE(counter_sees_eigen_and_c_allocations) {
  // Eigen's dynamic matrices allocate with std::malloc, not operator new: the counter must see them too, or the
  // zero counts below would not cover a dynamic-size Eigen temporary in a hot path.
  if constexpr (!uuvsmc::test::kCountsCAllocations) return;  // ASan owns malloc: only operator new is counted
  long before = uuvsmc::test::AllocationCount();
  {
    Eigen::VectorXd v = Eigen::VectorXd::Constant(1000, 1.0);
    BOOST_TEST(v.sum() == 1000.0);
  }
  BOOST_TEST(uuvsmc::test::AllocationCount() - before == 1);
  before = uuvsmc::test::AllocationCount();
  void* p = std::malloc(64);
  void* q = std::calloc(4, 16);
  std::free(p);
  std::free(q);
  BOOST_TEST(uuvsmc::test::AllocationCount() - before == 2);
}

BOOST_AUTO_TEST_CASE(controllers_do_not_allocate) {
  const uuvsmc::model::Vehicle vehicle(uuvsmc::model::VehicleParams::Paper());
  uuvsmc::control::Fstsmc fstsmc(vehicle, uuvsmc::control::FstsmcGains{});
  BOOST_TEST(ControllerAllocations(fstsmc) == 0);
  for (const auto variant : {uuvsmc::control::StismcGains::Variant::kIsm,
                             uuvsmc::control::StismcGains::Variant::kReaching,
                             uuvsmc::control::StismcGains::Variant::kPaperLike}) {
    uuvsmc::control::StismcGains gains;
    gains.variant = variant;
    uuvsmc::control::Stismc stismc(vehicle, gains);
    BOOST_TEST(ControllerAllocations(stismc) == 0);
  }
}

BOOST_AUTO_TEST_CASE(open_loop_compute_does_not_allocate) {
  // control::OpenLoop::Compute over 10 000 samples (10 s) of a wrench table and of an 8-thruster step schedule,
  // plus model::Saturate of each thruster command: the moving index and the inline ThrusterVector need no heap.
  auto table = std::make_shared<uuvsmc::signals::Schedule>();
  table->form = uuvsmc::signals::Schedule::Form::kTable;
  table->field = "open_loop.wrench.table";
  auto steps = std::make_shared<uuvsmc::signals::Schedule>();
  steps->target = uuvsmc::signals::Schedule::Target::kThrusters;
  steps->form = uuvsmc::signals::Schedule::Form::kSteps;
  steps->field = "open_loop.thrusters.steps";
  for (int i = 0; i < 20; ++i) {
    table->times.push_back(0.5 * i);
    table->values.push_back(uuvsmc::ThrusterVector::Constant(6, 10.0 * i));
    steps->times.push_back(0.5 * i);
    steps->values.push_back(uuvsmc::ThrusterVector::Constant(8, 500.0 * i - 4000.0));
  }
  uuvsmc::control::OpenLoop wrench(table);
  BOOST_TEST(ControllerAllocations(wrench) == 0);
  uuvsmc::control::OpenLoop thrusters(steps);
  BOOST_TEST(ControllerAllocations(thrusters) == 0);
  const uuvsmc::model::ThrusterLayout layout = uuvsmc::model::ThrusterLayout::Paper();
  const long before = uuvsmc::test::AllocationCount();
  double sum = 0.0;
  for (const uuvsmc::ThrusterVector& u : steps->values) sum += uuvsmc::model::Saturate(layout, u).tau_applied[2];
  BOOST_TEST(uuvsmc::test::AllocationCount() - before == 0);
  BOOST_TEST(std::isfinite(sum));
}

BOOST_AUTO_TEST_CASE(observers_do_not_allocate) {
  const uuvsmc::model::Vehicle vehicle(uuvsmc::model::VehicleParams::Paper());
  uuvsmc::observer::Eshsmo eshsmo(vehicle, uuvsmc::observer::EshsmoGains{});
  BOOST_TEST(ObserverAllocations(eshsmo) == 0);
  uuvsmc::observer::Ffteso ffteso(vehicle, uuvsmc::observer::FftesoGains{});
  BOOST_TEST(ObserverAllocations(ffteso) == 0);
}

BOOST_AUTO_TEST_CASE(allocation_does_not_allocate_for_6_and_16_thrusters) {
  // model::Allocate and the per-thruster sums of the metrics, for the smallest full-rank count and the capacity,
  // with commands that saturate some thrusters and commands that saturate none.
  std::mt19937_64 rng(11);
  for (const int n : {6, uuvsmc::kMaxThrusters}) {
    const uuvsmc::model::ThrusterLayout layout(uuvsmc::test::RandomThrusters(n, rng));
    Vector6 tau;
    tau << 30.0, -20.0, 10.0, 5.0, -5.0, 8.0;
    double sink = 0.0;
    int saturated = 0;
    const long before = uuvsmc::test::AllocationCount();
    for (int k = 0; k < kSteps; ++k) {
      const uuvsmc::model::Allocation a = uuvsmc::model::Allocate(layout, (k % 2 == 0 ? 0.1 : 100.0) * tau);
      sink += a.tau_applied[0] + uuvsmc::model::ThrustSquaredNorm(a.u) + uuvsmc::model::ThrustSum(a.u_command);
      saturated += a.any_saturated() ? 1 : 0;
    }
    const long count = uuvsmc::test::AllocationCount() - before;
    BOOST_TEST_CONTEXT("n = " << n) {
      BOOST_TEST(count == 0);
      BOOST_TEST(std::isfinite(sink));
      BOOST_TEST(saturated > 0);  // both regimes ran
      BOOST_TEST(saturated < kSteps);
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
