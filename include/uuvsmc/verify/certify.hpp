/// @file
/// Certify mode of `uuvsmc verify` (docs/certify.md): sharp, correct sufficient conditions for the user's gains,
/// vehicle and assumptions, each with a three-valued verdict — proven (with a certificate a third party re-checks),
/// refuted (with a counterexample the simulator confirms) or inconclusive — as opposed to audit mode
/// (verify.hpp), which reports the paper's proof as printed.
///
/// Theorem 1 (ESHSMO, eq. (12)) and Theorem 2 (FSTSMC, eq. (41)) each give a TheoremReport. A certificate holds
/// exact numbers (rationals "p/q") and, where an argument is not rational (exponentials, roots), rigorous interval
/// enclosures [lo, hi]; proofs/ derives every condition and verification/ has a standalone checker.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "uuvsmc/core/types.hpp"

namespace uuvsmc::verify {

/// The three outcomes of a certified condition.
enum class Verdict {
  kProven,        ///< the sufficient condition holds exactly; the certificate re-checks it
  kRefuted,       ///< the claimed property fails: a counterexample (state, trajectory) the simulator confirms
  kInconclusive,  ///< neither: the condition fails or cannot be decided, and no counterexample was found
};

[[nodiscard]] constexpr const char* ToString(Verdict v) noexcept {
  switch (v) {
    case Verdict::kProven: return "proven";
    case Verdict::kRefuted: return "refuted";
    case Verdict::kInconclusive: return "inconclusive";
  }
  return "unknown";
}

/// Exit code of `verify` in certify mode: 0 proven, 1 refuted, 3 inconclusive (2 is bad input).
[[nodiscard]] constexpr int ExitCode(Verdict v) noexcept {
  switch (v) {
    case Verdict::kProven: return 0;
    case Verdict::kRefuted: return 1;
    case Verdict::kInconclusive: return 3;
  }
  return 3;
}

/// The weakest of several verdicts: any refuted → refuted; else any inconclusive → inconclusive; else proven
/// (an empty list is inconclusive: nothing was shown).
[[nodiscard]] Verdict Combine(const std::vector<Verdict>& verdicts) noexcept;

/// One named exact number of a certificate.
struct ExactNumber {
  std::string name;   ///< e.g. "alpha", "k1", "pivot[2]"
  std::string exact;  ///< rational "p/q" or "p" (exact::ToString); empty when only an enclosure exists
  double lo{0.0};     ///< rigorous enclosure [lo, hi] (lo = hi = the double nearest the exact value when exact)
  double hi{0.0};
};

/// One named matrix of a certificate, row-major, entries as exact rationals.
struct ExactMatrix {
  std::string name;  ///< e.g. "Pi1", "Pi2"
  int rows{0};
  int cols{0};
  std::vector<std::string> entries;  ///< rows·cols rationals "p/q"
  /// The property the checker is to establish: "positive_definite", "hurwitz", "identity" or "" (data only).
  std::string claim;
};

/// What a third party needs to re-check a proven condition without the library: its inputs, the multipliers
/// found, the matrices and numbers, and which property each must have.
struct ProofCertificate {
  std::string kind;  ///< how to check it, e.g. "decomposition-lmi", "sliding-l1" (docs/certify.md lists kinds)
  std::vector<ExactNumber> numbers;
  std::vector<ExactMatrix> matrices;
};

/// A violating trajectory or state for a refuted (or the worst found for an inconclusive) condition.
struct Counterexample {
  std::string description;        ///< what was simulated: model (reduced or full loop), input, horizon
  std::vector<double> state;      ///< the initial state (documented per condition)
  double time{0.0};               ///< s, when the violation occurred (or the worst value was reached)
  double value{0.0};              ///< the violating quantity (e.g. max |e₂,ᵢ|)
  double limit{0.0};              ///< what it had to stay below (e.g. β₁)
  bool confirmed_by_simulation{false};
};

/// One condition of a theorem.
struct Condition {
  std::string id;          ///< stable, e.g. "theorem2.decomposition", "theorem1.sliding_invariance"
  std::optional<int> dof;  ///< 0…5 for per-DOF conditions (per observer channel: 0…11 in `channel`)
  std::optional<int> channel;
  std::string reference;   ///< where it is derived, e.g. a document under proofs/, and the paper's equation
  Verdict verdict{Verdict::kInconclusive};
  double margin{0.0};      ///< relative, scale-free signed margin (> 0 proven side); NaN when undefined
  std::string reason;      ///< one sentence: why proven/refuted/inconclusive
  std::optional<ProofCertificate> certificate;   ///< for kProven
  std::optional<Counterexample> counterexample;  ///< for kRefuted (and the worst found for kInconclusive)
};

/// A bound a theorem certifies (a convergence time, an ultimate bound) and, where simulated, the measured value.
struct CertifiedBound {
  std::string id;          ///< e.g. "T3", "ultimate_s", "ultimate_e2"
  std::optional<int> dof;
  std::optional<double> value;  ///< the certified bound; empty when not defined
  std::string unit;
  std::string meaning;     ///< what exactly is bounded, and from which initial set
  std::optional<double> simulated;  ///< the measured counterpart (same definition), when simulated
};

/// The largest (or smallest) value of one assumption for which the theorem's certificate still holds.
struct InverseMargin {
  std::string assumption;  ///< e.g. "lipschitz", "xdot2_bound", "gamma_dot_bound", "beta1"
  double current{0.0};
  std::optional<double> limit;  ///< empty: holds for every value tried up to the search range
  std::string direction;   ///< "largest" or "smallest"
};

/// One theorem's verdict with its conditions.
struct TheoremReport {
  std::string id;         ///< "theorem1" (observer), "theorem2" (controller)
  std::string statement;  ///< what a proven verdict establishes: the property, finite-time/exponential/ultimate,
                          ///< and the region
  Verdict verdict{Verdict::kInconclusive};  ///< Combine over the conditions
  std::vector<Condition> conditions;
  std::vector<CertifiedBound> bounds;
  std::vector<InverseMargin> inverse_margins;
};

}  // namespace uuvsmc::verify
