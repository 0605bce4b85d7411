/// @file
/// Observer-gain synthesis for the ESHSMO with Ipopt under certify mode's Theorem 1 (docs/tuning.md "Observer
/// gains", docs/certify.md "Theorem 1"). A problem of its own, beside the controller's 31-variable one (tune.hpp).
///
/// Variables, n = 3: x = (log β₁, log β₂, log β₃) of observer::EshsmoGains (l₁, l₂ kept; they do not enter
/// Theorem 1). μ₁ = β₂/β₁, μ₂ = β₃/β₁ are the coefficients of s² + μ₁s + μ₂, roots −a, −b.
///
/// Constraints, g ≥ 0 (kObserverRows = 2·12 + 2):
///   row 2i     1 − X − (e2_0ᵢ + δᵢF(t*))/β₁                 } Theorem 1's sliding condition of channel i (0 … 11),
///   row 2i + 1 1 − X − (e2_0ᵢ sup_{t≥t*}|g| + δᵢ‖g‖₁)/β₁    } the split bound max(…) < β₁ as two smooth rows
///   row 24     a/r_min − 1                                    the slowest root no slower than r_min (default: the
///                                                             start's, the paper's 0.528 1/s)
///   row 25     1 − (1 + ρ)²μ₂/(ρμ₁²)                          real roots with b ≥ ρa (ρ = 2): away from the
///                                                             repeated-root boundary, where the closed form changes
/// with F(t*) = e^(−at*)/b, ‖g‖₁ = 2F(t*), sup_{t≥t*}|g| = e^(−μ₁t*), t* = ln(b/a)/(b − a) for real distinct roots
/// (verify/observer_bounds.hpp; the complex and repeated cases are evaluated too, for iterates that leave the
/// region). Exact Jacobian: the closed forms are templates instantiated at Eigen AutoDiff dual numbers.
///
/// Objective: Σᵢ Yᵢ(μ₁, μ₂) / Σᵢ Yᵢ(start) + w·β₁/β₁(start), Y = verify::GammaDotBound (the certified bound on |Γ̇|
/// that is Theorem 2's gamma_dot_bound under the observer) with C_s = diag(C) of the controller; Y does not depend on
/// β₁ once the sliding rows hold, so the small tie-break w (10⁻³) picks the smallest β₁ they admit. Gradient by
/// central differences (step 10⁻⁶ in x) of GammaDotBound.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/core/types.hpp"
#include "uuvsmc/observer/gains.hpp"
#include "uuvsmc/tune/tune.hpp"
#include "uuvsmc/verify/certify_assumptions.hpp"
#include "uuvsmc/verify/certify_run.hpp"

namespace uuvsmc::tune {

inline constexpr int kObserverVariables = 3;
inline constexpr int kObserverChannels = 12;
inline constexpr int kObserverRows = 2 * kObserverChannels + 2;

/// Box bounds of the observer gains (natural units).
struct ObserverBounds {
  std::array<double, 3> lower{1e-3, 1e-3, 1e-4};  ///< β₁, β₂, β₃
  std::array<double, 3> upper{1e3, 1e5, 1e5};
};

struct ObserverTuneOptions {
  observer::EshsmoGains start;      ///< default the paper's (β = 2, 20, 10); l₁, l₂ are kept
  control::FstsmcGains controller;  ///< C_s = diag(C) of Γ (GammaDotBound) and the final Theorem 2; default paper's
  /// xdot2_bound (δ), e2_initial (e2_0), angular_rate_bound and the rest of the final certify run: `uuvsmc tune`
  /// gives app::DeriveCertifyDefaults of the vehicle and scenario, as `uuvsmc verify` derives them.
  verify::CertifyAssumptions assumptions;
  double margin{1e-3};                ///< X: the sliding bound ≤ (1 − X)β₁
  std::optional<double> decay_floor;  ///< r_min, 1/s; default the start's slowest-root rate
  double root_ratio{2.0};             ///< ρ: b ≥ ρa
  double beta1_weight{1e-3};          ///< w of the tie-break
  ObserverBounds bounds;
  int max_iter{200};
  std::optional<double> max_time;  ///< s of wall clock, as TuneOptions::max_time
  double tol{1e-8};
  /// @throws InputError for a margin ∉ (0, 0.5], bounds not 0 < lower ≤ upper, a start outside the bounds,
  ///         root_ratio ≤ 1, a decay floor ≤ 0, max_iter ∉ [0, 100000], max_time ∉ (0, 1e6], invalid gains or
  ///         assumptions (ValidateObserverAssumptions).
  void Validate() const;
};

/// The closed forms of one gain set (double), for reports and tests.
struct ObserverQuantities {
  double mu1{0.0}, mu2{0.0};
  double slow_root{0.0}, fast_root{0.0};  ///< a ≤ b (real roots), else σ, σ
  double first_zero{0.0};                 ///< t*
  double lobe{0.0};                       ///< F(t*)
  double l1{0.0};                         ///< ‖g‖₁
  double tail{0.0};                       ///< sup_{t≥t*}|g|
  double decay_rate{0.0};                 ///< a (real), σ (complex)
};
[[nodiscard]] ObserverQuantities ObserverClosedForms(const observer::EshsmoGains& gains);

/// x of a gain set, and the gains of x (l₁, l₂ of `base`).
[[nodiscard]] Eigen::Vector3d ObserverVariablesOf(const observer::EshsmoGains& gains);
[[nodiscard]] observer::EshsmoGains ObserverGainsOf(const Eigen::Vector3d& x, const observer::EshsmoGains& base);

/// g(x) (kObserverRows, ≥ 0 holds) and its exact Jacobian (kObserverRows × 3) if jac ≠ nullptr; r_min resolved.
void ObserverConstraints(const Eigen::Vector3d& x, const ObserverTuneOptions& options, double decay_floor,
                         Eigen::VectorXd* g, Eigen::MatrixXd* jac);

/// Σᵢ Yᵢ at the μ of x (GammaDotBound evaluated as if sliding held; the rows above make it hold), per DOF in *y.
[[nodiscard]] double ObserverGammaDotSum(const Eigen::Vector3d& x, const ObserverTuneOptions& options, Vector6* y);

struct ObserverTuneResult {
  observer::EshsmoGains start;  ///< the start (β₁ raised to make it sliding if it was not, μ kept)
  observer::EshsmoGains gains;  ///< Ipopt's returned point
  int ipopt_status{0};
  std::string ipopt_status_text;
  Outcome outcome{Outcome::kFailed};
  std::string outcome_reason;
  bool time_limit_hit{false};
  int iterations{0};
  int evaluations{0};
  double wall_time_s{0.0};
  double decay_floor{0.0};  ///< r_min used
  Vector6 y_start{Vector6::Zero()};  ///< GammaDotBound at the start and the returned gains
  Vector6 y_final{Vector6::Zero()};
  Eigen::VectorXd constraints;  ///< g at the returned point
  std::vector<IterationInfo> history;
  /// The final check: verify::RunCertify on (controller, gains) with the assumptions (Theorem 1, Y under the
  /// observer, Theorem 2; no simulations, no inverse margins): proven required.
  verify::CertifyRun certification;
  bool verified{false};
  std::vector<std::string> passed;  ///< as TuneResult::passed / failed
  std::vector<std::string> failed;
  [[nodiscard]] bool accepted() const noexcept { return outcome == Outcome::kConverged && failed.empty(); }
};

/// Runs the observer synthesis. Deterministic. @throws InputError from options.Validate().
[[nodiscard]] ObserverTuneResult TuneObserver(const ObserverTuneOptions& options,
                                              const ProgressCallback& progress = {});

}  // namespace uuvsmc::tune
