// CVODE (SUNDIALS 6.4) plant integrator: RAII over CVODE's own handles, its setup, the restart at each input jump
// and cumulative statistics, on the parts shared with ArkodePlant (sundials_common.hpp: the noexcept right-hand-side
// trampoline, flag checking); and Describe(). SUNDIALS headers stay in src/ (the library links SUNDIALS privately).
#include <cvode/cvode.h>
#include <fmt/format.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <string>
#include <string_view>

#include "sundials_common.hpp"
#include "sundials_flags.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/sim/plant.hpp"

namespace uuvsmc::sim {
namespace detail {

std::string CvodeFlagName(int flag) {
  return TakeFlagName(CVodeGetReturnFlagName(flag), flag);
}

}  // namespace detail

namespace {

/// Smallest CVODE step, s. Far below any step the smooth plant needs (≥ 1e-6 s even at rtol 1e-12, and control
/// periods are ≥ 1e-6 s), and above the time resolution ulp(t) ≤ 1.5e-11 s for t ≤ 1e5 s. Only failing steps are
/// held to it (CVODE applies h_min after error-test and convergence failures, not to the step that lands on the
/// stop time).
constexpr double kCvodeMinStep = 1e-10;

constexpr detail::SolverCalls kCvodeCalls{"CVode",
                                          "CVodeGetIntegratorStats",
                                          "CVodeGetCurrentTime",
                                          "CVode reported success without reaching the target time",
                                          &CVodeGetCurrentTime,
                                          CV_TSTOP_RETURN};

void ThrowIfFailed(int flag, const char* call) {
  detail::ThrowIfFailed(flag, call, &detail::CvodeFlagName);
}

}  // namespace

struct CvodePlant::Impl final : detail::SundialsCore {
  using SundialsCore::SundialsCore;
  ~Impl() override {
    if (mem != nullptr) CVodeFree(&mem);
    if (nls != nullptr) SUNNonlinSolFree(nls);
    if (ls != nullptr) SUNLinSolFree(ls);
    if (a != nullptr) SUNMatDestroy(a);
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

  SUNNonlinearSolver nls{nullptr};
  SUNMatrix a{nullptr};
  SUNLinearSolver ls{nullptr};

  long read_steps{0}, read_rhs{0}, read_etf{0}, read_ncf{0};
};

CvodePlant::CvodePlant(const PlantModel& model, const SimOptions& options)
    : SundialsPlant(std::make_unique<Impl>(model, options)) {
  options.Validate();
  Impl& p = static_cast<Impl&>(*core_);
  p.CreateContextAndVector(&detail::CvodeFlagName);
  const int lmm = options.cvode_method == CvodeMethod::kBdf ? CV_BDF : CV_ADAMS;
  p.mem = detail::ThrowIfNull(CVodeCreate(lmm, p.ctx), "CVodeCreate");
  ThrowIfFailed(CVodeSetErrHandlerFn(p.mem, &Impl::ErrorHandler, p.user_data()), "CVodeSetErrHandlerFn");
  ThrowIfFailed(CVodeInit(p.mem, &Impl::Rhs, 0.0, p.y), "CVodeInit");
  ThrowIfFailed(CVodeSetUserData(p.mem, p.user_data()), "CVodeSetUserData");
  ThrowIfFailed(CVodeSStolerances(p.mem, options.rtol, options.atol), "CVodeSStolerances");
  ThrowIfFailed(CVodeSetMaxNumSteps(p.mem, options.cvode_max_steps), "CVodeSetMaxNumSteps");
  // h_min: CVODE otherwise creeps towards a state where the right-hand side refuses (θ → ±90°) with ever smaller
  // steps until mxstep is exhausted, and with a huge derivative it can even take a zero step (h₀ underflow) and
  // report success without advancing; with h_min it fails at once (CV_CONV_FAILURE / CV_REPTD_RHSFUNC_ERR).
  ThrowIfFailed(CVodeSetMinStep(p.mem, kCvodeMinStep), "CVodeSetMinStep");
  if (options.cvode_method == CvodeMethod::kAdams) {
    // Non-stiff: functional (fixed-point) iteration, no Anderson acceleration, no Jacobian.
    p.nls = detail::ThrowIfNull(SUNNonlinSol_FixedPoint(p.y, 0, p.ctx), "SUNNonlinSol_FixedPoint");
    ThrowIfFailed(CVodeSetNonlinearSolver(p.mem, p.nls), "CVodeSetNonlinearSolver");
  } else {
    // BDF with CVODE's default Newton iteration and a dense direct solver (difference-quotient Jacobian).
    p.a = detail::ThrowIfNull(SUNDenseMatrix(p.size(), p.size(), p.ctx), "SUNDenseMatrix");
    p.ls = detail::ThrowIfNull(SUNLinSol_Dense(p.y, p.a, p.ctx), "SUNLinSol_Dense");
    ThrowIfFailed(CVodeSetLinearSolver(p.mem, p.ls, p.a), "CVodeSetLinearSolver");
  }
}

PlantStatus CvodePlant::Reset(double t0, const Vector12& x0) noexcept {
  Impl& p = static_cast<Impl&>(*core_);
  p.read_steps = p.read_rhs = p.read_etf = p.read_ncf = 0;
  return p.ResetState(t0, x0);
}

PlantStatus CvodePlant::BeginPeriod(const Vector6& tau_applied, double t_period_end) noexcept {
  Impl& p = static_cast<Impl&>(*core_);
  if (PlantStatus s = p.HoldInput(tau_applied, t_period_end); !s.ok()) return s;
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
  Impl& p = static_cast<Impl&>(*core_);
  if (PlantStatus done; !p.StartAdvance(t, &done)) return done;
  sunrealtype t_reached = p.t;
  const int flag = CVode(p.mem, t, p.y, &t_reached, CV_NORMAL);  // writes x(t_reached) into p.x
  const int stats_flag = p.AccumulateStats();
  // On a failure CVODE's t_reached is the last point reached, with its state in p.x.
  return p.FinishAdvance(kCvodeCalls, t, flag, t_reached, t_reached, stats_flag);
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
