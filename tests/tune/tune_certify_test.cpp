// Gain synthesis constrained by certify mode (ConstraintSet::kCertify, docs/tuning.md "Constraints"): no analytic
// rows (the paper's gain condition is not imposed), the certified-rate objective against a hand-typed closed form
// and central differences, and the returned points proven by certify mode's Theorem 2.
#include <boost/test/unit_test.hpp>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <limits>

#include "tune/gain_problem.hpp"
#include "uuvsmc/tune/tune.hpp"
#include "uuvsmc/verify/certify.hpp"
#include "uuvsmc/verify/verify.hpp"
#include "tune_samples.hpp"

namespace {

using uuvsmc::control::FstsmcGains;
namespace tune = uuvsmc::tune;
namespace verify = uuvsmc::verify;

/// λ_min(B⁻¹A) by the general (non-symmetric) eigen solver of B⁻¹A: a second algorithm beside the library's
/// generalized symmetric solver.
double MinRatio(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::EigenSolver<Eigen::Matrix3d> es(b.inverse() * a);
  double t = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) t = std::min(t, es.eigenvalues()[k].real());
  return t;
}

/// 1/t₁ + 1/t₂ of one DOF from the closed forms typed from docs/certify.md "Theorem 2": Π of eq. (45) =
/// ½[2m/(m−1)k₃ + k₁², k₁k₂, −k₁; k₁k₂, 2k₄ + k₂², −k₂; −k₁, −k₂, 2], Π₁(a,b,c) = k₁((m−1)/m wwᵀ + D),
/// Π₂(a,b,c) = k₂(wwᵀ + D), w = [k₁, k₂, −1], D = diag(k₃, k₄, 0).
double HandTimeConstants(double m, double k1, double k2, double k3, double k4) {
  Eigen::Matrix3d pi;
  pi << 2.0 * m / (m - 1.0) * k3 + k1 * k1, k1 * k2, -k1, k1 * k2, 2.0 * k4 + k2 * k2, -k2, -k1, -k2, 2.0;
  pi *= 0.5;
  const Eigen::Vector3d w(k1, k2, -1.0);
  const Eigen::Matrix3d d = Eigen::Vector3d(k3, k4, 0.0).asDiagonal();
  const Eigen::Matrix3d pi1 = k1 * ((m - 1.0) / m * w * w.transpose() + d);
  const Eigen::Matrix3d pi2 = k2 * (w * w.transpose() + d);
  return 1.0 / MinRatio(pi1, pi) + 1.0 / MinRatio(pi2, pi);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(tune_certify)

BOOST_AUTO_TEST_CASE(certified_rate_objective_equals_the_hand_closed_form_and_its_gradient_is_exact) {
  const FstsmcGains g = uuvsmc::test::GenericTuneGains();
  Eigen::VectorXd x = tune::VariablesOf(g);
  Eigen::VectorXd grad;
  const double f = tune::CertifiedRateObjective(x, &grad);
  double hand = 0.0;
  for (int i = 0; i < uuvsmc::kDof; ++i) hand += HandTimeConstants(g.m, g.K1[i], g.K2[i], g.K3[i], g.K4[i]);
  BOOST_TEST(std::abs(f - hand) / hand < 1e-10, f << " vs " << hand);
  // C enters neither Π nor the split: its derivatives are exactly zero.
  for (int i = 0; i < uuvsmc::kDof; ++i) BOOST_TEST(grad[tune::kGainsPerDof * i] == 0.0);
  for (int j = 0; j < tune::kVariables; ++j) {
    const double h = 1e-6;
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    const double fd =
        (tune::CertifiedRateObjective(xp, nullptr) - tune::CertifiedRateObjective(xm, nullptr)) / (2.0 * h);
    BOOST_TEST(std::abs(grad[j] - fd) <= 1e-6 * std::max(1.0, std::abs(fd)), "x[" << j << "]: " << grad[j] << " vs "
                                                                                  << fd);
  }
}

BOOST_AUTO_TEST_CASE(certify_constraints_have_no_analytic_rows) {
  tune::ProblemSetup s;
  s.constraints = tune::ConstraintSet::kCertify;
  s.objective = tune::Objective::kBound;
  s.x_lower = Eigen::VectorXd::Constant(tune::kVariables, -20.0);
  s.x_upper = Eigen::VectorXd::Constant(tune::kVariables, 20.0);
  s.x_start = tune::VariablesOf(FstsmcGains{});
  tune::GainProblem problem(s);
  BOOST_TEST(problem.constraint_count() == 0);
  BOOST_TEST(problem.JacobianStructure().empty());
  // The paper's gains violate the paper's split (Π₁ and the gain condition in every DOF) but are feasible here.
  Eigen::VectorXd g_audit;
  tune::EvaluateConstraints(s.x_start, tune::Margins::All(1e-3), {}, &g_audit, nullptr);
  BOOST_TEST(g_audit.minCoeff() < 0.0);
  Eigen::VectorXd g;
  Eigen::MatrixXd jac;
  BOOST_TEST(problem.Constraints(s.x_start, &g, &jac));
  BOOST_TEST(g.size() == 0);
}

BOOST_AUTO_TEST_CASE(paper_gains_are_accepted_by_the_certify_final_check) {
  // The paper's gains fail the gain condition after (41) in every DOF, yet they are positive with m = 3: with no
  // iterations tune returns them, certify mode proves Theorem 2 for them, and audit mode (reported beside) fails.
  tune::TuneOptions o;
  o.objective = tune::Objective::kBound;
  o.max_iter = 0;
  const tune::TuneResult r = tune::Tune(o);
  BOOST_TEST(r.projection_iterations == 0);  // nothing to project onto
  for (int i = 0; i < uuvsmc::kDof; ++i) {
    BOOST_TEST(std::abs(r.gains.K4[i] / o.start.K4[i] - 1.0) < 1e-12);
    BOOST_TEST(std::abs(r.gains.K2[i] / o.start.K2[i] - 1.0) < 1e-12);
  }
  BOOST_TEST(r.verified);
  BOOST_TEST((r.certification.verdict == verify::Verdict::kProven));
  BOOST_TEST(!r.verification.all_hold);
}

BOOST_AUTO_TEST_CASE(bound_objective_result_is_proven_and_deterministic) {
  tune::TuneOptions o;
  o.objective = tune::Objective::kBound;
  const tune::TuneResult a = tune::Tune(o);
  BOOST_TEST(a.verified);
  BOOST_TEST_REQUIRE(a.certification.theorems.size() == 1u);  // controller only: Theorem 2
  BOOST_TEST(a.certification.theorems[0].id == "theorem2");
  BOOST_TEST((a.certification.verdict == verify::Verdict::kProven));
  int certificates = 0;
  for (const verify::Condition& c : a.certification.theorems[0].conditions) certificates += c.certificate ? 1 : 0;
  BOOST_TEST(certificates >= uuvsmc::kDof);  // one decomposition certificate per DOF
  // The objective fell from the paper's gains and equals the hand closed form at the returned gains.
  BOOST_TEST(a.objective_final < a.objective_start);
  double hand = 0.0;
  for (int i = 0; i < uuvsmc::kDof; ++i) {
    hand += HandTimeConstants(a.gains.m, a.gains.K1[i], a.gains.K2[i], a.gains.K3[i], a.gains.K4[i]);
  }
  BOOST_TEST(std::abs(a.objective_final - hand) / hand < 1e-8, a.objective_final << " vs " << hand);
  BOOST_TEST((a.gains.C - o.start.C).cwiseAbs().maxCoeff() == 0.0);  // C held, as for the audit bound
  const tune::TuneResult b = tune::Tune(o);
  BOOST_TEST((a.gains.K4 - b.gains.K4).cwiseAbs().maxCoeff() == 0.0);
  BOOST_TEST((a.gains.K1 - b.gains.K1).cwiseAbs().maxCoeff() == 0.0);
}

BOOST_AUTO_TEST_SUITE_END()
