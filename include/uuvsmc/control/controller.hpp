/// @file
/// What every controller sees and returns. A controller is a class with
///   void Reset(const ControlInput& first) noexcept;                          // before the first sample
///   [[nodiscard]] StepStatus Compute(const ControlInput& in, double dt, Vector6* tau_out) noexcept;
/// Compute advances the controller's own integral states by one control period dt and writes the commanded
/// body wrench τ_cmd (N, N·m). It never throws and never allocates. The closed loop is a template over the
/// controller type, so the call is static.
#pragma once

#include "uuvsmc/core/signals.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/types.hpp"

namespace uuvsmc::control {

// The signal types live in core/signals.hpp (below control, observer and scenario); the controllers name them
// unqualified.
using signals::ControlInput;
using signals::ObserverEstimate;
using signals::Reference;

}  // namespace uuvsmc::control
