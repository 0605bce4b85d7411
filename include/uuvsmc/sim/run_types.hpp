/// @file
/// The value types of a closed-loop run: simulator options, the log row, the run status, integrator statistics
/// and the result. Separate from closed_loop.hpp so that the plant integrators (sim/plant.hpp) can use them
/// without including the loop template; closed_loop.hpp includes this header, so users see no difference.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "uuvsmc/core/types.hpp"

namespace uuvsmc::sim {

/// The plant integrator: CVODE (adaptive Adams or BDF, the default and the reproduction's), ARKODE's ERKStep
/// (adaptive explicit Runge–Kutta, the same tolerances) or fixed-step RK4 (sim/plant.hpp).
enum class IntegratorKind { kCvode, kRk4, kArkode };

/// CVODE's linear multistep method. The plant is not stiff (its fastest mode is the pitch/roll restoring
/// oscillation, |λ| ≈ 2.3 rad/s, and the damping rates D_ii/M_ii are ≤ 2.7 1/s), so the default is Adams–Moulton
/// with functional (fixed-point) iteration: no Jacobian, no linear solve. BDF with Newton iteration and a dense
/// direct linear solver (difference-quotient Jacobian) is kept for comparison and for stiff variants.
enum class CvodeMethod { kAdams, kBdf };

struct SimOptions {
  IntegratorKind integrator{IntegratorKind::kCvode};
  CvodeMethod cvode_method{CvodeMethod::kAdams};
  double rtol{1e-8};             ///< CVODE and ARKODE relative tolerance (CLI --rtol)
  double atol{1e-10};            ///< CVODE and ARKODE absolute tolerance, all components (CLI --atol)
  int rk4_substeps{1};           ///< RK4 steps per control period: step ≤ dt / rk4_substeps
  long cvode_max_steps{100000};  ///< CVODE (ARKODE) steps allowed per CVode (ERKStepEvolve) call
  double divergence_limit{1e4};  ///< |η| or |v_r| component above which the run is declared diverged
  int log_every{1};              ///< the default sink, FullLog, keeps one row every N control samples
  std::uint64_t seed{1};         ///< measurement-noise seed (sim/noise.hpp)
  /// Which derivative of v̂_f the loop hands the controller (ObserverEstimate::v_f_hat_dot), before the
  /// controller's own VfDotMode. kPeriodAverage: (v̂_f(t_k) − v̂_f(t_{k−1}))/Δt, exactly what the observer's
  /// sub-steps integrated over the period (docs/equations.md §6.2 item 2); equal to the observer's right-hand side
  /// when it runs once per period. kLastSubstep: the right-hand side of the last sub-step, which aliases the
  /// sub-step-rate sign chattering of ESHSMO into a bias when sub-stepped (docs/controllers.md).
  enum class VfDotFeed { kPeriodAverage, kLastSubstep };
  VfDotFeed vf_dot_feed{VfDotFeed::kPeriodAverage};
  /// @throws InputError ("--rtol", "--atol", "sim.rk4_substeps", "sim.cvode_max_steps", "sim.divergence_limit",
  ///         "sim.log_every", "sim.cvode_method") for rtol ∉ (0, 1), atol ∉ (0, ∞), non-positive substeps, steps,
  ///         limits or log stride, or an unknown method.
  void Validate() const;
};

/// One logged control sample.
struct LogRow {
  double t{0.0};
  Vector6 eta{Vector6::Zero()};  ///< true η
  Vector6 v_r{Vector6::Zero()};  ///< true v_r
  Vector6 eta_d{Vector6::Zero()};
  Vector6 error{Vector6::Zero()};  ///< η − η_d, angles wrapped
  Vector6 v_f{Vector6::Zero()};    ///< true current
  Vector6 v_f_hat{Vector6::Zero()};
  Vector6 tau_md{Vector6::Zero()};  ///< true lumped disturbance as acceleration M⁻¹τ_E
  Vector6 tau_md_hat{Vector6::Zero()};
  Vector6 tau_command{Vector6::Zero()};
  Vector6 tau_applied{Vector6::Zero()};
  Vector8 u{Vector8::Zero()};  ///< thrusts held over [t, t + dt)
  std::uint8_t saturated_mask{0};
};

enum class RunStatusCode {
  kOk = 0,
  kEulerSingularity,   ///< θ reached ±90° (within model::kEulerCosThreshold)
  kNonFinite,          ///< a non-finite value in the state, the measurement or the control
  kDiverged,           ///< a state component exceeded SimOptions::divergence_limit
  kIntegratorFailure,  ///< CVODE returned an error flag (message says which)
};
[[nodiscard]] const char* ToString(RunStatusCode code) noexcept;

/// How a run ended: where (time) and in which state, with a one-line message.
struct RunStatus {
  RunStatusCode code{RunStatusCode::kOk};
  double t{0.0};
  Vector12 state{Vector12::Zero()};
  std::string message;
  [[nodiscard]] bool ok() const noexcept { return code == RunStatusCode::kOk; }
};

/// Cumulative integrator work over a run. For CVODE and ARKODE the counters are summed over all
/// re-initialisations (one per control period; ARKODE has no nonlinear solver, so no convergence failures); for
/// RK4 `steps` counts RK4 steps and `rhs_evals` = 4·steps.
struct IntegratorStats {
  long steps{0};
  long rhs_evals{0};
  long error_test_failures{0};
  long nonlinear_convergence_failures{0};
  long reinitialisations{0};
};

struct RunResult {
  RunStatus status;
  std::vector<LogRow> log;  ///< the FullLog of RunClosedLoop without a sink; empty when the caller passed a sink
  IntegratorStats stats;
  double wall_time_s{0.0};  ///< wall-clock time of the loop (steady_clock), s
};

}  // namespace uuvsmc::sim
