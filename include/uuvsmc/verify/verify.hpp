/// @file
/// Every hypothesis that Theorems 1–2 and Lemmas 1–4 of the paper use, as named checks for a given gain set,
/// with the convergence-time bounds T₀…T₃ and their comparison against simulation of the reduced models.
/// The catalogue of check ids, their equations, value and margin definitions: docs/verification.md. The paper
/// errors the checks establish: docs/paper_errors.md.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/verify/bounds.hpp"
#include "uuvsmc/verify/check.hpp"
#include "uuvsmc/verify/reduced_sim.hpp"

namespace uuvsmc::verify {

/// Which theorem's hypotheses a run evaluates (docs/verification.md "Scope").
enum class VerifyScope {
  kFull,        ///< Theorems 1 and 2: observer.*, lemma2.*, controller.*, lemma4.* checks, bounds T₀…T₃
  kController,  ///< Theorem 2 only (a loop with measured state, no observer): controller.*, lemma4.*, T₃
};

[[nodiscard]] constexpr const char* ToString(VerifyScope s) noexcept {
  return s == VerifyScope::kController ? "controller" : "full";
}

/// Options of a verification run. Defaults are documented in docs/verification.md "Options".
struct VerifyOptions {
  BoundAssumptions assumptions;
  InitialStates initial;
  /// Relative tolerance on ‖P₍₁₅₎ − P_numerical‖_max / ‖P_numerical‖_max and on the floating identity residuals
  /// (the Kronecker solve is backward stable; its error is a few 1e-16 × cond ≈ 1e-13 for the paper's gains). The
  /// identities' verdicts are their exact residuals; this only decides whether a note says the floating one differs.
  double identity_rel_tolerance{1e-9};
  /// Run the bound-against-simulation comparisons for the bounds that are defined.
  bool simulate_bounds{true};
  double reduced_loop_dt{1e-3};  ///< s, RK4 step of (44); reduced further for stiff gains (see .cpp)
  /// kController: the observer's checks and bounds are not evaluated (the observer argument is ignored).
  VerifyScope scope{VerifyScope::kFull};

  /// Λ's weights > 0; L_k, M_D, W, Y, ē ≥ 0; κ fraction ∈ (0, 1); tolerance ∈ (0, 1); RK4 step ∈ (0, 0.1] s;
  /// every initial state finite. @throws InputError naming the field ("verify.assumptions.lipschitz", …).
  void Validate() const;
};

/// A bound with its comparison against simulation, for reporting.
struct BoundReport {
  std::string id;          ///< "T0", "T1", "T2", "T3"
  std::optional<int> dof;  ///< for T3
  std::string lemma;       ///< "Lemma 2", …
  std::string equation;    ///< "(26)", …
  TimeBound bound;
  double printed{0.0};     ///< the paper's printed formula at the same arguments (NaN if undefined)
  bool simulated{false};
  int runs{0};
  bool all_within{false};  ///< every run evaluated and within the bound (false when any is not evaluated)
  int not_evaluated{0};    ///< runs cut off by the step budget before the bound (the note says which budget)
  double max_ratio{0.0};   ///< largest measured/bound over the runs
  std::string simulation_note;
};

struct VerifyReport {
  VerifyScope scope{VerifyScope::kFull};  ///< the scope the checks and bounds were evaluated in
  std::vector<Check> checks;
  std::vector<BoundReport> bounds;
  bool all_hold{false};       ///< AllRequiredHold(checks): every required check in scope
  bool theorem1_hold{false};  ///< the required observer.* and lemma2.* checks (Theorem 1, ESHSMO); false in
                              ///< controller scope (not evaluated)
  bool theorem2_hold{false};  ///< the required controller.* and lemma4.* checks (Theorem 2, FSTSMC)
};

/// AllRequiredHold restricted to the checks whose id starts with one of the prefixes (e.g. {"controller.",
/// "lemma4."} for Theorem 2).
[[nodiscard]] bool AllRequiredHoldWithPrefix(const std::vector<Check>& checks,
                                             const std::vector<std::string>& prefixes);

/// All checks for one gain set, in a fixed order (observer, controller, lemmas; per-DOF checks by DOF); in
/// controller scope only the controller.* and lemma4.* checks (the observer argument is not used).
/// Never throws for finite gains: a gain set that makes a quantity undefined fails the check that needs it.
/// @throws InputError from options.Validate().
[[nodiscard]] std::vector<Check> VerifyGains(const control::FstsmcGains& controller,
                                             const observer::EshsmoGains& observer, const VerifyOptions& options);

/// Checks, bounds and (if options.simulate_bounds) bound-vs-simulation; in controller scope only T₃.
/// @throws InputError from options.Validate().
[[nodiscard]] VerifyReport RunVerification(const control::FstsmcGains& controller,
                                           const observer::EshsmoGains& observer, const VerifyOptions& options);

}  // namespace uuvsmc::verify
