// Internal: the gain-synthesis NLP without Ipopt types (GainProblem: f, ∇f, g, ∇g of x), and the Ipopt driver
// that solves it through Ipopt's C++ interface (gain_nlp.cpp holds the TNLP).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tracking.hpp"
#include "uuvsmc/tune/tune.hpp"

namespace uuvsmc::tune {

struct ProblemSetup {
  Objective objective{Objective::kBound};
  Margins margins;
  verify::BoundAssumptions assumptions;
  Eigen::VectorXd x_lower, x_upper;  ///< kVariables; lower = upper fixes a variable
  Eigen::VectorXd x_start;
  Eigen::VectorXd x_reference;       ///< kProjection target
  Vector6 e0{Vector6::Zero()}, e0_dot{Vector6::Zero()};
  TrackingEvaluator* tracking{nullptr};  ///< kTracking only, not owned
  TrackingTerms tracking_reference;
  TrackingWeights weights;
  double fd_step{1e-4};
  int threads{1};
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
  /// The analytic constraints (kConstraints rows) followed by the performance constraints (kTracking with
  /// performance_constraints: 4 rows, finite-difference Jacobian from the same runs as the gradient).
  bool Constraints(const Eigen::VectorXd& x, Eigen::VectorXd* g, Eigen::MatrixXd* jac);
  [[nodiscard]] int constraint_count() const noexcept { return kConstraints + performance_rows(); }
  [[nodiscard]] int performance_rows() const noexcept {
    return s_.objective == Objective::kTracking && s_.performance_constraints ? 4 : 0;
  }
  /// The performance constraint values (≥ 0 holds) of tracking terms.
  [[nodiscard]] Eigen::Vector4d PerformanceValues(const TrackingTerms& t) const;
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
  Eigen::VectorXd cached_x_;
  std::optional<TrackingTerms> cached_terms_;
  Eigen::VectorXd fd_x_;
  bool fd_ok_{false};
  std::vector<int> fd_index_;
  std::vector<double> fd_step_;
  std::vector<TrackingTerms> fd_terms_;
  std::optional<Best> best_;
};

struct SolveSettings {
  int max_iter{100};
  double tol{1e-8};
  double acceptable_tol{1e-6};
  double constr_viol_tol{1e-10};
  int print_level{0};
  bool projection{false};     ///< marks the iterations reported to the progress callback
  bool derivative_test{false};  ///< run Ipopt's first-order derivative checker, max_iter 0
  double derivative_test_perturbation{1e-7};
  double derivative_test_tol{1e-5};
};

struct SolveOutcome {
  int status{0};  ///< Ipopt::ApplicationReturnStatus
  std::string status_text;
  Eigen::VectorXd x;
  double objective{0.0};
  int iterations{0};
  std::vector<IterationInfo> history;
  std::string journal;  ///< Ipopt's output when derivative_test (captured at the warning level)
};

[[nodiscard]] SolveOutcome SolveWithIpopt(GainProblem* problem, const SolveSettings& settings,
                                          const ProgressCallback& progress);

}  // namespace uuvsmc::tune
