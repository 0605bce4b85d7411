// The reports of `verify --mode certify` and the certificate file (include/uuvsmc/io/certify_report.hpp,
// docs/certify.md "Report" and "Certificates").
#include "uuvsmc/io/certify_report.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "uuvsmc/core/types.hpp"
#include "uuvsmc/io/assumptions_yaml.hpp"
#include "uuvsmc/verify/exact.hpp"

namespace uuvsmc::io {

namespace {

using nlohmann::ordered_json;

ordered_json Number(double x) { return std::isfinite(x) ? ordered_json(x) : ordered_json(nullptr); }
ordered_json Optional(const std::optional<double>& x) { return x ? Number(*x) : ordered_json(nullptr); }
ordered_json Index(const std::optional<int>& i) { return i ? ordered_json(*i) : ordered_json(nullptr); }

std::string G(double x) { return std::isfinite(x) ? fmt::format("{:.6g}", x) : std::string("—"); }
std::string G(const std::optional<double>& x) { return x ? G(*x) : std::string("—"); }

/// The 12 observer channels: η's x … ψ (paired with v_f), then v_r's u … r (paired with τ_MD).
constexpr std::array<const char*, 12> kChannelNames{"x", "y", "z", "phi", "theta", "psi",
                                                    "u", "v", "w", "p",   "q",     "r"};

std::string Where(const std::optional<int>& dof, const std::optional<int>& channel) {
  if (channel && *channel >= 0 && *channel < 12) return std::string("ch ") + kChannelNames[*channel];
  if (dof && *dof >= 0 && *dof < kDof) return kDofNames[*dof];
  return "-";
}

/// measured/certified, defined when both are finite and the bound is positive.
std::optional<double> Ratio(const verify::CertifiedBound& b) {
  if (!b.value || !b.simulated || !std::isfinite(*b.value) || !std::isfinite(*b.simulated) || !(*b.value > 0.0)) {
    return std::nullopt;
  }
  return *b.simulated / *b.value;
}

verify::Verdict CombinedVerdict(const std::vector<verify::TheoremReport>& theorems) {
  std::vector<verify::Verdict> v;
  for (const verify::TheoremReport& t : theorems) v.push_back(t.verdict);
  return verify::Combine(v);
}

std::string Exact(double x) { return verify::exact::ToString(verify::exact::FromDouble(x)); }

template <typename Vec>
ordered_json ExactList(const Vec& v, int n) {
  ordered_json out = ordered_json::array();
  for (int i = 0; i < n; ++i) out.push_back(Exact(v[i]));
  return out;
}

ordered_json AssumptionsJson(const verify::CertifyAssumptions& a) {
  ordered_json j;
  j["xdot2_bound"] = std::vector<double>(a.xdot2_bound.begin(), a.xdot2_bound.end());
  j["e2_initial"] = std::vector<double>(a.e2_initial.begin(), a.e2_initial.end());
  j["angular_rate_bound"] = a.angular_rate_bound;
  j["lipschitz"] = a.lipschitz;
  j["lambda"] = {a.lambda1, a.lambda2};
  j["sgn_integral_bound"] = a.sgn_integral_bound;
  j["gamma_dot_bound"] = a.gamma_dot_bound ? ordered_json(std::vector<double>(a.gamma_dot_bound->begin(),
                                                                              a.gamma_dot_bound->end()))
                                           : ordered_json(nullptr);
  j["s0_bound"] = std::vector<double>(a.s0_bound.begin(), a.s0_bound.end());
  j["z0_bound"] = std::vector<double>(a.z0_bound.begin(), a.z0_bound.end());
  j["kappa_fraction"] = a.kappa_fraction;
  return j;
}

ordered_json ExactAssumptionsJson(const verify::CertifyAssumptions& a) {
  ordered_json j;
  j["xdot2_bound"] = ExactList(a.xdot2_bound, 12);
  j["e2_initial"] = ExactList(a.e2_initial, 12);
  j["angular_rate_bound"] = Exact(a.angular_rate_bound);
  j["lipschitz"] = Exact(a.lipschitz);
  j["lambda"] = {Exact(a.lambda1), Exact(a.lambda2)};
  j["sgn_integral_bound"] = Exact(a.sgn_integral_bound);
  j["gamma_dot_bound"] = a.gamma_dot_bound ? ExactList(*a.gamma_dot_bound, 6) : ordered_json(nullptr);
  j["s0_bound"] = ExactList(a.s0_bound, 6);
  j["z0_bound"] = ExactList(a.z0_bound, 6);
  j["kappa_fraction"] = Exact(a.kappa_fraction);
  return j;
}

ordered_json CounterexampleJson(const std::optional<verify::Counterexample>& c) {
  if (!c) return nullptr;
  ordered_json state = ordered_json::array();
  for (const double x : c->state) state.push_back(Number(x));
  return ordered_json{{"description", c->description},         {"state", state},
                      {"time", Number(c->time)},                {"value", Number(c->value)},
                      {"limit", Number(c->limit)},              {"confirmed_by_simulation", c->confirmed_by_simulation}};
}

/// Theorem 1's bounds are per observer channel (0…11, held in CertifiedBound::dof); Theorem 2's per DOF.
bool IndexedByChannel(const verify::TheoremReport& t) { return t.id == "theorem1"; }

ordered_json TheoremJson(const verify::TheoremReport& t) {
  ordered_json conditions = ordered_json::array();
  for (const verify::Condition& c : t.conditions) {
    conditions.push_back(ordered_json{{"id", c.id},
                                      {"dof", Index(c.dof)},
                                      {"channel", Index(c.channel)},
                                      {"reference", c.reference},
                                      {"verdict", verify::ToString(c.verdict)},
                                      {"holds", c.verdict == verify::Verdict::kProven},
                                      {"margin", Number(c.margin)},
                                      {"reason", c.reason},
                                      {"certificate", c.certificate ? ordered_json(c.certificate->kind)
                                                                    : ordered_json(nullptr)},
                                      {"counterexample", CounterexampleJson(c.counterexample)}});
  }
  ordered_json bounds = ordered_json::array();
  const bool channels = IndexedByChannel(t);
  for (const verify::CertifiedBound& b : t.bounds) {
    bounds.push_back(ordered_json{{"id", b.id},
                                  {"dof", channels ? ordered_json(nullptr) : Index(b.dof)},
                                  {"channel", channels ? Index(b.dof) : ordered_json(nullptr)},
                                  {"value", Optional(b.value)},
                                  {"unit", b.unit},
                                  {"meaning", b.meaning},
                                  {"simulated", Optional(b.simulated)},
                                  {"ratio", Optional(Ratio(b))}});
  }
  ordered_json margins = ordered_json::array();
  for (const verify::InverseMargin& m : t.inverse_margins) {
    margins.push_back(ordered_json{{"assumption", m.assumption},
                                   {"current", Number(m.current)},
                                   {"limit", Optional(m.limit)},
                                   {"direction", m.direction}});
  }
  return ordered_json{{"id", t.id},
                      {"statement", t.statement},
                      {"verdict", verify::ToString(t.verdict)},
                      {"conditions", conditions},
                      {"bounds", bounds},
                      {"inverse_margins", margins}};
}

/// Conditions not proven first (refuted, then inconclusive), each group in the theorem's order.
std::vector<const verify::Condition*> FailingFirst(const std::vector<verify::Condition>& conditions) {
  std::vector<const verify::Condition*> out;
  for (const verify::Verdict v : {verify::Verdict::kRefuted, verify::Verdict::kInconclusive, verify::Verdict::kProven}) {
    for (const verify::Condition& c : conditions) {
      if (c.verdict == v) out.push_back(&c);
    }
  }
  return out;
}

}  // namespace

std::string CertifyReportText(const std::vector<verify::TheoremReport>& theorems,
                              const verify::CertifyAssumptions& assumptions, const CertifyContext& context) {
  std::string out = "uuvsmc verify (certify): gains " + context.gains;
  if (!context.vehicle.empty()) out += "; vehicle " + context.vehicle + " (" + context.vehicle_source + ")";
  if (!context.scenario.empty()) out += "; scenario " + context.scenario;
  out += "\n";
  for (const verify::TheoremReport& t : theorems) {
    out += "\n" + t.id + ": " + verify::ToString(t.verdict) + "\n";
    out += "  statement: " + t.statement + "\n";
    out += fmt::format("  {:<34} {:<9} {:<13} {:>11}  {}\n", "condition", "where", "verdict", "margin", "reason");
    for (const verify::Condition* c : FailingFirst(t.conditions)) {
      out += fmt::format("  {:<34} {:<9} {:<13} {:>11}  {}\n", c->id, Where(c->dof, c->channel),
                         verify::ToString(c->verdict), G(c->margin), c->reason);
      if (c->counterexample) {
        const verify::Counterexample& x = *c->counterexample;
        out += fmt::format("      counterexample ({}): {} = {} against {} at t = {} s{}\n", x.description,
                           "value", G(x.value), G(x.limit), G(x.time),
                           x.confirmed_by_simulation ? ", confirmed by simulation" : ", not confirmed");
      }
    }
    if (!t.bounds.empty()) {
      out += fmt::format("  {:<22} {:<8} {:>12} {:>12} {:>8}  {}\n", "bound", "where", "certified", "simulated",
                         "ratio", "meaning");
      for (const verify::CertifiedBound& b : t.bounds) {
        const std::string where = IndexedByChannel(t) ? Where(std::nullopt, b.dof) : Where(b.dof, std::nullopt);
        out += fmt::format("  {:<22} {:<8} {:>12} {:>12} {:>8}  {}{}\n", b.id, where,
                           G(b.value), G(b.simulated), G(Ratio(b)), b.unit.empty() ? "" : "[" + b.unit + "] ",
                           b.meaning);
      }
    }
    if (!t.inverse_margins.empty()) {
      out += "  inverse margins (the verdict stays proven up to the limit):\n";
      for (const verify::InverseMargin& m : t.inverse_margins) {
        out += fmt::format("    {} limit of {}: {} (current {})\n", m.direction, m.assumption,
                           m.limit ? G(*m.limit) : std::string("none found in the search range"), G(m.current));
      }
    }
  }
  const verify::Verdict verdict = CombinedVerdict(theorems);
  out += fmt::format("\nverdict: {} (exit code {})\n", verify::ToString(verdict), verify::ExitCode(verdict));
  out += "assumptions:\n";
  for (const std::string& line : assumptions.provenance) out += "  " + line + "\n";
  return out;
}

std::string CertifyReportJson(const std::vector<verify::TheoremReport>& theorems,
                              const verify::CertifyAssumptions& assumptions, const CertifyContext& context) {
  const verify::Verdict verdict = CombinedVerdict(theorems);
  ordered_json list = ordered_json::array();
  for (const verify::TheoremReport& t : theorems) list.push_back(TheoremJson(t));
  ordered_json j{{"mode", "certify"},
                 {"verdict", verify::ToString(verdict)},
                 {"exit_code", verify::ExitCode(verdict)},
                 {"gains", context.gains},
                 {"vehicle", ordered_json{{"name", context.vehicle}, {"source", context.vehicle_source}}},
                 {"scenario", context.scenario},
                 {"theorems", list},
                 {"assumptions", AssumptionsJson(assumptions)},
                 {"assumption_provenance", assumptions.provenance}};
  return j.dump(2) + "\n";
}

std::string CertificateJson(const std::vector<verify::TheoremReport>& theorems,
                            const control::FstsmcGains& controller,
                            const std::optional<observer::EshsmoGains>& observer,
                            const verify::CertifyAssumptions& assumptions, const CertifyContext& context) {
  ordered_json gains;
  gains["controller"] = ordered_json{{"m", Exact(controller.m)},          {"C", ExactList(controller.C, kDof)},
                                     {"K1", ExactList(controller.K1, kDof)}, {"K2", ExactList(controller.K2, kDof)},
                                     {"K3", ExactList(controller.K3, kDof)}, {"K4", ExactList(controller.K4, kDof)}};
  gains["observer"] = observer ? ordered_json{{"l1", Exact(observer->l1)},
                                              {"l2", Exact(observer->l2)},
                                              {"beta1", Exact(observer->beta1)},
                                              {"beta2", Exact(observer->beta2)},
                                              {"beta3", Exact(observer->beta3)}}
                               : ordered_json(nullptr);
  ordered_json list = ordered_json::array();
  for (const verify::TheoremReport& t : theorems) {
    ordered_json certificates = ordered_json::array();
    for (const verify::Condition& c : t.conditions) {
      if (c.verdict != verify::Verdict::kProven || !c.certificate) continue;
      ordered_json numbers = ordered_json::array();
      for (const verify::ExactNumber& n : c.certificate->numbers) {
        numbers.push_back(ordered_json{{"name", n.name}, {"exact", n.exact}, {"lo", Number(n.lo)}, {"hi", Number(n.hi)}});
      }
      ordered_json matrices = ordered_json::array();
      for (const verify::ExactMatrix& m : c.certificate->matrices) {
        matrices.push_back(ordered_json{{"name", m.name},
                                        {"rows", m.rows},
                                        {"cols", m.cols},
                                        {"entries", m.entries},
                                        {"claim", m.claim}});
      }
      certificates.push_back(ordered_json{{"condition", c.id},
                                          {"dof", Index(c.dof)},
                                          {"channel", Index(c.channel)},
                                          {"kind", c.certificate->kind},
                                          {"numbers", numbers},
                                          {"matrices", matrices}});
    }
    list.push_back(ordered_json{{"id", t.id}, {"verdict", verify::ToString(t.verdict)}, {"certificates", certificates}});
  }
  ordered_json j{{"format", "uuvsmc-certificate"},
                 {"version", 1},
                 {"gains", gains},
                 {"assumptions", ExactAssumptionsJson(assumptions)},
                 {"vehicle", context.vehicle},
                 {"scenario", context.scenario},
                 {"theorems", list}};
  return j.dump(2) + "\n";
}

}  // namespace uuvsmc::io
