// One certify-mode run (include/uuvsmc/verify/certify_run.hpp, docs/certify.md).
#include "uuvsmc/verify/certify_run.hpp"

#include <cmath>
#include <string>

#include "uuvsmc/core/format.hpp"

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

}  // namespace

CertifyRun RunCertify(const control::FstsmcGains& controller, const std::optional<observer::EshsmoGains>& observer,
                      CertifyAssumptions assumptions, const CertifyOptions& options) {
  CertifyRun run;
  (void)observer;  // (Theorem 1: next commit)
  if (!assumptions.gamma_dot_bound) {
    assumptions.gamma_dot_bound = Vector6::Constant(kDefaultGammaDotBoundWithoutObserver);
    SetProvenance(&assumptions, kGammaDotLine,
                  "gamma_dot_bound = " + VectorText(*assumptions.gamma_dot_bound) +
                      ": assumed, the paper's reading Y = 0.05 for the loop with measured state (docs/verification.md)");
  }
  run.theorems.push_back(CertifyTheorem2(controller, assumptions, options.theorem2));
  std::vector<Verdict> verdicts;
  for (const TheoremReport& t : run.theorems) verdicts.push_back(t.verdict);
  run.verdict = Combine(verdicts);
  run.assumptions = std::move(assumptions);
  return run;
}

}  // namespace uuvsmc::verify
