/// @file
/// The signals that pass between the modules of one control sample: the reference a path produces, the estimate an
/// observer produces and the input a controller consumes. They sit below `scenario`, `observer` and `control` so
/// that none of those areas includes another (docs/architecture.md, "Modules").
#pragma once

#include "uuvsmc/core/types.hpp"

namespace uuvsmc::signals {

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

/// One control sample as the controller sees it: the measurement, the reference and the observer's estimate.
struct ControlInput {
  double t{0.0};                      ///< s
  Vector6 eta{Vector6::Zero()};       ///< measured η (NED pose, rad)
  Vector6 v_r{Vector6::Zero()};       ///< measured body velocity relative to the water
  Reference ref;
  ObserverEstimate estimate;
};

}  // namespace uuvsmc::signals
