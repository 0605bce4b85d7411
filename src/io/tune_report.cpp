// The text report of `uuvsmc tune` (docs/tuning.md).
#include "uuvsmc/io/tune_report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "uuvsmc/core/types.hpp"
#include "uuvsmc/verify/check.hpp"

namespace uuvsmc::io {

namespace {

std::string G(double x) { return fmt::format("{:.6g}", x); }

std::string Row(const char* name, const Vector6& v) {
  return fmt::format("  {:<3} [{}, {}, {}, {}, {}, {}]\n", name, G(v[0]), G(v[1]), G(v[2]), G(v[3]), G(v[4]),
                     G(v[5]));
}

std::string GainsText(const control::FstsmcGains& g) {
  return fmt::format("  m   {}\n", G(g.m)) + Row("C", g.C) + Row("K1", g.K1) + Row("K2", g.K2) + Row("K3", g.K3) +
         Row("K4", g.K4);
}

std::string TermsLine(const char* label, const tune::TrackingTerms& t) {
  return fmt::format("  {:<10} RMSE x,y,z [{}, {}, {}] m, φ,θ,ψ [{}, {}, {}] deg; saturation {}; chattering {} N/s\n",
                     label, G(t.rmse[0]), G(t.rmse[1]), G(t.rmse[2]), G(t.rmse[3] * 180.0 / 3.141592653589793),
                     G(t.rmse[4] * 180.0 / 3.141592653589793), G(t.rmse[5] * 180.0 / 3.141592653589793),
                     G(t.saturation_fraction), G(t.total_variation));
}

}  // namespace

std::string TuneHeaderText(const tune::TuneOptions& o) {
  // The gain kinds every DOF of which the bounds hold at one value (--fix).
  std::string fixed;
  for (int j = 0; j < tune::kGainsPerDof; ++j) {
    if ((o.bounds.lower[j].array() == o.bounds.upper[j].array()).all()) {
      fixed += (fixed.empty() ? "" : ", ") + std::string(tune::kGainKindNames[static_cast<std::size_t>(j)]);
    }
  }
  return fmt::format("uuvsmc tune: objective {}, constraints {}, scenario {}, margin {}, m {}{}\n",
                     tune::ToString(o.objective), tune::ToString(o.constraints), o.scenario.name, G(o.margins.eigen),
                     o.free_m ? "free" : "fixed at " + G(o.start.m),
                     fixed.empty() ? std::string() : "; held at the start: " + fixed);
}

std::string TuneAssumptionsText(const std::string& vehicle, const std::string& vehicle_source,
                                const tune::TuneOptions& o, const std::vector<std::string>& provenance) {
  std::string out = fmt::format("vehicle: {} ({}); scenario: {}; assumptions derived from them:\n", vehicle,
                                vehicle_source, o.scenario.name);
  for (const std::string& line : provenance) out += "  " + line + "\n";
  return out;
}

std::string TuneProgressLine(const tune::IterationInfo& i) {
  const std::string remaining = std::isnan(i.remaining_s) ? std::string("?") : fmt::format("{:.1f} s", i.remaining_s);
  return fmt::format("  {:<10} iter {:>3}/{}  objective {:>14.8g}  constraint violation {:>9.3g}  step {:>9.3g}  "
                     "elapsed {:.1f} s  remaining <= {}  evaluations {}\n",
                     i.projection ? "projection" : (i.observer ? "observer" : "solve"), i.iteration, i.max_iter,
                     i.objective, i.constraint_violation, i.step, i.elapsed_s, remaining, i.evaluations);
}

std::string TuneResultText(const tune::TuneOptions& o, const tune::TuneResult& r, bool solver_line) {
  std::string out;
  if (solver_line) {
    out += fmt::format("Ipopt: {} after {} iterations (+ {} projection iterations); {} objective evaluations{}; "
                       "wall {:.1f} s\n",
                       r.ipopt_status_text, r.iterations, r.projection_iterations, r.evaluations,
                       o.objective == tune::Objective::kTracking ? " (simulations)" : "", r.wall_time_s);
  }
  out += fmt::format("objective: start {}, final {}{}\n", G(r.objective_start), G(r.objective_final),
                     r.returned_best_feasible ? " (the best feasible evaluated point, not Ipopt's last iterate)" : "");
  if (r.tracking_reference) out += TermsLine("paper", *r.tracking_reference);
  if (r.tracking_start) out += TermsLine("start", *r.tracking_start);
  if (r.tracking_final) out += TermsLine("tuned", *r.tracking_final);
  if (r.smoothing.active()) {
    // The surrogate Ipopt optimised against the exact loop the gains are re-checked on (docs/tuning.md).
    out += fmt::format("smooth surrogate (epsilon {}, clip {} N, tv {} N, excess {} N): the terms above are the "
                       "surrogate's; on the exact loop: objective {}\n",
                       G(r.smoothing.epsilon), G(r.smoothing.clip_width), G(r.smoothing.tv_delta),
                       G(r.smoothing.excess_width), r.objective_final_exact ? G(*r.objective_final_exact) : "n/a");
    if (r.tracking_reference_exact) out += TermsLine("paper (exact loop)", *r.tracking_reference_exact);
    if (r.tracking_final_exact) out += TermsLine("tuned (exact loop)", *r.tracking_final_exact);
  }
  out += (o.constraints == tune::ConstraintSet::kCertify
              ? std::string("start (the paper's gains, clipped into the bounds: feasible, no projection):\n")
              : std::string("start (the paper's gains projected into the feasible set):\n")) +
         GainsText(r.start);
  return out + TuneReturnedGainsText(o, r);
}

std::string TuneReturnedGainsText(const tune::TuneOptions& o, const tune::TuneResult& r) {
  std::string out;
  out += (r.accepted() ? std::string("tuned gains:\n")
                       : std::string("returned gains (not accepted: see the outcome below):\n")) +
         GainsText(r.gains);
  if (o.constraints == tune::ConstraintSet::kCertify) {
    out += "constraints: none beyond the bounds (certify mode's Theorem 2 needs only K1..K4, C > 0 and m > 2)\n";
  } else {
    const int worst = r.constraints.argmin;
    out += fmt::format("smallest constraint slack (margin subtracted): {} ({}[{}])\n", G(r.constraints.min_value),
                       tune::kConstraintCheckIds[worst % tune::kConstraintsPerDof],
                       kDofNames[worst / tune::kConstraintsPerDof]);
  }
  return out;
}

std::string TuneVerifyFailureLine(const tune::TuneResult& r, const std::string& written) {
  const std::string what = written.empty() ? std::string("nothing written")
                                           : "written to " + written + " only as the best point (--write-best)";
  if (!r.certification.theorems.empty()) {
    std::string out = fmt::format("uuvsmc tune: the returned point is not proven by verify (certify mode, Theorem 2 "
                                  "{}); {}:", verify::ToString(r.certification.verdict), what);
    for (const verify::TheoremReport& t : r.certification.theorems) {
      for (const verify::Condition& c : t.conditions) {
        if (c.verdict == verify::Verdict::kProven) continue;
        out += fmt::format(" {}{} {} ({})", c.id, c.dof ? std::string("[") + kDofNames[*c.dof] + "]" : "",
                           verify::ToString(c.verdict), c.reason);
      }
    }
    return out + "\n";
  }
  std::string out = "uuvsmc tune: the returned point fails verify (audit mode, controller scope); " + what + ":";
  for (const verify::Check* c : verify::FailingRequiredChecks(r.verification.checks)) {
    out += fmt::format(" {}{} margin {} ({})", c->id, c->dof ? std::string("[") + kDofNames[*c->dof] + "]" : "",
                       G(c->margin), verify::ToString(c->certificate));
  }
  return out + "\n";
}

std::string TuneOutcomeText(const tune::TuneResult& r) {
  std::string out = fmt::format("outcome: {} ({}){}\n", tune::ToString(r.outcome), r.outcome_reason,
                                r.outcome == tune::Outcome::kConverged ? "" : ": not a converged result");
  for (const std::string& c : r.passed) out += "  holds: " + c + "\n";
  for (const std::string& c : r.failed) out += "  FAILS: " + c + "\n";
  return out;
}

std::string TuneNotAcceptedLine(const tune::TuneResult& r, const std::string& written) {
  return fmt::format("uuvsmc tune: {} ({}), {} of {} checks fail; {}\n", tune::ToString(r.outcome), r.outcome_reason,
                     r.failed.size(), r.failed.size() + r.passed.size(),
                     written.empty() ? std::string("nothing written (--write-best writes the best point)")
                                     : "the best point written to " + written + " (--write-best)");
}

std::string TuneFileHeader(const tune::TuneResult& r, const std::string& what) {
  std::string out = "# uuvsmc tune: " + what + "\n";
  out += fmt::format("# outcome: {} ({}; {})\n", tune::ToString(r.outcome), r.outcome_reason, r.ipopt_status_text);
  if (!r.accepted()) {
    out += "# NOT a verified result: written by --write-best, the best point of a run that exited with code 1\n";
    for (const std::string& c : r.failed) out += "# failed: " + c + "\n";
  }
  for (const std::string& c : r.passed) out += "# holds: " + c + "\n";
  return out;
}

std::string TuneObserverResultText(const tune::ObserverTuneResult& r) {
  const tune::ObserverQuantities q0 = tune::ObserverClosedForms(r.start);
  const tune::ObserverQuantities q = tune::ObserverClosedForms(r.gains);
  std::string out = fmt::format("Ipopt (observer): {} after {} iterations; {} objective evaluations; wall {:.1f} s\n",
                                r.ipopt_status_text, r.iterations, r.evaluations, r.wall_time_s);
  const auto gains = [](const char* label, const observer::EshsmoGains& g, const tune::ObserverQuantities& k) {
    return fmt::format("  {:<9} beta1 {}, beta2 {}, beta3 {} (mu1 {}, mu2 {}; roots -{}, -{})\n", label, G(g.beta1),
                       G(g.beta2), G(g.beta3), G(k.mu1), G(k.mu2), G(k.slow_root), G(k.fast_root));
  };
  out += "observer gains (ESHSMO; l1, l2 kept):\n" + gains("start", r.start, q0) +
         gains(r.accepted() ? "tuned" : "returned", r.gains, q);
  out += fmt::format("  sum of Y (GammaDotBound): start {}, final {}; decay floor {} 1/s; smallest row slack {}\n",
                     G(r.y_start.sum()), G(r.y_final.sum()), G(r.decay_floor),
                     G(r.constraints.size() > 0 ? r.constraints.minCoeff() : 0.0));
  out += fmt::format("outcome (observer): {} ({}){}\n", tune::ToString(r.outcome), r.outcome_reason,
                     r.outcome == tune::Outcome::kConverged ? "" : ": not a converged result");
  for (const std::string& c : r.passed) out += "  holds: " + c + "\n";
  for (const std::string& c : r.failed) out += "  FAILS: " + c + "\n";
  return out;
}

std::string TuneObserverNotAcceptedLine(const tune::ObserverTuneResult& r, const tune::TuneResult* controller,
                                        const std::string& written) {
  std::size_t failed = r.failed.size();
  std::size_t total = r.failed.size() + r.passed.size();
  std::string outcome = fmt::format("observer {} ({})", tune::ToString(r.outcome), r.outcome_reason);
  if (controller != nullptr) {
    failed += controller->failed.size();
    total += controller->failed.size() + controller->passed.size();
    outcome = fmt::format("controller {} ({}), ", tune::ToString(controller->outcome), controller->outcome_reason) +
              outcome;
  }
  return fmt::format("uuvsmc tune: {}, {} of {} checks fail; {}\n", outcome, failed, total,
                     written.empty() ? std::string("nothing written (--write-best writes the best point)")
                                     : "the best point written to " + written + " (--write-best)");
}

std::string TuneObserverFileHeader(const tune::ObserverTuneResult& r, const tune::TuneResult* controller,
                                   const std::string& what) {
  const bool accepted = r.accepted() && (controller == nullptr || controller->accepted());
  std::string out = "# uuvsmc tune: " + what + "\n";
  if (controller != nullptr) {
    out += fmt::format("# outcome (controller): {} ({}; {})\n", tune::ToString(controller->outcome),
                       controller->outcome_reason, controller->ipopt_status_text);
  }
  out += fmt::format("# outcome (observer): {} ({}; {})\n", tune::ToString(r.outcome), r.outcome_reason,
                     r.ipopt_status_text);
  if (!accepted) {
    out += "# NOT a verified result: written by --write-best, the best point of a run that exited with code 1\n";
    if (controller != nullptr) {
      for (const std::string& c : controller->failed) out += "# failed: " + c + "\n";
    }
    for (const std::string& c : r.failed) out += "# failed: " + c + "\n";
  }
  if (controller != nullptr) {
    for (const std::string& c : controller->passed) out += "# holds: " + c + "\n";
  }
  for (const std::string& c : r.passed) out += "# holds: " + c + "\n";
  return out;
}

std::string TuneObserverWrittenLine(const tune::ObserverTuneResult& r, const std::string& path) {
  std::string verdicts;
  for (const verify::TheoremReport& t : r.certification.theorems) {
    verdicts += (verdicts.empty() ? "" : ", ") + fmt::format("{} {}", t.id, verify::ToString(t.verdict));
  }
  return fmt::format("verify (certify mode, observer and controller): {}; wrote {}\n", verdicts, path);
}

std::string TuneWrittenLine(const tune::TuneResult& r, const std::string& path) {
  if (!r.certification.theorems.empty()) {
    int certificates = 0;
    for (const verify::TheoremReport& t : r.certification.theorems) {
      for (const verify::Condition& c : t.conditions) certificates += c.certificate ? 1 : 0;
    }
    return fmt::format("verify (certify mode): Theorem 2 proven, {} certificates; wrote {}\n", certificates, path);
  }
  int required = 0;
  for (const verify::Check& c : r.verification.checks) required += c.required ? 1 : 0;
  return fmt::format("verify (audit mode, controller scope, interval certificates): all {} required checks hold; "
                     "wrote {}\n",
                     required, path);
}

}  // namespace uuvsmc::io
