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

/// Resource limits of one closed-loop run, shared by every command that simulates (simulate, reproduce, tune's
/// tracking objective) and checked before anything is allocated (docs/architecture.md "Resource limits").
/// The most control periods N = t_end/dt of one run: 2e7 (2e4 s at the paper's 1 kHz).
inline constexpr long kMaxControlPeriods = 20000000;
/// The most observer sub-steps N × observer_substeps of one run (the work of the observer and the plant cuts).
inline constexpr long kMaxObserverSubsteps = 200000000;
/// The most rows a FullLog or DecimatedLog may reserve: 4e6 × sizeof(LogRow) = 2.3 GB (2000 s at 2 kHz). Longer
/// runs use the streaming sinks (StreamingCsvLog, metrics::OnlineMetricsSink), whose memory does not grow with the
/// horizon.
inline constexpr long kMaxLogRows = 4000000;
/// How far t_end/dt may lie from a whole number of periods, relative to t_end/dt.
inline constexpr double kHorizonRelativeTolerance = 1e-9;

/// Checks a run's length before anything is allocated and returns N = t_end/dt, the whole number of periods run
/// (the horizon run is N·dt, equal to t_end within kHorizonRelativeTolerance).
/// @throws InputError naming t_end_field (e.g. "scenario.t_end" or "--t-end") when t_end is not a whole number of
///         periods dt or N > kMaxControlPeriods, and substeps_field when N × observer_substeps >
///         kMaxObserverSubsteps. dt > 0 and t_end > 0 finite are the caller's (Scenario::Validate's).
long CheckRunLength(double t_end, double dt, int observer_substeps, const std::string& t_end_field,
                    const std::string& substeps_field);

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
  /// The run is declared diverged when one component of the true state exceeds the limit of its quantity. The
  /// defaults stop no run that completes today; θ is also bounded by the Euler check (±89.4°).
  struct DivergenceLimits {
    double position{1e4};          ///< |x|, |y|, |z|, m
    double angle{1e4};             ///< |φ|, |θ|, |ψ|, rad (ψ is not wrapped: a helix turns ω·t rad)
    double linear_velocity{1e3};   ///< |u|, |v|, |w|, m/s
    double angular_velocity{1e3};  ///< |p|, |q|, |r|, rad/s
  };
  DivergenceLimits divergence;
  int log_every{1};              ///< the default sink, FullLog, keeps one row every N control samples
  std::uint64_t seed{1};         ///< measurement-noise seed (sim/noise.hpp)
  /// Which derivative of v̂_f the loop hands the controller (ObserverEstimate::v_f_hat_dot), before the
  /// controller's own VfDotMode. kPeriodAverage: (v̂_f(t_k) − v̂_f(t_{k−1}))/Δt, exactly what the observer's
  /// sub-steps integrated over the period (docs/equations.md §6.2 item 2); equal to the observer's right-hand side
  /// when it runs once per period. kLastSubstep: the right-hand side of the last sub-step, which aliases the
  /// sub-step-rate sign chattering of ESHSMO into a bias when sub-stepped (docs/controllers.md).
  enum class VfDotFeed { kPeriodAverage, kLastSubstep };
  VfDotFeed vf_dot_feed{VfDotFeed::kPeriodAverage};
  /// @throws InputError ("--rtol", "--atol", "sim.rk4_substeps", "sim.cvode_max_steps", "sim.divergence.position"
  ///         (.angle, .linear_velocity, .angular_velocity),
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
  ThrusterVector u;  ///< thrusts held over [t, t + dt), one per thruster of the layout (N)
  std::uint16_t saturated_mask{0};  ///< bit i set when thruster i was clipped (model::Allocation)
};

enum class RunStatusCode {
  kOk = 0,
  kEulerSingularity,   ///< θ reached ±90° (within model::kEulerCosThreshold)
  kNonFinite,          ///< a non-finite value in the state, the measurement or the control
  kDiverged,           ///< a state component exceeded its SimOptions::divergence limit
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
