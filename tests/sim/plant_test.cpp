// The plant integrators (sim/plant.hpp): CVODE against RK4 on a smooth open-loop manoeuvre, RK4's order, energy
// dissipation along CVODE solutions, SUNDIALS error flags, and the move-only RAII wrapper.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "plant_fixtures.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/sim/plant.hpp"

namespace uuvsmc::sim {
namespace {

using plant_fixtures::kHeldWrench;
using plant_fixtures::PaperVehicle;
using plant_fixtures::SmoothInitialState;
using plant_fixtures::SmoothManoeuvre;

// The paper's vehicle without quadratic damping: D_N(v)v = diag(d_i|v_i|)v has a discontinuous second derivative
// where a velocity crosses zero, which lowers RK4's observed order; the order test needs a C^∞ right-hand side.
const model::Vehicle& SmoothVehicle() {
  static const model::Vehicle kVehicle = [] {
    model::VehicleParams p = model::VehicleParams::Paper();
    p.quadratic_damping.setZero();
    return model::Vehicle(p);
  }();
  return kVehicle;
}

constexpr double kHorizon = 10.0;  // s

Vector12 IntegrateCvode(const PlantModel& model, const SimOptions& options, const Vector12& x0, const Vector6& tau,
                        double t_end) {
  CvodePlant plant(model, options);
  BOOST_REQUIRE(plant.Reset(0.0, x0).ok());
  BOOST_REQUIRE(plant.BeginPeriod(tau, t_end).ok());
  const PlantStatus s = plant.AdvanceTo(t_end);
  BOOST_REQUIRE_MESSAGE(s.ok(), Describe(s, plant.solver_message()));
  BOOST_REQUIRE_EQUAL(plant.time(), t_end);
  return plant.state();
}

Vector12 IntegrateRk4(const PlantModel& model, double h, const Vector12& x0, const Vector6& tau, double t_end) {
  Rk4Plant plant(model, h);
  BOOST_REQUIRE(plant.Reset(0.0, x0).ok());
  BOOST_REQUIRE(plant.BeginPeriod(tau, t_end).ok());
  const PlantStatus s = plant.AdvanceTo(t_end);
  BOOST_REQUIRE_MESSAGE(s.ok(), Describe(s));
  BOOST_REQUIRE_EQUAL(plant.stats().steps, static_cast<long>(std::llround(t_end / h)));
  return plant.state();
}

SimOptions CvodeOptions(CvodeMethod method, double rtol) {
  SimOptions o;
  o.cvode_method = method;
  o.rtol = rtol;
  o.atol = rtol * 1e-2;  // the state components are O(0.01 … 1)
  return o;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(plant)

BOOST_AUTO_TEST_CASE(right_hand_side_matches_the_model_equations) {
  // ẋ from PlantModel against (6) + (8) assembled here from the model's parts, at a generic state and time.
  const PlantModel model = SmoothManoeuvre();
  const Vector12 x = SmoothInitialState();
  const double t = 1.3;
  Vector12 x_dot;
  BOOST_REQUIRE(model.Derivative(t, x, kHeldWrench, &x_dot) == StepStatus::kOk);
  Matrix6 j;
  BOOST_REQUIRE(model::Jacobian(x.head<6>(), &j) == StepStatus::kOk);
  const Vector6 eta_dot = j * x.tail<6>() + model.current().Evaluate(t);
  const model::Vehicle& v = PaperVehicle();
  const Vector6 v_dot =
      v.mass_matrix_inverse() * (kHeldWrench + model.disturbance().Evaluate(t) - v.F(x.tail<6>(), x.head<6>()));
  BOOST_TEST((x_dot.head<6>() - eta_dot).cwiseAbs().maxCoeff() <= 1e-14);
  BOOST_TEST((x_dot.tail<6>() - v_dot).cwiseAbs().maxCoeff() <= 1e-14);

  // At θ = 90° the right-hand side refuses (a status, not NaN) and leaves the output untouched.
  Vector12 singular = x;
  singular[4] = DegToRad(90.0);
  Vector12 out = Vector12::Constant(7.0);
  BOOST_TEST(static_cast<int>(model.Derivative(t, singular, kHeldWrench, &out)) ==
             static_cast<int>(StepStatus::kEulerSingularity));
  BOOST_TEST(out == Vector12::Constant(7.0));
  Vector12 bad = x;
  bad[7] = std::nan("");
  BOOST_TEST(static_cast<int>(model.Derivative(t, bad, kHeldWrench, &out)) == static_cast<int>(StepStatus::kNonFinite));
}

BOOST_AUTO_TEST_CASE(cvode_error_shrinks_as_rtol_tightens) {
  // Reference: RK4 with h = 1 ms. Its global error is C h⁴ (≲ 3e-8 at h = 25 ms here, so ≈ 3e-8/25⁴ ≈ 1e-13 at
  // 1 ms, even allowing the quadratic damping's |v| to cost it an order: ≈ 3e-8/25³ ≈ 2e-12), plus round-off,
  // ~1e-13 over 1e4 steps: far below the CVODE errors compared (≥ 1e-9).
  const PlantModel model = SmoothManoeuvre();
  const Vector12 x0 = SmoothInitialState();
  const Vector12 reference = IntegrateRk4(model, 1e-3, x0, kHeldWrench, kHorizon);
  for (const CvodeMethod method : {CvodeMethod::kAdams, CvodeMethod::kBdf}) {
    std::vector<double> errors;
    for (const double rtol : {1e-4, 1e-6, 1e-8}) {
      const Vector12 x = IntegrateCvode(model, CvodeOptions(method, rtol), x0, kHeldWrench, kHorizon);
      errors.push_back((x - reference).cwiseAbs().maxCoeff());
      BOOST_TEST_MESSAGE("method " << static_cast<int>(method) << " rtol " << rtol << " error " << errors.back());
    }
    // Two decades of tolerance must buy at least one decade of accuracy (CVODE's global error is roughly
    // proportional to the tolerance, but not exactly; a factor 10 per factor 100 leaves room for that).
    BOOST_TEST(errors[1] < errors[0] / 10.0);
    BOOST_TEST(errors[2] < errors[1] / 10.0);
    // And the tightest run is accurate in absolute terms: 1e-8 relative tolerance on O(1) states, with a factor
    // 100 for global accumulation over 10 s.
    BOOST_TEST(errors[2] < 1e-6);
  }
}

BOOST_AUTO_TEST_CASE(rk4_is_fourth_order) {
  // The error is measured as the largest deviation over the trajectory, sampled every 0.25 s (a multiple of every
  // step size used): a single final-time component can pass near zero and distort a ratio. Reference: CVODE
  // (Adams) at rtol 1e-12, dense output; RK4 at 1 ms, an independent method, agrees with it to ~1e-12, so the
  // reference error is far below the RK4 errors at h and h/2 that form the ratio. The vehicle has no quadratic
  // damping (SmoothVehicle), so the right-hand side is smooth.
  const PlantModel model = SmoothManoeuvre(SmoothVehicle());
  const Vector12 x0 = SmoothInitialState();
  constexpr int kSamples = 40;
  constexpr double kSpacing = kHorizon / kSamples;
  auto trajectory = [&](auto&& plant) {
    std::vector<Vector12> out;
    BOOST_REQUIRE(plant.Reset(0.0, x0).ok());
    BOOST_REQUIRE(plant.BeginPeriod(kHeldWrench, kHorizon).ok());
    for (int i = 1; i <= kSamples; ++i) {
      BOOST_REQUIRE(plant.AdvanceTo(i == kSamples ? kHorizon : i * kSpacing).ok());
      out.push_back(plant.state());
    }
    return out;
  };
  auto deviation = [](const std::vector<Vector12>& a, const std::vector<Vector12>& b) {
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, (a[i] - b[i]).cwiseAbs().maxCoeff());
    return worst;
  };
  SimOptions tight;
  tight.rtol = 1e-12;
  tight.atol = 1e-14;
  const std::vector<Vector12> reference = trajectory(CvodePlant(model, tight));
  const double reference_check = deviation(trajectory(Rk4Plant(model, 1e-3)), reference);
  for (const double h : {0.05, 0.025}) {
    const double e_h = deviation(trajectory(Rk4Plant(model, h)), reference);
    const double e_h2 = deviation(trajectory(Rk4Plant(model, h / 2.0)), reference);
    const double ratio = e_h / e_h2;
    BOOST_TEST_MESSAGE("RK4 error h=" << h << ": " << e_h << ", h/2: " << e_h2 << ", ratio " << ratio
                                      << "; reference check " << reference_check);
    BOOST_TEST(reference_check < e_h2 / 100.0);
    // Global error C h⁴: halving h divides it by 2⁴ = 16; [13, 19] allows the O(h⁵) remainder.
    BOOST_TEST(ratio >= 13.0);
    BOOST_TEST(ratio <= 19.0);
  }
}

BOOST_AUTO_TEST_CASE(energy_never_increases_without_input_and_current) {
  // With τ = 0, τ_E = 0, v_f = 0: d/dt (½vᵀMv + U(η)) = −vᵀD(v)v ≤ 0, because vᵀC(v)v = 0 (C skew-symmetric)
  // and dU/dt = gᵀv. Sampled every 10 ms of CVODE's dense output over 20 s.
  const PlantModel model(PaperVehicle(), scenario::Signal6{}, scenario::Signal6{});
  const model::Vehicle& vehicle = PaperVehicle();
  Vector12 x0;
  x0 << 0.0, 0.0, 0.0, DegToRad(20.0), DegToRad(15.0), 0.0, 0.8, 0.3, -0.2, 0.3, -0.2, 0.4;
  SimOptions o;
  o.rtol = 1e-10;
  o.atol = 1e-12;
  CvodePlant plant(model, o);
  BOOST_REQUIRE(plant.Reset(0.0, x0).ok());
  constexpr double kT = 20.0;
  constexpr int kSamples = 2000;  // h = 10 ms, even (Simpson)
  constexpr double kH = kT / kSamples;
  BOOST_REQUIRE(plant.BeginPeriod(Vector6::Zero(), kT).ok());

  auto energy = [&](const Vector12& x) {
    return vehicle.KineticEnergy(x.tail<6>()) + vehicle.PotentialEnergy(x.head<6>());
  };
  auto dissipation = [&](const Vector12& x) {
    const Vector6 v = x.tail<6>();
    return v.dot(vehicle.Damping(v) * v);
  };
  // Energy scale: kinetic plus potential energy above the upright minimum U(0).
  const double scale = vehicle.KineticEnergy(x0.tail<6>()) + vehicle.PotentialEnergy(x0.head<6>()) -
                       vehicle.PotentialEnergy(Vector6::Zero());
  // CVODE keeps each local error within rtol|x_i| + atol; allowing the global error a factor 1e3 over that,
  // |δE| ≤ ‖∇E‖ ‖δx‖ ≲ 2·1e3·rtol·scale = 2e-7·scale per sample, twice that for a difference of two samples.
  const double allowance = 4e3 * o.rtol * scale;

  std::vector<double> e(kSamples + 1), p(kSamples + 1);
  e[0] = energy(x0);
  p[0] = dissipation(x0);
  int increases = 0;
  double worst = -1e300;
  for (int i = 1; i <= kSamples; ++i) {
    const double t = i == kSamples ? kT : i * kH;
    const PlantStatus s = plant.AdvanceTo(t);
    BOOST_REQUIRE_MESSAGE(s.ok(), Describe(s, plant.solver_message()));
    e[i] = energy(plant.state());
    p[i] = dissipation(plant.state());
    worst = std::max(worst, e[i] - e[i - 1]);
    if (e[i] > e[i - 1] + allowance) ++increases;
  }
  BOOST_TEST_MESSAGE("largest sample-to-sample energy change " << worst << " J, allowance " << allowance << " J");
  BOOST_TEST(increases == 0);
  // The vehicle really loses energy (the test is not vacuous): most of it is gone after 20 s.
  BOOST_TEST(e[kSamples] - vehicle.PotentialEnergy(Vector6::Zero()) < 0.05 * scale);

  // Energy balance E(0) − E(T) = ∫ vᵀD(v)v dt, the integral by composite Simpson on the 10 ms samples. Its error
  // is ≤ T h⁴/180 max|P⁽⁴⁾| ≈ 20·1e-8/180·P(0)·ω⁴ ≈ 4e-3 J for P(0) ≈ 5 kW and rates ω ≤ 5 rad/s; 1e-5·scale
  // (≈ 0.06 J) leaves a factor 15.
  double integral = p[0] + p[kSamples];
  for (int i = 1; i < kSamples; ++i) integral += (i % 2 == 1 ? 4.0 : 2.0) * p[i];
  integral *= kH / 3.0;
  BOOST_TEST_MESSAGE("energy balance: lost " << e[0] - e[kSamples] << " J, dissipated " << integral << " J");
  BOOST_TEST(std::fabs((e[0] - e[kSamples]) - integral) <= 1e-5 * scale);
}

BOOST_AUTO_TEST_CASE(cvode_too_much_work_is_reported_with_the_flag_name) {
  SimOptions o;
  o.cvode_max_steps = 1;  // one step cannot cross 1 ms at rtol 1e-8 after a restart at order 1
  CvodePlant plant(SmoothManoeuvre(), o);
  BOOST_REQUIRE(plant.Reset(0.0, SmoothInitialState()).ok());
  BOOST_REQUIRE(plant.BeginPeriod(kHeldWrench, 1e-3).ok());
  const PlantStatus s = plant.AdvanceTo(1e-3);
  BOOST_TEST(!s.ok());
  BOOST_TEST(static_cast<int>(s.code) == static_cast<int>(RunStatusCode::kIntegratorFailure));
  BOOST_TEST(s.flag == -1);  // CV_TOO_MUCH_WORK in cvode.h
  BOOST_TEST(std::string(s.call) == "CVode");
  BOOST_TEST(s.t > 0.0);
  BOOST_TEST(s.t < 1e-3);
  const std::string message = Describe(s, plant.solver_message());
  BOOST_TEST_MESSAGE(message);
  BOOST_TEST(message.find("CV_TOO_MUCH_WORK") != std::string::npos);
  BOOST_TEST(message.find("integrator failure at t=") != std::string::npos);
  BOOST_TEST(plant.stats().steps == 1);
}

BOOST_AUTO_TEST_CASE(a_right_hand_side_that_refuses_fails_the_step_instead_of_passing_silently) {
  // τ_E,x(t) = DBL_MAX + DBL_MAX sin(t): finite (and enormous) at t = 0, +inf for t > 1e-16. Neither integrator
  // may return success over [0, 1 ms] (CVODE 6.4 would, after a zero first step, without the h_min and
  // internal-time checks of CvodePlant); both must name the non-finite right-hand side.
  const PlantModel model = plant_fixtures::OverflowingDisturbance();
  SimOptions o;
  CvodePlant cvode(model, o);
  Rk4Plant rk4(model, 1e-3);
  auto check = [&](auto& plant) {
    BOOST_REQUIRE(plant.Reset(0.0, Vector12::Zero()).ok());
    BOOST_REQUIRE(plant.BeginPeriod(Vector6::Zero(), 1e-3).ok());
    const PlantStatus s = plant.AdvanceTo(1e-3);
    BOOST_TEST_MESSAGE(Describe(s, plant.solver_message()));
    BOOST_TEST(static_cast<int>(s.code) == static_cast<int>(RunStatusCode::kNonFinite));
    BOOST_TEST(static_cast<int>(s.rhs) == static_cast<int>(StepStatus::kNonFinite));
    BOOST_TEST(s.t < 1e-3);
    BOOST_TEST(plant.time() < 1e-3);
  };
  check(cvode);
  check(rk4);
}

BOOST_AUTO_TEST_CASE(targets_outside_the_held_period_are_refused) {
  for (const bool use_cvode : {true, false}) {
    const PlantModel model = SmoothManoeuvre();
    SimOptions o;
    CvodePlant cvode(model, o);
    Rk4Plant rk4(model, 1e-4);
    auto check = [&](auto& plant) {
      BOOST_REQUIRE(plant.Reset(0.0, SmoothInitialState()).ok());
      BOOST_TEST(!plant.AdvanceTo(1e-3).ok());  // no period begun yet: nothing to integrate to
      BOOST_REQUIRE(plant.BeginPeriod(kHeldWrench, 1e-3).ok());
      const PlantStatus beyond = plant.AdvanceTo(2e-3);
      BOOST_TEST(static_cast<int>(beyond.code) == static_cast<int>(RunStatusCode::kIntegratorFailure));
      BOOST_TEST(plant.time() == 0.0);
      BOOST_TEST(!plant.BeginPeriod(kHeldWrench, 0.0).ok());  // a period must end after the current time
    };
    if (use_cvode) {
      check(cvode);
    } else {
      check(rk4);
    }
  }
}

BOOST_AUTO_TEST_CASE(cvode_statistics_accumulate_over_reinitialisations) {
  // Ten periods of 1 ms: the counters must add up across CVodeReInit (which zeroes CVODE's own counters), so the
  // total equals the sum of per-period counts measured here one period at a time with fresh plants.
  const PlantModel model = SmoothManoeuvre();
  SimOptions o;
  CvodePlant plant(model, o);
  BOOST_REQUIRE(plant.Reset(0.0, SmoothInitialState()).ok());
  long steps_sum = 0;
  long rhs_sum = 0;
  for (int k = 0; k < 10; ++k) {
    const double t0 = k * 1e-3;
    const double t1 = (k + 1) * 1e-3;
    CvodePlant single(model, o);
    BOOST_REQUIRE(single.Reset(t0, plant.state()).ok());
    BOOST_REQUIRE(single.BeginPeriod(kHeldWrench, t1).ok());
    BOOST_REQUIRE(single.AdvanceTo(t1).ok());
    steps_sum += single.stats().steps;
    rhs_sum += single.stats().rhs_evals;
    BOOST_REQUIRE(plant.BeginPeriod(kHeldWrench, t1).ok());
    BOOST_REQUIRE(plant.AdvanceTo(t1).ok());
    BOOST_TEST((plant.state() - single.state()).cwiseAbs().maxCoeff() == 0.0);
  }
  BOOST_TEST(plant.stats().reinitialisations == 10);
  BOOST_TEST(plant.stats().steps == steps_sum);
  BOOST_TEST(plant.stats().rhs_evals == rhs_sum);
  BOOST_TEST(plant.stats().steps >= 10);
}

BOOST_AUTO_TEST_CASE(cvode_plant_survives_a_move) {
  plant_fixtures::CheckSurvivesAMove<CvodePlant>();
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace uuvsmc::sim
