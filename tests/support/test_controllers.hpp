// Controllers that tests use to drive the closed loop into a known state.
#pragma once

#include <limits>

#include "uuvsmc/core/signals.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/types.hpp"

namespace uuvsmc::test {

/// A constant wrench of 100 (N, N·m) in every DOF until t_nan, then NaN: the run stops there with a non-finite
/// controller output.
struct NanAfterController {
  double t_nan;
  void Reset(const signals::ControlInput& /*first*/) noexcept {}
  [[nodiscard]] StepStatus Compute(const signals::ControlInput& in, double /*dt*/, Vector6* tau_out) noexcept {
    tau_out->setConstant(in.t >= t_nan ? std::numeric_limits<double>::quiet_NaN() : 100.0);
    return StepStatus::kOk;
  }
};

/// Open loop: a constant commanded wrench, whatever the state (no check of |cos θ|, unlike the controllers of
/// src/control, so a run can pitch through ±90°).
struct ConstantWrenchController {
  Vector6 tau;
  void Reset(const signals::ControlInput& /*first*/) noexcept {}
  [[nodiscard]] StepStatus Compute(const signals::ControlInput& /*in*/, double /*dt*/, Vector6* tau_out) noexcept {
    *tau_out = tau;
    return StepStatus::kOk;
  }
};

}  // namespace uuvsmc::test
