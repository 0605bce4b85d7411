// Non-template parts of the closed loop: option validation and the one-line messages of a stopped run.
#include "uuvsmc/sim/closed_loop.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/model/kinematics.hpp"

namespace uuvsmc::sim {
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
  if (!(std::isfinite(divergence_limit) && divergence_limit > 0.0)) {
    throw InputError("sim.divergence_limit", FormatValue(divergence_limit), "a finite number > 0");
  }
  if (log_every < 1) throw InputError("sim.log_every", std::to_string(log_every), "an integer >= 1");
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

RunStatus StateFailure(RunStatusCode code, double t, const Vector12& x, double divergence_limit) {
  RunStatus s{code, t, x, {}};
  switch (code) {
    case RunStatusCode::kNonFinite: {
      int i = 0;
      while (i < 11 && std::isfinite(x[i])) ++i;
      s.message = fmt::format("non-finite plant state at {}: {} = {}", Seconds(t), kStateNames[i], FormatValue(x[i]));
      break;
    }
    case RunStatusCode::kDiverged: {
      int i = 0;
      x.cwiseAbs().maxCoeff(&i);
      s.message = fmt::format("diverged at {}: |{}| = {:.6g} exceeds the divergence limit {:.6g}", Seconds(t),
                              kStateNames[i], std::fabs(x[i]), divergence_limit);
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

void AdviseHugePages(void* data, std::size_t bytes) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;  // 2 MiB, the x86-64 and arm64 THP size
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t last = (begin + bytes) & ~(kHugePage - 1);
  if (data == nullptr || last <= first) return;
  // A hint; the result is deliberately ignored (EINVAL without THP support, and the log works either way).
  static_cast<void>(::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE));
#else
  static_cast<void>(data);
  static_cast<void>(bytes);
#endif
}

}  // namespace detail
}  // namespace uuvsmc::sim
