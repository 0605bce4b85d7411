// Robust gain synthesis (docs/tuning.md "Robust objectives"): N sampled experiments, one tracking evaluator each
// (nominal model in the controller, the sample's plant), their costs aggregated by the mean, CVaR_α (the
// Rockafellar–Uryasev epigraph: t, z_k ≥ 0, z_k ≥ J_k − t as constraint rows) or the worst case (s ≥ J_k), solved
// by Ipopt with forward-difference or exact (AD, on the smooth surrogate) gradients of every J_k, the runs of a
// point spread over threads.
#include "uuvsmc/tune/robust.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <charconv>
#include <deque>
#include <functional>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "gain_problem.hpp"
#include "parallel.hpp"
#include "setup.hpp"
#include "tracking.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/format.hpp"

namespace uuvsmc::tune {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = 2e19;  // beyond Ipopt's nlp_upper_bound_inf (1e19): no bound

/// One evaluator per sample and its reference terms (the sample's own run with the reference gains).
struct SampleSet {
  std::deque<TrackingEvaluator> evaluators;  ///< not movable (an atomic counter): a deque
  std::vector<TrackingTerms> reference;
};

/// `smoothing` active: every evaluator runs the smooth surrogate (docs/tuning.md "Smooth surrogate"), its ε scaled by
/// its own sample's exact run of the reference gains, and the reference terms are the surrogate's.
void BuildSampleSet(const std::vector<RobustSample>& samples, const model::VehicleParams& nominal,
                    const model::ThrusterLayout& layout, const control::FstsmcGains& reference,
                    const TrackingWeights& weights, int threads, SampleSet* set,
                    const TrackingSmoothing& smoothing = {}) {
  set->evaluators.clear();
  for (const RobustSample& s : samples) {
    set->evaluators.emplace_back(s.scenario, weights, nominal, s.plant, layout);
    if (smoothing.active()) set->evaluators.back().SetSmoothing(smoothing, reference);
  }
  std::vector<std::optional<TrackingTerms>> ref(samples.size());
  ParallelFor(samples.size(), threads, [&](std::size_t k) { ref[k] = set->evaluators[k].Simulate(reference); });
  set->reference.clear();
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (!ref[k]) {
      throw InputError("--robust", "sample " + std::to_string(samples[k].index),
                       "samples whose run with the reference gains succeeds (it normalises the cost)");
    }
    set->reference.push_back(*ref[k]);
  }
}

double CostOf(const std::optional<TrackingTerms>& t, const TrackingTerms& ref, const TrackingWeights& w) {
  return t ? TrackingCost(*t, ref, w) : kNaN;
}

bool AllFinite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

/// The robust NLP without Ipopt types: the gain variables of ProblemSetup, then the epigraph variables.
class RobustProblem {
 public:
  RobustProblem(ProblemSetup setup, SampleSet* set, const Risk& risk)
      : s_(std::move(setup)), set_(set), risk_(risk), n_(set->evaluators.size()) {
    for (int j = 0; j < kVariables; ++j) {
      if (s_.x_lower[j] != s_.x_upper[j]) free_.push_back(j);
    }
  }

  [[nodiscard]] int aux() const noexcept {
    switch (risk_.kind) {
      case RiskKind::kMean: return 0;
      case RiskKind::kWorst: return 1;
      case RiskKind::kCvar: return 1 + static_cast<int>(n_);
    }
    return 0;
  }
  [[nodiscard]] int rows() const noexcept { return risk_.kind == RiskKind::kMean ? 0 : static_cast<int>(n_); }
  [[nodiscard]] double beta() const noexcept { return (1.0 - risk_.alpha) * static_cast<double>(n_); }
  [[nodiscard]] const ProblemSetup& setup() const noexcept { return s_; }
  [[nodiscard]] int evaluations() const noexcept { return evaluations_; }
  [[nodiscard]] const Risk& risk() const noexcept { return risk_; }
  [[nodiscard]] std::size_t samples() const noexcept { return n_; }

  /// J_k at the gain part of x (cached), false when a run fails.
  bool CostsAt(const Eigen::VectorXd& xg, std::vector<double>* costs) {
    if (!(cached_x_.size() == xg.size() && cached_x_ == xg)) {
      cached_x_ = xg;
      const control::FstsmcGains g = GainsOf(xg, s_.base);
      cached_.assign(n_, kNaN);
      ParallelFor(n_, s_.threads, [&](std::size_t k) {
        cached_[k] = CostOf(set_->evaluators[k].Simulate(g), set_->reference[k], s_.weights);
      });
      evaluations_ += static_cast<int>(n_);
      cached_ok_ = AllFinite(cached_);
      if (cached_ok_) Consider(xg, cached_);
    }
    *costs = cached_;
    return cached_ok_;
  }

  /// ∂J_k/∂x_j for every sample k and free j (cached per x): row k of *jac. Forward differences, or with
  /// GradientMethod::kExact one Dual run per sample (TrackingEvaluator::SimulateWithGradient; J_k is affine in
  /// the terms, so ∂J_k/∂x_j = J_k(Column(j)) − J_k(0)).
  bool DifferencesAt(const Eigen::VectorXd& xg, Eigen::MatrixXd* jac) {
    if (fd_x_.size() == xg.size() && fd_x_ == xg) {
      *jac = fd_jac_;
      return fd_ok_;
    }
    fd_x_ = xg;
    fd_ok_ = false;
    std::vector<double> c0;
    if (!CostsAt(xg, &c0)) return false;
    const std::size_t nf = free_.size();
    if (s_.gradient == GradientMethod::kExact) {
      const control::FstsmcGains g = GainsOf(xg, s_.base);
      std::vector<std::optional<TrackingJacobian>> jk(n_);
      ParallelFor(n_, s_.threads, [&](std::size_t k) {
        jk[k] = set_->evaluators[k].SimulateWithGradient(g, free_, 1, s_.dual_lanes);
      });
      const int lanes = s_.dual_lanes;
      evaluations_ += static_cast<int>(n_) * static_cast<int>((nf + static_cast<std::size_t>(lanes) - 1) /
                                                              static_cast<std::size_t>(lanes));
      fd_jac_.setZero(static_cast<Eigen::Index>(n_), kVariables);
      for (std::size_t k = 0; k < n_; ++k) {
        if (!jk[k]) {
          *jac = fd_jac_;
          return false;
        }
        const TrackingTerms& ref = set_->reference[k];
        const double at_zero = TrackingCost(TrackingTerms{}, ref, s_.weights);
        for (const int j : free_) {
          fd_jac_(static_cast<Eigen::Index>(k), j) = TrackingCost(jk[k]->Column(j), ref, s_.weights) - at_zero;
        }
      }
      fd_ok_ = fd_jac_.allFinite();
      *jac = fd_jac_;
      return fd_ok_;
    }
    std::vector<double> step(nf);
    std::vector<control::FstsmcGains> gains(nf);
    for (std::size_t f = 0; f < nf; ++f) {
      const int j = free_[f];
      step[f] = xg[j] + s_.fd_step <= s_.x_upper[j] ? s_.fd_step : -s_.fd_step;  // toward the interior
      Eigen::VectorXd xp = xg;
      xp[j] += step[f];
      gains[f] = GainsOf(xp, s_.base);
    }
    std::vector<double> c(n_ * nf, kNaN);  // [f][k]
    ParallelFor(n_ * nf, s_.threads, [&](std::size_t i) {
      const std::size_t f = i / n_, k = i % n_;
      c[i] = CostOf(set_->evaluators[k].Simulate(gains[f]), set_->reference[k], s_.weights);
    });
    evaluations_ += static_cast<int>(n_ * nf);
    fd_jac_.setZero(static_cast<Eigen::Index>(n_), kVariables);
    for (std::size_t f = 0; f < nf; ++f) {  // in index order: deterministic
      const std::vector<double> cf(c.begin() + static_cast<std::ptrdiff_t>(f * n_),
                                   c.begin() + static_cast<std::ptrdiff_t>((f + 1) * n_));
      if (!AllFinite(cf)) {
        *jac = fd_jac_;
        return false;
      }
      Eigen::VectorXd xp = xg;
      xp[free_[f]] += step[f];
      Consider(xp, cf);
      for (std::size_t k = 0; k < n_; ++k) {
        fd_jac_(static_cast<Eigen::Index>(k), free_[f]) = (cf[k] - c0[k]) / step[f];
      }
    }
    fd_ok_ = true;
    *jac = fd_jac_;
    return true;
  }

  struct Best {
    Eigen::VectorXd x;
    double risk{0.0};
    std::vector<double> costs;
  };
  [[nodiscard]] const std::optional<Best>& best() const noexcept { return best_; }

 private:
  void Consider(const Eigen::VectorXd& xg, const std::vector<double>& costs) {
    const double r = RiskOf(costs, risk_);
    if (std::isfinite(r) && (!best_ || r < best_->risk)) best_ = Best{xg, r, costs};
  }
  ProblemSetup s_;
  SampleSet* set_;
  Risk risk_;
  std::size_t n_;
  std::vector<int> free_;
  int evaluations_{0};
  Eigen::VectorXd cached_x_;
  std::vector<double> cached_;
  bool cached_ok_{false};
  Eigen::VectorXd fd_x_;
  Eigen::MatrixXd fd_jac_;
  bool fd_ok_{false};
  std::optional<Best> best_;
};

struct RobustOutcome {
  int status{0};
  Eigen::VectorXd x;  ///< all variables
  double objective{kNaN};
  int iterations{0};
  std::vector<IterationInfo> history;
  bool time_limit_hit{false};  ///< stopped by TuneOptions::max_time (SolveSettings::deadline)
};

/// The Ipopt adaptor of RobustProblem: n = kVariables + aux, one row per sample for the epigraphs.
class RobustTnlp : public Ipopt::TNLP {
 public:
  RobustTnlp(RobustProblem* p, Eigen::VectorXd start, const SolveSettings& settings, const ProgressCallback& progress,
             RobustOutcome* out)
      : p_(p), start_(std::move(start)), settings_(settings), progress_(progress), out_(out) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = kVariables + p_->aux();
    m = p_->rows();
    nnz_jac_g = m * (kVariables + (p_->risk().kind == RiskKind::kCvar ? 2 : 1));
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    for (int j = 0; j < kVariables; ++j) {
      x_l[j] = p_->setup().x_lower[j];
      x_u[j] = p_->setup().x_upper[j];
    }
    for (Ipopt::Index j = kVariables; j < n; ++j) {
      // s and t are free; z_k ≥ 0
      const bool z = p_->risk().kind == RiskKind::kCvar && j > kVariables;
      x_l[j] = z ? 0.0 : -kInfinity;
      x_u[j] = kInfinity;
    }
    for (Ipopt::Index r = 0; r < m; ++r) {
      g_l[r] = 0.0;
      g_u[r] = kInfinity;
    }
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool init_lambda, Ipopt::Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    for (Ipopt::Index j = 0; j < n; ++j) x[j] = start_[j];
    return true;
  }
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    const Eigen::Map<const Eigen::VectorXd> v(x, n);
    switch (p_->risk().kind) {
      case RiskKind::kMean: {
        std::vector<double> c;
        if (!p_->CostsAt(v.head(kVariables), &c)) return false;
        f = RiskOf(c, p_->risk());
        return true;
      }
      case RiskKind::kWorst: f = v[kVariables]; return true;
      case RiskKind::kCvar: f = v[kVariables] + v.tail(n - kVariables - 1).sum() / p_->beta(); return true;
    }
    return false;
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad) override {
    const Eigen::Map<const Eigen::VectorXd> v(x, n);
    std::fill(grad, grad + n, 0.0);
    switch (p_->risk().kind) {
      case RiskKind::kMean: {
        Eigen::MatrixXd jac;
        if (!p_->DifferencesAt(v.head(kVariables), &jac)) return false;
        const Eigen::VectorXd g = jac.colwise().mean().transpose();
        for (int j = 0; j < kVariables; ++j) grad[j] = g[j];
        return true;
      }
      case RiskKind::kWorst: grad[kVariables] = 1.0; return true;
      case RiskKind::kCvar:
        grad[kVariables] = 1.0;
        for (Ipopt::Index j = kVariables + 1; j < n; ++j) grad[j] = 1.0 / p_->beta();
        return true;
    }
    return false;
  }
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) override {
    const Eigen::Map<const Eigen::VectorXd> v(x, n);
    std::vector<double> c;
    if (!p_->CostsAt(v.head(kVariables), &c)) return false;
    for (Ipopt::Index k = 0; k < m; ++k) {
      const auto uk = static_cast<std::size_t>(k);
      g[k] = p_->risk().kind == RiskKind::kWorst ? v[kVariables] - c[uk] : v[kVariables + 1 + k] + v[kVariables] - c[uk];
    }
    return true;
  }
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Index, Ipopt::Index* i_row,
                  Ipopt::Index* j_col, Ipopt::Number* values) override {
    const bool cvar = p_->risk().kind == RiskKind::kCvar;
    if (values == nullptr) {
      Ipopt::Index e = 0;
      for (Ipopt::Index k = 0; k < m; ++k) {
        for (int j = 0; j < kVariables; ++j, ++e) {
          i_row[e] = k;
          j_col[e] = j;
        }
        i_row[e] = k;
        j_col[e++] = kVariables;  // s or t
        if (cvar) {
          i_row[e] = k;
          j_col[e++] = kVariables + 1 + k;  // z_k
        }
      }
      return true;
    }
    const Eigen::Map<const Eigen::VectorXd> v(x, n);
    Eigen::MatrixXd jac;
    if (!p_->DifferencesAt(v.head(kVariables), &jac)) return false;
    Ipopt::Index e = 0;
    for (Ipopt::Index k = 0; k < m; ++k) {
      for (int j = 0; j < kVariables; ++j) values[e++] = -jac(k, j);
      values[e++] = 1.0;
      if (cvar) values[e++] = 1.0;
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         Ipopt::Number obj, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    out_->x = Eigen::Map<const Eigen::VectorXd>(x, n);
    out_->objective = obj;
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number obj, Ipopt::Number inf_pr,
                             Ipopt::Number inf_du, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number alpha_pr, Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    const auto now = std::chrono::steady_clock::now();
    const IterationInfo info =
        IterationRecord(settings_, solve_start_, now, iter, obj, inf_pr, inf_du, alpha_pr, p_->evaluations());
    out_->history.push_back(info);
    out_->iterations = iter;
    if (progress_) progress_(info);
    // The wall-clock limit (TuneOptions::max_time), checked once per iteration as Tune's adaptor does.
    if (settings_.deadline && now >= *settings_.deadline) {
      out_->time_limit_hit = true;
      return false;
    }
    return true;
  }

 private:
  RobustProblem* p_;
  Eigen::VectorXd start_;
  const SolveSettings& settings_;
  std::chrono::steady_clock::time_point solve_start_{std::chrono::steady_clock::now()};
  const ProgressCallback& progress_;
  RobustOutcome* out_;
};

RobustOutcome SolveRobust(RobustProblem* p, const Eigen::VectorXd& start, const SolveSettings& st,
                          const ProgressCallback& progress) {
  RobustOutcome out;
  out.x = start;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  if (st.print_level <= 0) app->Jnlst()->DeleteAllJournals();
  Ipopt::OptionsList& o = *app->Options();
  // Tune's settings (src/tune/ipopt_adaptor.cpp): quasi-Newton, the tracking objective's tolerances, no relaxation.
  o.SetIntegerValue("print_level", std::max(0, std::min(st.print_level, 12)));
  o.SetStringValue("sb", "yes");
  o.SetStringValue("hessian_approximation", "limited-memory");
  o.SetIntegerValue("max_iter", st.max_iter);
  o.SetNumericValue("tol", st.tol);
  o.SetNumericValue("acceptable_tol", st.acceptable_tol);
  o.SetNumericValue("constr_viol_tol", st.constr_viol_tol);
  o.SetNumericValue("acceptable_constr_viol_tol", st.constr_viol_tol);
  o.SetStringValue("honor_original_bounds", "yes");
  o.SetNumericValue("bound_relax_factor", 0.0);
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    out.status = static_cast<int>(Ipopt::Invalid_Option);
    return out;
  }
  Ipopt::SmartPtr<Ipopt::TNLP> nlp = new RobustTnlp(p, start, st, progress, &out);
  out.status = static_cast<int>(app->OptimizeTNLP(nlp));
  return out;
}

const char* StatusName(int status) {
  switch (status) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    default: return "other";
  }
}

}  // namespace

Risk ParseRisk(const std::string& text, const std::string& field) {
  const char* allowed = "mean, worst or cvar:ALPHA with ALPHA in (0, 1)";
  if (text == "mean") return Risk{RiskKind::kMean, 0.5};
  if (text == "worst") return Risk{RiskKind::kWorst, 0.5};
  if (text.rfind("cvar:", 0) == 0 && text.size() > 5) {
    const std::string number = text.substr(5);
    double a = 0.0;
    const auto [ptr, ec] = std::from_chars(number.data(), number.data() + number.size(), a);
    if (ec == std::errc() && ptr == number.data() + number.size() && std::isfinite(a) && a > 0.0 && a < 1.0) {
      return Risk{RiskKind::kCvar, a};
    }
  }
  throw InputError(field, text, allowed);
}

std::string ToString(const Risk& risk) {
  switch (risk.kind) {
    case RiskKind::kMean: return "mean";
    case RiskKind::kWorst: return "worst";
    case RiskKind::kCvar: return "cvar:" + FormatValue(risk.alpha);
  }
  return "unknown";
}

double RiskOf(const std::vector<double>& costs, const Risk& risk) {
  const double n = static_cast<double>(costs.size());
  switch (risk.kind) {
    case RiskKind::kMean: {
      double sum = 0.0;
      for (const double c : costs) sum += c;
      return sum / n;
    }
    case RiskKind::kWorst: return *std::max_element(costs.begin(), costs.end());
    case RiskKind::kCvar: {
      std::vector<double> sorted = costs;
      std::sort(sorted.begin(), sorted.end(), std::greater<>());
      const double beta = (1.0 - risk.alpha) * n;
      const auto whole = static_cast<std::size_t>(std::floor(beta));
      double sum = 0.0;
      for (std::size_t k = 0; k < whole && k < sorted.size(); ++k) sum += sorted[k];
      if (whole < sorted.size()) sum += (beta - static_cast<double>(whole)) * sorted[whole];
      return sum / beta;
    }
  }
  return kNaN;
}

std::vector<double> SampleCosts(const std::vector<RobustSample>& samples, const model::VehicleParams& nominal,
                                const model::ThrusterLayout& layout, const control::FstsmcGains& gains,
                                const control::FstsmcGains& reference, const TrackingWeights& weights, int threads) {
  SampleSet set;
  BuildSampleSet(samples, nominal, layout, reference, weights, threads, &set);
  std::vector<double> costs(samples.size(), kNaN);
  ParallelFor(samples.size(), threads, [&](std::size_t k) {
    costs[k] = CostOf(set.evaluators[k].Simulate(gains), set.reference[k], weights);
  });
  return costs;
}

RobustResult RobustTune(const TuneOptions& options, const std::vector<RobustSample>& samples, const Risk& risk,
                        const ProgressCallback& progress) {
  options.Validate();
  if (options.objective != Objective::kTracking) {
    throw InputError("--objective", ToString(options.objective), "tracking (with --robust)");
  }
  if (options.constraints != ConstraintSet::kCertify) {
    throw InputError("--constraints", ToString(options.constraints), "certify (with --robust)");
  }
  if (samples.empty()) throw InputError("--robust-samples", "0", "at least 1 sample");
  if (risk.kind == RiskKind::kCvar && !(risk.alpha > 0.0 && risk.alpha < 1.0)) {
    throw InputError("--risk", ToString(risk), "cvar:ALPHA with ALPHA in (0, 1)");
  }
  const double m_fixed = options.start.m;
  if (!options.free_m && !(m_fixed > 2.0 + options.margins.m)) {
    throw InputError("start.m", FormatValue(m_fixed), "m > 2 + margin (m is fixed; use --free-m to move it)");
  }
  const auto t0 = std::chrono::steady_clock::now();
  RobustResult result;
  result.risk = risk;
  ProblemSetup s = BaseSetup(options, m_fixed);
  s.objective = Objective::kTracking;
  // The exact gradient needs every sample differentiable (observer none, no noise; the nominal scenario's
  // EffectiveGradient already checks options.scenario).
  if (s.gradient == GradientMethod::kExact) {
    for (const RobustSample& sample : samples) {
      if (!(sample.scenario.default_observer == "none" && sample.scenario.noise_sigma.isZero(0.0))) {
        throw InputError("--gradient", "exact",
                         "central or forward for sample " + std::to_string(sample.index) +
                             " (exact needs observer none and no measurement noise in every sample)");
      }
    }
  }
  const TrackingSmoothing smoothing = options.EffectiveSmoothing();
  result.surrogate = smoothing;
  SampleSet set;
  BuildSampleSet(samples, options.vehicle, options.layout, options.reference, options.weights, options.threads, &set,
                 smoothing);
  RobustProblem problem(s, &set, risk);

  Eigen::VectorXd xg = VariablesOf(options.start);
  for (Eigen::Index j = 0; j < xg.size(); ++j) xg[j] = std::clamp(xg[j], s.x_lower[j], s.x_upper[j]);
  result.tune.start = ReturnedGainsOf(xg, options);
  if (!problem.CostsAt(xg, &result.costs_start)) {
    throw InputError("start", "gains", "a start whose runs on every sample succeed");
  }
  result.risk_start = RiskOf(result.costs_start, risk);
  result.tune.objective_start = result.risk_start;
  // The start of the epigraph variables: s = max J_k; t = the VaR (the ⌈αN⌉-th smallest J_k), z_k = (J_k − t)₊.
  Eigen::VectorXd x0(kVariables + problem.aux());
  x0.head(kVariables) = xg;
  if (risk.kind == RiskKind::kWorst) {
    x0[kVariables] = RiskOf(result.costs_start, risk);
  } else if (risk.kind == RiskKind::kCvar) {
    std::vector<double> sorted = result.costs_start;
    std::sort(sorted.begin(), sorted.end());
    const auto q = static_cast<std::size_t>(
        std::clamp(std::ceil(risk.alpha * static_cast<double>(sorted.size())) - 1.0, 0.0,
                   static_cast<double>(sorted.size() - 1)));
    const double t = sorted[q];
    x0[kVariables] = t;
    for (std::size_t k = 0; k < sorted.size(); ++k) {
      x0[kVariables + 1 + static_cast<Eigen::Index>(k)] = std::max(0.0, result.costs_start[k] - t);
    }
  }
  const RobustOutcome out = SolveRobust(&problem, x0, Settings(options, Objective::kTracking, false, t0),
                                          progress);
  result.tune.ipopt_status = out.status;
  result.tune.ipopt_status_text = StatusName(out.status);
  result.tune.iterations = out.iterations;
  result.tune.history = out.history;
  result.tune.time_limit_hit = out.time_limit_hit;
  {
    const StatusOutcome c = ClassifyIpoptStatus(out.status, out.time_limit_hit);
    result.tune.outcome = c.outcome;
    result.tune.outcome_reason = c.reason;
  }
  result.epigraph_last = out.objective;
  {
    std::vector<double> c;
    result.risk_last = problem.CostsAt(out.x.head(kVariables), &c) ? RiskOf(c, risk) : kNaN;
  }
  // The returned point: Ipopt's last iterate when it converged (the point that meets the tolerance, as Tune
  // returns), else the evaluated point with the lowest direct risk (bounds are the only constraints).
  const auto& best = problem.best();
  const bool converged = result.tune.outcome == Outcome::kConverged;
  const Eigen::VectorXd x_final = best && !converged ? best->x : Eigen::VectorXd(out.x.head(kVariables));
  result.tune.returned_best_feasible = !(x_final == out.x.head(kVariables));
  result.tune.gains = ReturnedGainsOf(x_final, options);
  (void)problem.CostsAt(x_final, &result.costs_final);
  result.risk_final = RiskOf(result.costs_final, risk);
  result.tune.objective_final = result.risk_final;
  result.tune.evaluations = problem.evaluations() + static_cast<int>(samples.size());  // + the reference runs
  if (smoothing.active()) {
    // What the report and the caller compare is the exact loop (the surrogate is what Ipopt saw).
    result.costs_final_surrogate = result.costs_final;
    result.risk_final_surrogate = result.risk_final;
    result.costs_start = SampleCosts(samples, options.vehicle, options.layout, result.tune.start, options.reference,
                                     options.weights, options.threads);
    result.risk_start = RiskOf(result.costs_start, risk);
    result.tune.objective_start = result.risk_start;
    result.costs_final = SampleCosts(samples, options.vehicle, options.layout, result.tune.gains, options.reference,
                                     options.weights, options.threads);
    result.risk_final = RiskOf(result.costs_final, risk);
    result.tune.objective_final = result.risk_final;
    result.tune.evaluations += 4 * static_cast<int>(samples.size());
  }

  // Stability: Theorem 2 for the nominal vehicle by Tune's final check (the samples': campaign/robust.hpp).
  VerifyReturnedGains(options, &result.tune);  // options.constraints is kCertify (RunRobust requires it)
  RecordOutcomeCheck("ipopt", &result.tune);
  RecordVerifyCheck(options, &result.tune);
  result.tune.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace uuvsmc::tune
