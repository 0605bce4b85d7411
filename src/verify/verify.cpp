// The verification report of docs/verification.md: the check catalogues (observer_checks.cpp,
// controller_checks.cpp) in scope, the verdicts over them (all_hold, Theorems 1 and 2), and the convergence-time
// bounds with their comparison against simulation.
#include "uuvsmc/verify/verify.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "checks.hpp"
#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/verify/matrices.hpp"

namespace uuvsmc::verify {

namespace {

using detail::G;
using detail::kNaN;

// ---------------------------------------------------------------------------------------------------------------
// Bounds and simulation

BoundReport MakeBoundReport(const char* id, std::optional<int> dof, const char* lemma, const char* equation,
                            const TimeBound& bound, double printed, const char* note) {
  BoundReport r;
  r.id = id;
  r.dof = dof;
  r.lemma = lemma;
  r.equation = equation;
  r.bound = bound;
  r.printed = printed;
  r.simulation_note = note;
  return r;
}

std::vector<ReducedLoopState> ReducedLoopSpread(double s0, double z0) {
  const double a = std::max(std::abs(s0), 0.1);
  return {{s0, z0}, {a, 0.0}, {-a, 0.0}, {0.1 * a, 0.0}, {0.0, a}, {0.0, -a}, {a, -a}, {-a, a}};
}

double ReducedLoopStep(const DofGains& g, double dt_max) {
  // RK4 is stable for |λ|Δt ≲ 2.8; the linear part of (44) has |λ| ≤ k₂ + √k₄. Keep |λ|Δt ≤ 0.2.
  const double fast = std::max({g.k2 + std::sqrt(std::max(g.k4, 0.0)), g.k1, 1e-12});
  return std::min(dt_max, 0.2 / fast);
}

}  // namespace

namespace {

/// A required check counts as holding when its verdict holds and the interval re-check neither contradicts it nor
/// leaves it open.
bool CountsAsHolding(const Check& c) noexcept {
  return c.holds && c.certificate != Certificate::kDisagree && c.certificate != Certificate::kUndecided;
}

}  // namespace

bool AllRequiredHold(const std::vector<Check>& checks) noexcept {
  for (const Check& c : checks) {
    if (c.required && !CountsAsHolding(c)) return false;
  }
  return true;
}

std::vector<const Check*> FailingRequiredChecks(const std::vector<Check>& checks) {
  std::vector<const Check*> failing;
  for (const Check& c : checks) {
    if (c.required && !CountsAsHolding(c)) failing.push_back(&c);
  }
  return failing;
}

void VerifyOptions::Validate() const {
  const BoundAssumptions& a = assumptions;
  const auto require = [](const char* field, double x, bool ok, const char* allowed) {
    if (!(std::isfinite(x) && ok)) throw InputError(field, FormatValue(x), allowed);
  };
  require("verify.assumptions.weights.lambda1", a.weights.lambda1, a.weights.lambda1 > 0.0, "a positive weight");
  require("verify.assumptions.weights.lambda2", a.weights.lambda2, a.weights.lambda2 > 0.0, "a positive weight");
  require("verify.assumptions.lipschitz", a.lipschitz, a.lipschitz >= 0.0, "a Lipschitz constant >= 0");
  require("verify.assumptions.xdot2_bound", a.xdot2_bound, a.xdot2_bound >= 0.0, "a bound >= 0");
  require("verify.assumptions.sgn_integral_bound", a.sgn_integral_bound, a.sgn_integral_bound >= 0.0,
          "a bound >= 0 (s)");
  require("verify.assumptions.e2_bound_assumed", a.e2_bound_assumed, a.e2_bound_assumed >= 0.0, "a bound >= 0");
  require("verify.assumptions.gamma_dot_bound", a.gamma_dot_bound, a.gamma_dot_bound >= 0.0, "a bound >= 0");
  require("verify.assumptions.kappa_fraction", a.kappa_fraction, a.kappa_fraction > 0.0 && a.kappa_fraction < 1.0,
          "a fraction in (0, 1)");
  require("verify.identity_rel_tolerance", identity_rel_tolerance,
          identity_rel_tolerance > 0.0 && identity_rel_tolerance < 1.0, "a relative tolerance in (0, 1)");
  require("verify.reduced_loop_dt", reduced_loop_dt, reduced_loop_dt > 0.0 && reduced_loop_dt <= 0.1,
          "a step in (0, 0.1] s");
  const auto finite = [](const char* field, const auto& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      if (!std::isfinite(v[i])) {
        throw InputError(std::string(field) + "[" + std::to_string(i) + "]", FormatValue(v[i]), "a finite number");
      }
    }
  };
  finite("verify.initial.observer_e1", initial.observer_e1);
  finite("verify.initial.observer_e2", initial.observer_e2);
  finite("verify.initial.tracking_error", initial.tracking_error);
  finite("verify.initial.tracking_error_rate", initial.tracking_error_rate);
  finite("verify.initial.z", initial.z);
}

bool AllRequiredHoldWithPrefix(const std::vector<Check>& checks, const std::vector<std::string>& prefixes) {
  std::vector<Check> selected;
  for (const Check& c : checks) {
    for (const std::string& p : prefixes) {
      if (c.id.compare(0, p.size(), p) == 0) {
        selected.push_back(c);
        break;
      }
    }
  }
  return AllRequiredHold(selected);
}

const Check* FindCheck(const std::vector<Check>& checks, const std::string& id, std::optional<int> dof) noexcept {
  for (const Check& c : checks) {
    if (c.id == id && (!dof || c.dof == dof)) return &c;
  }
  return nullptr;
}

std::vector<Check> VerifyGains(const control::FstsmcGains& controller, const observer::EshsmoGains& observer,
                               const VerifyOptions& options) {
  options.Validate();
  std::vector<Check> checks;
  if (options.scope == VerifyScope::kFull) detail::ObserverChecks(observer, options, &checks);
  detail::ControllerChecks(controller, options, &checks);
  return checks;
}

VerifyReport RunVerification(const control::FstsmcGains& controller, const observer::EshsmoGains& observer,
                             const VerifyOptions& options) {
  VerifyReport report;
  report.scope = options.scope;
  report.checks = VerifyGains(controller, observer, options);
  report.all_hold = AllRequiredHold(report.checks);
  const bool full = options.scope == VerifyScope::kFull;
  report.theorem1_hold = full && AllRequiredHoldWithPrefix(report.checks, {"observer.", "lemma2."});
  report.theorem2_hold = AllRequiredHoldWithPrefix(report.checks, {"controller.", "lemma4."});
  const BoundAssumptions& as = options.assumptions;
  const TimeBounds tb = ComputeTimeBounds(controller, observer, as, options.initial);

  if (full) {
    report.bounds.push_back(MakeBoundReport("T0", std::nullopt, "Lemma 2", "(26)", tb.t0, tb.t0_printed,
                                            "e enters Q₀ = {V₀ < (c₀/κ₀)²}; checked against its comparison ODE "
                                            "(tests), not simulated"));
    report.bounds.push_back(MakeBoundReport("T1", std::nullopt, "Lemma 3", "(29)", tb.t1, kNaN,
                                            "e₁ = 0 from Q₀ (the proof's chain); see T1_assumed_e2 for simulation"));
    report.bounds.push_back(MakeBoundReport("T2", std::nullopt, "Lemma 2", "(33)", tb.t2, tb.t2_printed,
                                            "e′ enters Q₂ = {V₂ < (c₂/κ₂)²} after e₁ = 0; simulated with "
                                            "T1_assumed_e2"));

    // Observer error channel (13) with the assumed ē: T₁ (Lemma 3) and T₂ (Lemma 2 on (31)).
    {
      const ObserverConstants k = ComputeObserverConstants(observer, as, kObserverChannels);
      double v1 = 0.0;
      for (int i = 0; i < kObserverChannels; ++i) {
        v1 += k.p11_max * options.initial.observer_e1[i] * options.initial.observer_e1[i];
      }
      BoundReport r = MakeBoundReport("T1_assumed_e2", std::nullopt, "Lemma 3", "(29)",
                                      Lemma3Time(k.b1, k.c1_assumed, 0.5, v1), kNaN, "");
      if (options.simulate_bounds && r.bound.defined()) {
        ObserverChannelOptions o;
        o.e2_bound = as.e2_bound_assumed;
        o.lipschitz = as.lipschitz;
        o.xdot2_amplitude = as.xdot2_bound;
        o.kappa_fraction = as.kappa_fraction;
        const double a = 0.02 * std::max(as.e2_bound_assumed, 1e-3);
        const double b = 0.25 * as.e2_bound_assumed;
        const std::vector<Vector2> spread{Vector2(a, 0.0), Vector2(-a, 0.0), Vector2(a, b), Vector2(-a, -b),
                                          Vector2(2.0 * a, -b), Vector2(-2.0 * a, b)};
        const std::vector<ObserverChannelRun> runs = CompareObserverChannelWithBounds(observer, o, spread);
        r.simulated = true;
        int valid = 0, violated = 0;
        for (const ObserverChannelRun& run : runs) {
          if (!run.e2_assumption_held) continue;
          ++valid;
          if (!(std::isfinite(run.t1_measured) && run.t1_measured <= run.t1_bound)) ++violated;
          r.max_ratio = std::max(r.max_ratio, run.t1_ratio);
          if (std::isfinite(run.t2_bound)) r.max_ratio = std::max(r.max_ratio, run.t2_ratio);
        }
        r.runs = valid;
        r.all_within = valid > 0 && violated == 0;
        r.simulation_note = fmt::format(
            "one channel of (13), f_e1 = L_k e₁, ẋ₂ = M_D sin t, RK4 Δt = {} s; {} of {} runs kept |e₂| ≤ ē on the "
            "reaching phase (the hypothesis) and count; max ratio covers T₁ and, after reaching, T₂",
            G(o.dt), valid, runs.size());
      } else if (options.simulate_bounds) {
        r.simulation_note = "not run: the bound is not defined";
      }
      report.bounds.push_back(std::move(r));
    }
  }

  for (int i = 0; i < kDof; ++i) {
    BoundReport r = MakeBoundReport("T3", i, "Lemma 4 (corrected)", "(53)", tb.t3[i], tb.t3_lemma4_printed[i], "");
    if (options.simulate_bounds && tb.t3[i].defined()) {
      const DofGains g = DofOf(controller, i);
      const ControllerConstants k = ComputeControllerConstants(g, as);
      const double s0 = options.initial.tracking_error_rate[i] + g.c * options.initial.tracking_error[i];
      const double dt = ReducedLoopStep(g, options.reduced_loop_dt);
      const std::vector<ReducedLoopRun> runs =
          CompareReducedLoopWithBound(g, k, as.gamma_dot_bound, ReducedLoopSpread(s0, options.initial.z[i]),
                                      {GammaDotProfile::kZero, GammaDotProfile::kSine}, dt);
      r.simulated = true;
      r.runs = static_cast<int>(runs.size());
      r.all_within = !runs.empty();
      double skipped_bound = 0.0;  // the largest bound of a run cut off by the step budget
      for (const ReducedLoopRun& run : runs) {
        r.all_within = r.all_within && run.within_bound;
        if (!run.evaluated) {
          ++r.not_evaluated;
          skipped_bound = std::max(skipped_bound, run.bound);
        }
        if (std::isfinite(run.ratio)) r.max_ratio = std::max(r.max_ratio, run.ratio);
      }
      r.simulation_note = fmt::format("reduced loop (44), RK4 Δt = {} s, 8 initial states × Γ̇ ∈ {{0, Y sin t}}",
                                      G(dt));
      if (r.not_evaluated > 0) {
        r.simulation_note += fmt::format(
            "; {} of {} runs not evaluated: their bounds (up to {} s, {} steps) are over the budget of {} steps "
            "per run, and they had not met the target when it ran out ({} s simulated)",
            r.not_evaluated, runs.size(), G(skipped_bound), G(std::ceil(skipped_bound / dt) + 2.0),
            kMaxReducedLoopSteps, G(static_cast<double>(kMaxReducedLoopSteps) * dt));
      }
    } else if (options.simulate_bounds) {
      r.simulation_note = "not run: the bound is not defined";
    }
    report.bounds.push_back(std::move(r));
  }
  return report;
}

}  // namespace uuvsmc::verify
