// The verdict algebra of certify mode (include/uuvsmc/verify/certify.hpp).
#include "uuvsmc/verify/certify.hpp"

namespace uuvsmc::verify {

Verdict Combine(const std::vector<Verdict>& verdicts) noexcept {
  if (verdicts.empty()) return Verdict::kInconclusive;
  bool inconclusive = false;
  for (const Verdict v : verdicts) {
    if (v == Verdict::kRefuted) return Verdict::kRefuted;
    if (v == Verdict::kInconclusive) inconclusive = true;
  }
  return inconclusive ? Verdict::kInconclusive : Verdict::kProven;
}

}  // namespace uuvsmc::verify
