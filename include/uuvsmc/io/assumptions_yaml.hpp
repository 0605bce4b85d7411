/// @file
/// The assumptions of certify mode as input (docs/certify.md "Assumptions"): `verify --assume FILE` (a YAML mapping
/// of the keys below) and the same keys in an `assumptions:` section of a gains or a scenario file. Keys, shapes
/// and what each accepts:
///   xdot2_bound:        12 numbers ≥ 0 (or one for all channels)   δᵢ ≥ sup |ẋ₂,ᵢ|
///   e2_initial:         12 numbers ≥ 0 (or one)                    |e₂,ᵢ(0)| ≤ this
///   angular_rate_bound: a number ≥ 0, rad/s
///   lipschitz:          a number > 0, 1/s                          L_k of Assumption 5
///   lambda:             [λ₁, λ₂], both > 0                         Λ = blockdiag(λ₁I, λ₂I) ≻ 0
///   sgn_integral_bound: a number > 0, s                            W
///   gamma_dot_bound:    6 numbers ≥ 0 (or one)                     Yᵢ ≥ sup |Γ̇ᵢ|
///   s0_bound, z0_bound: 6 numbers ≥ 0 (or one)                     the initial set of Theorem 2
///   kappa_fraction:     a number in (0, 1)
/// Precedence when several sources give a key: --assume > gains file > scenario file > derived default.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "uuvsmc/core/types.hpp"
#include "uuvsmc/verify/certify_assumptions.hpp"

namespace uuvsmc::io {

/// The keys one source gave (each optional: a key left out keeps the value of the next source down).
struct AssumptionsInput {
  std::optional<std::array<double, 12>> xdot2_bound;
  std::optional<std::array<double, 12>> e2_initial;
  std::optional<double> angular_rate_bound;
  std::optional<double> lipschitz;
  std::optional<std::array<double, 2>> lambda;
  std::optional<double> sgn_integral_bound;
  std::optional<Vector6> gamma_dot_bound;
  std::optional<Vector6> s0_bound;
  std::optional<Vector6> z0_bound;
  std::optional<double> kappa_fraction;
};

/// The keys of an assumptions mapping, in the order of CertifyAssumptions' fields (and of the provenance lines).
inline constexpr std::array<const char*, 10> kAssumptionKeys{
    "xdot2_bound",     "e2_initial", "angular_rate_bound", "lipschitz",     "lambda", "sgn_integral_bound",
    "gamma_dot_bound", "s0_bound",   "z0_bound",           "kappa_fraction"};

/// Parses the text of an `--assume` file: one YAML mapping of the keys above (an `assumptions:` wrapper is not
/// needed and not accepted). `field` names the file in messages ("--assume"); the keys are named as written
/// ("lipschitz"). @throws InputError (key, value, allowed) for malformed YAML, a document that is not a mapping,
/// an unknown or repeated key, a value that is not a finite number, a list of the wrong length, a value out of its
/// range (above) — one line naming the key.
[[nodiscard]] AssumptionsInput ParseAssumptionsYaml(const std::string& text, const std::string& field);

/// Reads (io::ReadInputFile) and parses an `--assume` file. @throws InputError as ReadInputFile and
/// ParseAssumptionsYaml.
[[nodiscard]] AssumptionsInput LoadAssumptionsYaml(const std::string& path, const std::string& field = "--assume");

/// The `assumptions:` section of a gains or scenario file (already accepted by their own parsers, which validate
/// it the same way), or nullopt when the file has none. Keys are named "assumptions.KEY".
/// @throws InputError as ParseAssumptionsYaml.
[[nodiscard]] std::optional<AssumptionsInput> LoadAssumptionsSection(const std::string& path,
                                                                     const std::string& field);

/// Replaces in `a` every field `input` gives, and records for each one "KEY = VALUE: SOURCE" in `provenance`
/// (indexed as the fields of CertifyAssumptions; see AssumptionsProvenance).
void ApplyAssumptions(const AssumptionsInput& input, const std::string& source, verify::CertifyAssumptions* a,
                      std::array<std::string, 10>* provenance);

/// "KEY = VALUE" for field i (0…9, the order of CertifyAssumptions: xdot2_bound, e2_initial, angular_rate_bound,
/// lipschitz, lambda, sgn_integral_bound, gamma_dot_bound, s0_bound, z0_bound, kappa_fraction) of `a`, numbers in
/// shortest round-trip form; gamma_dot_bound unset is "derived by the theorem".
[[nodiscard]] std::string AssumptionValueText(const verify::CertifyAssumptions& a, int field);

}  // namespace uuvsmc::io
