// ARKODE ERKStep (SUNDIALS 6.4) plant integrator: RAII over the ERKStep memory, its setup, the reset at each input
// jump and cumulative statistics, on the parts shared with CvodePlant (sundials_common.hpp: the noexcept
// right-hand-side trampoline, flag checking). SUNDIALS headers stay in src/ (the library links SUNDIALS privately).
#include <arkode/arkode.h>
#include <arkode/arkode_butcher_erk.h>
#include <arkode/arkode_erkstep.h>

#include <string>

#include "sundials_common.hpp"
#include "sundials_flags.hpp"
#include "uuvsmc/sim/plant.hpp"

namespace uuvsmc::sim {
namespace detail {

std::string ArkodeFlagName(int flag) {
  return TakeFlagName(ERKStepGetReturnFlagName(flag), flag);
}

}  // namespace detail

namespace {

/// The Butcher table: Zonneveld 5-3-4, ERKStep's default for order 4 in SUNDIALS 6.4 (ERKSTEP_DEFAULT_4), named
/// here so that a change of SUNDIALS' default does not change the integrator silently.
constexpr ARKODE_ERKTableID kTable = ARKODE_ZONNEVELD_5_3_4;

/// Smallest ERKStep step, s: as CvodePlant's kCvodeMinStep (far below any step the smooth plant needs, above the
/// time resolution ulp(t) ≤ 1.5e-11 s for t ≤ 1e5 s). Only failing steps are held to it.
constexpr double kArkodeMinStep = 1e-10;

constexpr detail::SolverCalls kArkodeCalls{"ERKStepEvolve",
                                           "ERKStepGetNumSteps",
                                           "ERKStepGetCurrentTime",
                                           "ERKStepEvolve reported success without reaching the target time",
                                           &ERKStepGetCurrentTime,
                                           ARK_TSTOP_RETURN};

void ThrowIfFailed(int flag, const char* call) {
  detail::ThrowIfFailed(flag, call, &detail::ArkodeFlagName);
}

}  // namespace

struct ArkodePlant::Impl final : detail::SundialsCore {
  using SundialsCore::SundialsCore;
  ~Impl() override {
    if (mem != nullptr) ERKStepFree(&mem);
  }

  /// Called by ARKODE after every accepted step with its end time t_n: on a failure ERKStepEvolve returns the
  /// solution at t_n but the time of the failing stage, so the last good time is recorded here.
  static int AfterStep(sunrealtype t_n, N_Vector /*y*/, void* user_data) noexcept {
    static_cast<Impl*>(static_cast<SundialsCore*>(user_data))->t_accepted = t_n;
    return 0;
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

  double t_accepted{0.0};  ///< end of the last accepted step (or the reset time)
  long read_steps{0}, read_rhs{0}, read_etf{0};
};

ArkodePlant::ArkodePlant(const PlantModel& model, const SimOptions& options)
    : SundialsPlant(std::make_unique<Impl>(model, options)) {
  options.Validate();
  Impl& p = static_cast<Impl&>(*core_);
  p.CreateContextAndVector(&detail::ArkodeFlagName);
  p.mem = detail::ThrowIfNull(ERKStepCreate(&Impl::Rhs, 0.0, p.y, p.ctx), "ERKStepCreate");
  ThrowIfFailed(ERKStepSetErrHandlerFn(p.mem, &Impl::ErrorHandler, p.user_data()), "ERKStepSetErrHandlerFn");
  ThrowIfFailed(ERKStepSetUserData(p.mem, p.user_data()), "ERKStepSetUserData");
  ThrowIfFailed(ERKStepSetTableNum(p.mem, kTable), "ERKStepSetTableNum");
  ThrowIfFailed(ERKStepSStolerances(p.mem, options.rtol, options.atol), "ERKStepSStolerances");
  ThrowIfFailed(ERKStepSetMaxNumSteps(p.mem, options.cvode_max_steps), "ERKStepSetMaxNumSteps");
  ThrowIfFailed(ERKStepSetMinStep(p.mem, kArkodeMinStep), "ERKStepSetMinStep");
  ThrowIfFailed(ERKStepSetPostprocessStepFn(p.mem, &Impl::AfterStep), "ERKStepSetPostprocessStepFn");
}

PlantStatus ArkodePlant::Reset(double t0, const Vector12& x0) noexcept {
  Impl& p = static_cast<Impl&>(*core_);
  p.t_accepted = t0;
  if (PlantStatus s = p.ResetState(t0, x0); !s.ok()) return s;
  // ARKODE's counters run on across Reset; start the differences from their present values.
  if (const int flag = p.AccumulateStats(); flag < 0) {
    return p.Failure(RunStatusCode::kIntegratorFailure, "ERKStepGetNumSteps", flag, t0);
  }
  p.stats = IntegratorStats{};
  return p.Ok();
}

PlantStatus ArkodePlant::BeginPeriod(const Vector6& tau_applied, double t_period_end) noexcept {
  Impl& p = static_cast<Impl&>(*core_);
  if (PlantStatus s = p.HoldInput(tau_applied, t_period_end); !s.ok()) return s;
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
  Impl& p = static_cast<Impl&>(*core_);
  if (PlantStatus done; !p.StartAdvance(t, &done)) return done;
  sunrealtype t_reached = p.t;
  const int flag = ERKStepEvolve(p.mem, t, p.y, &t_reached, ARK_NORMAL);  // writes x(t_reached) into p.x
  const int stats_flag = p.AccumulateStats();
  // On failure ERKStepEvolve leaves the solution of the last accepted step in p.x, and t_reached is the time of
  // the failing stage: report the accepted step's time with its state.
  return p.FinishAdvance(kArkodeCalls, t, flag, t_reached, p.t_accepted, stats_flag);
}

}  // namespace uuvsmc::sim
