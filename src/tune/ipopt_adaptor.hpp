// Internal: the Ipopt adaptor of the gain-synthesis NLP (gain_problem.hpp): a TNLP over a GainProblem with
// limited-memory Hessian, progress through the intermediate callback, and Ipopt's derivative checker.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gain_problem.hpp"
#include "uuvsmc/tune/tune.hpp"

namespace uuvsmc::tune {

struct SolveSettings {
  int max_iter{100};
  double tol{1e-8};
  double acceptable_tol{1e-6};
  double constr_viol_tol{1e-10};
  int print_level{0};
  int lbfgs_history{6};  ///< limited_memory_max_history (Ipopt's default 6)
  /// hessian_approximation exact with GainProblem::LagrangianHessian (the Gauss-Newton Hessian; docs/tuning.md
  /// "Gauss-Newton Hessian") instead of limited-memory.
  bool exact_hessian{false};
  bool projection{false};     ///< marks the iterations reported to the progress callback
  bool derivative_test{false};  ///< run Ipopt's first-order derivative checker, max_iter 0
  double derivative_test_perturbation{1e-7};
  double derivative_test_tol{1e-5};
  /// The start of the run (IterationInfo::elapsed_s) and the wall-clock deadline (TuneOptions::max_time): the
  /// intermediate callback stops the solve (User_Requested_Stop) at the first iteration past it.
  std::chrono::steady_clock::time_point run_start{std::chrono::steady_clock::now()};
  std::optional<std::chrono::steady_clock::time_point> deadline;
};

struct SolveOutcome {
  int status{0};  ///< Ipopt::ApplicationReturnStatus
  std::string status_text;
  Eigen::VectorXd x;
  double objective{0.0};
  int iterations{0};
  std::vector<IterationInfo> history;
  std::string journal;  ///< Ipopt's output when derivative_test (captured at the warning level)
  bool time_limit_hit{false};  ///< the deadline stopped the solve
};

/// The name of an Ipopt::ApplicationReturnStatus given as its int value ("Solve_Succeeded", …).
[[nodiscard]] std::string IpoptStatusText(int status);
/// The progress record of one Ipopt iteration at time `now` (every solve's intermediate_callback): Ipopt's values,
/// the wall time since settings.run_start, and the remaining time of this solve estimated as its iteration rate
/// since solve_start times the iterations left to settings.max_iter, capped by what settings.deadline leaves (NaN
/// before the first iteration without a deadline).
[[nodiscard]] IterationInfo IterationRecord(const SolveSettings& settings,
                                            std::chrono::steady_clock::time_point solve_start,
                                            std::chrono::steady_clock::time_point now, int iter, double objective,
                                            double inf_pr, double inf_du, double alpha_pr, int evaluations);

[[nodiscard]] SolveOutcome SolveWithIpopt(GainProblem* problem, const SolveSettings& settings,
                                          const ProgressCallback& progress);

}  // namespace uuvsmc::tune
