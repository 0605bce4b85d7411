// The differenced Hessian of the tracking objective (docs/tuning.md "Differenced exact gradient"): forward
// differences of the exact (AD) Jacobian, one Dual run per free variable, against second differences of the
// objective's values along directions (a second algorithm: no derivative lanes), and the option's validation.
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <optional>

#include <Eigen/Dense>

#include "tune/gain_problem.hpp"
#include "tune/setup.hpp"
#include "tune/tracking.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/tune/tune.hpp"
#include "tune_samples.hpp"

namespace uuvsmc::tune {
namespace {

/// The tracking problem of the first `t_end` s of paper-s1 with the default surrogate, exact gradient and the
/// differenced Hessian, all 30 gains free (m fixed), performance rows on.
struct ShortProblem {
  TuneOptions options;
  std::optional<TrackingEvaluator> tracking;
  TuneResult result;
  std::optional<GainProblem> problem;
  explicit ShortProblem(double t_end) {
    options.scenario = test::ShortPaperS1(t_end);
    options.gradient = GradientMethod::kExact;
    options.hessian = HessianMethod::kDifferences;
    options.Validate();
    ProblemSetup s = BaseSetup(options, 3.0);
    AttachObjective(options, VariablesOf(options.start), &s, &tracking, &result);
    problem.emplace(s);
  }
};

}  // namespace

BOOST_AUTO_TEST_SUITE(hessian_differences)

// vᵀ∇²J v of the differenced Hessian (LagrangianHessian with obj_factor 1 and λ = 0) against the second difference
// (J(x + tv) − 2J(x) + J(x − tv))/t² of the objective's double values, t = 10⁻⁴ (rounding about 4ε|J|/t² ≈ 10⁻⁷),
// along four coordinate and two mixed unit directions, at the paper's gains and a perturbed set, on the first 3 s of
// paper-s1: each agrees to 10⁻⁴ of the Hessian's largest eigenvalue magnitude. The performance rows' Hessians
// (λ = e_r) against the same second differences of the row values. t = 10⁻³ is too coarse along C_θ: the curvature
// there changes by 2 % over 10⁻³ (3.17 at t → 0, 3.23 at 10⁻³, 3.77 at 3·10⁻³, 6.66 at 10⁻²; measured, docs/tuning.md
// "Differenced exact gradient"), so the second differences of larger t measure the feature, not the Hessian.
BOOST_AUTO_TEST_CASE(differenced_hessian_against_second_differences_of_values, *boost::unit_test::label("slow")) {
  ShortProblem sp(3.0);
  GainProblem& p = *sp.problem;
  const int rows = p.constraint_count();
  BOOST_TEST_REQUIRE(rows == 4);
  for (const double shift : {0.0, 0.3}) {
    Eigen::VectorXd x = VariablesOf(sp.options.start);
    for (int j = 0; j < kMIndex; ++j) x[j] += shift * std::sin(1.0 + 0.7 * j);
    Eigen::VectorXd grad;
    BOOST_TEST_REQUIRE(p.Gradient(x, &grad));
    for (int row = -1; row < rows; ++row) {  // −1: the objective
      Eigen::VectorXd lambda = Eigen::VectorXd::Zero(rows);
      if (row >= 0) lambda[row] = 1.0;
      Eigen::MatrixXd h;
      BOOST_TEST_REQUIRE(p.LagrangianHessian(x, row < 0 ? 1.0 : 0.0, lambda, &h));
      BOOST_TEST(h.isApprox(h.transpose(), 0.0));
      BOOST_TEST(h.row(kMIndex).isZero(0.0));  // m is fixed
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(h);
      const double scale = eig.eigenvalues().cwiseAbs().maxCoeff();
      BOOST_TEST_MESSAGE("shift " << shift << ", row " << row << ": eigenvalues " << eig.eigenvalues().minCoeff()
                                  << " .. " << eig.eigenvalues().maxCoeff() << ", asymmetry before symmetrising "
                                  << p.last_term_hessian_asymmetry());
      const auto value = [&](const Eigen::VectorXd& y) {
        if (row < 0) {
          double f = 0.0;
          BOOST_TEST_REQUIRE(p.Objective(y, &f));
          return f;
        }
        Eigen::VectorXd g;
        BOOST_TEST_REQUIRE(p.Constraints(y, &g, nullptr));
        return g[row];
      };
      Eigen::MatrixXd directions = Eigen::MatrixXd::Zero(kVariables, 6);
      directions(0, 0) = 1.0;   // C_x
      directions(8, 1) = 1.0;   // K₃_y
      directions(20, 2) = 1.0;  // C_θ
      directions(26, 3) = 1.0;  // K₁_ψ
      for (int j = 0; j < kMIndex; ++j) {
        directions(j, 4) = std::cos(0.4 + 1.3 * j);
        directions(j, 5) = std::sin(2.0 + 0.5 * j * j);
      }
      constexpr double kT = 1e-4;
      const double f0 = value(x);
      for (int d = 0; d < directions.cols(); ++d) {
        const Eigen::VectorXd v = directions.col(d).normalized();
        const double second = (value(x + kT * v) - 2.0 * f0 + value(x - kT * v)) / (kT * kT);
        const double model = v.dot(h * v);
        BOOST_TEST_MESSAGE("  direction " << d << ": Hessian " << model << ", second difference " << second);
        BOOST_TEST(std::abs(model - second) <= 1e-4 * scale,
                   "row " << row << " direction " << d << ": " << model << " vs " << second);
      }
    }
  }
}

// --hessian differences needs the tracking objective, the exact gradient and all free variables in one Dual run.
BOOST_AUTO_TEST_CASE(differences_option_is_validated) {
  BOOST_TEST((ParseHessianMethod("differences") == HessianMethod::kDifferences));
  TuneOptions o;
  o.hessian = HessianMethod::kDifferences;
  BOOST_CHECK_THROW(o.Validate(), InputError);  // forward differences (the default gradient)
  o.gradient = GradientMethod::kExact;
  o.Validate();
  o.dual_lanes = 16;
  BOOST_CHECK_THROW(o.Validate(), InputError);  // 30 > 16
  o.dual_lanes = 32;
  o.objective = Objective::kBound;
  BOOST_CHECK_THROW(o.Validate(), InputError);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace uuvsmc::tune
