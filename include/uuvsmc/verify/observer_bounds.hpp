/// @file
/// The rigorous ingredients of Theorem 1 in certify mode (verify/certify_observer.hpp, proofs/observer_sliding.md):
/// enclosures of the L1 norms of the impulse response g of G(s) = s/(s² + μ₁s + μ₂) of the reduced error system
/// (31), the per-channel bounds they give on |e₂| and |ė₂| while e₁ = 0 slides, and from them Y, the bound on Γ̇
/// of (44) under the observer.
#pragma once

#include <array>
#include <string>

#include "uuvsmc/core/types.hpp"
#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/verify/certify_assumptions.hpp"

namespace uuvsmc::verify {

/// The roots of s² + μ₁s + μ₂ (decided exactly from the rational gains: the sign of μ₁² − 4μ₂).
enum class RootCase {
  kRealDistinct,  ///< −a, −b, 0 < a < b
  kRepeated,      ///< −a twice, a = μ₁/2
  kComplex,       ///< −σ ± iω, σ = μ₁/2, ω = √(μ₂ − σ²)
};

[[nodiscard]] constexpr const char* ToString(RootCase c) noexcept {
  switch (c) {
    case RootCase::kRealDistinct: return "real-distinct";
    case RootCase::kRepeated: return "repeated";
    case RootCase::kComplex: return "complex";
  }
  return "unknown";
}

/// Rigorous enclosures of the norms of g (proofs/observer_sliding.md §3), from the gains as exact rationals.
/// Closed forms, with t* the first zero of g:
///   real distinct: ‖g‖₁ = (2/b)e^(−a t*), t* = ln(b/a)/(b − a);     ‖ġ‖₁ = 1 + 2e^(−μ₁t*)
///   repeated:      ‖g‖₁ = 2/(a e),       t* = 1/a;                  ‖ġ‖₁ = 1 + 2e^(−2)
///   complex:       ‖g‖₁ = (2/√μ₂) e^(−σt*)/(1 − e^(−σπ/ω)), t* = atan(ω/σ)/ω;   ‖ġ‖₁ = 1 + 2e^(−2σt*)/(1 − e^(−σπ/ω))
/// The only non-exact step trusted is libm's exp, widened by 2 ulp outward (glibc's exp is accurate to < 1 ulp);
/// +, −, ×, ÷ and √ are outward-rounded (src/verify/interval.hpp), ln is enclosed by checking a libm candidate with
/// that exp, atan by its alternating Taylor series with the remainder bound, π by the two doubles around it.
struct SlidingNorms {
  RootCase root_case{RootCase::kRealDistinct};
  std::string discriminant;  ///< μ₁² − 4μ₂ as an exact rational "p/q"
  std::string mu1;           ///< μ₁ = β₂/β₁, exact
  std::string mu2;           ///< μ₂ = β₃/β₁, exact
  double l1_lo{0.0};         ///< ‖g‖₁ ∈ [l1_lo, l1_hi]
  double l1_hi{0.0};
  double tv_lo{0.0};         ///< ‖ġ‖₁ (the total variation of g) ∈ [tv_lo, tv_hi]
  double tv_hi{0.0};
  double lobe_lo{0.0};       ///< ∫₀^t* g = F(t*) (the first lobe; ∫₀ᵗ|g| ≤ it for t ≤ t*) ∈ [lobe_lo, lobe_hi]:
  double lobe_hi{0.0};       ///< e^(−at*)/b, 1/(ae), e^(−σt*)/√μ₂
  double tail_lo{0.0};       ///< sup_{t ≥ t*} |g(t)| ∈ [tail_lo, tail_hi]: |g| at its first extremum 2t*,
  double tail_hi{0.0};       ///< e^(−μ₁t*), e^(−2), e^(−2σt*)
  double first_zero{0.0};    ///< t*, s (midpoint of its enclosure)
  double decay_rate{0.0};    ///< a lower bound on the slowest root's |Re| (a, a or σ), 1/s
  double dot_peak_hi{0.0};   ///< an upper bound on sup_t |ġ(t)|: √(μ₁² + μ₂) (proofs/observer_sliding.md §4)
  bool enclosed{false};      ///< false when the enclosure could not be computed (it is then [0, +∞])
};

/// @pre gains.Validate() passes.
[[nodiscard]] SlidingNorms ComputeSlidingNorms(const observer::EshsmoGains& gains);

/// [lo, hi] ⊇ e2_0 + δ‖g‖₁ (the sufficient peak bound of one channel) and ⊇ δ‖g‖₁ (its ultimate bound), outward
/// rounded from the enclosure of ‖g‖₁; [0, +∞] when norms.enclosed is false.
[[nodiscard]] std::array<double, 2> PeakBoundEnclosure(double e2_0, double delta, const SlidingNorms& norms) noexcept;
/// [lo, hi] ⊇ max(e2_0 + δF(t*), e2_0 sup_{t≥t*}|g| + δ‖g‖₁), the split bound on sup_t(|g(t)|e2_0 + δ∫₀ᵗ|g|):
/// the first term covers t ≤ t* (|g| ≤ 1, ∫₀ᵗ|g| ≤ F(t*)), the second t ≥ t* (proofs/observer_sliding.md §2). Never
/// above PeakBoundEnclosure; [0, +∞] when norms.enclosed is false (e2_0 exactly when δ = 0).
[[nodiscard]] std::array<double, 2> SplitPeakBoundEnclosure(double e2_0, double delta,
                                                            const SlidingNorms& norms) noexcept;
[[nodiscard]] std::array<double, 2> UltimateBoundEnclosure(double delta, const SlidingNorms& norms) noexcept;

/// The smallest valid bound on ‖B̄₁‖ of (24) over `channels` identical channels, given only |sgn(e₁)| ≤ 1 and
/// |∫sgn(e₁)| ≤ W: the supremum of the convex ‖B̄₁‖ over that box, at a vertex,
///   √channels · max_{σ=±1} ‖(−2p₁₂(β₂ + σβ₃W), −2p₁₂β₁ − 2p₂₂(β₂ + σβ₃W))‖₂
/// (proofs/observer_sliding.md §7; docs/paper_errors.md E6). Not used by the audit checks, which keep the paper's
/// chain with the triangle-inequality bound formulas::B1NormBound.
[[nodiscard]] double B1NormSharp(double p12, double p22, double beta1, double beta2, double beta3,
                                 double sgn_integral_bound, int channels) noexcept;

/// The observer's assumptions Theorem 1 and GammaDotBound read: every xdot2_bound[i] and e2_initial[i] finite and
/// ≥ 0. @throws InputError naming "assumptions.xdot2_bound[i]" or "assumptions.e2_initial[i]".
void ValidateObserverAssumptions(const CertifyAssumptions& assumptions);

/// Options of GammaDotBound.
struct GammaDotOptions {
  /// rad; |θ(t)| ≤ this along the run (T(Θ) of J = blockdiag(R, T) grows as 1/cos θ). An assumption, default 30°.
  double pitch_bound{0.5235987755982988};
  /// @throws InputError ("gamma_dot.pitch_bound") unless finite and in [0, 1.5] rad.
  void Validate() const;
};

/// Y ≥ sup_t |Γ̇ᵢ(t)| per DOF under the observer, Γ = J e_τ + C_s e_v_f (docs/equations.md §6, e_v_f = channels
/// 0…5 of e₂, e_τ = channels 6…11), Γ̇ = J̇e_τ + Jė_τ + C_sė_v_f, from the sliding-mode bounds of the reduced system:
///   |e₂ⱼ| ≤ Eⱼ = SplitPeakBoundEnclosure (≤ e2_0ⱼ + δⱼ‖g‖₁),   |ė₂ⱼ| ≤ Dⱼ = √(μ₁² + μ₂) e2_0ⱼ + δⱼ(1 + ‖ġ‖₁)
/// (the transfer from ẋ₂ to ė₂ is s²/(s² + μ₁s + μ₂) = 1 − (μ₁s + μ₂)/(s² + μ₁s + μ₂), whose impulse response is
/// δ(t) + ġ(t)). Rows of J and J̇ are bounded with ‖ω‖₂ ≤ angular_rate_bound (ω = T(Θ)⁻¹Θ̇, the vehicle's body
/// angular velocity, any angular current included; 2-norm),
/// |θ| ≤ pitch_bound: |(Rv)ᵢ| ≤ ‖v‖₂, |(Ṙv)ᵢ| ≤ ‖ω‖‖v‖₂, and the T, Ṫ rows of proofs/observer_sliding.md §5.
/// Valid only while sliding holds: a component is +∞ when some channel's Eⱼ is not below β₁ (or the enclosure
/// could not be computed). Upper ends of interval enclosures.
/// @throws InputError as CertifyTheorem1 for the assumptions, or from options.Validate().
[[nodiscard]] Vector6 GammaDotBound(const observer::EshsmoGains& gains, const CertifyAssumptions& assumptions,
                                    const Matrix6& c_s, const GammaDotOptions& options = {});

}  // namespace uuvsmc::verify
