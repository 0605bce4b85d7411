// The gain-synthesis NLP (docs/tuning.md) without Ipopt: 31 variables (log-gains, m), 36 analytic constraints
// g ≥ 0 with exact sparse Jacobian, and the tracking objective's finite differences.
#include "gain_problem.hpp"
#include "parallel.hpp"

#include "uuvsmc/core/dual.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace uuvsmc::tune {
namespace {

bool Fixed(const ProblemSetup& s, int j) { return s.x_lower[j] == s.x_upper[j]; }

/// Sparsity of the constraint Jacobian: analytic row 6i + r depends on log K₁ᵢ … log K₄ᵢ and m (C enters no
/// constraint); a performance row is dense.
constexpr int kJacobianPerRow = 5;

int JacobianColumn(int row, int k) {
  const int dof = row / kConstraintsPerDof;
  return k < 4 ? kGainsPerDof * dof + 1 + k : kMIndex;
}

/// (row, column) of every structural non-zero, in Ipopt's order.
std::vector<std::pair<int, int>> StructureOf(int analytic_rows, int performance_rows) {
  std::vector<std::pair<int, int>> nz;
  for (int r = 0; r < analytic_rows; ++r) {
    for (int c = 0; c < kJacobianPerRow; ++c) nz.emplace_back(r, JacobianColumn(r, c));
  }
  for (int r = 0; r < performance_rows; ++r) {
    for (int c = 0; c < kVariables; ++c) nz.emplace_back(analytic_rows + r, c);
  }
  return nz;
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// GainProblem

void GainProblem::Consider(const Eigen::VectorXd& x, double f, const std::optional<TrackingTerms>& terms) {
  if (!std::isfinite(f) || (best_ && !(f < best_->f))) return;
  if (analytic_rows() > 0) {
    Eigen::VectorXd g;
    EvaluateConstraints(x, s_.margins, s_.assumptions, &g, nullptr);
    if (!(g.minCoeff() >= -kFeasibilityTolerance)) return;
  }
  if (performance_rows() > 0 && !(terms && PerformanceValues(*terms).minCoeff() >= 0.0)) return;
  best_ = Best{x, f, terms};
}

Eigen::Vector4d GainProblem::PerformanceValues(const TrackingTerms& t) const {
  return PerformanceValues(t, s_.tracking_reference, s_.rmse_limit, s_.saturation_limit);
}

Eigen::Vector4d GainProblem::PerformanceValues(const TrackingTerms& t, const TrackingTerms& ref, double rmse_limit,
                                               double saturation_limit) {
  Eigen::Vector4d c;
  for (int i = 0; i < 3; ++i) c[i] = 1.0 - t.rmse[i] / (rmse_limit * ref.rmse[i]);
  c[3] = 1.0 - t.smooth_saturation / saturation_limit;
  return c;
}

const std::optional<TrackingTerms>& GainProblem::TermsAt(const Eigen::VectorXd& x) {
  if (!(cached_x_.size() == x.size() && cached_x_ == x)) {
    cached_x_ = x;
    ++evaluations_;
    cached_terms_ = s_.tracking->Simulate(GainsOf(x, s_.base));
    if (cached_terms_) Consider(x, TrackingCost(*cached_terms_, s_.tracking_reference, s_.weights), cached_terms_);
  }
  return cached_terms_;
}

bool GainProblem::DifferencesAt(const Eigen::VectorXd& x) {
  if (fd_x_.size() == x.size() && fd_x_ == x) return fd_ok_;
  fd_x_ = x;
  fd_ok_ = false;
  exact_.reset();
  if (!TermsAt(x)) return false;
  fd_index_.clear();
  for (int j = 0; j < kVariables; ++j) {
    if (!Fixed(s_, j)) fd_index_.push_back(j);
  }
  const std::size_t n = fd_index_.size();
  if (s_.gradient == GradientMethod::kExact) {
    // Forward-mode AD through the same discretised loop (docs/tuning.md "Exact gradient").
    if (s_.gauss_newton && !gauss_newton_) gauss_newton_ = std::make_unique<TrackingTermHessians>();
    exact_ = s_.tracking->SimulateWithGradient(GainsOf(x, s_.base), fd_index_, s_.threads, s_.dual_lanes,
                                               s_.gauss_newton ? gauss_newton_.get() : nullptr);
    evaluations_ += static_cast<int>((n + kDualLanes - 1) / kDualLanes);
    fd_ok_ = exact_.has_value();
    return fd_ok_;
  }
  // Differences in the log variables (relative steps in the gains) and in m; forward differences reuse the run at
  // x. The step is chosen from the measured noise of the objective (docs/tuning.md "Finite differences"). The runs
  // are independent, so they are spread over threads; each result lands in its own slot (deterministic).
  const bool central = s_.gradient == GradientMethod::kCentral;
  fd_step_.assign(n, 0.0);
  fd_terms_.assign(n, TrackingTerms{});
  fd_terms_minus_.assign(central ? n : 0, TrackingTerms{});
  fd_central_.assign(n, 0);
  std::vector<char> ok(n, 0);
  ParallelFor(n, s_.threads, [&](std::size_t k) {
    const int j = fd_index_[k];
    Eigen::VectorXd xp = x;
    // Step toward the interior so that x + h stays within the bounds.
    fd_step_[k] = xp[j] + s_.fd_step <= s_.x_upper[j] ? s_.fd_step : -s_.fd_step;
    fd_central_[k] = central && x[j] - s_.fd_step >= s_.x_lower[j] && x[j] + s_.fd_step <= s_.x_upper[j];
    xp[j] += fd_step_[k];
    const std::optional<TrackingTerms> t = s_.tracking->Simulate(GainsOf(xp, s_.base));
    if (!t) return;
    fd_terms_[k] = *t;
    if (fd_central_[k]) {
      Eigen::VectorXd xm = x;
      xm[j] -= s_.fd_step;
      const std::optional<TrackingTerms> tm = s_.tracking->Simulate(GainsOf(xm, s_.base));
      if (!tm) return;
      fd_terms_minus_[k] = *tm;
    }
    ok[k] = 1;
  });
  evaluations_ += static_cast<int>(n);
  for (std::size_t k = 0; k < n; ++k) {  // in index order: deterministic
    if (!ok[k]) return false;
    Eigen::VectorXd xp = x;
    xp[fd_index_[k]] += fd_step_[k];
    Consider(xp, TrackingCost(fd_terms_[k], s_.tracking_reference, s_.weights), fd_terms_[k]);
    if (fd_central_[k]) {
      ++evaluations_;
      Eigen::VectorXd xm = x;
      xm[fd_index_[k]] -= s_.fd_step;
      Consider(xm, TrackingCost(fd_terms_minus_[k], s_.tracking_reference, s_.weights), fd_terms_minus_[k]);
    }
  }
  fd_ok_ = true;
  return true;
}

template <class F>
double GainProblem::SlotDerivative(std::size_t k, const TrackingTerms& at_x, F&& f) const {
  if (exact_) return f(exact_->Column(fd_index_[k])) - f(TrackingTerms{});  // f is affine in the terms
  if (fd_central_[k]) return (f(fd_terms_[k]) - f(fd_terms_minus_[k])) / (2.0 * s_.fd_step);
  return (f(fd_terms_[k]) - f(at_x)) / fd_step_[k];
}

bool GainProblem::Objective(const Eigen::VectorXd& x, double* f) {
  switch (s_.objective) {
    case Objective::kBound: {
      ++evaluations_;
      *f = s_.constraints == ConstraintSet::kCertify
               ? CertifiedRateObjective(x, nullptr)
               : BoundObjective(x, s_.e0, s_.e0_dot, s_.assumptions, nullptr);
      Consider(x, *f, std::nullopt);
      return std::isfinite(*f);
    }
    case Objective::kGainSum: {
      ++evaluations_;
      double sum = 0.0;
      for (int j = 0; j < kMIndex; ++j) {
        if (!Fixed(s_, j)) sum += std::exp(x[j]);
      }
      *f = sum;
      Consider(x, *f, std::nullopt);
      return true;
    }
    case Objective::kProjection: {
      ++evaluations_;
      *f = (x - s_.x_reference).squaredNorm();
      Consider(x, *f, std::nullopt);
      return true;
    }
    case Objective::kTracking: {
      const std::optional<TrackingTerms>& t = TermsAt(x);
      if (!t) return false;
      *f = TrackingCost(*t, s_.tracking_reference, s_.weights);
      return std::isfinite(*f);
    }
  }
  return false;
}

bool GainProblem::Gradient(const Eigen::VectorXd& x, Eigen::VectorXd* grad) {
  grad->setZero(kVariables);
  switch (s_.objective) {
    case Objective::kBound: {
      const double f = s_.constraints == ConstraintSet::kCertify
                           ? CertifiedRateObjective(x, grad)
                           : BoundObjective(x, s_.e0, s_.e0_dot, s_.assumptions, grad);
      return std::isfinite(f) && grad->allFinite();
    }
    case Objective::kGainSum: {
      for (int j = 0; j < kMIndex; ++j) {
        if (!Fixed(s_, j)) (*grad)[j] = std::exp(x[j]);  // ∂e^y/∂y
      }
      return true;
    }
    case Objective::kProjection: {
      *grad = 2.0 * (x - s_.x_reference);
      return true;
    }
    case Objective::kTracking: {
      if (!DifferencesAt(x)) return false;
      const auto cost = [&](const TrackingTerms& t) { return TrackingCost(t, s_.tracking_reference, s_.weights); };
      for (std::size_t k = 0; k < fd_index_.size(); ++k) {
        (*grad)[fd_index_[k]] = SlotDerivative(k, *cached_terms_, cost);
      }
      return grad->allFinite();
    }
  }
  return false;
}

bool GainProblem::Constraints(const Eigen::VectorXd& x, Eigen::VectorXd* g, Eigen::MatrixXd* jac) {
  const int a = analytic_rows();
  const int p = performance_rows();
  g->resize(a + p);
  if (jac != nullptr) jac->setZero(a + p, kVariables);
  if (a > 0) {
    Eigen::VectorXd ga;
    Eigen::MatrixXd ja;
    EvaluateConstraints(x, s_.margins, s_.assumptions, &ga, jac != nullptr ? &ja : nullptr);
    g->head(a) = ga;
    if (jac != nullptr) jac->topRows(a) = ja;
  }
  if (p == 0) return g->allFinite();
  const std::optional<TrackingTerms>& t = TermsAt(x);
  if (!t) return false;
  const Eigen::Vector4d c0 = PerformanceValues(*t);
  g->tail(p) = c0;
  if (jac != nullptr) {
    if (!DifferencesAt(x)) return false;
    for (std::size_t k = 0; k < fd_index_.size(); ++k) {
      for (int r = 0; r < p; ++r) {
        (*jac)(a + r, fd_index_[k]) =
            SlotDerivative(k, *t, [&](const TrackingTerms& terms) { return PerformanceValues(terms)[r]; });
      }
    }
  }
  return g->allFinite() && (jac == nullptr || jac->allFinite());
}

void GainProblem::AnalyticRowsHessian(const Eigen::VectorXd& x, const Eigen::VectorXd& lambda,
                                      Eigen::MatrixXd* h) const {
  h->setZero(kVariables, kVariables);
  if (analytic_rows() == 0) return;
  // Row 6i + r depends on log K₁ᵢ…K₄ᵢ and m only; differencing the exact Jacobian in each free one of those
  // (C enters no row) gives the columns of every row's Hessian at once.
  constexpr double kH = kRowHessianStep;
  for (int j = 0; j < kVariables; ++j) {
    if (Fixed(s_, j) || (j < kMIndex && j % kGainsPerDof == 0)) continue;
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += kH;
    xm[j] -= kH;
    Eigen::VectorXd gp, gm;
    Eigen::MatrixXd jp, jm;
    EvaluateConstraints(xp, s_.margins, s_.assumptions, &gp, &jp);
    EvaluateConstraints(xm, s_.margins, s_.assumptions, &gm, &jm);
    // column j of Σ λ_r ∇²g_r
    h->col(j) = (jp - jm).transpose() * lambda.head(analytic_rows()) / (2.0 * kH);
  }
  for (int j = 0; j < kVariables; ++j) {  // only free variables enter
    if (Fixed(s_, j)) h->row(j).setZero();
  }
  *h = 0.5 * (*h + h->transpose()).eval();
}

const TrackingTermHessians* GainProblem::TermHessiansAt(const Eigen::VectorXd& x) {
  if (differenced_ && differenced_x_.size() == x.size() && differenced_x_ == x) return differenced_.get();
  differenced_.reset();
  if (!DifferencesAt(x) || !exact_) return nullptr;
  const std::size_t n = fd_index_.size();
  std::vector<std::optional<TrackingJacobian>> at(n);
  std::vector<double> step(n, 0.0);
  // One Dual run of all free directions per differenced variable; each result lands in its own slot, so the
  // matrices do not depend on the thread count.
  ParallelFor(n, s_.threads, [&](std::size_t k) {
    const int j = fd_index_[k];
    step[k] = x[j] + kTermHessianStep <= s_.x_upper[j] ? kTermHessianStep : -kTermHessianStep;
    Eigen::VectorXd xp = x;
    xp[j] += step[k];
    at[k] = s_.tracking->SimulateWithGradient(GainsOf(xp, s_.base), fd_index_, 1, s_.dual_lanes, nullptr);
  });
  evaluations_ += static_cast<int>(n);
  auto h = std::make_unique<TrackingTermHessians>();
  const TrackingJacobian& j0 = *exact_;
  for (std::size_t k = 0; k < n; ++k) {  // in index order: deterministic
    if (!at[k]) return nullptr;
    const TrackingJacobian& jp = *at[k];
    Eigen::VectorXd xp = x;
    xp[fd_index_[k]] += step[k];
    Consider(xp, TrackingCost(jp.terms, s_.tracking_reference, s_.weights), jp.terms);
    const int c = fd_index_[k];
    for (int i = 0; i < kDof; ++i) {
      const auto u = static_cast<std::size_t>(i);
      h->rmse[u].col(c) = (jp.rmse.row(i) - j0.rmse.row(i)).transpose() / step[k];
      h->itse[u].col(c) = (jp.itse.row(i) - j0.itse.row(i)).transpose() / step[k];
    }
    h->total_variation.col(c) = (jp.total_variation - j0.total_variation).transpose() / step[k];
    h->smooth_saturation.col(c) = (jp.smooth_saturation - j0.smooth_saturation).transpose() / step[k];
  }
  term_hessian_asymmetry_ = 0.0;
  const auto symmetrise = [&](TrackingTermHessians::Matrix* m) {
    const double scale = m->cwiseAbs().maxCoeff();
    if (scale > 0.0) {
      term_hessian_asymmetry_ =
          std::max(term_hessian_asymmetry_, (*m - m->transpose()).cwiseAbs().maxCoeff() / scale);
    }
    *m = 0.5 * (*m + m->transpose()).eval();
  };
  for (int i = 0; i < kDof; ++i) {
    symmetrise(&h->rmse[static_cast<std::size_t>(i)]);
    symmetrise(&h->itse[static_cast<std::size_t>(i)]);
  }
  symmetrise(&h->total_variation);
  symmetrise(&h->smooth_saturation);
  differenced_ = std::move(h);
  differenced_x_ = x;
  return differenced_.get();
}

bool GainProblem::LagrangianHessian(const Eigen::VectorXd& x, double obj_factor, const Eigen::VectorXd& lambda,
                                    Eigen::MatrixXd* h) {
  if (s_.objective != Objective::kTracking || !(s_.gauss_newton || s_.hessian_differences) ||
      s_.gradient != GradientMethod::kExact) {
    return false;
  }
  // Ipopt asks for the Hessian at the point of its last gradient; DifferencesAt reruns when it is another.
  ++hessian_calls_;
  if (!(fd_x_.size() == x.size() && fd_x_ == x)) ++hessian_reruns_;
  if (!DifferencesAt(x)) return false;
  const TrackingTermHessians* terms = s_.hessian_differences ? TermHessiansAt(x) : gauss_newton_.get();
  if (terms == nullptr) return false;
  AnalyticRowsHessian(x, lambda, h);
  if (obj_factor != 0.0) {
    *h += obj_factor *
          terms->Combine([&](const TrackingTerms& t) { return TrackingCost(t, s_.tracking_reference, s_.weights); });
    // Levenberg–Marquardt damping ρI of the Gauss-Newton model in the free variables (docs/tuning.md "Gauss-Newton
    // Hessian": the GGN alone is near-singular in directions the loop hardly sees, K₃, K₄ ≈ 10⁻³, and its Newton
    // steps of several units in the log-gains failed; ρ = 0.1 measured best of 0, 0.01, 0.1, 1). The differenced
    // Hessian is not damped: Ipopt's inertia correction regularises it where it is not positive definite.
    if (s_.gauss_newton) {
      for (int j = 0; j < kVariables; ++j) {
        if (!Fixed(s_, j)) (*h)(j, j) += obj_factor * kGaussNewtonDamping;
      }
    }
  }
  const int a = analytic_rows();
  for (int r = 0; r < performance_rows(); ++r) {
    const double l = lambda[a + r];
    if (l != 0.0) *h += l * terms->Combine([&](const TrackingTerms& t) { return PerformanceValues(t)[r]; });
  }
  return h->allFinite();
}

std::vector<std::pair<int, int>> GainProblem::JacobianStructure() const {
  return StructureOf(analytic_rows(), performance_rows());
}

}  // namespace uuvsmc::tune
