/// @file
/// Theorem 1 (ESHSMO, [Paper, Eq. (12)]) in certify mode (docs/certify.md "Theorem 1"), by sliding invariance and a
/// peak bound of the reduced linear error system, and Y (the bound on Γ̇ of (44)) under the observer. The argument
/// is derived and machine-checked in proofs/observer_sliding.md:
///
/// Per channel i (12 channels), e₁ = x₁ − x̂₁, e₂ = x₂ − x̂₂. With x̂₁(0) = x₁(0) (the observer's initialisation,
/// docs/equations.md §5.2 [A]) the set e₁ = 0 is invariant (Filippov sliding, sgn_eq(e₁ᵢ) = e₂ᵢ/β₁) as long as
/// every |e₂ᵢ| < β₁, and on it, with q = ∫e₂ (q(0) = 0), (e₂, q) follow the linear system (31):
///   ė₂ = −μ₁e₂ − μ₂q + ẋ₂,   q̇ = e₂,   μ₁ = β₂/β₁, μ₂ = β₃/β₁   (e₃ of (31) is −μ₂q).
/// With g the impulse response of G(s) = s/(s² + μ₁s + μ₂) (g(0) = 1, |g| ≤ 1):
///   |e₂ᵢ(t)| ≤ |g(t)||e₂ᵢ(0)| + δᵢ∫₀ᵗ|g| ≤ |e₂ᵢ(0)| + δᵢ‖g‖₁,   δᵢ ≥ sup|ẋ₂ᵢ|,
/// and the bound is attained by the bang-bang input ẋ₂ = ±δ sgn(g(T − τ)). So |e₂ᵢ(0)| + δᵢ‖g‖₁ < β₁ for every
/// channel proves e₁ ≡ 0 for all t ≥ 0 and the ultimate bound δᵢ‖g‖₁ on |e₂ᵢ|, approached exponentially; a
/// channel whose worst-case peak sup_t(|g(t)||e₂ᵢ(0)| + δᵢ∫₀ᵗ|g|) exceeds β₁ is refuted by that input, simulated on
/// the reduced system and on observer::Eshsmo (Counterexample::state = [e₁(0), e₂(0), q(0), T, δ]). The rigorous
/// norms and GammaDotBound (Y under the observer) are in verify/observer_bounds.hpp, included here.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "uuvsmc/core/types.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/verify/certify.hpp"
#include "uuvsmc/verify/certify_assumptions.hpp"
#include "uuvsmc/verify/observer_bounds.hpp"

namespace uuvsmc::verify {

/// g(t) and ∫₀ᵗ|g| in floating point from the closed forms (for the falsification search and reports, not for
/// verdicts).
[[nodiscard]] double ImpulseResponse(double mu1, double mu2, double t) noexcept;
[[nodiscard]] double ImpulseResponseAbsIntegral(double mu1, double mu2, double t) noexcept;

/// The worst-case peak sup_{0≤t≤horizon} (|g(t)| e2_0 + δ∫₀ᵗ|g|) on a grid of step dt (floating point), and the
/// time T at which it is reached: the bang-bang input of that T attains it.
struct WorstCasePeak {
  double peak{0.0};
  double time{0.0};
};
[[nodiscard]] WorstCasePeak FindWorstCasePeak(double mu1, double mu2, double e2_0, double delta, double horizon,
                                              double dt) noexcept;

/// Options of CertifyTheorem1.
struct Theorem1Options {
  /// Falsify failed channels: simulate the bang-bang counterexample on the reduced system and on observer::Eshsmo.
  bool simulate_counterexamples{true};
  /// Run the discrete observer on the worst-case input at each of sampling_dts (bound "ultimate_e2_sampled").
  bool sampling_study{true};
  std::vector<double> sampling_dts{1e-4, 1e-3};  ///< s, the observer's forward-Euler step in the sampling study
  /// s; the falsification and sampling horizon. 0: automatic, 12 time constants of the slowest root (≥ 1 s),
  /// capped at kMaxTheorem1Horizon.
  double horizon{0.0};
  double counterexample_dt{1e-4};  ///< s, the observer step when a counterexample is replayed on observer::Eshsmo
  /// The vehicle of the full-observer simulations (the argument itself does not depend on it: f₁ cancels on e₁ = 0).
  model::VehicleParams vehicle{model::VehicleParams::Paper()};

  /// sampling_dts each in (0, 0.01] s, horizon 0 or in [1e-3, kMaxTheorem1Horizon] s, counterexample_dt in
  /// (0, 1e-3] s, all finite. @throws InputError naming the field ("theorem1.horizon", …).
  void Validate() const;
};

/// s; the longest falsification/sampling horizon (one channel at 1e-4 s is then 6·10⁵ observer steps).
inline constexpr double kMaxTheorem1Horizon = 60.0;

/// Theorem 1 in certify mode. Conditions: "theorem1.hurwitz" (μ₁, μ₂ > 0, exact rationals) and, per channel
/// (Condition::channel 0…11: x, y, z, φ, θ, ψ of η/v_f, then u, v, w, p, q, r of v_r/τ_MD),
/// "theorem1.sliding_invariance" with a certificate of kind "sliding-l1" (numbers beta1, beta2, beta3, mu1, mu2,
/// discriminant, delta, e2_0 exact; g_l1 and bound = e2_0 + delta·g_l1 as enclosures; margin (β₁ − bound)/β₁) or,
/// where that bound is not below β₁ but the split one is, "sliding-l1-split" (also g_lobe = F(t*) and
/// g_tail = sup_{t≥t*}|g|; bound = max(e2_0 + delta·g_lobe, e2_0·g_tail + delta·g_l1)).
/// Bounds (CertifiedBound::dof holds the channel 0…11): "ultimate_e2" δᵢ‖g‖₁ per channel, "peak_e2" the bound on
/// sup_t|e₂ᵢ|, "decay_rate" (no channel), and, when sampling_study, "ultimate_e2_sampled" per sampling step for
/// the channel with the largest bound, with the measured sup|e₂| of the discrete observer. Inverse margin
/// "xdot2_scale": the largest factor on every δᵢ for which the sufficient condition still holds.
/// @throws InputError from gains.Validate() or options.Validate(), or naming "assumptions.xdot2_bound" /
///         "assumptions.e2_initial" for a negative or non-finite entry.
[[nodiscard]] TheoremReport CertifyTheorem1(const observer::EshsmoGains& gains, const CertifyAssumptions& assumptions,
                                            const Theorem1Options& options);

}  // namespace uuvsmc::verify
