/// @file
/// Realistic inputs for the control-step and piece benchmarks, and the library's control period as one object.
#pragma once

#include <vector>

#include "uuvsmc/control/controller.hpp"
#include "uuvsmc/control/fstsmc.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/types.hpp"
#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle.hpp"
#include "uuvsmc/observer/eshsmo.hpp"

namespace uuvsmc::bench {

/// One measured sample of a closed-loop run: time, measured η and v_r, the reference.
struct Sample {
  double t{0.0};
  Vector6 eta{Vector6::Zero()};
  Vector6 v_r{Vector6::Zero()};
  signals::Reference ref;
  Vector6 tau_applied{Vector6::Zero()};  ///< the wrench the closed loop applied after this sample
};

/// Number of samples: 4096 control periods of 1 ms, i.e. the first 4.095 s of paper-s2 — the saturated start
/// (the 5 m surge error saturates thrusters for a few tenths of a second) and the tracking that follows.
inline constexpr int kSampleCount = 4096;
/// The control period of the samples, s (paper-s2's dt).
inline constexpr double kSampleDt = 1e-3;

/// The samples, from one RK4 run of paper-s2 with ESHSMO-FSTSMC at the paper's gains (computed once, on first
/// use; a failed run is reported with ReportFailure and an empty vector is never returned).
[[nodiscard]] const std::vector<Sample>& RealisticSamples();

/// The paper's vehicle and thruster layout, constructed once.
[[nodiscard]] const model::Vehicle& PaperVehicle();
[[nodiscard]] const model::ThrusterLayout& PaperLayout();

/// One control period of the library, as the closed loop (sim/closed_loop_impl.hpp, n_sub = 1) runs it:
/// ESHSMO step with the new measurement and the previous period's applied wrench, FSTSMC law with the estimate,
/// allocation with saturation. Everything is preallocated at construction; Step allocates nothing.
class LibraryControlPeriod {
 public:
  LibraryControlPeriod(const model::Vehicle& vehicle, const model::ThrusterLayout& layout);
  /// Observer and controller reset at the first sample (k = 0 of the loop: no observer step).
  void Reset(const Sample& first) noexcept;
  /// One period k ≥ 1 at this sample.
  [[nodiscard]] StepStatus Step(const Sample& sample) noexcept;

  [[nodiscard]] const Vector6& tau_command() const noexcept { return tau_command_; }
  [[nodiscard]] const model::Allocation& allocation() const noexcept { return allocation_; }
  [[nodiscard]] const signals::ObserverEstimate& estimate() const noexcept { return observer_.estimate(); }
  [[nodiscard]] const control::Fstsmc& controller() const noexcept { return controller_; }
  [[nodiscard]] const observer::Eshsmo& observer() const noexcept { return observer_; }

 private:
  const model::ThrusterLayout& layout_;
  observer::Eshsmo observer_;
  control::Fstsmc controller_;
  signals::ControlInput in_;
  Vector6 tau_command_{Vector6::Zero()};
  model::Allocation allocation_;
};

}  // namespace uuvsmc::bench
