// The gain-synthesis NLP (docs/tuning.md) and its Ipopt TNLP: 31 variables (log-gains, m), 36 constraints
// g ≥ 0 with exact sparse Jacobian, limited-memory Hessian, progress through the intermediate callback.
#include "gain_nlp.hpp"

#include <IpIpoptApplication.hpp>
#include <IpJournalist.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <thread>
#include <utility>
#include <vector>

namespace uuvsmc::tune {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = 2e19;  // Ipopt's default nlp_upper_bound_inf is 1e19

bool Fixed(const ProblemSetup& s, int j) { return s.x_lower[j] == s.x_upper[j]; }

}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// GainProblem

void GainProblem::Consider(const Eigen::VectorXd& x, double f, const std::optional<TrackingTerms>& terms) {
  if (!std::isfinite(f) || (best_ && !(f < best_->f))) return;
  Eigen::VectorXd g;
  EvaluateConstraints(x, s_.margins, s_.assumptions, &g, nullptr);
  if (!(g.minCoeff() >= -kFeasibilityTolerance)) return;
  if (performance_rows() > 0 && !(terms && PerformanceValues(*terms).minCoeff() >= 0.0)) return;
  best_ = Best{x, f, terms};
}

Eigen::Vector4d GainProblem::PerformanceValues(const TrackingTerms& t) const {
  Eigen::Vector4d c;
  for (int i = 0; i < 3; ++i) c[i] = 1.0 - t.rmse[i] / (s_.rmse_limit * s_.tracking_reference.rmse[i]);
  c[3] = 1.0 - t.smooth_saturation / s_.saturation_limit;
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
  if (!TermsAt(x)) return false;
  // Forward differences in the log variables (relative steps in the gains) and in m, reusing the run at x; the
  // step is chosen from the measured noise of the objective (docs/tuning.md "Finite differences"). The runs are
  // independent, so they are spread over threads; each result lands in its own slot (deterministic).
  fd_index_.clear();
  for (int j = 0; j < kVariables; ++j) {
    if (!Fixed(s_, j)) fd_index_.push_back(j);
  }
  const std::size_t n = fd_index_.size();
  fd_step_.assign(n, 0.0);
  fd_terms_.assign(n, TrackingTerms{});
  std::vector<char> ok(n, 0);
  const auto work = [&](std::size_t first, std::size_t stride) {
    for (std::size_t k = first; k < n; k += stride) {
      const int j = fd_index_[k];
      Eigen::VectorXd xp = x;
      // Step toward the interior so that x + h stays within the bounds.
      fd_step_[k] = xp[j] + s_.fd_step <= s_.x_upper[j] ? s_.fd_step : -s_.fd_step;
      xp[j] += fd_step_[k];
      const std::optional<TrackingTerms> t = s_.tracking->Simulate(GainsOf(xp, s_.base));
      if (t) {
        fd_terms_[k] = *t;
        ok[k] = 1;
      }
    }
  };
  const std::size_t threads = static_cast<std::size_t>(std::max(1, std::min(s_.threads, 64)));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work, t, threads);
  work(0, threads);
  for (std::thread& t : pool) t.join();
  evaluations_ += static_cast<int>(n);
  for (std::size_t k = 0; k < n; ++k) {  // in index order: deterministic
    if (!ok[k]) return false;
    Eigen::VectorXd xp = x;
    xp[fd_index_[k]] += fd_step_[k];
    Consider(xp, TrackingCost(fd_terms_[k], s_.tracking_reference, s_.weights), fd_terms_[k]);
  }
  fd_ok_ = true;
  return true;
}

bool GainProblem::Objective(const Eigen::VectorXd& x, double* f) {
  switch (s_.objective) {
    case Objective::kBound: {
      ++evaluations_;
      *f = BoundObjective(x, s_.e0, s_.e0_dot, s_.assumptions, nullptr);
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
      const double f = BoundObjective(x, s_.e0, s_.e0_dot, s_.assumptions, grad);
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
      const double f0 = TrackingCost(*cached_terms_, s_.tracking_reference, s_.weights);
      for (std::size_t k = 0; k < fd_index_.size(); ++k) {
        (*grad)[fd_index_[k]] = (TrackingCost(fd_terms_[k], s_.tracking_reference, s_.weights) - f0) / fd_step_[k];
      }
      return grad->allFinite();
    }
  }
  return false;
}

bool GainProblem::Constraints(const Eigen::VectorXd& x, Eigen::VectorXd* g, Eigen::MatrixXd* jac) {
  Eigen::VectorXd ga;
  Eigen::MatrixXd ja;
  EvaluateConstraints(x, s_.margins, s_.assumptions, &ga, jac != nullptr ? &ja : nullptr);
  const int p = performance_rows();
  g->resize(kConstraints + p);
  g->head(kConstraints) = ga;
  if (jac != nullptr) {
    jac->setZero(kConstraints + p, kVariables);
    jac->topRows(kConstraints) = ja;
  }
  if (p == 0) return ga.allFinite();
  const std::optional<TrackingTerms>& t = TermsAt(x);
  if (!t) return false;
  const Eigen::Vector4d c0 = PerformanceValues(*t);
  g->tail(p) = c0;
  if (jac != nullptr) {
    if (!DifferencesAt(x)) return false;
    for (std::size_t k = 0; k < fd_index_.size(); ++k) {
      jac->block(kConstraints, fd_index_[k], p, 1) = (PerformanceValues(fd_terms_[k]) - c0) / fd_step_[k];
    }
  }
  return g->allFinite() && (jac == nullptr || jac->allFinite());
}

// ---------------------------------------------------------------------------------------------------------------
// Ipopt

namespace {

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

/// Sparsity of the constraint Jacobian: analytic row 6i + r depends on log K₁ᵢ … log K₄ᵢ and m (C enters no
/// constraint); a performance row is dense.
constexpr int kJacobianPerRow = 5;

int JacobianColumn(int row, int k) {
  const int dof = row / kConstraintsPerDof;
  return k < 4 ? kGainsPerDof * dof + 1 + k : kMIndex;
}

/// (row, column) of every structural non-zero, in Ipopt's order.
std::vector<std::pair<int, int>> JacobianStructure(int performance_rows) {
  std::vector<std::pair<int, int>> nz;
  for (int r = 0; r < kConstraints; ++r) {
    for (int c = 0; c < kJacobianPerRow; ++c) nz.emplace_back(r, JacobianColumn(r, c));
  }
  for (int r = 0; r < performance_rows; ++r) {
    for (int c = 0; c < kVariables; ++c) nz.emplace_back(kConstraints + r, c);
  }
  return nz;
}

class GainTnlp : public Ipopt::TNLP {
 public:
  GainTnlp(GainProblem* problem, const SolveSettings& settings, const ProgressCallback& progress,
           SolveOutcome* outcome)
      : problem_(problem),
        settings_(settings),
        progress_(progress),
        outcome_(outcome),
        structure_(JacobianStructure(problem->performance_rows())) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = kVariables;
    m = problem_->constraint_count();
    nnz_jac_g = static_cast<Ipopt::Index>(structure_.size());
    nnz_h_lag = 0;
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

  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         Ipopt::Number obj_value, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    outcome_->x = Eigen::Map<const Eigen::VectorXd>(x, n);
    outcome_->objective = obj_value;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number obj_value, Ipopt::Number inf_pr,
                             Ipopt::Number inf_du, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    IterationInfo info;
    info.iteration = iter;
    info.objective = obj_value;
    info.constraint_violation = inf_pr;
    info.dual_infeasibility = inf_du;
    info.evaluations = problem_->evaluations();
    info.projection = settings_.projection;
    outcome_->history.push_back(info);
    outcome_->iterations = iter;
    if (progress_) progress_(info);
    return true;
  }

 private:
  GainProblem* problem_;
  SolveSettings settings_;
  const ProgressCallback& progress_;
  SolveOutcome* outcome_;
  std::vector<std::pair<int, int>> structure_;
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
  o.SetStringValue("hessian_approximation", "limited-memory");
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
