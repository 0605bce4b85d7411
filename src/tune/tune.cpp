// Gain synthesis (docs/tuning.md): project the start into the feasible set, solve, and re-check the returned point
// with verify: certify mode's Theorem 2 (ConstraintSet::kCertify) or audit mode in controller scope (kAudit).
#include "uuvsmc/tune/tune.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "gain_problem.hpp"
#include "ipopt_adaptor.hpp"
#include "setup.hpp"
#include "tracking.hpp"
#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/status.hpp"

namespace uuvsmc::tune {
namespace {

/// The j-th gain vector of g (C, K1, K2, K3, K4 for j = 0..4), const if g is.
template <typename Gains>
auto& GainVector(Gains& g, int j) {
  switch (j) {
    case 0: return g.C;
    case 1: return g.K1;
    case 2: return g.K2;
    case 3: return g.K3;
    default: return g.K4;
  }
}


void RequireMargin(const char* field, double x) {
  if (!(std::isfinite(x) && x > 0.0 && x < 1.0)) throw InputError(field, FormatValue(x), "a margin in (0, 1)");
}

/// The starting point clipped into the box bounds (log space), m into its bounds.
Eigen::VectorXd Clip(Eigen::VectorXd x, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  for (Eigen::Index j = 0; j < x.size(); ++j) x[j] = std::clamp(x[j], lo[j], hi[j]);
  return x;
}

}  // namespace

ConstraintReport ReportConstraints(const Eigen::VectorXd& x, const Margins& margins,
                                   const verify::BoundAssumptions& as) {
  Eigen::VectorXd g;
  EvaluateConstraints(x, margins, as, &g, nullptr);
  ConstraintReport r;
  r.min_value = std::numeric_limits<double>::infinity();
  for (int k = 0; k < kConstraints; ++k) {
    r.value[k] = g[k];
    if (!(g[k] >= r.min_value)) {
      r.min_value = g[k];
      r.argmin = k;
    }
  }
  return r;
}

const char* ToString(ConstraintSet c) noexcept {
  switch (c) {
    case ConstraintSet::kCertify: return "certify";
    case ConstraintSet::kAudit: return "audit";
  }
  return "unknown";
}

const char* ToString(GradientMethod g) noexcept {
  switch (g) {
    case GradientMethod::kExact: return "exact";
    case GradientMethod::kCentral: return "central";
    case GradientMethod::kForward: return "forward";
  }
  return "?";
}

GradientMethod ParseGradientMethod(const std::string& value) {
  if (value == "exact") return GradientMethod::kExact;
  if (value == "central") return GradientMethod::kCentral;
  if (value == "forward") return GradientMethod::kForward;
  throw InputError("--gradient", value, "exact, central or forward");
}

const char* ToString(HessianMethod h) noexcept {
  switch (h) {
    case HessianMethod::kLbfgs: return "lbfgs";
    case HessianMethod::kGaussNewton: return "gauss-newton";
    case HessianMethod::kDifferences: return "differences";
  }
  return "?";
}

HessianMethod ParseHessianMethod(const std::string& value) {
  if (value == "differences") return HessianMethod::kDifferences;
  if (value == "gauss-newton") return HessianMethod::kGaussNewton;
  if (value == "lbfgs") return HessianMethod::kLbfgs;
  throw InputError("--hessian", value, "differences, gauss-newton or lbfgs");
}

const char* ToString(Objective o) noexcept {
  switch (o) {
    case Objective::kBound: return "bound";
    case Objective::kTracking: return "tracking";
    case Objective::kGainSum: return "gain-sum";
    case Objective::kProjection: return "projection";
  }
  return "unknown";
}

void GainBounds::Fix(int j, const control::FstsmcGains& gains) {
  lower[j] = GainVector(gains, j);
  upper[j] = GainVector(gains, j);
}

TuneOptions::TuneOptions() : scenario(scenario::FindBuiltinScenario("paper-s1")) {}

GradientMethod TuneOptions::EffectiveGradient() const noexcept {
  const bool differentiable = scenario.default_observer == "none" && scenario.noise_sigma.isZero(0.0);
  // Unset: forward differences. The exact gradient is an option, not the default: an 8-lane Dual run costs about
  // 37 double runs, and Ipopt does not converge with it on paper-s1 (docs/tuning.md "Exact gradient").
  if (!gradient) return GradientMethod::kForward;
  return *gradient == GradientMethod::kExact && !differentiable ? GradientMethod::kForward : *gradient;
}

TrackingSmoothing TuneOptions::EffectiveSmoothing() const noexcept {
  const bool own_loop = scenario.default_observer == "none" && scenario.noise_sigma.isZero(0.0);
  if (objective != Objective::kTracking || !own_loop) return TrackingSmoothing{};
  // Unset: the surrogate with the exact gradient (what makes Ipopt converge), the exact loop with differences.
  if (!smoothing) return EffectiveGradient() == GradientMethod::kExact ? kDefaultSmoothing : TrackingSmoothing{};
  return *smoothing;
}

int TuneOptions::FreeVariables() const noexcept {
  int n = free_m ? 1 : 0;
  for (int j = 0; j < kGainsPerDof; ++j) {
    for (int i = 0; i < kDof; ++i) n += bounds.lower[j][i] < bounds.upper[j][i] ? 1 : 0;
  }
  return n;
}

int TuneOptions::EffectiveDualLanes() const noexcept {
  if (dual_lanes) return *dual_lanes;
  const int n = FreeVariables();
  return n <= 8 ? 8 : n <= 16 ? 16 : 32;
}

HessianMethod TuneOptions::EffectiveHessian() const noexcept {
  if (!hessian) return HessianMethod::kLbfgs;
  return *hessian;
}

void TuneOptions::Validate() const {
  RequireMargin("--margin", margins.eigen);
  RequireMargin("--margin", margins.gain_condition);
  RequireMargin("--margin", margins.lemma4);
  RequireMargin("--margin", margins.m);
  scenario.Validate();
  verify.Validate();
  start.Validate();
  reference.Validate();
  for (int j = 0; j < kGainsPerDof; ++j) {
    for (int i = 0; i < kDof; ++i) {
      const std::string field = std::string("bounds.") + kGainKindNames[static_cast<std::size_t>(j)] + "[" + std::to_string(i) + "]";
      if (!(std::isfinite(bounds.lower[j][i]) && bounds.lower[j][i] > 0.0 && std::isfinite(bounds.upper[j][i]) &&
            bounds.upper[j][i] >= bounds.lower[j][i])) {
        throw InputError(field, FormatValue(bounds.lower[j][i]) + ".." + FormatValue(bounds.upper[j][i]),
                         "finite bounds 0 < lower ≤ upper");
      }
    }
  }
  if (!(std::isfinite(bounds.m_upper) && bounds.m_upper > 2.0 + margins.m)) {
    throw InputError("bounds.m_upper", FormatValue(bounds.m_upper), "a number > 2 + margin");
  }
  if (free_m && !(start.m <= bounds.m_upper)) {
    throw InputError("start.m", FormatValue(start.m), "m ≤ bounds.m_upper");
  }
  if (max_time && !(std::isfinite(*max_time) && *max_time > 0.0 && *max_time <= 1e6)) {
    throw InputError("--max-time", FormatValue(*max_time), "a number of seconds in (0, 1e6]");
  }
  if (max_iter && (*max_iter < 0 || *max_iter > 100000)) {
    throw InputError("--max-iter", std::to_string(*max_iter), "an integer in [0, 100000]");
  }
  if (!(std::isfinite(rmse_limit) && rmse_limit > 0.0)) {
    throw InputError("rmse_limit", FormatValue(rmse_limit), "a positive ratio");
  }
  if (thrust_fraction && !(std::isfinite(*thrust_fraction) && *thrust_fraction > 0.0 && *thrust_fraction <= 1.0)) {
    throw InputError("--thrust-fraction", FormatValue(*thrust_fraction), "a fraction in (0, 1]");
  }
  if (threads < 1 || threads > 64) throw InputError("--threads", std::to_string(threads), "an integer in [1, 64]");
  if (!(std::isfinite(fd_step) && fd_step > 0.0 && fd_step <= 0.1)) {
    throw InputError("fd_step", FormatValue(fd_step), "a step in (0, 0.1]");
  }
  // The exact gradient differentiates the loop without observer and noise (docs/tuning.md "Exact gradient").
  if (objective == Objective::kTracking && gradient == GradientMethod::kExact &&
      EffectiveGradient() != GradientMethod::kExact) {
    throw InputError("--gradient", "exact",
                     "central or forward for scenario " + scenario.name +
                         " (exact needs a scenario with observer none and no measurement noise)");
  }
  if (smoothing) {
    const TrackingSmoothing& sm = *smoothing;
    const auto width = [](const char* field, double v, double hi) {
      if (!(std::isfinite(v) && v >= 0.0 && v <= hi)) {
        throw InputError(field, FormatValue(v), "0 (exact) or a width in (0, " + FormatValue(hi) + "]");
      }
    };
    width("--smoothing", sm.epsilon, 1.0);
    width("--smooth-clip", sm.clip_width, 1000.0);
    width("--smooth-tv", sm.tv_delta, 1000.0);
    width("--smooth-excess", sm.excess_width, 1000.0);
    // The surrogate is the tuner's own loop: no observer, no measurement noise (docs/tuning.md "Smooth surrogate").
    if (objective == Objective::kTracking && sm.active() && !EffectiveSmoothing().active()) {
      throw InputError("--smoothing", FormatValue(sm.epsilon),
                       "0 for scenario " + scenario.name + " (the smooth surrogate needs observer none and no "
                       "measurement noise)");
    }
  }
  if (dual_lanes && *dual_lanes != 8 && *dual_lanes != 16 && *dual_lanes != 32) {
    throw InputError("dual_lanes", std::to_string(*dual_lanes), "8, 16 or 32");
  }
  // The Gauss-Newton Hessian comes from the exact gradient's Dual run, all free variables in one run; the
  // differenced Hessian from one such run per free variable (docs/tuning.md "Gauss-Newton Hessian", "Differenced
  // exact gradient").
  if (hessian && *hessian != HessianMethod::kLbfgs) {
    const char* name = ToString(*hessian);
    if (objective != Objective::kTracking) {
      throw InputError("--hessian", name,
                       std::string("lbfgs for objective ") + ToString(objective) + " (" + name + ": tracking only)");
    }
    if (EffectiveGradient() != GradientMethod::kExact) {
      throw InputError("--hessian", name,
                       std::string("lbfgs with --gradient ") + ToString(EffectiveGradient()) + " (" + name +
                           " needs --gradient exact)");
    }
    if (FreeVariables() > EffectiveDualLanes()) {
      throw InputError("--hessian", name,
                       "lbfgs for " + std::to_string(FreeVariables()) + " free variables in Dual runs of " +
                           std::to_string(EffectiveDualLanes()) + " lanes (" + name +
                           " needs all of them in one run)");
    }
  }
  if (!(std::isfinite(tol) && tol > 0.0) || !(std::isfinite(constr_viol_tol) && constr_viol_tol > 0.0)) {
    throw InputError("tol", FormatValue(tol), "positive tolerances");
  }
  if (!(weights.saturation_width > 0.0 && weights.position >= 0.0 && weights.angle >= 0.0 &&
        weights.convergence >= 0.0 && weights.chattering >= 0.0 && weights.saturation >= 0.0)) {
    throw InputError("weights", "", "non-negative weights and a positive saturation width");
  }
}

Eigen::VectorXd VariablesOf(const control::FstsmcGains& gains) {
  Eigen::VectorXd x(kVariables);
  for (int i = 0; i < kDof; ++i) {
    for (int j = 0; j < kGainsPerDof; ++j) x[kGainsPerDof * i + j] = std::log(GainVector(gains, j)[i]);
  }
  x[kMIndex] = gains.m;
  return x;
}

control::FstsmcGains GainsOf(const Eigen::VectorXd& x, const control::FstsmcGains& base) {
  control::FstsmcGains g = base;
  for (int i = 0; i < kDof; ++i) {
    for (int j = 0; j < kGainsPerDof; ++j) GainVector(g, j)[i] = std::exp(x[kGainsPerDof * i + j]);
  }
  g.m = x[kMIndex];
  return g;
}

control::FstsmcGains ReturnedGainsOf(const Eigen::VectorXd& x, const TuneOptions& options) {
  control::FstsmcGains g = GainsOf(x, options.start);
  for (int j = 0; j < kGainsPerDof; ++j) {
    for (int i = 0; i < kDof; ++i) {
      if (options.bounds.lower[j][i] == options.bounds.upper[j][i]) GainVector(g, j)[i] = options.bounds.lower[j][i];
    }
  }
  return g;
}

// The pieces shared with the robust and PSO solvers (src/tune/setup.hpp).

ProblemSetup BaseSetup(const TuneOptions& o, double m_fixed) {
  ProblemSetup s;
  s.constraints = o.constraints;
  s.margins = o.margins;
  s.assumptions = o.verify.assumptions;
  s.x_lower.resize(kVariables);
  s.x_upper.resize(kVariables);
  for (int i = 0; i < kDof; ++i) {
    for (int j = 0; j < kGainsPerDof; ++j) {
      s.x_lower[kGainsPerDof * i + j] = std::log(o.bounds.lower[j][i]);
      s.x_upper[kGainsPerDof * i + j] = std::log(o.bounds.upper[j][i]);
    }
  }
  if (o.free_m) {
    s.x_lower[kMIndex] = 2.0 + o.margins.m;
    s.x_upper[kMIndex] = o.bounds.m_upper;
  } else {
    s.x_lower[kMIndex] = m_fixed;
    s.x_upper[kMIndex] = m_fixed;
  }
  InitialTrackingError(o.scenario, &s.e0, &s.e0_dot);
  s.weights = o.weights;
  s.fd_step = o.fd_step;
  s.threads = o.threads;
  s.dual_lanes = o.EffectiveDualLanes();
  s.gradient = o.EffectiveGradient();
  s.gauss_newton = o.objective == Objective::kTracking && o.EffectiveHessian() == HessianMethod::kGaussNewton;
  s.hessian_differences =
      o.objective == Objective::kTracking && o.EffectiveHessian() == HessianMethod::kDifferences;
  s.base = o.start;
  return s;
}

SolveSettings Settings(const TuneOptions& o, Objective objective, bool projection,
                       std::chrono::steady_clock::time_point run_start) {
  SolveSettings st;
  st.run_start = run_start;
  if (o.max_time) {
    st.deadline = run_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                  std::chrono::duration<double>(*o.max_time));
  }
  st.max_iter = projection ? 200 : o.max_iter.value_or(objective == Objective::kTracking ? 40 : 500);
  st.tol = objective == Objective::kTracking ? std::max(o.tol, 1e-5) : o.tol;
  st.acceptable_tol = objective == Objective::kTracking ? std::max(100.0 * st.tol, 1e-3) : 100.0 * st.tol;
  st.constr_viol_tol = o.constr_viol_tol;
  st.projection = projection;
  st.print_level = o.ipopt_print_level;
  // The exact gradient of the smooth surrogate: a longer quasi-Newton memory (measured, docs/tuning.md
  // "Convergence"); the differences keep Ipopt's default.
  if (objective == Objective::kTracking && o.EffectiveGradient() == GradientMethod::kExact) st.lbfgs_history = 30;
  // The Gauss-Newton Hessian of the main tracking solve (docs/tuning.md "Gauss-Newton Hessian").
  st.exact_hessian = objective == Objective::kTracking && !projection &&
                     o.EffectiveHessian() != HessianMethod::kLbfgs;
  return st;
}

/// Builds the tracking evaluator of o.scenario into *tracking, points the setup at it and simulates the reference
/// gains once: the terms every tracking objective value is normalised by.
/// @throws InputError when the reference gains' run fails (there is nothing to normalise by).
TrackingTerms AttachTracking(const TuneOptions& o, std::optional<TrackingEvaluator>* tracking, ProblemSetup* s) {
  tracking->emplace(o.scenario, o.weights, o.vehicle, o.layout);
  s->tracking = &**tracking;
  const std::optional<TrackingTerms> exact = (*tracking)->SimulateExact(o.reference);
  if (!exact) throw InputError("reference", "gains", "reference gains whose tracking run succeeds");
  s->tracking_reference_exact = *exact;
  // The smooth surrogate Ipopt sees (docs/tuning.md "Smooth surrogate"), normalised by its own reference run.
  (*tracking)->SetSmoothing(o.EffectiveSmoothing(), o.reference);
  const std::optional<TrackingTerms> ref =
      (*tracking)->smoothing().active() ? (*tracking)->Simulate(o.reference) : exact;
  if (!ref) throw InputError("reference", "gains", "reference gains whose tracking run succeeds");
  s->tracking_reference = *ref;
  return *ref;
}

/// Certify mode's assumptions for a controller-only gains file, as `uuvsmc verify` derives them without an
/// observer (docs/certify.md "Assumptions"): Y = 0.05 (the paper's reading, assumed), |s(0)| of the scenario's
/// initial state with v̂_f(0) = 0, z(0) = 0, κ fraction ½. Theorem 2's verdict does not depend on them (only T₃ and
/// the ultimate bound do).
verify::CertifyAssumptions CertifyAssumptionsOf(const TuneOptions& o, const control::FstsmcGains& gains) {
  verify::CertifyAssumptions a;
  Vector6 e0;
  Vector6 e0_dot;
  InitialTrackingError(o.scenario, &e0, &e0_dot);
  a.gamma_dot_bound = Vector6::Constant(verify::kDefaultGammaDotBoundWithoutObserver);
  a.s0_bound = (e0_dot + gains.C.cwiseProduct(e0)).cwiseAbs();
  a.z0_bound = Vector6::Zero();
  a.lipschitz = o.verify.assumptions.lipschitz;
  a.provenance = {"xdot2_bound: not used (no observer)",
                  "e2_initial: not used (no observer)",
                  "angular_rate_bound: not used (no observer)",
                  "lipschitz: reported, not used",
                  "lambda: default, not used",
                  "sgn_integral_bound: default, not used",
                  "gamma_dot_bound = 0.05 (all 6): assumed, the paper's reading (no observer)",
                  "s0_bound: |s(0)| of scenario " + o.scenario.name + "'s initial state",
                  "z0_bound = 0 (all 6): the controller's integral state starts at 0",
                  "kappa_fraction = 0.5: default"};
  return a;
}

/// Certify mode's Theorem 2 without simulations and inverse margins: the verdict and certificates only (the split
/// search on, as `uuvsmc verify`).
verify::CertifyOptions CertifyCheckOptions() {
  verify::CertifyOptions c;
  c.theorem2.simulate = false;
  c.inverse_margins = false;
  return c;
}

namespace {

std::string G6(double x) { return fmt::format("{:.6g}", x); }

/// Fills result->passed and result->failed (TuneResult): the outcome, the performance rows of a tracking tune
/// re-evaluated on a fresh simulation of the returned gains, and the final verify.
void RecordChecks(const TuneOptions& o, GainProblem& problem, TuneResult* r) {
  const auto add = [r](bool holds, std::string text) { (holds ? r->passed : r->failed).push_back(std::move(text)); };
  RecordOutcomeCheck("ipopt", r);
  // The re-check runs the exact loop (the registry's dispatch with the real controller and clip), whatever
  // surrogate the solve saw (docs/tuning.md "Smooth surrogate").
  std::optional<TrackingTerms> exact;
  if (problem.setup().objective == Objective::kTracking && problem.setup().tracking != nullptr) {
    exact = problem.setup().tracking->SimulateExact(r->gains);
    if (problem.setup().tracking->smoothing().active()) {
      r->tracking_reference_exact = problem.setup().tracking_reference_exact;
      r->tracking_final_exact = exact;
      if (exact) {
        r->objective_final_exact = TrackingCost(*exact, problem.setup().tracking_reference_exact, o.weights);
      }
    }
  }
  if (problem.performance_rows() > 0) {
    const std::optional<TrackingTerms>& terms = exact;
    const double saturation_limit = o.thrust_fraction.value_or(problem.setup().tracking_reference_exact.smooth_saturation);
    if (!terms) {
      add(false, "tracking constraints: the re-simulation of the returned gains failed");
    } else {
      const Eigen::Vector4d v = GainProblem::PerformanceValues(*terms, problem.setup().tracking_reference_exact,
                                                               o.rmse_limit, saturation_limit);
      r->performance_recheck = v;
      const TrackingTerms& ref = problem.setup().tracking_reference_exact;
      static constexpr const char* kAxis[3] = {"x", "y", "z"};
      for (int i = 0; i < 3; ++i) {
        add(v[i] >= 0.0, std::string("tracking constraint RMSE ") + kAxis[i] + " (re-simulated): " +
                             G6(terms->rmse[i]) + (v[i] >= 0.0 ? " <= " : " > ") +
                             G6(o.rmse_limit) + " x " + G6(ref.rmse[i]) + " m");
      }
      add(v[3] >= 0.0, std::string("tracking constraint saturation (re-simulated): smooth fraction ") +
                           G6(terms->smooth_saturation) + (v[3] >= 0.0 ? " <= " : " > ") +
                           G6(saturation_limit));
    }
  }
  RecordVerifyCheck(o, r);
}

}  // namespace

void AttachObjective(const TuneOptions& o, const Eigen::VectorXd& x0, ProblemSetup* s,
                     std::optional<TrackingEvaluator>* tracking, TuneResult* result) {
  if (o.objective == Objective::kBound) {  // C held at the start's value
    for (int i = 0; i < kDof; ++i) s->x_lower[kGainsPerDof * i] = s->x_upper[kGainsPerDof * i] = x0[kGainsPerDof * i];
  }
  s->objective = o.objective;
  s->x_start = x0;
  s->x_reference = VariablesOf(o.reference);
  if (o.objective == Objective::kTracking) {
    const TrackingTerms ref = AttachTracking(o, tracking, s);
    result->tracking_reference = ref;
    result->smoothing = (*tracking)->smoothing();
    s->performance_constraints = o.performance_constraints;
    s->rmse_limit = o.rmse_limit;
    s->saturation_limit = o.thrust_fraction.value_or(ref.smooth_saturation);
    if ((*tracking)->smoothing().active()) {
      // The surrogate's rows are tightened by kSurrogateRowMargin so that the exact loop's re-check, whose values
      // differ from the surrogate's by less (measured: ~1e-5 relative at an active row), holds at an optimum where a
      // row is active (docs/tuning.md "Smooth surrogate").
      s->rmse_limit *= 1.0 - kSurrogateRowMargin;
      s->saturation_limit *= 1.0 - kSurrogateRowMargin;
    }
  }
}

void VerifyReturnedGains(const TuneOptions& o, TuneResult* r) {
  verify::VerifyOptions vo;  // `uuvsmc verify --mode audit`'s, with the assumptions the constraints used
  vo.assumptions = o.verify.assumptions;
  vo.scope = verify::VerifyScope::kController;
  r->verification = verify::RunVerification(r->gains, observer::EshsmoGains{}, vo);
  if (o.constraints == ConstraintSet::kCertify) {
    r->certification =
        verify::RunCertify(r->gains, std::nullopt, CertifyAssumptionsOf(o, r->gains), CertifyCheckOptions());
    r->verified = r->certification.verdict == verify::Verdict::kProven;
  } else {
    r->verified = r->verification.all_hold;
  }
}

void RecordOutcomeCheck(const char* label, TuneResult* r) {
  (r->outcome == Outcome::kConverged ? r->passed : r->failed)
      .push_back(std::string(label) + ": " + ToString(r->outcome) + " (" + r->outcome_reason + "; " +
                 r->ipopt_status_text + " after " + std::to_string(r->iterations) + " iterations)");
}

void RecordVerifyCheck(const TuneOptions& o, TuneResult* r) {
  const auto add = [r](bool holds, std::string text) { (holds ? r->passed : r->failed).push_back(std::move(text)); };
  if (o.constraints == ConstraintSet::kCertify) {
    add(r->verified, std::string("verify (certify mode): Theorem 2 ") + verify::ToString(r->certification.verdict));
  } else {
    int required = 0;
    for (const verify::Check& c : r->verification.checks) required += c.required ? 1 : 0;
    const std::size_t failing = verify::FailingRequiredChecks(r->verification.checks).size();
    add(r->verified, "verify (audit mode, controller scope): " +
                         (failing == 0 ? "all " + std::to_string(required) + " required checks hold"
                                       : std::to_string(failing) + " of " + std::to_string(required) +
                                             " required checks fail"));
  }
}

TuneResult Tune(const TuneOptions& options, const ProgressCallback& progress) {
  options.Validate();
  const auto t0 = std::chrono::steady_clock::now();
  TuneResult result;
  const double m_fixed = options.start.m;
  if (!options.free_m && !(m_fixed > 2.0 + options.margins.m)) {
    throw InputError("start.m", FormatValue(m_fixed), "m > 2 + margin (m is fixed; use --free-m to move it)");
  }
  ProblemSetup base = BaseSetup(options, m_fixed);
  Eigen::VectorXd x = Clip(VariablesOf(options.start), base.x_lower, base.x_upper);

  // 1. Projection: the nearest feasible point to the start in the log-gains (analytic, cheap). Ipopt starts it
  //    from a point known to be feasible with wide slack for every margin ≤ 0.01 (K₁ = K₂ = K₃ = 1, K₄ = 10, the
  //    start's C and m; docs/tuning.md), so that every iterate stays near the feasible set.
  //    With ConstraintSet::kCertify there are no analytic rows: the start clipped into the bounds is feasible.
  if (options.project_start && options.constraints == ConstraintSet::kAudit) {
    ProblemSetup p = base;
    p.objective = Objective::kProjection;
    p.x_reference = x;
    control::FstsmcGains safe = options.start;
    safe.K1.setConstant(1.0);
    safe.K2.setConstant(1.0);
    safe.K3.setConstant(1.0);
    safe.K4.setConstant(10.0);
    p.x_start = Clip(VariablesOf(safe), base.x_lower, base.x_upper);
    GainProblem problem(p);
    const SolveOutcome out = SolveWithIpopt(&problem, Settings(options, Objective::kProjection, true, t0), progress);
    result.projection_iterations = out.iterations;
    result.time_limit_hit = out.time_limit_hit;
    result.evaluations += problem.evaluations();
    result.history.insert(result.history.end(), out.history.begin(), out.history.end());
    x = out.x;
  }
  result.start = ReturnedGainsOf(x, options);

  // 2. The objective. For kBound, C is held at the start's value: T₃ measures only the reaching phase of s and
  //    falls monotonically as C → 0 (s(0) = ė(0) + C e(0) shrinks), while the sliding phase e → 0 at rate C,
  //    which the bound does not see, slows down (docs/tuning.md).
  ProblemSetup s = base;
  std::optional<TrackingEvaluator> tracking;
  AttachObjective(options, x, &s, &tracking, &result);
  GainProblem problem(s);
  {
    double f0 = 0.0;
    result.objective_start = problem.Objective(x, &f0) ? f0 : std::numeric_limits<double>::quiet_NaN();
    if (tracking) result.tracking_start = problem.last_terms();
  }
  const SolveOutcome out = SolveWithIpopt(&problem, Settings(options, options.objective, false, t0), progress);
  result.ipopt_status = out.status;
  result.ipopt_status_text = out.status_text;
  result.time_limit_hit = result.time_limit_hit || out.time_limit_hit;
  {
    const StatusOutcome c = ClassifyIpoptStatus(out.status, out.time_limit_hit);
    result.outcome = c.outcome;
    result.outcome_reason = c.reason;
  }
  result.iterations = out.iterations;
  result.history.insert(result.history.end(), out.history.begin(), out.history.end());
  // The returned point: Ipopt's when it converged, else the evaluated point with the lowest objective among the
  // feasible ones (with finite-difference gradients the iterates need not settle on a feasible point
  // within max_iter, and every evaluation is a candidate). Ipopt's own point if none was feasible.
  Eigen::VectorXd x_final = out.x;
  result.returned_best_feasible = false;
  {
    double f = 0.0;
    result.objective_final = problem.Objective(out.x, &f) ? f : std::numeric_limits<double>::quiet_NaN();
    if (tracking) result.tracking_final = problem.last_terms();
  }
  // A converged run returns Ipopt's point, the one that meets the tolerance (a line-search trial with a lower
  // objective is not a KKT point); the best feasible evaluated point is for the runs that did not converge.
  if (const auto& best = problem.best_feasible();
      result.outcome != Outcome::kConverged && best && !(best->x == out.x)) {
    x_final = best->x;
    result.objective_final = best->f;
    result.tracking_final = best->terms;
    result.returned_best_feasible = true;
  }
  result.gains = ReturnedGainsOf(x_final, options);
  result.evaluations += problem.evaluations();
  result.hessian_evaluations = problem.hessian_calls();
  result.hessian_reruns = problem.hessian_reruns();
  result.constraints = ReportConstraints(x_final, options.margins, options.verify.assumptions);

  // 3. Trust, then verify: the returned point against verify's own checks. Audit mode (controller scope, interval
  //    certificate) always, for the report; the final check is certify mode's Theorem 2 for kCertify.
  VerifyReturnedGains(options, &result);
  RecordChecks(options, problem, &result);
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

DerivativeCheck RunIpoptDerivativeCheck(const TuneOptions& options, const control::FstsmcGains& at,
                                        double perturbation, double tolerance) {
  options.Validate();
  ProblemSetup s = BaseSetup(options, at.m);
  if (options.free_m) {
    s.x_lower[kMIndex] = 2.0 + options.margins.m;
    s.x_upper[kMIndex] = options.bounds.m_upper;
  }
  s.objective = options.objective;
  s.x_start = VariablesOf(at);
  s.x_reference = VariablesOf(options.reference);
  std::optional<TrackingEvaluator> tracking;
  if (options.objective == Objective::kTracking) {
    AttachTracking(options, &tracking, &s);
  }
  GainProblem problem(s);
  SolveSettings st;
  st.derivative_test = true;
  st.derivative_test_perturbation = perturbation;
  st.derivative_test_tol = tolerance;
  const SolveOutcome out = SolveWithIpopt(&problem, st, {});
  DerivativeCheck c;
  c.report = out.journal;
  c.no_errors_line = out.journal.find("No errors detected by derivative checker.") != std::string::npos;
  if (out.journal.find("Starting derivative checker") != std::string::npos) {
    c.errors = 0;
    std::size_t pos = 0;
    while ((pos = out.journal.find('\n', pos)) != std::string::npos) {
      ++pos;
      if (pos < out.journal.size() && out.journal[pos] == '*') ++c.errors;
    }
  }
  return c;
}

}  // namespace uuvsmc::tune
