/// @file
/// A named verdict on one hypothesis of the paper's stability proofs (docs/verification.md has the catalogue:
/// each id, its equation, the definition of its value and margin, and whether it is required).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace uuvsmc::verify {

/// Outcome of the independent re-check of a verdict with outward-rounded interval arithmetic.
enum class Certificate {
  kAgreed,         ///< the interval evaluation settles the verdict and agrees with the floating-point one
  kDisagree,       ///< the interval evaluation settles the verdict the other way (reported, never hidden)
  kUndecided,      ///< rounding cannot settle the verdict (the enclosure straddles the boundary)
  kNotApplicable,  ///< no interval re-check exists for this verdict (e.g. a quantity that is not defined)
};

[[nodiscard]] constexpr const char* ToString(Certificate c) noexcept {
  switch (c) {
    case Certificate::kAgreed: return "agreed";
    case Certificate::kDisagree: return "disagree";
    case Certificate::kUndecided: return "undecided";
    case Certificate::kNotApplicable: return "not_applicable";
  }
  return "unknown";
}

/// One hypothesis, evaluated for one gain set (and one DOF where it is per DOF).
struct Check {
  std::string id;           ///< stable identifier, e.g. "controller.Pi1_pd"
  std::optional<int> dof;   ///< 0…5 (x, y, z, φ, θ, ψ) for per-DOF checks; empty otherwise
  std::string equation;     ///< the paper's equation or lemma, e.g. "(46)"
  bool required{true};      ///< true: a correct proof needs it; false: the paper's claim as printed, for the record
  bool holds{false};        ///< the floating-point verdict
  double value{0.0};        ///< the quantity the verdict is about (NaN where not defined)
  double margin{0.0};       ///< signed distance from failing: > 0 holds, ≤ 0 fails (NaN where not defined)
  Certificate certificate{Certificate::kNotApplicable};
  std::string note;         ///< what was computed, and why it fails where it does

  /// True when the interval re-check agrees with the verdict.
  [[nodiscard]] bool certified() const noexcept { return certificate == Certificate::kAgreed; }
};

/// True when every required check holds and its verdict is not contradicted or left open by the interval
/// re-check (a required check whose certificate is kDisagree or kUndecided does not count as holding).
[[nodiscard]] bool AllRequiredHold(const std::vector<Check>& checks) noexcept;

/// The required checks that do not count as holding in the sense of AllRequiredHold, in their order in checks
/// (empty exactly when AllRequiredHold(checks)).
[[nodiscard]] std::vector<const Check*> FailingRequiredChecks(const std::vector<Check>& checks);

/// The first check with this id (and dof, when given); nullptr if there is none.
[[nodiscard]] const Check* FindCheck(const std::vector<Check>& checks, const std::string& id,
                                     std::optional<int> dof = std::nullopt) noexcept;

}  // namespace uuvsmc::verify
