// Internal: the gain-synthesis NLP of docs/tuning.md without Ipopt types: the variables and their box bounds
// (ProblemSetup), the objective, the constraints g(x) ≥ 0 and their derivatives (GainProblem), and the sparsity of
// the constraint Jacobian. Usable and testable without Ipopt; ipopt_adaptor.hpp solves it with Ipopt.
#pragma once

#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "tracking.hpp"
#include "uuvsmc/tune/tune.hpp"

namespace uuvsmc::tune {

struct ProblemSetup {
  Objective objective{Objective::kBound};
  /// kAudit: the 36 analytic rows of the paper's split; kCertify: none (Theorem 2 in certify mode needs only the
  /// positivity and m > 2 the bounds impose), and kBound is the certified-rate objective.
  ConstraintSet constraints{ConstraintSet::kAudit};
  Margins margins;
  verify::BoundAssumptions assumptions;
  Eigen::VectorXd x_lower, x_upper;  ///< kVariables; lower = upper fixes a variable
  Eigen::VectorXd x_start;
  Eigen::VectorXd x_reference;       ///< kProjection target
  Vector6 e0{Vector6::Zero()}, e0_dot{Vector6::Zero()};
  TrackingEvaluator* tracking{nullptr};  ///< kTracking only, not owned
  TrackingTerms tracking_reference;        ///< the reference gains' terms on the loop Ipopt sees (the surrogate)
  TrackingTerms tracking_reference_exact;  ///< the same on the exact loop (the re-check's normaliser)
  TrackingWeights weights;
  double fd_step{1e-4};
  /// kTracking: the gradient method (kForward reuses the run at x; kCentral takes 2 runs per variable; kExact one
  /// AD run per kDualLanes variables, TrackingEvaluator::SimulateWithGradient).
  GradientMethod gradient{GradientMethod::kForward};
  int threads{1};
  int dual_lanes{8};  ///< kExact: derivative lanes per Dual run
  /// kExact with every free variable in one Dual run: the gradient run also forms the terms' Gauss-Newton matrices
  /// (LagrangianHessian; docs/tuning.md "Gauss-Newton Hessian").
  bool gauss_newton{false};
  /// kExact with every free variable in one Dual run: LagrangianHessian differences the exact Jacobian, one Dual
  /// run at x + h·e_j per free j (docs/tuning.md "Differenced exact gradient").
  bool hessian_differences{false};
  /// kTracking: performance constraints RMSEᵢ ≤ rmse_limit·RMSEᵢ⁰ (x, y, z) and S ≤ saturation_limit (smooth
  /// saturated fraction); 0 rows otherwise.
  bool performance_constraints{false};
  double rmse_limit{1.02};
  double saturation_limit{0.0};
  control::FstsmcGains base;  ///< fields other than the gains (vf_dot_mode, …)
};

class GainProblem {
 public:
  explicit GainProblem(ProblemSetup setup) : s_(std::move(setup)) {}
  [[nodiscard]] const ProblemSetup& setup() const noexcept { return s_; }
  /// false when the objective is not defined at x (a failed simulation, b₃ ≤ 0, …).
  bool Objective(const Eigen::VectorXd& x, double* f);
  bool Gradient(const Eigen::VectorXd& x, Eigen::VectorXd* grad);
  /// The analytic constraints (analytic_rows(): kConstraints for kAudit, 0 for kCertify) followed by the performance constraints (kTracking with
  /// performance_constraints: 4 rows, finite-difference Jacobian from the same runs as the gradient).
  bool Constraints(const Eigen::VectorXd& x, Eigen::VectorXd* g, Eigen::MatrixXd* jac);
  [[nodiscard]] int constraint_count() const noexcept { return analytic_rows() + performance_rows(); }
  [[nodiscard]] int analytic_rows() const noexcept {
    return s_.constraints == ConstraintSet::kAudit ? kConstraints : 0;
  }
  [[nodiscard]] int performance_rows() const noexcept {
    return s_.objective == Objective::kTracking && s_.performance_constraints ? 4 : 0;
  }
  /// The performance constraint values (≥ 0 holds) of tracking terms.
  [[nodiscard]] Eigen::Vector4d PerformanceValues(const TrackingTerms& t) const;
  /// The same against the reference terms `ref` and the limits `rmse_limit`, `saturation_limit` (the re-check on
  /// the exact loop).
  [[nodiscard]] static Eigen::Vector4d PerformanceValues(const TrackingTerms& t, const TrackingTerms& ref,
                                                         double rmse_limit, double saturation_limit);
  /// (row, column) of every structural non-zero of the constraint Jacobian, row by row: an analytic row 6i + r
  /// depends on log K₁ᵢ … log K₄ᵢ and m (C enters no constraint); a performance row is dense. Every entry of
  /// Constraints' Jacobian outside this list is zero.
  [[nodiscard]] std::vector<std::pair<int, int>> JacobianStructure() const;
  /// The Hessian of Ipopt's Lagrangian obj_factor·f + Σ_r λ_r g_r at x (kVariables × kVariables, symmetric;
  /// docs/tuning.md "Gauss-Newton Hessian", "Differenced exact gradient"): f and the performance rows by the
  /// Gauss-Newton matrices of the gradient run at x (setup().gauss_newton, damped) or by TermHessiansAt
  /// (setup().hessian_differences), the gradient run recomputed if x is not the last gradient's point; the
  /// analytic rows by AnalyticRowsHessian. Needs kTracking with one of the two; false otherwise or when a run
  /// fails.
  bool LagrangianHessian(const Eigen::VectorXd& x, double obj_factor, const Eigen::VectorXd& lambda,
                         Eigen::MatrixXd* h);
  /// Σ_r λ_r ∇²g_r of the analytic rows (λ of analytic_rows() entries) by central differences, step
  /// kRowHessianStep, of their exact Jacobian in the free variables, symmetrised.
  void AnalyticRowsHessian(const Eigen::VectorXd& x, const Eigen::VectorXd& lambda, Eigen::MatrixXd* h) const;
  static constexpr double kRowHessianStep = 1e-5;
  /// The terms' Hessians at x by forward differences of the exact Jacobian: column j of ∇²T is
  /// (∇T(x + h_j e_j) − ∇T(x))/h_j, h_j = ±kTermHessianStep (toward the interior of the bounds), one Dual run
  /// per free j spread over setup().threads, then symmetrised ½(H + Hᵀ). nullptr when a run fails. Cached per x.
  const TrackingTermHessians* TermHessiansAt(const Eigen::VectorXd& x);
  static constexpr double kTermHessianStep = 1e-6;
  /// The largest |H − Hᵀ| entry of the last TermHessiansAt before symmetrisation, over its largest |H| entry, for
  /// each term (the differences' own accuracy check; docs/tuning.md).
  [[nodiscard]] double last_term_hessian_asymmetry() const noexcept { return term_hessian_asymmetry_; }
  /// LagrangianHessian calls so far, and those at an x other than the last gradient's (a rerun of the Dual run).
  [[nodiscard]] int hessian_calls() const noexcept { return hessian_calls_; }
  [[nodiscard]] int hessian_reruns() const noexcept { return hessian_reruns_; }
  /// The damping ρ added to the diagonal of f's Gauss-Newton Hessian in the free variables (LagrangianHessian).
  static constexpr double kGaussNewtonDamping = 0.1;
  [[nodiscard]] int evaluations() const noexcept { return evaluations_; }
  /// The tracking terms at the last x where the objective was evaluated (kTracking).
  [[nodiscard]] const std::optional<TrackingTerms>& last_terms() const noexcept { return cached_terms_; }

  /// The evaluated point (iterates, line-search trials and finite-difference points alike) with the lowest
  /// objective among those whose constraints hold to kFeasibilityTolerance; empty if none did.
  struct Best {
    Eigen::VectorXd x;
    double f{0.0};
    std::optional<TrackingTerms> terms;
  };
  [[nodiscard]] const std::optional<Best>& best_feasible() const noexcept { return best_; }
  static constexpr double kFeasibilityTolerance = 1e-9;

 private:
  void Consider(const Eigen::VectorXd& x, double f, const std::optional<TrackingTerms>& terms);
  /// The run at x (cached: eval_f, eval_g and the differences at one x share it).
  const std::optional<TrackingTerms>& TermsAt(const Eigen::VectorXd& x);
  /// The runs at x + hⱼeⱼ for every free j (cached per x).
  bool DifferencesAt(const Eigen::VectorXd& x);
  ProblemSetup s_;
  int evaluations_{0};
  int hessian_calls_{0};
  int hessian_reruns_{0};
  Eigen::VectorXd cached_x_;
  std::optional<TrackingTerms> cached_terms_;
  Eigen::VectorXd fd_x_;
  bool fd_ok_{false};
  std::vector<int> fd_index_;
  std::vector<double> fd_step_;
  std::vector<TrackingTerms> fd_terms_;
  std::vector<TrackingTerms> fd_terms_minus_;  ///< kCentral: the runs at x − hⱼeⱼ
  std::vector<char> fd_central_;               ///< kCentral: variable k differenced centrally (else one-sided)
  std::optional<TrackingJacobian> exact_;      ///< kExact: the terms' Jacobian at fd_x_
  std::unique_ptr<TrackingTermHessians> gauss_newton_;  ///< setup().gauss_newton: the terms' GGN at fd_x_
  std::unique_ptr<TrackingTermHessians> differenced_;   ///< setup().hessian_differences: at differenced_x_
  Eigen::VectorXd differenced_x_;
  double term_hessian_asymmetry_{0.0};
  /// ∂(cost or performance row)/∂x_k of difference slot k: the derivative of a function linear in the terms.
  template <class F>
  [[nodiscard]] double SlotDerivative(std::size_t k, const TrackingTerms& at_x, F&& f) const;
  std::optional<Best> best_;
};

}  // namespace uuvsmc::tune
