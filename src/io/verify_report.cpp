// The reports of `uuvsmc verify` (docs/verification.md): JSON and the text table, formatting a VerifyReport.
#include "uuvsmc/io/verify_report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "uuvsmc/core/types.hpp"
#include "uuvsmc/verify/check.hpp"

namespace uuvsmc::io {

namespace {

using nlohmann::ordered_json;

ordered_json Number(double x) { return std::isfinite(x) ? ordered_json(x) : ordered_json(nullptr); }

ordered_json Dof(const std::optional<int>& dof) { return dof ? ordered_json(*dof) : ordered_json(nullptr); }

std::string G(double x) { return std::isfinite(x) ? fmt::format("{:.6g}", x) : std::string("—"); }

std::string DofText(const std::optional<int>& dof) { return dof ? std::string(kDofNames[*dof]) : std::string("-"); }

ordered_json ChecksJson(const std::vector<verify::Check>& checks) {
  ordered_json out = ordered_json::array();
  for (const verify::Check& c : checks) {
    out.push_back(ordered_json{{"id", c.id},
                               {"dof", Dof(c.dof)},
                               {"equation", c.equation},
                               {"required", c.required},
                               {"kind", verify::ToString(c.kind)},
                               {"holds", c.holds},
                               {"value", Number(c.value)},
                               {"margin", Number(c.margin)},
                               {"certified", c.certified()},
                               {"certificate", verify::ToString(c.certificate)},
                               {"note", c.note}});
  }
  return out;
}

ordered_json BoundsJson(const std::vector<verify::BoundReport>& bounds) {
  ordered_json out = ordered_json::array();
  for (const verify::BoundReport& b : bounds) {
    ordered_json j{{"id", b.id},
                   {"dof", Dof(b.dof)},
                   {"lemma", b.lemma},
                   {"equation", b.equation},
                   {"defined", b.bound.defined()},
                   {"value", b.bound.defined() ? Number(*b.bound.value) : ordered_json(nullptr)},
                   {"reason", b.bound.reason},
                   {"printed_formula_value", Number(b.printed)}};
    if (b.simulated) {
      j["simulation"] = ordered_json{{"runs", b.runs},
                                     {"all_within_bound", b.all_within},
                                     {"runs_not_evaluated", b.not_evaluated},
                                     {"max_ratio", Number(b.max_ratio)},
                                     {"note", b.simulation_note}};
    } else {
      j["simulation"] = nullptr;
    }
    out.push_back(std::move(j));
  }
  return out;
}

ordered_json AssumptionsJson(const verify::BoundAssumptions& a) {
  return ordered_json{{"lambda1", a.weights.lambda1},
                      {"lambda2", a.weights.lambda2},
                      {"lipschitz", a.lipschitz},
                      {"xdot2_bound", a.xdot2_bound},
                      {"sgn_integral_bound", a.sgn_integral_bound},
                      {"e2_bound_assumed", a.e2_bound_assumed},
                      {"gamma_dot_bound", a.gamma_dot_bound},
                      {"kappa_fraction", a.kappa_fraction}};
}

}  // namespace

std::string VerifyReportJson(const verify::VerifyReport& report, const verify::VerifyOptions& options,
                             const std::string& gains, const VerifyContext& context) {
  const bool full = report.scope == verify::VerifyScope::kFull;
  ordered_json j{{"all_hold", report.all_hold},
                 {"scope", verify::ToString(report.scope)},
                 {"theorem1_hold", full ? ordered_json(report.theorem1_hold) : ordered_json(nullptr)},
                 {"theorem2_hold", report.theorem2_hold},
                 {"gains", gains.empty() ? ordered_json("paper") : ordered_json(gains)},
                 {"checks", ChecksJson(report.checks)},
                 {"bounds", BoundsJson(report.bounds)},
                 {"assumptions", AssumptionsJson(options.assumptions)}};
  if (!context.vehicle.empty()) {
    j["vehicle"] = ordered_json{{"name", context.vehicle}, {"source", context.vehicle_source}};
    j["scenario"] = context.scenario;
    j["assumption_provenance"] = context.provenance;
  }
  return j.dump(2) + "\n";
}

std::string VerifyReportText(const verify::VerifyReport& r, const verify::VerifyOptions& o,
                             const std::string& source, const VerifyContext& context) {
  std::string out;
  const verify::BoundAssumptions& a = o.assumptions;
  out += "uuvsmc verify: " + source + "\n";
  if (r.scope == verify::VerifyScope::kController) {
    out += "scope: controller (Theorem 2) — the gains file has no observer; Theorem 1 not evaluated\n";
  }
  if (!context.vehicle.empty()) {
    out += "vehicle: " + context.vehicle + " (" + context.vehicle_source + "); scenario: " + context.scenario +
           "; assumptions derived from them:\n";
    for (const std::string& line : context.provenance) out += "  " + line + "\n";
  }
  out += fmt::format(
      "assumptions: Λ = blockdiag({} I, {} I), L_k = {}, M_D = {}, W = {} s, assumed ē = {}, Y = {}, κ = {}·b\n\n",
      G(a.weights.lambda1), G(a.weights.lambda2), G(a.lipschitz), G(a.xdot2_bound), G(a.sgn_integral_bound),
      G(a.e2_bound_assumed), G(a.gamma_dot_bound), G(a.kappa_fraction));
  out += fmt::format("{:<34} {:<5} {:<14} {:<4} {:<9} {:<5} {:>13} {:>13}  {}\n", "check", "dof", "equation", "req",
                     "kind", "holds", "value", "margin", "certificate");
  for (const verify::Check& c : r.checks) {
    out += fmt::format("{:<34} {:<5} {:<14} {:<4} {:<9} {:<5} {:>13} {:>13}  {}\n", c.id, DofText(c.dof), c.equation,
                       c.required ? "yes" : "no", verify::ToString(c.kind), c.holds ? "yes" : "NO", G(c.value),
                       G(c.margin), verify::ToString(c.certificate));
    if (!c.holds || !c.certified()) out += "    " + c.note + "\n";
  }
  out += "\nconvergence-time bounds (corrected lemmas)\n";
  out += fmt::format("{:<14} {:<5} {:<20} {:<6} {:>12} {:>14}  {}\n", "bound", "dof", "lemma", "eq.", "value (s)",
                     "printed (s)", "simulation / reason");
  for (const verify::BoundReport& b : r.bounds) {
    std::string tail;
    if (!b.bound.defined()) {
      tail = b.bound.reason;
    } else if (b.simulated) {
      const char* verdict = b.not_evaluated > 0 ? "NOT EVALUATED (step budget)"
                            : b.all_within        ? "all within the bound"
                                                  : "BOUND EXCEEDED OR NOT REACHED";
      tail = fmt::format("{} runs, {}, max measured/bound = {}", b.runs, verdict, G(b.max_ratio));
      if (b.not_evaluated > 0) tail += "; " + b.simulation_note;
    } else {
      tail = b.simulation_note;
    }
    out += fmt::format("{:<14} {:<5} {:<20} {:<6} {:>12} {:>14}  {}\n", b.id, DofText(b.dof), b.lemma, b.equation,
                       b.bound.defined() ? G(*b.bound.value) : "not defined", G(b.printed), tail);
  }
  int required = 0, conditions = 0;
  for (const verify::Check& c : r.checks) {
    required += c.required ? 1 : 0;
    conditions += c.required && c.kind == verify::CheckKind::kCondition ? 1 : 0;
  }
  // The required checks that cannot fail for admissible gains (identities, always) are counted apart, so that the
  // count of conditions says how many can fail (docs/verification.md "Checks that cannot fail").
  int failing_conditions = 0;
  const std::vector<const verify::Check*> failing = verify::FailingRequiredChecks(r.checks);
  std::string failing_ids;
  for (const verify::Check* c : failing) {
    failing_conditions += c->kind == verify::CheckKind::kCondition ? 1 : 0;
    const std::string name = c->dof ? c->id + "[" + kDofNames[*c->dof] + "]" : c->id;
    failing_ids += (failing_ids.empty() ? "" : ", ") + name;
  }
  if (r.scope == verify::VerifyScope::kController) {
    out += "\n";
    out += fmt::format("Theorem 2 (FSTSMC) required checks: {} (Theorem 1 not evaluated)\n",
                       r.theorem2_hold ? "all hold" : "NOT all hold");
  } else {
    out += "\n";
    out += fmt::format("Theorem 1 (ESHSMO) required checks: {}; Theorem 2 (FSTSMC) required checks: {}\n",
                       r.theorem1_hold ? "all hold" : "NOT all hold", r.theorem2_hold ? "all hold" : "NOT all hold");
  }
  out += fmt::format("of the {} required checks, {} cannot fail for admissible gains (kind identity or always); "
                     "{} of the {} conditions do not hold\n",
                     required, required - conditions, failing_conditions, conditions);
  if (r.all_hold) {
    out += fmt::format("all {} required checks hold\n", required);
  } else {
    out += fmt::format("{} of {} required checks do not hold: {}\n", failing.size(), required, failing_ids);
  }
  return out;
}

}  // namespace uuvsmc::io
