// Non-template parts of the closed loop: option validation, the one-line messages of a stopped run, and the check
// that every built-in controller, observer and plant satisfies its concept.
#include "uuvsmc/sim/closed_loop.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include "uuvsmc/control/fstsmc.hpp"
#include "uuvsmc/control/pid.hpp"
#include "uuvsmc/control/stismc.hpp"
#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/observer/eshsmo.hpp"
#include "uuvsmc/observer/ffteso.hpp"
#include "uuvsmc/observer/observer.hpp"

namespace uuvsmc::sim {

static_assert(control::Controller<control::Fstsmc> && control::Controller<control::Stismc> &&
              control::Controller<control::Pid>);
static_assert(observer::Observer<observer::Eshsmo> && observer::Observer<observer::Ffteso> &&
              observer::Observer<observer::NoObserver>);
static_assert(Plant<Rk4Plant> && Plant<CvodePlant> && Plant<ArkodePlant>);
static_assert(scenario::Path<scenario::ReferencePath>);
// The optional sliding-variable accessor is found where it exists and not where it does not.
static_assert(control::HasSlidingVariableS<control::Fstsmc> && control::HasSlidingVariableSigma<control::Stismc>);
static_assert(!control::HasSlidingVariableS<control::Pid> && !control::HasSlidingVariableSigma<control::Pid>);

namespace {

/// Names of the 12 state components [η; v_r], for messages.
constexpr const char* kStateNames[12] = {"x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r"};

std::string Seconds(double t) {
  return fmt::format("t={:.9g} s", t);
}

}  // namespace

void SimOptions::Validate() const {
  if (integrator != IntegratorKind::kCvode && integrator != IntegratorKind::kArkode &&
      integrator != IntegratorKind::kRk4) {
    throw InputError("--integrator", std::to_string(static_cast<int>(integrator)), "one of cvode, arkode, rk4");
  }
  if (cvode_method != CvodeMethod::kAdams && cvode_method != CvodeMethod::kBdf) {
    throw InputError("sim.cvode_method", std::to_string(static_cast<int>(cvode_method)), "one of adams, bdf");
  }
  if (attitude != AttitudeKind::kEuler && attitude != AttitudeKind::kQuaternion) {
    throw InputError("--attitude", std::to_string(static_cast<int>(attitude)), "one of euler, quaternion");
  }
  if (!(std::isfinite(rtol) && rtol > 0.0 && rtol < 1.0)) {
    throw InputError("--rtol", FormatValue(rtol), "a number in (0, 1)");
  }
  if (!(std::isfinite(atol) && atol > 0.0)) throw InputError("--atol", FormatValue(atol), "a finite number > 0");
  if (rk4_substeps < 1 || rk4_substeps > 1000000) {
    throw InputError("sim.rk4_substeps", std::to_string(rk4_substeps), "an integer in [1, 1000000]");
  }
  if (cvode_max_steps < 1) {
    throw InputError("sim.cvode_max_steps", std::to_string(cvode_max_steps), "an integer >= 1");
  }
  const auto limit = [](const char* field, double x) {
    if (!(std::isfinite(x) && x > 0.0)) throw InputError(field, FormatValue(x), "a finite number > 0");
  };
  limit("sim.divergence.position", divergence.position);
  limit("sim.divergence.angle", divergence.angle);
  limit("sim.divergence.linear_velocity", divergence.linear_velocity);
  limit("sim.divergence.angular_velocity", divergence.angular_velocity);
  if (log_every < 1) throw InputError("sim.log_every", std::to_string(log_every), "an integer >= 1");
}

long CheckRunLength(double t_end, double dt, int observer_substeps, const std::string& t_end_field,
                    const std::string& substeps_field) {
  const double periods = t_end / dt;
  if (!(periods <= static_cast<double>(kMaxControlPeriods) * (1.0 + kHorizonRelativeTolerance))) {
    throw InputError(t_end_field, FormatValue(t_end),
                     fmt::format("at most {} control periods (t_end / dt = {:.9g}; docs/architecture.md \"Resource "
                                 "limits\")",
                                 kMaxControlPeriods, periods));
  }
  const double whole = std::round(periods);
  if (!(std::fabs(periods - whole) <= kHorizonRelativeTolerance * std::max(1.0, periods))) {
    throw InputError(t_end_field, FormatValue(t_end),
                     fmt::format("a whole number of control periods dt = {} s (t_end / dt = {:.9g}; nearest: "
                                 "t_end = {:.9g} s)",
                                 FormatValue(dt), periods, std::max(whole, 1.0) * dt));
  }
  const long n = static_cast<long>(whole);
  if (static_cast<double>(n) * static_cast<double>(observer_substeps) > static_cast<double>(kMaxObserverSubsteps)) {
    throw InputError(substeps_field, std::to_string(observer_substeps),
                     fmt::format("at most {} observer sub-steps per run ({} periods × {} = {:.6g})",
                                 kMaxObserverSubsteps, n, observer_substeps,
                                 static_cast<double>(n) * static_cast<double>(observer_substeps)));
  }
  return n;
}

const char* ToString(RunStatusCode code) noexcept {
  switch (code) {
    case RunStatusCode::kOk: return "ok";
    case RunStatusCode::kEulerSingularity: return "euler_singularity";
    case RunStatusCode::kNonFinite: return "non_finite";
    case RunStatusCode::kDiverged: return "diverged";
    case RunStatusCode::kIntegratorFailure: return "integrator_failure";
  }
  return "unknown";
}

namespace detail {

int DivergedComponent(const Vector12& x, const SimOptions::DivergenceLimits& limits, double* limit) noexcept {
  for (int i = 0; i < 12; ++i) {
    const double l = i < 3 ? limits.position : i < 6 ? limits.angle : i < 9 ? limits.linear_velocity
                                                                          : limits.angular_velocity;
    if (std::fabs(x[i]) > l) {
      *limit = l;
      return i;
    }
  }
  *limit = 0.0;
  return -1;
}

RunStatus StateFailure(RunStatusCode code, double t, const Vector12& x, const SimOptions::DivergenceLimits& limits) {
  RunStatus s{code, t, x, {}};
  switch (code) {
    case RunStatusCode::kNonFinite: {
      int i = 0;
      while (i < 11 && std::isfinite(x[i])) ++i;
      s.message = fmt::format("non-finite plant state at {}: {} = {}", Seconds(t), kStateNames[i], FormatValue(x[i]));
      break;
    }
    case RunStatusCode::kDiverged: {
      static constexpr const char* kQuantity[4] = {"position", "angle", "linear_velocity", "angular_velocity"};
      static constexpr const char* kUnit[4] = {"m", "rad", "m/s", "rad/s"};
      double limit = 0.0;
      const int i = std::max(DivergedComponent(x, limits, &limit), 0);
      s.message = fmt::format("diverged at {}: |{}| = {:.6g} {} exceeds the divergence limit sim.divergence.{} = {:.6g}",
                              Seconds(t), kStateNames[i], std::fabs(x[i]), kUnit[i / 3], kQuantity[i / 3], limit);
      break;
    }
    case RunStatusCode::kEulerSingularity:
      s.message = fmt::format("Euler singularity at {}: theta = {:.6g} deg, |cos theta| <= {:g} (ZYX Euler angles)",
                              Seconds(t), RadToDeg(x[4]), model::kEulerCosThreshold);
      break;
    default: s.message = fmt::format("stopped at {} ({})", Seconds(t), ToString(code)); break;
  }
  return s;
}

RunStatus StepFailure(const char* who, StepStatus status, double t, const Vector12& state) {
  RunStatus s{RunStatusCode::kNonFinite, t, state, {}};
  if (status == StepStatus::kEulerSingularity) {
    s.code = RunStatusCode::kEulerSingularity;
    s.message = fmt::format("Euler singularity at {} in the {}: measured theta near +-90 deg (true theta = {:.6g} deg)",
                            Seconds(t), who, RadToDeg(state[4]));
  } else {
    s.message = fmt::format("non-finite value in the {} at {} ({})", who, Seconds(t), uuvsmc::ToString(status));
  }
  return s;
}

RunStatus NonFiniteValue(const char* what, double t, const Vector12& state) {
  return RunStatus{RunStatusCode::kNonFinite, t, state, fmt::format("non-finite {} at {}", what, Seconds(t))};
}

RunStatus PlantFailure(const PlantStatus& status, const std::string& solver_message) {
  return RunStatus{status.code, status.t, status.state, Describe(status, solver_message)};
}

RunStatus IntegratorSetupFailure(const std::exception& error, const Vector12& state) {
  return RunStatus{RunStatusCode::kIntegratorFailure, 0.0, state,
                   fmt::format("integrator setup failed at t=0 s: {}", error.what())};
}

RunStatus Completed(double t, const Vector12& state) {
  return RunStatus{RunStatusCode::kOk, t, state, fmt::format("completed at {}", Seconds(t))};
}

}  // namespace detail
}  // namespace uuvsmc::sim
