// Names of SUNDIALS return flags for messages (not installed; src/sim only). Both wrap SUNDIALS' own
// *GetReturnFlagName, which returns a malloc'd string, and allocate: call them only when a run has stopped.
#pragma once

#include <string>

namespace uuvsmc::sim::detail {

/// CVodeGetReturnFlagName, e.g. "CV_TOO_MUCH_WORK" (src/sim/cvode_plant.cpp).
[[nodiscard]] std::string CvodeFlagName(int flag);
/// ERKStepGetReturnFlagName, e.g. "ARK_TOO_MUCH_WORK" (src/sim/arkode_plant.cpp).
[[nodiscard]] std::string ArkodeFlagName(int flag);

}  // namespace uuvsmc::sim::detail
