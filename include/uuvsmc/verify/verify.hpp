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

/// Options of a verification run. Defaults are documented in docs/verification.md "Options".
struct VerifyOptions {
  BoundAssumptions assumptions;
  InitialStates initial;
  /// Relative tolerance on ‖P₍₁₅₎ − P_numerical‖_max / ‖P_numerical‖_max and on the identity residuals
  /// (the Kronecker solve is backward stable; its error is a few 1e-16 × cond ≈ 1e-13 for the paper's gains).
  double identity_rel_tolerance{1e-9};
  /// Run the bound-against-simulation comparisons for the bounds that are defined.
  bool simulate_bounds{true};
  double reduced_loop_dt{1e-3};  ///< s, RK4 step of (44); reduced further for stiff gains (see .cpp)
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
  bool all_within{false};
  double max_ratio{0.0};   ///< largest measured/bound over the runs
  std::string simulation_note;
};

struct VerifyReport {
  std::vector<Check> checks;
  std::vector<BoundReport> bounds;
  bool all_hold{false};       ///< AllRequiredHold(checks)
  bool theorem1_hold{false};  ///< the required observer.* and lemma2.* checks (Theorem 1, ESHSMO)
  bool theorem2_hold{false};  ///< the required controller.* and lemma4.* checks (Theorem 2, FSTSMC)
};

/// AllRequiredHold restricted to the checks whose id starts with one of the prefixes (e.g. {"controller.",
/// "lemma4."} for Theorem 2).
[[nodiscard]] bool AllRequiredHoldWithPrefix(const std::vector<Check>& checks,
                                             const std::vector<std::string>& prefixes);

/// All checks for one gain set, in a fixed order (observer, controller, lemmas; per-DOF checks by DOF).
/// Never throws for finite gains: a gain set that makes a quantity undefined fails the check that needs it.
[[nodiscard]] std::vector<Check> VerifyGains(const control::FstsmcGains& controller,
                                             const observer::EshsmoGains& observer, const VerifyOptions& options);

/// Checks, bounds and (if options.simulate_bounds) bound-vs-simulation.
[[nodiscard]] VerifyReport RunVerification(const control::FstsmcGains& controller,
                                           const observer::EshsmoGains& observer, const VerifyOptions& options);

}  // namespace uuvsmc::verify
