// The Gauss-Newton Hessian of the tracking objective (docs/tuning.md "Gauss-Newton Hessian"): the GGN matrices the
// Dual run accumulates against the same matrices built from central differences of the per-sample quantities of
// double runs (a second algorithm: no AD lanes), the analytic rows' Hessians against second differences of their
// values, and the option's validation.
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "tune/gain_problem.hpp"
#include "tune/setup.hpp"
#include "tune/tracking.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/tune/tune.hpp"
#include "tune_samples.hpp"

namespace uuvsmc::tune {
namespace {

/// The paper's gains with every log-gain moved by `shift`·(a fixed pattern) and m by shift.
control::FstsmcGains Perturbed(double shift) {
  Eigen::VectorXd x = VariablesOf(control::FstsmcGains{});
  for (int j = 0; j < kVariables; ++j) x[j] += shift * std::sin(1.0 + 0.7 * j);
  return GainsOf(x, control::FstsmcGains{});
}

using Matrix = TrackingTermHessians::Matrix;

/// The GGN matrices of the terms from central differences (step h in x) of the per-sample quantities r_t of the
/// double runs: J_t = ∂r_t/∂x column by column, then Σ_t φ''(r_t) J_tᵀ J_t with φ'' at the run at x, and RMSE's
/// outer chain rule with ∇RMSE from the same differences.
TrackingTermHessians FromDifferences(TrackingEvaluator& e, const control::FstsmcGains& g, double h,
                                    const TrackingWeights& w, double tv_delta) {
  const Eigen::VectorXd x = VariablesOf(g);
  const std::optional<TrackingResiduals> at = e.SampleResiduals(g);
  BOOST_TEST_REQUIRE(at.has_value());
  const std::size_t n_samples = at->error.size();
  const std::size_t n_du = at->delta_u.size();
  const Eigen::Index n_thr = at->delta_u.front().size();
  // jac_e[t](i, j), jac_x[t](j), jac_du[t](k, j)
  std::vector<Eigen::Matrix<double, kDof, kVariables>> jac_e(n_samples);
  std::vector<Eigen::Matrix<double, 1, kVariables>> jac_x(n_samples);
  std::vector<Eigen::MatrixXd> jac_du(n_du, Eigen::MatrixXd::Zero(n_thr, kVariables));
  for (int j = 0; j < kVariables; ++j) {
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    const std::optional<TrackingResiduals> p = e.SampleResiduals(GainsOf(xp, g));
    const std::optional<TrackingResiduals> m = e.SampleResiduals(GainsOf(xm, g));
    BOOST_TEST_REQUIRE(p.has_value());
    BOOST_TEST_REQUIRE(m.has_value());
    BOOST_TEST_REQUIRE(p->error.size() == n_samples);
    BOOST_TEST_REQUIRE(m->error.size() == n_samples);
    for (std::size_t t = 0; t < n_samples; ++t) {
      jac_e[t].col(j) = (p->error[t] - m->error[t]) / (2.0 * h);
      jac_x[t][j] = (p->excess[t] - m->excess[t]) / (2.0 * h);
    }
    for (std::size_t t = 0; t < n_du; ++t) jac_du[t].col(j) = (p->delta_u[t] - m->delta_u[t]) / (2.0 * h);
  }
  const double n = static_cast<double>(at->samples);
  TrackingTermHessians gn;
  for (int i = 0; i < kDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    Matrix ge = Matrix::Zero();
    Eigen::Matrix<double, kVariables, 1> grad_e2 = Eigen::Matrix<double, kVariables, 1>::Zero();
    double e2 = 0.0;
    for (std::size_t t = 0; t < n_samples; ++t) {
      const Eigen::Matrix<double, kVariables, 1> row = jac_e[t].row(i).transpose();
      ge += 2.0 * row * row.transpose();
      gn.itse[k] += 2.0 * at->t[t] * at->sample_period * row * row.transpose();
      grad_e2 += 2.0 * at->error[t][i] * row;
      e2 += at->error[t][i] * at->error[t][i];
    }
    const double rmse = std::sqrt(e2 / n);
    const Eigen::Matrix<double, kVariables, 1> grad_rmse = grad_e2 / n / (2.0 * rmse);
    gn.rmse[k] = (ge / (2.0 * n) - grad_rmse * grad_rmse.transpose()) / rmse;
  }
  const double width = w.saturation_width;
  for (std::size_t t = 0; t < n_samples; ++t) {
    const double sigma = 1.0 / (1.0 + std::exp(-at->excess[t] / width));
    const double curvature = sigma * (1.0 - sigma) * (1.0 - 2.0 * sigma) / (width * width);
    if (curvature > 0.0) gn.smooth_saturation += curvature * jac_x[t].transpose() * jac_x[t];
  }
  gn.smooth_saturation /= n;
  for (std::size_t t = 0; t < n_du; ++t) {
    for (Eigen::Index r = 0; r < n_thr; ++r) {
      const double d = at->delta_u[t][r];
      const double q = d * d + tv_delta * tv_delta;
      gn.total_variation += tv_delta * tv_delta / (q * std::sqrt(q)) * jac_du[t].row(r).transpose() * jac_du[t].row(r);
    }
  }
  gn.total_variation /= n * at->sample_period;
  return gn;
}

/// max |a − b| ≤ rel · max |b| (and b not all zero).
void CheckMatrix(const char* what, const Matrix& a, const Matrix& b, double rel) {
  const double scale = b.cwiseAbs().maxCoeff();
  const double diff = (a - b).cwiseAbs().maxCoeff();
  BOOST_TEST_MESSAGE(what << ": largest entry " << scale << ", largest difference " << diff << " ("
                          << diff / scale << " relative)");
  BOOST_TEST(scale > 0.0, what);
  BOOST_TEST(diff <= rel * scale, what << ": " << diff << " > " << rel << " x " << scale);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(gauss_newton)

// The GGN matrices of the Dual run (lanes, accumulated per sample) against the same sums formed from central
// differences of double runs' per-sample errors, excess and Δu (step 1e-6: the surrogate is smooth, so the
// differences' truncation is O(h²) and their rounding about ε|r|/h ≈ 1e-10 relative), on the first 3 s of paper-s1
// with the default surrogate, at the paper's gains and a perturbed set: every matrix agrees to 1e-5 of its largest
// entry.
BOOST_AUTO_TEST_CASE(ggn_matrices_against_differences_of_per_sample_quantities, *boost::unit_test::label("slow")) {
  const scenario::Scenario s = test::ShortPaperS1(3.0);
  const TrackingWeights w;
  TrackingEvaluator e(s, w, model::VehicleParams::Paper(), model::ThrusterLayout::Paper());
  e.SetSmoothing(kDefaultSmoothing, control::FstsmcGains{});
  for (const double shift : {0.0, 0.3}) {
    const control::FstsmcGains g = Perturbed(shift);
    TrackingTermHessians ad;
    const std::optional<TrackingJacobian> jac = e.SimulateWithGradient(g, test::AllTuneVariables(), 1, 32, &ad);
    BOOST_TEST_REQUIRE(jac.has_value());
    // The hook only reads: the run with it gives the plain run's Jacobian bit for bit.
    const std::optional<TrackingJacobian> plain = e.SimulateWithGradient(g, test::AllTuneVariables(), 1, 32);
    BOOST_TEST_REQUIRE(plain.has_value());
    BOOST_TEST((plain->rmse == jac->rmse && plain->itse == jac->itse &&
                plain->total_variation == jac->total_variation && plain->smooth_saturation == jac->smooth_saturation));
    const TrackingTermHessians fd = FromDifferences(e, g, 1e-6, w, kDefaultSmoothing.tv_delta);
    BOOST_TEST_MESSAGE("shift " << shift);
    for (int i = 0; i < kDof; ++i) {
      CheckMatrix("rmse", ad.rmse[static_cast<std::size_t>(i)], fd.rmse[static_cast<std::size_t>(i)], 1e-5);
      CheckMatrix("itse", ad.itse[static_cast<std::size_t>(i)], fd.itse[static_cast<std::size_t>(i)], 1e-5);
    }
    CheckMatrix("total variation", ad.total_variation, fd.total_variation, 1e-5);
    CheckMatrix("smooth saturation", ad.smooth_saturation, fd.smooth_saturation, 1e-5);
    // Every matrix is positive semidefinite (RMSE's by Cauchy–Schwarz) to rounding.
    std::vector<const Matrix*> all = {&ad.total_variation, &ad.smooth_saturation};
    for (int i = 0; i < kDof; ++i) {
      all.push_back(&ad.rmse[static_cast<std::size_t>(i)]);
      all.push_back(&ad.itse[static_cast<std::size_t>(i)]);
    }
    for (const Matrix* m : all) {
      const Eigen::SelfAdjointEigenSolver<Matrix> eig(*m);
      BOOST_TEST(eig.eigenvalues().minCoeff() >= -1e-9 * m->cwiseAbs().maxCoeff());
    }
  }
}

// Σ λ_r ∇²g_r of the 36 analytic rows (central differences of their exact Jacobian, GainProblem::AnalyticRowsHessian)
// against second differences of Σ λ_r g_r itself (values only, step 1e-4: truncation O(h²) ≈ 1e-8 and rounding
// ≈ 4ε|g|/h² ≈ 1e-8 of entries of order 1), m free, at two gain sets and two multiplier vectors: every entry agrees to
// 1e-5 of the largest; C's rows and columns are 0 (C enters no row).
BOOST_AUTO_TEST_CASE(analytic_rows_hessian_against_second_differences_of_values) {
  TuneOptions o;
  o.constraints = ConstraintSet::kAudit;
  o.free_m = true;
  ProblemSetup s = BaseSetup(o, 3.0);
  s.objective = Objective::kGainSum;
  GainProblem problem(s);
  BOOST_TEST_REQUIRE(problem.analytic_rows() == kConstraints);
  control::FstsmcGains safe;  // the projection's start: every row with slack, every eigenvalue simple
  safe.K1.setConstant(1.0);
  safe.K2.setConstant(1.0);
  safe.K3.setConstant(1.0);
  safe.K4.setConstant(10.0);
  for (const double shift : {0.0, 0.2}) {
    Eigen::VectorXd x = VariablesOf(safe);
    for (int j = 0; j < kVariables; ++j) x[j] += shift * std::cos(0.3 + 1.1 * j);
    for (int pattern = 0; pattern < 2; ++pattern) {
      Eigen::VectorXd lambda(kConstraints);
      for (int r = 0; r < kConstraints; ++r) lambda[r] = pattern == 0 ? 1.0 : std::sin(2.0 + 0.9 * r);
      Eigen::MatrixXd h;
      problem.AnalyticRowsHessian(x, lambda, &h);
      const auto value = [&](const Eigen::VectorXd& y) {
        Eigen::VectorXd g;
        EvaluateConstraints(y, s.margins, s.assumptions, &g, nullptr);
        return lambda.dot(g);
      };
      constexpr double kH = 1e-4;
      Eigen::MatrixXd fd = Eigen::MatrixXd::Zero(kVariables, kVariables);
      for (int a = 0; a < kVariables; ++a) {
        for (int b = 0; b <= a; ++b) {
          Eigen::VectorXd pp = x, pm = x, mp = x, mm = x;
          pp[a] += kH, pp[b] += kH;
          pm[a] += kH, pm[b] -= kH;
          mp[a] -= kH, mp[b] += kH;
          mm[a] -= kH, mm[b] -= kH;
          fd(a, b) = fd(b, a) = (value(pp) - value(pm) - value(mp) + value(mm)) / (4.0 * kH * kH);
        }
      }
      const double scale = fd.cwiseAbs().maxCoeff();
      const double diff = (h - fd).cwiseAbs().maxCoeff();
      BOOST_TEST_MESSAGE("shift " << shift << ", pattern " << pattern << ": largest entry " << scale
                                  << ", largest difference " << diff);
      BOOST_TEST(scale > 0.0);
      BOOST_TEST(diff <= 1e-5 * scale);
      for (int i = 0; i < kDof; ++i) {
        BOOST_TEST(h.row(kGainsPerDof * i).isZero(0.0));
        BOOST_TEST(h.col(kGainsPerDof * i).isZero(0.0));
      }
    }
  }
}

// --hessian gauss-newton needs the tracking objective, the exact gradient and all free variables in one Dual run.
BOOST_AUTO_TEST_CASE(gauss_newton_option_is_validated) {
  BOOST_CHECK_THROW((void)ParseHessianMethod("newton"), InputError);
  BOOST_TEST((ParseHessianMethod("gauss-newton") == HessianMethod::kGaussNewton));
  BOOST_TEST((ParseHessianMethod("lbfgs") == HessianMethod::kLbfgs));
  TuneOptions o;
  o.hessian = HessianMethod::kGaussNewton;
  BOOST_CHECK_THROW(o.Validate(), InputError);  // forward differences (the default gradient)
  o.gradient = GradientMethod::kCentral;
  BOOST_CHECK_THROW(o.Validate(), InputError);
  o.gradient = GradientMethod::kExact;
  BOOST_TEST(o.FreeVariables() == 30);
  o.Validate();  // 30 free variables in one run of 32 lanes
  o.free_m = true;
  BOOST_TEST(o.FreeVariables() == 31);
  o.Validate();
  o.dual_lanes = 16;
  BOOST_CHECK_THROW(o.Validate(), InputError);  // 31 > 16
  for (int j = 1; j < kGainsPerDof; ++j) o.bounds.Fix(j, o.start);  // C and m free: 7
  BOOST_TEST(o.FreeVariables() == 7);
  o.dual_lanes = 8;
  o.Validate();
  o.objective = Objective::kBound;
  BOOST_CHECK_THROW(o.Validate(), InputError);
  o.objective = Objective::kTracking;
  o.scenario = scenario::FindBuiltinScenario("paper-s2");  // an observer: no exact gradient
  o.gradient.reset();
  BOOST_CHECK_THROW(o.Validate(), InputError);
  // The Dual run itself refuses more variables than lanes.
  const scenario::Scenario s = test::ShortPaperS1(0.5);
  TrackingEvaluator e(s, TrackingWeights{}, model::VehicleParams::Paper(), model::ThrusterLayout::Paper());
  TrackingTermHessians gn;
  BOOST_CHECK_THROW((void)e.SimulateWithGradient(control::FstsmcGains{}, test::AllTuneVariables(), 1, 16, &gn), InputError);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace uuvsmc::tune
