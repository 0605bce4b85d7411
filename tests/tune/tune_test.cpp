// Gain synthesis (src/tune/): constraint values against verify's own checks, exact Jacobians and gradients against
// central differences and against Ipopt's derivative checker, closed-form optima, and the returned points re-checked
// by verify.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <string>

#include "../verify/verify_test_helpers.hpp"
#include "uuvsmc/tune/tune.hpp"
#include "uuvsmc/verify/bounds.hpp"
#include "uuvsmc/verify/matrices.hpp"
#include "uuvsmc/verify/verify.hpp"
#include "tune_samples.hpp"

namespace {

using uuvsmc::Vector6;
using uuvsmc::control::FstsmcGains;
namespace tune = uuvsmc::tune;
namespace verify = uuvsmc::verify;

FstsmcGains Generic() { return uuvsmc::test::GenericTuneGains(); }

double Rel(double a, double b) { return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-300}); }

/// Minimises Σ K₄ from start with C, K₁, K₂, K₃ fixed there (no projection of the start) under the given margins.
tune::TuneResult MinimiseK4Sum(const FstsmcGains& start, const tune::Margins& margins) {
  tune::TuneOptions o;
  o.constraints = tune::ConstraintSet::kAudit;  // the paper's split: the rows whose optima are closed forms
  o.objective = tune::Objective::kGainSum;
  o.start = start;
  o.project_start = false;
  o.margins = margins;
  for (int j = 0; j < 4; ++j) o.bounds.Fix(j, start);
  return tune::Tune(o);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(tune_analytic)

BOOST_AUTO_TEST_CASE(constraints_equal_the_verify_checks) {
  // g + margin equals the value verify reports for the same check (a separate implementation: verify's own
  // matrices and eigen solver), and the gain condition row is verify's GC / (m²K₃K₄).
  const FstsmcGains gains = Generic();
  const tune::Margins margins{1e-3, 2e-3, 3e-3, 1e-3};
  Eigen::VectorXd g;
  tune::EvaluateConstraints(tune::VariablesOf(gains), margins, {}, &g, nullptr);
  verify::VerifyOptions vo;
  vo.scope = verify::VerifyScope::kController;
  const std::vector<verify::Check> checks = verify::VerifyGains(gains, {}, vo);
  for (int i = 0; i < uuvsmc::kDof; ++i) {
    const int row = tune::kConstraintsPerDof * i;
    const verify::DofGains d = verify::DofOf(gains, i);
    BOOST_TEST(Rel(g[row + 0] + margins.eigen, verify::FindCheck(checks, "controller.Pi_pd", i)->value) < 1e-12);
    BOOST_TEST(Rel(g[row + 1] + margins.eigen, verify::FindCheck(checks, "controller.Pi1_pd", i)->value) < 1e-10);
    BOOST_TEST(Rel(g[row + 2] + margins.eigen, verify::FindCheck(checks, "controller.Pi2_pd", i)->value) < 1e-12);
    BOOST_TEST(Rel(g[row + 3] + margins.gain_condition,
                   verify::GainCondition(d) / (d.m * d.m * d.k3 * d.k4)) < 1e-12);
    BOOST_TEST(Rel(g[row + 4] + margins.lemma4, verify::FindCheck(checks, "lemma4.b_pos", i)->value) < 1e-10);
    BOOST_TEST(Rel(g[row + 5] + margins.lemma4, verify::FindCheck(checks, "lemma4.c_pos", i)->value) < 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(constraint_jacobian_against_central_differences) {
  const Eigen::VectorXd x = tune::VariablesOf(Generic());
  const tune::Margins margins = tune::Margins::All(1e-3);
  Eigen::VectorXd g;
  Eigen::MatrixXd jac;
  tune::EvaluateConstraints(x, margins, {}, &g, &jac);
  BOOST_TEST(jac.rows() == tune::kConstraints);
  BOOST_TEST(jac.cols() == tune::kVariables);
  const double h = 1e-5;
  double worst = 0.0;
  for (int j = 0; j < tune::kVariables; ++j) {
    Eigen::VectorXd xp = x, xm = x, gp, gm;
    xp[j] += h;
    xm[j] -= h;
    tune::EvaluateConstraints(xp, margins, {}, &gp, nullptr);
    tune::EvaluateConstraints(xm, margins, {}, &gm, nullptr);
    const Eigen::VectorXd fd = (gp - gm) / (2.0 * h);
    for (int r = 0; r < tune::kConstraints; ++r) {
      // central difference error ~ h²|g'''| ≈ 1e-10 relative to the row's scale
      const double scale = std::max(1.0, jac.row(r).cwiseAbs().maxCoeff());
      worst = std::max(worst, std::abs(fd[r] - jac(r, j)) / scale);
    }
  }
  BOOST_TEST(worst < 1e-7, "max |central difference − Jacobian| / row scale = " << worst);
  // Sparsity: C never enters a constraint; DOF i's rows depend only on its gains and m.
  for (int r = 0; r < tune::kConstraints; ++r) {
    for (int j = 0; j < tune::kMIndex; ++j) {
      const bool own = j / tune::kGainsPerDof == r / tune::kConstraintsPerDof && j % tune::kGainsPerDof != 0;
      if (!own) BOOST_TEST(jac(r, j) == 0.0);
    }
  }
}

BOOST_AUTO_TEST_CASE(bound_objective_equals_verify_t3_and_its_gradient_is_exact) {
  const FstsmcGains gains = Generic();
  verify::InitialStates initial;  // errors large enough that V(0) lies outside Lemma 4's Q in every DOF
  initial.tracking_error << -5.0, 3.0, 4.0, 3.0, -3.0, 4.0;
  initial.tracking_error_rate << -0.25, 0.1, -0.05, 0.2, 0.0, -0.1;
  const verify::BoundAssumptions as;
  const verify::TimeBounds tb = verify::ComputeTimeBounds(gains, {}, as, initial);
  double sum = 0.0;
  for (int i = 0; i < uuvsmc::kDof; ++i) {
    BOOST_TEST_REQUIRE(tb.t3[i].defined());
    BOOST_TEST_REQUIRE(*tb.t3[i].value > 0.0);  // V(0) outside Q: the formula applies
    sum += *tb.t3[i].value;
  }
  Eigen::VectorXd grad;
  const Eigen::VectorXd x = tune::VariablesOf(gains);
  const double f = tune::BoundObjective(x, initial.tracking_error, initial.tracking_error_rate, as, &grad);
  BOOST_TEST(Rel(f, sum) < 1e-12);
  // paper-s1's initial state is the one verify assumes by default.
  const uuvsmc::scenario::Scenario s1 = uuvsmc::scenario::FindBuiltinScenario("paper-s1");
  Vector6 s1_e0, s1_e0_dot;
  tune::InitialTrackingError(s1, &s1_e0, &s1_e0_dot);
  BOOST_TEST((s1_e0 - verify::InitialStates{}.tracking_error).cwiseAbs().maxCoeff() < 1e-12);
  BOOST_TEST((s1_e0_dot - verify::InitialStates{}.tracking_error_rate).cwiseAbs().maxCoeff() < 1e-12);
  const Vector6 e0 = initial.tracking_error, e0_dot = initial.tracking_error_rate;
  const double h = 1e-6;
  for (int j = 0; j < tune::kVariables; ++j) {
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    const double fd = (tune::BoundObjective(xp, e0, e0_dot, as, nullptr) -
                       tune::BoundObjective(xm, e0, e0_dot, as, nullptr)) / (2.0 * h);
    BOOST_TEST(std::abs(fd - grad[j]) < 1e-6 * std::max(1.0, std::abs(f)), "variable " << j);
  }
}

BOOST_AUTO_TEST_CASE(ipopt_derivative_checker_reports_no_errors) {
  tune::TuneOptions o;
  o.constraints = tune::ConstraintSet::kAudit;  // the 36 analytic rows and the paper-split T₃
  o.objective = tune::Objective::kBound;
  o.free_m = true;  // m's column is checked too
  const tune::DerivativeCheck c = tune::RunIpoptDerivativeCheck(o, Generic());
  BOOST_TEST(c.errors == 0, c.report);
  BOOST_TEST(c.no_errors_line, c.report);
  // The checker did look at the constraint Jacobian and the gradient (derivative_test_print_all lines).
  BOOST_TEST(c.report.find("jac_g [") != std::string::npos);
  BOOST_TEST(c.report.find("grad_f[") != std::string::npos);
  // The error count is live: at a tolerance below the finite-difference error of the checker itself, entries are
  // flagged.
  const tune::DerivativeCheck strict = tune::RunIpoptDerivativeCheck(o, Generic(), 1e-7, 1e-14);
  BOOST_TEST(strict.errors > 0);
  BOOST_TEST(!strict.no_errors_line);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(tune_solve)

BOOST_AUTO_TEST_CASE(gain_sum_closed_form_gain_condition_binding) {
  // Minimise Σ K₄ with C, K₁, K₂, K₃ fixed: only the gain condition binds (λ margins tiny), so
  // K₄* = K₂²[m³K₃/(m−1) + (2m−1)²K₁²] / (m²K₃ (1 − X_gc))  (docs/equations.md §7.4, relative margin).
  FstsmcGains start;
  start.K1.setConstant(1.0);
  start.K2 << 1.0, 0.5, 2.0, 1.0, 0.3, 1.5;
  start.K3 << 1.0, 2.0, 0.5, 3.0, 1.0, 1.0;
  start.K4.setConstant(40.0);
  const tune::TuneResult r = MinimiseK4Sum(start, {1e-9, 1e-3, 1e-9, 1e-3});
  BOOST_TEST(r.verified);
  const double m = 3.0, x = 1e-3;
  for (int i = 0; i < uuvsmc::kDof; ++i) {
    const double k1 = start.K1[i], k2 = start.K2[i], k3 = start.K3[i];
    const double k4 = k2 * k2 * (m * m * m * k3 / (m - 1.0) + (2.0 * m - 1.0) * (2.0 * m - 1.0) * k1 * k1) /
                      (m * m * k3 * (1.0 - x));
    BOOST_TEST(Rel(r.gains.K4[i], k4) < 1e-6, "DOF " << i << ": " << r.gains.K4[i] << " vs " << k4);
    BOOST_TEST(r.gains.K2[i] == start.K2[i]);  // fixed gains stay exactly
  }
}

BOOST_AUTO_TEST_CASE(gain_sum_closed_form_pi1_eigenvalue_binding) {
  // With λ_min(Π₁) ≥ X binding, K₄** solves det(Π₁(K₄) − X I) = 0. K₄ enters Π₁ only in entry (2,2) as K₁K₄
  // (docs/equations.md §7.4), so det is affine in K₄: K₄** = K₄ − det(A)/(K₁ det A₁₁), A = Π₁(K₄) − XI, A₁₁ the minor
  // without row and column 2 — a closed form from the hand-typed Π₁ of the verify tests.
  FstsmcGains start;
  start.K1.setConstant(1.0);
  start.K2.setConstant(1.0);
  start.K3.setConstant(1.0);
  start.K4.setConstant(40.0);
  const tune::TuneResult r = MinimiseK4Sum(start, {1e-3, 1e-9, 1e-9, 1e-3});
  BOOST_TEST(r.verified);
  const double x = 1e-3, k4 = 40.0;
  uuvsmc_verify_test::Sym3 a = uuvsmc_verify_test::HandPi1(3.0, 1.0, 1.0, 1.0, k4);
  for (int d = 0; d < 3; ++d) a[d][d] -= x;
  const double minor = a[0][0] * a[2][2] - a[0][2] * a[2][0];
  const double k4_star = k4 - uuvsmc_verify_test::Det3(a) / (1.0 * minor);
  // the gain condition's own threshold is lower, so Π₁'s eigenvalue is what binds
  BOOST_TEST_REQUIRE(k4_star > (13.5 + 25.0) / 9.0 / (1.0 - 1e-9));
  for (int i = 0; i < uuvsmc::kDof; ++i) {
    BOOST_TEST(Rel(r.gains.K4[i], k4_star) < 1e-6, "DOF " << i << ": " << r.gains.K4[i] << " vs " << k4_star);
  }
}

BOOST_AUTO_TEST_CASE(bound_objective_returns_verified_gains_deterministically) {
  tune::TuneOptions o;
  o.constraints = tune::ConstraintSet::kAudit;  // the paper's split, re-checked by audit mode
  o.objective = tune::Objective::kBound;
  o.margins = tune::Margins::All(1e-3);
  const tune::TuneResult a = tune::Tune(o);
  BOOST_TEST(a.verified);
  BOOST_TEST((a.verification.scope == verify::VerifyScope::kController));
  BOOST_TEST(a.constraints.min_value >= -1e-9);
  // every required check holds with its margin and is certified by the interval re-check
  for (const verify::Check& c : a.verification.checks) {
    if (c.required) BOOST_TEST((c.holds && c.certified()), c.id);
  }
  // C is held at the paper's value for the bound objective
  BOOST_TEST((a.gains.C - o.start.C).cwiseAbs().maxCoeff() == 0.0);
  BOOST_TEST(a.objective_final < a.objective_start);
  // the projection start is feasible and the paper's gains are not
  Eigen::VectorXd g;
  tune::EvaluateConstraints(tune::VariablesOf(a.start), o.margins, {}, &g, nullptr);
  BOOST_TEST(g.minCoeff() >= -1e-9);
  tune::EvaluateConstraints(tune::VariablesOf(FstsmcGains{}), o.margins, {}, &g, nullptr);
  BOOST_TEST(g.minCoeff() < 0.0);
  const tune::TuneResult b = tune::Tune(o);
  BOOST_TEST((a.gains.K4 - b.gains.K4).cwiseAbs().maxCoeff() == 0.0);
  BOOST_TEST((a.gains.K2 - b.gains.K2).cwiseAbs().maxCoeff() == 0.0);
  BOOST_TEST(a.iterations == b.iterations);
}

BOOST_AUTO_TEST_CASE(tracking_on_a_short_scenario_is_verified_and_deterministic, *boost::unit_test::label("slow")) {
  tune::TuneOptions o;
  o.objective = tune::Objective::kTracking;
  o.scenario.t_end = 4.0;
  o.max_iter = 2;
  o.performance_constraints = false;
  o.gradient = tune::GradientMethod::kForward;  // this case checks the finite differences (exact: tracking_gradient_test)
  const tune::TuneResult a = tune::Tune(o);
  BOOST_TEST(a.verified);
  BOOST_TEST_REQUIRE(a.tracking_reference.has_value());
  BOOST_TEST_REQUIRE(a.tracking_final.has_value());
  // the reference gains score the sum of the weights by construction
  const tune::TrackingWeights& w = o.weights;
  BOOST_TEST(Rel(tune::TrackingCost(*a.tracking_reference, *a.tracking_reference, w),
                 w.position + w.angle + w.convergence + w.chattering + w.saturation) < 1e-12);
  BOOST_TEST(a.evaluations > 2 * 30);  // two finite-difference gradients at least
  o.threads = 1;  // the finite differences do not depend on how they are spread over threads
  const tune::TuneResult b = tune::Tune(o);
  BOOST_TEST((a.gains.K1 - b.gains.K1).cwiseAbs().maxCoeff() == 0.0);
  BOOST_TEST((a.gains.C - b.gains.C).cwiseAbs().maxCoeff() == 0.0);
  BOOST_TEST(a.objective_final == b.objective_final);
}

BOOST_AUTO_TEST_SUITE_END()
