/// @file
/// Theorem 2 (FSTSMC, eq. (41)) in certify mode (docs/certify.md "Theorem 2"): per DOF, a split of V̇ of eq. (46)
/// chosen from the whole family of valid splits (proofs/vdot_family.md), decided exactly in rationals, its
/// certified decay rates t₁, t₂, and the time bound T₃ and ultimate bound on |s| of Lemma 4 (corrected) from the
/// initial set; beside them the reduced loop (44), continuous and sampled at Δt, under worst-case bang-bang Γ̇.
///
/// Per DOF, V = ξᵀΠξ, ξ = [⌈s⌋^((m−1)/m), s, z], and for every multiplier (a, b, c)
///   V̇ = −Ω ξᵀΠ₁(a,b,c)ξ − ξᵀΠ₂(a,b,c)ξ + Γ̇ ζξ,   Ω = |s|^(−1/m).
/// A certificate is (a, b, c) and rationals ℓ, t₁, t₂ > 0 with Π − ℓI ≻ 0, Π₁(a,b,c) − t₁Π ≻ 0 and
/// Π₂(a,b,c) − t₂Π ≻ 0; then V̇ ≤ −t₁ℓ^(1/(2m−2)) V^(a₃) − t₂V + Y‖ζ‖(V/ℓ)^½, a₃ = (2m−3)/(2m−2), which is
/// Lemma 4's inequality (docs/equations.md §7.6).
#pragma once

#include <cstdint>

#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/verify/certify.hpp"
#include "uuvsmc/verify/certify_assumptions.hpp"
#include "uuvsmc/verify/matrices.hpp"

namespace uuvsmc::verify {

/// Options of CertifyTheorem2.
struct Theorem2Options {
  /// Simulate the reduced loop (44) beside the certified bounds (the simulated counterparts, the sampled-loop
  /// bound and the falsification search). The verdicts of positive gain sets do not depend on it.
  bool simulate{true};
  /// Search the family of splits for the largest common rate t (Π₁(a,b,c) ⪰ tΠ, Π₂(a,b,c) ⪰ tΠ; Ipopt from the
  /// closed-form member, then rationalised and re-checked exactly). Off: the closed-form member alone.
  bool optimise_split{true};
  /// s: the largest RK4 step of the continuous-time reduced loop (smaller where the gains need it).
  double reduced_dt{1e-3};
  /// s: the controller period Δt of the sampled reduced loop (the scenario's; ζ advanced at Δt as control::Fstsmc).
  double sample_dt{1e-3};
  /// Worst-case trajectories tried per DOF and initial corner (bang-bang Γ̇ = ±Y: on the sign of z, of s, of
  /// z + λs, and at random switching times).
  int falsification_runs{8};
  /// Steps of one reduced-loop run at most (the horizon is cut there; see Theorem2Bounds "meaning").
  long max_steps{100000};
  std::uint64_t seed{20240241};  ///< of the random switching times

  /// reduced_dt, sample_dt ∈ (0, 1] s; falsification_runs ∈ [0, 1000]; max_steps ∈ [100, 10⁸].
  /// @throws InputError naming the field ("theorem2.reduced_dt", …).
  void Validate() const;
};

/// Certifies Theorem 2 for the gains under the assumptions (docs/certify.md "Theorem 2").
/// Conditions: `theorem2.m_gt_2`; per DOF `theorem2.gains_positive` and `theorem2.decomposition` (certificate
/// kind "decomposition-lmi"). Bounds per DOF: "T3", "ultimate_s" (certified, with simulated counterparts from the
/// reduced loop under bang-bang Γ̇ = ±Y) and "ultimate_s_sampled" (the sampled loop at options.sample_dt).
/// @pre assumptions.gamma_dot_bound is set (the caller derives its default).
/// @throws InputError for invalid options, an unset or negative/non-finite Y, or a negative/non-finite
///         s0_bound, z0_bound; kappa_fraction outside (0, 1).
[[nodiscard]] TheoremReport CertifyTheorem2(const control::FstsmcGains& gains, const CertifyAssumptions& assumptions,
                                            const Theorem2Options& options);

}  // namespace uuvsmc::verify
