// Observer-gain synthesis under certify mode's Theorem 1 (docs/tuning.md "Observer gains"): three log-gains, the
// sliding condition of every channel as smooth rows with exact AutoDiff Jacobians, a decay floor and a root
// separation, the certified Γ̇ bound Y as the objective; its own small Ipopt TNLP, beside the controller's problem.
#include "uuvsmc/tune/observer_tune.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <unsupported/Eigen/AutoDiff>
#include <utility>

#include "ipopt_adaptor.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/format.hpp"
#include "uuvsmc/verify/observer_bounds.hpp"

namespace uuvsmc::tune {
namespace {

using Ad = Eigen::AutoDiffScalar<Eigen::Vector3d>;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = 2e19;
/// β₁ at which Y is evaluated for the objective (a power of two: β₂ = 2²⁰μ₁ keeps μ₁ = β₂/β₁ exact): Y depends on μ
/// only, and on β₁ only through its +∞ when sliding fails, which the constraint rows exclude.
constexpr double kYBeta1 = 1048576.0;
constexpr double kFdStep = 1e-6;

/// The closed forms of G(s) = s/(s² + μ₁s + μ₂) in one scalar type (double or AutoDiff), proofs/observer_sliding.md §3:
/// t*, F(t*), ‖g‖₁, sup_{t≥t*}|g| and the slowest root's rate, by root case (decided at the double value).
template <typename T>
struct Forms {
  T first_zero, lobe, l1, tail, decay, slow, fast;
};

inline double ValueOf(double x) { return x; }
inline double ValueOf(const Ad& x) { return x.value(); }

template <typename T>
Forms<T> ClosedForms(const T& mu1, const T& mu2) {
  using std::atan2;
  using std::exp;
  using std::log;
  using std::sqrt;
  Forms<T> f;
  const T d2 = mu1 * mu1 - 4.0 * mu2;
  const double d2v = ValueOf(d2);
  if (d2v > 0.0) {
    const T d = sqrt(d2);
    const T b = 0.5 * (mu1 + d);
    const T a = mu2 / b;  // = (μ₁ − d)/2 without the cancellation
    f.first_zero = log(b / a) / d;
    f.lobe = exp(-a * f.first_zero) / b;
    f.l1 = 2.0 * f.lobe;
    f.tail = exp(-mu1 * f.first_zero);
    f.decay = a;
    f.slow = a;
    f.fast = b;
  } else if (d2v < 0.0) {
    const T sigma = 0.5 * mu1;
    const T omega = sqrt(-0.25 * d2);
    f.first_zero = atan2(omega, sigma) / omega;
    f.lobe = exp(-sigma * f.first_zero) / sqrt(mu2);
    f.l1 = 2.0 * f.lobe / (1.0 - exp(-sigma * 3.141592653589793 / omega));
    f.tail = exp(-2.0 * sigma * f.first_zero);
    f.decay = sigma;
    f.slow = sigma;
    f.fast = sigma;
  } else {
    const T a = 0.5 * mu1;
    f.first_zero = 1.0 / a;
    f.lobe = exp(T(-1.0)) / a;
    f.l1 = 2.0 * f.lobe;
    f.tail = exp(T(-2.0));
    f.decay = a;
    f.slow = a;
    f.fast = a;
  }
  return f;
}


/// The constraint rows at x in one scalar type (x₀ = log β₁, x₁ = log β₂, x₂ = log β₃).
template <typename T>
void Rows(const T& x0, const T& x1, const T& x2, const ObserverTuneOptions& o, double decay_floor, T* g) {
  using std::exp;
  const T beta1 = exp(x0);
  const T mu1 = exp(x1 - x0);
  const T mu2 = exp(x2 - x0);
  const Forms<T> f = ClosedForms(mu1, mu2);
  for (int i = 0; i < kObserverChannels; ++i) {
    const double e0 = o.assumptions.e2_initial[i];
    const double delta = o.assumptions.xdot2_bound[i];
    g[2 * i] = 1.0 - o.margin - (e0 + delta * f.lobe) / beta1;
    g[2 * i + 1] = 1.0 - o.margin - (e0 * f.tail + delta * f.l1) / beta1;
  }
  const double rho = o.root_ratio;
  g[2 * kObserverChannels] = f.decay / decay_floor - 1.0;
  g[2 * kObserverChannels + 1] = 1.0 - (1.0 + rho) * (1.0 + rho) * mu2 / (rho * mu1 * mu1);
}

double StartDecay(const ObserverTuneOptions& o) { return ObserverClosedForms(o.start).decay_rate; }

void RequireGains(const observer::EshsmoGains& g, const ObserverBounds& b) {
  g.Validate();
  const double beta[3] = {g.beta1, g.beta2, g.beta3};
  static constexpr const char* kNames[3] = {"observer.beta1", "observer.beta2", "observer.beta3"};
  for (int k = 0; k < 3; ++k) {
    if (!(beta[k] >= b.lower[k] && beta[k] <= b.upper[k])) {
      throw InputError(kNames[k], FormatValue(beta[k]),
                       "a gain within the tuning bounds [" + FormatValue(b.lower[k]) + ", " +
                           FormatValue(b.upper[k]) + "]");
    }
  }
}

/// The observer problem for Ipopt: bounds, start, objective (central differences), constraints (AutoDiff).
class ObserverTnlp : public Ipopt::TNLP {
 public:
  ObserverTnlp(const ObserverTuneOptions& o, double decay_floor, double y_scale, double beta1_scale,
               Eigen::Vector3d start, const SolveSettings& settings, const ProgressCallback& progress,
               ObserverTuneResult* result, Eigen::Vector3d* x_out)
      : o_(o),
        decay_floor_(decay_floor),
        y_scale_(y_scale),
        beta1_scale_(beta1_scale),
        start_(std::move(start)),
        settings_(settings),
        progress_(progress),
        result_(result),
        x_out_(x_out) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = kObserverVariables;
    m = kObserverRows;
    nnz_jac_g = kObserverRows * kObserverVariables;
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    for (int k = 0; k < kObserverVariables; ++k) {
      x_l[k] = std::log(o_.bounds.lower[static_cast<std::size_t>(k)]);
      x_u[k] = std::log(o_.bounds.upper[static_cast<std::size_t>(k)]);
    }
    for (Ipopt::Index r = 0; r < m; ++r) {
      g_l[r] = 0.0;
      g_u[r] = kInfinity;
    }
    return true;
  }
  bool get_starting_point(Ipopt::Index, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number*, Ipopt::Number*,
                          Ipopt::Index, bool init_lambda, Ipopt::Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    for (int k = 0; k < kObserverVariables; ++k) x[k] = start_[k];
    return true;
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = Objective(Eigen::Vector3d(x[0], x[1], x[2]));
    return std::isfinite(f);
  }
  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* grad) override {
    const Eigen::Vector3d at(x[0], x[1], x[2]);
    for (int k = 0; k < kObserverVariables; ++k) {
      Eigen::Vector3d p = at;
      Eigen::Vector3d m = at;
      p[k] += kFdStep;
      m[k] -= kFdStep;
      grad[k] = (Objective(p) - Objective(m)) / (2.0 * kFdStep);
      if (!std::isfinite(grad[k])) return false;
    }
    return true;
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    Rows(x[0], x[1], x[2], o_, decay_floor_, g);
    for (int r = 0; r < kObserverRows; ++r) {
      if (!std::isfinite(g[r])) return false;
    }
    return true;
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index* i_row,
                  Ipopt::Index* j_col, Ipopt::Number* values) override {
    if (values == nullptr) {
      for (int r = 0; r < kObserverRows; ++r) {
        for (int k = 0; k < kObserverVariables; ++k) {
          i_row[kObserverVariables * r + k] = r;
          j_col[kObserverVariables * r + k] = k;
        }
      }
      return true;
    }
    Eigen::MatrixXd jac;
    Eigen::VectorXd g;
    ObserverConstraints(Eigen::Vector3d(x[0], x[1], x[2]), o_, decay_floor_, &g, &jac);
    for (int r = 0; r < kObserverRows; ++r) {
      for (int k = 0; k < kObserverVariables; ++k) values[kObserverVariables * r + k] = jac(r, k);
    }
    return jac.allFinite();
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         Ipopt::Number, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    *x_out_ = Eigen::Vector3d(x[0], x[1], x[2]);
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number obj_value, Ipopt::Number inf_pr,
                             Ipopt::Number inf_du, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number alpha_pr, Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    const auto now = std::chrono::steady_clock::now();
    IterationInfo info =
        IterationRecord(settings_, solve_start_, now, iter, obj_value, inf_pr, inf_du, alpha_pr, evaluations_);
    info.observer = true;
    result_->history.push_back(info);
    result_->iterations = iter;
    if (progress_) progress_(info);
    if (settings_.deadline && now >= *settings_.deadline) {
      result_->time_limit_hit = true;
      return false;
    }
    return true;
  }
  [[nodiscard]] int evaluations() const noexcept { return evaluations_; }

 private:
  double Objective(const Eigen::Vector3d& x) {
    ++evaluations_;
    return ObserverGammaDotSum(x, o_, nullptr) / y_scale_ + o_.beta1_weight * std::exp(x[0]) / beta1_scale_;
  }
  const ObserverTuneOptions& o_;
  double decay_floor_;
  double y_scale_;
  double beta1_scale_;
  Eigen::Vector3d start_;
  SolveSettings settings_;
  const ProgressCallback& progress_;
  ObserverTuneResult* result_;
  Eigen::Vector3d* x_out_;
  int evaluations_{0};
  std::chrono::steady_clock::time_point solve_start_{std::chrono::steady_clock::now()};
};

std::string G6(double x) { return fmt::format("{:.6g}", x); }

}  // namespace

void ObserverTuneOptions::Validate() const {
  if (!(std::isfinite(margin) && margin > 0.0 && margin <= 0.5)) {
    throw InputError("--margin", FormatValue(margin), "a margin in (0, 0.5]");
  }
  for (int k = 0; k < 3; ++k) {
    const auto u = static_cast<std::size_t>(k);
    if (!(std::isfinite(bounds.lower[u]) && bounds.lower[u] > 0.0 && std::isfinite(bounds.upper[u]) &&
          bounds.upper[u] >= bounds.lower[u])) {
      throw InputError("observer_bounds.beta" + std::to_string(k + 1),
                       FormatValue(bounds.lower[u]) + ".." + FormatValue(bounds.upper[u]),
                       "finite bounds 0 < lower <= upper");
    }
  }
  RequireGains(start, bounds);
  controller.Validate();
  verify::ValidateObserverAssumptions(assumptions);
  if (!(std::isfinite(root_ratio) && root_ratio > 1.0)) {
    throw InputError("root_ratio", FormatValue(root_ratio), "a ratio > 1");
  }
  if (decay_floor && !(std::isfinite(*decay_floor) && *decay_floor > 0.0)) {
    throw InputError("decay_floor", FormatValue(*decay_floor), "a positive rate (1/s)");
  }
  if (!(std::isfinite(beta1_weight) && beta1_weight >= 0.0)) {
    throw InputError("beta1_weight", FormatValue(beta1_weight), "a weight >= 0");
  }
  if (max_iter < 0 || max_iter > 100000) {
    throw InputError("--max-iter", std::to_string(max_iter), "an integer in [0, 100000]");
  }
  if (max_time && !(std::isfinite(*max_time) && *max_time > 0.0 && *max_time <= 1e6)) {
    throw InputError("--max-time", FormatValue(*max_time), "a number of seconds in (0, 1e6]");
  }
  if (!(std::isfinite(tol) && tol > 0.0)) throw InputError("tol", FormatValue(tol), "a positive tolerance");
}

ObserverQuantities ObserverClosedForms(const observer::EshsmoGains& gains) {
  ObserverQuantities q;
  q.mu1 = gains.beta2 / gains.beta1;
  q.mu2 = gains.beta3 / gains.beta1;
  const Forms<double> f = ClosedForms(q.mu1, q.mu2);
  q.slow_root = f.slow;
  q.fast_root = f.fast;
  q.first_zero = f.first_zero;
  q.lobe = f.lobe;
  q.l1 = f.l1;
  q.tail = f.tail;
  q.decay_rate = f.decay;
  return q;
}

Eigen::Vector3d ObserverVariablesOf(const observer::EshsmoGains& g) {
  return {std::log(g.beta1), std::log(g.beta2), std::log(g.beta3)};
}

observer::EshsmoGains ObserverGainsOf(const Eigen::Vector3d& x, const observer::EshsmoGains& base) {
  observer::EshsmoGains g = base;
  g.beta1 = std::exp(x[0]);
  g.beta2 = std::exp(x[1]);
  g.beta3 = std::exp(x[2]);
  return g;
}

void ObserverConstraints(const Eigen::Vector3d& x, const ObserverTuneOptions& o, double decay_floor,
                         Eigen::VectorXd* g, Eigen::MatrixXd* jac) {
  if (jac == nullptr) {
    g->resize(kObserverRows);
    Rows(x[0], x[1], x[2], o, decay_floor, g->data());
    return;
  }
  std::array<Ad, kObserverRows> rows;
  Rows(Ad(x[0], 3, 0), Ad(x[1], 3, 1), Ad(x[2], 3, 2), o, decay_floor, rows.data());
  g->resize(kObserverRows);
  jac->resize(kObserverRows, kObserverVariables);
  for (int r = 0; r < kObserverRows; ++r) {
    (*g)[r] = rows[static_cast<std::size_t>(r)].value();
    const Eigen::Vector3d& d = rows[static_cast<std::size_t>(r)].derivatives();
    // A row that does not depend on x (a channel with e2_0 = δ = 0) has an empty derivative vector.
    for (int k = 0; k < kObserverVariables; ++k) (*jac)(r, k) = d.size() == 3 ? d[k] : 0.0;
  }
}

double ObserverGammaDotSum(const Eigen::Vector3d& x, const ObserverTuneOptions& o, Vector6* y) {
  observer::EshsmoGains g = o.start;
  g.beta1 = kYBeta1;
  g.beta2 = kYBeta1 * std::exp(x[1] - x[0]);
  g.beta3 = kYBeta1 * std::exp(x[2] - x[0]);
  const Vector6 v = verify::GammaDotBound(g, o.assumptions, o.controller.C.asDiagonal().toDenseMatrix());
  if (y != nullptr) *y = v;
  return v.sum();
}

ObserverTuneResult TuneObserver(const ObserverTuneOptions& options, const ProgressCallback& progress) {
  options.Validate();
  const auto t0 = std::chrono::steady_clock::now();
  ObserverTuneResult r;
  r.decay_floor = options.decay_floor.value_or(StartDecay(options));
  // The start: if a sliding row is below the margin, β₁ (and β₂, β₃ with it, μ kept) is raised until every
  // sliding row is at least 2X, within the bounds.
  observer::EshsmoGains start = options.start;
  {
    Eigen::VectorXd g;
    ObserverConstraints(ObserverVariablesOf(start), options, r.decay_floor, &g, nullptr);
    const double worst = g.head(2 * kObserverChannels).minCoeff();
    if (worst < options.margin) {
      // Row = 1 − X − E/β₁ with E independent of the scale s: s = (E/β₁)/(1 − 3X) gives 2X.
      const double scale = (1.0 - options.margin - worst) / (1.0 - 3.0 * options.margin);
      const double s = std::min({scale, options.bounds.upper[0] / start.beta1, options.bounds.upper[1] / start.beta2,
                                 options.bounds.upper[2] / start.beta3});
      start.beta1 *= s;
      start.beta2 *= s;
      start.beta3 *= s;
    }
  }
  r.start = start;
  const Eigen::Vector3d x0 = ObserverVariablesOf(start);
  const double y0 = ObserverGammaDotSum(x0, options, &r.y_start);
  const double y_scale = y0 > 0.0 && std::isfinite(y0) ? y0 : 1.0;

  SolveSettings st;
  st.run_start = t0;
  st.max_iter = options.max_iter;
  if (options.max_time) {
    st.deadline = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                           std::chrono::duration<double>(*options.max_time));
  }
  Eigen::Vector3d x = x0;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Jnlst()->DeleteAllJournals();
  Ipopt::OptionsList& io = *app->Options();
  io.SetIntegerValue("print_level", 0);
  io.SetStringValue("sb", "yes");
  io.SetStringValue("hessian_approximation", "limited-memory");
  io.SetIntegerValue("max_iter", options.max_iter);
  io.SetNumericValue("tol", options.tol);
  io.SetNumericValue("acceptable_tol", 100.0 * options.tol);
  io.SetNumericValue("constr_viol_tol", 1e-10);
  io.SetNumericValue("acceptable_constr_viol_tol", 1e-10);
  io.SetStringValue("honor_original_bounds", "yes");
  io.SetNumericValue("bound_relax_factor", 0.0);
  int status = static_cast<int>(Ipopt::Invalid_Option);
  Ipopt::SmartPtr<ObserverTnlp> nlp;
  if (app->Initialize() == Ipopt::Solve_Succeeded) {
    nlp = new ObserverTnlp(options, r.decay_floor, y_scale, start.beta1, x0, st, progress, &r, &x);
    status = static_cast<int>(app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp))));
    r.evaluations = nlp->evaluations();
  }
  r.ipopt_status = status;
  r.ipopt_status_text = IpoptStatusText(status);
  const StatusOutcome c = ClassifyIpoptStatus(status, r.time_limit_hit);
  r.outcome = c.outcome;
  r.outcome_reason = c.reason;
  r.gains = ObserverGainsOf(x, options.start);
  Eigen::VectorXd g;
  ObserverConstraints(x, options, r.decay_floor, &g, nullptr);
  r.constraints = g;
  (void)ObserverGammaDotSum(x, options, &r.y_final);

  // The final check, as `uuvsmc verify` runs it on the written file (no simulations, no inverse margins).
  verify::CertifyOptions co;
  co.theorem1.simulate_counterexamples = false;
  co.theorem1.sampling_study = false;
  co.theorem2.simulate = false;
  co.inverse_margins = false;
  verify::CertifyAssumptions a = options.assumptions;
  a.gamma_dot_bound.reset();  // derived under the observer (GammaDotBound), as verify does
  r.certification = verify::RunCertify(options.controller, r.gains, a, co);
  r.verified = r.certification.verdict == verify::Verdict::kProven;

  const auto add = [&r](bool holds, std::string text) { (holds ? r.passed : r.failed).push_back(std::move(text)); };
  add(r.outcome == Outcome::kConverged, std::string("ipopt (observer): ") + ToString(r.outcome) + " (" +
                                            r.outcome_reason + "; " + r.ipopt_status_text + " after " +
                                            std::to_string(r.iterations) + " iterations)");
  const ObserverQuantities q = ObserverClosedForms(r.gains);
  add(g[2 * kObserverChannels] >= -1e-9,
      "observer decay floor: slowest root " + G6(q.decay_rate) + " 1/s vs " + G6(r.decay_floor) + " 1/s");
  std::string verdicts;
  for (const verify::TheoremReport& t : r.certification.theorems) {
    verdicts += (verdicts.empty() ? "" : ", ") + t.id + " " + verify::ToString(t.verdict);
  }
  add(r.verified, "verify (certify mode, observer and controller): " + verdicts);
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace uuvsmc::tune
