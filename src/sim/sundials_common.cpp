// The parts CvodePlant and ArkodePlant share (sundials_common.hpp) and their common base detail::SundialsPlant.
#include "sundials_common.hpp"

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <type_traits>
#include <utility>

#include "uuvsmc/model/kinematics.hpp"

namespace uuvsmc::sim::detail {

template <typename Plant>
constexpr bool kMoveOnly = std::is_nothrow_move_constructible_v<Plant> && std::is_nothrow_move_assignable_v<Plant> &&
                           !std::is_copy_constructible_v<Plant> && !std::is_copy_assignable_v<Plant>;
static_assert(kMoveOnly<CvodePlant> && kMoveOnly<ArkodePlant>);

std::string TakeFlagName(char* name, int flag) {
  if (name == nullptr) return "flag " + std::to_string(flag);
  std::string out(name);
  std::free(name);
  return out;
}

SundialsCore::~SundialsCore() {
  if (y != nullptr) N_VDestroy(y);
  if (ctx != nullptr) SUNContext_Free(&ctx);
}

void SundialsCore::CreateContextAndVector(FlagNameFn flag_name) {
  ThrowIfFailed(SUNContext_Create(nullptr, &ctx), "SUNContext_Create", flag_name);
  y = ThrowIfNull(N_VMake_Serial(size(), quaternion ? z.data() : x.data(), ctx), "N_VMake_Serial");
}

int SundialsCore::Rhs(sunrealtype t, N_Vector y_in, N_Vector y_dot, void* user_data) noexcept {
  auto* self = static_cast<SundialsCore*>(user_data);
  try {
    if (self->quaternion) {
      const Vector13 z_in = Eigen::Map<const Vector13>(N_VGetArrayPointer(y_in));
      Vector13 z_dot;
      const StepStatus s = self->model.QuaternionDerivative(t, z_in, self->tau, &z_dot);
      if (s != StepStatus::kOk) {
        self->rhs_failure = s;
        self->rhs_failure_t = t;
        self->rhs_failure_x = EulerState(z_in, self->x);
        return 1;
      }
      Eigen::Map<Vector13>(N_VGetArrayPointer(y_dot)) = z_dot;
      return 0;
    }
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

void SundialsCore::ErrorHandler(int /*error_code*/, const char* /*module*/, const char* function, char* msg,
                                void* user_data) noexcept {
  auto* self = static_cast<SundialsCore*>(user_data);
  std::snprintf(self->last_message, sizeof(self->last_message), "%s: %s", function != nullptr ? function : "",
                msg != nullptr ? msg : "");
}

PlantStatus SundialsCore::Failure(RunStatusCode code, const char* call, int flag, double t_target) const noexcept {
  PlantStatus s;
  s.code = code;
  s.t = t;
  s.state = x;
  s.call = call;
  s.flag = flag;
  s.t_target = t_target;
  return s;
}

PlantStatus SundialsCore::Ok() const noexcept {
  PlantStatus s;
  s.t = t;
  s.state = x;
  return s;
}

void SundialsCore::BlameRhs(PlantStatus* s) const noexcept {
  s->code = rhs_failure == StepStatus::kEulerSingularity ? RunStatusCode::kEulerSingularity : RunStatusCode::kNonFinite;
  s->rhs = rhs_failure;
  if (std::isfinite(rhs_failure_t)) s->t = rhs_failure_t;
  if (rhs_failure_x.allFinite()) s->state = rhs_failure_x;
}

PlantStatus SundialsCore::ResetState(double t0, const Vector12& x0) noexcept {
  t = t0;
  t_period_end = t0;
  x = x0;
  z = QuaternionState(x0);
  tau.setZero();
  period_open = false;
  stats = IntegratorStats{};
  last_message[0] = '\0';
  if (!std::isfinite(t0) || !x0.allFinite()) {
    PlantStatus s = Failure(RunStatusCode::kNonFinite, "Reset", 0, t0);
    s.rhs = StepStatus::kNonFinite;
    return s;
  }
  return Ok();
}

PlantStatus SundialsCore::HoldInput(const Vector6& tau_applied, double t_end) noexcept {
  if (!(t_end > t) || !std::isfinite(t_end)) {
    PlantStatus s = Failure(RunStatusCode::kIntegratorFailure, "BeginPeriod", 0, t_end);
    s.note = "a period must end after the current time";
    return s;
  }
  tau = tau_applied;  // zero-order hold over [t, t_end]
  t_period_end = t_end;
  // The normalisation policy (sim/plant.hpp): before the solver restarts from y. x's angles are unchanged (Θ(q) does
  // not depend on ‖q‖).
  if (quaternion) z.segment<4>(3).normalize();
  last_message[0] = '\0';
  return Ok();
}

bool SundialsCore::StartAdvance(double t_target, PlantStatus* done) noexcept {
  if (!period_open || !(t_target >= t) || t_target > t_period_end) {
    *done = Failure(RunStatusCode::kIntegratorFailure, "AdvanceTo", 0, t_target);
    done->note = "a target time outside the held period";
    return false;
  }
  if (t_target == t) {
    *done = Ok();
    return false;
  }
  last_message[0] = '\0';
  rhs_failure = StepStatus::kOk;
  rhs_threw = false;
  return true;
}

PlantStatus SundialsCore::FinishAdvance(const SolverCalls& calls, double t_target, int flag, double t_reached,
                                        double t_failed, int stats_flag) noexcept {
  if (quaternion) x = EulerState(z, x);  // the solver wrote z; x follows it, its angles unwrapped
  if (flag < 0) {
    t = t_failed;
    PlantStatus s = Failure(RunStatusCode::kIntegratorFailure, calls.advance, flag, t_target);
    if (rhs_threw) {
      s.rhs_threw = true;
    } else if (rhs_failure != StepStatus::kOk) {
      // The solver gave up after the right-hand side refused to evaluate: that refusal is the cause.
      BlameRhs(&s);
    }
    return s;
  }
  if (stats_flag < 0) return Failure(RunStatusCode::kIntegratorFailure, calls.stats, stats_flag, t_target);
  sunrealtype t_internal = 0.0;
  if (const int f = calls.get_current_time(mem, &t_internal); f < 0) {
    return Failure(RunStatusCode::kIntegratorFailure, calls.current_time, f, t_target);
  }
  if (!(t_internal >= t_target - 4.0 * DBL_EPSILON * std::fabs(t_target)) || t_reached != t_target ||
      !x.allFinite()) {
    PlantStatus s = Failure(RunStatusCode::kIntegratorFailure, calls.advance, flag, t_target);
    s.t = t_internal;
    s.note = calls.not_reached;
    if (rhs_failure != StepStatus::kOk) BlameRhs(&s);
    t = t_internal;
    return s;
  }
  t = t_reached;
  if (flag == calls.tstop_return) period_open = false;  // the stop time is reached; a new period must begin
  return Ok();
}

SundialsPlant::SundialsPlant(std::unique_ptr<SundialsCore> core) noexcept : core_(std::move(core)) {}
SundialsPlant::~SundialsPlant() = default;
SundialsPlant::SundialsPlant(SundialsPlant&&) noexcept = default;
SundialsPlant& SundialsPlant::operator=(SundialsPlant&&) noexcept = default;

double SundialsPlant::time() const noexcept {
  return core_->t;
}
const Vector12& SundialsPlant::state() const noexcept {
  return core_->x;
}
Vector4 SundialsPlant::quaternion() const noexcept {
  if (core_->quaternion) return core_->z.segment<4>(3);
  return model::QuaternionFromEuler(core_->x.segment<3>(3));
}
const IntegratorStats& SundialsPlant::stats() const noexcept {
  return core_->stats;
}
const PlantModel& SundialsPlant::model() const noexcept {
  return core_->model;
}
std::string SundialsPlant::solver_message() const {
  return core_->last_message;
}

}  // namespace uuvsmc::sim::detail
