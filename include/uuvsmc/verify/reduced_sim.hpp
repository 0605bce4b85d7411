/// @file
/// Bound against simulation on the reduced models of the proofs (not the 6-DOF plant): the per-DOF closed loop
/// (44) and one channel of the observer error system (13). Each is integrated with its own fixed-step RK4, and
/// the measured convergence time is compared with the lemma's bound.
///
///   (44):  ṡ = −k₁⌈s⌋^((m−1)/m) − k₂ s + z,   ż = −k₃⌈s⌋^((m−2)/m) − k₄ s + Γ̇(t)
///   (13), one channel, with the integrator state w = ∫₀ᵗ sgn(e₁)dτ:
///          ė₁ = −l₁ e₁ + e₂ − β₁ sgn(e₁) + L e₁,   ė₂ = −l₂ e₁ − β₂ sgn(e₁) − β₃ w + ẋ₂(t),   ẇ = sgn(e₁)
///   (f_e1 = L e₁ is the worst case of the Lipschitz bound |f_e1| ≤ L_k|e₁|.)
#pragma once

#include <string>
#include <vector>

#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/verify/bounds.hpp"
#include "uuvsmc/verify/matrices.hpp"

namespace uuvsmc::verify {

/// The perturbation Γ̇(t) of (44) in a reduced-loop run, |Γ̇| ≤ Y for all profiles.
enum class GammaDotProfile {
  kZero,      ///< Γ̇ ≡ 0
  kConstant,  ///< Γ̇ ≡ Y
  kSine,      ///< Γ̇ = Y sin(t)
};

[[nodiscard]] constexpr const char* ToString(GammaDotProfile p) noexcept {
  switch (p) {
    case GammaDotProfile::kZero: return "zero";
    case GammaDotProfile::kConstant: return "constant";
    case GammaDotProfile::kSine: return "sine";
  }
  return "unknown";
}

/// Fixed-step RK4 state of (44).
struct ReducedLoopState {
  double s{0.0};
  double z{0.0};
};

/// The right-hand side of (44) at time t (Γ̇ = y × profile(t)).
[[nodiscard]] ReducedLoopState ReducedLoopRhs(const DofGains& g, const ReducedLoopState& x, double t,
                                              GammaDotProfile profile, double y) noexcept;

/// One run of (44) from (s₀, z₀), compared with the bound.
struct ReducedLoopRun {
  double s0{0.0};
  double z0{0.0};
  GammaDotProfile profile{GammaDotProfile::kZero};
  double v0{0.0};        ///< V(ξ(0))
  double bound{0.0};     ///< s (NaN if the bound is not defined)
  double measured{0.0};  ///< s: first sample time at which the target is met (NaN if never within the horizon)
  double ratio{0.0};     ///< measured / bound (0 when both are 0)
  bool within_bound{false};
  /// False when the bound needs more than kMaxReducedLoopSteps steps and the target was not met within them: the
  /// run says nothing about the bound (within_bound is false, measured NaN) and is reported as not evaluated.
  bool evaluated{true};
  /// Largest V(t_k)/V_cmp(t_k) − 1 over the samples where the comparison solution is defined and above the
  /// target: ≤ 0 up to integration error means the trajectory stays under the comparison ODE (Lemma 3 form).
  double comparison_excess{0.0};
};

/// With Γ̇ ≡ 0 (profile kZero) the target is V ≤ kVFloorFraction × V(0), compared with Lemma 3's time to V = 0
/// (b = c₃, c = b₃, a = a₃; the sharpest form, d = 0); otherwise it is entry into Q of Lemma 4 with d = d₃ and
/// κ₁, κ₂ of `constants`, compared with T₃. A fixed-step RK4 cannot resolve the last decades of a finite-time
/// convergence under the non-Lipschitz ⌈s⌋^((m−2)/m) term, hence a floor rather than V = 0.
inline constexpr double kVFloorFraction = 1e-8;
/// The step budget of one run: verify's 6 DOFs × 16 runs then take at most ≈ 1.2e7 RK4 steps, a few seconds, whatever
/// the gains (docs/architecture.md "Resource limits"). A bound beyond budget × dt (K₁…K₄ = 1e-3: T₃ ≈ 1e7 s) is
/// checked only as far as the budget reaches.
inline constexpr long kMaxReducedLoopSteps = 125000;

/// Integrates (44) with RK4 at step dt (s) up to the bound (plus one step, at most kMaxReducedLoopSteps steps),
/// from each (s₀, z₀) and profile. A run whose target is not met within the budget while the bound lies beyond it
/// has evaluated = false.
[[nodiscard]] std::vector<ReducedLoopRun> CompareReducedLoopWithBound(
    const DofGains& g, const ControllerConstants& constants, double gamma_dot_bound,
    const std::vector<ReducedLoopState>& initial, const std::vector<GammaDotProfile>& profiles, double dt);

/// One run of one observer error channel (13) from (e₁(0), e₂(0)), compared with T₁ (Lemma 3) and, after e₁
/// has reached 0, with T₂ (Lemma 2 on (31)) from the state at the reaching time.
struct ObserverChannelRun {
  double e1_0{0.0};
  double e2_0{0.0};
  double t1_bound{0.0};      ///< s, from V₁(e₁(0)) with the ē of the run (NaN if not defined)
  /// First sample at which e₁ changes sign or |e₁| ≤ (β₁ + ē)Δt, plus the time to cover that band at speed
  /// β₁ − ē (an upper estimate of the reaching time; NaN if not reached within the bound)
  double t1_measured{0.0};
  double max_abs_e2_before_reach{0.0};
  bool e2_assumption_held{false};  ///< max |e₂| on [0, t₁] ≤ ē, the hypothesis T₁ used
  bool sliding_kept{false};        ///< after reaching, |e₂| < β₁ throughout (so (31) describes the motion)
  double t2_bound{0.0};      ///< s, from V₂ at the reaching time (NaN if not defined)
  double t2_measured{0.0};   ///< s after the reaching time until V₂^½ < c₂/κ₂ (NaN if not within the horizon)
  double t1_ratio{0.0};
  double t2_ratio{0.0};
  bool within_bounds{false};  ///< both measured times ≤ their bounds (where the bounds are defined)
};

/// Options of an observer-channel run.
struct ObserverChannelOptions {
  double dt{1e-4};             ///< s; the sign terms chatter at the sampling rate (docs/equations.md §5.2)
  double e2_bound{0.26};       ///< ē assumed for T₁ and verified along the run
  double lipschitz{0.0};       ///< L in f_e1 = L e₁ (and in b₁)
  double xdot2_amplitude{0.0}; ///< ẋ₂(t) = amplitude × sin(xdot2_frequency t); M_D = amplitude
  double xdot2_frequency{1.0}; ///< rad/s
  double kappa_fraction{0.5};
  double t2_horizon_cap{400.0};  ///< s; the T₂ phase is integrated up to min(bound, cap) after reaching

  /// dt ∈ (0, 0.1] s, ē ≥ 0 (ē = 0 is a hypothesis that fails), L ≥ 0, amplitude ≥ 0, frequency > 0, κ fraction ∈ (0, 1), cap > 0 s, all finite.
  /// @throws InputError naming the field ("observer_channel.dt", …).
  void Validate() const;
};

/// @throws InputError from options.Validate().
[[nodiscard]] std::vector<ObserverChannelRun> CompareObserverChannelWithBounds(
    const observer::EshsmoGains& gains, const ObserverChannelOptions& options, const std::vector<Vector2>& initial);

}  // namespace uuvsmc::verify
