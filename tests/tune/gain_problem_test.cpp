// The Ipopt-free gain-synthesis problem (src/tune/gain_problem.hpp): its constraint rows and Jacobian against the
// analytic constraints, the Jacobian's declared sparsity against the dense Jacobian, and the gain-sum objective and
// gradient against the gains summed by hand. No Ipopt call is made.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <set>
#include <utility>

#include "tune/gain_problem.hpp"
#include "uuvsmc/tune/tune.hpp"
#include "tune_samples.hpp"

namespace {

using uuvsmc::control::FstsmcGains;
namespace tune = uuvsmc::tune;

FstsmcGains Generic() { return uuvsmc::test::GenericTuneGains(); }

tune::ProblemSetup Setup(tune::Objective objective) {
  tune::ProblemSetup s;
  s.objective = objective;
  s.x_lower = Eigen::VectorXd::Constant(tune::kVariables, -20.0);
  s.x_upper = Eigen::VectorXd::Constant(tune::kVariables, 20.0);
  s.x_start = tune::VariablesOf(Generic());
  s.x_reference = s.x_start;
  s.base = Generic();
  return s;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(tune_gain_problem)

BOOST_AUTO_TEST_CASE(constraints_are_the_analytic_rows_and_the_jacobian_fits_its_sparsity) {
  tune::GainProblem problem(Setup(tune::Objective::kBound));
  const Eigen::VectorXd x = tune::VariablesOf(Generic());
  Eigen::VectorXd g, g_ref;
  Eigen::MatrixXd jac, jac_ref;
  BOOST_TEST_REQUIRE(problem.Constraints(x, &g, &jac));
  tune::EvaluateConstraints(x, problem.setup().margins, problem.setup().assumptions, &g_ref, &jac_ref);
  BOOST_TEST(problem.constraint_count() == tune::kConstraints);
  BOOST_TEST_REQUIRE(g.size() == tune::kConstraints);
  BOOST_TEST_REQUIRE(jac.rows() == tune::kConstraints);
  BOOST_TEST_REQUIRE(jac.cols() == tune::kVariables);
  for (int r = 0; r < tune::kConstraints; ++r) BOOST_TEST(g[r] == g_ref[r]);
  BOOST_TEST((jac - jac_ref).cwiseAbs().maxCoeff() == 0.0);

  // Every structural entry is listed once, 5 per analytic row (K₁ … K₄ of the row's DOF and m), and every entry
  // outside the structure is zero: a row of DOF i never depends on C or on another DOF's gains.
  const std::vector<std::pair<int, int>> nz = problem.JacobianStructure();
  const std::set<std::pair<int, int>> listed(nz.begin(), nz.end());
  BOOST_TEST(nz.size() == static_cast<std::size_t>(5 * tune::kConstraints));
  BOOST_TEST(listed.size() == nz.size());
  for (int r = 0; r < tune::kConstraints; ++r) {
    const int dof = r / tune::kConstraintsPerDof;
    for (int c = 0; c < tune::kVariables; ++c) {
      const bool in = listed.count({r, c}) == 1;
      const bool expected = c == tune::kMIndex || (c > tune::kGainsPerDof * dof && c < tune::kGainsPerDof * (dof + 1));
      BOOST_TEST(in == expected, "row " << r << " column " << c);
      if (!in) BOOST_TEST(jac(r, c) == 0.0, "row " << r << " column " << c);
    }
    BOOST_TEST(jac.row(r).cwiseAbs().maxCoeff() > 0.0, "row " << r);  // each row depends on its gains
  }
}

BOOST_AUTO_TEST_CASE(gain_sum_objective_and_gradient_are_the_free_gains_summed) {
  tune::ProblemSetup s = Setup(tune::Objective::kGainSum);
  const FstsmcGains gains = Generic();
  const Eigen::VectorXd x = tune::VariablesOf(gains);
  // Fix C and K₁ of every DOF (lower = upper): they drop out of the sum.
  for (int i = 0; i < uuvsmc::kDof; ++i) {
    for (int j = 0; j < 2; ++j) s.x_lower[tune::kGainsPerDof * i + j] = s.x_upper[tune::kGainsPerDof * i + j] =
        x[tune::kGainsPerDof * i + j];
  }
  tune::GainProblem problem(s);
  double f = 0.0;
  BOOST_TEST_REQUIRE(problem.Objective(x, &f));
  const double by_hand = gains.K2.sum() + gains.K3.sum() + gains.K4.sum();
  BOOST_TEST(std::abs(f - by_hand) <= 1e-13 * by_hand);
  Eigen::VectorXd grad;
  BOOST_TEST_REQUIRE(problem.Gradient(x, &grad));
  BOOST_TEST_REQUIRE(grad.size() == tune::kVariables);
  for (int i = 0; i < uuvsmc::kDof; ++i) {
    const double expected[tune::kGainsPerDof] = {0.0, 0.0, gains.K2[i], gains.K3[i], gains.K4[i]};
    for (int j = 0; j < tune::kGainsPerDof; ++j) {
      // ∂/∂ log k of k is k (relative error of exp∘log only).
      BOOST_TEST(std::abs(grad[tune::kGainsPerDof * i + j] - expected[j]) <= 1e-14 * std::max(expected[j], 1.0));
    }
  }
  BOOST_TEST(grad[tune::kMIndex] == 0.0);
  BOOST_TEST(problem.evaluations() == 1);
  // The evaluated point is feasible (Generic() satisfies every constraint with its margin): it is the best one.
  BOOST_TEST_REQUIRE(problem.best_feasible().has_value());
  BOOST_TEST(problem.best_feasible()->f == f);
}

BOOST_AUTO_TEST_SUITE_END()
