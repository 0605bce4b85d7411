// PidGains::Validate (the other gain sets are validated in gains.cpp).
#include <cmath>
#include <string>

#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/status.hpp"

namespace uuvsmc::control {
namespace {

void RequirePositiveEntries(const char* name, const Vector6& diagonal) {
  for (int i = 0; i < kDof; ++i) {
    if (!(std::isfinite(diagonal[i]) && diagonal[i] > 0.0)) {
      throw InputError(
          std::string("controller.") + name + "[" + std::to_string(i) + "]", FormatValue(diagonal[i]),
          std::string("a finite number > 0 (entry ") + std::to_string(i) + " is DOF " + kDofNames[i] + ")");
    }
  }
}

}  // namespace

void PidGains::Validate() const {
  RequirePositiveEntries("kp", kp);
  RequirePositiveEntries("ki", ki);
  RequirePositiveEntries("kd", kd);
  // s³ + K_d s² + K_p s + K_i is Hurwitz iff all coefficients are positive and K_d K_p > K_i (Routh–Hurwitz).
  for (int i = 0; i < kDof; ++i) {
    if (!(kd[i] * kp[i] > ki[i])) {
      throw InputError("controller.ki[" + std::to_string(i) + "]", FormatValue(ki[i]),
                       "a number < kd*kp = " + FormatValue(kd[i] * kp[i]) +
                           " (Routh-Hurwitz: s^3 + kd s^2 + kp s + ki must be stable; DOF " + kDofNames[i] + ")");
    }
  }
}

}  // namespace uuvsmc::control
