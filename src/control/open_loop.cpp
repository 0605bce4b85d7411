#include "uuvsmc/control/open_loop.hpp"

#include <string>
#include <utility>

#include "uuvsmc/core/status.hpp"

namespace uuvsmc::control {

OpenLoop::OpenLoop(std::shared_ptr<const signals::Schedule> schedule) : schedule_(std::move(schedule)) {
  if (!schedule_) {
    throw InputError("controller", "open_loop", "a scenario with an open_loop schedule (docs/scenarios.md)");
  }
  schedule_->Validate();
  wrench_ = schedule_->target == signals::Schedule::Target::kWrench;
  command_ = schedule_->values.front();
}

void OpenLoop::CheckThrusterCount(int thrusters) const {
  if (wrench_ || schedule_->width() == thrusters) return;
  const std::string field =
      schedule_->form == signals::Schedule::Form::kSteps ? schedule_->field + "[0].value" : schedule_->field;
  throw InputError(field, std::to_string(schedule_->width()) + " values",
                   std::to_string(thrusters) + " values, one per thruster of the vehicle");
}

}  // namespace uuvsmc::control
