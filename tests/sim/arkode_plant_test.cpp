// The ARKODE plant (sim/plant.hpp ArkodePlant, ERKStep with Zonneveld 5-3-4): the closed loop against a fine RK4
// on paper-s1, error control over a long held period, the mapping of SUNDIALS flags and right-hand-side refusals
// to RunStatus, statistics across the per-period resets, and the move-only RAII wrapper.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "plant_fixtures.hpp"
#include "uuvsmc/control/fstsmc.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/observer/observer.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/closed_loop.hpp"
#include "uuvsmc/sim/plant.hpp"

namespace uuvsmc::sim {
namespace {

// The smooth open-loop manoeuvre of plant_test.cpp.
using plant_fixtures::kHeldWrench;
using plant_fixtures::PaperVehicle;
using plant_fixtures::SmoothInitialState;
using plant_fixtures::SmoothManoeuvre;

std::string Message(const PlantStatus& s, const ArkodePlant& plant) { return Describe(s, plant.solver_message()); }

}  // namespace

BOOST_AUTO_TEST_SUITE(arkode_plant)

BOOST_AUTO_TEST_CASE(closed_loop_paper_s1_agrees_with_fine_rk4) {
  // paper-s1 (FSTSMC, no observer, saturated start) for 20 s with ARKODE at the reproduction's tolerances
  // (rtol 1e-8, atol 1e-10) against RK4 with 10 steps per period (h = 1e-4 s; its global error, C h⁴ with the
  // RK4 error of 4e-12 m at h = 1e-3 s (benchmarks/README.md), is ~1e-15 here, nothing next to the bound).
  // Bound: every accepted ERKStep step has a weighted RMS error estimate ≤ 1, so each of the 12 components errs by
  // at most √12 (rtol |x_i| + atol) per step; N steps without amplification give N √12 (rtol X + atol), X the
  // largest |x_i| on the run. That is the tolerance's promise; the measured error is printed beside it.
  scenario::Scenario s = scenario::FindBuiltinScenario("paper-s1");
  s.t_end = 20.0;
  const model::ThrusterLayout layout = model::ThrusterLayout::Paper();
  auto run = [&](IntegratorKind kind, int rk4_substeps) {
    SimOptions o;
    o.integrator = kind;
    o.rk4_substeps = rk4_substeps;
    control::Fstsmc controller(PaperVehicle(), control::FstsmcGains{});
    observer::NoObserver obs;
    RunResult r = RunClosedLoop(s, PaperVehicle(), layout, controller, obs, o);
    BOOST_TEST_REQUIRE(r.status.ok(), r.status.message);
    return r;
  };
  const RunResult arkode = run(IntegratorKind::kArkode, 1);
  const RunResult reference = run(IntegratorKind::kRk4, 10);
  BOOST_REQUIRE_EQUAL(arkode.log.size(), reference.log.size());
  double worst = 0.0;
  double largest = 0.0;
  int saturated = 0;
  for (std::size_t k = 0; k < arkode.log.size(); ++k) {
    const LogRow& a = arkode.log[k];
    const LogRow& b = reference.log[k];
    BOOST_REQUIRE_EQUAL(a.t, b.t);
    worst = std::max({worst, (a.eta - b.eta).cwiseAbs().maxCoeff(), (a.v_r - b.v_r).cwiseAbs().maxCoeff()});
    largest = std::max({largest, b.eta.cwiseAbs().maxCoeff(), b.v_r.cwiseAbs().maxCoeff()});
    if (b.saturated_mask != 0) ++saturated;
  }
  const SimOptions defaults;
  const double steps = static_cast<double>(arkode.stats.steps);
  const double bound = steps * std::sqrt(12.0) * (defaults.rtol * largest + defaults.atol);
  const double periods = static_cast<double>(arkode.log.size() - 1);
  BOOST_TEST_MESSAGE("ARKODE vs RK4 (h = 1e-4 s) over 20 s: max |x_ARKODE - x_RK4| = "
                     << worst << ", bound " << bound << ", steps/period " << steps / periods << ", RHS/period "
                     << static_cast<double>(arkode.stats.rhs_evals) / periods << ", error-test failures "
                     << arkode.stats.error_test_failures);
  BOOST_TEST(worst <= bound);
  BOOST_TEST(saturated > 100);  // the comparison covers the saturated start, where the held wrench jumps most
  BOOST_TEST(arkode.stats.reinitialisations == 20000);
  // One reset per period, and the first step tries the whole period: the plant's time scales (≳ 0.4 s) are far
  // longer than 1 ms, so at most a few periods may need a second step.
  BOOST_TEST(arkode.stats.steps >= 20000);
  BOOST_TEST(steps <= 1.5 * periods);
}

BOOST_AUTO_TEST_CASE(error_control_over_a_long_held_period) {
  // One 10 s period: the first step (10 s) must be rejected and the step adapted. Reference: RK4 at h = 1 ms
  // (error ≲ 2e-12 on this manoeuvre, plant_test.cpp). Three decades of tolerance must buy at least one decade of
  // accuracy (global error roughly proportional to the tolerance, not exactly), and the tight run is accurate in
  // absolute terms: 1e-9 relative on O(1) states, a factor 100 for accumulation over 10 s.
  const PlantModel model = SmoothManoeuvre();
  const Vector12 x0 = SmoothInitialState();
  Rk4Plant rk4(model, 1e-3);
  BOOST_REQUIRE(rk4.Reset(0.0, x0).ok());
  BOOST_REQUIRE(rk4.BeginPeriod(kHeldWrench, 10.0).ok());
  BOOST_REQUIRE(rk4.AdvanceTo(10.0).ok());
  std::vector<double> errors;
  std::vector<long> steps;
  for (const double rtol : {1e-6, 1e-9}) {
    SimOptions o;
    o.rtol = rtol;
    o.atol = rtol * 1e-2;
    ArkodePlant plant(model, o);
    BOOST_REQUIRE(plant.Reset(0.0, x0).ok());
    BOOST_REQUIRE(plant.BeginPeriod(kHeldWrench, 10.0).ok());
    const PlantStatus st = plant.AdvanceTo(10.0);
    BOOST_REQUIRE_MESSAGE(st.ok(), Message(st, plant));
    BOOST_TEST(plant.time() == 10.0);
    errors.push_back((plant.state() - rk4.state()).cwiseAbs().maxCoeff());
    steps.push_back(plant.stats().steps);
    BOOST_TEST_MESSAGE("rtol " << rtol << ": error " << errors.back() << ", " << plant.stats().steps << " steps, "
                               << plant.stats().error_test_failures << " error-test failures");
    BOOST_TEST(plant.stats().error_test_failures >= 1);  // the 10 s first step cannot pass
    BOOST_TEST(plant.stats().rhs_evals >= 5 * plant.stats().steps);  // 5 stages per step
  }
  BOOST_TEST(errors[1] < errors[0] / 10.0);
  BOOST_TEST(errors[1] < 1e-7);
  BOOST_TEST(steps[1] > steps[0]);
}

BOOST_AUTO_TEST_CASE(a_non_finite_right_hand_side_is_reported_with_its_time) {
  // τ_E,x(t) = DBL_MAX + DBL_MAX sin(t): finite at t = 0, +inf for t > 1e-16. ERKStep cannot retry after the
  // refusal of a later stage; the failure must name the non-finite right-hand side at the stage's time, and the
  // plant stays at the last accepted point (t = 0).
  const PlantModel model = plant_fixtures::OverflowingDisturbance();
  ArkodePlant plant(model, SimOptions{});
  BOOST_REQUIRE(plant.Reset(0.0, Vector12::Zero()).ok());
  BOOST_REQUIRE(plant.BeginPeriod(Vector6::Zero(), 1e-3).ok());
  const PlantStatus s = plant.AdvanceTo(1e-3);
  const std::string message = Message(s, plant);
  BOOST_TEST_MESSAGE(message);
  BOOST_TEST(static_cast<int>(s.code) == static_cast<int>(RunStatusCode::kNonFinite));
  BOOST_TEST(static_cast<int>(s.rhs) == static_cast<int>(StepStatus::kNonFinite));
  BOOST_TEST(std::string(s.call) == "ERKStepEvolve");
  BOOST_TEST(s.flag < 0);
  BOOST_TEST(s.t > 0.0);  // a stage time inside the first step
  BOOST_TEST(s.t <= 1e-3);
  BOOST_TEST(plant.time() == 0.0);
  BOOST_TEST(message.find("non-finite value in the plant right-hand side at t=") != std::string::npos);
  BOOST_TEST(message.find("ERKStepEvolve returned ARK_") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(the_euler_singularity_is_reported_with_time_and_state) {
  // θ(0) = 89.9° (|cos θ| = 1.75e-3) and q = 1 rad/s, φ = ψ = 0, so θ̇ = q: θ passes the threshold |cos θ| = 1e-3
  // (θ = 89.943°) after ≈ 0.75 ms, inside the first step of the 1 ms period. The refusing stage is the cause.
  Vector12 x0 = Vector12::Zero();
  x0[4] = DegToRad(89.9);
  x0[10] = 1.0;
  ArkodePlant plant(PlantModel(PaperVehicle(), scenario::Signal6{}, scenario::Signal6{}), SimOptions{});
  BOOST_REQUIRE(plant.Reset(0.0, x0).ok());
  BOOST_REQUIRE(plant.BeginPeriod(Vector6::Zero(), 1e-3).ok());
  const PlantStatus s = plant.AdvanceTo(1e-3);
  const std::string message = Message(s, plant);
  BOOST_TEST_MESSAGE(message);
  BOOST_TEST(static_cast<int>(s.code) == static_cast<int>(RunStatusCode::kEulerSingularity));
  BOOST_TEST(static_cast<int>(s.rhs) == static_cast<int>(StepStatus::kEulerSingularity));
  BOOST_TEST(s.t > 5e-4);
  BOOST_TEST(s.t <= 1e-3);
  BOOST_TEST(std::fabs(std::cos(s.state[4])) <= model::kEulerCosThreshold);
  BOOST_TEST(message.find("Euler singularity at t=") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(too_much_work_is_reported_with_the_flag_name_and_the_last_accepted_step) {
  // One step allowed per ERKStepEvolve call, over a 0.1 s period at rtol 1e-12: the first step (0.1 s) fails the
  // error test and is cut, one shorter step is accepted, and the call stops with ARK_TOO_MUCH_WORK there.
  SimOptions o;
  o.rtol = 1e-12;
  o.atol = 1e-14;
  o.cvode_max_steps = 1;
  ArkodePlant plant(SmoothManoeuvre(), o);
  BOOST_REQUIRE(plant.Reset(0.0, SmoothInitialState()).ok());
  BOOST_REQUIRE(plant.BeginPeriod(kHeldWrench, 0.1).ok());
  const PlantStatus s = plant.AdvanceTo(0.1);
  const std::string message = Message(s, plant);
  BOOST_TEST_MESSAGE(message);
  BOOST_TEST(static_cast<int>(s.code) == static_cast<int>(RunStatusCode::kIntegratorFailure));
  BOOST_TEST(s.flag == -1);  // ARK_TOO_MUCH_WORK in arkode.h
  BOOST_TEST(std::string(s.call) == "ERKStepEvolve");
  BOOST_TEST(message.find("ARK_TOO_MUCH_WORK") != std::string::npos);
  BOOST_TEST(message.find("integrator failure at t=") != std::string::npos);
  BOOST_TEST(plant.stats().steps == 1);
  BOOST_TEST(s.t > 0.0);
  BOOST_TEST(s.t < 0.1);
  BOOST_TEST(plant.time() == s.t);
  BOOST_TEST((s.state - plant.state()).cwiseAbs().maxCoeff() == 0.0);
  BOOST_TEST((plant.state() - SmoothInitialState()).cwiseAbs().maxCoeff() > 0.0);  // the accepted step moved it
}

BOOST_AUTO_TEST_CASE(targets_outside_the_held_period_are_refused) {
  ArkodePlant plant(SmoothManoeuvre(), SimOptions{});
  BOOST_REQUIRE(plant.Reset(0.0, SmoothInitialState()).ok());
  BOOST_TEST(!plant.AdvanceTo(1e-3).ok());  // no period begun yet
  BOOST_REQUIRE(plant.BeginPeriod(kHeldWrench, 1e-3).ok());
  const PlantStatus beyond = plant.AdvanceTo(2e-3);
  BOOST_TEST(static_cast<int>(beyond.code) == static_cast<int>(RunStatusCode::kIntegratorFailure));
  BOOST_TEST(plant.time() == 0.0);
  BOOST_TEST(!plant.BeginPeriod(kHeldWrench, 0.0).ok());  // a period must end after the current time
  BOOST_TEST(!plant.Reset(0.0, Vector12::Constant(std::nan(""))).ok());
}

BOOST_AUTO_TEST_CASE(statistics_accumulate_over_resets) {
  // Ten periods of 1 ms, with interior targets (observer sub-samples) in the even ones: the totals must equal the
  // sums of per-period counts measured with fresh plants, and the states must agree exactly (a reset keeps
  // nothing of the previous period).
  const PlantModel model = SmoothManoeuvre();
  const SimOptions o;
  ArkodePlant plant(model, o);
  BOOST_REQUIRE(plant.Reset(0.0, SmoothInitialState()).ok());
  long steps_sum = 0;
  long rhs_sum = 0;
  for (int k = 0; k < 10; ++k) {
    const double t0 = k * 1e-3;
    const double t1 = (k + 1) * 1e-3;
    ArkodePlant single(model, o);
    BOOST_REQUIRE(single.Reset(t0, plant.state()).ok());
    for (ArkodePlant* p : {&single, &plant}) {
      BOOST_REQUIRE(p->BeginPeriod(kHeldWrench, t1).ok());
      if (k % 2 == 0) {
        for (int j = 1; j < 4; ++j) BOOST_REQUIRE(p->AdvanceTo(t0 + j * 2.5e-4).ok());
      }
      BOOST_REQUIRE(p->AdvanceTo(t1).ok());
    }
    steps_sum += single.stats().steps;
    rhs_sum += single.stats().rhs_evals;
    BOOST_TEST(plant.time() == t1);
    BOOST_TEST((plant.state() - single.state()).cwiseAbs().maxCoeff() == 0.0);
  }
  BOOST_TEST(plant.stats().reinitialisations == 10);
  BOOST_TEST(plant.stats().steps == steps_sum);
  BOOST_TEST(plant.stats().rhs_evals == rhs_sum);
  BOOST_TEST(plant.stats().steps >= 10);
  // A fresh Reset starts the counters again, although ARKODE's own run on.
  BOOST_REQUIRE(plant.Reset(0.0, SmoothInitialState()).ok());
  BOOST_TEST(plant.stats().steps == 0);
  BOOST_TEST(plant.stats().rhs_evals == 0);
  BOOST_REQUIRE(plant.BeginPeriod(kHeldWrench, 1e-3).ok());
  BOOST_REQUIRE(plant.AdvanceTo(1e-3).ok());
  ArkodePlant fresh(model, o);
  BOOST_REQUIRE(fresh.Reset(0.0, SmoothInitialState()).ok());
  BOOST_REQUIRE(fresh.BeginPeriod(kHeldWrench, 1e-3).ok());
  BOOST_REQUIRE(fresh.AdvanceTo(1e-3).ok());
  BOOST_TEST(plant.stats().steps == fresh.stats().steps);
  BOOST_TEST(plant.stats().rhs_evals == fresh.stats().rhs_evals);
}

BOOST_AUTO_TEST_CASE(arkode_plant_survives_a_move) {
  plant_fixtures::CheckSurvivesAMove<ArkodePlant>();
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace uuvsmc::sim
