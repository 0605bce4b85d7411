// What CvodePlant and ArkodePlant share (not installed; src/sim only, SUNDIALS headers stay in src/): the state
// behind detail::SundialsPlant's pointer, the noexcept right-hand-side trampoline and error handler, the
// PlantStatus helpers, and the checks before and after an integration call. Each plant's Impl derives from
// SundialsCore and adds its solver memory, its counters and the calls of its own SUNDIALS package.
#pragma once

#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_types.h>

#include <stdexcept>
#include <string>

#include "sundials_flags.hpp"
#include "uuvsmc/sim/plant.hpp"

namespace uuvsmc::sim::detail {

static_assert(sizeof(sunrealtype) == sizeof(double), "uuvsmc needs SUNDIALS built in double precision");

/// CvodeFlagName or ArkodeFlagName.
using FlagNameFn = std::string (*)(int flag);

/// The name returned by a SUNDIALS *GetReturnFlagName (malloc'd, freed here), or "flag <n>" if it returned NULL.
[[nodiscard]] std::string TakeFlagName(char* name, int flag);

/// Setup calls only: throws std::runtime_error "<call> returned <name> (<flag>)" for a negative flag.
inline void ThrowIfFailed(int flag, const char* call, FlagNameFn flag_name) {
  if (flag < 0) throw std::runtime_error(fmt::format("{} returned {} ({})", call, flag_name(flag), flag));
}

template <typename T>
T* ThrowIfNull(T* handle, const char* call) {
  if (handle == nullptr) throw std::runtime_error(fmt::format("{} returned NULL (out of memory?)", call));
  return handle;
}

/// What FinishAdvance needs to know of one SUNDIALS package.
struct SolverCalls {
  const char* advance;       ///< the integration call: "CVode", "ERKStepEvolve"
  const char* stats;         ///< the call named when reading the counters fails
  const char* current_time;  ///< the call that reads the solver's internal time
  const char* not_reached;   ///< the note when the integration call reported success without reaching the target
  int (*get_current_time)(void* mem, sunrealtype* t_internal);
  int tstop_return;  ///< the flag of a return at the stop time
};

struct SundialsCore {
  SundialsCore(const PlantModel& m, const SimOptions& o)
      : model(m), options(o), quaternion(o.attitude == AttitudeKind::kQuaternion) {}
  SundialsCore(const SundialsCore&) = delete;
  SundialsCore& operator=(const SundialsCore&) = delete;
  /// Frees the N_Vector and the context, after the derived Impl has freed the solver memory and its solvers.
  virtual ~SundialsCore();

  /// Creates the SUNContext and the serial N_Vector y wrapping x, or z with the quaternion attitude (throws like
  /// ThrowIfFailed / ThrowIfNull).
  void CreateContextAndVector(FlagNameFn flag_name);

  /// The length of the integrated state: 12, or 13 with the quaternion attitude.
  [[nodiscard]] int size() const noexcept { return quaternion ? 13 : 12; }

  /// The user data (and error-handler data) to give the solver: Rhs and ErrorHandler cast it back.
  [[nodiscard]] void* user_data() noexcept { return this; }

  /// ẋ = f(t, x) for the solver. noexcept: no exception may cross the C frames. Returns 0 on success, +1 for a
  /// recoverable failure (non-finite value or Euler singularity: CVODE retries with a smaller step, ERKStep cannot
  /// and stops with ARK_UNREC_RHSFUNC_ERR), −1 if the right-hand side threw (unrecoverable). The cause, time and
  /// state of the last failure are recorded.
  static int Rhs(sunrealtype t, N_Vector y_in, N_Vector y_dot, void* user_data) noexcept;

  /// SUNDIALS' error and warning messages go here instead of stderr; the last one is kept (no allocation).
  static void ErrorHandler(int error_code, const char* module, const char* function, char* msg,
                           void* user_data) noexcept;

  [[nodiscard]] PlantStatus Failure(RunStatusCode code, const char* call, int flag, double t_target) const noexcept;
  [[nodiscard]] PlantStatus Ok() const noexcept;

  /// Reset's common part: the state at t0, no held input, zero statistics, no message. A non-finite t0 or x0 is
  /// kNonFinite.
  [[nodiscard]] PlantStatus ResetState(double t0, const Vector12& x0) noexcept;

  /// BeginPeriod's common part: checks t_period_end and holds tau_applied over [t, t_period_end] (zero-order hold).
  /// Ok() or the failure to return; the solver is restarted and period_open set by the caller.
  [[nodiscard]] PlantStatus HoldInput(const Vector6& tau_applied, double t_period_end) noexcept;

  /// AdvanceTo's checks before the integration call. False with *done the status to return at once (a target
  /// outside the held period, or t_target = t); true with the message and the recorded refusal cleared.
  [[nodiscard]] bool StartAdvance(double t_target, PlantStatus* done) noexcept;

  /// AdvanceTo's checks after the integration call, which returned `flag` and t_reached, with the counters read
  /// (stats_flag). On a failure the time is t_failed (the state is x as the solver left it) and a recorded
  /// refusal of the right-hand side is the cause. On success, trust but verify: the solver's internal time must
  /// have reached the target (it interpolates back to it) and x must be finite.
  [[nodiscard]] PlantStatus FinishAdvance(const SolverCalls& calls, double t_target, int flag, double t_reached,
                                          double t_failed, int stats_flag) noexcept;

  PlantModel model;
  SimOptions options;
  bool quaternion;               ///< options.attitude is kQuaternion: y wraps z, and x is computed from it
  Vector12 x{Vector12::Zero()};  ///< the state; the N_Vector y wraps this storage with the Euler attitude
  Vector13 z{Vector13::Zero()};  ///< [p_N; q; v_r], what y wraps with the quaternion attitude (sim/plant.hpp)
  Vector6 tau{Vector6::Zero()};  ///< the held input of the current period
  double t{0.0};
  double t_period_end{0.0};
  bool period_open{false};

  SUNContext ctx{nullptr};
  N_Vector y{nullptr};
  void* mem{nullptr};  ///< the solver memory, created and freed by the derived Impl

  StepStatus rhs_failure{StepStatus::kOk};
  double rhs_failure_t{0.0};
  Vector12 rhs_failure_x{Vector12::Zero()};
  bool rhs_threw{false};
  char last_message[512] = {};

  IntegratorStats stats;

 private:
  /// The recorded right-hand-side refusal as the cause of a failed call: kEulerSingularity or kNonFinite at its
  /// time and state, unless the solver probed a non-finite time or state (e.g. h = NaN after an overflowing
  /// derivative) — then the last point reached.
  void BlameRhs(PlantStatus* s) const noexcept;
};

}  // namespace uuvsmc::sim::detail
