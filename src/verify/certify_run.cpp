// One certify-mode run (include/uuvsmc/verify/certify_run.hpp, docs/certify.md).
#include "uuvsmc/verify/certify_run.hpp"

#include <cmath>
#include <string>

#include "uuvsmc/core/format.hpp"
#include "uuvsmc/verify/certify_observer.hpp"

namespace uuvsmc::verify {

namespace {

constexpr std::size_t kGammaDotLine = 6;  // the index of gamma_dot_bound among CertifyAssumptions' fields

void SetProvenance(CertifyAssumptions* a, std::size_t index, const std::string& line) {
  if (a->provenance.size() <= index) a->provenance.resize(index + 1);
  a->provenance[index] = line;
}

std::string VectorText(const Vector6& v) {
  std::string out = "[";
  for (int i = 0; i < kDof; ++i) out += (i ? ", " : "") + FormatValue(v[i]);
  return out + "]";
}

/// Theorem 1's options for the bisections: the verdict only (no falsification, no sampling study).
Theorem1Options VerdictOnly(Theorem1Options o) {
  o.simulate_counterexamples = false;
  o.sampling_study = false;
  return o;
}

/// The inverse margins of Theorem 1 found by bisection over CertifyTheorem1 itself (docs/certify.md "Inverse
/// margins"): the smallest β₁ with μ₁ = β₂/β₁ and μ₂ = β₃/β₁ kept (β₂, β₃ scaled with it: the sufficient
/// condition e₂(0) + δ‖g‖₁ < β₁ is then monotone in β₁), and the largest factor on every e₂(0).
void AddTheorem1Margins(const observer::EshsmoGains& gains, const CertifyAssumptions& a, const CertifyOptions& o,
                        TheoremReport* report) {
  const Theorem1Options verdict_only = VerdictOnly(o.theorem1);
  const auto proven_beta = [&](double f) {
    observer::EshsmoGains g = gains;
    g.beta1 *= f;
    g.beta2 *= f;
    g.beta3 *= f;
    return CertifyTheorem1(g, a, verdict_only).verdict == Verdict::kProven;
  };
  const std::optional<double> beta = BisectLimit(proven_beta, /*largest=*/false, o.bisect);
  report->inverse_margins.push_back(
      InverseMargin{"beta1 (beta2, beta3 scaled with it)", gains.beta1,
                    beta ? std::optional<double>(*beta * gains.beta1) : std::nullopt, "smallest"});
  const auto proven_e2 = [&](double f) {
    CertifyAssumptions scaled = a;
    for (double& x : scaled.e2_initial) x *= f;
    return CertifyTheorem1(gains, scaled, verdict_only).verdict == Verdict::kProven;
  };
  report->inverse_margins.push_back(
      InverseMargin{"e2_initial_scale", 1.0, BisectLimit(proven_e2, /*largest=*/true, o.bisect), "largest"});
}

}  // namespace

CertifyRun RunCertify(const control::FstsmcGains& controller, const std::optional<observer::EshsmoGains>& observer,
                      CertifyAssumptions assumptions, const CertifyOptions& options) {
  CertifyRun run;
  std::optional<TheoremReport> theorem2_unbounded;
  if (observer) {
    TheoremReport t1 = CertifyTheorem1(*observer, assumptions, options.theorem1);
    if (options.inverse_margins && t1.verdict == Verdict::kProven) {
      AddTheorem1Margins(*observer, assumptions, options, &t1);
    }
    run.theorems.push_back(std::move(t1));
    if (!assumptions.gamma_dot_bound) {
      // Y under the observer: valid only while sliding holds; +∞ where Theorem 1's condition fails.
      const Vector6 y = GammaDotBound(*observer, assumptions, controller.C.asDiagonal().toDenseMatrix());
      if (y.allFinite()) {
        assumptions.gamma_dot_bound = y;
        SetProvenance(&assumptions, kGammaDotLine,
                      "gamma_dot_bound = " + VectorText(y) +
                          ": derived from Theorem 1's sliding bounds (GammaDotBound: e2, de2/dt bounds through J, "
                          "J-dot with angular_rate_bound, C_s)");
      } else {
        SetProvenance(&assumptions, kGammaDotLine,
                      "gamma_dot_bound = (unbounded): Theorem 1's sliding condition fails for some channel, so the "
                      "observer's sign injection gives Gamma-dot no certified bound");
        TheoremReport t2;
        t2.id = "theorem2";
        t2.statement = "not evaluated: Theorem 2 needs a bound Y on Gamma-dot";
        Condition c;
        c.id = "theorem2.gamma_dot_bound";
        c.reference = "docs/certify.md \"Assumptions\" (gamma_dot_bound under the observer)";
        c.verdict = Verdict::kInconclusive;
        c.margin = std::nan("");
        c.reason = "Y under the observer is unbounded (Theorem 1 not proven for every channel); give "
                   "gamma_dot_bound with --assume to evaluate Theorem 2 under that assumption";
        t2.conditions.push_back(std::move(c));
        t2.verdict = Verdict::kInconclusive;
        theorem2_unbounded = std::move(t2);
      }
    }
  } else if (!assumptions.gamma_dot_bound) {
    assumptions.gamma_dot_bound = Vector6::Constant(kDefaultGammaDotBoundWithoutObserver);
    SetProvenance(&assumptions, kGammaDotLine,
                  "gamma_dot_bound = " + VectorText(*assumptions.gamma_dot_bound) +
                      ": assumed, the paper's reading Y = 0.05 for the loop with measured state (docs/verification.md)");
  }
  if (theorem2_unbounded) {
    run.theorems.push_back(std::move(*theorem2_unbounded));
  } else {
    run.theorems.push_back(CertifyTheorem2(controller, assumptions, options.theorem2));
  }
  std::vector<Verdict> verdicts;
  for (const TheoremReport& t : run.theorems) verdicts.push_back(t.verdict);
  run.verdict = Combine(verdicts);
  run.assumptions = std::move(assumptions);
  return run;
}

}  // namespace uuvsmc::verify
