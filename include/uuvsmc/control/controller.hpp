/// @file
/// What every controller sees and returns. A controller is a class with
///   void Reset(const ControlInput& first) noexcept;                          // before the first sample
///   [[nodiscard]] StepStatus Compute(const ControlInput& in, double dt, Vector6* tau_out) noexcept;
/// Compute advances the controller's own integral states by one control period dt and writes the commanded
/// body wrench τ_cmd (N, N·m). It never throws and never allocates. The closed loop is a template over the
/// controller type, so the call is static.
#pragma once

#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/types.hpp"

namespace uuvsmc::control {

/// Desired pose and its first two time derivatives, NED, angles in rad [Paper, Eq. (54)].
struct Reference {
  Vector6 eta_d{Vector6::Zero()};
  Vector6 eta_d_dot{Vector6::Zero()};
  Vector6 eta_d_ddot{Vector6::Zero()};
};

/// An observer's estimates as the controller uses them [Paper, Eqs. (12), (41)]. All zero when no observer runs
/// (scenario 1, docs/equations.md §6.2 item 1).
struct ObserverEstimate {
  Vector6 v_f_hat{Vector6::Zero()};      ///< inertial current estimate v̂_f (m/s, rad/s)
  Vector6 tau_md_hat{Vector6::Zero()};   ///< lumped disturbance as acceleration τ̂_MD = M₀⁻¹τ̂_D (m/s², rad/s²)
  Vector6 v_f_hat_dot{Vector6::Zero()};  ///< dv̂_f/dt as the observer computes it; the controller applies its
                                         ///< VfDotMode (literal | filtered | omit) before (41)
};

/// One control sample.
struct ControlInput {
  double t{0.0};                      ///< s
  Vector6 eta{Vector6::Zero()};       ///< measured η (NED pose, rad)
  Vector6 v_r{Vector6::Zero()};       ///< measured body velocity relative to the water
  Reference ref;
  ObserverEstimate estimate;
};

}  // namespace uuvsmc::control
