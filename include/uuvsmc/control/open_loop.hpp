/// @file
/// The open-loop "controller": it plays back a schedule (core/schedule.hpp) instead of closing the loop, as a model
/// is validated against tank tests or a published simulator (docs/scenarios.md "Open-loop runs"). A wrench schedule
/// is its τ_cmd (allocated like any controller's); a thruster schedule is offered to the loop as the thruster
/// command (ThrusterCommand below), which clips it to each thruster's limits and applies τ = B u.
#pragma once

#include <cstddef>
#include <memory>

#include "uuvsmc/control/controller.hpp"
#include "uuvsmc/core/schedule.hpp"
#include "uuvsmc/core/types.hpp"

namespace uuvsmc::control {

class OpenLoop {
 public:
  /// @throws InputError naming "controller" when there is no schedule (a scenario without `open_loop`), or the
  ///   schedule's own field when it is invalid (signals::Schedule::Validate).
  explicit OpenLoop(std::shared_ptr<const signals::Schedule> schedule);

  void Reset(const ControlInput& /*first*/) noexcept {
    index_ = 0;
    command_ = schedule_->values.front();
  }

  /// τ_cmd = the schedule's wrench at in.t; for a thruster schedule τ_cmd = 0 here and the thruster command
  /// (thruster_command()) holds the schedule's value, which the loop clips and applies.
  StepStatus Compute(const ControlInput& in, double /*dt*/, Vector6* tau_out) noexcept {
    schedule_->Evaluate(in.t, &index_, &command_);
    if (wrench_) {
      *tau_out = command_.head<6>();
    } else {
      tau_out->setZero();
    }
    return StepStatus::kOk;
  }

  /// The schedule's thruster command of the last Compute, or nullptr for a wrench schedule.
  [[nodiscard]] const ThrusterVector* thruster_command() const noexcept { return wrench_ ? nullptr : &command_; }

  /// @throws InputError naming the schedule's field when a thruster schedule's width is not the layout's
  ///   thruster count (called by sim::RunClosedLoop before the run).
  void CheckThrusterCount(int thrusters) const;

  [[nodiscard]] const signals::Schedule& schedule() const noexcept { return *schedule_; }

 private:
  std::shared_ptr<const signals::Schedule> schedule_;
  bool wrench_{true};
  std::size_t index_{0};
  ThrusterVector command_;
};

static_assert(Controller<OpenLoop>);

/// A controller that may command the thrusters directly: `thruster_command()` returning a pointer, nullptr when
/// the controller's τ_cmd is to be allocated instead (resolved at compile time, as SlidingVariable).
template <class C>
concept HasThrusterCommand = requires(const C& c) {
  { c.thruster_command() } noexcept -> std::same_as<const ThrusterVector*>;
};

/// The controller's direct thruster command of its last Compute, or nullptr (every controller without one).
template <Controller C>
[[nodiscard]] const ThrusterVector* ThrusterCommand(const C& c) noexcept {
  if constexpr (HasThrusterCommand<C>) {
    return c.thruster_command();
  } else {
    return nullptr;
  }
}

/// A controller that checks the layout's thruster count before the run (`CheckThrusterCount(n)`, may throw).
template <class C>
concept ChecksThrusterCount = requires(const C& c, int n) { c.CheckThrusterCount(n); };

}  // namespace uuvsmc::control
