/// @file
/// Gain synthesis for FSTSMC with Ipopt (docs/tuning.md): gains whose Theorem 2 certify mode proves (positive gains,
/// m > 2: the variables' bounds; ConstraintSet::kCertify, the default) or that satisfy every required
/// controller-scope check of audit-mode `verify` with a margin (kAudit), minimising a certified-rate or Lemma 4
/// bound, or a simulated tracking cost.
///
/// Decision variables, n = 31: per DOF i (x, y, z, φ, θ, ψ) the logarithms of C_i, K₁ᵢ, K₂ᵢ, K₃ᵢ, K₄ᵢ at
/// x[5i + j] (j = 0 … 4, in that order), and m at x[30] (not logarithmic; fixed at the start value unless free).
/// Log variables make every gain positive by construction (controller.gains_positive) and put gains that span
/// 10⁻³ … 10⁷ on one scale; ∂/∂ log k = k ∂/∂k.
///
/// Constraints of ConstraintSet::kAudit (kCertify has none), 6 per DOF (row 6i + r), each g ≥ 0
/// [Paper, Eqs. (41), (45), (46), (53)]:
///   r = 0  λ_min(Π) − X_eig                          controller.Pi_pd
///   r = 1  λ_min(Π₁) − X_eig                         controller.Pi1_pd
///   r = 2  λ_min(Π₂) − X_eig                         controller.Pi2_pd
///   r = 3  GC / (m²K₃K₄) − X_gc                      controller.gain_condition, GC = m²K₃K₄ − K₂²[m³K₃/(m−1)
///                                                    + (2m−1)²K₁²] (dimensionless: 1 − K₄*/K₄, K₄* the
///                                                    threshold), docs/equations.md §7.4
///   r = 4  b₃ − X_lemma4                             lemma4.b_pos
///   r = 5  c₃ − X_lemma4                             lemma4.c_pos
/// and the bound m ≥ 2 + X_m (controller.m_gt_2; lemma4.exponent_range_corrected holds for every m > 2).
/// Jacobians are exact: matrix entries in forward-mode automatic differentiation (Eigen AutoDiff) and simple
/// eigenvalues differentiated as ∂λ = vᵀ(∂A)v.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/core/types.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/verify/certify_run.hpp"
#include "uuvsmc/verify/verify.hpp"

namespace uuvsmc::tune {

inline constexpr int kGainsPerDof = 5;                     ///< C, K₁, K₂, K₃, K₄
/// The gain kinds' names, in the order of x (as in gains files, the constraints' fields and `tune --fix`).
inline constexpr std::array<const char*, kGainsPerDof> kGainKindNames{"C", "K1", "K2", "K3", "K4"};
inline constexpr int kVariables = kDof * kGainsPerDof + 1;  ///< 30 log-gains and m
inline constexpr int kMIndex = kDof * kGainsPerDof;
inline constexpr int kConstraintsPerDof = 6;
inline constexpr int kConstraints = kDof * kConstraintsPerDof;

/// The verify check each constraint row r (0 … 5) of a DOF stands for.
inline constexpr std::array<const char*, kConstraintsPerDof> kConstraintCheckIds = {
    "controller.Pi_pd", "controller.Pi1_pd", "controller.Pi2_pd",
    "controller.gain_condition", "lemma4.b_pos", "lemma4.c_pos"};

/// Which stability conditions constrain the gains (docs/tuning.md "Constraints").
enum class ConstraintSet {
  /// Certify mode's Theorem 2 (docs/certify.md "Theorem 2", proofs/vdot_family.md): K₁…K₄, C > 0 and m > 2,
  /// which the variables' bounds already impose (log-gains, m ≥ 2 + X_m): no analytic rows. The final check is
  /// verify::RunCertify (Theorem 2 proven required).
  kCertify,
  /// The paper's split of V̇ (audit mode): the 36 rows above; the final check is audit-mode verify.
  kAudit,
};

[[nodiscard]] const char* ToString(ConstraintSet c) noexcept;

enum class Objective {
  /// kCertify: Σᵢ (1/t₁ᵢ + 1/t₂ᵢ), the time constants of certify mode's closed-form split (the certified rates
  /// t₁ = λ_min(Π⁻¹Π₁(a,b,c)), t₂ = λ_min(Π⁻¹Π₂(a,b,c)) of formulas.hpp's ClosedFormSplit); kAudit: Σᵢ T₃ᵢ, the
  /// corrected Lemma 4 time formula of the paper's split at the scenario's initial state (analytic gradients)
  kBound,
  kTracking,    ///< weighted, normalised tracking cost of one simulated scenario (finite-difference gradient)
  kGainSum,     ///< Σ of the free gains (natural units): the smallest gains the proof admits (analytic)
  kProjection,  ///< Σ (log k − log k_ref)² + (m − m_ref)²: the nearest feasible point to `reference` (analytic)
};

[[nodiscard]] const char* ToString(Objective o) noexcept;

/// What a tune run achieved (docs/tuning.md "Outcomes"): the classification of Ipopt's return status. Only
/// kConverged may be reported as a result; every other outcome is exit code 1 of `uuvsmc tune`.
enum class Outcome {
  kConverged,   ///< Solve_Succeeded: Ipopt's tolerance met
  kStopped,     ///< an iteration, CPU or wall-time limit, or an acceptable (not converged) point: the best feasible
                ///< evaluated point is returned
  kInfeasible,  ///< Ipopt detected a (locally) infeasible problem
  kFailed,      ///< any other end (numerical trouble, invalid problem, exception)
};

[[nodiscard]] const char* ToString(Outcome o) noexcept;

/// An Ipopt return status classified: the outcome and a short reason ("iteration limit", "acceptable (not
/// converged)", …).
struct StatusOutcome {
  Outcome outcome{Outcome::kFailed};
  const char* reason{""};
};

/// Maps every Ipopt::ApplicationReturnStatus (given as its int value) to an outcome; an unknown value is kFailed.
/// `time_limit`: the solve was stopped by TuneOptions::max_time (the intermediate callback's User_Requested_Stop;
/// Ipopt 3.11 has no max_wall_time), which is kStopped; another User_Requested_Stop is kFailed.
[[nodiscard]] StatusOutcome ClassifyIpoptStatus(int status, bool time_limit) noexcept;

/// Margins of the constraints (one CLI --margin sets all four).
struct Margins {
  double eigen{1e-3};    ///< X_eig: λ_min(Π), λ_min(Π₁), λ_min(Π₂) ≥ X_eig
  double gain_condition{1e-3};  ///< X_gc: 1 − K₄*/K₄ ≥ X_gc
  double lemma4{1e-3};   ///< X_lemma4: b₃, c₃ ≥ X_lemma4
  double m{1e-3};        ///< m ≥ 2 + X_m
  [[nodiscard]] static Margins All(double x) noexcept { return {x, x, x, x}; }
};

/// Box bounds on the gains (natural units), per DOF. lower = upper fixes a gain.
struct GainBounds {
  std::array<Vector6, kGainsPerDof> lower{Vector6::Constant(0.05), Vector6::Constant(1e-3), Vector6::Constant(1e-3),
                                          Vector6::Constant(1e-4), Vector6::Constant(1e-4)};
  std::array<Vector6, kGainsPerDof> upper{Vector6::Constant(20.0), Vector6::Constant(1e3), Vector6::Constant(1e3),
                                          Vector6::Constant(1e4), Vector6::Constant(1e8)};
  double m_upper{10.0};
  /// Fixes every gain of kind j (0 C … 4 K₄) of every DOF at its value in `gains`.
  void Fix(int j, const control::FstsmcGains& gains);
};

/// Weights of the tracking objective. Every term is normalised by its value for the reference (paper's) gains,
/// so the paper's gains score the sum of the weights:
///   J = w_pos·⅓Σ_{x,y,z} RMSEᵢ/RMSEᵢ⁰ + w_ang·⅓Σ_{φ,θ,ψ} RMSEᵢ/RMSEᵢ⁰ + w_conv·⅙Σᵢ ITSEᵢ/ITSEᵢ⁰
///       + w_chat·TV/TV⁰ + w_sat·S/S⁰,
/// ITSEᵢ = ∫ t eᵢ² dt (a continuous convergence-time measure), TV = Σ_k Σ_thr |u(k+1) − u(k)| / T (the
/// chattering index of docs/metrics.md), S = (1/N)Σ_k σ((max_thr |u_cmd| − u_max)/w_σ), a smooth count of
/// saturated samples (σ logistic, w_σ = saturation_width).
struct TrackingWeights {
  double position{1.0};
  double angle{0.5};
  double convergence{0.5};
  double chattering{0.2};
  double saturation{0.25};
  double saturation_width{20.0};  ///< N
};

/// The smooth surrogate of the tracking loop that Ipopt optimises (docs/tuning.md "Smooth surrogate"); every
/// width 0 is the exact loop's piece. The returned gains are re-checked on the exact loop.
struct TrackingSmoothing {
  /// Boundary layer of ⌈s⌋^a in the FSTSMC law, relative: ε_i = epsilon · (RMS of s_i over the reference gains'
  /// exact run), ⌈s⌋^a_ε = s (s² + ε²)^((a−1)/2) (control::kernels::SmoothSignedPowsOfMOf).
  double epsilon{0.0};
  /// N: the thrust clip sat_[lo,hi](u) replaced by u − w·sp((u − hi)/w) + w·sp((lo − u)/w), sp(z) = ln(1 + e^z).
  double clip_width{0.0};
  /// N: |Δu| in the total variation replaced by √(Δu² + δ²) − δ.
  double tv_delta{0.0};
  /// N: the max over thrusters of the saturation excess replaced by its log-sum-exp w·ln Σ e^(x_i/w).
  double excess_width{0.0};
  [[nodiscard]] bool active() const noexcept {
    return epsilon > 0.0 || clip_width > 0.0 || tv_delta > 0.0 || excess_width > 0.0;
  }
};

/// The surrogate Ipopt optimises by default on scenarios without observer and noise (docs/tuning.md "Smooth
/// surrogate": the widths chosen by measurement).
inline constexpr TrackingSmoothing kDefaultSmoothing{1e-2, 20.0, 5.0, 10.0};
/// Relative tightening of the performance rows on the surrogate (the exact re-check uses the untightened limits).
inline constexpr double kSurrogateRowMargin = 1e-3;

/// The unnormalised terms of one tracking evaluation.
/// Terms from the samples of a tracking run (every 5th control period: RMSE, ITSE and the thrust indices of
/// these samples; docs/tuning.md).
struct TrackingTerms {
  Vector6 rmse{Vector6::Zero()};  ///< m, rad
  Vector6 itse{Vector6::Zero()};  ///< m²s², rad²s²
  double total_variation{0.0};    ///< N/s
  double smooth_saturation{0.0};  ///< smooth fraction of saturated samples
  double saturation_fraction{0.0};  ///< fraction of samples with a thruster at its limit (docs/metrics.md)
};

/// The terms of one tracking run and their Jacobian with respect to the variables x (VariablesOf: log-gains, m),
/// by forward-mode AD through the discretised loop (docs/tuning.md "Exact gradient"). Columns not asked for are 0.
struct TrackingJacobian {
  TrackingTerms terms;  ///< the values of the differentiated run (Simulate's to rounding)
  Eigen::Matrix<double, kDof, kVariables> rmse{Eigen::Matrix<double, kDof, kVariables>::Zero()};
  Eigen::Matrix<double, kDof, kVariables> itse{Eigen::Matrix<double, kDof, kVariables>::Zero()};
  Eigen::Matrix<double, 1, kVariables> total_variation{Eigen::Matrix<double, 1, kVariables>::Zero()};
  Eigen::Matrix<double, 1, kVariables> smooth_saturation{Eigen::Matrix<double, 1, kVariables>::Zero()};
  /// Column j as terms: ∂terms/∂x_j (saturation_fraction, a count, 0). TrackingCost and the performance rows are
  /// linear in the terms, so TrackingCost(Column(j), …) is ∂J/∂x_j.
  [[nodiscard]] TrackingTerms Column(int j) const;
};

/// How the tracking objective's gradient (and the performance rows' Jacobian) is computed.
enum class GradientMethod {
  kExact,    ///< forward-mode AD through the discretised loop (TrackingEvaluator::SimulateWithGradient)
  kCentral,  ///< central differences, step fd_step, 2 runs per variable
  kForward,  ///< forward differences, step fd_step, 1 run per variable (the former method)
};

[[nodiscard]] const char* ToString(GradientMethod g) noexcept;
/// "exact", "central" or "forward". @throws InputError("--gradient", value, "exact, central or forward").
[[nodiscard]] GradientMethod ParseGradientMethod(const std::string& value);

/// The Hessian Ipopt uses for the tracking objective (`uuvsmc tune --hessian`; docs/tuning.md "Gauss-Newton
/// Hessian", "Differenced exact gradient").
enum class HessianMethod {
  kLbfgs,        ///< Ipopt's limited-memory quasi-Newton approximation (hessian_approximation limited-memory)
  kGaussNewton,  ///< the generalised Gauss-Newton Hessian of the Lagrangian from the exact gradient's Dual run
  /// the full Hessian of the Lagrangian: forward differences of the exact (AD) gradient, one Dual run per free
  /// variable
  kDifferences,
};

[[nodiscard]] const char* ToString(HessianMethod h) noexcept;
/// "differences", "gauss-newton" or "lbfgs". @throws InputError("--hessian", value, "differences, gauss-newton or
/// lbfgs").
[[nodiscard]] HessianMethod ParseHessianMethod(const std::string& value);

struct TuneOptions {
  Objective objective{Objective::kTracking};
  scenario::Scenario scenario;  ///< default: paper-s1 (set by the constructor)
  /// The vehicle the tracking objective simulates (plant and nominal model) and its thruster layout; default the
  /// paper's (`uuvsmc tune --vehicle`).
  model::VehicleParams vehicle{model::VehicleParams::Paper()};
  model::ThrusterLayout layout{model::ThrusterLayout::Paper()};
  ConstraintSet constraints{ConstraintSet::kCertify};
  Margins margins;
  GainBounds bounds;
  bool free_m{false};
  /// Start of the synthesis; projected into the feasible set first (Objective::kProjection from it) unless
  /// project_start is false. Default: the paper's gains.
  control::FstsmcGains start;
  bool project_start{true};
  /// Reference gains: normalisation of the tracking terms and target of kProjection. Default: the paper's.
  control::FstsmcGains reference;
  TrackingWeights weights;
  /// kTracking: performance constraints from the same runs as the objective (finite-difference Jacobian):
  /// RMSEᵢ ≤ rmse_limit · RMSEᵢ⁰ for x, y, z and S ≤ thrust_fraction (S the smooth saturated fraction; default
  /// S⁰ of the reference gains).
  bool performance_constraints{true};
  double rmse_limit{1.02};
  std::optional<double> thrust_fraction;
  /// Forward-difference step in the log variables for the tracking gradient (docs/tuning.md: chosen from the
  /// measured noise of the objective) and in m.
  double fd_step{1e-5};
  /// kTracking: the gradient method (`uuvsmc tune --gradient`). Unset: kForward (EffectiveGradient). kExact needs a
  /// scenario without observer and measurement noise; on another one Validate refuses it.
  std::optional<GradientMethod> gradient;
  [[nodiscard]] GradientMethod EffectiveGradient() const noexcept;
  /// kTracking: the smooth surrogate Ipopt optimises (`uuvsmc tune --smoothing EPS`). Unset: kDefaultSmoothing
  /// with the exact gradient, none with differences; only on scenarios without observer and measurement noise
  /// (the loop the tuner simulates itself): set and active on another scenario, Validate refuses it.
  std::optional<TrackingSmoothing> smoothing;
  [[nodiscard]] TrackingSmoothing EffectiveSmoothing() const noexcept;
  int threads{2};  ///< worker threads of the finite differences (results do not depend on it)
  /// kTracking with kExact: derivative lanes per Dual run (8, 16 or 32; docs/tuning.md "cost per lane count": one
  /// run of as many lanes as there are free variables is the cheapest measured). Unset: EffectiveDualLanes.
  std::optional<int> dual_lanes;
  /// dual_lanes if set, else the fewest of 8, 16, 32 that hold every free variable in one run (32 beyond).
  [[nodiscard]] int EffectiveDualLanes() const noexcept;
  /// kTracking: the Hessian of the main solve (`uuvsmc tune --hessian`). Unset: EffectiveHessian. kGaussNewton
  /// and kDifferences need kExact and every free variable in one Dual run (free variables ≤ dual_lanes); Validate
  /// refuses them otherwise.
  std::optional<HessianMethod> hessian;
  [[nodiscard]] HessianMethod EffectiveHessian() const noexcept;
  /// The variables of x that the bounds leave free (lower < upper; m with free_m).
  [[nodiscard]] int FreeVariables() const noexcept;
  /// Ipopt iterations of the main solve; default 40 for kTracking (each iteration costs ≈ 31 simulations), 500
  /// for the analytic objectives.
  std::optional<int> max_iter;
  /// Wall-clock limit of the whole run (s, both solves; `uuvsmc tune --max-time`): checked at every Ipopt
  /// iteration, which stops the solve (Outcome::kStopped) once it is exceeded. Empty: no limit.
  std::optional<double> max_time;
  double tol{1e-8};             ///< Ipopt tol (kTracking uses max(tol, 1e-5): its gradient is accurate to ~1e-6)
  double constr_viol_tol{1e-10};
  int ipopt_print_level{0};     ///< Ipopt's own console output (0: none; 5: its iteration log)
  /// assumptions (Y, κ fraction) for b₃, c₃, d₃, and of the final re-check; initial states are the scenario's.
  /// `uuvsmc tune` sets them from verify::DeriveAssumptions(vehicle, scenario).
  verify::VerifyOptions verify;
  TuneOptions();
  /// @throws InputError for a margin ≤ 0 or ≥ 1, bounds with lower > upper or ≤ 0, a start outside the bounds'
  ///         domain (non-positive gains), max_iter < 0, fd_step ∉ (0, 0.1], an invalid scenario, or invalid
  ///         verify options (VerifyOptions::Validate).
  void Validate() const;
};

/// One Ipopt iteration as reported by its intermediate callback.
struct IterationInfo {
  int iteration{0};
  double objective{0.0};
  double constraint_violation{0.0};  ///< inf_pr
  double dual_infeasibility{0.0};
  int evaluations{0};  ///< objective evaluations so far (simulations for kTracking)
  bool projection{false};  ///< the start-point projection phase
  bool observer{false};    ///< the observer-gain solve (observer_tune.hpp)
  double step{0.0};        ///< alpha_pr, the primal step size of this iteration (0 at iteration 0)
  double elapsed_s{0.0};   ///< wall time since Tune started
  /// Estimated wall time left in this solve: the iteration rate times the iterations left to max_iter, capped by
  /// what max_time leaves; NaN at iteration 0 (no rate yet).
  double remaining_s{0.0};
  int max_iter{0};         ///< this solve's iteration limit
};

/// The constraint values of one gain set, with the check each stands for.
struct ConstraintReport {
  std::array<double, kConstraints> value{};  ///< g (margins subtracted): ≥ 0 feasible
  double min_value{0.0};
  int argmin{0};  ///< row of min_value
};

struct TuneResult {
  control::FstsmcGains start;      ///< the projected start (kAudit), else options.start clipped into the bounds
  control::FstsmcGains gains;      ///< the returned point: the lowest objective among the evaluated points whose
                                   ///< constraints hold (to 1e-9); Ipopt's last iterate if none did
  int ipopt_status{0};             ///< Ipopt::ApplicationReturnStatus of the main solve
  std::string ipopt_status_text;
  int iterations{0};               ///< main solve
  int projection_iterations{0};
  int evaluations{0};              ///< objective evaluations (simulations for kTracking), both phases
  /// HessianMethod::kGaussNewton, kDifferences: Ipopt's Hessian evaluations of the main solve, and those at a
  /// point other than its last gradient's (each reran the gradient's Dual run).
  int hessian_evaluations{0};
  int hessian_reruns{0};
  double wall_time_s{0.0};
  double objective_start{0.0};     ///< at the projected start
  double objective_final{0.0};
  /// true when the returned point is not Ipopt's last iterate but the best feasible evaluated point
  bool returned_best_feasible{false};
  std::optional<TrackingTerms> tracking_start;   ///< kTracking only
  std::optional<TrackingTerms> tracking_final;
  std::optional<TrackingTerms> tracking_reference;
  /// With the smooth surrogate (TuneOptions::EffectiveSmoothing active): the exact loop's terms of the reference
  /// and of the returned gains, and J of the returned gains on the exact loop (objective_final is the surrogate's).
  std::optional<TrackingTerms> tracking_reference_exact;
  std::optional<TrackingTerms> tracking_final_exact;
  std::optional<double> objective_final_exact;
  TrackingSmoothing smoothing;  ///< the surrogate the solve saw (all widths 0: the exact loop)
  ConstraintReport constraints;    ///< at the returned point
  std::vector<IterationInfo> history;
  /// The returned point re-checked by verify::RunVerification in controller scope (interval certificate
  /// included), with the assumptions of TuneOptions::verify: the final check of ConstraintSet::kAudit.
  verify::VerifyReport verification;
  /// The returned point certified by verify::RunCertify (controller only, Y = the assumptions' gamma_dot_bound,
  /// no inverse margins): the final check of ConstraintSet::kCertify.
  verify::CertifyRun certification;
  /// The final check passed: certification.verdict is proven (kCertify) or verification.all_hold (kAudit).
  bool verified{false};
  /// The main solve's outcome (ClassifyIpoptStatus of ipopt_status) and its reason.
  Outcome outcome{Outcome::kFailed};
  std::string outcome_reason;
  bool time_limit_hit{false};  ///< TuneOptions::max_time stopped a solve
  /// kTracking with performance constraints: the returned gains simulated again (TrackingEvaluator, the run the
  /// objective uses) and the four rows re-evaluated, ≥ 0 holds (RMSE x, y, z, smooth saturation); empty otherwise.
  std::optional<Eigen::Vector4d> performance_recheck;
  /// Every check of the returned point, in order: the outcome, the re-simulated performance rows, the final verify.
  /// Each is "NAME: TEXT"; `failed` lists those that do not hold.
  std::vector<std::string> passed;
  std::vector<std::string> failed;
  /// What `uuvsmc tune` may report as a result (exit code 0): converged, and every re-checked constraint holds.
  [[nodiscard]] bool accepted() const noexcept { return outcome == Outcome::kConverged && failed.empty(); }
};

using ProgressCallback = std::function<void(const IterationInfo&)>;

/// Runs the synthesis. Deterministic: the same options give the same result bit for bit.
/// @throws InputError from options.Validate(); never throws for numerical trouble (reported in the result).
[[nodiscard]] TuneResult Tune(const TuneOptions& options, const ProgressCallback& progress = {});

// ---------------------------------------------------------------------------------------------------------------
// The pieces, for tests and tools.

/// x of a gain set (log-gains and m).
[[nodiscard]] Eigen::VectorXd VariablesOf(const control::FstsmcGains& gains);
/// The gain set of x (the other fields of `base`, e.g. vf_dot_mode, kept).
[[nodiscard]] control::FstsmcGains GainsOf(const Eigen::VectorXd& x, const control::FstsmcGains& base);
/// GainsOf(x, options.start) with every gain that options.bounds hold (lower = upper, --fix) set to that bound
/// exactly: exp(log k) is k only to an ulp or two, and a held gain is reported and written as the start's, bit for
/// bit. The start and returned gains of every solver (Ipopt, robust, PSO).
[[nodiscard]] control::FstsmcGains ReturnedGainsOf(const Eigen::VectorXd& x, const TuneOptions& options);

/// g(x) with the margins subtracted, and its exact Jacobian (kConstraints × kVariables, dense) if jac ≠ nullptr.
void EvaluateConstraints(const Eigen::VectorXd& x, const Margins& margins, const verify::BoundAssumptions& as,
                         Eigen::VectorXd* g, Eigen::MatrixXd* jac);

/// The certified-rate objective Σᵢ (1/t₁ᵢ + 1/t₂ᵢ) of certify mode's closed-form split at x and its exact gradient
/// (if grad ≠ nullptr): t₁ᵢ, t₂ᵢ the smallest generalized eigenvalues of (Π₁(a,b,c), Π) and (Π₂(a,b,c), Π),
/// differentiated as ∂t = vᵀ(∂A − t∂Π)v with vᵀΠv = 1. NaN where Π is not positive definite.
[[nodiscard]] double CertifiedRateObjective(const Eigen::VectorXd& x, Eigen::VectorXd* grad);

/// The bound objective Σᵢ T₃ᵢ at x and its exact gradient (if grad ≠ nullptr); e(0), ė(0) per DOF. Returns NaN
/// where a T₃ᵢ is not defined (b₃ ≤ 0 or c₃ ≤ 0).
[[nodiscard]] double BoundObjective(const Eigen::VectorXd& x, const Vector6& e0, const Vector6& e0_dot,
                                    const verify::BoundAssumptions& as, Eigen::VectorXd* grad);

/// e(0) = η(0) − η_d(0) (angles wrapped) and ė(0) = J(η(0))v_r(0) + v_f(0) − η̇_d(0) of a scenario.
void InitialTrackingError(const scenario::Scenario& s, Vector6* e0, Vector6* e0_dot);

/// One tracking simulation (RK4, one step per control period, the scenario's observer) of FSTSMC with `gains`;
/// nullopt when the run fails (diverged, non-finite).
[[nodiscard]] std::optional<TrackingTerms> SimulateTracking(const scenario::Scenario& s,
                                                            const control::FstsmcGains& gains,
                                                            const TrackingWeights& w);
/// J of the tracking objective from terms and the reference terms.
[[nodiscard]] double TrackingCost(const TrackingTerms& t, const TrackingTerms& reference, const TrackingWeights& w);

/// Ipopt's own derivative checker (derivative_test first-order, no iterations) on the problem of `options` at
/// `at`: the number of entries it flags and its report. @throws InputError like Tune (invalid options, or a
/// tracking objective whose reference run fails).
struct DerivativeCheck {
  int errors{-1};          ///< entries flagged by Ipopt (its "*" lines); −1 if the checker did not run
  bool no_errors_line{false};  ///< Ipopt printed "No errors detected by derivative checker."
  std::string report;      ///< Ipopt's output
};
[[nodiscard]] DerivativeCheck RunIpoptDerivativeCheck(const TuneOptions& options, const control::FstsmcGains& at,
                                                      double perturbation = 1e-7, double tolerance = 1e-5);

}  // namespace uuvsmc::tune
