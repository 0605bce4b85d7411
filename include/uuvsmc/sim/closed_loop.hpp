/// @file
/// The hybrid closed loop of docs/architecture.md: a continuous plant (η, v_r) integrated by CVODE (adaptive,
/// error-controlled) or fixed-step RK4, driven by a digital observer + controller + allocator at a fixed period
/// with zero-order-hold thrust.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "uuvsmc/core/types.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/scenario/scenario.hpp"

namespace uuvsmc::sim {

enum class IntegratorKind { kCvode, kRk4 };

struct SimOptions {
  IntegratorKind integrator{IntegratorKind::kCvode};
  double rtol{1e-8};          ///< CVODE relative tolerance
  double atol{1e-10};         ///< CVODE absolute tolerance (all components)
  int rk4_substeps{1};        ///< RK4 steps per control period
  long cvode_max_steps{100000};  ///< CVODE steps allowed per control period
  double divergence_limit{1e4};  ///< |η| or |v_r| component above which the run is declared diverged
  int log_every{1};           ///< log one row every N control samples
  std::uint64_t seed{1};      ///< measurement-noise seed
  /// @throws InputError for rtol ∉ (0, 1), atol ≤ 0, non-positive substeps or limits.
  void Validate() const;
};

/// One logged control sample.
struct LogRow {
  double t{0.0};
  Vector6 eta{Vector6::Zero()};       ///< true η
  Vector6 v_r{Vector6::Zero()};       ///< true v_r
  Vector6 eta_d{Vector6::Zero()};
  Vector6 error{Vector6::Zero()};     ///< η − η_d, angles wrapped
  Vector6 v_f{Vector6::Zero()};       ///< true current
  Vector6 v_f_hat{Vector6::Zero()};
  Vector6 tau_md{Vector6::Zero()};    ///< true lumped disturbance as acceleration M⁻¹τ_E
  Vector6 tau_md_hat{Vector6::Zero()};
  Vector6 tau_command{Vector6::Zero()};
  Vector6 tau_applied{Vector6::Zero()};
  Vector8 u{Vector8::Zero()};         ///< thrusts held over [t, t + dt)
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

struct IntegratorStats {
  long steps{0};
  long rhs_evals{0};
  long error_test_failures{0};
  long nonlinear_convergence_failures{0};
  long reinitialisations{0};
};

struct RunResult {
  RunStatus status;
  std::vector<LogRow> log;
  IntegratorStats stats;
  double wall_time_s{0.0};
};

}  // namespace uuvsmc::sim
