/// @file
/// The matrices of the paper's stability proofs, in closed form from the gains, and an independent numerical
/// Lyapunov solver to check eq. (15) against. The closed forms are the double instantiations of the templates of
/// verify/formulas.hpp (the source the interval certificate, tune's AutoDiff and the GiNaC proofs also use).
///
/// Observer (Theorem 1). Per channel (12 identical channels, the gains are scalars):
///   Ā = [−l₁ 1; −l₂ 0]                                            [Paper, Eq. (14)]
///   P = [p₁₁ p₁₂; p₁₂ p₂₂] with  p₁₁ = (λ₁ + l₂ λ₂)/(2 l₁),  p₁₂ = −λ₂/2,
///       p₂₂ = λ₁/(2 l₁ l₂) + λ₂/(2 l₁) + l₁ λ₂/(2 l₂)            [Paper, Eq. (15)]
///   so that ĀᵀP + PĀ = −diag(λ₁, λ₂); the 24×24 matrices are these 2×2 blocks ⊗ I₁₂ (proofs/lyapunov_p.md).
///   After e₁ slides (31): μ₁ = β₂/β₁, μ₂ = β₃/β₁, A′ = [−μ₁ 1; −μ₂ 0],
///   P′₁ = [μ₁²/2 + μ₂, −μ₁/2; −μ₁/2, 1],  P′₂ = [μ₁³ + μ₁μ₂, −μ₁²; −μ₁², μ₁]  [Paper, Eqs. (32)–(33)],
///   M′ = [μ₁² + 2μ₂, −μ₁] (derived, docs/equations.md §7.3; printed: [2μ₂ + μ₂², −μ₁]).
///
/// Controller (Theorem 2), per DOF with K_j → k_j, ξ = [⌈s⌋^((m−1)/m), s, z], Ω = |s|^(−1/m):
///   Π  = ½ [2m/(m−1) k₃ + k₁², k₁k₂, −k₁; k₁k₂, 2k₄ + k₂², −k₂; −k₁, −k₂, 2]        [Paper, Eq. (45)]
///   Π₁, Π₂ as reconstructed in docs/equations.md §7.4, with V̇ = −Ω ξᵀΠ₁ξ − ξᵀΠ₂ξ + Γ̇ ζξ, ζ = [−k₁, −k₂, 2]
///   [Paper, Eq. (46)] (proofs/vdot_decomposition.md).
#pragma once

#include <Eigen/Core>

#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/core/types.hpp"
#include "uuvsmc/observer/gains.hpp"

namespace uuvsmc::verify {

using Matrix2 = Eigen::Matrix<double, 2, 2>;
using Vector2 = Eigen::Matrix<double, 2, 1>;
using RowVector2 = Eigen::Matrix<double, 1, 2>;
using RowVector3 = Eigen::Matrix<double, 1, 3>;
using Matrix24 = Eigen::Matrix<double, 24, 24>;

/// Number of observer channels: x₁ = [η; v_r] ∈ ℝ¹² (docs/equations.md §5.1).
inline constexpr int kObserverChannels = 12;

/// The weights Λ = blockdiag(λ₁ I₁₂, λ₂ I₁₂) of Lemma 1. The paper asks only for a positive diagonal Λ; the
/// default Λ = I is an assumption (docs/verification.md).
struct LyapunovWeights {
  double lambda1{1.0};
  double lambda2{1.0};
};

// ----------------------------------------------------------------------------------------------------------------
// Observer

/// Ā of one channel [Paper, Eq. (14)].
[[nodiscard]] Matrix2 AbarChannel(const observer::EshsmoGains& gains) noexcept;
/// The 24×24 Ā = [−l₁ I₁₂, I₁₂; −l₂ I₁₂, 0] [Paper, Eq. (14)], ordered e = [e₁; e₂].
[[nodiscard]] Matrix24 Abar(const observer::EshsmoGains& gains) noexcept;
/// P of one channel as printed in eq. (15).
[[nodiscard]] Matrix2 PChannel(const observer::EshsmoGains& gains, const LyapunovWeights& w) noexcept;
/// The 24×24 P of eq. (15), ordered e = [e₁; e₂].
[[nodiscard]] Matrix24 PClosedForm(const observer::EshsmoGains& gains, const LyapunovWeights& w) noexcept;
/// Λ = blockdiag(λ₁ I₁₂, λ₂ I₁₂).
[[nodiscard]] Matrix24 LambdaMatrix(const LyapunovWeights& w) noexcept;

/// Solves AᵀX + XA = −Q for X by the vectorised (Kronecker) linear system (I ⊗ Aᵀ + Aᵀ ⊗ I) vec X = −vec Q
/// with a partial-pivot LU, independently of any closed form. Dynamic sizes: not for the hot path.
/// @returns X (NaN-filled if the system is singular or numerically so, reciprocal condition ≤ 1e3 ε: A has
///          eigenvalues with λᵢ + λⱼ ≈ 0).
[[nodiscard]] Eigen::MatrixXd SolveLyapunov(const Eigen::MatrixXd& a, const Eigen::MatrixXd& q);

/// μ₁ = β₂/β₁ and μ₂ = β₃/β₁ of eq. (31).
[[nodiscard]] double Mu1(const observer::EshsmoGains& gains) noexcept;
[[nodiscard]] double Mu2(const observer::EshsmoGains& gains) noexcept;
/// A′ of the reduced error system (31), one channel: ė′ = A′e′ + [ẋ₂; 0].
[[nodiscard]] Matrix2 APrime(double mu1, double mu2) noexcept;
/// P′₁ of eq. (32), one channel.
[[nodiscard]] Matrix2 P1Prime(double mu1, double mu2) noexcept;
/// P′₂ as printed in eq. (33), one channel.
[[nodiscard]] Matrix2 P2Prime(double mu1, double mu2) noexcept;
/// M′ as derived from (31)–(32): the row with V̇₂ = −e′ᵀP′₂e′ + ẋ₂ M′e′, i.e. 2 × the first row of P′₁.
[[nodiscard]] RowVector2 MPrimeDerived(double mu1, double mu2) noexcept;
/// M′ as printed in eq. (33): [2μ₂ + μ₂², −μ₁] (a typo, docs/equations.md §7.3).
[[nodiscard]] RowVector2 MPrimePrinted(double mu1, double mu2) noexcept;

// ----------------------------------------------------------------------------------------------------------------
// Controller, per DOF

/// The scalar gains of one DOF of FSTSMC.
struct DofGains {
  double m{3.0};
  double k1{0.5};
  double k2{0.01};
  double k3{0.001};
  double k4{0.001};
  double c{1.0};  ///< C_s of the sliding surface; enters only the initial s(0)
};

/// The gains of DOF `dof` (0…5) of an FSTSMC gain set.
[[nodiscard]] DofGains DofOf(const control::FstsmcGains& gains, int dof) noexcept;

/// Π of eq. (45).
[[nodiscard]] Matrix3 Pi(const DofGains& g) noexcept;
/// Π₁ of eq. (46) as reconstructed in docs/equations.md §7.4.
[[nodiscard]] Matrix3 Pi1(const DofGains& g) noexcept;
/// Π₂ of eq. (46) as reconstructed in docs/equations.md §7.4.
[[nodiscard]] Matrix3 Pi2(const DofGains& g) noexcept;
/// ζ = [−k₁, −k₂, 2] of eq. (46): the Γ̇ term of V̇ is Γ̇ ζ ξ.
[[nodiscard]] RowVector3 Zeta(const DofGains& g) noexcept;
/// ξ = [⌈s⌋^((m−1)/m), s, z] of eq. (45).
[[nodiscard]] Vector3 Xi(double s, double z, double m) noexcept;
/// V = ξᵀΠξ of eq. (45).
[[nodiscard]] double LyapunovV(const DofGains& g, double s, double z) noexcept;

/// The exact condition for Π₁ ≻ 0 (docs/equations.md §7.4, boxed), as lhs − rhs:
///   m² k₃ k₄ − k₂² [m³/(m−1) k₃ + (2m−1)² k₁²];  det Π₁ = k₁³ (m−1)/m³ × this (proofs/det_pi1.md).
[[nodiscard]] double GainCondition(const DofGains& g) noexcept;
/// The inequality printed after eq. (41), left side: −[m³k₃/(m−1) + (4m²−4m+1)k₁²] + m² k₃ k₄ k₂².
[[nodiscard]] double PaperInequality(const DofGains& g) noexcept;
/// a₃ = (2m−3)/(2m−2), the exponent of eq. (53).
[[nodiscard]] double Lemma4Exponent(double m) noexcept;

}  // namespace uuvsmc::verify
