// The Ipopt adaptor of the gain-synthesis NLP (docs/tuning.md): a TNLP that hands Ipopt the bounds, values and
// sparse Jacobian of a GainProblem, with limited-memory Hessian and progress through the intermediate callback.
#include "ipopt_adaptor.hpp"

#include <IpIpoptApplication.hpp>
#include <IpJournalist.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <utility>
#include <vector>

namespace uuvsmc::tune {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = 2e19;  // Ipopt's default nlp_upper_bound_inf is 1e19

/// Collects Ipopt's journal output in a string (for the derivative checker's report).
class StringJournal : public Ipopt::Journal {
 public:
  StringJournal(const std::string& name, Ipopt::EJournalLevel level, std::string* sink)
      : Ipopt::Journal(name, level), sink_(sink) {}

 protected:
  void PrintImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* str) override { *sink_ += str; }
  void PrintfImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* pformat, va_list ap) override {
    char buffer[4096];
    va_list copy;
    va_copy(copy, ap);
    const int n = std::vsnprintf(buffer, sizeof buffer, pformat, copy);
    va_end(copy);
    if (n > 0) *sink_ += std::string(buffer, static_cast<std::size_t>(std::min(n, 4095)));
  }
  void FlushBufferImpl() override {}

 private:
  std::string* sink_;
};

class GainTnlp : public Ipopt::TNLP {
 public:
  GainTnlp(GainProblem* problem, const SolveSettings& settings, const ProgressCallback& progress,
           SolveOutcome* outcome)
      : problem_(problem),
        settings_(settings),
        progress_(progress),
        outcome_(outcome),
        structure_(problem->JacobianStructure()) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = kVariables;
    m = problem_->constraint_count();
    nnz_jac_g = static_cast<Ipopt::Index>(structure_.size());
    nnz_h_lag = settings_.exact_hessian ? n * (n + 1) / 2 : 0;  // the dense lower triangle
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    const ProblemSetup& s = problem_->setup();
    for (Ipopt::Index j = 0; j < n; ++j) {
      x_l[j] = s.x_lower[j];
      x_u[j] = s.x_upper[j];
    }
    for (Ipopt::Index r = 0; r < m; ++r) {
      g_l[r] = 0.0;
      g_u[r] = kInfinity;
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number*, Ipopt::Number*,
                          Ipopt::Index, bool init_lambda, Ipopt::Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    for (Ipopt::Index j = 0; j < n; ++j) x[j] = problem_->setup().x_start[j];
    return true;
  }

  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) override {
    return problem_->Objective(Eigen::Map<const Eigen::VectorXd>(x, n), &obj_value);
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) override {
    Eigen::VectorXd g;
    if (!problem_->Gradient(Eigen::Map<const Eigen::VectorXd>(x, n), &g)) return false;
    for (Ipopt::Index j = 0; j < n; ++j) grad_f[j] = g[j];
    return true;
  }

  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) override {
    Eigen::VectorXd v;
    if (!problem_->Constraints(Eigen::Map<const Eigen::VectorXd>(x, n), &v, nullptr)) return false;
    for (Ipopt::Index r = 0; r < m; ++r) g[r] = v[r];
    return true;
  }

  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index* i_row,
                  Ipopt::Index* j_col, Ipopt::Number* values) override {
    if (values == nullptr) {
      for (std::size_t k = 0; k < structure_.size(); ++k) {
        i_row[k] = structure_[k].first;
        j_col[k] = structure_[k].second;
      }
      return true;
    }
    Eigen::VectorXd v;
    Eigen::MatrixXd jac;
    if (!problem_->Constraints(Eigen::Map<const Eigen::VectorXd>(x, n), &v, &jac)) return false;
    for (std::size_t k = 0; k < structure_.size(); ++k) values[k] = jac(structure_[k].first, structure_[k].second);
    return true;
  }

  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool, Ipopt::Index, Ipopt::Index* i_row, Ipopt::Index* j_col,
              Ipopt::Number* values) override {
    if (!settings_.exact_hessian) return false;
    if (values == nullptr) {  // row ≥ column, row by row
      Ipopt::Index k = 0;
      for (Ipopt::Index r = 0; r < n; ++r) {
        for (Ipopt::Index c = 0; c <= r; ++c, ++k) {
          i_row[k] = r;
          j_col[k] = c;
        }
      }
      return true;
    }
    // x is the point of Ipopt's last gradient evaluation (new_x false) as a rule; LagrangianHessian reruns the
    // gradient when it is not.
    Eigen::MatrixXd h;
    const Eigen::VectorXd l = m > 0 ? Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(lambda, m)) : Eigen::VectorXd();
    if (!problem_->LagrangianHessian(Eigen::Map<const Eigen::VectorXd>(x, n), obj_factor, l, &h)) return false;
    Ipopt::Index k = 0;
    for (Ipopt::Index r = 0; r < n; ++r) {
      for (Ipopt::Index c = 0; c <= r; ++c, ++k) values[k] = h(r, c);
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         Ipopt::Number obj_value, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    outcome_->x = Eigen::Map<const Eigen::VectorXd>(x, n);
    outcome_->objective = obj_value;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number obj_value, Ipopt::Number inf_pr,
                             Ipopt::Number inf_du, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number alpha_pr, Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    const auto now = std::chrono::steady_clock::now();
    IterationInfo info = IterationRecord(settings_, solve_start_, now, iter, obj_value, inf_pr, inf_du, alpha_pr,
                                         problem_->evaluations());
    info.projection = settings_.projection;
    outcome_->history.push_back(info);
    outcome_->iterations = iter;
    if (progress_) progress_(info);
    if (settings_.deadline && now >= *settings_.deadline) {
      outcome_->time_limit_hit = true;
      return false;  // Ipopt ends with User_Requested_Stop
    }
    return true;
  }

 private:
  GainProblem* problem_;
  SolveSettings settings_;
  const ProgressCallback& progress_;
  SolveOutcome* outcome_;
  std::vector<std::pair<int, int>> structure_;
  std::chrono::steady_clock::time_point solve_start_{std::chrono::steady_clock::now()};
};

std::string StatusText(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "unknown";
}

}  // namespace

std::string IpoptStatusText(int status) { return StatusText(static_cast<Ipopt::ApplicationReturnStatus>(status)); }

IterationInfo IterationRecord(const SolveSettings& settings, std::chrono::steady_clock::time_point solve_start,
                              std::chrono::steady_clock::time_point now, int iter, double objective, double inf_pr,
                              double inf_du, double alpha_pr, int evaluations) {
  using Seconds = std::chrono::duration<double>;
  IterationInfo info;
  info.iteration = iter;
  info.objective = objective;
  info.constraint_violation = inf_pr;
  info.dual_infeasibility = inf_du;
  info.evaluations = evaluations;
  info.step = alpha_pr;
  info.elapsed_s = Seconds(now - settings.run_start).count();
  info.max_iter = settings.max_iter;
  info.remaining_s = kNaN;
  if (iter > 0) info.remaining_s = Seconds(now - solve_start).count() / iter * std::max(0, settings.max_iter - iter);
  if (settings.deadline) {
    const double left = std::max(0.0, Seconds(*settings.deadline - now).count());
    info.remaining_s = std::isnan(info.remaining_s) ? left : std::min(info.remaining_s, left);
  }
  return info;
}

const char* ToString(Outcome o) noexcept {
  switch (o) {
    case Outcome::kConverged: return "converged";
    case Outcome::kStopped: return "stopped";
    case Outcome::kInfeasible: return "infeasible";
    case Outcome::kFailed: return "failed";
  }
  return "failed";
}

StatusOutcome ClassifyIpoptStatus(int status, bool time_limit) noexcept {
  // Every enumerator of Ipopt 3.11's ApplicationReturnStatus, explicitly (-Wswitch names a new one).
  switch (static_cast<Ipopt::ApplicationReturnStatus>(status)) {
    case Ipopt::Solve_Succeeded: return {Outcome::kConverged, "tolerance met"};
    case Ipopt::Solved_To_Acceptable_Level: return {Outcome::kStopped, "acceptable (not converged)"};
    case Ipopt::Feasible_Point_Found: return {Outcome::kStopped, "feasible point found (not converged)"};
    case Ipopt::Maximum_Iterations_Exceeded: return {Outcome::kStopped, "iteration limit"};
    case Ipopt::Maximum_CpuTime_Exceeded: return {Outcome::kStopped, "CPU time limit"};
    case Ipopt::User_Requested_Stop:
      return time_limit ? StatusOutcome{Outcome::kStopped, "time limit"}
                        : StatusOutcome{Outcome::kFailed, "stopped by the caller"};
    case Ipopt::Infeasible_Problem_Detected: return {Outcome::kInfeasible, "locally infeasible problem detected"};
    case Ipopt::Search_Direction_Becomes_Too_Small: return {Outcome::kFailed, "search direction too small"};
    case Ipopt::Diverging_Iterates: return {Outcome::kFailed, "diverging iterates"};
    case Ipopt::Restoration_Failed: return {Outcome::kFailed, "restoration phase failed"};
    case Ipopt::Error_In_Step_Computation: return {Outcome::kFailed, "error in the step computation"};
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return {Outcome::kFailed, "not enough degrees of freedom"};
    case Ipopt::Invalid_Problem_Definition: return {Outcome::kFailed, "invalid problem definition"};
    case Ipopt::Invalid_Option: return {Outcome::kFailed, "invalid option"};
    case Ipopt::Invalid_Number_Detected: return {Outcome::kFailed, "invalid number (NaN or Inf) in the problem"};
    case Ipopt::Unrecoverable_Exception: return {Outcome::kFailed, "unrecoverable exception"};
    case Ipopt::NonIpopt_Exception_Thrown: return {Outcome::kFailed, "exception thrown"};
    case Ipopt::Insufficient_Memory: return {Outcome::kFailed, "insufficient memory"};
    case Ipopt::Internal_Error: return {Outcome::kFailed, "Ipopt internal error"};
  }
  return {Outcome::kFailed, "unknown Ipopt status"};
}

SolveOutcome SolveWithIpopt(GainProblem* problem, const SolveSettings& settings, const ProgressCallback& progress) {
  SolveOutcome outcome;
  outcome.x = problem->setup().x_start;
  outcome.objective = kNaN;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  // No console output: progress goes through the intermediate callback; the derivative checker's report is
  // captured by a journal of our own.
  if (settings.print_level <= 0) app->Jnlst()->DeleteAllJournals();
  if (settings.derivative_test) {
    Ipopt::SmartPtr<Ipopt::Journal> j = new StringJournal("capture", Ipopt::J_WARNING, &outcome.journal);
    app->Jnlst()->AddJournal(j);
  }
  Ipopt::OptionsList& o = *app->Options();
  o.SetIntegerValue("print_level", std::max(0, std::min(settings.print_level, 12)));
  o.SetStringValue("sb", "yes");
  if (settings.exact_hessian) {
    o.SetStringValue("hessian_approximation", "exact");
  } else {
    o.SetStringValue("hessian_approximation", "limited-memory");
    o.SetIntegerValue("limited_memory_max_history", settings.lbfgs_history);
  }
  o.SetIntegerValue("max_iter", settings.derivative_test ? 0 : settings.max_iter);
  o.SetNumericValue("tol", settings.tol);
  o.SetNumericValue("acceptable_tol", settings.acceptable_tol);
  o.SetNumericValue("constr_viol_tol", settings.constr_viol_tol);
  o.SetNumericValue("acceptable_constr_viol_tol", settings.constr_viol_tol);
  o.SetStringValue("honor_original_bounds", "yes");
  // No relaxation of the bounds (default 1e-8): g ≥ 0 is meant exactly, to constr_viol_tol; the margins carry the
  // robustness.
  o.SetNumericValue("bound_relax_factor", 0.0);
  if (settings.derivative_test) {
    o.SetStringValue("derivative_test", "first-order");
    o.SetNumericValue("derivative_test_perturbation", settings.derivative_test_perturbation);
    o.SetNumericValue("derivative_test_tol", settings.derivative_test_tol);
    o.SetStringValue("derivative_test_print_all", "yes");
    o.SetNumericValue("point_perturbation_radius", 0.0);  // check at the given point, not a random one near it
  }
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    outcome.status = static_cast<int>(Ipopt::Invalid_Option);
    outcome.status_text = "Ipopt initialisation failed";
    return outcome;
  }
  Ipopt::SmartPtr<Ipopt::TNLP> nlp = new GainTnlp(problem, settings, progress, &outcome);
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  outcome.status = static_cast<int>(status);
  outcome.status_text = StatusText(status);
  return outcome;
}

}  // namespace uuvsmc::tune
