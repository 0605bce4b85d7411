/// @file
/// A named verdict on one hypothesis of the paper's stability proofs (docs/verification.md has the catalogue:
/// each id, its equation, the definition of its value and margin, and whether it is required).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace uuvsmc::verify {

/// How a check's verdict (Check::holds) was decided (docs/verification.md "Conventions"). `holds` is always the
/// certified verdict: exact where the quantity is rational in the gains, the settled interval verdict otherwise.
enum class Certificate {
  kAgreed,         ///< settled by an outward-rounded interval enclosure (holds is its verdict); the floating-point
                   ///< value agrees unless the note says otherwise
  kDisagree,       ///< no longer produced (holds is the certified verdict, so it cannot be contradicted); kept so
                   ///< that reports written before exact verdicts still read
  kUndecided,      ///< the enclosure straddles the boundary: holds is false, the true verdict is not known
  kNotApplicable,  ///< no certified verdict: the quantity is not defined (holds is false)
  kExact,          ///< decided in exact rational arithmetic (GMP) from the gains' exact dyadic values
};

[[nodiscard]] constexpr const char* ToString(Certificate c) noexcept {
  switch (c) {
    case Certificate::kAgreed: return "agreed";
    case Certificate::kDisagree: return "disagree";
    case Certificate::kUndecided: return "undecided";
    case Certificate::kNotApplicable: return "not_applicable";
    case Certificate::kExact: return "exact";
  }
  return "unknown";
}

/// Whether a required check can fail (docs/verification.md "Checks that cannot fail"). Admissible gains are
/// those FstsmcGains::Validate and EshsmoGains::Validate accept (every gain finite and positive, m > 2) with
/// assumptions VerifyOptions::Validate accepts; the library evaluates other gains too, where such a check can fail.
enum class CheckKind {
  kCondition,  ///< a condition that some admissible gain set violates
  kIdentity,   ///< an algebraic identity of the proof: holds for every gain set where it is defined
  kAlways,     ///< holds for every admissible gain set (the one-line argument is in the catalogue)
};

[[nodiscard]] constexpr const char* ToString(CheckKind k) noexcept {
  switch (k) {
    case CheckKind::kCondition: return "condition";
    case CheckKind::kIdentity: return "identity";
    case CheckKind::kAlways: return "always";
  }
  return "unknown";
}

/// One hypothesis, evaluated for one gain set (and one DOF where it is per DOF).
struct Check {
  std::string id;           ///< stable identifier, e.g. "controller.Pi1_pd"
  std::optional<int> dof;   ///< 0…5 (x, y, z, φ, θ, ψ) for per-DOF checks; empty otherwise
  std::string equation;     ///< the paper's equation or lemma, e.g. "(46)"
  bool required{true};      ///< true: a correct proof needs it; false: the paper's claim as printed, for the record
  CheckKind kind{CheckKind::kCondition};  ///< whether it can fail for admissible gains (kIdentity, kAlways: no)
  bool holds{false};        ///< the certified verdict (exact, or a settled enclosure; false when undecided)
  double value{0.0};        ///< the quantity the verdict is about, in floating point (NaN where not defined)
  /// Scale-free signed distance from failing (docs/verification.md "Conventions"): > 0 holds, ≤ 0 fails (identities:
  /// 0 holds, < 0 fails; NaN where not defined). Floating point: where |margin| is at rounding level its sign may
  /// differ from holds, which decides.
  double margin{0.0};
  Certificate certificate{Certificate::kNotApplicable};
  std::string note;         ///< what was computed, and why it fails where it does

  /// True when holds is a certified verdict: decided exactly or settled by the interval enclosure.
  [[nodiscard]] bool certified() const noexcept {
    return certificate == Certificate::kAgreed || certificate == Certificate::kExact;
  }
};

/// True when every required check holds and its verdict is certified (a required check whose certificate is
/// kDisagree or kUndecided does not count as holding; the library sets holds = false for those itself).
[[nodiscard]] bool AllRequiredHold(const std::vector<Check>& checks) noexcept;

/// The required checks that do not count as holding in the sense of AllRequiredHold, in their order in checks
/// (empty exactly when AllRequiredHold(checks)).
[[nodiscard]] std::vector<const Check*> FailingRequiredChecks(const std::vector<Check>& checks);

/// The first check with this id (and dof, when given); nullptr if there is none.
[[nodiscard]] const Check* FindCheck(const std::vector<Check>& checks, const std::string& id,
                                     std::optional<int> dof = std::nullopt) noexcept;

}  // namespace uuvsmc::verify
