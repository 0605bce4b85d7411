// The exact gradient of the tracking objective (src/tune/tracking_gradient.cpp, docs/tuning.md "Exact gradient"):
// the Dual kernels against hand derivatives, the Dual run's values against the double run, and the Jacobian
// against central differences of the double objective (an independent evaluation: the double path Ipopt sees).
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <initializer_list>

#include <optional>
#include <vector>

#include "tune/gain_problem.hpp"
#include "tune/tracking.hpp"
#include "uuvsmc/control/fstsmc_kernels.hpp"
#include "uuvsmc/core/dual.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/tune/tune.hpp"
#include "tune_samples.hpp"

namespace uuvsmc::tune {
namespace {

TrackingEvaluator Evaluator(const scenario::Scenario& s) {
  return TrackingEvaluator(s, TrackingWeights{}, model::VehicleParams::Paper(), model::ThrusterLayout::Paper());
}

/// The paper's gains with every log-gain moved by `shift`·(a fixed pattern) and m by shift.
control::FstsmcGains Perturbed(double shift) {
  Eigen::VectorXd x = VariablesOf(control::FstsmcGains{});
  for (int j = 0; j < kVariables; ++j) x[j] += shift * std::sin(1.0 + 0.7 * j);
  return GainsOf(x, control::FstsmcGains{});
}

}  // namespace

BOOST_AUTO_TEST_SUITE(tracking_gradient)

// ⌈x⌋^a with a = (m−1)/m, (m−2)/m by hand: ∂/∂x = a|x|^(a−1), ∂/∂m = |x|^a ln|x| ∂a/∂m, ∂a/∂m = 1/m² and 2/m²
// (odd in x: the x-derivative is even, the m-derivative odd); at x = 0 the one-sided choice 0 for both.
BOOST_AUTO_TEST_CASE(signed_powers_of_m_against_hand_derivatives) {
  for (const double m : {2.5, 3.0, 7.0}) {
    for (const double x : {0.7, -0.7, 3.2, -1e-3}) {
      const Dual xd = DualVariable(x, 0);
      const Dual md = DualVariable(m, 1);
      const SignedPowPairOf<Dual> p = SignedPowsOfMOf<Dual>(xd, Dual(-1.0 / md));
      const double ax = std::fabs(x);
      const double sg = x > 0.0 ? 1.0 : -1.0;
      const double a1 = (m - 1.0) / m;
      const double a2 = (m - 2.0) / m;
      BOOST_TEST(p.first.value() == SignedPowsOfM(x, -1.0 / m).first);  // the double function's value, bit for bit
      BOOST_TEST(p.second.value() == SignedPowsOfM(x, -1.0 / m).second);
      BOOST_TEST(p.first.derivatives()[0] == a1 * std::pow(ax, a1 - 1.0), boost::test_tools::tolerance(1e-12));
      BOOST_TEST(p.second.derivatives()[0] == a2 * std::pow(ax, a2 - 1.0), boost::test_tools::tolerance(1e-12));
      BOOST_TEST(p.first.derivatives()[1] == sg * std::pow(ax, a1) * std::log(ax) / (m * m),
                 boost::test_tools::tolerance(1e-12));
      BOOST_TEST(p.second.derivatives()[1] == sg * std::pow(ax, a2) * std::log(ax) * 2.0 / (m * m),
                 boost::test_tools::tolerance(1e-12));
    }
    const SignedPowPairOf<Dual> zero = SignedPowsOfMOf<Dual>(DualVariable(0.0, 0), Dual(-1.0 / DualVariable(m, 1)));
    BOOST_TEST(zero.first.value() == 0.0);
    BOOST_TEST(zero.first.derivatives().isZero(0.0));
    BOOST_TEST(zero.second.derivatives().isZero(0.0));
  }
}

// Allocation with clipping by hand: ∂u_cmd/∂τ_j = column j of B⁺; a clipped thruster is the constant limit
// (derivative 0), an unclipped one passes; ∂τ_applied/∂τ_j = Σ over unclipped thrusters i of B_i B⁺_ij.
BOOST_AUTO_TEST_CASE(allocation_with_clipping_against_hand_derivatives) {
  const model::ThrusterLayout layout = model::ThrusterLayout::Paper();
  Vector6 tau;
  tau << 9000.0, -2000.0, 500.0, 300.0, -800.0, 1500.0;  // surge beyond what four thrusters give unclipped
  Vec6<Dual> td;
  for (int j = 0; j < 6; ++j) td[j] = DualVariable(tau[j], j);
  const model::AllocationOf<Dual> a = model::detail::AllocateOf<Dual>(layout, td);
  const model::Allocation ad = model::Allocate(layout, tau);
  BOOST_TEST_REQUIRE(ad.saturated_mask != 0);
  BOOST_TEST_REQUIRE(ad.saturated_mask != (1U << layout.size()) - 1U);  // some clipped, some not
  BOOST_TEST(a.saturated_mask == ad.saturated_mask);
  const AllocationMatrix& pinv = layout.pseudo_inverse();
  const ConfigurationMatrix& b = layout.configuration();
  Matrix6 expected = Matrix6::Zero();
  for (int i = 0; i < layout.size(); ++i) {
    const bool clipped = (ad.saturated_mask >> i) & 1U;
    BOOST_TEST(a.u[i].value() == ad.u[i], boost::test_tools::tolerance(1e-14));  // Eigen's product order
    for (int j = 0; j < 6; ++j) {
      BOOST_TEST(a.u_command[i].derivatives()[j] == pinv(i, j), boost::test_tools::tolerance(1e-14));
      BOOST_TEST(a.u[i].derivatives()[j] == (clipped ? 0.0 : pinv(i, j)), boost::test_tools::tolerance(1e-14));
    }
    if (!clipped) expected += b.col(i) * pinv.row(i);
  }
  for (int r = 0; r < 6; ++r) {
    for (int j = 0; j < 6; ++j) {
      BOOST_TEST(std::fabs(a.tau_applied[r].derivatives()[j] - expected(r, j)) <= 1e-13);  // entries O(1)
    }
    BOOST_TEST(a.tau_applied[r].value() == ad.tau_applied[r], boost::test_tools::tolerance(1e-14));
  }
}

// The Dual run takes the double run's values (to the rounding of Eigen's product order).
BOOST_AUTO_TEST_CASE(values_of_the_dual_run_equal_the_objective) {
  TrackingEvaluator e = Evaluator(test::ShortPaperS1(2.0));
  const control::FstsmcGains g;
  const std::optional<TrackingTerms> t = e.Simulate(g);
  const std::optional<TrackingJacobian> j = e.SimulateWithGradient(g, test::AllTuneVariables(), 2);
  BOOST_TEST_REQUIRE(t.has_value());
  BOOST_TEST_REQUIRE(j.has_value());
  for (int i = 0; i < kDof; ++i) {
    BOOST_TEST(j->terms.rmse[i] == t->rmse[i], boost::test_tools::tolerance(1e-12));
    BOOST_TEST(j->terms.itse[i] == t->itse[i], boost::test_tools::tolerance(1e-12));
  }
  BOOST_TEST(j->terms.total_variation == t->total_variation, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(j->terms.smooth_saturation == t->smooth_saturation, boost::test_tools::tolerance(1e-12));
}

namespace {

/// The Jacobian of `e` (SimulateWithGradient) against central differences of its double run (Simulate) with step h in
/// the log-gains, at Perturbed(shift) for each shift, row by row (rmse 0…5, itse 6…11, smooth saturation 12, total
/// variation 13, the cost J 14 normalised by `ref`): |exact − fd| ≤ entry_rel·|fd| + 1e-6·(the row's largest |fd|) +
/// the difference's rounding 8ε|term|/h.
void CheckAgainstCentralDifferences(TrackingEvaluator& e, const TrackingTerms& ref, const TrackingWeights& w,
                                    double h, std::initializer_list<double> shifts, double entry_rel) {
  constexpr double kEps = 2.220446049250313e-16;
  const auto rows = [&](const TrackingTerms& t, bool derivative) {
    Eigen::Matrix<double, 15, 1> r;
    const TrackingTerms zero;
    r << t.rmse, t.itse, t.smooth_saturation, t.total_variation,
        TrackingCost(t, ref, w) - (derivative ? TrackingCost(zero, ref, w) : 0.0);
    return r;
  };
  for (const double shift : shifts) {
    const control::FstsmcGains g = Perturbed(shift);
    const std::optional<TrackingJacobian> jac = e.SimulateWithGradient(g, test::AllTuneVariables(), 2);
    const std::optional<TrackingTerms> at = e.Simulate(g);
    BOOST_TEST_REQUIRE(jac.has_value());
    BOOST_TEST_REQUIRE(at.has_value());
    const Eigen::VectorXd x = VariablesOf(g);
    Eigen::Matrix<double, 15, kVariables> fd, exact;
    for (int j = 0; j < kVariables; ++j) {
      exact.col(j) = rows(jac->Column(j), true);
      Eigen::VectorXd xp = x, xm = x;
      xp[j] += h;
      xm[j] -= h;
      const std::optional<TrackingTerms> tp = e.Simulate(GainsOf(xp, g));
      const std::optional<TrackingTerms> tm = e.Simulate(GainsOf(xm, g));
      BOOST_TEST_REQUIRE(tp.has_value());
      BOOST_TEST_REQUIRE(tm.has_value());
      fd.col(j) = (rows(*tp, false) - rows(*tm, false)) / (2.0 * h);
    }
    const Eigen::Matrix<double, 15, 1> value = rows(*at, false);
    for (int r = 0; r < 15; ++r) {
      const double scale = fd.row(r).cwiseAbs().maxCoeff();
      const double rounding = 8.0 * kEps * std::fabs(value[r]) / h;
      for (int j = 0; j < kVariables; ++j) {
        const double err = std::fabs(exact(r, j) - fd(r, j));
        BOOST_TEST(err <= entry_rel * std::fabs(fd(r, j)) + 1e-6 * scale + rounding,
                   "shift " << shift << " row " << r << " j " << j << ": " << exact(r, j) << " vs " << fd(r, j)
                            << " (err/scale " << err / scale << ")");
      }
    }
  }
}

}  // namespace

// The Jacobian against central differences of the double objective (the path Ipopt sees) at three gain sets,
// term by term, on the first 3 s of paper-s1 (thrusters saturated in 80 % of the samples: the clip's derivative
// is exercised). The discretised objective is piecewise smooth with kinks that are dense in the gains: a clip
// switch at some sample, a sliding variable crossing 0 (where ⌈s⌋^a is steep), a Δu of the total variation
// crossing 0. A step of 1e-5 crosses several (measured: errors up to 3e-5 of the largest derivative), so the
// differences take h = 1e-7, which crosses few: relative 1e-6 of each entry plus 1e-6 of the row's largest, plus
// the difference's own rounding 8ε|term|/h.
BOOST_AUTO_TEST_CASE(jacobian_against_central_differences) {
  TrackingEvaluator e = Evaluator(test::ShortPaperS1(3.0));
  const TrackingWeights w;
  const std::optional<TrackingTerms> ref = e.Simulate(control::FstsmcGains{});
  BOOST_TEST_REQUIRE(ref.has_value());
  CheckAgainstCentralDifferences(e, *ref, w, 1e-7, {0.0, 0.3, -0.4}, 1e-6);
}

// A tracking tune with the exact gradient (asked for; the default is forward differences): each gradient is ⌈30/8⌉ = 4 Dual runs, the
// result is verified and does not depend on the thread count; and the gradient GainProblem hands Ipopt is
// TrackingCost of the Jacobian's columns at the free variables (m fixed: 0).
BOOST_AUTO_TEST_CASE(exact_tune_on_a_short_scenario_is_verified_and_deterministic) {
  TuneOptions o;
  o.objective = Objective::kTracking;
  o.scenario.t_end = 4.0;
  o.max_iter = 2;
  o.performance_constraints = false;
  o.gradient = GradientMethod::kExact;
  BOOST_TEST_REQUIRE((o.EffectiveGradient() == GradientMethod::kExact));
  const TuneResult a = Tune(o);
  BOOST_TEST(a.verified);
  BOOST_TEST(a.iterations >= 1);
  o.threads = 1;
  const TuneResult b = Tune(o);
  BOOST_TEST((a.gains.K1 - b.gains.K1).cwiseAbs().maxCoeff() == 0.0);
  BOOST_TEST((a.gains.C - b.gains.C).cwiseAbs().maxCoeff() == 0.0);
  BOOST_TEST(a.objective_final == b.objective_final);
}

// The boundary-layer signed powers of the smooth surrogate by hand: ⌈x⌋^a_ε = x (x² + ε²)^p, p = (a−1)/2, with
// ∂/∂x = (x² + ε²)^p + 2p x² (x² + ε²)^(p−1) (ε^(a−1) at x = 0: finite) and ∂/∂m = x (x² + ε²)^p ln(x² + ε²) ∂p/∂m,
// ∂p/∂m = 1/(2m²) for a = (m−1)/m and 1/m² for (m−2)/m; and within 1e-9 of ⌈x⌋^a where |x| ≫ ε.
BOOST_AUTO_TEST_CASE(smooth_signed_powers_against_hand_derivatives) {
  for (const double m : {2.5, 3.0, 7.0}) {
    for (const double eps : {1e-3, 0.05}) {
      for (const double x : {0.0, 0.7, -0.7, 3.2, -1e-3, 2e-4}) {
        const SignedPowPairOf<Dual> p = control::kernels::SmoothSignedPowsOfMOf<Dual>(
            DualVariable(x, 0), Dual(-1.0 / DualVariable(m, 1)), eps);
        const double r2 = x * x + eps * eps;
        const double p1 = -0.5 / m;  // ((m−1)/m − 1)/2
        const double p2 = -1.0 / m;  // ((m−2)/m − 1)/2
        BOOST_TEST(p.first.value() == x * std::pow(r2, p1), boost::test_tools::tolerance(1e-13));
        BOOST_TEST(p.second.value() == x * std::pow(r2, p2), boost::test_tools::tolerance(1e-13));
        BOOST_TEST(p.first.derivatives()[0] == std::pow(r2, p1) + 2.0 * p1 * x * x * std::pow(r2, p1 - 1.0),
                   boost::test_tools::tolerance(1e-12));
        BOOST_TEST(p.second.derivatives()[0] == std::pow(r2, p2) + 2.0 * p2 * x * x * std::pow(r2, p2 - 1.0),
                   boost::test_tools::tolerance(1e-12));
        BOOST_TEST(std::fabs(p.first.derivatives()[1] - x * std::pow(r2, p1) * std::log(r2) * 0.5 / (m * m)) <=
                   1e-12 * (1.0 + std::fabs(p.first.derivatives()[1])));
        BOOST_TEST(std::fabs(p.second.derivatives()[1] - x * std::pow(r2, p2) * std::log(r2) / (m * m)) <=
                   1e-12 * (1.0 + std::fabs(p.second.derivatives()[1])));
        if (x == 0.0) {  // the slope at 0: ε^(a−1), finite
          BOOST_TEST(p.first.derivatives()[0] == std::pow(eps, 2.0 * p1), boost::test_tools::tolerance(1e-12));
          BOOST_TEST(p.second.derivatives()[0] == std::pow(eps, 2.0 * p2), boost::test_tools::tolerance(1e-12));
        }
      }
    }
    // |x| ≫ ε: the exact pair, to the relative size of the boundary layer.
    const SignedPowPair exact = SignedPowsOfM(2.0, -1.0 / m);
    const SignedPowPairOf<double> near = control::kernels::SmoothSignedPowsOfMOf<double>(2.0, -1.0 / m, 1e-5);
    BOOST_TEST(near.first == exact.first, boost::test_tools::tolerance(1e-10));
    BOOST_TEST(near.second == exact.second, boost::test_tools::tolerance(1e-10));
  }
}

// ε = 0 is the controller's path bit for bit: the law with a zero boundary-layer vector equals the law without one,
// at a point where s ≠ 0 in every DOF and at one with s = 0 in a DOF.
BOOST_AUTO_TEST_CASE(law_with_zero_epsilon_is_bit_identical) {
  const model::Vehicle vehicle(model::VehicleParams::Paper());
  const control::FstsmcGains gains;
  const control::kernels::FstsmcGainsOf<double> g{gains.C, gains.K1, gains.K2, gains.K3, gains.K4, -1.0 / gains.m};
  const scenario::Scenario sc = scenario::FindBuiltinScenario("paper-s1");
  const signals::Reference ref = sc.reference->Evaluate(1.5);
  Vector6 v_r;
  v_r << 0.3, -0.1, 0.05, 0.01, -0.02, 0.03;
  const Vector6 zero = Vector6::Zero();
  for (const Vector6& eta : {Vector6(sc.eta0), Vector6(ref.eta_d)}) {
    control::kernels::FstsmcStepOf<double> a;
    control::kernels::FstsmcStepOf<double> b;
    const Vector6 eps = Vector6::Zero();
    BOOST_TEST_REQUIRE((control::kernels::FstsmcLaw<double>(vehicle, g, eta, v_r, ref, zero, zero, zero, zero, &a) ==
                        StepStatus::kOk));
    BOOST_TEST_REQUIRE((control::kernels::FstsmcLaw<double>(vehicle, g, eta, v_r, ref, zero, zero, zero, zero, &b,
                                                            &eps) == StepStatus::kOk));
    for (int i = 0; i < kDof; ++i) {
      BOOST_TEST(a.tau[i] == b.tau[i]);
      BOOST_TEST(a.zeta_dot[i] == b.zeta_dot[i]);
    }
  }
}

namespace {

/// The own loop's terms equal the registry run's to 1e-12 (the rounding of Eigen's product order), the saturated
/// count exactly.
void CheckSameTerms(const TrackingTerms& own, const TrackingTerms& t) {
  for (int i = 0; i < kDof; ++i) {
    BOOST_TEST(own.rmse[i] == t.rmse[i], boost::test_tools::tolerance(1e-12));
    BOOST_TEST(own.itse[i] == t.itse[i], boost::test_tools::tolerance(1e-12));
  }
  BOOST_TEST(own.total_variation == t.total_variation, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(own.smooth_saturation == t.smooth_saturation, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(own.saturation_fraction == t.saturation_fraction);
}

}  // namespace

// The tuner's own double loop (the surrogate's, here with every width 0) is a second implementation of the
// objective's run through the registry (sim::RunClosedLoop, control::Fstsmc, its sink): the same terms to the
// rounding of Eigen's product order, and the same count of saturated samples.
BOOST_AUTO_TEST_CASE(own_loop_equals_the_registry_run) {
  TrackingEvaluator e = Evaluator(test::ShortPaperS1(3.0));
  for (const double shift : {0.0, 0.3}) {
    const control::FstsmcGains g = Perturbed(shift);
    const std::optional<TrackingTerms> t = e.Simulate(g);
    const std::optional<TrackingTerms> own = e.SimulateOwnLoop(g);
    BOOST_TEST_REQUIRE(t.has_value());
    BOOST_TEST_REQUIRE(own.has_value());
    CheckSameTerms(*own, *t);
  }
}

// Under model mismatch (robust tuning's samples: the controller keeps the paper's model, the plant integrates
// another vehicle) the own loop integrates the plant's vehicle as the registry's two-vehicle run does: the same terms
// to 1e-12, and different terms from the one-vehicle run (so the plant is really the other vehicle). The Dual run of
// the same evaluator gives the double run's terms.
BOOST_AUTO_TEST_CASE(own_loop_equals_the_registry_run_under_model_mismatch) {
  model::VehicleParams plant = model::VehicleParams::Paper();
  plant.added_mass *= 1.3;
  plant.linear_damping *= 0.8;
  TrackingEvaluator e(test::ShortPaperS1(3.0), TrackingWeights{}, model::VehicleParams::Paper(), plant,
                      model::ThrusterLayout::Paper());
  TrackingEvaluator one = Evaluator(test::ShortPaperS1(3.0));
  for (const double shift : {0.0, 0.3}) {
    const control::FstsmcGains g = Perturbed(shift);
    const std::optional<TrackingTerms> t = e.Simulate(g);  // the registry's two-vehicle run
    const std::optional<TrackingTerms> own = e.SimulateOwnLoop(g);
    const std::optional<TrackingTerms> nominal = one.SimulateOwnLoop(g);
    BOOST_TEST_REQUIRE(t.has_value());
    BOOST_TEST_REQUIRE(own.has_value());
    BOOST_TEST_REQUIRE(nominal.has_value());
    CheckSameTerms(*own, *t);
    BOOST_TEST(std::abs(own->rmse[0] - nominal->rmse[0]) > 1e-6 * nominal->rmse[0]);
    const std::optional<TrackingJacobian> jac = e.SimulateWithGradient(g, test::AllTuneVariables(), 1, 32);
    BOOST_TEST_REQUIRE(jac.has_value());
    for (int i = 0; i < kDof; ++i) BOOST_TEST(jac->terms.rmse[i] == own->rmse[i], boost::test_tools::tolerance(1e-12));
  }
}

// The exact gradient of the SMOOTHED objective against central differences of the smoothed double run, at four
// gain sets on the first 3 s of paper-s1 (thrusters saturated in most samples): with every piece smoothed the
// objective is smooth, so a step of 1e-5, which crosses kinks of the exact loop (errors up to 3e-5 there), agrees
// to relative 1e-6 of each row's largest derivative (plus the difference's rounding and its h² error).
BOOST_AUTO_TEST_CASE(smoothed_jacobian_against_central_differences) {
  TrackingEvaluator e = Evaluator(test::ShortPaperS1(3.0));
  const TrackingWeights w;
  TrackingSmoothing sm = kDefaultSmoothing;
  sm.clip_width = 20.0;
  sm.tv_delta = 1.0;
  sm.excess_width = 5.0;
  e.SetSmoothing(sm, control::FstsmcGains{});
  BOOST_TEST_REQUIRE(e.epsilon().minCoeff() > 0.0);
  const std::optional<TrackingTerms> ref = e.Simulate(control::FstsmcGains{});
  BOOST_TEST_REQUIRE(ref.has_value());
  CheckAgainstCentralDifferences(e, *ref, w, 1e-5, {0.0, 0.3, -0.4, 0.8}, 0.0);
}

// The lane count changes how the directions are grouped, not the numbers: 8, 16 and 32 lanes give the same
// Jacobian to rounding.
BOOST_AUTO_TEST_CASE(lane_counts_give_the_same_jacobian) {
  TrackingEvaluator e = Evaluator(test::ShortPaperS1(1.0));
  e.SetSmoothing(kDefaultSmoothing, control::FstsmcGains{});
  const control::FstsmcGains g = Perturbed(0.2);
  const std::optional<TrackingJacobian> j8 = e.SimulateWithGradient(g, test::AllTuneVariables(), 2, 8);
  for (const int lanes : {16, 32}) {
    const std::optional<TrackingJacobian> j = e.SimulateWithGradient(g, test::AllTuneVariables(), 2, lanes);
    BOOST_TEST_REQUIRE(j8.has_value());
    BOOST_TEST_REQUIRE(j.has_value());
    BOOST_TEST((j->rmse - j8->rmse).cwiseAbs().maxCoeff() <= 1e-12 * j8->rmse.cwiseAbs().maxCoeff());
    BOOST_TEST((j->itse - j8->itse).cwiseAbs().maxCoeff() <= 1e-12 * j8->itse.cwiseAbs().maxCoeff());
    BOOST_TEST((j->total_variation - j8->total_variation).cwiseAbs().maxCoeff() <=
               1e-12 * j8->total_variation.cwiseAbs().maxCoeff());
  }
}

BOOST_AUTO_TEST_CASE(gradient_method_words) {
  BOOST_TEST((ParseGradientMethod("exact") == GradientMethod::kExact));
  BOOST_TEST((ParseGradientMethod("central") == GradientMethod::kCentral));
  BOOST_TEST((ParseGradientMethod("forward") == GradientMethod::kForward));
  BOOST_CHECK_THROW((void)ParseGradientMethod("backward"), InputError);
  TuneOptions o;
  o.scenario = scenario::FindBuiltinScenario("paper-s2");  // ESHSMO: not differentiated
  BOOST_TEST((o.EffectiveGradient() == GradientMethod::kForward));
  o.gradient = GradientMethod::kExact;
  BOOST_CHECK_THROW(o.Validate(), InputError);
  o.scenario = scenario::FindBuiltinScenario("paper-s1");
  BOOST_TEST((o.EffectiveGradient() == GradientMethod::kExact));
  o.gradient.reset();  // the default: forward differences (docs/tuning.md "Exact gradient")
  BOOST_TEST((o.EffectiveGradient() == GradientMethod::kForward));
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace uuvsmc::tune
