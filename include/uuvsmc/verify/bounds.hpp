/// @file
/// Convergence-time bounds of Lemmas 2–4 in corrected form (docs/equations.md §7.2, §7.6), and the constants
/// b₀ … d₃ of eqs. (26), (29), (33) and (53) that feed them.
///
/// Comparison ODEs (proofs/time_bounds.md):
///   Lemma 2, a = ½:  V̇ ≤ −bV + cV^½.  W = V^½ obeys Ẇ ≤ −(b/2)W + c/2, so W(t) ≤ c/b + (W₀ − c/b)e^(−bt/2);
///            W reaches c/κ (κ ∈ (0, b)) by T = (2/b) ln[(bW₀ − c)/(bc/κ − c)]; T = 0 if W₀ ≤ c/κ.
///            (The paper prints V₀ where W₀ = V₀^½ belongs, after (26) and (33).)
///   Lemma 3:         V̇ ≤ −bV − cV^a, 0 < a < 1.  Z = V^(1−a) obeys Ż ≤ −(1−a)(bZ + c), so V = 0 by
///            T = ln(1 + (b/c) V₀^(1−a)) / (b(1−a)).
///   Lemma 4:         V̇ ≤ −bV^a − cV + dV^½ with ½ < a < 1 (printed 0 < a < ½, a typo), κ₁ ∈ (0, b),
///            κ₂ ∈ (0, c). Outside Q = {κ₁V^(a−½) + κ₂V^½ < d}: V̇ ≤ −(b−κ₁)V^a − (c−κ₂)V, so Q is reached by
///            T = ln[((c−κ₂)V₀^(1−a) + b − κ₁)/(b − κ₁)] / ((c−κ₂)(1−a)) (printed in Lemma 4 with (c−κ₂)^(1−a)).
#pragma once

#include <array>
#include <optional>
#include <string>

#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/core/types.hpp"
#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/verify/matrices.hpp"

namespace uuvsmc::verify {

/// A convergence-time bound: a value where the lemma's hypotheses hold, otherwise "not defined" and why.
struct TimeBound {
  std::optional<double> value;  ///< s
  std::string reason;           ///< empty when defined; otherwise "not defined: …"
  [[nodiscard]] bool defined() const noexcept { return value.has_value(); }
};

/// Lemma 2 with a = ½ (corrected, V^½): time for V^½ to fall below c/κ from V(0) = v0.
[[nodiscard]] TimeBound Lemma2Time(double b, double c, double kappa, double v0);
/// The formula as printed after eqs. (26) and (33), with V₀ in place of V₀^½ (for the record; NaN where its
/// logarithm is not defined).
[[nodiscard]] double Lemma2TimePrinted(double b, double c, double kappa, double v0) noexcept;
/// Lemma 3: time for V to reach 0 from v0.
[[nodiscard]] TimeBound Lemma3Time(double b, double c, double a, double v0);
/// Lemma 4 (corrected exponent range ½ < a < 1 and time formula): time to reach Q from v0 (0 if v0 ∈ Q).
[[nodiscard]] TimeBound Lemma4Time(double b, double c, double d, double a, double kappa1, double kappa2,
                                   double v0);
/// Lemma 4's time formula as printed in Lemma 4, 1/(c−κ₂)^(1−a) × ln(…) (for the record).
[[nodiscard]] double Lemma4TimePrinted(double b, double c, double a, double kappa1, double kappa2,
                                       double v0) noexcept;
/// Whether V lies in Lemma 4's set Q = {κ₁V^(a−½) + κ₂V^½ < d}.
[[nodiscard]] bool InLemma4Region(double v, double a, double d, double kappa1, double kappa2) noexcept;

/// Assumptions the bounds need that the paper does not quantify (defaults and their sources:
/// docs/verification.md "Options").
struct BoundAssumptions {
  LyapunovWeights weights;             ///< Λ of Lemma 1
  double lipschitz{6.0946};            ///< L_k of Assumption 5 (1/s)
  double xdot2_bound{0.028581};        ///< M_D ≥ ‖ẋ₂‖ (eq. (23))
  double sgn_integral_bound{1.0};      ///< W ≥ |∫₀ᵗ sgn(e₁ᵢ)dτ| per channel (s), bounds ‖B̄₁‖ of eq. (24)
  double e2_bound_assumed{0.26};       ///< an assumed ē ≥ ‖e₂‖ for the informational Lemma 3 check
  double gamma_dot_bound{0.05};        ///< Y ≥ |Γ̇ᵢ| (corrected from |Γᵢ|, docs/equations.md §7.7)
  double kappa_fraction{0.5};          ///< κ = fraction × b (and κ₂ = fraction × c) in Lemmas 2 and 4
};

/// The constants of eqs. (26), (29) and (33) for an observer with `channels` identical channels. ε and ε₁ of
/// the paper are chosen optimally (ε = ‖P‖/L_k), which with the corrected L_k² of (21) gives
/// b₀ = (λ_min(Λ) − 2‖P‖L_k)/λ_max(P). Norms are spectral (the Frobenius norm of the paper's §2.1 only
/// weakens every bound). NaN marks a quantity whose prerequisites fail (e.g. ē when b₀ ≤ 0).
struct ObserverConstants {
  double lambda_min_lambda{0.0};  ///< λ_min(Λ)
  double p_min{0.0};              ///< λ_min(P)
  double p_max{0.0};              ///< λ_max(P) = ‖P‖
  double p_frobenius{0.0};        ///< ‖P‖_F of the channels×2 square matrix (for the as-printed check)
  double b0{0.0};                 ///< 1/s
  double b0_as_printed{0.0};      ///< with L_k (not L_k²) and ‖P‖_F, as printed
  double b1_norm{0.0};            ///< bound on ‖B̄₁‖ of (24) from |sgn| ≤ 1, |∫sgn| ≤ W
  double c0{0.0};
  double kappa0{0.0};
  double e_bar{0.0};              ///< ē = (c₀/κ₀)/√λ_min(P), the bound on ‖e‖ in Q₀ (NaN if b₀ ≤ 0)
  double p11_min{0.0};            ///< λ_min(P₁₁)
  double p11_max{0.0};            ///< λ_max(P₁₁) = ‖P₁₁‖
  double b1{0.0};                 ///< 1/s
  double c1{0.0};                 ///< with ē from Q₀ (NaN if ē is)
  double c1_assumed{0.0};         ///< with ē = e2_bound_assumed
  double mu1{0.0};
  double mu2{0.0};
  double p1prime_min{0.0};
  double p1prime_max{0.0};
  double p2prime_min{0.0};
  double mprime_norm{0.0};        ///< ‖M′‖ (derived M′)
  double b2{0.0};
  double c2{0.0};
  double kappa2{0.0};
};

[[nodiscard]] ObserverConstants ComputeObserverConstants(const observer::EshsmoGains& gains,
                                                         const BoundAssumptions& assumptions,
                                                         int channels = kObserverChannels);

/// The constants of eq. (53) for one DOF, corrected: b₃ = λ_min(Π)^(1/(2m−2)) λ_min(Π₁)/λ_max(Π) (the √6^(1/(m−1))
/// of the paper comes from the false lower bound (50)), c₃ = λ_min(Π₂)/λ_max(Π), d₃ = Y‖ζ‖/√λ_min(Π).
struct ControllerConstants {
  double a3{0.0};
  double pi_min{0.0};
  double pi_max{0.0};
  double pi1_min{0.0};
  double pi2_min{0.0};
  double zeta_norm{0.0};
  double b3{0.0};   ///< NaN if Π is not positive definite
  double c3{0.0};
  double d3{0.0};
  double kappa31{0.0};
  double kappa32{0.0};
};

[[nodiscard]] ControllerConstants ComputeControllerConstants(const DofGains& gains,
                                                             const BoundAssumptions& assumptions);

/// Initial states at which the bounds are evaluated. Defaults: the paper's scenarios at t = 0
/// (docs/verification.md "Options"): observer e₁(0) = 0 (x̂₁(0) = x₁(0)), e₂(0) = x₂(0) of scenario 2;
/// tracking error and its rate of scenario 1, z(0) = 0.
struct InitialStates {
  Vector12 observer_e1{Vector12::Zero()};
  Vector12 observer_e2{(Vector12() << 0.25980762113533157, 0.25980762113533157, 0.0, 0.0, 0.0, 0.0,  //
                        0.0, 0.07988273372186565, 0.05252245519186864, 0.12845171748989112, 0.0,
                        0.11870825680591476)
                           .finished()};
  Vector6 tracking_error{(Vector6() << -5.0, 3.0, 0.5, -0.03490658503988659, 0.03490658503988659,
                          0.03490658503988659)
                             .finished()};  ///< e_η(0) = η(0) − η_d(0) (m, rad)
  Vector6 tracking_error_rate{(Vector6() << -0.25, 0.0, -0.05, 0.0, 0.0, 0.0).finished()};  ///< ė(0)
  Vector6 z{Vector6::Zero()};  ///< z(0) of (44)
};

/// T₀ … T₃ as the proofs chain them: T₀ from V₀(e(0)); T₁ from V₁ ≤ λ_max(P₁₁)ē² at T₀ (or V₁(e₁(0)) if T₀ = 0);
/// T₂ from V₂ ≤ λ_max(P′₁)(ē² + channels β₃²W²) at T₀ + T₁; T₃ per DOF from V(ξ(0)) with
/// s(0) = ė(0) + C e(0).
struct TimeBounds {
  TimeBound t0;
  TimeBound t1;
  TimeBound t2;
  std::array<TimeBound, kDof> t3;
  double t0_printed{0.0};  ///< the formula printed after (26), at the same arguments (NaN if undefined)
  double t2_printed{0.0};
  std::array<double, kDof> t3_lemma4_printed{};  ///< Lemma 4's own printed formula
};

[[nodiscard]] TimeBounds ComputeTimeBounds(const control::FstsmcGains& controller,
                                           const observer::EshsmoGains& observer,
                                           const BoundAssumptions& assumptions, const InitialStates& initial);

}  // namespace uuvsmc::verify
