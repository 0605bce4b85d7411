// Ipopt reaches its tolerance on the smooth surrogate of the tracking objective (docs/tuning.md "Smooth surrogate",
// "Convergence"): the exact gradient of the surrogate, three starts, Solve_Succeeded, every re-check on the exact
// loop holding, and the KKT conditions at the returned point checked by central differences of the surrogate
// objective and of the performance rows, computed here (independently of the AD gradient Ipopt used).
#include <boost/test/unit_test.hpp>

#include <cmath>

#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "tune/gain_problem.hpp"
#include "tune/tracking.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/tune/tune.hpp"

namespace uuvsmc::tune {
namespace {

/// The paper's gains with C scaled by `c_factor` (K₁…K₄ the paper's).
control::FstsmcGains StartWithC(double c_factor) {
  control::FstsmcGains g;
  g.C *= c_factor;
  return g;
}

/// paper-s1 over its first `t_end` s, the exact gradient (its default surrogate), the gain kinds from
/// `first_fixed` on (1: K₁…K₄, only C free; 3: K₃, K₄, so C, K₁, K₂ free) fixed at the paper's, the performance
/// rows on, from C × `c_factor`.
TuneOptions ConvergenceOptions(double t_end, double c_factor, int first_fixed = 1) {
  TuneOptions o;
  o.objective = Objective::kTracking;
  o.scenario.t_end = t_end;
  o.gradient = GradientMethod::kExact;
  o.start = StartWithC(c_factor);
  for (int j = first_fixed; j < kGainsPerDof; ++j) o.bounds.Fix(j, o.start);
  o.max_iter = 200;
  return o;
}

/// The KKT residual at the returned gains by central differences (step 1e-6 in the log-gains) of the surrogate
/// objective J and of the performance rows g ≥ 0 the solve saw (the surrogate's, tightened by kSurrogateRowMargin):
/// with A the rows within kActive of active (an interior-point solution keeps a slack of order tol), the multipliers λ of min ‖∇J − Σ_A λ_a ∇g_a‖ (least squares, λ ≥ −1e-8
/// required), and the residual's largest entry relative to max(1, ‖∇J‖∞). *max_violation: the most negative row.
constexpr double kActive = 1e-4;

double KktResidual(const TuneOptions& o, const TuneResult& r, double* max_violation) {
  TrackingEvaluator e(o.scenario, o.weights, o.vehicle, o.layout);
  e.SetSmoothing(o.EffectiveSmoothing(), o.reference);
  const std::optional<TrackingTerms> ref = e.Simulate(o.reference);
  BOOST_TEST_REQUIRE(ref.has_value());
  const double rmse_limit = o.rmse_limit * (1.0 - kSurrogateRowMargin);
  const double saturation_limit = ref->smooth_saturation * (1.0 - kSurrogateRowMargin);
  const auto values = [&](const Eigen::VectorXd& x) {
    const std::optional<TrackingTerms> t = e.Simulate(GainsOf(x, o.start));
    BOOST_TEST_REQUIRE(t.has_value());
    Eigen::Matrix<double, 5, 1> v;
    v << TrackingCost(*t, *ref, o.weights), GainProblem::PerformanceValues(*t, *ref, rmse_limit, saturation_limit);
    return v;
  };
  const Eigen::VectorXd x = VariablesOf(r.gains);
  const Eigen::Matrix<double, 5, 1> at = values(x);
  *max_violation = -std::min(0.0, at.tail<4>().minCoeff());
  std::vector<int> free;  // the free log-gains (m is fixed)
  for (int i = 0; i < kDof; ++i) {
    for (int j = 0; j < kGainsPerDof; ++j) {
      if (o.bounds.lower[static_cast<std::size_t>(j)][i] < o.bounds.upper[static_cast<std::size_t>(j)][i]) {
        free.push_back(kGainsPerDof * i + j);
      }
    }
  }
  BOOST_TEST_REQUIRE(static_cast<int>(free.size()) == o.FreeVariables());
  constexpr double kH = 1e-6;
  Eigen::MatrixXd grad(5, static_cast<Eigen::Index>(free.size()));
  for (std::size_t k = 0; k < free.size(); ++k) {
    Eigen::VectorXd xp = x, xm = x;
    xp[free[k]] += kH;
    xm[free[k]] -= kH;
    grad.col(static_cast<Eigen::Index>(k)) = (values(xp) - values(xm)) / (2.0 * kH);
  }
  const Eigen::VectorXd gj = grad.row(0).transpose();
  BOOST_TEST_MESSAGE("rows " << at.tail<4>().transpose() << ", gradient of J " << grad.row(0));
  std::vector<int> active;
  for (int a = 0; a < 4; ++a) {
    if (at[1 + a] < kActive) active.push_back(a);
  }
  Eigen::VectorXd residual = gj;
  if (!active.empty()) {
    Eigen::MatrixXd ga(gj.size(), static_cast<Eigen::Index>(active.size()));
    for (std::size_t a = 0; a < active.size(); ++a) ga.col(static_cast<Eigen::Index>(a)) = grad.row(1 + active[a]).transpose();
    const Eigen::VectorXd lambda = ga.colPivHouseholderQr().solve(gj);
    BOOST_TEST_MESSAGE("active rows " << active.size() << ", multipliers " << lambda.transpose());
    BOOST_TEST(lambda.minCoeff() >= -1e-8);  // ∇J = Σ λ ∇g with λ ≥ 0 for g ≥ 0 (minimising J)
    residual = gj - ga * lambda;
  }
  const double scale = std::max(1.0, gj.cwiseAbs().maxCoeff());
  return residual.cwiseAbs().maxCoeff() / scale;
}

void CheckConverged(const TuneOptions& o, const TuneResult& r) {
  BOOST_TEST_MESSAGE("start C x" << o.start.C[0] << ": " << r.ipopt_status_text << " after " << r.iterations
                                 << " iterations, " << r.evaluations << " simulations, " << r.wall_time_s
                                 << " s; J " << r.objective_start << " -> " << r.objective_final
                                 << " (exact loop " << r.objective_final_exact.value_or(-1.0) << ")");
  BOOST_TEST((r.outcome == Outcome::kConverged), r.ipopt_status_text);
  BOOST_TEST(r.failed.empty());
  for (const auto& f : r.failed) BOOST_TEST_MESSAGE("fails: " << f);
  BOOST_TEST(r.accepted());  // converged, the exact loop's re-simulated rows and certify mode's Theorem 2 hold
  BOOST_TEST(r.smoothing.active());
  BOOST_TEST_REQUIRE(r.objective_final_exact.has_value());
  BOOST_TEST(*r.objective_final_exact < r.objective_start);
  double violation = 0.0;
  const double kkt = KktResidual(o, r, &violation);
  BOOST_TEST_MESSAGE("KKT residual " << kkt << ", largest row violation " << violation);
  BOOST_TEST(violation <= 1e-8);
  BOOST_TEST(kkt <= 1e-4);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(tune_convergence)

// The first 4 s of paper-s1 (thrusters saturated in 60 % of the paper gains' samples) with C free, from the
// paper's C and from C × 2 and × 0.5.
BOOST_AUTO_TEST_CASE(short_paper_s1_converges_from_three_starts, *boost::unit_test::label("slow")) {
  for (const double c_factor : {1.0, 2.0, 0.5}) {
    const TuneOptions o = ConvergenceOptions(4.0, c_factor);
    CheckConverged(o, Tune(o));
  }
}

// C, K₁ and K₂ free (18 gains; K₃, K₄ held at the paper's, as --fix K3,K4), the same three starts, 300 iterations
// (measured: 87, 215 and 80; 16, 38 and 15 s). With K₃ and K₄ free too (30 gains) neither L-BFGS, the Gauss-Newton
// nor the differenced Hessian reaches the tolerance (docs/tuning.md "Convergence").
BOOST_AUTO_TEST_CASE(short_paper_s1_converges_in_18_gains_from_three_starts, *boost::unit_test::label("slow")) {
  for (const double c_factor : {1.0, 2.0, 0.5}) {
    TuneOptions o = ConvergenceOptions(4.0, c_factor, 3);
    o.max_iter = 300;
    BOOST_TEST_REQUIRE(o.FreeVariables() == 18);
    CheckConverged(o, Tune(o));
  }
}

// Ipopt's exact-Hessian mode with the damped Gauss-Newton Hessian of the Lagrangian (--hessian gauss-newton;
// docs/tuning.md "Gauss-Newton Hessian") from the paper's C and C × 0.5 (from C × 2 it stops at Ipopt's acceptable
// level after 162 iterations, measured: not a converged result, so not asserted here).
BOOST_AUTO_TEST_CASE(short_paper_s1_converges_with_the_gauss_newton_hessian, *boost::unit_test::label("slow")) {
  for (const double c_factor : {1.0, 0.5}) {
    TuneOptions o = ConvergenceOptions(4.0, c_factor);
    o.hessian = HessianMethod::kGaussNewton;
    const TuneResult r = Tune(o);
    BOOST_TEST_MESSAGE("Hessian evaluations " << r.hessian_evaluations << ", at another point than the last gradient "
                                              << r.hessian_reruns);
    BOOST_TEST(r.hessian_evaluations >= r.iterations);  // the exact-Hessian path ran: one per iteration at least
    CheckConverged(o, r);
  }
}

// The exact loop (--smoothing 0 and every width 0) from the paper's C does not reach the tolerance in the same
// budget: the smoothing is what makes it converge (docs/tuning.md "Convergence").
BOOST_AUTO_TEST_CASE(the_exact_loop_does_not_converge_in_that_budget, *boost::unit_test::label("slow")) {
  TuneOptions o = ConvergenceOptions(4.0, 1.0);
  o.smoothing = TrackingSmoothing{};
  o.max_iter = 60;
  const TuneResult r = Tune(o);
  BOOST_TEST(!r.smoothing.active());
  BOOST_TEST((r.outcome != Outcome::kConverged));
  BOOST_TEST(!r.accepted());
}

BOOST_AUTO_TEST_CASE(smoothing_options_are_validated) {
  TuneOptions o;
  TrackingSmoothing bad;
  bad.epsilon = -1e-3;
  o.smoothing = bad;
  BOOST_CHECK_THROW(o.Validate(), InputError);
  bad.epsilon = 1e-2;
  bad.clip_width = std::nan("");
  o.smoothing = bad;
  BOOST_CHECK_THROW(o.Validate(), InputError);
  o.smoothing = kDefaultSmoothing;
  o.Validate();
  o.scenario = scenario::FindBuiltinScenario("paper-s2");  // ESHSMO: the surrogate is the tuner's own loop only
  BOOST_CHECK_THROW(o.Validate(), InputError);
  o.smoothing = TrackingSmoothing{};
  o.Validate();
  BOOST_TEST(!o.EffectiveSmoothing().active());
  // Unset: the surrogate with the exact gradient, the exact loop with differences.
  TuneOptions d;
  BOOST_TEST(!d.EffectiveSmoothing().active());
  d.gradient = GradientMethod::kExact;
  BOOST_TEST(d.EffectiveSmoothing().active());
  BOOST_TEST(d.EffectiveSmoothing().epsilon == kDefaultSmoothing.epsilon);
  d.dual_lanes = 12;
  BOOST_CHECK_THROW(d.Validate(), InputError);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace uuvsmc::tune
