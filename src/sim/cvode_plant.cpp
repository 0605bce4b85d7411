// CVODE (SUNDIALS 6.4) plant integrator: RAII over the C handles, the noexcept right-hand-side trampoline, flag
// checking and cumulative statistics. SUNDIALS headers stay in src/ (the library links SUNDIALS privately).
#include <cvode/cvode.h>
#include <fmt/format.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_types.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

#include "uuvsmc/core/math.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "sundials_flags.hpp"
#include "uuvsmc/sim/plant.hpp"

namespace uuvsmc::sim {
namespace detail {

std::string CvodeFlagName(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  if (name == nullptr) return "flag " + std::to_string(flag);
  std::string out(name);
  std::free(name);
  return out;
}

}  // namespace detail

namespace {

static_assert(sizeof(sunrealtype) == sizeof(double), "uuvsmc needs SUNDIALS built in double precision");

/// Smallest CVODE step, s. Far below any step the smooth plant needs (≥ 1e-6 s even at rtol 1e-12, and control
/// periods are ≥ 1e-6 s), and above the time resolution ulp(t) ≤ 1.5e-11 s for t ≤ 1e5 s. Only failing steps are
/// held to it (CVODE applies h_min after error-test and convergence failures, not to the step that lands on the
/// stop time).
constexpr double kCvodeMinStep = 1e-10;

void ThrowIfFailed(int flag, const char* call) {
  if (flag < 0) throw std::runtime_error(fmt::format("{} returned {} ({})", call, detail::CvodeFlagName(flag), flag));
}

template <typename T>
T* ThrowIfNull(T* handle, const char* call) {
  if (handle == nullptr) throw std::runtime_error(fmt::format("{} returned NULL (out of memory?)", call));
  return handle;
}

}  // namespace

struct CvodePlant::Impl {
  Impl(const PlantModel& m, const SimOptions& o) : model(m), options(o) {}
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl() {
    if (mem != nullptr) CVodeFree(&mem);
    if (nls != nullptr) SUNNonlinSolFree(nls);
    if (ls != nullptr) SUNLinSolFree(ls);
    if (a != nullptr) SUNMatDestroy(a);
    if (y != nullptr) N_VDestroy(y);
    if (ctx != nullptr) SUNContext_Free(&ctx);
  }

  /// ẋ = f(t, x) for CVODE. noexcept: no exception may cross the C frames. Returns 0 on success, +1 for a
  /// recoverable failure (non-finite value or Euler singularity: CVODE retries with a smaller step), −1 if the
  /// right-hand side threw (unrecoverable). The cause, time and state of the last failure are recorded.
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

  /// The recorded right-hand-side refusal as the cause of a failed CVode call: its time and state, unless CVODE
  /// probed a non-finite time or state (e.g. h = NaN after an overflowing derivative) — then the last point reached.
  void FillRhsCause(PlantStatus* s) const noexcept {
    s->rhs = rhs_failure;
    if (std::isfinite(rhs_failure_t)) s->t = rhs_failure_t;
    if (rhs_failure_x.allFinite()) s->state = rhs_failure_x;
  }

  /// Adds the counters accumulated since the last read (CVodeReInit resets CVODE's own counters).
  int AccumulateStats() noexcept {
    long nst = 0, nfe = 0, nsetups = 0, netf = 0, nfe_ls = 0, nncf = 0;
    int qlast = 0, qcur = 0;
    sunrealtype h0 = 0.0, hlast = 0.0, hcur = 0.0, tcur = 0.0;
    int flag = CVodeGetIntegratorStats(mem, &nst, &nfe, &nsetups, &netf, &qlast, &qcur, &h0, &hlast, &hcur, &tcur);
    if (flag < 0) return flag;
    flag = CVodeGetNumNonlinSolvConvFails(mem, &nncf);
    if (flag < 0) return flag;
    if (ls != nullptr) {
      flag = CVodeGetNumLinRhsEvals(mem, &nfe_ls);  // difference-quotient Jacobian columns (BDF only)
      if (flag < 0) return flag;
    }
    stats.steps += nst - read_steps;
    stats.rhs_evals += (nfe + nfe_ls) - read_rhs;
    stats.error_test_failures += netf - read_etf;
    stats.nonlinear_convergence_failures += nncf - read_ncf;
    read_steps = nst;
    read_rhs = nfe + nfe_ls;
    read_etf = netf;
    read_ncf = nncf;
    return 0;
  }

  PlantModel model;
  SimOptions options;
  Vector12 x{Vector12::Zero()};  ///< the state; the N_Vector y wraps this storage
  Vector6 tau{Vector6::Zero()};  ///< the held input of the current period
  double t{0.0};
  double t_period_end{0.0};
  bool period_open{false};

  SUNContext ctx{nullptr};
  N_Vector y{nullptr};
  void* mem{nullptr};
  SUNNonlinearSolver nls{nullptr};
  SUNMatrix a{nullptr};
  SUNLinearSolver ls{nullptr};

  StepStatus rhs_failure{StepStatus::kOk};
  double rhs_failure_t{0.0};
  Vector12 rhs_failure_x{Vector12::Zero()};
  bool rhs_threw{false};
  char last_message[512] = {};

  IntegratorStats stats;
  long read_steps{0}, read_rhs{0}, read_etf{0}, read_ncf{0};
};

CvodePlant::CvodePlant(const PlantModel& model, const SimOptions& options)
    : impl_(std::make_unique<Impl>(model, options)) {
  options.Validate();
  Impl& p = *impl_;
  ThrowIfFailed(SUNContext_Create(nullptr, &p.ctx), "SUNContext_Create");
  p.y = ThrowIfNull(N_VMake_Serial(12, p.x.data(), p.ctx), "N_VMake_Serial");
  const int lmm = options.cvode_method == CvodeMethod::kBdf ? CV_BDF : CV_ADAMS;
  p.mem = ThrowIfNull(CVodeCreate(lmm, p.ctx), "CVodeCreate");
  ThrowIfFailed(CVodeSetErrHandlerFn(p.mem, &Impl::ErrorHandler, &p), "CVodeSetErrHandlerFn");
  ThrowIfFailed(CVodeInit(p.mem, &Impl::Rhs, 0.0, p.y), "CVodeInit");
  ThrowIfFailed(CVodeSetUserData(p.mem, &p), "CVodeSetUserData");
  ThrowIfFailed(CVodeSStolerances(p.mem, options.rtol, options.atol), "CVodeSStolerances");
  ThrowIfFailed(CVodeSetMaxNumSteps(p.mem, options.cvode_max_steps), "CVodeSetMaxNumSteps");
  // h_min: CVODE otherwise creeps towards a state where the right-hand side refuses (θ → ±90°) with ever smaller
  // steps until mxstep is exhausted, and with a huge derivative it can even take a zero step (h₀ underflow) and
  // report success without advancing; with h_min it fails at once (CV_CONV_FAILURE / CV_REPTD_RHSFUNC_ERR).
  ThrowIfFailed(CVodeSetMinStep(p.mem, kCvodeMinStep), "CVodeSetMinStep");
  if (options.cvode_method == CvodeMethod::kAdams) {
    // Non-stiff: functional (fixed-point) iteration, no Anderson acceleration, no Jacobian.
    p.nls = ThrowIfNull(SUNNonlinSol_FixedPoint(p.y, 0, p.ctx), "SUNNonlinSol_FixedPoint");
    ThrowIfFailed(CVodeSetNonlinearSolver(p.mem, p.nls), "CVodeSetNonlinearSolver");
  } else {
    // BDF with CVODE's default Newton iteration and a dense direct solver (difference-quotient Jacobian).
    p.a = ThrowIfNull(SUNDenseMatrix(12, 12, p.ctx), "SUNDenseMatrix");
    p.ls = ThrowIfNull(SUNLinSol_Dense(p.y, p.a, p.ctx), "SUNLinSol_Dense");
    ThrowIfFailed(CVodeSetLinearSolver(p.mem, p.ls, p.a), "CVodeSetLinearSolver");
  }
}

CvodePlant::~CvodePlant() = default;
CvodePlant::CvodePlant(CvodePlant&&) noexcept = default;
CvodePlant& CvodePlant::operator=(CvodePlant&&) noexcept = default;

PlantStatus CvodePlant::Reset(double t0, const Vector12& x0) noexcept {
  Impl& p = *impl_;
  p.t = t0;
  p.t_period_end = t0;
  p.x = x0;
  p.tau.setZero();
  p.period_open = false;
  p.stats = IntegratorStats{};
  p.read_steps = p.read_rhs = p.read_etf = p.read_ncf = 0;
  p.last_message[0] = '\0';
  if (!std::isfinite(t0) || !x0.allFinite()) {
    PlantStatus s = p.Failure(RunStatusCode::kNonFinite, "Reset", 0, t0);
    s.rhs = StepStatus::kNonFinite;
    return s;
  }
  return p.Ok();
}

PlantStatus CvodePlant::BeginPeriod(const Vector6& tau_applied, double t_period_end) noexcept {
  Impl& p = *impl_;
  if (!(t_period_end > p.t) || !std::isfinite(t_period_end)) {
    PlantStatus s = p.Failure(RunStatusCode::kIntegratorFailure, "BeginPeriod", 0, t_period_end);
    s.note = "a period must end after the current time";
    return s;
  }
  p.tau = tau_applied;  // zero-order hold over [t, t_period_end]
  p.t_period_end = t_period_end;
  p.last_message[0] = '\0';
  // The held input jumps at t: restart the multistep method from (t, x) (order 1, new initial step).
  int flag = CVodeReInit(p.mem, p.t, p.y);
  if (flag < 0) return p.Failure(RunStatusCode::kIntegratorFailure, "CVodeReInit", flag, t_period_end);
  p.read_steps = p.read_rhs = p.read_etf = p.read_ncf = 0;  // CVodeReInit zeroes CVODE's counters
  ++p.stats.reinitialisations;
  flag = CVodeSetStopTime(p.mem, t_period_end);  // never step past the next input jump
  if (flag < 0) return p.Failure(RunStatusCode::kIntegratorFailure, "CVodeSetStopTime", flag, t_period_end);
  p.period_open = true;
  return p.Ok();
}

PlantStatus CvodePlant::AdvanceTo(double t) noexcept {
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
  const int flag = CVode(p.mem, t, p.y, &t_reached, CV_NORMAL);  // writes x(t_reached) into p.x
  const int stats_flag = p.AccumulateStats();
  if (flag < 0) {
    p.t = t_reached;
    PlantStatus s = p.Failure(RunStatusCode::kIntegratorFailure, "CVode", flag, t);
    if (p.rhs_threw) {
      s.rhs_threw = true;
    } else if (p.rhs_failure != StepStatus::kOk) {
      // CVODE gave up after the right-hand side refused (recoverably) to evaluate: that refusal is the cause.
      s.code =
          p.rhs_failure == StepStatus::kEulerSingularity ? RunStatusCode::kEulerSingularity : RunStatusCode::kNonFinite;
      p.FillRhsCause(&s);
    }
    return s;
  }
  if (stats_flag < 0) return p.Failure(RunStatusCode::kIntegratorFailure, "CVodeGetIntegratorStats", stats_flag, t);
  // Trust but verify: CVODE's internal time must have reached the target (it interpolates back to t).
  sunrealtype t_internal = 0.0;
  if (const int f = CVodeGetCurrentTime(p.mem, &t_internal); f < 0) {
    return p.Failure(RunStatusCode::kIntegratorFailure, "CVodeGetCurrentTime", f, t);
  }
  if (!(t_internal >= t - 4.0 * DBL_EPSILON * std::fabs(t)) || t_reached != t || !p.x.allFinite()) {
    PlantStatus s = p.Failure(RunStatusCode::kIntegratorFailure, "CVode", flag, t);
    s.t = t_internal;
    s.note = "CVode reported success without reaching the target time";
    if (p.rhs_failure != StepStatus::kOk) {
      s.code =
          p.rhs_failure == StepStatus::kEulerSingularity ? RunStatusCode::kEulerSingularity : RunStatusCode::kNonFinite;
      p.FillRhsCause(&s);
    }
    p.t = t_internal;
    return s;
  }
  p.t = t_reached;
  if (flag == CV_TSTOP_RETURN) p.period_open = false;  // the stop time is reached; a new period must begin
  return p.Ok();
}

double CvodePlant::time() const noexcept {
  return impl_->t;
}
const Vector12& CvodePlant::state() const noexcept {
  return impl_->x;
}
const IntegratorStats& CvodePlant::stats() const noexcept {
  return impl_->stats;
}
const PlantModel& CvodePlant::model() const noexcept {
  return impl_->model;
}
std::string CvodePlant::solver_message() const {
  return impl_->last_message;
}

std::string Describe(const PlantStatus& status, const std::string& solver_message) {
  std::string where;
  if (std::string(status.call) == "RK4") {
    where = fmt::format("in RK4 integrating to t={:.9g} s", status.t_target);
  } else if (status.flag != 0) {
    // ARKODE's calls are all ERKStep*; its flags share CVODE's numbers but not their names.
    const bool arkode = std::string_view(status.call).starts_with("ERKStep");
    const std::string name = arkode ? detail::ArkodeFlagName(status.flag) : detail::CvodeFlagName(status.flag);
    where = fmt::format("{} returned {} (flag {}) integrating to t={:.9g} s", status.call, name, status.flag,
                        status.t_target);
  } else {
    where = fmt::format("in {} (target t={:.9g} s)", status.call, status.t_target);
  }
  std::string text;
  switch (status.code) {
    case RunStatusCode::kOk: text = fmt::format("ok at t={:.9g} s", status.t); break;
    case RunStatusCode::kEulerSingularity:
      text = fmt::format(
          "Euler singularity at t={:.9g} s: theta = {:.6g} deg, |cos theta| <= {:g} in the plant "
          "right-hand side; {}",
          status.t, RadToDeg(status.state[4]), model::kEulerCosThreshold, where);
      break;
    case RunStatusCode::kNonFinite:
      text = fmt::format(
          "non-finite value in the plant right-hand side at t={:.9g} s (state, current v_f(t) or "
          "disturbance tau_E(t)); {}",
          status.t, where);
      break;
    case RunStatusCode::kDiverged: text = fmt::format("plant diverged at t={:.9g} s; {}", status.t, where); break;
    case RunStatusCode::kIntegratorFailure:
      text = fmt::format("integrator failure at t={:.9g} s: {}{}", status.t, where,
                         status.rhs_threw ? " (the right-hand side threw an exception)" : "");
      break;
  }
  if (status.note[0] != '\0') text += fmt::format(" ({})", status.note);
  if (!solver_message.empty()) text += "; SUNDIALS: " + solver_message;
  return text;
}

}  // namespace uuvsmc::sim
