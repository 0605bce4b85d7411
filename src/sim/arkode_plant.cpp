// ARKODE ERKStep (SUNDIALS 6.4) plant integrator: RAII over the C handles, the noexcept right-hand-side
// trampoline, flag checking and cumulative statistics; the counterpart of cvode_plant.cpp for an explicit
// Runge–Kutta pair. SUNDIALS headers stay in src/ (the library links SUNDIALS privately).
#include <arkode/arkode.h>
#include <arkode/arkode_butcher_erk.h>
#include <arkode/arkode_erkstep.h>
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_types.h>

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "sundials_flags.hpp"
#include "uuvsmc/sim/plant.hpp"

namespace uuvsmc::sim {
namespace detail {

std::string ArkodeFlagName(int flag) {
  char* name = ERKStepGetReturnFlagName(flag);
  if (name == nullptr) return "flag " + std::to_string(flag);
  std::string out(name);
  std::free(name);
  return out;
}

}  // namespace detail

namespace {

static_assert(sizeof(sunrealtype) == sizeof(double), "uuvsmc needs SUNDIALS built in double precision");

/// The Butcher table: Zonneveld 5-3-4, ERKStep's default for order 4 in SUNDIALS 6.4 (ERKSTEP_DEFAULT_4), named
/// here so that a change of SUNDIALS' default does not change the integrator silently.
constexpr ARKODE_ERKTableID kTable = ARKODE_ZONNEVELD_5_3_4;

/// Smallest ERKStep step, s: as CvodePlant's kCvodeMinStep (far below any step the smooth plant needs, above the
/// time resolution ulp(t) ≤ 1.5e-11 s for t ≤ 1e5 s). Only failing steps are held to it.
constexpr double kArkodeMinStep = 1e-10;

void ThrowIfFailed(int flag, const char* call) {
  if (flag < 0) {
    throw std::runtime_error(fmt::format("{} returned {} ({})", call, detail::ArkodeFlagName(flag), flag));
  }
}

template <typename T>
T* ThrowIfNull(T* handle, const char* call) {
  if (handle == nullptr) throw std::runtime_error(fmt::format("{} returned NULL (out of memory?)", call));
  return handle;
}

}  // namespace

struct ArkodePlant::Impl {
  Impl(const PlantModel& m, const SimOptions& o) : model(m), options(o) {}
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() {
    if (mem != nullptr) ERKStepFree(&mem);
    if (y != nullptr) N_VDestroy(y);
    if (ctx != nullptr) SUNContext_Free(&ctx);
  }

  /// ẋ = f(t, x) for ERKStep. noexcept: no exception may cross the C frames. Returns 0 on success, +1 for a
  /// non-finite value or the Euler singularity (ERKStep cannot retry and stops with ARK_UNREC_RHSFUNC_ERR), −1 if
  /// the right-hand side threw. The cause, time and state of the last failure are recorded.
  static int Rhs(sunrealtype t, N_Vector y_in, N_Vector y_dot, void* user_data) noexcept {
    auto* self = static_cast<Impl*>(user_data);
    try {
      const Vector12 x = Eigen::Map<const Vector12>(N_VGetArrayPointer(y_in));
      Vector12 x_dot;
      const StepStatus s = self->model.Derivative(t, x, self->tau, &x_dot);
      if (s != StepStatus::kOk) {
        self->rhs_failure = s;
        self->rhs_failure_t = t;
        self->rhs_failure_x = x;
        return 1;
      }
      Eigen::Map<Vector12>(N_VGetArrayPointer(y_dot)) = x_dot;
      return 0;
    } catch (...) {
      self->rhs_threw = true;
      self->rhs_failure_t = t;
      return -1;
    }
  }

  /// Called by ARKODE after every accepted step with its end time t_n: on a failure ERKStepEvolve returns the
  /// solution at t_n but the time of the failing stage, so the last good time is recorded here.
  static int AfterStep(sunrealtype t, N_Vector /*y*/, void* user_data) noexcept {
    static_cast<Impl*>(user_data)->t_accepted = t;
    return 0;
  }

  /// SUNDIALS' error and warning messages go here instead of stderr; the last one is kept (no allocation).
  static void ErrorHandler(int /*error_code*/, const char* /*module*/, const char* function, char* msg,
                           void* user_data) noexcept {
    auto* self = static_cast<Impl*>(user_data);
    std::snprintf(self->last_message, sizeof(self->last_message), "%s: %s", function != nullptr ? function : "",
                  msg != nullptr ? msg : "");
  }

  PlantStatus Failure(RunStatusCode code, const char* call, int flag, double t_target) const noexcept {
    PlantStatus s;
    s.code = code;
    s.t = t;
    s.state = x;
    s.call = call;
    s.flag = flag;
    s.t_target = t_target;
    return s;
  }

  PlantStatus Ok() const noexcept {
    PlantStatus s;
    s.t = t;
    s.state = x;
    return s;
  }

  /// The recorded right-hand-side refusal as the cause of a failed call: its time and state, unless ARKODE
  /// probed a non-finite time or state — then the last point reached.
  void FillRhsCause(PlantStatus* s) const noexcept {
    s->rhs = rhs_failure;
    if (std::isfinite(rhs_failure_t)) s->t = rhs_failure_t;
    if (rhs_failure_x.allFinite()) s->state = rhs_failure_x;
  }

  /// Adds the counters accumulated since the last read. ERKStepReset keeps ARKODE's counters (SUNDIALS 6.4);
  /// should a version zero them, a counter below the last read value starts the differences afresh.
  int AccumulateStats() noexcept {
    long nst = 0, nfe = 0, netf = 0;
    int flag = ERKStepGetNumSteps(mem, &nst);
    if (flag < 0) return flag;
    flag = ERKStepGetNumRhsEvals(mem, &nfe);
    if (flag < 0) return flag;
    flag = ERKStepGetNumErrTestFails(mem, &netf);
    if (flag < 0) return flag;
    if (nst < read_steps || nfe < read_rhs || netf < read_etf) read_steps = read_rhs = read_etf = 0;
    stats.steps += nst - read_steps;
    stats.rhs_evals += nfe - read_rhs;
    stats.error_test_failures += netf - read_etf;
    read_steps = nst;
    read_rhs = nfe;
    read_etf = netf;
    return 0;
  }

  PlantModel model;
  SimOptions options;
  Vector12 x{Vector12::Zero()};  ///< the state; the N_Vector y wraps this storage
  Vector6 tau{Vector6::Zero()};  ///< the held input of the current period
  double t{0.0};
  double t_period_end{0.0};
  double t_accepted{0.0};  ///< end of the last accepted step (or the reset time)
  bool period_open{false};

  SUNContext ctx{nullptr};
  N_Vector y{nullptr};
  void* mem{nullptr};

  StepStatus rhs_failure{StepStatus::kOk};
  double rhs_failure_t{0.0};
  Vector12 rhs_failure_x{Vector12::Zero()};
  bool rhs_threw{false};
  char last_message[512] = {};

  IntegratorStats stats;
  long read_steps{0}, read_rhs{0}, read_etf{0};
};

ArkodePlant::ArkodePlant(const PlantModel& model, const SimOptions& options)
    : impl_(std::make_unique<Impl>(model, options)) {
  options.Validate();
  Impl& p = *impl_;
  ThrowIfFailed(SUNContext_Create(nullptr, &p.ctx), "SUNContext_Create");
  p.y = ThrowIfNull(N_VMake_Serial(12, p.x.data(), p.ctx), "N_VMake_Serial");
  p.mem = ThrowIfNull(ERKStepCreate(&Impl::Rhs, 0.0, p.y, p.ctx), "ERKStepCreate");
  ThrowIfFailed(ERKStepSetErrHandlerFn(p.mem, &Impl::ErrorHandler, &p), "ERKStepSetErrHandlerFn");
  ThrowIfFailed(ERKStepSetUserData(p.mem, &p), "ERKStepSetUserData");
  ThrowIfFailed(ERKStepSetTableNum(p.mem, kTable), "ERKStepSetTableNum");
  ThrowIfFailed(ERKStepSStolerances(p.mem, options.rtol, options.atol), "ERKStepSStolerances");
  ThrowIfFailed(ERKStepSetMaxNumSteps(p.mem, options.cvode_max_steps), "ERKStepSetMaxNumSteps");
  ThrowIfFailed(ERKStepSetMinStep(p.mem, kArkodeMinStep), "ERKStepSetMinStep");
  ThrowIfFailed(ERKStepSetPostprocessStepFn(p.mem, &Impl::AfterStep), "ERKStepSetPostprocessStepFn");
}

ArkodePlant::~ArkodePlant() = default;
ArkodePlant::ArkodePlant(ArkodePlant&&) noexcept = default;
ArkodePlant& ArkodePlant::operator=(ArkodePlant&&) noexcept = default;

PlantStatus ArkodePlant::Reset(double t0, const Vector12& x0) noexcept {
  Impl& p = *impl_;
  p.t = t0;
  p.t_period_end = t0;
  p.t_accepted = t0;
  p.x = x0;
  p.tau.setZero();
  p.period_open = false;
  p.stats = IntegratorStats{};
  p.last_message[0] = '\0';
  if (!std::isfinite(t0) || !x0.allFinite()) {
    PlantStatus s = p.Failure(RunStatusCode::kNonFinite, "Reset", 0, t0);
    s.rhs = StepStatus::kNonFinite;
    return s;
  }
  // ARKODE's counters run on across Reset; start the differences from their present values.
  if (const int flag = p.AccumulateStats(); flag < 0) {
    return p.Failure(RunStatusCode::kIntegratorFailure, "ERKStepGetNumSteps", flag, t0);
  }
  p.stats = IntegratorStats{};
  return p.Ok();
}

PlantStatus ArkodePlant::BeginPeriod(const Vector6& tau_applied, double t_period_end) noexcept {
  Impl& p = *impl_;
  if (!(t_period_end > p.t) || !std::isfinite(t_period_end)) {
    PlantStatus s = p.Failure(RunStatusCode::kIntegratorFailure, "BeginPeriod", 0, t_period_end);
    s.note = "a period must end after the current time";
    return s;
  }
  p.tau = tau_applied;  // zero-order hold over [t, t_period_end]
  p.t_period_end = t_period_end;
  p.last_message[0] = '\0';
  // The held input jumps at t: restart the one-step method from (t, x); nothing of the old period carries over.
  int flag = ERKStepReset(p.mem, p.t, p.y);
  if (flag < 0) return p.Failure(RunStatusCode::kIntegratorFailure, "ERKStepReset", flag, t_period_end);
  p.t_accepted = p.t;
  ++p.stats.reinitialisations;
  // First step: the whole period (the plant's time scales, ≳ 0.4 s, are far longer than a control period; the
  // error test cuts it if not).
  flag = ERKStepSetInitStep(p.mem, t_period_end - p.t);
  if (flag < 0) return p.Failure(RunStatusCode::kIntegratorFailure, "ERKStepSetInitStep", flag, t_period_end);
  flag = ERKStepSetStopTime(p.mem, t_period_end);  // never step past the next input jump
  if (flag < 0) return p.Failure(RunStatusCode::kIntegratorFailure, "ERKStepSetStopTime", flag, t_period_end);
  p.period_open = true;
  return p.Ok();
}

PlantStatus ArkodePlant::AdvanceTo(double t) noexcept {
  Impl& p = *impl_;
  if (!p.period_open || !(t >= p.t) || t > p.t_period_end) {
    PlantStatus s = p.Failure(RunStatusCode::kIntegratorFailure, "AdvanceTo", 0, t);
    s.note = "a target time outside the held period";
    return s;
  }
  if (t == p.t) return p.Ok();
  p.last_message[0] = '\0';
  p.rhs_failure = StepStatus::kOk;
  p.rhs_threw = false;
  sunrealtype t_reached = p.t;
  const int flag = ERKStepEvolve(p.mem, t, p.y, &t_reached, ARK_NORMAL);  // writes x(t_reached) into p.x
  const int stats_flag = p.AccumulateStats();
  if (flag < 0) {
    // On failure ERKStepEvolve leaves the solution of the last accepted step in p.x, and t_reached is the time of
    // the failing stage: report the accepted step's time with its state.
    p.t = p.t_accepted;
    PlantStatus s = p.Failure(RunStatusCode::kIntegratorFailure, "ERKStepEvolve", flag, t);
    if (p.rhs_threw) {
      s.rhs_threw = true;
    } else if (p.rhs_failure != StepStatus::kOk) {
      // ERKStep stopped because the right-hand side refused to evaluate: that refusal is the cause.
      s.code =
          p.rhs_failure == StepStatus::kEulerSingularity ? RunStatusCode::kEulerSingularity : RunStatusCode::kNonFinite;
      p.FillRhsCause(&s);
    }
    return s;
  }
  if (stats_flag < 0) return p.Failure(RunStatusCode::kIntegratorFailure, "ERKStepGetNumSteps", stats_flag, t);
  // Trust but verify: ARKODE's internal time must have reached the target (it interpolates back to t).
  sunrealtype t_internal = 0.0;
  if (const int f = ERKStepGetCurrentTime(p.mem, &t_internal); f < 0) {
    return p.Failure(RunStatusCode::kIntegratorFailure, "ERKStepGetCurrentTime", f, t);
  }
  if (!(t_internal >= t - 4.0 * DBL_EPSILON * std::fabs(t)) || t_reached != t || !p.x.allFinite()) {
    PlantStatus s = p.Failure(RunStatusCode::kIntegratorFailure, "ERKStepEvolve", flag, t);
    s.t = t_internal;
    s.note = "ERKStepEvolve reported success without reaching the target time";
    if (p.rhs_failure != StepStatus::kOk) {
      s.code =
          p.rhs_failure == StepStatus::kEulerSingularity ? RunStatusCode::kEulerSingularity : RunStatusCode::kNonFinite;
      p.FillRhsCause(&s);
    }
    p.t = t_internal;
    return s;
  }
  p.t = t_reached;
  if (flag == ARK_TSTOP_RETURN) p.period_open = false;  // the stop time is reached; a new period must begin
  return p.Ok();
}

double ArkodePlant::time() const noexcept {
  return impl_->t;
}
const Vector12& ArkodePlant::state() const noexcept {
  return impl_->x;
}
const IntegratorStats& ArkodePlant::stats() const noexcept {
  return impl_->stats;
}
const PlantModel& ArkodePlant::model() const noexcept {
  return impl_->model;
}
std::string ArkodePlant::solver_message() const {
  return impl_->last_message;
}

}  // namespace uuvsmc::sim
