// PidGains::Validate (the other gain sets are validated in gains.cpp).
#include <cmath>
#include <string>

#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/core/format.hpp"
#include "uuvsmc/core/status.hpp"

namespace uuvsmc::control {
namespace {

/// Every entry finite and > 0 (allow_zero: >= 0, for K_i and K_d of a P or PD controller).
void RequireEntries(const char* name, const Vector6& diagonal, bool allow_zero) {
  for (int i = 0; i < kDof; ++i) {
    const bool ok = std::isfinite(diagonal[i]) && (allow_zero ? diagonal[i] >= 0.0 : diagonal[i] > 0.0);
    if (!ok) {
      throw InputError(std::string("controller.") + name + "[" + std::to_string(i) + "]", FormatValue(diagonal[i]),
                       std::string(allow_zero ? "a finite number >= 0" : "a finite number > 0") + " (entry " +
                           std::to_string(i) + " is DOF " + kDofNames[i] + ")");
    }
  }
}

}  // namespace

void PidGains::Validate() const {
  RequireEntries("kp", kp, false);
  RequireEntries("ki", ki, true);
  RequireEntries("kd", kd, true);
  // With K_i > 0, s³ + K_d s² + K_p s + K_i is Hurwitz iff all coefficients are positive and K_d K_p > K_i
  // (Routh–Hurwitz). K_i = 0 is a PD controller (s² + K_d s + K_p: stable for K_d > 0) or, with K_d = 0 too, a P
  // controller (s² + K_p: undamped on the exact model; the plant's own damping is what damps it). Both are the
  // user's choice and accepted.
  for (int i = 0; i < kDof; ++i) {
    if (ki[i] > 0.0 && !(kd[i] * kp[i] > ki[i])) {
      throw InputError("controller.ki[" + std::to_string(i) + "]", FormatValue(ki[i]),
                       "a number < kd*kp = " + FormatValue(kd[i] * kp[i]) +
                           " (Routh-Hurwitz: s^3 + kd s^2 + kp s + ki must be stable; DOF " + kDofNames[i] + ")");
    }
  }
}

}  // namespace uuvsmc::control
